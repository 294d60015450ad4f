#pragma once
// What talus exits with, and what a run, a campaign job and a scene return.
namespace talus {

enum ExitCode : int {
  kExitOk = 0,
  kExitFault = 1,        // a fault mid-run (blow-up, I/O error); the last checkpoint is kept
  kExitBadInput = 2,     // a bad deck, option or file, named in the message; nothing written
  kExitInterrupted = 3,  // a signal stopped the run at a checkpoint; --restart resumes it
};

}  // namespace talus

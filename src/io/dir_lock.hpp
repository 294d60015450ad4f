#pragma once
// An exclusive lock on an output folder (flock on <dir>/.talus.lock), held while a run
// writes there, so two runs into one --out cannot interleave their files. The kernel drops
// it when the process ends, however it ends: a killed run leaves no stale lock.
#include <string>

namespace talus {

class DirLock {
 public:
  // Takes the lock, creating the folder; false (and the holder's pid in `holder`) when
  // another process has it.
  bool acquire(const std::string& dir, std::string& holder);
  ~DirLock();

 private:
  int fd_ = -1;
};

}  // namespace talus

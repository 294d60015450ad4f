#pragma once
// A campaign: many runs of decks (a sweep's grid, a study's groups), each in a folder of its
// own under one directory, gathered in one table. Runs that share a column sample form one
// job, run in order in one group of ranks, so the sample is made once; jobs are handed out
// to the groups of MPI_COMM_WORLD dynamically, the most expensive first (LAMMPS'
// -partition: `mpirun -n N talus sweep|study ... --ranks-per-run K`). A run already done is
// skipped and one with a checkpoint resumes from it, so a campaign stopped anyhow (kill -9
// included) is started again with the same command.
#include <string>
#include <utility>
#include <vector>

#include "app/run.hpp"

namespace talus {

struct CampaignRun {
  std::string name;               // its folder under the campaign's directory
  std::string deck;               // the deck file
  std::vector<std::string> sets;  // its --set overrides
  std::vector<std::pair<std::string, std::string>> labels;  // what the table says of it
  double cost = 1;                // relative estimate, for the order of the jobs
  std::string share;              // runs with one share key are one job (the sample key)
};

struct Campaign {
  std::string kind;  // "sweep" or "study": the log lines' prefix
  std::string dir;
  std::vector<CampaignRun> runs;
};

struct CampaignOptions {
  int ranks_per_run = 1;
  bool list = false;        // print one command per job, run nothing
  bool table_only = false;  // gather the table of what has run, run nothing
  int job = -1;             // run this job only (a command of --list)
  std::vector<std::string> argv;  // the command line, for --list
};

// Reads a run's deck and overrides into a CampaignRun's cost and share key.
void estimate(CampaignRun& r);

// The jobs: indices of runs sharing a share key, in run order; jobs in run order of their
// first run.
std::vector<std::vector<int>> campaign_jobs(const Campaign& c);

// Runs (or lists) the campaign; the table is then written by `table` on world rank 0 from
// the runs' summaries. Returns 0 when every run is done, 1 when one failed, 3 interrupted.
using TableWriter = void (*)(const Campaign&);
int run_campaign(const Campaign& c, const RunOptions& base, const CampaignOptions& co, TableWriter table);

// Whether the run's folder was made by another deck (the deck file or its overrides edited
// since, or talus changed a default: deck_changes): what it holds is not this run's.
bool deck_changed(const CampaignRun& r, const std::string& dir);

// A run's summary.json as (key, text) pairs: numbers as written, strings unquoted; arrays
// left out. Empty when the run has none.
std::vector<std::pair<std::string, std::string>> read_summary(const std::string& dir);
std::string summary_value(const std::vector<std::pair<std::string, std::string>>& s, const std::string& key,
                          const std::string& missing = "nan");

// The flags common to sweep and study; returns false when `a` is not one of them.
bool campaign_flag(const std::string& a, const std::vector<std::string>& args, size_t& i, CampaignOptions& co);

// talus sweep DECK --grid ... and talus study FILE --scale ... --seeds ...
int run_sweep(const RunOptions& opt, const std::vector<std::string>& grids, const CampaignOptions& co);
struct StudyOptions {
  std::string scale = "reduced";
  int seeds = 0;  // 0: the study's own
  std::vector<std::pair<std::string, std::vector<std::string>>> select;  // label -> values kept
};
int run_study(const RunOptions& opt, const StudyOptions& so, const CampaignOptions& co);
void parse_select(const std::string& s, StudyOptions& so);  // --select key=v1,v2

}  // namespace talus

// Campaigns (campaign.hpp): jobs, resumption, the groups of ranks and their dynamic
// hand-out, --list and --job.
#include "app/campaign.hpp"

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <numeric>
#include <sstream>

#include "core/comm.hpp"
#include "core/exit_code.hpp"
#include "scenes/column/column.hpp"
#include "sim/simulation.hpp"

namespace talus {

namespace {

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char ch : s) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return q + "'";
}

// Jobs by decreasing cost (ties in job order): the longest start first, so the last to
// finish is a short one.
std::vector<int> job_order(const Campaign& c, const std::vector<std::vector<int>>& jobs) {
  std::vector<double> cost(jobs.size(), 0.0);
  for (size_t j = 0; j < jobs.size(); ++j)
    for (int r : jobs[j]) cost[j] += c.runs[r].cost;
  std::vector<int> order(jobs.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return cost[a] > cost[b]; });
  return order;
}

// One run not finished before: resumed from its checkpoint when it has one (and `resume`),
// else started afresh. 0 done, 1 failed, 3 interrupted.
int run_one(const Campaign& c, const CampaignRun& r, const RunOptions& base, bool quiet, bool resume) {
  RunOptions o = base;
  o.overrides = r.sets;
  o.out = c.dir + "/" + r.name;
  o.quiet = quiet;
  o.restart = resume && std::filesystem::exists(o.out + "/checkpoint.h5");
  try {
    return run_deck(load_deck(r.deck, r.sets), o);
  } catch (const std::exception& e) {  // one bad run does not stop the others
    if (run_rank() == 0) std::cerr << "talus: " << c.kind << " run " << r.name << ": " << e.what() << std::endl;
    return 1;
  }
}

int run_job(const Campaign& c, const std::vector<int>& job, const RunOptions& base, bool quiet, int group) {
  int worst = 0;
  for (int r : job) {
    const std::string dir = c.dir + "/" + c.runs[r].name;
    const bool stale = deck_changed(c.runs[r], dir);
    const std::string before = stale ? "" : summary_value(read_summary(dir), "status", "");
    if (stale && run_rank() == 0)
      std::cout << "[" << c.kind << "] group " << group << ": " << c.runs[r].name
                << ": its deck changed since it ran (deck.yaml): started afresh" << std::endl;
    if (before == "done" || before == "blow-up") {  // finished by an earlier invocation
      if (run_rank() == 0)
        std::cout << "[" << c.kind << "] group " << group << ": " << c.runs[r].name << " skipped (" << before
                  << " before)" << std::endl;
      worst = std::max(worst, before == "done" ? 0 : 1);
      continue;
    }
    const auto t0 = std::chrono::steady_clock::now();
    if (run_rank() == 0 && quiet)
      std::cout << "[" << c.kind << "] group " << group << ": " << c.runs[r].name << " ..." << std::endl;
    const int rc = run_one(c, c.runs[r], base, quiet, !stale);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (run_rank() == 0)
      std::cout << "[" << c.kind << "] group " << group << ": " << c.runs[r].name << " "
                << (rc == 0 ? "done" : rc == kExitInterrupted ? "interrupted" : "FAILED") << " (" << s << " s)" << std::endl;
    worst = std::max(worst, rc);
    if (rc == kExitInterrupted || interrupted()) return kExitInterrupted;
  }
  return worst;
}

// The world split into groups of k ranks; each group's rank 0 takes the next job from a
// counter on world rank 0 (one-sided fetch-and-add, so no rank serves the others) and
// tells its group. Every run calls MPI each step, which progresses the counter's window.
int run_distributed(const Campaign& c, const std::vector<std::vector<int>>& jobs, const RunOptions& base, int k) {
  int wrank = 0, wsize = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &wrank);
  MPI_Comm_size(MPI_COMM_WORLD, &wsize);
  const int groups = wsize / k, group = wrank / k;
  MPI_Comm comm;
  MPI_Comm_split(MPI_COMM_WORLD, group, wrank, &comm);
  long* counter = nullptr;
  MPI_Win win;
  MPI_Win_allocate(wrank == 0 ? sizeof(long) : 0, sizeof(long), MPI_INFO_NULL, MPI_COMM_WORLD, &counter, &win);
  if (wrank == 0) {
    MPI_Win_lock(MPI_LOCK_EXCLUSIVE, 0, 0, win);
    *counter = 0;
    MPI_Win_unlock(0, win);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  const auto order = job_order(c, jobs);
  const long njobs = long(order.size());
  int worst = 0;
  {
    RunCommScope scope(comm);
    for (bool stop = false;;) {
      long next = njobs;
      if (run_rank() == 0 && !stop) {
        const long one = 1;
        MPI_Win_lock(MPI_LOCK_SHARED, 0, 0, win);
        MPI_Fetch_and_op(&one, &next, MPI_LONG, 0, 0, MPI_SUM, win);
        MPI_Win_unlock(0, win);
      }
      MPI_Bcast(&next, 1, MPI_LONG, 0, comm);
      if (next >= njobs) break;
      const int rc = run_job(c, jobs[order[next]], base, groups > 1, group);
      worst = std::max(worst, rc);
      stop = rc == kExitInterrupted;
    }
  }
  MPI_Barrier(MPI_COMM_WORLD);
  MPI_Win_free(&win);
  MPI_Comm_free(&comm);
  MPI_Allreduce(MPI_IN_PLACE, &worst, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  return worst;
}

void print_list(const Campaign& c, const std::vector<std::vector<int>>& jobs, const CampaignOptions& co) {
  std::error_code ec;
  auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  std::string cmd = "cd " + shell_quote(std::filesystem::current_path().string()) + " && " +
                    shell_quote(ec ? co.argv.at(0) : exe.string());
  for (size_t i = 1; i < co.argv.size(); ++i)
    if (co.argv[i] != "--list") cmd += " " + shell_quote(co.argv[i]);
  for (int j : job_order(c, jobs)) std::cout << cmd << " --job " << j << "\n";
  std::cout.flush();
}

}  // namespace

// A run folder made by another deck (the deck file or the overrides edited since; keys added
// to talus since count at their defaults, or at the value that was the behaviour before
// them): what it holds is not this run's, so it is neither skipped nor resumed. The sample
// cache's folder follows --out and names no physics (the sample's file is named by its
// key), so a campaign moved, or gathered from other machines, keeps its runs.
bool deck_changed(const CampaignRun& r, const std::string& dir) {
  std::ifstream f(dir + "/deck.yaml");
  if (!f) return false;
  std::stringstream held;
  held << f.rdbuf();
  return !deck_changes(held.str(), load_deck(r.deck, r.sets), [](const std::string& k) {
            return k == "column/sample_dir";
          }).empty();
}

void estimate(CampaignRun& r) {
  const Deck d = load_deck(r.deck, r.sets);
  r.share = r.name;
  r.cost = 1;
  if (d.text("scene/kind") != "column") return;
  // The grains the column will hold (porosity about 0.22, 3 or 4 disks a grain), and the
  // walls measured at the paper's scale (docs/sweep.md): the collapse and its sample grow
  // as about grains^1.5 a step, an immersed run about 3x the dry one (it flows longer).
  const double W = d.num("column/width"), a = d.num("column/aspect_ratio"), dd = d.num("column/disk_diameter");
  const double grain_area = (3 + d.num("column/four_disk_fraction")) * M_PI * dd * dd / 4;
  const double grains = W * W * a * (1 - 0.22) / grain_area;
  r.cost = std::pow(grains, 1.5) / d.num("nscd/dt") * (d.has("fluid") ? 3.0 : 1.0);
  if (d.flag("column/reuse_sample")) r.share = d.text("column/sample_dir") + "/" + sample_key(d);
}

std::vector<std::vector<int>> campaign_jobs(const Campaign& c) {
  std::vector<std::vector<int>> jobs;
  std::map<std::string, size_t> of;
  for (size_t i = 0; i < c.runs.size(); ++i) {
    auto [it, fresh] = of.emplace(c.runs[i].share, jobs.size());
    if (fresh) jobs.emplace_back();
    jobs[it->second].push_back(int(i));
  }
  return jobs;
}

int run_campaign(const Campaign& c, const RunOptions& base, const CampaignOptions& co, TableWriter table) {
  int wrank = 0, wsize = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &wrank);
  MPI_Comm_size(MPI_COMM_WORLD, &wsize);
  const auto jobs = campaign_jobs(c);
  if (co.list) {
    if (wrank == 0) print_list(c, jobs, co);
    return 0;
  }
  if (co.job >= int(jobs.size()))
    throw DeckError("--job " + std::to_string(co.job) + ": the " + c.kind + " has " + std::to_string(jobs.size()) +
                    " jobs (0 to " + std::to_string(int(jobs.size()) - 1) + ")");
  if (co.ranks_per_run < 1 || wsize % co.ranks_per_run != 0)
    throw DeckError("--ranks-per-run " + std::to_string(co.ranks_per_run) + " does not divide the " +
                    std::to_string(wsize) + " ranks");
  install_signal_handlers();
  int rc = 0;
  if (co.job >= 0) {
    rc = run_job(c, jobs[co.job], base, false, 0);  // the whole world is one group
    return rc;  // the table is a separate step (--table) once every job has run
  }
  if (!co.table_only) {
    if (wrank == 0)
      std::cout << "[" << c.kind << "] " << c.runs.size() << " runs in " << jobs.size() << " jobs over "
                << wsize / co.ranks_per_run << " group(s) of " << co.ranks_per_run << " rank(s); output in " << c.dir
                << std::endl;
    rc = run_distributed(c, jobs, base, co.ranks_per_run);
  }
  if (wrank == 0) table(c);
  return rc;
}

std::vector<std::pair<std::string, std::string>> read_summary(const std::string& dir) {
  std::vector<std::pair<std::string, std::string>> out;
  std::ifstream f(dir + "/summary.json");
  if (!f) return out;
  const auto j = nlohmann::json::parse(f, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return out;
  for (const auto& [k, v] : j.items()) {
    if (v.is_string()) out.emplace_back(k, v.get<std::string>());
    else if (v.is_number() || v.is_boolean()) out.emplace_back(k, v.dump());
    else if (v.is_null()) out.emplace_back(k, "nan");
  }
  return out;
}

std::string summary_value(const std::vector<std::pair<std::string, std::string>>& s, const std::string& key,
                          const std::string& missing) {
  for (const auto& [k, v] : s)
    if (k == key) return v;
  return missing;
}

bool campaign_flag(const std::string& a, const std::vector<std::string>& args, size_t& i, CampaignOptions& co) {
  auto number = [&](const std::string& flag) {
    if (i + 1 >= args.size()) throw DeckError(flag + " needs a value");
    const std::string v = args[++i];
    char* end = nullptr;
    const long n = std::strtol(v.c_str(), &end, 10);
    if (v.empty() || *end || n < 0) throw DeckError(flag + " " + v + ": expected a whole number >= 0");
    return int(n);
  };
  if (a == "--ranks-per-run") co.ranks_per_run = number(a);
  else if (a == "--job") co.job = number(a);
  else if (a == "--list") co.list = true;
  else if (a == "--table") co.table_only = true;
  else return false;
  return true;
}

}  // namespace talus

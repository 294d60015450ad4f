// run_deck: output folder, banner, scene dispatch, summary, plots.
#include "app/run.hpp"

#include <hdf5.h>
#include <mpi.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>
#include <vector>

#include "app/cli.hpp"
#include "core/built.hpp"
#include "core/comm.hpp"
#include "core/sections.hpp"
#include "io/dir_lock.hpp"
#include "kernels/types.hpp"
#include "scenes/scenes.hpp"
#include "sim/diagnostics.hpp"
#include "sim/simulation.hpp"

namespace talus {

namespace {

// Installed next to the binary's prefix (<prefix>/bin/talus, <prefix>/share/talus), else
// the source tree's copy.
std::string plot_script() {
  std::vector<std::string> places;
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) places.push_back((exe.parent_path() / "../share/talus/talus_plot.py").lexically_normal().string());
  places.push_back(std::string(TALUS_SOURCE_DIR) + "/tools/talus_plot.py");
  for (const auto& p : places)
    if (std::filesystem::exists(p)) return p;
  return "";
}

// The largest interpenetration measured from the positions since the energy reference
// (the release of a column), in units of the smallest diameter; past run/overlap_report,
// where it was, in summary.json and in the log.
void summarise_overlap(Simulation& sim) {
  auto& s = sim.out.summary();
  const double d = sim.engine.disks.n > 0 ? 2 * sim.engine.r_min : 0.0;
  const double rel = d > 0 ? sim.overlap.since / d : 0.0, limit = sim.deck.num("run/overlap_report");
  const bool exceeded = limit > 0 && rel > limit;
  s.set("overlap.max", sim.overlap.since);
  s.set("overlap.max_over_d", rel);
  s.set("overlap.report_over_d", limit);
  s.set("overlap.exceeded", exceeded ? 1.0 : 0.0);
  if (!exceeded) return;
  const auto& at = sim.overlap.at;
  s.set("overlap.time", at.time);
  s.set("overlap.step", double(at.step));
  s.set("overlap.grain_a", double(at.a));
  s.set("overlap.grain_b", double(at.b));
  s.set_array("overlap.position", {at.x, at.y});
  std::ostringstream os;
  os.precision(4);
  os << "warning: interpenetration above run/overlap_report: the largest overlap measured from the positions is "
     << sim.overlap.since << " m = " << rel << " d (report above " << limit << " d), at t = " << at.time << " s (step "
     << at.step << "), between " << (at.a < 0 ? std::string("a wall") : "grain " + std::to_string(at.a))
     << " and grain " << at.b << " at (" << at.x << ", " << at.y << ") m";
  sim.out.log(os.str());
}

// The energy balance from the reference on; E_d below -1e-6 E_p(0) (energy injected by the
// scheme) is reported with its time, in summary.json and in the log.
void summarise_energy(Simulation& sim) {
  if (!sim.energy.has_e0) return;
  auto& s = sim.out.summary();
  const double rel = sim.energy.ep0 != 0 ? sim.energy.ed_min / std::fabs(sim.energy.ep0) : 0.0;
  s.set("energy.E0", sim.energy.e0);
  s.set("energy.Ep0", sim.energy.ep0);
  s.set("energy.Ed_final", sim.energy.ed_last);
  s.set("energy.Ed_min", sim.energy.ed_min);
  s.set("energy.Ed_min_over_Ep0", rel);
  s.set("energy.M0", sim.energy.m0);
  // Mass kept or removed, against the mass at the reference (0 when nothing is lost).
  s.set("removal.mass_balance", sim.energy.m0 > 0 ? (energies(sim.engine).mass + sim.removed_mass) / sim.energy.m0 - 1 : 0.0);
  const bool injected = rel < -1e-6;
  s.set("energy.injected", injected ? 1.0 : 0.0);
  if (!injected) return;
  s.set("energy.Ed_min_time", sim.energy.ed_min_time);
  std::ostringstream os;
  os.precision(4);
  os << "warning: energy injected: the dissipated energy E_d fell to " << sim.energy.ed_min << " J/m = " << rel
     << " E_p(0) at t = " << sim.energy.ed_min_time << " s (below -1e-6 E_p(0))";
  sim.out.log(os.str());
}

void summarise_engine(Simulation& sim) {
  auto& s = sim.out.summary();
  s.set("time", sim.time);
  s.set("steps", double(sim.step));
  s.set("grains", double(sim.engine.bodies.n));
  s.set("disks", double(sim.engine.disks.n));
  sim.for_each_total([&](const char*, const char* key, auto& v, bool) {
    if (key) s.set(key, double(v));
  });
  s.set("nscd.mean_iterations", sim.total_steps_solved ? double(sim.total_iterations) / sim.total_steps_solved : 0.0);
  const auto& tm = sim.engine.timers;
  s.set("nscd.detect_seconds", tm.detect);
  s.set("nscd.detections", double(tm.detections));
  s.set("nscd.solve_seconds", tm.solve);
  s.set("nscd.sweep_seconds", tm.sweep);
  s.set("nscd.contact_updates", tm.contact_updates);
  s.set("nscd.fused_launches", double(tm.fused_launches));
  s.set("nscd.fused_stalls", double(tm.fused_stalls));
  s.set("run.stepping_seconds", sim.stepping_seconds);
  s.set("run.steps_this_invocation", double(sim.steps_run));
  s.set("run.wall_seconds_total", sim.wall_total());
  auto e = energies(sim.engine);
  s.set("final.ep", e.ep);
  s.set("final.ek", e.ek());
  s.set("final.mass", e.mass);
  summarise_overlap(sim);
  summarise_energy(sim);
  s.set("state_hash", state_hash(sim.engine));
}

// --restart resumes a checkpoint: a missing or unreadable one is bad input, answered
// before anything is written (HDF5's own error stack is silenced for the probe), and so is
// a deck that changed since the checkpointed run, but for the keys that only say how long
// it runs and what it writes (run/*, column/max_time, column/sample_dir).
void check_restart(const std::string& dir, const Deck& deck) {
  const std::string held = dir + "/deck.yaml";
  if (std::filesystem::is_regular_file(held)) {
    std::ifstream in(held);
    std::stringstream text;
    text << in.rdbuf();
    const auto changes = deck_changes(text.str(), deck, [](const std::string& k) {
      return k.rfind("run/", 0) == 0 || k == "column/max_time" || k == "column/sample_dir";
    });
    if (!changes.empty()) {
      std::string list;
      for (size_t i = 0; i < changes.size() && i < 5; ++i) list += (i ? "; " : "") + changes[i];
      if (changes.size() > 5) list += "; and " + std::to_string(changes.size() - 5) + " more";
      throw DeckError("deck " + deck.file + ": --restart with a deck that changed since " + held + ": " + list +
                      " (only run/*, column/max_time and column/sample_dir may change; run without --restart to "
                      "start afresh)");
    }
  }
  const std::string p = dir + "/checkpoint.h5";
  if (!std::filesystem::is_regular_file(p))
    throw DeckError("--restart: no checkpoint " + p + " (run without --restart to start afresh)");
  H5E_auto2_t report = nullptr;
  void* report_data = nullptr;
  H5Eget_auto2(H5E_DEFAULT, &report, &report_data);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t f = H5Fopen(p.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  H5Eset_auto2(H5E_DEFAULT, report, report_data);
  if (f < 0)
    throw DeckError("--restart: " + p + " is not a readable HDF5 checkpoint (corrupt, truncated or not talus')");
  H5Fclose(f);
}

}  // namespace

int run_deck(const Deck& deck, const RunOptions& opt) {
  const int rank = run_rank();
  std::string dir = opt.out.empty() ? "out/" + deck.name : opt.out;
  if (opt.restart) check_restart(dir, deck);
  DirLock lock;
  std::string holder;
  int locked = rank != 0 || lock.acquire(dir, holder);
  MPI_Bcast(&locked, 1, MPI_INT, 0, run_comm());  // every rank of the run stops, not rank 0 alone
  if (!locked)
    throw DeckError("--out " + dir + ": another talus run (pid " + holder +
                    ") is writing there; wait for it or choose another --out");
  Output out(dir, rank == 0, opt.quiet);
  out.write("deck.yaml", deck_to_yaml(deck));
  std::istringstream banner(version_text());
  for (std::string line; std::getline(banner, line);) out.log(line);
  out.log("deck: " + deck.file + "  output: " + dir);
  for (const auto& w : unused_sections(deck)) {
    out.log("warning: " + w);
    if (rank == 0 && opt.quiet) std::cerr << "talus: warning: " << w << "\n";  // seen even when quiet
  }
  install_signal_handlers();
  built() = Built{};  // model.* counts this run's builders, not the process's (a sweep runs many)
  auto t0 = std::chrono::steady_clock::now();
  int rc = 0;
  const std::string kind = deck.text("scene/kind");
  out.summary().set("deck", deck.file);
  out.summary().set("scene", kind);
  if (kind == "fluid") {
    fluid::run_case(deck, out);
  } else {
    Simulation sim(deck, out);
    try {
      rc = kind == "bodies" ? run_bodies(sim, opt.restart) : run_column(sim, opt.restart);
    } catch (const BlowUp& e) {
      out.log(std::string("error: ") + e.what());
      if (rank == 0) std::cerr << "talus: error: " << e.what() << "\n";  // also when --quiet
      summarise_engine(sim);
      out.summary().set("status", "blow-up");
      out.flush();
      return 1;
    }
    summarise_engine(sim);
    if (rc == kExitInterrupted) out.summary().set("status", "interrupted");
  }
  report_built(out);
  double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.summary().set("wall_seconds", wall);
  if (!out.summary().has("run.wall_seconds_total")) out.summary().set("run.wall_seconds_total", wall);
  out.summary().set("run.threads", double(exec_t().concurrency()));
  out.summary().set("run.ranks", double(run_size()));
  if (!out.summary().has("status")) out.summary().set("status", "done");
  out.log("loop time " + std::to_string(wall) + " s");
  out.flush();
  if (rc == 0 && deck.flag("run/plot") && rank == 0) rc = run_plot(dir);
  return rc;
}

int run_plot(const std::string& dir) {
  std::string script = plot_script();
  if (script.empty()) throw std::runtime_error("tools/talus_plot.py not found");
  if (!std::filesystem::exists(dir + "/series.csv"))
    throw DeckError("plot: " + dir + " has no series.csv (not a talus run folder)");
  // Debian's matplotlib lives under /usr/bin/python3, which may not be first on PATH.
  std::string py = std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  std::string cmd = py + " '" + script + "' '" + dir + "'";
  int rc = std::system(cmd.c_str());
  return rc == 0 ? 0 : 1;
}

}  // namespace talus

// The column's stages, run in order from the one a run starts in: each has an entry
// action (every time it runs, a resume inside it included), an end condition with a time
// limit, and an exit action once either is reached (not when interrupted).
#include <cmath>
#include <filesystem>
#include <iterator>
#include <memory>
#include <sstream>

#include "coupling/immersed_stepper.hpp"
#include "io/h5.hpp"
#include "scenes/column/column.hpp"

namespace talus {

namespace {

// --- end conditions

// At rest as the packing sees it: E_k/(M g d) below column/settle_ke, or (column/settle_drop)
// the mean height stopped moving over a whole column/settle_window. The window's start is a
// stage mark, so a restart ends the stage at the same step.
bool settled(ColumnRun& run) {
  Simulation& sim = run.sim;
  auto& m = sim.stage_marks;
  if (sim.time - m[kStageStart] <= 0.05) return false;
  const double d = run.col.d, ke = relative_ke(sim.engine, d);
  if (ke < sim.deck.num("column/settle_ke")) return true;
  const double drop = sim.deck.num("column/settle_drop") * d, window = sim.deck.num("column/settle_window");
  if (drop <= 0) return false;
  const double z = mean_height(sim.engine);
  if (m[kWindowStart] <= m[kStageStart]) {  // the first window of this stage
    m[kWindowStart] = sim.time;
    m[kWindowHeight] = z;
    return false;
  }
  if (sim.time - m[kWindowStart] < window - 1e-12) return false;
  const bool still = ke < 1e-2 && std::fabs(z - m[kWindowHeight]) < drop;
  m[kWindowStart] = sim.time;
  m[kWindowHeight] = z;
  return still;
}
double settle_limit(const ColumnRun& run) {
  return run.sim.stage_marks[kStageStart] + run.sim.deck.num("column/settle_max_time");
}

// The collapse is over: past tau, E_k/(M g d) below column/rest_ke.
bool at_rest(ColumnRun& run) {
  Simulation& sim = run.sim;
  return sim.time - sim.stage_marks[kRelease] > run.tau &&
         relative_ke(sim.engine, run.col.d) < sim.deck.num("column/rest_ke");
}
double collapse_limit(const ColumnRun& run) {
  return run.sim.stage_marks[kRelease] + run.sim.deck.num("column/max_time");
}

// --- entry and exit actions

// A stage stopped by its time limit this far above rest is still moving, not jittering
// (the solver's jitter keeps a paper-scale packing at 1e-4 to 5e-4, docs/numerics.md).
constexpr double kStillMoving = 1e-2;

// What a settling stage cost, in the log; a warning if it ended on its time limit while the
// packing was still moving (the sample would be released before it came to rest).
void report_settled(const ColumnRun& run) {
  const Simulation& sim = run.sim;
  const double ke = relative_ke(sim.engine, run.col.d);
  std::ostringstream os;
  os << sim.stage_name << " ended at t = " << sim.time << " s, E_k/(M g d) = " << ke
     << " (" << sim.step - run.steps0 << " steps, " << sim.total_steps_solved - run.solves0 << " sub-steps, "
     << sim.total_iterations - run.iterations0 << " iterations, " << sim.stepping_seconds - run.wall0 << " s)";
  sim.out.log(os.str());
  if (ke >= kStillMoving && sim.time >= settle_limit(run) - 0.5 * sim.dt) {
    std::ostringstream w;
    w << "warning: " << sim.stage_name << " reached column/settle_max_time (" << sim.deck.num("column/settle_max_time")
      << " s) still moving: E_k/(M g d) = " << ke << " (at rest below column/settle_ke = "
      << sim.deck.num("column/settle_ke") << "); the sample is not at rest (raise column/settle_max_time, or column/preparation_damping if "
         "E_k stops falling: a tall frictionless packing rings)";
    sim.out.log(w.str());
  }
}

void enter_deposit(ColumnRun& run, bool) {
  run.sim.out.log("deposit: " + std::to_string(run.col.grains.size()) + " artificial disks of the grains' lengths");
}
// The grains replace the deposit's disks, in the preparation's friction.
void leave_deposit(ColumnRun& run) {
  report_settled(run);
  Engine& e = run.sim.engine;
  e.build(replace_by_grains(run.sim.deck, run.col, host_state(e)), box(run.col));
  const double mu_prep = run.sim.deck.num("column/preparation_friction");
  e.set_friction(mu_prep, mu_prep);
}

void enter_settle_frozen(ColumnRun& run, bool) { run.sim.engine.set_rotation_frozen(true); }
void leave_settle_frozen(ColumnRun& run) {
  report_settled(run);
  run.sim.engine.set_rotation_frozen(false);
}

void leave_settle_free(ColumnRun& run) {
  report_settled(run);
  if (run.sim.deck.flag("column/reuse_sample") && run.sim.out.writer()) save_sample(run.sample_path, run.sim.engine);
}

// Sweeps allowed to the overlap projection of the released column: a compressed pile
// of H/d layers needs of the order of (H/d)^2 (a position change travels a layer a sweep).
constexpr int kReliefSweeps = 100000;

// The release: the column measured (H0, porosity) and saved as the run's sample.h5, the
// collapse's settings back, the gate (and with column/open_end the far wall) removed, the
// sample's overlaps relieved (with the projection on), the fluid coupled, the energy
// reference taken; the released column is the reference of "moving" grains.

void release(ColumnRun& run) {
  Simulation& sim = run.sim;
  const Column& col = run.col;
  // A run that made its sample and one that loaded it from the cache release the same state
  // (load_sample_state); the collapse's series rows count from here and start without the
  // last preparation step's figures, so neither the rows nor the end of the collapse depend
  // on which of the two it was.
  sim.last = StepStats{};
  sim.stage_marks[kReleaseStep] = double(sim.step);
  sim.row_phase = sim.step;
  auto s0 = host_state(sim.engine);
  auto top = profile(s0, col.L0, std::max(4, int(col.L0 / col.mean_length)));  // mean top height over L0
  double H0 = 0;
  for (double h : top) H0 += h / top.size();
  double solid = 0;
  for (double r : s0.dr) solid += M_PI * r * r;
  sim.stage_marks[kH0] = H0;
  sim.stage_marks[kPorosity] = 1.0 - solid / (col.L0 * H0);
  if (sim.out.writer()) save_sample(sim.out.path("sample.h5"), sim.engine);
  sim.out.summary().set("sample.state_hash", state_hash(sim.engine));
  sim.engine.settings = run.collapse_settings;
  sim.dt = run.collapse_dt;
  sim.engine.set_friction(sim.engine.settings.mu_grain, sim.engine.settings.mu_wall);
  sim.engine.set_segment_active(kGate, false);
  if (sim.deck.flag("column/open_end")) sim.engine.set_segment_active(kFloorEnd, false);
  // The sample is made without the overlap projection (its key does not hold it): with it
  // on, the collapse starts within its allowance, and the energy reference below is taken
  // after the shift, so lifting a compressed pile is not counted as energy injected.
  const auto relief = sim.engine.relieve_overlaps(kReliefSweeps);
  if (sim.engine.settings.overlap_projection > 0) {
    sim.out.summary().set("release.overlap_before", relief.before);
    sim.out.summary().set("release.overlap_after", relief.after);
    sim.out.summary().set("release.relieved_contacts", relief.contacts);
    sim.out.summary().set("release.relief_sweeps", relief.sweeps);
  }
  if (relief.contacts > 0)
    sim.out.log("release: the overlap projection pushed " + std::to_string(relief.contacts) +
                " contacts back to its allowance in " + std::to_string(relief.sweeps) + " sweeps (largest overlap " +
                std::to_string(relief.before / col.d) + " d -> " + std::to_string(relief.after / col.d) + " d)");
  sim.stage_marks[kRelease] = sim.time;
  sim.stage_marks[kStageStart] = sim.time;
  if (sim.deck.has("fluid")) {
    couple_fluid(run, sim.step);
    // The sample's impulses hold its dry weight, the grains in water weigh g*/g of it.
    // Warm-started with the dry ones, the first solves stopped at their first check and
    // pushed the pile up (E_p +5e-4 J/m in 3 ms at a = 0.125, docs/coupling.md).
    sim.engine.scale_warm_start(sim.ep_scale);
  }
  sim.energy_reference();
  sim.out.log("release at t = " + std::to_string(sim.time) + " s: " + std::to_string(s0.bx.size()) + " grains, H0 = " +
              std::to_string(H0) + " m, porosity " + std::to_string(sim.stage_marks[kPorosity]));
  sim.start();
  run.x_release = s0.bx;
  run.y_release = s0.by;
}

// A checkpoint of the collapse was written after the release (the release itself writes
// none): the fluid comes back from it, the released column from the run's sample.h5.
void resume_collapse(ColumnRun& run) {
  Simulation& sim = run.sim;
  sim.row_phase = long(sim.stage_marks[kReleaseStep]);  // 0 in checkpoints from before it
  if (sim.deck.has("fluid")) {
    h5::File f(sim.out.path("checkpoint.h5"), false);
    if (!ImmersedFluid::in_checkpoint(f))  // written before the fluid was checkpointed
      throw DeckError("--restart: " + sim.out.path("checkpoint.h5") +
                      " is of an immersed collapse but holds no fluid state (an older talus): rerun the deck");
    couple_fluid(run, 0);
    run.fluid->restore(f);
  }
  if (!std::filesystem::exists(sim.out.path("sample.h5")))
    throw std::runtime_error("restart in the collapse needs " + sim.out.path("sample.h5") +
                             " (the released column, written at the release): rerun the deck");
  // The released centres are the sample's specs themselves: no second engine is built.
  run.x_release.clear();
  run.y_release.clear();
  for (const BodySpec& b : load_sample(sim.out.path("sample.h5"), sim.deck.num("physics/density"))) {
    run.x_release.push_back(b.x);
    run.y_release.push_back(b.y);
  }
}

void enter_collapse(ColumnRun& run, bool resumed) {
  Simulation& sim = run.sim;
  if (resumed)
    resume_collapse(run);
  else
    release(run);
  // Reduced gravity g* = g (rho - rho_f) / rho: buoyancy slows an immersed column.
  const double g = std::hypot(sim.engine.settings.gx, sim.engine.settings.gy);
  const double rho = sim.deck.num("physics/density");
  run.g_star = run.fluid ? g * (rho - run.fluid->density()) / rho : g;
  run.tau = std::sqrt(2 * sim.stage_marks[kH0] / run.g_star);
  if (sim.deck.flag("column/open_end")) {
    auto dry = std::make_unique<DryStepper>();
    dry->remove_fallen = [&run] { remove_fallen(run.sim, -2 * run.col.mean_length, run.x_release, run.y_release); };
    sim.set_stepper(std::move(dry));
  }
}
void leave_collapse(ColumnRun& run) {
  Simulation& sim = run.sim;
  sim.write_series_row();
  const Runout ro = summarise_collapse(run);
  sim.write_snapshots();
  const double L0 = run.col.L0, t_f = sim.time - sim.stage_marks[kRelease];
  sim.out.log("collapse: Lf = " + std::to_string(ro.Lf) + " m, (Lf-L0)/L0 = " + std::to_string((ro.Lf - L0) / L0) +
              ", Hf/H0 = " + std::to_string(ro.Hf / sim.stage_marks[kH0]) + ", t_f/tau = " + std::to_string(t_f / run.tau));
}

struct ColumnStage {
  const char* name;
  void (*enter)(ColumnRun&, bool resumed);  // `resumed`: from a checkpoint inside the stage
  bool (*done)(ColumnRun&);                 // the end condition, asked at every series row
  double (*limit)(const ColumnRun&);        // the time at which the stage ends anyway
  void (*leave)(ColumnRun&);
};

// Simulation::stage is the index in this table: checkpoints and the series' stage column
// store it, so the order is part of their format.
const ColumnStage kStages[] = {
    {"deposit", enter_deposit, settled, settle_limit, leave_deposit},
    {"settle_frozen", enter_settle_frozen, settled, settle_limit, leave_settle_frozen},
    {"settle_free", nullptr, settled, settle_limit, leave_settle_free},
    {"collapse", enter_collapse, at_rest, collapse_limit, leave_collapse},
};

}  // namespace

int stage_index(const std::string& name) {
  for (size_t i = 0; i < std::size(kStages); ++i)
    if (name == kStages[i].name) return int(i);
  throw std::logic_error("column: no stage " + name);
}

int run_stages(ColumnRun& run, bool resumed) {
  Simulation& sim = run.sim;
  const int first = sim.stage;
  for (int i = first; i < int(std::size(kStages)); ++i) {
    const ColumnStage& stage = kStages[i];
    if (i > first) sim.stage_marks[kStageStart] = sim.time;  // entered from the previous stage
    sim.stage = i;
    sim.stage_name = stage.name;
    if (stage.enter) stage.enter(run, resumed && i == first);
    run.steps0 = sim.step;
    run.solves0 = sim.total_steps_solved;
    run.iterations0 = sim.total_iterations;
    run.wall0 = sim.stepping_seconds;
    run.result = sim.advance(stage.limit(run), [&] { return stage.done(run); });
    if (run.result == Simulation::Result::Interrupted) return 3;
    stage.leave(run);
  }
  return 0;
}

void couple_fluid(ColumnRun& run, long release_step) {
  Simulation& sim = run.sim;
  auto stepper = std::make_unique<ImmersedStepper>(sim.deck, sim.out, run.col.floor_end, sim.stage_marks[kH0],
                                                   release_step);
  run.fluid = &stepper->fluid();
  sim.set_stepper(std::move(stepper));
  // The energy balance: in water E_p feels g* (buoyancy) and the fluid's kinetic energy
  // counts (the reference itself is taken at the release, or restored).
  const double rho = sim.deck.num("physics/density");
  sim.ep_scale = (rho - run.fluid->density()) / rho;
}

}  // namespace talus

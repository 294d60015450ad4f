// The column's run (run_column, at the end: its table of contents) and its stages: each has
// an entry action (every time it runs, a resume inside it included), an end condition with
// a time limit, and an exit action once either is reached (not when interrupted).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iterator>
#include <memory>
#include <sstream>

#include "core/exit_code.hpp"
#include "coupling/immersed_stepper.hpp"
#include "io/atomic.hpp"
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
// --- layers (column/layer_height)

int layers(const ColumnRun& run) { return layer_count(run.sim.deck, run.col); }
int layer(const ColumnRun& run) { return int(run.sim.stage_marks[kLayer]); }
// After its last layer a layered column settles freely as a whole (kLayer = layers).
bool whole_column(const ColumnRun& run) { return layers(run) > 1 && layer(run) >= layers(run); }
// Held fixed while a layer is made: the grains of the layers below the column/layers_free
// settled ones it lands on.
size_t fixed_end(const ColumnRun& run) {
  const int below = std::max(0, layer(run) - int(run.sim.deck.integer("column/layers_free")));
  return layer_begin(run.col, layers(run), below);
}

// column/layer_carry: every rebuild starts from the carried forces, not only the last.
bool carry_all(const ColumnRun& run) { return run.sim.deck.text("column/layer_carry") == "all"; }

// Out of the engine while a layer is made: the grains under the fixed layer below the free ones.
size_t park_end(const ColumnRun& run) {
  if (whole_column(run)) return 0;
  const int below = std::max(0, layer(run) - int(run.sim.deck.integer("column/layers_free")) - 1);
  return layer_begin(run.col, layers(run), below);
}

// The engine's bodies (the first is grain run.parked.size()) with the deck's density (a
// spec's is mass / area, not bit for bit), the grains before `fixed` held fixed at rest.
std::vector<BodySpec> settled_bodies(const ColumnRun& run, size_t fixed) {
  auto b = run.sim.engine.body_specs();
  const size_t offset = run.parked.size();
  for (size_t k = 0; k < b.size(); ++k) {
    b[k].density = run.sim.deck.num("physics/density");
    b[k].fixed = offset + k < fixed;
    if (b[k].fixed) b[k].vx = b[k].vy = b[k].omega = 0;
  }
  return b;
}

// The parked grains' positions, for a restart inside a layer: the file only grows, and a
// parked grain never moves, so a checkpoint takes the first park_end() of them.
std::string parked_path(const ColumnRun& run) { return run.sim.out.path("layers_parked.h5"); }
void save_parked(const ColumnRun& run) {
  if (!run.sim.out.writer()) return;
  std::vector<double> x, y, a;
  for (const BodySpec& b : run.parked) {
    x.push_back(b.x);
    y.push_back(b.y);
    a.push_back(b.angle);
  }
  h5::write_atomic(parked_path(run), [&](h5::File& f) {
    for (auto [name, v] : {std::pair<const char*, std::vector<double>*>{"x", &x}, {"y", &y}, {"angle", &a}})
      f.write(name, v->data(), {v->size()});
  });
}
// Moves the bodies before park_end() out of `bodies` (the engine's, from settled_bodies).
void park(ColumnRun& run, std::vector<BodySpec>& bodies) {
  const size_t offset = run.parked.size(), n = park_end(run) > offset ? park_end(run) - offset : 0;
  if (n == 0) return;
  for (size_t i = 0; i < n; ++i) run.parked.push_back(bodies[i]);
  bodies.erase(bodies.begin(), bodies.begin() + long(n));
  save_parked(run);
}

void rebuild(ColumnRun& run, const std::vector<BodySpec>& bodies) {
  Engine& e = run.sim.engine;
  e.build(bodies, box(run.col));
  const double mu_prep = run.sim.deck.num("column/preparation_friction");
  e.set_friction(mu_prep, mu_prep);
}
std::string layer_text(const ColumnRun& run) {
  if (run.sim.stage >= kCollapse) return "";
  if (whole_column(run)) return " (the whole column)";
  return layers(run) > 1 ? " (layer " + std::to_string(layer(run) + 1) + " of " + std::to_string(layers(run)) + ")" : "";
}

double settle_limit(const ColumnRun& run) {
  const Deck& deck = run.sim.deck;
  return run.sim.stage_marks[kStageStart] +
         deck.num(whole_column(run) ? "column/layer_final_settle" : "column/settle_max_time");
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
    const char* key = whole_column(run) ? "column/layer_final_settle" : "column/settle_max_time";
    w << "warning: " << sim.stage_name << " reached " << key << " (" << sim.deck.num(key)
      << " s) still moving: E_k/(M g d) = " << ke << " (at rest below column/settle_ke = "
      << sim.deck.num("column/settle_ke") << "); the sample is not at rest (raise " << key << ", or column/preparation_damping if "
         "E_k stops falling: a tall frictionless packing rings)";
    sim.out.log(w.str());
  }
}

// A layer after the first: its disks on a lattice standing on the settled layers, of which
// the top column/layers_free stay free, the one under them is held fixed and those under
// that one are parked out of the engine.
void enter_deposit(ColumnRun& run, bool resumed) {
  const Column& col = run.col;
  const int k = layer(run), n = layers(run);
  const size_t begin = layer_begin(col, n, k), end = layer_begin(col, n, k + 1);
  if (k > 0 && !resumed) {
    auto bodies = settled_bodies(run, fixed_end(run));
    // The free settled layers keep their orientation under the falling disks, as the
    // grains of a column made at once do (their rotation is frozen in all but the last stage).
    for (BodySpec& b : bodies) b.frozen = !b.fixed;
    auto contacts = layer_contacts(run, bodies.size());
    settle_layer_contacts(run, contacts, fixed_end(run));
    park(run, bodies);
    const HostState s = host_state(run.sim.engine);
    double top = 0;
    for (size_t i = 0; i < s.disk_y.size(); ++i) top = std::max(top, s.disk_y[i] + s.disk_r[i]);
    auto disks = lattice_rows(run.sim.deck, col, begin, end, top);
    bodies.insert(bodies.end(), disks.begin(), disks.end());
    rebuild(run, bodies);
    if (carry_all(run)) seed_layer_contacts(run, contacts, false);
  }
  run.sim.out.log("deposit" + layer_text(run) + ": " + std::to_string(end - begin) +
                  " artificial disks of the grains' lengths");
}
// The grains replace the deposit's disks, in the preparation's friction.
void leave_deposit(ColumnRun& run) {
  report_settled(run);
  const size_t offset = run.parked.size(), begin = layer_begin(run.col, layers(run), layer(run)) - offset;
  const auto contacts = carry_all(run) ? layer_contacts(run, begin) : std::vector<LayerContact>{};
  rebuild(run, replace_by_grains(run.sim.deck, run.col, settled_bodies(run, fixed_end(run)), begin, offset));
  if (carry_all(run)) seed_layer_contacts(run, contacts, false);
}

void enter_settle_frozen(ColumnRun& run, bool) { run.sim.engine.set_rotation_frozen(true); }
void leave_settle_frozen(ColumnRun& run) {
  report_settled(run);
  run.sim.engine.set_rotation_frozen(false);
}

// The whole column's, to a tighter tolerance: checked every iteration against the change of
// that iteration, the legacy solve stops after a few where the column is thousands of
// disks high, and the column creeps into itself (docs/numerics.md, "In layers").
void enter_settle_free(ColumnRun& run, bool) {
  const double tol = run.sim.deck.num("column/layer_final_tol");
  if (whole_column(run) && tol > 0) run.sim.engine.settings.tol = tol;
}
// A layer's: the next one is deposited on it, or the whole column settles.
void leave_settle_free(ColumnRun& run) {
  report_settled(run);
  if (layers(run) > 1 && !whole_column(run)) return;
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
  for (double r : s0.disk_r) solid += M_PI * r * r;
  sim.stage_marks[kH0] = H0;
  sim.stage_marks[kPorosity] = 1.0 - solid / (col.L0 * H0);
  if (sim.out.writer()) {
    save_sample(sim.out.path("sample.h5"), sim.engine);
    std::filesystem::remove(parked_path(run));  // a layered preparation's, no more needed
    std::filesystem::remove(layer_contacts_path(run));
  }
  sim.out.summary().set("sample.state_hash", state_hash(sim.engine));
  sim.out.summary().set("sample.layers", layers(run));
  // The grains' order <cos 2 theta> (0 isotropic, 1 all horizontal), and what making the
  // sample cost in this invocation (0 when it came from the cache).
  double order = 0;
  for (double t : s0.body_angle) order += std::cos(2 * t) / double(std::max<size_t>(1, s0.body_angle.size()));
  sim.out.summary().set("sample.order", order);
  sim.out.summary().set("sample.stepping_seconds", sim.stepping_seconds);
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
  install_collapse_stepper(run, sim.step);
  if (run.fluid) {
    // The sample's impulses hold its dry weight, the grains in water weigh g*/g of it.
    // Warm-started with the dry ones, the first solves stopped at their first check and
    // pushed the pile up (E_p +5e-4 J/m in 3 ms at a = 0.125, docs/coupling.md).
    sim.engine.scale_warm_start(sim.energy.scale);
  }
  sim.energy_reference();
  sim.out.log("release at t = " + std::to_string(sim.time) + " s: " + std::to_string(s0.body_x.size()) + " grains, H0 = " +
              std::to_string(H0) + " m, porosity " + std::to_string(sim.stage_marks[kPorosity]));
  sim.start();
  run.x_release = s0.body_x;
  run.y_release = s0.body_y;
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
    install_collapse_stepper(run, 0);
    run.fluid->restore(f);
  } else {
    install_collapse_stepper(run, 0);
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

struct StageActions {
  const char* name;
  void (*enter)(ColumnRun&, bool resumed);  // `resumed`: from a checkpoint inside the stage
  bool (*done)(ColumnRun&);                 // the end condition, asked at every series row
  double (*limit)(const ColumnRun&);        // the time at which the stage ends anyway
  void (*leave)(ColumnRun&);
};

// By ColumnStage, the index Simulation::stage holds: checkpoints and the series' stage column
// store it, so the order is part of their format.
const StageActions kStages[] = {
    {"deposit", enter_deposit, settled, settle_limit, leave_deposit},
    {"settle_frozen", enter_settle_frozen, settled, settle_limit, leave_settle_frozen},
    {"settle_free", enter_settle_free, settled, settle_limit, leave_settle_free},
    {"collapse", enter_collapse, at_rest, collapse_limit, leave_collapse},
};
static_assert(std::size(kStages) == kStageCount);

// The stages one invocation runs, from the one it starts in (sim.stage, resumed from a
// checkpoint inside it or entered afresh); those before it in its layer were done before.
class Stages {
 public:
  Stages(ColumnRun& run, bool resumed) : run_(run), from_(run.sim.stage), inside_(resumed) {}
  // Runs stage s from its entry to its exit action; false when a signal interrupted it.
  bool run(ColumnStage s) {
    if (s < from_) return true;
    Simulation& sim = run_.sim;
    const StageActions& stage = kStages[s];
    // The first stage run keeps its start (the fresh deposit's, the release's, or the checkpoint's).
    if (!first_) sim.stage_marks[kStageStart] = sim.time;
    sim.stage = s;
    sim.stage_name = stage.name + layer_text(run_);  // "deposit (layer 2 of 32)"
    stage.enter(run_, inside_);
    from_ = kDeposit;
    first_ = inside_ = false;
    run_.steps0 = sim.step;
    run_.solves0 = sim.total_steps_solved;
    run_.iterations0 = sim.total_iterations;
    run_.wall0 = sim.stepping_seconds;
    run_.result = sim.advance(stage.limit(run_), [&] { return stage.done(run_); });
    if (run_.result == Simulation::Result::Interrupted) return false;
    stage.leave(run_);
    return true;
  }

 private:
  ColumnRun& run_;
  int from_;
  bool inside_, first_ = true;
};

// A layered preparation's next layer; after its last, the whole column, none held fixed, its
// contacts from their last forces times the growth of the mass above them.
void next_layer(ColumnRun& run) {
  Simulation& sim = run.sim;
  sim.stage_marks[kLayer] += 1;
  if (!whole_column(run)) return;
  auto bodies = run.parked;
  for (BodySpec& b : bodies) b.fixed = false;
  auto above = settled_bodies(run, 0);
  auto contacts = layer_contacts(run, above.size());
  contacts.insert(contacts.end(), run.settled_contacts.begin(), run.settled_contacts.end());
  bodies.insert(bodies.end(), above.begin(), above.end());
  run.parked.clear();
  run.settled_contacts.clear();
  rebuild(run, bodies);
  seed_layer_contacts(run, contacts, true);
  sim.out.log("settle_free (the whole column): none held fixed; " + std::to_string(sim.engine.last_solve.n) +
              " contacts start from their last forces times the growth of the mass above them");
}

}  // namespace

void load_parked(ColumnRun& run) {
  run.parked.clear();
  run.settled_contacts.clear();
  if (layers(run) > 1 && !whole_column(run)) load_layer_contacts(run, fixed_end(run));
  const size_t n = layers(run) > 1 ? park_end(run) : 0;
  if (n == 0) return;
  if (!std::filesystem::exists(parked_path(run)))
    throw std::runtime_error("restart in layer " + std::to_string(layer(run) + 1) + " needs " + parked_path(run) +
                             " (the layers below it): rerun the deck");
  h5::File f(parked_path(run), false);
  std::vector<double> x(f.dims("x")[0]), y(x.size()), a(x.size());
  if (x.size() < n) throw std::runtime_error(parked_path(run) + " holds fewer grains than the checkpoint's layer: rerun the deck");
  f.read("x", x.data());
  f.read("y", y.data());
  f.read("angle", a.data());
  for (size_t k = 0; k < n; ++k) {
    run.parked.push_back(settled_grain(run.sim.deck, run.col, k, x[k], y[k], a[k]));
    run.parked.back().fixed = true;
  }
}

int run_column(Simulation& sim, bool restart) {
  ColumnRun run(sim, draw_column(sim.deck));
  run.sample_path = sim.deck.text("column/sample_dir") + "/sample_" + sample_key(sim.deck) + ".h5";
  if (sim.stage_marks.size() < kStageMarks) sim.stage_marks.resize(kStageMarks, 0.0);
  // The series hook and the stepper point into this run: reset on every way out of it.
  struct Reset {
    Simulation& s;
    ~Reset() {
      s.extra_values = nullptr;
      s.set_stepper(std::make_unique<DryStepper>());
    }
  } reset{sim};
  record_column_series(run);
  // Start: from a checkpoint, the cached sample (at the collapse) or a fresh deposit. The
  // sample is made in its own settings, and the release puts the collapse's back.
  const bool resumed = start_column(run, restart);
  if (!(resumed && sim.stage == kCollapse)) use_preparation_settings(run);
  Stages stages(run, resumed);
  if (sim.stage < kCollapse) {
    // The sample: for each layer (one unless column/layer_height), deposit, settle with
    // rotation frozen, settle free; then the whole column settles.
    if (resumed) load_parked(run);
    while (!whole_column(run)) {
      if (!stages.run(kDeposit) || !stages.run(kSettleFrozen) || !stages.run(kSettleFree)) return kExitInterrupted;
      if (layers(run) == 1) break;
      next_layer(run);
    }
    if (whole_column(run) && !stages.run(kSettleFree)) return kExitInterrupted;
  }
  // The release and the collapse to rest.
  return stages.run(kCollapse) ? kExitOk : kExitInterrupted;
}

void install_collapse_stepper(ColumnRun& run, long release_step) {
  Simulation& sim = run.sim;
  if (sim.deck.flag("column/open_end")) {
    auto dry = std::make_unique<DryStepper>();
    dry->remove_fallen = [&run] { remove_fallen(run.sim, -2 * run.col.mean_length, run.x_release, run.y_release); };
    sim.set_stepper(std::move(dry));
  }
  if (!sim.deck.has("fluid")) return;
  auto stepper = std::make_unique<ImmersedStepper>(sim.deck, sim.out, run.col.floor_end, sim.stage_marks[kH0],
                                                   release_step);
  run.fluid = &stepper->fluid();
  sim.set_stepper(std::move(stepper));
  // The energy balance: in water E_p feels g* (buoyancy) and the fluid's kinetic energy
  // counts (the reference itself is taken at the release, or restored).
  const double rho = sim.deck.num("physics/density");
  sim.energy.scale = (rho - run.fluid->density()) / rho;
}

}  // namespace talus

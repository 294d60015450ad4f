// scene/kind: column — the paper's sample generation and collapse as stages:
// deposit artificial disks -> replace by grains -> settle (rotation frozen) ->
// settle (free) -> release the gate -> collapse until rest. Samples are saved and
// reused, so dry and immersed runs start from identical columns.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <random>
#include <sstream>

#include "sim/diagnostics.hpp"
#include "coupling/immersed.hpp"
#include "io/h5.hpp"
#include "sim/diagnostics.hpp"
#include "app/run.hpp"
#include "sim/simulation.hpp"

namespace talus {

double column_floor_end(const Deck& deck) {
  const double L0 = deck.num("column/width"), a = deck.num("column/aspect_ratio");
  const double fl = deck.num("column/floor_length");
  return L0 + (fl > 0 ? fl : L0 * (2.0 + 3.0 * a));
}

namespace {

constexpr double kDeg = M_PI / 180.0;
enum Stage { kDeposit = 0, kSettleFrozen = 1, kSettleFree = 2, kCollapse = 3 };

struct GrainDraw {
  int disks;
  double diameter;
  double angle;
};

struct Column {
  double L0 = 0, H0_target = 0, d = 0, floor_end = 0, wall_top = 0;
  double mean_length = 0;
  std::vector<GrainDraw> grains;
};

// Uniform double in [0, 1) from the raw 64-bit engine: the same on every platform.
double uniform(std::mt19937_64& rng) { return double(rng() >> 11) * 0x1.0p-53; }

Column draw_column(const Deck& deck) {
  Column c;
  c.L0 = deck.num("column/width");
  c.H0_target = deck.num("column/aspect_ratio") * c.L0;
  c.d = deck.num("column/disk_diameter");
  std::mt19937_64 rng(deck.integer("run/seed"));
  const double poly = deck.num("column/polydispersity"), f4 = deck.num("column/four_disk_fraction");
  const bool random = deck.text("column/orientation") == "random";
  const double th0 = deck.num("column/theta0"), spread = deck.num("column/theta_spread");
  // Enough grains for the target height at the paper's porosity (0.237).
  const double solid = (1.0 - 0.237) * c.L0 * c.H0_target;
  double area = 0, length = 0;
  while (area < solid) {
    GrainDraw g;
    g.disks = uniform(rng) < f4 ? 4 : 3;
    g.diameter = c.d * (1.0 + poly * uniform(rng));
    double u = uniform(rng);
    g.angle = random ? 2 * M_PI * u : (th0 + spread * (u - 0.5)) * kDeg;
    area += g.disks * M_PI * 0.25 * g.diameter * g.diameter;
    length += g.disks * g.diameter;
    c.grains.push_back(g);
  }
  c.mean_length = length / c.grains.size();
  c.floor_end = column_floor_end(deck);
  return c;
}

// Artificial disks (diameter = grain length) on a loose lattice above the floor.
std::vector<BodySpec> lattice_of_disks(const Deck& deck, Column& col) {
  std::mt19937_64 rng(deck.integer("run/seed") + 7777);
  double lmax = 0;
  for (const auto& g : col.grains) lmax = std::max(lmax, g.disks * g.diameter);
  const double s = 1.05 * lmax;
  const int ncols = std::max(1, int(col.L0 / s));
  const double pitch = col.L0 / ncols;
  std::vector<BodySpec> out;
  for (size_t i = 0; i < col.grains.size(); ++i) {
    BodySpec b;
    const auto& g = col.grains[i];
    b.radii = {0.5 * g.disks * g.diameter};
    int row = int(i) / ncols, cc = int(i) % ncols;
    b.x = (cc + 0.5) * pitch + 0.5 * (pitch - 2 * b.radii[0]) * (uniform(rng) - 0.5);
    b.y = 0.5 * s + row * s;
    b.density = deck.num("physics/density");
    out.push_back(b);
  }
  col.wall_top = out.empty() ? col.L0 : out.back().y + s;
  return out;
}

std::vector<SegmentSpec> box(const Column& c) {
  return {{0.0, 0.0, c.floor_end, 0.0, 1, false},               // floor
          {0.0, 0.0, 0.0, c.wall_top, 1, false},                // left wall
          {c.L0, 0.0, c.L0, c.wall_top, 1, true},               // gate (right wall)
          {c.floor_end, 0.0, c.floor_end, c.wall_top, 1, false}};  // end of the floor
}

std::vector<BodySpec> replace_by_grains(const Deck& deck, const Column& col, const HostState& s) {
  std::vector<BodySpec> out;
  for (size_t k = 0; k < col.grains.size(); ++k) {
    const auto& g = col.grains[k];
    BodySpec b;
    b.radii.assign(g.disks, 0.5 * g.diameter);
    b.x = s.bx[k];
    b.y = s.by[k];
    b.angle = g.angle;
    b.density = deck.num("physics/density");
    b.frozen = true;
    out.push_back(b);
  }
  return out;
}

// The value a key has while the sample is made: the step and the tolerance of the
// preparation are nscd/dt and nscd/tol unless column/preparation_dt and _tol are set, so
// both spellings of one preparation share a sample (and samples cached before, with the
// preparation keys at 0, keep their names).
double prep_value(const Deck& deck, const std::string& k) {
  for (const char* key : {"dt", "tol"}) {
    const std::string prep = std::string("column/preparation_") + key, collapse = std::string("nscd/") + key;
    if (k == prep) return 0.0;
    if (k == collapse && deck.num(prep) > 0) return deck.num(prep);
  }
  return deck.num(k);
}

std::string sample_key(const Deck& deck) {
  std::ostringstream os;
  os.precision(17);
  for (const char* k : {"column/width", "column/aspect_ratio", "column/disk_diameter", "column/polydispersity",
                        "column/four_disk_fraction", "column/theta0", "column/theta_spread", "column/settle_ke",
                        "column/settle_max_time", "column/settle_drop", "column/settle_window", "column/floor_length", "column/preparation_friction", "column/preparation_dt", "column/preparation_substep_fraction",
                        "column/preparation_alert", "column/preparation_tol", "physics/density", "physics/friction_grain",
                        "physics/friction_wall", "nscd/dt", "nscd/tol", "nscd/alert", "nscd/substep_fraction"})
    os << prep_value(deck, k) << ";";
  os << deck.text("column/orientation") << ";" << deck.integer("run/seed") << ";" << deck.text("nscd/solver") << ";"
     << deck.integer("nscd/max_iterations") << ";" << deck.array("physics/gravity")[1];
  // Solver options change the trajectory of the preparation, hence the sample.
  os << ";" << deck.text("column/preparation_solver");
  if (deck.text("column/preparation_solver") == "nscd")
    os << ";" << deck.num("nscd/omega") << ";" << deck.num("nscd/active_fraction") << ";" << deck.integer("nscd/check_every")
     << ";" << deck.integer("nscd/max_splits") << ";" << deck.flag("nscd/alternate_order") << ";"
     << deck.flag("nscd/active_set") << ";" << deck.flag("nscd/stagnation_exit") << ";" << deck.flag("nscd/cycle_exit") << ";"
     << deck.flag("nscd/incremental_colours") << ";" << deck.integer("nscd/alternate_after");
  // Older keys stay as they were: the projection enters only when on.
  if (deck.text("column/preparation_solver") == "nscd" && deck.num("nscd/overlap_projection") > 0)
    os << ";proj" << deck.num("nscd/overlap_projection") << ";" << deck.integer("nscd/projection_sweeps");
  // nscd/fused_sweep is left out: it gives the same result bit for bit.
  // FNV-1a: a stable name for the sample file.
  unsigned long long h = 1469598103934665603ull;
  for (char ch : os.str()) h = (h ^ (unsigned char)ch) * 1099511628211ull;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%016llx", h);
  return buf;
}

void save_sample(const std::string& path, const Engine& e) {
  h5::write_atomic(path, [&](h5::File& f) {
    f.write_view("q", e.bodies.q, e.bodies.n);
    f.write_view("disk_begin", e.bodies.disk_begin, e.bodies.n + 1);
    f.write_view("radius", e.disks.radius, e.disks.n);
  });
}

std::vector<BodySpec> load_sample(const std::string& path, double density) {
  h5::File f(path, false);
  auto q = f.read_view<vec3_v>("q", "q");
  auto begin = f.read_view<int_v>("disk_begin", "begin");
  auto r = f.read_view<real_v>("radius", "radius");
  auto hq = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), q);
  auto hb = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), begin);
  auto hr = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), r);
  std::vector<BodySpec> out;
  for (size_t k = 0; k + 1 < hb.extent(0); ++k) {
    BodySpec b;
    for (int i = hb(k); i < hb(k + 1); ++i) b.radii.push_back(hr(i));
    b.x = hq(k, 0);
    b.y = hq(k, 1);
    b.angle = hq(k, 2);
    b.density = density;
    out.push_back(b);
  }
  return out;
}

// E_k / (M g d): the settling and rest criterion, independent of the scale.
double relative_ke(const Engine& e, double d) {
  auto en = energies(e);
  double g = std::hypot(e.settings.gx, e.settings.gy);
  return en.mass > 0 ? en.ek() / (en.mass * g * d) : 0.0;
}

// Mass-weighted mean height of the grain centres along gravity, E_p / (M g).
double mean_height(const Engine& e) {
  auto en = energies(e);
  double g = std::hypot(e.settings.gx, e.settings.gy);
  return en.mass > 0 ? en.ep / (en.mass * g) : 0.0;
}

}  // namespace

int run_column(Simulation& sim, bool restart) {
  const Deck& deck = sim.deck;
  Output& out = sim.out;
  Column col = draw_column(deck);
  const double d = col.d;
  const double settle_ke = deck.num("column/settle_ke"), settle_max = deck.num("column/settle_max_time");
  const std::string sample_path = deck.text("column/sample_dir") + "/sample_" + sample_key(deck) + ".h5";
  std::vector<char> moving_mask;
  std::vector<double> x_release, y_release;
  // stage_marks: [0] start of the current stage, [1] release time, [2] H0, [3] porosity,
  // [4] start of the current settling window and [5] the mean height then.
  if (sim.stage_marks.size() < 6) sim.stage_marks.resize(6, 0.0);

  const bool immersed = deck.has("fluid");
  std::unique_ptr<ImmersedFluid> fluid;  // built at the release
  // The hooks below point into this stage: cleared on every way out of it.
  struct ClearHooks {
    Simulation& s;
    ~ClearHooks() {
      s.before_step = nullptr;
      s.on_snapshot = nullptr;
      s.after_step = nullptr;
      s.extra_energy = nullptr;
      s.extra_values = nullptr;
      s.on_checkpoint = nullptr;
    }
  } clear_hooks{sim};
  sim.extra_columns = {"front", "height", "theta_star", "anisotropy", "moving"};
  if (immersed) sim.extra_columns.push_back("ekf");
  sim.extra_values = [&]() -> std::vector<double> {
    auto s = host_state(sim.engine);
    std::vector<char> mask(s.bx.size(), 0);
    int moving = 0;
    if (sim.stage == kCollapse && x_release.size() == s.bx.size())
      for (size_t k = 0; k < s.bx.size(); ++k)
        moving += mask[k] = std::hypot(s.bx[k] - x_release[k], s.by[k] - y_release[k]) > d;
    auto f = fabric(s, sim.stage == kCollapse ? mask : std::vector<char>(), 4);
    std::vector<double> row{front_position(s, col.mean_length), wall_height(s, col.mean_length), f.theta_star,
                            f.anisotropy, double(moving)};
    if (immersed) row.push_back(fluid ? fluid->kinetic_energy() : 0.0);
    return row;
  };
  const double drop = deck.num("column/settle_drop") * d, window = deck.num("column/settle_window");
  auto settled = [&]() {
    if (sim.time - sim.stage_marks[0] <= 0.05) return false;
    const double ke = relative_ke(sim.engine, d);
    if (ke < settle_ke) return true;
    if (drop <= 0) return false;
    // At rest as the packing sees it: the mean height stopped moving over a whole window.
    // The window's start is a stage mark, so a restart ends the stage at the same step.
    auto& m = sim.stage_marks;
    const double z = mean_height(sim.engine);
    if (m[4] <= m[0]) {  // the first window of this stage
      m[4] = sim.time;
      m[5] = z;
      return false;
    }
    if (sim.time - m[4] < window - 1e-12) return false;
    const bool still = ke < 1e-2 && std::fabs(z - m[5]) < drop;
    m[4] = sim.time;
    m[5] = z;
    return still;
  };
  auto settle = [&](int stage, const std::string& name) -> bool {
    sim.stage = stage;
    sim.stage_name = name;
    const double wall0 = sim.stepping_seconds;
    const long steps0 = sim.step, solves0 = sim.total_steps_solved, it0 = sim.total_iterations;
    auto r = sim.advance(sim.stage_marks[0] + settle_max, settled);
    if (r == Simulation::Result::Interrupted) return false;
    std::ostringstream os;
    os << name << " ended at t = " << sim.time << " s, E_k/(M g d) = " << relative_ke(sim.engine, d) << " ("
       << sim.step - steps0 << " steps, " << sim.total_steps_solved - solves0 << " sub-steps, "
       << sim.total_iterations - it0 << " iterations, " << sim.stepping_seconds - wall0 << " s)";
    out.log(os.str());
    return true;
  };

  bool resumed = false;
  bool have_sample = deck.flag("column/reuse_sample") && std::filesystem::exists(sample_path);
  if (restart) {
    // The body set differs between stages: rebuild the right one, then load the state.
    col.wall_top = 0;
    auto lattice = lattice_of_disks(deck, col);
    sim.engine.build(lattice, box(col));
    resumed = sim.restore();
    if (!resumed) out.log("no checkpoint in " + out.dir() + "; starting afresh");
  }
  if (!resumed && have_sample) {
    auto grains = load_sample(sample_path, deck.num("physics/density"));
    lattice_of_disks(deck, col);
    sim.engine.build(grains, box(col));
    sim.stage = kSettleFree + 1;
    out.log("reusing sample " + sample_path);
  } else if (!resumed) {
    if (deck.flag("column/reuse_sample")) out.log("making the sample (it will be cached as " + sample_path + ")");
    auto lattice = lattice_of_disks(deck, col);  // sets the wall height: before box()
    sim.engine.build(lattice, box(col));
    sim.stage = kDeposit;
    sim.stage_marks[0] = 0;
    sim.start();
  }
  // A checkpoint with the collapse stage was written after the release (the release
  // itself writes none): never release twice.
  const bool in_collapse = resumed && sim.stage == kCollapse;
  // The fluid steps with the grains from the release on, and goes into every checkpoint.
  auto couple = [&](long release_step) {
    fluid = std::make_unique<ImmersedFluid>(deck, out, col.floor_end, sim.stage_marks[2], release_step);
    sim.before_step = [&]() { fluid->before_step(sim.engine, sim.step); };
    sim.on_snapshot = [&]() { fluid->snapshot(sim.time); };
    sim.on_checkpoint = [&](h5::File* f) { fluid->save(f); };
    // The energy balance: in water E_p feels g* (buoyancy) and the fluid's kinetic
    // energy counts (the reference itself is taken at the release, or restored).
    sim.ep_scale = (deck.num("physics/density") - fluid->density()) / deck.num("physics/density");
    sim.extra_energy = [&]() { return fluid->kinetic_energy(); };
  };
  if (in_collapse && immersed) {
    h5::File f(out.path("checkpoint.h5"), false);
    if (!ImmersedFluid::in_checkpoint(f))  // written before the fluid was checkpointed
      throw DeckError("--restart: " + out.path("checkpoint.h5") +
                      " is of an immersed collapse but holds no fluid state (an older talus): rerun the deck");
    couple(0);
    fluid->restore(f);
  }
  // Samples are made with their own friction (dense packing), collapses with the physics one.
  const double mu_prep = deck.num("column/preparation_friction");
  if (!in_collapse) sim.engine.set_friction(mu_prep, mu_prep);
  // The sample may be made with its own sub-steps, alert distance and tolerance: the
  // collapse settings come back at the release.
  const EngineSettings collapse_settings = sim.engine.settings;
  const double collapse_dt = sim.dt;
  if (!in_collapse) {
    if (deck.num("column/preparation_dt") > 0) sim.dt = deck.num("column/preparation_dt");
    auto& es = sim.engine.settings;
    const double f = deck.num("column/preparation_substep_fraction"), al = deck.num("column/preparation_alert");
    const double tp = deck.num("column/preparation_tol");
    if (f > 0) es.substep_fraction = f;
    if (al > 0) es.alert = al;
    else if (f > 0) es.alert = std::max(es.alert, 2.5 * f);
    if (tp > 0) es.tol = tp;
    if (deck.text("column/preparation_solver") == "legacy") {
      // Measured: every option of the fast-flow solver, each alone, loosened the oriented
      // sample (porosity 0.199 -> 0.205-0.213) and let its brick wall fall (docs/validation.md).
      es.omega = 1;
      es.alternate_order = es.active_set = es.fused_sweep = es.incremental_colours = es.stagnation_exit = es.cycle_exit = false;
      es.check_every = 1;
      es.max_splits = 0;
      es.overlap_projection = 0;
    }
  }
  if (sim.stage == kDeposit) {
    out.log("deposit: " + std::to_string(col.grains.size()) + " artificial disks of the grains' lengths");
    if (!settle(kDeposit, "deposit")) return 3;
    auto s = host_state(sim.engine);
    auto grains = replace_by_grains(deck, col, s);
    sim.engine.build(grains, box(col));
    sim.engine.set_friction(mu_prep, mu_prep);
    sim.stage = kSettleFrozen;
    sim.stage_marks[0] = sim.time;
  }
  if (sim.stage == kSettleFrozen) {
    sim.engine.set_rotation_frozen(true);
    if (!settle(kSettleFrozen, "settle_frozen")) return 3;
    sim.engine.set_rotation_frozen(false);
    sim.stage = kSettleFree;
    sim.stage_marks[0] = sim.time;
  }
  if (sim.stage == kSettleFree) {
    if (!settle(kSettleFree, "settle_free")) return 3;
    if (deck.flag("column/reuse_sample") && out.writer()) save_sample(sample_path, sim.engine);
    sim.stage = kSettleFree + 1;
  }
  auto s0 = host_state(sim.engine);
  if (sim.stage == kSettleFree + 1 && !in_collapse) {
    // Measure the column: mean top height over the column width, porosity.
    auto top = profile(s0, col.L0, std::max(4, int(col.L0 / col.mean_length)));
    double H0 = 0;
    for (double h : top) H0 += h / top.size();
    double solid = 0;
    for (double r : s0.dr) solid += M_PI * r * r;
    sim.stage_marks[2] = H0;
    sim.stage_marks[3] = 1.0 - solid / (col.L0 * H0);
    if (out.writer()) save_sample(out.path("sample.h5"), sim.engine);  // the released column
    out.summary().set("sample.state_hash", state_hash(sim.engine));
    sim.engine.settings = collapse_settings;
    sim.dt = collapse_dt;
    sim.engine.set_friction(sim.engine.settings.mu_grain, sim.engine.settings.mu_wall);
    sim.engine.set_segment_active(2, false);  // release: remove the right wall
    if (deck.flag("column/open_end")) sim.engine.set_segment_active(3, false);  // and the far one
    sim.stage = kCollapse;
    sim.stage_marks[1] = sim.time;
    sim.stage_marks[0] = sim.time;
    if (immersed) couple(sim.step);
    sim.energy_reference();
    out.log("release at t = " + std::to_string(sim.time) + " s: " + std::to_string(s0.bx.size()) +
            " grains, H0 = " + std::to_string(H0) + " m, porosity " + std::to_string(sim.stage_marks[3]));
    sim.start();
  }
  const double t_release = sim.stage_marks[1], H0 = sim.stage_marks[2];
  const double g = std::hypot(sim.engine.settings.gx, sim.engine.settings.gy);
  // Reduced gravity g* = g (rho - rho_f) / rho: buoyancy slows an immersed column.
  const double rho = deck.num("physics/density");
  const double g_star = immersed ? g * (rho - fluid->density()) / rho : g;
  const double tau = std::sqrt(2 * H0 / g_star);
  // Reference positions for "moving grains": the released column, which a restart in
  // the collapse reads back from the run's sample.h5.
  auto ref = s0;
  if (in_collapse) {
    if (!std::filesystem::exists(out.path("sample.h5")))
      throw std::runtime_error("restart in the collapse needs " + out.path("sample.h5") +
                               " (the released column, written at the release): rerun the deck");
    Engine tmp(sim.engine.settings);
    tmp.build(load_sample(out.path("sample.h5"), deck.num("physics/density")), box(col));
    ref = host_state(tmp);
  }
  x_release = ref.bx;
  y_release = ref.by;
  sim.stage_name = "collapse";
  if (deck.flag("column/open_end"))
    sim.after_step = [&]() { remove_fallen(sim, -2 * col.mean_length, x_release, y_release); };
  const double rest_ke = deck.num("column/rest_ke");
  auto at_rest = [&]() { return sim.time - t_release > tau && relative_ke(sim.engine, d) < rest_ke; };
  auto r = sim.advance(t_release + deck.num("column/max_time"), at_rest);
  if (r == Simulation::Result::Interrupted) return 3;
  sim.write_series_row();

  // Final diagnostics from the series (front) and the final state.
  auto& sm = out.summary();
  const auto& ser = out.series();
  const auto& names = ser.names();
  auto col_of = [&](const std::string& n) { return size_t(std::find(names.begin(), names.end(), n) - names.begin()); };
  size_t ct = col_of("time"), cf = col_of("front"), cs = col_of("stage");
  std::vector<double> t, L;
  for (size_t i = 0; i < ser.rows(); ++i)
    if (ser.row_at(i)[cs] == kCollapse) {
      t.push_back(ser.row_at(i)[ct] - t_release);
      L.push_back(ser.row_at(i)[cf]);
    }
  auto fin = host_state(sim.engine);
  double Lf = front_position(fin, col.mean_length), Hf = wall_height(fin, col.mean_length);
  double t_r = t.empty() ? 0 : t.back(), t30 = -1, t70 = -1;
  for (size_t i = 0; i < t.size(); ++i) {
    if (L[i] >= Lf - 0.5 * d) {
      t_r = t[i];
      break;
    }
  }
  for (size_t i = 0; i < t.size(); ++i) {
    double frac = (L[i] - col.L0) / std::max(Lf - col.L0, 1e-300);
    if (t30 < 0 && frac >= 0.3) t30 = t[i];
    if (t70 < 0 && frac >= 0.7) t70 = t[i];
  }
  double U_fr = (t30 >= 0 && t70 > t30) ? 0.4 * (Lf - col.L0) / (t70 - t30) : 0.0;
  auto en = energies(sim.engine);
  std::vector<char> mask(fin.bx.size(), 0);
  for (size_t k = 0; k < fin.bx.size() && k < x_release.size(); ++k)
    mask[k] = std::hypot(fin.bx[k] - x_release[k], fin.by[k] - y_release[k]) > d;
  const int bins = deck.integer("column/fabric_bins");
  auto fab = fabric(fin, mask, bins);
  const int pbins = deck.integer("column/profile_bins");
  double x1 = std::max(Lf, col.L0) * 1.1;
  auto prof = profile(fin, x1, pbins);
  std::vector<double> px(pbins);
  for (int i = 0; i < pbins; ++i) px[i] = (i + 0.5) * x1 / pbins;
  sm.set("column.L0", col.L0);
  sm.set("column.H0", H0);
  sm.set("column.aspect_ratio", H0 / col.L0);
  sm.set("column.aspect_ratio_target", deck.num("column/aspect_ratio"));
  sm.set("column.tau", tau);
  sm.set("column.mean_grain_length", col.mean_length);
  sm.set("sample.porosity", sim.stage_marks[3]);
  sm.set("sample.grains", double(fin.bx.size() + sim.removed));
  sm.set("collapse.t_release", t_release);
  sm.set("collapse.Lf", Lf);
  sm.set("collapse.runout", (Lf - col.L0) / col.L0);
  sm.set("collapse.Hf", Hf);
  sm.set("collapse.Hf_over_H0", Hf / H0);
  sm.set("collapse.t_r", t_r);
  sm.set("collapse.t_r_over_tau", t_r / tau);
  sm.set("collapse.t_f", sim.time - t_release);
  sm.set("collapse.t_f_over_tau", (sim.time - t_release) / tau);
  sm.set("collapse.at_rest", r == Simulation::Result::Condition ? 1.0 : 0.0);
  sm.set("collapse.U_fr", U_fr);
  sm.set("collapse.Ek_fr", 0.5 * en.mass * U_fr * U_fr);
  sm.set("fabric.theta_star", fab.theta_star);
  sm.set("fabric.anisotropy", fab.anisotropy);
  sm.set("fabric.moving_grains", double(fab.count));
  sm.set("fabric.bins", double(bins));
  sm.set_array("fabric.histogram", fab.histogram);
  sm.set_array("profile.x", px);
  sm.set_array("profile.h", prof);
  if (fluid) {
    fluid->summarise(sm);
    sm.set("column.g_star", g_star);
  }
  sim.snapshot();
  if (sim.on_snapshot) sim.on_snapshot();
  out.log("collapse: Lf = " + std::to_string(Lf) + " m, (Lf-L0)/L0 = " + std::to_string((Lf - col.L0) / col.L0) +
          ", Hf/H0 = " + std::to_string(Hf / H0) + ", t_f/tau = " + std::to_string((sim.time - t_release) / tau));
  return 0;
}

}  // namespace talus

// The fluid of an immersed column (see immersed.hpp).
#include "coupling/immersed.hpp"

#include <mpi.h>

#include <cmath>
#include <cstdio>

#include "core/comm.hpp"
#include "fluid/fluid_config.hpp"
#include "fluid/linear_solver.hpp"

namespace talus {

namespace {
// The fluid module's own checks, for every deck with a fluid section (any scene kind),
// registered from here: the deck loader knows no module.
[[maybe_unused]] const bool registered = register_deck_check("*", [](const Deck& deck) {
  if (deck.has("fluid")) fluid::check_fluid(deck);
});
}  // namespace

CouplingParams coupling_params(const Deck& deck) {
  CouplingParams cp;
  cp.rho = deck.num("fluid/density");
  cp.eta = deck.num("fluid/viscosity");
  cp.phi_min = deck.num("fluid/porosity_min");
  cp.pore_response = deck.text("fluid/grain_pressure") == "refreshed";
  return cp;
}

ImmersedFluid::ImmersedFluid(const Deck& deck, Output& out, double floor_end, double column_top, long release_step)
    : out_(out), release_step_(release_step) {
  fluid::FluidConfig cfg = fluid::config_from_deck(deck);
  // The fluid feels the grains' gravity: buoyancy comes from its hydrostatic pressure.
  auto g = deck.array("physics/gravity");
  cfg.gravity[0] = g[0];
  cfg.gravity[1] = g[1];
  solver_ = std::make_unique<fluid::FluidSolver>(cfg, run_comm());
  const double top = cfg.mesh.origin[1] + cfg.mesh.size[1], rho_f = cfg.density;
  solver_->set_state([&](double x, double y, double* vp) {
    vp[0] = vp[1] = 0.0;
    vp[2] = rho_f * (g[0] * x + g[1] * (y - top));  // p = 0 on the top
  });
  coupler_ = std::make_unique<Coupler>(solver_->mesh(), coupling_params(deck));
  auto area = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), coupler_->mesh().node_area);
  node_area_.assign(area.data(), area.data() + area.extent(0));  // for E_kf at every series row
  every_ = std::max(1, int(std::lround(cfg.dt / deck.num("nscd/dt"))));
  fluid_dt_ = every_ * deck.num("nscd/dt");
  refresh_drag_ = deck.text("fluid/grain_drag") == "refreshed";
  writer_ = std::make_unique<fluid::SnapshotWriter>(out);
  out.log("immersed: fluid rho_f = " + std::to_string(rho_f) + " kg/m^3, eta = " + std::to_string(cfg.viscosity) +
          " Pa s, " + std::to_string(solver_->mesh().num_nodes()) + " nodes, one fluid step of " +
          std::to_string(fluid_dt_) + " s every " + std::to_string(every_) + " grain steps; tank to x = " +
          std::to_string(cfg.mesh.origin[0] + cfg.mesh.size[0]) + " m (floor " + std::to_string(floor_end) +
          " m), column top " + std::to_string(column_top) + " m");
}

void ImmersedFluid::exchange(Engine& e) {
  Kokkos::Timer clock;
  auto cs = coupler_->exchange(*solver_, e.bodies, e.disks);
  if (cs.clamped > max_clamped_) {
    out_.log("immersed: porosity clamped to fluid/porosity_min at " + std::to_string(cs.clamped) + " nodes");
    max_clamped_ = cs.clamped;
  }
  max_outside_ = std::max(max_outside_, long(cs.outside));
  exchange_seconds_ += clock.seconds();
}

void ImmersedFluid::refresh(Engine& e) {
  if (!refresh_drag_ || every_ == 1) return;
  Kokkos::Timer clock;
  coupler_->refresh(e.bodies, e.disks);
  exchange_seconds_ += clock.seconds();
}

void ImmersedFluid::advance() {
  Kokkos::Timer clock;
  auto st = solver_->step(fluid_dt_);
  solve_seconds_ += clock.seconds();
  ++fluid_steps_;
  max_step_linear_ = std::max(max_step_linear_, long(st.linear_iterations));
  newton_its_ += st.iterations;
  linear_its_ += st.linear_iterations;
  if (!st.converged) {
    if (unconverged_ == 0)
      out_.log("immersed: fluid step " + std::to_string(fluid_steps_) + " did not converge (|R| " +
               std::to_string(st.residual) + "); see fluid/nonlinear");
    ++unconverged_;
  }
}

double ImmersedFluid::kinetic_energy() const {
  const auto sol = solver_->gather_solution();
  const auto phi = solver_->gather_porosity();
  double ek = 0;
  for (size_t n = 0; n < phi.size(); ++n) {
    const double vx = sol[3 * n], vy = sol[3 * n + 1];
    ek += 0.5 * density() * (vx * vx + vy * vy) / phi[n] * node_area_[n];
  }
  return ek;
}

namespace {
std::vector<double> read_all(const h5::File& f, const std::string& name) {
  size_t n = 1;
  for (auto d : f.dims(name)) n *= d;
  std::vector<double> v(n);
  if (n) f.read(name, v.data());
  return v;
}
}  // namespace

std::vector<std::pair<const char*, long*>> ImmersedFluid::counters() {
  return {{"fluid.steps", &fluid_steps_},         {"fluid.nonlinear_iterations", &newton_its_},
          {"fluid.linear_iterations", &linear_its_}, {"fluid.unconverged_steps", &unconverged_},
          {"fluid.max_clamped_nodes", &max_clamped_}, {"fluid.max_disks_outside", &max_outside_},
          {"fluid.max_step_linear_iterations", &max_step_linear_}};
}

void ImmersedFluid::save(h5::File* f) {
  const auto st = solver_->gather_state();
  const auto times = writer_->times();
  if (!f) return;
  const hsize_t nn = st.porosity.size();
  int ranks = 1;
  MPI_Comm_size(solver_->comm(), &ranks);
  f->group("fluid");
  f->attr("fluid.nodes", double(nn));
  f->attr("fluid.ranks", double(ranks));
  f->attr("fluid.time", st.time);
  f->attr("fluid.release_step", double(release_step_));
  for (auto [name, v] : counters()) f->attr(name, double(*v));
  f->write("fluid/solution", st.solution.data(), {nn, 3});
  f->write("fluid/porosity", st.porosity.data(), {nn});
  f->write("fluid/porosity_old", st.porosity_old.data(), {nn});
  if (!st.projection.empty()) f->write("fluid/projection", st.projection.data(), {nn, 3});
  if (!st.pivot_values.empty()) {
    f->attr("fluid.pivot_age", double(st.pivot_age));
    f->write("fluid/pivot_values", st.pivot_values.data(), {st.pivot_values.size()});
  }
  // What the grain steps between two exchanges refresh the drag from (Coupler::refresh).
  if (coupler_->exchange_force.extent(0) > 0) {
    f->write_view("fluid/held_force", coupler_->exchange_force, coupler_->exchange_force.extent(0));
    f->write_view("fluid/held_k", coupler_->disk_drag.k, coupler_->disk_drag.k.extent(0));
    f->write_view("fluid/held_u", coupler_->disk_drag.u, coupler_->disk_drag.u.extent(0));
    f->write_view("fluid/held_kr", coupler_->disk_drag.kr, coupler_->disk_drag.kr.extent(0));
  }
  f->write("fluid/snapshot_times", times.data(), {times.size()});
}

void ImmersedFluid::restore(const h5::File& f) {
  const long long nn = solver_->mesh().num_nodes();
  if (f.attr_num("fluid.nodes") != double(nn))
    throw DeckError("--restart: the checkpoint holds the fluid of a mesh of " +
                    std::to_string(long(f.attr_num("fluid.nodes"))) + " nodes, the deck's has " +
                    std::to_string(nn) + " (fluid/mesh changed): rerun the deck");
  int ranks = 1;
  MPI_Comm_size(solver_->comm(), &ranks);
  if (f.attr_num("fluid.ranks") != ranks)
    out_.log("immersed: checkpoint written on " + std::to_string(long(f.attr_num("fluid.ranks"))) +
             " rank(s), resumed on " + std::to_string(ranks) + ": it continues, but not bit for bit");
  fluid::FluidSolver::State st;
  st.time = f.attr_num("fluid.time");
  st.solution = read_all(f, "fluid/solution");
  st.porosity = read_all(f, "fluid/porosity");
  st.porosity_old = read_all(f, "fluid/porosity_old");
  if (f.exists("fluid/projection")) st.projection = read_all(f, "fluid/projection");
  if (f.exists("fluid/pivot_values")) {
    st.pivot_values = read_all(f, "fluid/pivot_values");
    st.pivot_age = int(f.attr_num("fluid.pivot_age"));
  }
  solver_->restore_state(st);
  if (f.exists("fluid/held_force")) {  // older checkpoints: the forces are held until the next exchange
    coupler_->exchange_force = f.read_view<vec2_v>("fluid/held_force", "Coupling::exchange_force");
    coupler_->disk_drag.k = f.read_view<real_v>("fluid/held_k", "Coupling::disk_k");
    coupler_->disk_drag.u = f.read_view<vec2_v>("fluid/held_u", "Coupling::disk_u");
    if (f.exists("fluid/held_kr")) {
      coupler_->disk_drag.kr = f.read_view<real_v>("fluid/held_kr", "Coupling::disk_kr");
    } else {  // written before the refresh coefficient: it was the drag's, k
      coupler_->disk_drag.kr = real_v("Coupling::disk_kr", coupler_->disk_drag.k.extent(0));
      Kokkos::deep_copy(coupler_->disk_drag.kr, coupler_->disk_drag.k);
    }
  }
  release_step_ = long(f.attr_num("fluid.release_step"));
  for (auto [name, v] : counters())  // a counter newer than the checkpoint starts from 0
    if (f.has_attr(name)) *v = long(f.attr_num(name));
  writer_->resume(read_all(f, "fluid/snapshot_times"));
}

void ImmersedFluid::snapshot(double time) { writer_->write(*solver_, time); }

void ImmersedFluid::summarise(Summary& s, double collapse_seconds) {
  s.set("fluid.nodes", double(solver_->mesh().num_nodes()));
  s.set("fluid.triangles", double(solver_->mesh().num_triangles()));
  s.set("fluid.dt", fluid_dt_);
  for (auto [name, v] : counters()) s.set(name, double(*v));
  s.set("fluid.final_ek", kinetic_energy());
  if (const auto* d = solver_->direct_stats()) {  // this segment's, like the timers
    s.set("fluid.klu_fresh", double(d->fresh));
    s.set("fluid.klu_refactors", double(d->refactors));
    s.set("fluid.klu_kept", double(d->kept));
    s.set("fluid.klu_matrix_nonzeros", double(d->matrix_nonzeros));
    s.set("fluid.klu_lu_nonzeros", double(d->lu_nonzeros));
  }
  s.set("fluid.exchange_seconds", exchange_seconds_);
  s.set("fluid.solve_seconds", solve_seconds_);
  if (collapse_seconds > 0) s.set("fluid.wall_share", (exchange_seconds_ + solve_seconds_) / collapse_seconds);
  // FNV-1a of the velocity, pressure and porosity bits: what the restart test compares.
  unsigned long long h = 1469598103934665603ull;
  for (const auto& field : {solver_->gather_solution(), solver_->gather_porosity()}) {
    const auto* b = reinterpret_cast<const unsigned char*>(field.data());
    for (size_t i = 0; i < field.size() * sizeof(double); ++i) h = (h ^ b[i]) * 1099511628211ull;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%016llx", h);
  s.set("fluid.state_hash", std::string(buf));
}

}  // namespace talus

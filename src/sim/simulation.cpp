// The step loop around the engine: series, snapshots, checkpoints, progress, signals.
#include "sim/simulation.hpp"

#include <mpi.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <limits>
#include <sstream>

#include "core/comm.hpp"
#include "grains/window.hpp"
#include "io/atomic.hpp"
#include "io/fclib.hpp"
#include "io/h5.hpp"
#include "sim/diagnostics.hpp"

namespace talus {

namespace {
volatile std::sig_atomic_t g_signal = 0;
void on_signal(int s) { g_signal = s; }
double wall_now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

double Simulation::wall_total() const { return wall_before_ + wall_now() - wall_start_; }

void install_signal_handlers() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}
bool interrupted() { return g_signal != 0; }

Simulation::Simulation(const Deck& d, Output& o)
    : deck(d), out(o), engine(engine_settings(d)), dt(d.num("nscd/dt")),
      max_grain_speed_(d.num("run/max_grain_speed")), max_overlap_(d.num("run/max_overlap")),
      max_energy_gain_(d.num("run/max_energy_gain")),
      export_step_(d.integer("run/export_contact_step")), window_step_(d.integer("run/export_window_step")) {
  wall_start_ = wall_last_progress_ = wall_now();
  base_columns_ = {"time",     "step",   "stage",   "ep",          "ekx",     "eky",     "ekr",
                   "iterations", "error", "contacts", "colours", "penetration", "substeps", "overlap", "splits", "unconverged", "ed"};
}

void Simulation::start() {
  write_series_row();
  next_snapshot_ = time;
  if (deck.num("run/snapshot_every") > 0) {
    write_snapshots();
    next_snapshot_ = time + deck.num("run/snapshot_every");
  }
  next_checkpoint_ = time;
}

void Simulation::write_snapshots() {
  write_grain_snapshot();
  stepper_->snapshot(time);
}

void Simulation::write_series_row() {
  auto e = energies(engine);
  std::vector<double> r{time,
                        double(step),
                        double(stage),
                        e.ep,
                        e.ekx,
                        e.eky,
                        e.ekr,
                        double(last.total_iterations),
                        last.nscd.error,
                        double(last.nscd.contacts),
                        double(last.nscd.colours),
                        last.nscd.penetration,
                        double(last.substeps),
                        last.max_overlap,
                        double(last.splits),
                        double(last.unconverged),
                        dissipated(e)};
  energy.ed_last = r.back();
  check_energy(energy.ed_last);  // before the row is written: the series ends at the last sound row
  if (energy.has_e0 && energy.ed_last < energy.ed_min) {
    energy.ed_min = energy.ed_last;
    energy.ed_min_time = time;
  }
  if (extra_values) {
    auto x = extra_values();
    r.insert(r.end(), x.begin(), x.end());
  }
  if (out.series().rows() == 0) {  // columns fixed at the first row
    auto names = base_columns_;
    names.insert(names.end(), extra_columns.begin(), extra_columns.end());
    Series s;
    s.columns(names);
    out.series() = s;
  }
  out.series().row(r);
}

double Simulation::dissipated(const Energies& e) const {
  if (!energy.has_e0) return 0;
  return energy.e0 - (energy.scale * e.ep + e.ek() + stepper_->kinetic_energy()) - removed_energy;
}

void Simulation::energy_reference() {
  auto e = energies(engine);
  energy.ep0 = energy.scale * e.ep;
  energy.e0 = energy.ep0 + e.ek() + stepper_->kinetic_energy();
  energy.m0 = e.mass;
  energy.has_e0 = true;
  energy.ed_min = 0;
  removed = 0;
  removed_mass = removed_energy = 0;
  overlap.since = 0;
  overlap.at = OverlapAt();
}

// The largest value of score(k) over [0, n).
template <class Score>
static double largest(int n, Score score) {
  double top = 0;
  Kokkos::parallel_reduce("Simulation::largest", range_t(0, n),
                          KOKKOS_LAMBDA(int k, double& m) { m = Kokkos::Experimental::fmax(m, score(k)); },
                          Kokkos::Max<double>(top));
  return top;
}

// The lowest index whose score is `top` (so a message does not depend on the thread count).
template <class Score>
static int first_at(int n, double top, Score score) {
  int at = n;
  Kokkos::parallel_reduce("Simulation::first_at", range_t(0, n),
                          KOKKOS_LAMBDA(int k, int& i) { if (score(k) == top && k < i) i = k; },
                          Kokkos::Min<int>(at));
  return at;
}

OverlapAt Simulation::deepest_contact() const {
  OverlapAt at;
  auto gap = engine.contacts.gap;
  auto depth = KOKKOS_LAMBDA(int k) { return -gap(k); };
  const double o = largest(engine.contacts.n, depth);
  const int c = first_at(engine.contacts.n, o, depth);
  if (c >= engine.contacts.n || o <= 0) return at;
  auto H = Kokkos::HostSpace();
  auto cb = Kokkos::create_mirror_view_and_copy(H, Kokkos::subview(engine.contacts.body, c, Kokkos::ALL));
  auto arm = Kokkos::create_mirror_view_and_copy(H, Kokkos::subview(engine.contacts.arm_b, c, Kokkos::ALL));
  auto qb = Kokkos::create_mirror_view_and_copy(H, Kokkos::subview(engine.bodies.q, cb(1), Kokkos::ALL));
  at.depth = o;
  at.a = cb(0);
  at.b = cb(1);
  at.x = qb(0) + arm(0);
  at.y = qb(1) + arm(1);
  at.time = time;
  at.step = step;
  return at;
}

// Called after every step, before anything is written: a non-finite state, a grain faster
// than run/max_grain_speed or an overlap beyond run/max_overlap stops the run there.
void Simulation::check_state() {
  auto v = engine.bodies.v, q = engine.bodies.q;
  const double inf = std::numeric_limits<double>::infinity();
  // Speed of the centre; a body with any non-finite or absurd coordinate ranks first.
  auto speed = KOKKOS_LAMBDA(int k) {
    for (int c = 0; c < 3; ++c)
      if (!(Kokkos::Experimental::fabs(v(k, c)) < 1e12) || !(Kokkos::Experimental::fabs(q(k, c)) < 1e12)) return inf;
    return Kokkos::Experimental::sqrt(v(k, 0) * v(k, 0) + v(k, 1) * v(k, 1));
  };
  // One reduction per step when all is well; the grain is looked for only on a blow-up.
  const double top = largest(engine.bodies.n, speed);
  const double vmax = max_grain_speed_, omax = max_overlap_ * 2 * engine.r_min;
  const bool bad = top == inf || (vmax > 0 && top > vmax) || (omax > 0 && last.max_overlap > omax);
  if (!bad) return;
  const int grain = first_at(engine.bodies.n, top, speed);
  std::ostringstream os;
  os.precision(6);
  auto where = [&](int b) { os << describe_grain(b); };
  if (top == inf) {
    os << "non-finite or huge position or velocity of ";
    where(grain);
  } else if (vmax > 0 && top > vmax) {
    os << "speed " << top << " m/s above run/max_grain_speed = " << vmax << " m/s: ";
    where(grain);
  } else if (omax > 0 && last.max_overlap > omax) {
    os << "interpenetration " << last.max_overlap << " m (" << last.max_overlap / (2 * engine.r_min)
       << " of the smallest disk diameter) above run/max_overlap";
    const OverlapAt c = deepest_contact();
    if (c.depth > 0) {
      os << "; deepest contact of the last sub-step: " << c.depth << " m, between "
         << (c.a < 0 ? std::string("a wall") : "grain " + std::to_string(c.a)) << " and ";
      where(c.b);
    }
  }
  throw blow_up(os.str(), "a smaller nscd/dt or a tighter nscd/tol");
}

BlowUp Simulation::blow_up(const std::string& what, const char* advice) const {
  std::ostringstream msg;
  msg.precision(6);
  msg << "numerical blow-up at t = " << time << " s (step " << step << ", stage " << stage_name << "): " << what
      << "; the last good checkpoint (if any) is " << out.path("checkpoint.h5") << "; try " << advice;
  return BlowUp(msg.str());
}

std::string Simulation::describe_grain(int b) const {
  auto H = Kokkos::HostSpace();
  auto qb = Kokkos::create_mirror_view_and_copy(H, Kokkos::subview(engine.bodies.q, b, Kokkos::ALL));
  auto vb = Kokkos::create_mirror_view_and_copy(H, Kokkos::subview(engine.bodies.v, b, Kokkos::ALL));
  std::ostringstream os;
  os.precision(6);
  os << "grain " << b << " at (" << qb(0) << ", " << qb(1) << ") m, velocity (" << vb(0) << ", " << vb(1) << ") m/s";
  return os.str();
}

// A scheme that diverges without a grain reaching run/max_grain_speed (a coupled
// oscillation that pumps energy into the pack) shows in the energy balance first: the
// grains and the fluid hold more than the released column's potential energy above what
// they held at the release. Checked at the series rows, where E_d is computed anyway.
void Simulation::check_energy(double ed) {
  if (!energy.has_e0 || !(max_energy_gain_ > 0) || !(energy.ep0 > 0) || !(ed < -max_energy_gain_ * energy.ep0)) return;
  auto v = engine.bodies.v;
  auto speed = KOKKOS_LAMBDA(int k) { return Kokkos::Experimental::sqrt(v(k, 0) * v(k, 0) + v(k, 1) * v(k, 1)); };
  const int grain = first_at(engine.bodies.n, largest(engine.bodies.n, speed), speed);
  std::ostringstream os;
  os.precision(6);
  os << "energy injected, E_d = " << ed / energy.ep0 << " E_p(0) below -run/max_energy_gain = " << -max_energy_gain_
     << " E_p(0); fastest " << (grain < engine.bodies.n ? describe_grain(grain) : std::string("grain: none"));
  throw blow_up(os.str(), "a smaller nscd/dt or fluid/dt");
}

void Simulation::progress(double t_end) {
  double now = wall_now();
  double every = deck.num("run/progress_every");
  if (every <= 0 || now - wall_last_progress_ < every) return;
  const double wall_since = now - wall_last_progress_;
  wall_last_progress_ = now;
  double elapsed = now - wall_start_;
  std::ostringstream os;
  os.precision(4);
  os << stage_name << "  t = " << time << " / " << t_end << " s  step " << step << "  contacts "
     << last.nscd.contacts << "  iters " << last.total_iterations << "  wall " << int(elapsed) << " s";
  // The present rate, so that a long run's end can be projected from its log.
  if (time_last_progress_ >= 0 && time > time_last_progress_) {
    const double rate = wall_since / (time - time_last_progress_);
    os << "  (";
    if (rate >= 10) os << long(rate); else os << std::setprecision(2) << rate;
    os << " s wall per simulated s)";
  }
  time_last_progress_ = time;
  out.log(os.str());
}

void Simulation::grain_step() {
  if (step + 1 == export_step_ && out.writer()) {
    const std::string path = out.path("contact_problem.h5");
    engine.after_solve = [path](const Engine& e, double dt) { write_fclib(path, e, dt); };
  }
  last = engine.step(dt);
  time += dt;
  ++step;
  if (step == window_step_ && out.writer()) write_atomic(out.path("window.txt"), window_text(engine, dt));
  total_iterations += last.total_iterations;
  total_steps_solved += last.substeps;
  max_iterations_seen = std::max(max_iterations_seen, last.nscd.iterations);
  total_splits += last.splits;
  unconverged_steps += last.unconverged;
  cycles += last.cycles;
  plateaus += last.plateaus;
  slept += last.slept;
  woke += last.woke;
  resolves += last.resolves;
  most_asleep = std::max(most_asleep, long(last.asleep));
  projected += last.projected;
  worst_error = std::max(worst_error, last.worst_error);
  most_held = std::max(most_held, long(last.most_held));
  max_overlap = std::max(max_overlap, last.max_overlap);
  if (last.max_overlap > overlap.since) {  // a new deepest overlap: where (a few times per run)
    overlap.since = last.max_overlap;
    overlap.at = deepest_contact();
  }
  max_penetration = std::max(max_penetration, last.nscd.penetration);
  max_contacts = std::max(max_contacts, last.nscd.contacts);
  last_error = last.nscd.error;
  check_state();
}

Simulation::Result Simulation::advance(double t_end, const std::function<bool()>& done) {
  const int every = deck.integer("run/series_every");
  const double snap_every = deck.num("run/snapshot_every");
  const double ckpt_every = deck.num("run/checkpoint_every");
  const double max_wall = deck.num("run/max_wall_time");
  const long max_steps = deck.integer("run/max_steps");
  // Wall time of the stepping itself (perf/): every way out of this loop adds it.
  struct Stepping {
    double& total;
    double t0 = wall_now();
    ~Stepping() { total += wall_now() - t0; }
  } stepping{stepping_seconds};
  while (time < t_end - 0.5 * dt) {
    stepper_->step(*this);
    if ((step - row_phase) % every == 0) {
      write_series_row();
      if (done && done()) return Result::Condition;
    }
    if (snap_every > 0 && time >= next_snapshot_ - 1e-12) {
      write_snapshots();
      next_snapshot_ += snap_every * std::max(1.0, std::floor((time - next_snapshot_) / snap_every) + 1);
    }
    if (ckpt_every > 0 && time >= next_checkpoint_ + ckpt_every) {
      checkpoint();
      next_checkpoint_ = time;
    }
    ++steps_run;
    // Every rank stops at the same step: the coupled fluid step is collective.
    int stop = interrupted() || (max_wall > 0 && wall_now() - wall_start_ > max_wall) ||
               (max_steps > 0 && steps_run >= max_steps);
    MPI_Allreduce(MPI_IN_PLACE, &stop, 1, MPI_INT, MPI_LOR, run_comm());
    if (stop) {
      checkpoint();
      out.log("interrupted at t = " + std::to_string(time) + " s; checkpoint written to " +
              out.path("checkpoint.h5") + " (resume with talus run DECK --restart)");
      return Result::Interrupted;
    }
    progress(t_end);
  }
  return Result::Reached;
}

}  // namespace talus

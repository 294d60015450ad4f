// The grain engine: building the state from specs and the Moreau-Jean step.
#include "grains/engine.hpp"

#include "core/built.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace talus {

Engine::Engine(const EngineSettings& s) : settings(s) { ++built().grain_engines; }

void Engine::build(const std::vector<BodySpec>& specs, const std::vector<SegmentSpec>& segs) {
  const int nb = int(specs.size());
  int nd = 0;
  for (const auto& b : specs) nd += int(b.radii.size());
  allocate(bodies, nb);
  allocate(disks, nd);

  auto hb = host_copy(bodies);
  auto hd = host_copy(disks);
  r_min = 1e300;
  int d = 0;
  for (int k = 0; k < nb; ++k) {
    const auto& s = specs[k];
    if (s.radii.empty()) throw std::invalid_argument("a body needs at least one disk");
    // Disks touch along the body axis; mass, centre and inertia from the disks.
    std::vector<double> pos(s.radii.size());
    double m = 0, mx = 0;
    for (size_t i = 0; i < s.radii.size(); ++i) {
      pos[i] = i == 0 ? 0.0 : pos[i - 1] + s.radii[i - 1] + s.radii[i];
      double mi = s.density * M_PI * s.radii[i] * s.radii[i];
      m += mi;
      mx += mi * pos[i];
    }
    double xc = mx / m, I = 0, rch = 0;
    for (size_t i = 0; i < s.radii.size(); ++i) {
      double mi = s.density * M_PI * s.radii[i] * s.radii[i], o = pos[i] - xc;
      I += mi * (0.5 * s.radii[i] * s.radii[i] + o * o);
      rch = std::max(rch, std::fabs(o) + s.radii[i]);
    }
    hb.disk_begin(k) = d;
    for (size_t i = 0; i < s.radii.size(); ++i, ++d) {
      hd.body(d) = k;
      hd.offset(d, 0) = pos[i] - xc;
      hd.offset(d, 1) = 0;
      hd.radius(d) = s.radii[i];
      hd.material(d) = s.material;
      r_min = std::min(r_min, s.radii[i]);
    }
    hb.q(k, 0) = s.x;
    hb.q(k, 1) = s.y;
    hb.q(k, 2) = s.angle;
    hb.v(k, 0) = s.vx;
    hb.v(k, 1) = s.vy;
    hb.v(k, 2) = s.frozen ? 0.0 : s.omega;
    hb.mass(k) = m;
    hb.inertia(k) = I;
    hb.reach(k) = rch;
    hb.flags(k) = (s.fixed ? kFixed : 0) | (s.frozen ? kRotationFrozen : 0);
    hb.inv_mass(k) = s.fixed ? 0.0 : 1.0 / m;
    hb.inv_inertia(k) = (s.fixed || s.frozen) ? 0.0 : 1.0 / I;
  }
  hb.disk_begin(nb) = d;
  copy_to_device(bodies, hb);
  copy_to_device(disks, hd);

  const int ns = int(segs.size());
  allocate(segments, ns);
  auto hs = host_copy(segments);
  for (int k = 0; k < ns; ++k) {
    hs.ends(k, 0) = segs[k].ax;
    hs.ends(k, 1) = segs[k].ay;
    hs.ends(k, 2) = segs[k].bx;
    hs.ends(k, 3) = segs[k].by;
    hs.material(k) = segs[k].material;
    hs.active(k) = 1;
    hs.gate(k) = segs[k].gate;
  }
  copy_to_device(segments, hs);

  materials.n = 2;
  materials.mu = real_v("Materials::mu", 4);
  set_friction(settings.mu_grain, settings.mu_wall);

  contacts = Contacts();
  neighbours_.invalidate();
  last_solve.n = 0;
  held = HeldContacts();
  seeded_ = false;
  nscd_.keep_colours = false;  // other bodies: no colouring derived from the last
  refresh_disks(bodies, disks);
}

// Materials: 0 grain, 1 wall; the pair table is indexed by m_i * n + m_j.
void Engine::set_friction(double mu_grain, double mu_wall) {
  wake_all();
  auto mu = Kokkos::create_mirror_view(materials.mu);
  mu(0) = mu_grain;
  mu(1) = mu(2) = mu(3) = mu_wall;
  Kokkos::deep_copy(materials.mu, mu);
}

void Engine::set_rotation_frozen(bool frozen) {
  wake_all();
  auto flags = bodies.flags;
  auto ii = bodies.inv_inertia, I = bodies.inertia;
  auto v = bodies.v;
  int changed = 0;
  Kokkos::parallel_reduce("Engine::set_rotation_frozen", range_t(0, bodies.n), KOKKOS_LAMBDA(int k, int& n) {
    if ((flags(k) & kFixed) || bool(flags(k) & kRotationFrozen) == frozen) return;
    ++n;
    if (frozen) {
      flags(k) |= kRotationFrozen;
      ii(k) = 0;
      v(k, 2) = 0;
    } else {
      flags(k) &= ~kRotationFrozen;
      ii(k) = 1.0 / I(k);
    }
  }, changed);
  // The contact problem changed: no warm start across the switch. A call that changes
  // nothing (a restart inside the frozen stage freezes again) keeps it, or the restart
  // would not continue bit for bit.
  if (changed > 0) last_solve.n = 0;
}

void Engine::set_segment_active(int k, bool active) {
  wake_all();
  auto sub = Kokkos::subview(segments.active, k);
  Kokkos::deep_copy(sub, active ? 1 : 0);
}

// Impulses of contacts that persist (same key) seed the new solve, scaled to dt. Returns
// the number of persisting contacts.
int Engine::apply_warm_start(double dt) {
  auto R = contacts.impulse;
  if (!settings.warm_start || last_solve.n == 0) {
    Kokkos::deep_copy(Kokkos::subview(R, Kokkos::make_pair(0, contacts.n), Kokkos::ALL), 0.0);
    return 0;
  }
  auto key = contacts.key, ok = last_solve.key;
  auto oR = last_solve.impulse;
  const int on = last_solve.n, n = contacts.n;
  const double scale = dt / last_solve.dt;
  int hits = 0;
  Kokkos::parallel_reduce("Engine::apply_warm_start", range_t(0, n), KOKKOS_LAMBDA(int k, int& nhit) {
    const int old = find_previous(ok, on, key(k), k, n);
    const bool hit = old >= 0;
    R(k, 0) = hit ? scale * oR(old, 0) : 0.0;
    R(k, 1) = hit ? scale * oR(old, 1) : 0.0;
    nhit += hit;
  }, hits);
  return hits;
}

void Engine::scale_warm_start(double f) {
  wake_all();
  auto hf = held.force;
  Kokkos::parallel_for("Engine::scale_held", range_t(0, held.n), KOKKOS_LAMBDA(int k) {
    hf(k, 0) *= f;
    hf(k, 1) *= f;
  });
  auto R = last_solve.impulse;
  Kokkos::parallel_for("Engine::scale_warm_start", range_t(0, last_solve.n), KOKKOS_LAMBDA(int k) {
    R(k, 0) *= f;
    R(k, 1) *= f;
  });
}

// Largest overlap of the detected contacts, from the positions: -min(gap).
double Engine::measured_overlap() const {
  auto gap = contacts.gap;
  double m = 0;
  Kokkos::parallel_reduce(
      "Engine::measured_overlap", range_t(0, contacts.n),
      KOKKOS_LAMBDA(int k, double& o) {
        if (-gap(k) > o) o = -gap(k);
      },
      Kokkos::Max<double>(m));
  return m;
}

// The contacts within the alert distance at the present positions.
void Engine::detect() {
  if (settings.skin > 0) {
    const int before = neighbours_.rebuilds;
    neighbours_.run(bodies, disks, segments, materials, settings.alert * r_min, settings.skin * r_min, contacts);
    timers.detections += neighbours_.rebuilds - before;
  } else {
    detector_.run(bodies, disks, segments, materials, settings.alert * r_min, contacts);
    ++timers.detections;
  }
}

Engine::Relief Engine::relieve_overlaps(int max_sweeps) {
  Relief r;
  if (!(settings.overlap_projection > 0)) return r;
  detect();
  r.before = r.after = measured_overlap();
  const double allow = settings.overlap_projection * 2 * r_min;
  // The projection's own stopping test: nothing deeper than the allowance by a tenth of it.
  if (r.before <= 1.1 * allow) return r;
  nscd_.opt.solver = settings.solver;
  r.contacts = nscd_.relieve(bodies, contacts, allow, max_sweeps);
  r.sweeps = nscd_.projection_sweeps_;
  refresh_disks(bodies, disks);
  detect();
  r.after = measured_overlap();
  return r;
}

// One sub-step: detect, warm start, solve, integrate. A solve that reaches the cap is
// redone as two sub-steps of dt/2 with tol/2 (up to max_splits levels), as the
// reference codes do; past the last level it is accepted and counted.
void Engine::substep(double dt, int level, StepStats& st) {
  // Settings may change between steps (tests, stages): the solver reads them here.
  NscdOptions& o = nscd_.opt;
  o = settings;  // the solver's part of the settings
  o.tol = std::ldexp(settings.tol, -level);
  Kokkos::Timer clock;
  detect();
  st.max_overlap = std::max(st.max_overlap, measured_overlap());
  // The same contact keys as the last solve (sorted rows): the incidence lists and the
  // colours depend on nothing else, so the solver keeps them.
  const int persisting = apply_warm_start(dt);
  const bool sleeping = settings.sleep_speed > 0;
  const bool woken = sleeping && sleep_warm_start(dt);
  nscd_.same_topology = !seeded_ && !woken && persisting == contacts.n && last_solve.n == contacts.n;
  nscd_.keep_colours = !seeded_ && !woken && last_solve.n > 0;  // no warm start across a rebuild: colour afresh too
  seeded_ = false;
  const bool may_split = level < settings.max_splits;
  if (may_split || sleeping) {
    if (int(v_start_.extent(0)) != bodies.n) v_start_ = vec3_v("Engine::v_start", bodies.n);
    Kokkos::deep_copy(v_start_, bodies.v);
  }
  Kokkos::fence();
  timers.detect += clock.seconds();
  clock.reset();
  st.nscd = nscd_.solve(bodies, contacts, dt);
  Kokkos::fence();
  timers.solve += clock.seconds();
  timers.sweep += st.nscd.sweep_seconds;
  timers.contact_updates += st.nscd.updates;
  timers.fused_launches += st.nscd.fused_launches;
  timers.fused_stalls += st.nscd.fused_stalls;
  st.total_iterations += st.nscd.iterations;
  st.cycles += st.nscd.cycled;
  st.plateaus += st.nscd.plateaued;
  if (after_solve) {
    after_solve(*this, dt);
    after_solve = nullptr;
  }
  const int woke = sleeping ? wake_pushed(dt) : 0;
  st.woke += woke;
  if (woke > 0) {
    // Solved again with them awake, from the sub-step's start.
    Kokkos::deep_copy(bodies.v, v_start_);
    ++st.resolves;
    sum_disk_forces(bodies, disks);
    free_velocity(bodies, settings.gx, settings.gy, dt);
    substep(dt, level, st);
    return;
  }
  if (!st.nscd.converged && may_split) {
    // Nothing moved yet: back to the sub-step's start velocity, then two halves.
    Kokkos::deep_copy(bodies.v, v_start_);
    ++st.splits;
    ++st.substeps;
    for (int half = 0; half < 2; ++half) {
      sum_disk_forces(bodies, disks);
      free_velocity(bodies, settings.gx, settings.gy, 0.5 * dt);
      substep(0.5 * dt, level + 1, st);
    }
    return;
  }
  if (!st.nscd.converged) {
    ++st.unconverged;
    st.worst_error = std::max(st.worst_error, st.nscd.error);
    st.most_held = std::max(st.most_held, st.nscd.held_by);
  }
  clock.reset();
  if (settings.damping > 0 && contacts.n > 0)  // sample preparation only
    damp_pressed(bodies, contacts, nscd_.inc.start, nscd_.inc.list, 1.0 / (1.0 + settings.damping * dt));
  update_positions(bodies, dt);
  if (settings.overlap_projection > 0)
    st.projected += nscd_.project(bodies, contacts, dt, settings.overlap_projection * 2 * r_min, settings.projection_sweeps);
  refresh_disks(bodies, disks);
  Kokkos::fence();
  timers.integrate += clock.seconds();
  if (sleeping) hold_static_contacts();
  // Keep this step's impulses for the next warm start.
  if (int(last_solve.key.extent(0)) < contacts.n) {
    last_solve.key = key_v("Engine::old_key", contacts.capacity);
    last_solve.impulse = vec2_v("Engine::old_impulse", contacts.capacity);
  }
  auto range = Kokkos::make_pair(0, contacts.n);
  Kokkos::deep_copy(Kokkos::subview(last_solve.key, range), Kokkos::subview(contacts.key, range));
  Kokkos::deep_copy(Kokkos::subview(last_solve.impulse, range, Kokkos::ALL),
                    Kokkos::subview(contacts.impulse, range, Kokkos::ALL));
  last_solve.n = contacts.n;
  last_solve.dt = dt;
}

StepStats Engine::step(double dt) {
  StepStats st;
  sum_disk_forces(bodies, disks);
  // Sub-steps so that no point moves more than a fraction of the smallest radius.
  free_velocity(bodies, settings.gx, settings.gy, dt);
  double vmax = max_point_speed(bodies, bodies.v_free);
  int n = int(std::ceil(vmax * dt / (settings.substep_fraction * r_min)));
  n = std::max(1, std::min(n, settings.max_substeps));
  st.substeps = n;
  const double h = dt / n;
  for (int i = 0; i < n; ++i) {
    if (i > 0 || n > 1) {
      sum_disk_forces(bodies, disks);
      free_velocity(bodies, settings.gx, settings.gy, h);
    }
    substep(h, 0, st);
  }
  if (settings.sleep_speed > 0) sleep_at_step_end(st);
  return st;
}

}  // namespace talus

#pragma once
// Nonsmooth contact dynamics (Moreau-Jean): Delassus blocks, the coloured nonlinear
// Gauss-Seidel solve (packed sweeps, optional over-relaxation, alternating colour
// order, active set, convergence checked every k iterations, stagnation exit), a
// relaxed Jacobi variant, and Nesterov momentum on either (kernels/grains/nscd_momentum.hpp).
// Body velocities hold v_free + M^-1 H R throughout.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "kernels/grains/colour.hpp"
#include "kernels/grains/nscd_local.hpp"
#include "kernels/grains/nscd_momentum.hpp"
#include "kernels/grains/nscd_sweep.hpp"
#include "kernels/grains/projection.hpp"
#include "kernels/types.hpp"

namespace talus {

// The solver's options, with the defaults of a deck: the engine's settings extend this
// struct, and the schema takes each nscd/* default from it (src/sim/nscd_keys.cpp).
struct NscdOptions {
  std::string solver = "gauss_seidel";
  double tol = 1e-6;
  int max_iterations = 2000;
  double relaxation = 0.3;        // Jacobi
  double omega = 1.0;             // Gauss-Seidel over-relaxation, in (0, 2)
  bool alternate_order = true;    // reverse the colour order every other iteration
  int alternate_after = 20;       // ... once this many iterations did not converge
  int check_every = 5;            // iterations between convergence checks
  bool active_set = false;        // sweep only contacts whose bodies moved
  double active_fraction = 0.1;   // a body moved: change > fraction * tol / dt
  bool stagnation_exit = false;   // stop early when the cap cannot be beaten
  bool cycle_exit = true;         // stop when the measured change repeats exactly
  int plateau_window = 200;       // stop when the change has not halved in this many iterations (0: off)
  bool fused_sweep = false;       // full iterations between checks in one launch (host threads, > 1)
  bool incremental_colours = true;  // persisting contacts keep their colours
  double band_height = 0;         // sweep band by band of this height (m), then by colour (0: by colour)
  bool nesterov = false;          // momentum between checks (not with the active set)
  int tail_after = 20;            // the active set from this many iterations without halving (0: off)

  // The solver before these options: one colour order, every iteration checked, one
  // launch per colour, no early exit, no acceleration (the column's legacy preparation,
  // the tests' legacy variant).
  void plain() {
    omega = 1.0;
    alternate_order = active_set = fused_sweep = incremental_colours = stagnation_exit = cycle_exit = false;
    nesterov = false;
    tail_after = 0;
    band_height = 0;
    check_every = 1;
    plateau_window = 0;
  }
};

struct NscdStats {
  int iterations = 0;
  double error = 0;          // change of the velocity correction times dt (m)
  bool converged = true;
  bool cycled = false;       // stopped in a cycle (the change repeated exactly)
  bool plateaued = false;    // stopped on a plateau (no halving of the change in plateau_window)
  int contacts = 0;
  int colours = 0;
  double updates = 0;        // local solves done (fewer than contacts x iterations with an active set)
  double ratio = 0;          // per-iteration ratio of successive measured changes
  double sweep_seconds = 0;  // the iterations alone (fenced)
  double penetration = 0;    // largest predicted overlap after the step (m)
  bool topology_reused = false;  // incidence and colours kept from the last solve
  int held_by = 0;           // unconverged: bodies whose last measured change was >= tol
  bool tail = false;         // the active set was switched on for a stalled tail
  int fused_launches = 0;    // fused launches (nscd/fused_sweep), and those that stalled
  int fused_stalls = 0;
};

// Gauss-Seidel with friction can lock into a cycle: the measured change then repeats
// exactly. A change equal, to 1e-12 relative, to one of the last four is a cycle.
struct CycleWatch {
  double recent[4] = {-1, -1, -1, -1};
  bool repeats(double err) const {
    for (double r : recent)
      if (std::fabs(err - r) <= 1e-12 * err) return true;
    return false;
  }
  void push(double err) {
    for (int i = 3; i > 0; --i) recent[i] = recent[i - 1];
    recent[0] = err;
  }
};

struct Nscd {
  // Colours up to this many contacts are swept inline by the calling thread on host
  // threads: on 2 threads of the small a = 2 deck, 1024 stepped fastest (256 and 4096
  // measured too, docs/performance.md).
  static constexpr int kInlineColour = 1024;
  NscdOptions opt;
  bool same_topology = false;  // set by the caller: contacts (keys, rows) as in the last solve
  bool keep_colours = false;   // set by the caller: the bodies are those of the last solve
  Incidence inc;
  Colouring colouring;
  SweepPack packed;
  vec3_v v_prev;   // body velocities at the start of a measured iteration
  vec2_v r_next;   // Jacobi: new impulses
  Momentum momentum_;
  FusedGuard fused_guard_;
  std::vector<int> colour_lo_, active_lo_;  // host copies of the colour offsets
  int inline_max_ = 0;  // colours up to this size are swept inline (host threads only)
  real_v proj_g_, proj_P_;  // projection: predicted gaps and position impulses, sweep order
  vec3_v dq_;               // projection: shift of each body
  int projection_sweeps_ = 0;  // sweeps of the last projection
  int topology_n_ = -1, topology_bodies_ = -1;
  bool colours_valid_ = false;

  NscdStats solve(const Bodies& b, Contacts& c, double dt);
  // After a Gauss-Seidel solve and the position update: push contacts predicted deeper
  // than allow back to it by shifting the bodies (kernels/grains/projection.hpp). Returns the
  // number of contacts that were deeper.
  int project(const Bodies& b, const Contacts& c, double dt, double allow, int sweeps);
  // The same at the present positions with no solve before it (its colours, Delassus
  // blocks and sweep order made here): a released sample's own overlaps.
  int relieve(const Bodies& b, Contacts& c, double allow, int sweeps);

 // Internals, public only because nvcc requires a public enclosing function (and public
  // types) for an extended __host__ __device__ lambda; not part of the interface.
 public:
  template <class F>
  void for_colours(const std::vector<int>& lo, bool reverse, const char* label, const F& f) const;
  void prepare(const Bodies& b, const Contacts& c);
  void colour(const Bodies& b, const Contacts& c, bool incremental);
  void copy_group_offsets();
  void gather(const Bodies& b, const Contacts& c);
  void sweep(const Bodies& b, int it, bool full, bool mark, double omega, double threshold);
  void jacobi_iteration(const Bodies& b, const Contacts& c, double dt);
  double change(const Bodies& b, double dt);
  int bodies_at_or_above(const Bodies& b, double dt, double tol);
  double predicted_penetration(const Bodies& b, const Contacts& c, double dt);
};

inline void Nscd::prepare(const Bodies& b, const Contacts& c) {
  // One host thread: every colour inline (a launch of one thread still costs its fork).
  if (kHostExec) inline_max_ = exec_t().concurrency() == 1 ? c.n : kInlineColour;
  auto cb = c.body;
  auto nrm = c.normal, aa = c.arm_a, ab = c.arm_b;
  auto W = c.delassus;
  auto im = b.inv_mass, ii = b.inv_inertia;
  Kokkos::parallel_for("Nscd::delassus", range_t(0, c.n), KOKKOS_LAMBDA(int k) {
    const double n[2] = {nrm(k, 0), nrm(k, 1)}, t[2] = {-nrm(k, 1), nrm(k, 0)};
    const double* dir[2] = {n, t};
    double w[4] = {0, 0, 0, 0};
    for (int side = 0; side < 2; ++side) {
      int bd = cb(k, side);
      if (bd < 0) continue;
      double m = im(bd), i = ii(bd);
      double rx = side ? ab(k, 0) : aa(k, 0), ry = side ? ab(k, 1) : aa(k, 1);
      for (int p = 0; p < 2; ++p)
        for (int q = 0; q < 2; ++q)
          w[2 * p + q] += m * (dir[p][0] * dir[q][0] + dir[p][1] * dir[q][1]) +
                          i * cross(rx, ry, dir[p][0], dir[p][1]) * cross(rx, ry, dir[q][0], dir[q][1]);
    }
    for (int e = 0; e < 4; ++e) W(k, e) = w[e];
  });
}

// v = v_free + M^-1 H R, summed per body over its sorted contacts (no atomics).
inline void Nscd::gather(const Bodies& b, const Contacts& c) {
  auto v = b.v, vf = b.v_free;
  auto st = inc.start, li = inc.list;
  auto cb = c.body;
  auto nrm = c.normal, aa = c.arm_a, ab = c.arm_b, R = c.impulse;
  auto im = b.inv_mass, ii = b.inv_inertia;
  Kokkos::parallel_for("Nscd::gather", range_t(0, b.n), KOKKOS_LAMBDA(int bd) {
    double w[3] = {vf(bd, 0), vf(bd, 1), vf(bd, 2)};
    for (int e = st(bd); e < st(bd + 1); ++e) {
      int k = li(e);
      double sgn = cb(k, 1) == bd ? 1.0 : -1.0;
      double rx = cb(k, 1) == bd ? ab(k, 0) : aa(k, 0), ry = cb(k, 1) == bd ? ab(k, 1) : aa(k, 1);
      double px = sgn * (R(k, 0) * nrm(k, 0) - R(k, 1) * nrm(k, 1));
      double py = sgn * (R(k, 0) * nrm(k, 1) + R(k, 1) * nrm(k, 0));
      w[0] += im(bd) * px;
      w[1] += im(bd) * py;
      w[2] += ii(bd) * cross(rx, ry, px, py);
    }
    v(bd, 0) = w[0];
    v(bd, 1) = w[1];
    v(bd, 2) = w[2];
  });
}

// The colours in order (or reversed), one after the other. A small colour on host
// threads is swept by the calling thread: a launch (fork, barrier, waking the pool)
// costs more than a few hundred local solves. Its contacts share no body, so the
// result is that of the launch, bit for bit.
template <class F>
void Nscd::for_colours(const std::vector<int>& lo, bool reverse, const char* label, const F& f) const {
  const int nc = colouring.groups;
  for (int i = 0; i < nc; ++i) {
    const int col = reverse ? nc - 1 - i : i;
    const int n = lo[col + 1] - lo[col];
    if (n <= inline_max_) {
      for (int e = lo[col]; e < lo[col + 1]; ++e) f(e);
    } else if (n > 0) {
      Kokkos::parallel_for(label, range_t(lo[col], lo[col + 1]), f);
    }
  }
}

// One Gauss-Seidel iteration: the colours in order (reversed on even iterations when
// alternating), all contacts or the compacted active ones.
inline void Nscd::sweep(const Bodies& b, int it, bool full, bool mark, double omega, double threshold) {
  PackedSweep s{packed.body, packed.data, packed.list, b.v, b.inv_mass, b.inv_inertia, b.reach, packed.stamp,
                omega, threshold, it, !full, mark};
  const bool reverse = opt.alternate_order && it > opt.alternate_after && (it - opt.alternate_after) % 2 == 0;
  for_colours(full ? colour_lo_ : active_lo_, reverse, "Nscd::gauss_seidel_colour", s);
}

// All contacts from the same velocities, relaxed, then velocities rebuilt per body.
inline void Nscd::jacobi_iteration(const Bodies& b, const Contacts& c, double dt) {
  if (int(r_next.extent(0)) < c.n) r_next = vec2_v("Nscd::r_next", c.capacity);
  auto rn_ = r_next, R = c.impulse;
  RelVel rel{c.body, c.normal, c.arm_a, c.arm_b, b.v};
  LocalUpdate upd{rel, c.delassus, c.impulse, c.gap, c.mu, 1.0 / dt};
  const double w = opt.relaxation;
  Kokkos::parallel_for("Nscd::jacobi_local", range_t(0, c.n), KOKKOS_LAMBDA(int k) {
    double rn, rt;
    upd(k, rn, rt);
    rn_(k, 0) = rn;
    rn_(k, 1) = rt;
  });
  Kokkos::parallel_for("Nscd::jacobi_relax", range_t(0, c.n), KOKKOS_LAMBDA(int k) {
    R(k, 0) += w * (rn_(k, 0) - R(k, 0));
    R(k, 1) += w * (rn_(k, 1) - R(k, 1));
  });
  gather(b, c);
}

// dt max_b (|dv| + |d omega| reach): the change of the velocity correction, a length.
struct ChangeNorm {
  vec3_v v, vp;
  real_v reach;
  KOKKOS_INLINE_FUNCTION void operator()(int k, double& e) const {
    double dx = v(k, 0) - vp(k, 0), dy = v(k, 1) - vp(k, 1);
    double s = Kokkos::Experimental::sqrt(dx * dx + dy * dy) + Kokkos::Experimental::fabs(v(k, 2) - vp(k, 2)) * reach(k);
    if (s > e) e = s;
  }
};

inline double Nscd::change(const Bodies& b, double dt) {
  ChangeNorm f{b.v, v_prev, b.reach};
  double m = 0;
  if (b.n <= inline_max_) {  // a maximum: the same whatever the order
    for (int k = 0; k < b.n; ++k) f(k, m);
  } else {
    Kokkos::parallel_reduce("Nscd::change", range_t(0, b.n), f, Kokkos::Max<double>(m));
  }
  return m * dt;
}

// How many bodies hold an unconverged solve: those whose own change (ChangeNorm's measure) is
// at least tol, so error >= tol means one at least. An integer sum: any order.
inline int Nscd::bodies_at_or_above(const Bodies& b, double dt, double tol) {
  ChangeNorm f{b.v, v_prev, b.reach};
  int n = 0;
  Kokkos::parallel_reduce("Nscd::bodies_at_or_above", range_t(0, b.n), KOKKOS_LAMBDA(int k, int& m) {
    double e = 0;
    f(k, e);
    m += e * dt >= tol;
  }, n);
  return n;
}

inline double Nscd::predicted_penetration(const Bodies& b, const Contacts& c, double dt) {
  RelVel rel{c.body, c.normal, c.arm_a, c.arm_b, b.v};
  auto gap = c.gap;
  double m = 0;
  Kokkos::parallel_reduce(
      "Nscd::penetration", range_t(0, c.n),
      KOKKOS_LAMBDA(int k, double& p) {
        double un, ut;
        rel(k, un, ut);
        double g = -(gap(k) + dt * un);
        if (g > p) p = g;
      },
      Kokkos::Max<double>(m));
  return m;
}

inline NscdStats Nscd::solve(const Bodies& b, Contacts& c, double dt) {
  NscdStats st;
  st.contacts = c.n;
  // Incidence and colours follow the contact keys only: rebuilt when these changed.
  const bool rebuild = !same_topology || topology_n_ != c.n || topology_bodies_ != b.n;
  if (rebuild) {
    inc.build(b.n, c);
    colours_valid_ = false;
    topology_n_ = c.n;
    topology_bodies_ = b.n;
  }
  prepare(b, c);
  gather(b, c);  // warm-started impulses act on the free velocities
  if (c.n == 0) return st;
  const bool gs = opt.solver == "gauss_seidel";
  fused_guard_.next_solve();
  if (gs && !colours_valid_) {
    colour(b, c, opt.incremental_colours && keep_colours);
  } else if (gs && opt.band_height > 0) {
    // The bands follow the positions, not the keys: grouped again at every solve, so a
    // restart (which colours afresh) sweeps in the uninterrupted run's order.
    colouring.band_height = opt.band_height;
    colouring.regroup(b, c);
    copy_group_offsets();
  }
  if (gs) {
    st.colours = colouring.ncolours;
    packed.reserve(c.n, b.n, colouring.groups);
    packed.pack(c, colouring.order, dt);
    if (opt.active_set || opt.tail_after > 0) Kokkos::deep_copy(packed.stamp, 0);
  }
  st.topology_reused = !rebuild;
  if (int(v_prev.extent(0)) != b.n) v_prev = vec3_v("Nscd::v_prev", b.n);
  const int k = std::max(1, opt.check_every);
  bool active = gs && opt.active_set;  // also switched on for a stalled tail (tail_after)
  // One thread sweeps every colour inline already; a device would run one team only.
  const bool fuse = opt.fused_sweep && kHostExec && exec_t().concurrency() > 1;
  const double threshold = opt.active_fraction * opt.tol / dt;
  double omega = opt.omega, last_err = -1;
  CycleWatch cycle;
  int last_it = 0;
  double plateau_err = -1;  // the change at its last halving, and when
  int plateau_it = 0;
  bool confirm = false;  // the next iteration is a full, measured one (active set)
  momentum_.reset();
  st.converged = false;
  Kokkos::fence();
  Kokkos::Timer clock;
  for (int it = 1; it <= opt.max_iterations; ++it) {
    bool full = !active || it == 1 || confirm;
    int n_active = c.n;
    if (!full) {
      n_active = packed.compact(c.n, it, colouring.colour_start, colouring.groups, active_lo_);
      if (n_active == 0) {  // nothing moved: confirm with a full sweep now
        full = true;
        confirm = true;
        n_active = c.n;
      }
    }
    if (gs && full && fuse && !active && fused_guard_.allowed()) {
      // Up to the next measured iteration in one launch.
      const int it1 = std::min(opt.max_iterations, (it + k - 1) / k * k);
      FusedIterations f{PackedSweep{packed.body, packed.data, packed.list, b.v, b.inv_mass, b.inv_inertia, b.reach,
                                    packed.stamp, omega, threshold, it, false, false},
                        colouring.colour_start, colouring.groups, it, it1, b.n, opt.alternate_order, opt.alternate_after,
                        true, v_prev};
      Kokkos::Timer launch;
      f.run();
      Kokkos::fence();
      const int iters = it1 - it + 1;
      ++st.fused_launches;
      st.fused_stalls += fused_guard_.stalled(launch.seconds(), double(c.n) * iters, double(iters) * (colouring.groups + 1));
      st.updates += double(c.n) * iters;
      it = it1;
    } else {
      const bool measure = confirm || it % k == 0 || it == opt.max_iterations;
      if (!measure) {
        if (gs) sweep(b, it, full, active, omega, threshold);
        else jacobi_iteration(b, c, dt);
        st.updates += n_active;
        st.iterations = it;
        continue;
      }
      Kokkos::deep_copy(v_prev, b.v);
      if (gs) sweep(b, it, full, active, omega, threshold);
      else jacobi_iteration(b, c, dt);
      st.updates += n_active;
    }
    st.iterations = it;
    st.error = change(b, dt);
    const bool was_confirm = confirm;
    confirm = false;
    if (st.error < opt.tol) {
      if (full) {
        st.converged = true;
        break;
      }
      confirm = true;  // the active set says converged: one full sweep must agree
      continue;
    }
    if (was_confirm) continue;  // a confirming sweep is not part of the rate
    // A cycle: Gauss-Seidel with friction can lock into a loop (measured in the paper-scale
    // a = 1 flow: the same change to 10 digits at 100 and 2,000 iterations); no further
    // iteration helps, so stop now and let the caller split or accept. Not before the
    // colour order alternates: that breaks some cycles, and halves the change of others.
    if (opt.cycle_exit && it >= 4 * k + (opt.alternate_order ? opt.alternate_after : 0) && cycle.repeats(st.error)) {
      st.cycled = true;
      break;
    }
    cycle.push(st.error);
    // A plateau: Gauss-Seidel that wanders without converging and without an exact cycle
    // (measured on paper-scale immersed columns: 2,000 iterations on each of 7 split
    // solves). Progress is a halving of the change since the last one; none in the
    // window and no iteration will help.
    if (plateau_err < 0 || st.error < 0.5 * plateau_err) {
      plateau_err = st.error;
      plateau_it = it;
    } else if (opt.plateau_window > 0 && it - plateau_it >= opt.plateau_window) {
      st.plateaued = true;
      break;
    } else if (gs && !active && opt.tail_after > 0 && it - plateau_it >= opt.tail_after) {
      // A stalled solve is held by a few bodies (docs/performance.md): from here on only
      // the contacts around bodies that still move are swept, after one full sweep that
      // marks them; acceptance still needs a full confirming sweep.
      active = true;
      confirm = true;
      st.tail = true;
    }
    if (last_err > 0) {
      st.ratio = std::pow(st.error / last_err, 1.0 / (it - last_it));
      // Over-relaxation that makes the change grow falls back to plain Gauss-Seidel.
      if (omega != 1.0 && st.error > 2.0 * last_err) omega = 1.0;
      // Stagnation: at this rate the cap comes first, so stop and let the caller split.
      // Only past a quarter of the cap: the change of Gauss-Seidel is not monotone, and an
      // early false alarm wastes the iterations done (measured: docs/performance.md).
      if (opt.stagnation_exit && it >= 4 * k && 4 * it >= opt.max_iterations) {
        const double left = st.ratio < 1 ? std::log(opt.tol / st.error) / std::log(st.ratio) : 1e300;
        if (it + left > opt.max_iterations) break;
      }
    }
    // Momentum between checks; never past the last iteration (the solve ends on a sweep).
    if (opt.nesterov && !active && it < opt.max_iterations) {
      const bool grew = last_err > 0 && st.error > last_err;
      if (gs) momentum_.extrapolate(packed.data, kRn, c.n, b.v, b.n, grew);
      else momentum_.extrapolate(c.impulse, 0, c.n, b.v, b.n, grew);
    }
    last_err = st.error;
    last_it = it;
  }
  if (!st.converged) st.held_by = bodies_at_or_above(b, dt, opt.tol);
  if (gs) packed.unpack(c, colouring.order);
  Kokkos::fence();
  st.sweep_seconds = clock.seconds();
  st.penetration = predicted_penetration(b, c, dt);
  return st;
}

inline void Nscd::colour(const Bodies& b, const Contacts& c, bool incremental) {
  colours_valid_ = true;
  colouring.band_height = opt.band_height;
  // Persisting contacts keep their colours while the colour count stays within a
  // quarter of a fresh colouring's (more colours: more launches, smaller colours).
  if (incremental || !keep_colours || !colouring.refresh(b, c, inc)) colouring.run(b, c, inc, incremental);
  if (incremental && 4 * colouring.ncolours > 5 * colouring.fresh_colours_ + 8) colouring.run(b, c, inc, false);
  copy_group_offsets();
}

// Only the groups + 1 offsets cross to the host, into a vector kept across steps.
inline void Nscd::copy_group_offsets() {
  colour_lo_.resize(colouring.groups + 1);
  Kokkos::View<int*, Kokkos::HostSpace, Kokkos::MemoryTraits<Kokkos::Unmanaged>> lo(colour_lo_.data(),
                                                                                     colour_lo_.size());
  Kokkos::deep_copy(lo, Kokkos::subview(colouring.colour_start, Kokkos::make_pair(0, colouring.groups + 1)));
}

inline int Nscd::relieve(const Bodies& b, Contacts& c, double allow, int sweeps) {
  if (c.n == 0 || opt.solver != "gauss_seidel") return 0;
  inc.build(b.n, c);
  colour(b, c, false);
  prepare(b, c);
  packed.reserve(c.n, b.n, colouring.groups);
  packed.pack(c, colouring.order, 1.0);  // the step's terms are not used here
  const int deeper = project(b, c, 0.0, allow, sweeps);
  // The next solve builds its own incidence and colours for its contacts.
  topology_n_ = -1;
  colours_valid_ = false;
  return deeper;
}

inline int Nscd::project(const Bodies& b, const Contacts& c, double dt, double allow, int sweeps) {
  if (c.n == 0 || opt.solver != "gauss_seidel") return 0;
  if (int(proj_g_.extent(0)) < c.n) {
    proj_g_ = real_v("Nscd::proj_g", c.capacity);
    proj_P_ = real_v("Nscd::proj_P", c.capacity);
  }
  if (int(dq_.extent(0)) != b.n) dq_ = vec3_v("Nscd::dq", b.n);
  int deeper = 0;
  PredictGap predict{packed.body, packed.data, colouring.order, c.gap, proj_g_, proj_P_, b.v, dt};
  Kokkos::parallel_reduce("Nscd::predict_gap", range_t(0, c.n), KOKKOS_LAMBDA(int e, int& n) {
    double w = 0;
    predict(e, w);
    n += w > allow;
  }, deeper);
  projection_sweeps_ = 0;
  if (deeper == 0) return 0;
  Kokkos::deep_copy(dq_, 0.0);
  ProjectContact pc{packed.body, packed.data, proj_g_, proj_P_, dq_, b.inv_mass, b.inv_inertia, allow};
  // Sweeps, alternating the colour order, until no contact is deeper than the allowance
  // by more than a tenth of it (checked every 4 sweeps) or the cap: a contact deep in a
  // pile moves every grain above it, which takes tens of sweeps (tests/grains).
  for (int s = 1; s <= sweeps; ++s) {
    projection_sweeps_ = s;
    for_colours(colour_lo_, s % 2 == 0, "Nscd::project_colour", pc);
    if (s % 4 != 0) continue;
    double excess = 0;
    Kokkos::parallel_reduce("Nscd::projection_excess", range_t(0, c.n), pc, Kokkos::Max<double>(excess));
    if (excess <= 0.1 * allow) break;
  }
  auto q = b.q, dq = dq_;
  Kokkos::parallel_for("Nscd::apply_projection", range_t(0, b.n), KOKKOS_LAMBDA(int k) {
    for (int j = 0; j < 3; ++j) q(k, j) += dq(k, j);
  });
  return deeper;
}

}  // namespace talus

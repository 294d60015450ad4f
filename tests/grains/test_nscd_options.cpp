// The options of the coloured Gauss-Seidel solver: over-relaxation stays on the cone,
// the active set and the check interval keep the convergence criterion, an unconverged
// step is split and counted.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "helpers.hpp"
#include "kernels/grains/nscd.hpp"

namespace talus {
namespace {

double rnd(unsigned long long& s) {
  s = s * 6364136223846793005ull + 1442695040888963407ull;
  return double(s >> 11) * 0x1.0p-53;
}

TEST(Relaxation, OmegaOneIsTheIdentityAndRelaxedImpulsesStayOnTheCone) {
  unsigned long long s = 5;
  for (int trial = 0; trial < 5000; ++trial) {
    const double mu = 0.1 + rnd(s), r0n = rnd(s), r0t = mu * r0n * (2 * rnd(s) - 1);
    const double rn = 2 * rnd(s), rt = mu * rn * (2 * rnd(s) - 1);
    double an = rn, at = rt;
    relax_onto_cone(1.0, mu, r0n, r0t, an, at);
    EXPECT_EQ(an, rn);
    EXPECT_EQ(at, rt);
    for (double w : {0.5, 1.3, 1.9}) {
      double bn = rn, bt = rt;
      relax_onto_cone(w, mu, r0n, r0t, bn, bt);
      EXPECT_GE(bn, 0.0);
      EXPECT_LE(std::fabs(bt), mu * bn * (1 + 1e-15));
      const double fn = r0n + w * (rn - r0n), ft = r0t + w * (rt - r0t);
      if (fn >= 0 && std::fabs(ft) <= mu * fn) {  // inside the cone: plain relaxation
        EXPECT_EQ(bn, fn);
        EXPECT_EQ(bt, ft);
      }
    }
  }
}

// A pile of 40 3-disk grains settled in a box (at nscd/tol 1e-6), then given the
// settings s: the contact problem of a resting pile.
// 40 grains settled in a box (1,500 steps, once per process), rebuilt for each caller
// with the settings s (no warm start: the first solve starts cold).
Engine settled_pile(const EngineSettings& s) {
  const double r = 1e-3, W = 0.03;
  const std::vector<SegmentSpec> box{{0, 0, W, 0, 1, false}, {0, 0, 0, 0.3, 1, false}, {W, 0, W, 0.3, 1, false}};
  static std::vector<BodySpec> settled;
  if (settled.empty()) {
    auto settle = test::settings(0, -9.81, 0.9, 0.3);
    settle.tol = 1e-6;
    settle.substep_fraction = 0.125;
    settle.plateau_window = 0;  // the pile these tests were written on
    settle.tail_after = 0;
    Engine e(settle);
    unsigned long long seed = 77;
    for (int i = 0; i < 40; ++i)
      settled.push_back(test::line(0.004 + 0.0075 * (i % 4) + 0.0003 * rnd(seed), 0.004 + 0.007 * (i / 4), 3, r,
                                   6.28 * rnd(seed), 1840.0));
    e.build(settled, box);
    for (int i = 0; i < 1500; ++i) e.step(2e-4);
    auto q = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), e.bodies.q);
    auto v = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), e.bodies.v);
    for (int k = 0; k < e.bodies.n; ++k) {
      settled[k].x = q(k, 0);
      settled[k].y = q(k, 1);
      settled[k].angle = q(k, 2);
      settled[k].vx = v(k, 0);
      settled[k].vy = v(k, 1);
      settled[k].omega = v(k, 2);
    }
  }
  Engine e(s);
  e.build(settled, box);
  return e;
}

EngineSettings pile_settings() {
  auto s = test::settings(0, -9.81, 0.9, 0.3);
  s.tol = 1e-8;
  s.max_iterations = 5000;
  s.substep_fraction = 0.125;
  // At tol 1e-8 the kicked pile's first solves pass 200 iterations without halving their
  // change on the way to converging (1,095 iterations): the options are tested without the
  // plateau exit, which Plateau.* tests on its own.
  s.plateau_window = 0;
  s.tail_after = 0;  // likewise: Tail.* tests it on its own
  return s;
}

// Drops the velocity of grains [first, n) by 5 cm/s so that the next solve must work.
void kick(Engine& e, int first = 0) {
  auto v = e.bodies.v;
  Kokkos::parallel_for(range_t(first, e.bodies.n), KOKKOS_LAMBDA(int k) { v(k, 1) -= 0.05; });
}

// The same settled pile twice (deterministic), grains [first, n) kicked, one step each:
// with the settings s and with the variant sv. dv: the largest velocity difference.
struct KickedPair {
  Engine base, variant;
  StepStats b, v;
  double dv = 0;
};
KickedPair kicked_pair(const EngineSettings& s, const EngineSettings& sv, int first = 0) {
  KickedPair k{settled_pile(s), settled_pile(s), {}, {}, 0};
  k.variant.settings = sv;
  kick(k.base, first);
  kick(k.variant, first);
  k.v = k.variant.step(2e-4);
  k.b = k.base.step(2e-4);
  auto hb = test::read(k.base), hv = test::read(k.variant);
  for (size_t i = 0; i < hb.vx.size(); ++i) k.dv = std::max(k.dv, std::hypot(hb.vx[i] - hv.vx[i], hb.vy[i] - hv.vy[i]));
  return k;
}

TEST(ActiveSet, DoesLessWorkAndStillMeetsTheCriterion) {
  auto s = pile_settings();
  s.omega = 1;
  s.check_every = 1;
  s.active_set = s.alternate_order = s.stagnation_exit = false;
  s.max_splits = 0;
  // The top grains kicked, with and without the active set: the disturbance stays local,
  // so most contacts rest.
  auto sa = s;
  sa.active_set = true;
  const KickedPair k = kicked_pair(s, sa, 36);
  const StepStats &a = k.v, &f = k.b;
  ASSERT_TRUE(a.nscd.converged);
  ASSERT_TRUE(f.nscd.converged);
  EXPECT_LT(a.nscd.error, sa.tol);  // the accepted iteration was a full sweep
  // Some contacts were skipped (on this small pile the saving is a few per cent only:
  // docs/performance.md measures it on a collapse).
  EXPECT_LT(a.nscd.updates, double(a.nscd.contacts) * a.nscd.iterations);
  EXPECT_EQ(f.nscd.updates, double(f.nscd.contacts) * f.nscd.iterations);
  // Both solutions meet the same criterion: their velocities agree to a few tol / dt.
  EXPECT_LT(k.dv * 2e-4, 100 * s.tol);
}

// The active set for a stalled tail only (nscd/tail_after): the pile with its top grains
// kicked, at tol 1e-8, goes past 50 iterations without halving its change on the way to
// converging; from there it sweeps fewer contacts, and it still meets the criterion with a
// full sweep and reaches the plain solve's velocities.
TEST(Tail, StalledSolveSweepsFewerContactsAndStillMeetsTheCriterion) {
  auto s = pile_settings();
  s.max_splits = 0;
  auto st = s;
  st.tail_after = 50;
  const KickedPair k = kicked_pair(s, st, 36);
  ASSERT_TRUE(k.b.nscd.converged);
  ASSERT_TRUE(k.v.nscd.converged);
  EXPECT_FALSE(k.b.nscd.tail);
  EXPECT_TRUE(k.v.nscd.tail);
  EXPECT_LT(k.v.nscd.error, st.tol);  // accepted on a full sweep
  EXPECT_EQ(k.b.nscd.updates, double(k.b.nscd.contacts) * k.b.nscd.iterations);
  // Fewer local solves (on 40 grains a few per cent: most contacts still move; the
  // collapse benchmark measures it on a tall flow, docs/performance.md).
  EXPECT_LT(k.v.nscd.updates, k.b.nscd.updates);
  EXPECT_LT(k.dv * 2e-4, 100 * s.tol);
  std::printf("kicked pile: %d iterations, %.0f updates plain; %d iterations, %.0f updates with the tail; "
              "velocities within %.3g tol / dt\n",
              k.b.nscd.iterations, k.b.nscd.updates, k.v.nscd.iterations, k.v.nscd.updates, k.dv * 2e-4 / s.tol);
}

// Swept by bands (nscd/band_height) instead of by colours alone, the kicked pile's solve
// meets the same criterion and reaches the same velocities to a few tol / dt; its groups
// are more and smaller than the colours.
TEST(Bands, SolveToTheSameVelocitiesAsColours) {
  auto s = pile_settings();
  s.max_splits = 0;
  auto sb = s;
  sb.band_height = 0.004;  // about one grain's width: 10 bands over the pile
  const KickedPair k = kicked_pair(s, sb);
  const StepStats &p = k.b, &b = k.v;
  ASSERT_TRUE(p.nscd.converged);
  ASSERT_TRUE(b.nscd.converged);
  EXPECT_LT(b.nscd.error, sb.tol);
  EXPECT_EQ(b.nscd.colours, p.nscd.colours);  // the same colouring, cut into bands
  EXPECT_EQ(k.base.colouring().groups, k.base.colouring().ncolours);
  EXPECT_GT(k.variant.colouring().groups, 3 * k.variant.colouring().ncolours);
  EXPECT_LT(k.dv * 2e-4, 100 * s.tol);
  std::printf("kicked pile: %d iterations by colours, %d by bands, velocities within %.3g tol / dt\n",
              p.nscd.iterations, b.nscd.iterations, k.dv * 2e-4 / s.tol);
}

// Nesterov momentum (nscd/acceleration): a stack of disks on a floor solved cold from
// rest, where a load change must travel the whole height. Gauss-Seidel needs about n^2
// iterations for that, momentum about n. Both must carry the analytic weight above each
// contact; the momentum must get there in far fewer iterations.
struct StackSolve {
  int iterations;
  bool converged;
  double worst;  // largest |R_n / dt - weight above| / weight over the contacts
};
StackSolve solve_stack(bool nesterov, bool jacobi) {
  const int n = 60;
  const double r = 0.01, rho = 1000.0, g = 9.81, m = rho * M_PI * r * r, dt = 1e-3;
  auto s = test::settings(0, -g, 0.9, 0.3);
  s.tol = jacobi ? 1e-13 : 1e-10;  // relaxed Jacobi changes less per iteration for the same error
  s.max_iterations = 400000;
  s.plateau_window = 0;
  s.cycle_exit = false;
  s.tail_after = 0;  // momentum stops at the tail: this is the momentum alone
  s.nesterov = nesterov;
  if (jacobi) {
    s.solver = "jacobi";
    s.relaxation = 0.5;
  }
  Engine e(s);
  std::vector<BodySpec> b;
  for (int i = 0; i < n; ++i) b.push_back(test::line(0.0, r + 2 * r * i, 1, r, 0.0, rho));
  e.build(b, {{-1.0, 0.0, 1.0, 0.0, 1, false}});
  auto st = e.step(dt);
  auto R = test::host(e.contacts.impulse);
  auto cb = test::host(e.contacts.body);
  EXPECT_EQ(e.contacts.n, n);
  double worst = 0;
  for (int k = 0; k < e.contacts.n; ++k) {
    const int below = cb(k, 0) < 0 ? 0 : cb(k, 1);
    const double weight = (n - below) * m * g;
    worst = std::max(worst, std::fabs(R(k, 0) / dt - weight) / weight);
  }
  return {st.nscd.iterations, st.nscd.converged, worst};
}

TEST(Nesterov, TallStackSolvedColdCarriesTheWeightsInFewerIterations) {
  for (bool jacobi : {false, true}) {
    const StackSolve plain = solve_stack(false, jacobi), acc = solve_stack(true, jacobi);
    std::printf("stack of 60 disks, cold, %s: %d iterations plain, %d with momentum (weights within %.2g, %.2g)\n",
                jacobi ? "Jacobi" : "Gauss-Seidel", plain.iterations, acc.iterations, plain.worst, acc.worst);
    ASSERT_TRUE(plain.converged);
    ASSERT_TRUE(acc.converged);
    EXPECT_LT(acc.worst, 1e-3);
    EXPECT_LT(plain.worst, 1e-3);
    EXPECT_LT(4 * acc.iterations, plain.iterations);
  }
}

// On the kicked pile, momentum meets the same criterion and reaches the same
// velocities; and a solve stopped by its cap ends on a sweep, never on an extrapolated
// state: every impulse in the Coulomb cone.
TEST(Nesterov, KickedPileSameVelocitiesAndImpulsesOnTheCone) {
  auto s = pile_settings();
  s.max_splits = 0;
  auto sa = s;
  sa.nesterov = true;
  const KickedPair k = kicked_pair(s, sa);
  const StepStats &p = k.b, &a = k.v;
  ASSERT_TRUE(p.nscd.converged);
  ASSERT_TRUE(a.nscd.converged);
  EXPECT_LT(a.nscd.error, sa.tol);
  EXPECT_LT(k.dv * 2e-4, 100 * s.tol);
  std::printf("kicked pile: %d iterations plain, %d with momentum, velocities within %.3g tol / dt\n",
              p.nscd.iterations, a.nscd.iterations, k.dv * 2e-4 / s.tol);
  // Capped at a check well inside the momentum's run (the cap is a multiple of check_every).
  for (int cap : {30, 55, 80}) {
    auto sc = sa;
    sc.max_iterations = cap;
    Engine e = settled_pile(sc);
    kick(e);
    auto st = e.step(2e-4);
    EXPECT_FALSE(st.nscd.converged) << cap;
    auto R = test::host(e.contacts.impulse);
    auto mu = test::host(e.contacts.mu);
    for (int k = 0; k < e.contacts.n; ++k) {
      ASSERT_GE(R(k, 0), 0.0) << "cap " << cap << " contact " << k;
      ASSERT_LE(std::fabs(R(k, 1)), mu(k) * R(k, 0) * (1 + 1e-14)) << "cap " << cap << " contact " << k;
    }
  }
}

TEST(CheckEvery, ConvergedIterationCountsAreMultiplesOfK) {
  auto s = pile_settings();
  s.check_every = 7;
  Engine e = settled_pile(s);
  kick(e);
  for (int i = 0; i < 20; ++i) {
    auto st = e.step(2e-4);
    ASSERT_TRUE(st.nscd.converged);
    EXPECT_EQ(st.nscd.iterations % 7, 0) << st.nscd.iterations;
  }
}

TEST(Split, CappedSolvesAreSplitThenAcceptedAndCounted) {
  auto s = pile_settings();
  s.max_iterations = 2;  // far too few: every solve of a loaded pile hits the cap
  s.max_splits = 2;
  Engine e = settled_pile(s);
  kick(e);
  auto st = e.step(2e-4);
  ASSERT_EQ(st.substeps - st.splits, 1);  // a resting pile: one sub-step before splitting
  // Each failed solve becomes two halves, two levels deep: 1 -> 2 -> 4 sub-steps.
  EXPECT_EQ(st.splits, 3);
  EXPECT_EQ(st.substeps, 4);
  EXPECT_EQ(st.unconverged, 4);
  EXPECT_GT(st.worst_error, s.tol / 4);
  EXPECT_EQ(st.total_iterations, 7 * 2);  // 1 + 2 + 4 solves of 2 iterations
  s.max_splits = 0;
  e.settings = s;
  kick(e);
  st = e.step(2e-4);
  EXPECT_EQ(st.splits, 0);
  EXPECT_EQ(st.unconverged, st.substeps);
}

// An unconverged solve reports how many bodies held it: those whose last measured change
// was at least tol, recounted here on the host from the velocities before and after it.
TEST(Split, AnAcceptedUnconvergedSolveCountsTheBodiesThatHeldIt) {
  auto s = pile_settings();
  s.max_splits = 0;
  s.tol = 1e-6;  // the paper's: the kicked pile's later iterations leave a few bodies above it
  for (int cap : {2, 3, 4}) {
    s.max_iterations = cap;
    Engine e = settled_pile(s);
    kick(e, 30);
    auto st = e.step(2e-4);
    ASSERT_EQ(st.substeps, 1);
    ASSERT_FALSE(st.nscd.converged) << cap;
    auto v = test::host(e.bodies.v), vp = test::host(e.solver().v_prev);
    auto reach = test::host(e.bodies.reach);
    int held = 0;
    for (int k = 0; k < e.bodies.n; ++k) {
      const double d = std::hypot(v(k, 0) - vp(k, 0), v(k, 1) - vp(k, 1)) + std::fabs(v(k, 2) - vp(k, 2)) * reach(k);
      held += d * 2e-4 >= s.tol;
    }
    EXPECT_EQ(st.nscd.held_by, held) << cap;
    EXPECT_EQ(st.most_held, held) << cap;
    EXPECT_GE(held, 1) << cap;  // the error is the largest of these changes
    EXPECT_LT(held, e.bodies.n) << cap;
    std::printf("kicked pile capped at %d iterations: %d of %d bodies hold the solve\n", cap, held, e.bodies.n);
  }
}

TEST(CycleWatch, AnExactRepeatIsACycleASlowDecreaseIsNot) {
  CycleWatch w;
  EXPECT_FALSE(w.repeats(1e-6));  // nothing seen yet
  // Slow convergence: each change 1e-9 below the last is no cycle, however long.
  for (int i = 0; i < 100; ++i) {
    const double e = 1e-6 * (1 - 1e-9 * i);
    EXPECT_FALSE(w.repeats(e)) << i;
    w.push(e);
  }
  // A two-cycle: a, b, a.
  CycleWatch c;
  c.push(2.818342262e-6);
  c.push(3.1e-6);
  EXPECT_TRUE(c.repeats(2.818342262e-6));
  // Only the last four count.
  for (double e : {4e-6, 5e-6, 6e-6, 7e-6}) c.push(e);
  EXPECT_FALSE(c.repeats(2.818342262e-6));
  EXPECT_TRUE(c.repeats(4e-6));
}

TEST(Stagnation, GivesUpBeforeTheCapWhenTheRateCannotReachTol) {
  auto s = pile_settings();
  s.tol = 1e-20;  // out of reach in 30 iterations at any rate this pile shows
  s.max_iterations = 30;
  s.stagnation_exit = true;
  Engine e = settled_pile(s);
  kick(e);
  auto st = e.step(2e-4);
  EXPECT_FALSE(st.nscd.converged);
  EXPECT_LT(st.nscd.iterations, s.max_iterations);
}

// A change that no longer halves: with tol out of reach the change of Gauss-Seidel
// floors at round-off, and the plateau exit stops the solve long before the cap, counted;
// without it the solve runs to the cap. A solve that keeps halving its change within the
// window is left as it was, bit for bit (the kicked pile's first solve takes 1,095
// iterations; a window of 50 stops it, and the split halves then take 10).
TEST(Plateau, StopsASolveWhoseChangeNoLongerHalves) {
  auto s = pile_settings();
  s.tol = 1e-20;
  s.max_iterations = 5000;
  s.max_splits = 0;
  s.cycle_exit = false;
  for (int window : {0, 50}) {
    s.plateau_window = window;
    Engine e = settled_pile(s);
    kick(e);
    auto st = e.step(2e-4);
    EXPECT_FALSE(st.nscd.converged);
    if (window == 0) {
      EXPECT_EQ(st.nscd.iterations, s.max_iterations);
      EXPECT_FALSE(st.nscd.plateaued);
    } else {
      EXPECT_LT(st.nscd.iterations, s.max_iterations / 2);
      EXPECT_TRUE(st.nscd.plateaued);
      EXPECT_EQ(st.plateaus, 1);
    }
  }
  auto c = pile_settings();
  Engine a = settled_pile(c), b = settled_pile(c);
  b.settings.plateau_window = 1000;
  for (int i = 0; i < 5; ++i) {
    kick(a);
    kick(b);
    auto sa = a.step(2e-4), sb = b.step(2e-4);
    ASSERT_TRUE(sa.nscd.converged);
    EXPECT_EQ(sa.total_iterations, sb.total_iterations);
    EXPECT_EQ(sb.plateaus, 0);
  }
  auto ha = test::read(a), hb = test::read(b);
  for (size_t k = 0; k < ha.vx.size(); ++k) ASSERT_EQ(ha.vx[k], hb.vx[k]) << k;
}

// One launch per k iterations (one team, barriers between colours) is the per-colour
// sweep, bit for bit, with and without over-relaxation and alternation.
TEST(FusedSweep, EqualsThePerColourSweepBitForBit) {
  for (double omega : {1.0, 1.4}) {
    auto s = pile_settings();
    s.omega = omega;
    s.alternate_order = omega != 1.0;
    s.check_every = 3;
    Engine a = settled_pile(s), b = settled_pile(s);
    a.settings.fused_sweep = false;
    b.settings.fused_sweep = true;
    for (int i = 0; i < 5; ++i) {
      kick(a);
      kick(b);
      auto sa = a.step(2e-4), sb = b.step(2e-4);
      EXPECT_EQ(sa.total_iterations, sb.total_iterations);
    }
    // Fused only when asked and on more than one thread (one thread sweeps inline).
    EXPECT_EQ(a.timers.fused_launches, 0);
    EXPECT_EQ(b.timers.fused_launches > 0, exec_t().concurrency() > 1);
    auto ha = test::read(a), hb = test::read(b);
    for (size_t k = 0; k < ha.vx.size(); ++k) {
      ASSERT_EQ(ha.vx[k], hb.vx[k]) << k;
      ASSERT_EQ(ha.vy[k], hb.vy[k]) << k;
      ASSERT_EQ(ha.w[k], hb.w[k]) << k;
      ASSERT_EQ(ha.x[k], hb.x[k]) << k;
    }
  }
}

// The guard of the fused launch: a launch within its work's time keeps the fusion; one far
// slower (a descheduled thread at the barriers) holds it off for 256 solves, then 512.
TEST(FusedGuard, HoldsTheFusionOffAfterAStallLongerEachTime) {
  FusedGuard g;
  EXPECT_TRUE(g.allowed());
  // 30,000 updates and 75 barriers in 1 ms: 33 ns an update, healthy.
  EXPECT_FALSE(g.stalled(1e-3, 3e4, 75));
  EXPECT_TRUE(g.allowed());
  // The same launch in 300 ms: 4 ms a barrier, a time slice at each.
  EXPECT_TRUE(g.stalled(0.3, 3e4, 75));
  for (long i = 0; i < FusedGuard::kFirstHold; ++i) {
    EXPECT_FALSE(g.allowed()) << i;
    g.next_solve();
  }
  EXPECT_TRUE(g.allowed());
  EXPECT_TRUE(g.stalled(0.3, 3e4, 75));
  long held = 0;
  for (; !g.allowed(); g.next_solve()) ++held;
  EXPECT_EQ(held, 2 * FusedGuard::kFirstHold);
}

// Two disks 5 % of d into each other, at rest, no gravity: the contact solve leaves them
// so (U_n >= 0 holds already), the projection moves them back to the allowance. The
// overlap is measured from the poses; the velocities must stay exactly zero (a position
// shift injects no kinetic energy) and the centre of mass must not move.
TEST(OverlapProjection, PushesAnOverlapBackToTheAllowanceWithoutVelocity) {
  const double r = 1e-3, d = 2 * r, allow = 0.002;
  for (double proj : {0.0, allow}) {
    auto s = test::settings(0, 0, 0.9, 0.3);
    s.overlap_projection = proj;
    Engine e(s);
    e.build({test::line(0, 0, 1, r), test::line(d - 0.05 * d, 0, 1, r)}, {});
    const auto st = e.step(1e-4);
    const auto h = test::read(e);
    const double o = test::measured_overlap(e);
    if (proj == 0) {
      EXPECT_NEAR(o, 0.05 * d, 1e-12 * d);
      EXPECT_EQ(st.projected, 0);
      continue;
    }
    EXPECT_EQ(st.projected, 1);
    EXPECT_NEAR(o, allow * d, 1e-9 * d);  // back to the allowance, not beyond
    EXPECT_NEAR(0.5 * (h.x[0] + h.x[1]), 0.5 * (d - 0.05 * d), 1e-15);
    for (int k = 0; k < 2; ++k) {
      EXPECT_EQ(h.vx[k], 0.0);
      EXPECT_EQ(h.vy[k], 0.0);
      EXPECT_EQ(h.w[k], 0.0);
    }
  }
}

// The settled pile kicked and solved at a loose tolerance, which leaves overlaps: with
// the projection the largest overlap, measured from the poses after every step, stays
// near the allowance; without it, it grows well beyond.
TEST(OverlapProjection, KeepsAKickedPileNearTheAllowance) {
  const double allow = 0.002, d = 2e-3;
  double worst[2] = {0, 0};
  for (int on = 0; on < 2; ++on) {
    auto s = pile_settings();
    s.tol = 1e-5;
    s.overlap_projection = on ? allow : 0.0;
    Engine e = settled_pile(s);
    for (int i = 0; i < 200; ++i) {
      if (i % 20 == 0) kick(e);
      e.step(2e-4);
      if (i >= 5) worst[on] = std::max(worst[on], test::measured_overlap(e));
    }
  }
  std::printf("largest overlap / d: %.3e without, %.3e with the projection\n", worst[0] / d, worst[1] / d);
  EXPECT_LT(worst[1], 1.5 * allow * d);
  EXPECT_GT(worst[0], 2 * worst[1]);
}

}  // namespace
}  // namespace talus

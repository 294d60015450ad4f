// Physics of the dry engine against analytic references (docs/validation.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "helpers.hpp"

namespace talus {
namespace {
using test::line;
using test::read;
using test::settings;

constexpr double g = 9.81;

// Free fall (Moreau-Jean: v_{n+1} = v_n - g dt, y_{n+1} = y_n + dt v_{n+1}).
TEST(FreeFall, DiskAndClusterFollowTheSchemeExactly) {
  for (int n : {1, 3}) {
    Engine e(settings(0, -g, 0.9, 0.3));
    e.build({line(0.0, 1.0, n, 0.01, 0.3)}, {});
    const double dt = 1e-3;
    const int steps = 500;
    for (int i = 0; i < steps; ++i) e.step(dt);
    auto h = read(e);
    double v_exact = -g * dt * steps;
    double y_exact = 1.0 - g * dt * dt * steps * (steps + 1) / 2.0;
    EXPECT_NEAR(h.vy[0], v_exact, 1e-12 * std::fabs(v_exact));
    EXPECT_NEAR(h.y[0], y_exact, 1e-12);
    EXPECT_NEAR(h.x[0], 0.0, 1e-15);
    EXPECT_NEAR(h.th[0], 0.3, 1e-15);  // no torque: the angle does not change
    // Continuous solution within O(dt): y = y0 - g t^2 / 2.
    double t = dt * steps;
    EXPECT_NEAR(h.y[0], 1.0 - 0.5 * g * t * t, 0.5 * g * t * dt * 1.0001);
  }
}

// A 3-disk block lying flat on an incline of angle theta with Coulomb friction mu.
struct Incline {
  double theta, mu;
};
double slide_velocity(const Incline& c, double r, double time, double* drift) {
  Engine e(settings(0, -g, 0.9, c.mu));
  const double L = 10.0, ct = std::cos(c.theta), st = std::sin(c.theta);
  // Segment from (0, 0) down to the right; the block touches it with zero gap.
  SegmentSpec seg{-1.0 * ct, 1.0 * st, L * ct, -L * st, 1, false};
  double nx = st, ny = ct;  // upward normal of the incline
  e.build({line(r * nx, r * ny, 3, r, -c.theta)}, {seg});
  auto h0 = read(e);
  const double dt = 1e-3;
  for (int i = 0; i < int(std::round(time / dt)); ++i) e.step(dt);
  auto h = read(e);
  if (drift) *drift = std::hypot(h.x[0] - h0.x[0], h.y[0] - h0.y[0]);
  return h.vx[0] * ct - h.vy[0] * st;  // velocity down the slope
}

// Preparation damping (EngineSettings::damping, column/preparation_damping): a body pressed
// by a contact loses velocity as 1 / (1 + c dt) a step; a body falling free, or only near
// another (inside the alert distance, no impulse), keeps the undamped scheme bit for bit.
TEST(Damping, PressedBodyDecaysAsTheSchemeFreeOnesAreUntouched) {
  const double r = 0.01, dt = 1e-3, c = 20.0, v0 = 0.5;
  const int steps = 200;
  SegmentSpec floor{-10.0, 0.0, 10.0, 0.0, 1, false};
  // A 3-disk block at height y above the floor, moving sideways at v0.
  auto block = [&](double damping, double gy, double y, double mu) {
    auto s = settings(0, gy, mu, mu);
    s.damping = damping;
    Engine e(s);
    e.build({line(0.0, y, 3, r)}, {floor});
    Kokkos::deep_copy(Kokkos::subview(e.bodies.v, 0, 0), v0);
    for (int i = 0; i < steps; ++i) e.step(dt);
    return read(e);
  };
  // Sliding on a frictionless floor: pressed (R_n = m g dt), so only the damping slows it.
  const auto undamped = block(0.0, -g, r, 0.0), damped = block(c, -g, r, 0.0);
  EXPECT_NEAR(undamped.vx[0], v0, 1e-12);
  EXPECT_NEAR(damped.vx[0], v0 * std::pow(1.0 + c * dt, -steps), 1e-12);
  EXPECT_NEAR(damped.vy[0], 0.0, 1e-12);  // the contact still holds: no sinking
  // Falling free, and drifting inside the alert distance of the floor without gravity (a
  // contact is detected, no impulse): the same bits as without damping.
  for (auto [gy, y] : {std::pair{-g, 1.0}, std::pair{0.0, r * 1.2}}) {
    const auto a = block(0.0, gy, y, 0.3), b = block(c, gy, y, 0.3);
    EXPECT_EQ(a.vx[0], b.vx[0]) << gy;
    EXPECT_EQ(a.vy[0], b.vy[0]) << gy;
    EXPECT_EQ(a.y[0], b.y[0]) << gy;
  }
}

TEST(Incline, BlockSlidesWithCoulombAcceleration) {
  for (Incline c : {Incline{M_PI / 6, 0.3}, Incline{M_PI / 6, 0.5}, Incline{M_PI / 4, 0.5}}) {
    double a_exact = g * (std::sin(c.theta) - c.mu * std::cos(c.theta));
    double v = slide_velocity(c, 0.01, 1.0, nullptr);
    EXPECT_NEAR(v / 1.0, a_exact, 1e-3 * a_exact) << "theta " << c.theta << " mu " << c.mu;
  }
}

TEST(Incline, BlockSticksBelowTheFrictionAngle) {
  double drift = 1;
  double v = slide_velocity({M_PI / 6, 0.6}, 0.01, 1.0, &drift);
  EXPECT_LT(drift, 1e-9);
  EXPECT_LT(std::fabs(v), 1e-9);
}

TEST(Incline, DiskRollsWithoutSlip) {
  for (double theta : {10.0, 20.0, 30.0}) {
    double th = theta * M_PI / 180;
    Engine e(settings(0, -g, 0.9, 0.5));  // mu = 0.5 > tan(theta)/3
    const double r = 0.01, ct = std::cos(th), st = std::sin(th);
    SegmentSpec seg{-ct, st, 10 * ct, -10 * st, 1, false};
    e.build({line(r * st, r * ct, 1, r)}, {seg});
    const double dt = 1e-3;
    for (int i = 0; i < 1000; ++i) e.step(dt);
    auto h = read(e);
    double v = h.vx[0] * ct - h.vy[0] * st;
    double a_exact = 2.0 / 3.0 * g * st;
    EXPECT_NEAR(v, a_exact, 5e-3 * a_exact) << theta;
    EXPECT_NEAR(h.w[0] * r, -v, 1e-6 * v);  // rolling: omega r = -v (clockwise going right)
  }
}

TEST(Stack, ColumnOfDisksStaysAtRestAndCarriesTheWeightAbove) {
  const int n = 10;
  const double r = 0.01, rho = 1000.0, m = rho * M_PI * r * r;
  Engine e(settings(0, -g, 0.9, 0.3));
  std::vector<BodySpec> b;
  for (int i = 0; i < n; ++i) b.push_back(line(0.0, r + 2 * r * i, 1, r, 0.0, rho));
  e.build(b, {{-1.0, 0.0, 1.0, 0.0, 1, false}});
  auto h0 = read(e);
  const double dt = 1e-3;
  for (int i = 0; i < 1000; ++i) e.step(dt);
  auto h = read(e);
  for (int i = 0; i < n; ++i) {
    EXPECT_LT(std::hypot(h.x[i] - h0.x[i], h.y[i] - h0.y[i]), 1e-9) << i;
  }
  auto key = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), e.contacts.key);
  auto R = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), e.contacts.impulse);
  auto cb = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), e.contacts.body);
  ASSERT_EQ(e.contacts.n, n);  // n-1 disk-disk contacts and one with the floor
  for (int k = 0; k < e.contacts.n; ++k) {
    // Contact below body b carries the weight of bodies b..n-1.
    int below = cb(k, 0) < 0 ? 0 : cb(k, 1);
    double weight = (n - below) * m * g;
    EXPECT_NEAR(R(k, 0) / dt, weight, 1e-6 * weight) << "contact " << k;
    EXPECT_NEAR(R(k, 1), 0.0, 1e-12);
  }
}

// The relaxed Jacobi variant reaches the same static solution as Gauss-Seidel.
TEST(Stack, JacobiVariantCarriesTheSameWeights) {
  const int n = 6;
  const double r = 0.01, rho = 1000.0, m = rho * M_PI * r * r;
  auto s = settings(0, -g, 0.9, 0.3);
  s.solver = "jacobi";
  s.relaxation = 0.5;
  Engine e(s);
  std::vector<BodySpec> b;
  for (int i = 0; i < n; ++i) b.push_back(line(0.0, r + 2 * r * i, 1, r, 0.0, rho));
  e.build(b, {{-1.0, 0.0, 1.0, 0.0, 1, false}});
  const double dt = 1e-3;
  for (int i = 0; i < 200; ++i) e.step(dt);
  auto R = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), e.contacts.impulse);
  auto cb = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), e.contacts.body);
  ASSERT_EQ(e.contacts.n, n);
  for (int k = 0; k < e.contacts.n; ++k) {
    int below = cb(k, 0) < 0 ? 0 : cb(k, 1);
    double weight = (n - below) * m * g;
    EXPECT_NEAR(R(k, 0) / dt, weight, 1e-6 * weight) << "contact " << k;
  }
  auto h = read(e);
  EXPECT_LT(std::fabs(h.y[n - 1] - (r + 2 * r * (n - 1))), 1e-9);
}

TEST(Collision, HeadOnInelasticClustersConserveMomentum) {
  Engine e(settings(0, 0, 0.9, 0.3));
  const double r = 0.01;
  auto a = line(-0.05, 0.0, 3, r), b = line(0.05, 0.0, 4, r);
  a.vx = 1.0;
  b.vx = -0.5;
  e.build({a, b}, {});
  auto m = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), e.bodies.mass);
  auto h0 = read(e);
  double p0 = m(0) * h0.vx[0] + m(1) * h0.vx[1];
  for (int i = 0; i < 400; ++i) e.step(1e-4);  // they meet after 200 steps
  auto h = read(e);
  double p = m(0) * h.vx[0] + m(1) * h.vx[1];
  EXPECT_NEAR(p, p0, 1e-12 * std::fabs(p0));
  EXPECT_NEAR(m(0) * h.vy[0] + m(1) * h.vy[1], 0.0, 1e-15);
  // Perfectly inelastic: no rebound. Plain Gauss-Seidel solves one contact exactly;
  // over-relaxed, it stops once an iteration changes velocities by less than tol/dt, with
  // an error of that order left (measured 1.7e-10 m/s at omega 1.4, tol/dt 1e-8 m/s).
  const double v_err = e.settings.omega == 1.0 ? 1e-12 : e.settings.tol / 1e-4;
  EXPECT_NEAR(h.vx[1] - h.vx[0], 0.0, v_err);
  EXPECT_NEAR(h.vx[0], p0 / (m(0) + m(1)), v_err);
}

// An off-centre impact without gravity: a spinning 3-disk grain strikes the lowest disk
// of a 4-disk grain that stands across its path, far below that grain's centre. The two
// impulses of a contact act at one point, so the linear momentum and the angular
// momentum about any fixed point are conserved to round-off (Moreau-Jean moves bodies
// with the new velocity: the arms of step n make the torque). Measured from the disk
// positions: no step closes more than a pair's gap, and after the impact none overlaps.
TEST(Collision, OffCentreImpactConservesMomentaAndDoesNotApproach) {
  Engine e(settings(0, 0, 0.9, 0.3));
  const double r = 0.01, dt = 1e-4, ox = 0.3, oy = -0.2;  // (ox, oy): the fixed point
  auto a = line(-0.05, 0.0, 3, r), b = line(0.05, 0.025, 4, r, M_PI / 2);
  a.vx = 1.0;
  a.omega = 2.0;
  b.vx = -0.5;
  b.vy = 0.1;
  e.build({a, b}, {});
  auto m = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), e.bodies.mass);
  auto I = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), e.bodies.inertia);
  struct Momenta {
    double px = 0, py = 0, L = 0, size = 0;  // size: sum of |terms|, the round-off scale of L
  };
  auto momenta = [&](const test::HostBodies& h) {
    Momenta p;
    for (int k = 0; k < 2; ++k) {
      p.px += m(k) * h.vx[k];
      p.py += m(k) * h.vy[k];
      const double orbit = m(k) * ((h.x[k] - ox) * h.vy[k] - (h.y[k] - oy) * h.vx[k]);
      p.L += orbit + I(k) * h.w[k];
      p.size += std::fabs(orbit) + std::fabs(I(k) * h.w[k]);
    }
    return p;
  };
  auto h0 = read(e);
  const Momenta p0 = momenta(h0);
  // Disk centres in the body frame, and their bodies.
  auto off = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), e.disks.offset);
  auto db = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), e.disks.body);
  // Pairs of disks (one of each grain) nearer than r / 100 at the start of a step: none
  // approaches faster than its gap closes in the step.
  int impact_step = -1, near_after = 0;
  double worst_approach = -1, worst_overlap = 0;
  test::HostBodies h = h0;
  for (int step = 0; step < 1200; ++step) {  // they meet near step 400
    const test::HostBodies before = h;
    e.step(dt);
    h = read(e);
    for (int i = 0; i < e.disks.n; ++i)
      for (int j = 0; j < e.disks.n; ++j) {
        if (db(i) != 0 || db(j) != 1) continue;
        // Disk centres at the start of the step, the normal from i to j, the contact point.
        double xi, yi, xj, yj;
        test::disk_centre(before.x[0], before.y[0], before.th[0], off(i, 0), off(i, 1), xi, yi);
        test::disk_centre(before.x[1], before.y[1], before.th[1], off(j, 0), off(j, 1), xj, yj);
        const double dist = std::hypot(xj - xi, yj - yi), nx = (xj - xi) / dist, ny = (yj - yi) / dist;
        const double gap = dist - 2 * r;
        if (gap > 0.01 * r) continue;
        const double px = xi + r * nx, py = yi + r * ny;
        auto point_v = [&](int k, double& vx, double& vy) {  // v + omega x (p - centre), after the step
          vx = h.vx[k] - h.w[k] * (py - before.y[k]);
          vy = h.vy[k] + h.w[k] * (px - before.x[k]);
        };
        double vax, vay, vbx, vby;
        point_v(0, vax, vay);
        point_v(1, vbx, vby);
        const double un = (vbx - vax) * nx + (vby - vay) * ny;
        worst_approach = std::max(worst_approach, -un - std::max(gap, 0.0) / dt);
        if (impact_step >= 0 && step > impact_step) {
          ++near_after;
          worst_overlap = std::max(worst_overlap, -gap);
        }
        if (impact_step < 0 && gap + un * dt < 1e-6 * r) impact_step = step;
      }
  }
  EXPECT_GE(impact_step, 0);  // the impact happened ...
  EXPECT_GT(near_after, 0);   // ... and the pair was watched after it
  EXPECT_LT(worst_overlap, 1e-9 * r);
  EXPECT_LT(worst_approach, 1e-7);  // m/s, against an impact speed of 1.5 m/s
  const Momenta p = momenta(h);
  EXPECT_NEAR(p.px, p0.px, 1e-13 * std::fabs(p0.px));
  EXPECT_NEAR(p.py, p0.py, 1e-13 * std::fabs(p0.px));
  EXPECT_NEAR(p.L, p0.L, 1e-13 * p0.size);
  // It was off-centre: the impact changed both spins and sent b's centre off its line.
  EXPECT_GT(std::fabs(h.w[1]), 1.0);
  EXPECT_GT(std::fabs(h.w[0] - a.omega), 1.0);
  EXPECT_GT(std::fabs(h.vy[1] - b.vy), 0.01);
}

// A hundred and twenty grains dropped in a closed box: the scheme dissipates, to the
// residual work of solves stopped at their error.
TEST(Deposition, BoxOfGrainsIsDissipativeWithSmallOverlap) {
  Engine e(settings(0, -g, 0.9, 0.3));
  e.settings.tol = 1e-9;
  e.settings.substep_fraction = 0.125;
  const double r = 1.075e-3, W = 0.06;
  std::vector<BodySpec> b;
  unsigned long long s = 12345;
  auto rnd = [&]() {
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    return double(s >> 11) * 0x1.0p-53;
  };
  for (int i = 0; i < 120; ++i) {
    int n = rnd() < 0.21 ? 4 : 3;
    b.push_back(line(0.006 + 0.008 * (i % 6) + 0.0005 * rnd(), 0.005 + 0.0085 * (i / 6), n,
                     r * (1 + 0.05 * rnd()), 2 * M_PI * rnd(), 1840.0));
  }
  const double H = 0.5;
  e.build(b, {{0, 0, W, 0, 1, false}, {0, 0, 0, H, 1, false}, {W, 0, W, H, 1, false}, {0, H, W, H, 1, false}});
  const double dt = 2e-4;
  // Perfectly inelastic contacts make no energy: a step raises E_k + E_p only by the work
  // of what its solve left unsolved, each layer's impulses (the weight above it, times dt)
  // acting through the step's error err (a length), so by about M g err per layer of the
  // pile. err is tol, or the larger error of a solve accepted unconverged (on its cap, a
  // cycle or a plateau): about a third of these steps are. The layers are counted in the
  // settled pile, after the run.
  const double E0 = energies(e).ep + energies(e).ek();
  double e_prev = E0, max_overlap = 0, worst_err = 0, risen = 0;
  std::vector<double> rise_per_err;  // rise / (M g err) of each step
  for (int i = 0; i < 2500; ++i) {
    const StepStats st = e.step(dt);
    max_overlap = std::max(max_overlap, test::measured_overlap(e));  // the positions, not the solver's estimate
    const auto en = energies(e);
    const double err = std::max(e.settings.tol, st.worst_error);
    worst_err = std::max(worst_err, err);
    const double rise = en.ep + en.ek() - e_prev;
    rise_per_err.push_back(rise / (en.mass * g * err));
    risen += std::max(rise, 0.0);
    e_prev = en.ep + en.ek();
  }
  auto en = energies(e);
  const auto h = read(e);
  const double layers = (*std::max_element(h.y.begin(), h.y.end()) + 5 * r) / (2 * r);  // above the top disk
  const double worst = *std::max_element(rise_per_err.begin(), rise_per_err.end()) / layers;
  EXPECT_LT(max_overlap, 0.01 * 2 * r);
  // The bound is only as good as the errors it is given. Solves accepted unconverged in the
  // impacts reach 1.8e-6 to 1.3e-5 m over the bundles (the cap at this tol); none may reach
  // 5 % d. The sum below does not depend on them.
  EXPECT_LT(worst_err, 0.05 * 2 * r);
  // Measured 0.16-1.28 over the baseline and the five slow-labelled solver bundles, 0.12-0.98
  // over four of them at 1e-7 m. An impulse 2 % too strong (a restitution of 0.02) fails all
  // three: 2.9 here, accepted errors of 1.4e-3 m, and rises 1e4 times the energy lost.
  EXPECT_LT(worst, 2.0);
  // All the rises together are a trace of the energy lost (measured 2e-6 to 4.4e-5 of it over
  // the bundles at this tol; 1e-4 to 5e-4 at 1e-7 m, so this bound is for this tol only).
  EXPECT_LT(risen, 2e-4 * (E0 - en.ep - en.ek()));
  EXPECT_LT(en.ek(), 1e-3 * std::fabs(en.ep));  // it has come (nearly) to rest
}

}  // namespace
}  // namespace talus

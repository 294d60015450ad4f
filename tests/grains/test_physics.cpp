// Physics of the dry engine against analytic references (tests/../benchmarks.md).
#include <gtest/gtest.h>

#include <cmath>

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
  EXPECT_NEAR(h.vx[1] - h.vx[0], 0.0, 1e-12);  // perfectly inelastic: no rebound
  EXPECT_NEAR(h.vx[0], p0 / (m(0) + m(1)), 1e-12);
}

// A hundred and twenty grains dropped in a closed box. With a converged contact
// solve the scheme dissipates; at nscd/tol = 1e-7 m, rises of up to 1e-4 of E_p per
// step were measured (GS residual work), so the test solves to 1e-9 m.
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
  double e_prev = 1e300, max_pen = 0, max_rise = 0;
  for (int i = 0; i < 2500; ++i) {
    auto st = e.step(dt);
    max_pen = std::max(max_pen, st.nscd.penetration);
    auto en = energies(e);
    double tot = en.ep + en.ek();
    max_rise = std::max(max_rise, tot - e_prev);
    e_prev = tot;
  }
  auto en = energies(e);
  EXPECT_LT(max_pen, 0.01 * 2 * r);
  // E_k + E_p never increases (to round-off of the energy sums).
  EXPECT_LT(max_rise, 1e-6 * std::fabs(en.ep));
  EXPECT_LT(en.ek(), 1e-3 * std::fabs(en.ep));  // it has come (nearly) to rest
}

}  // namespace
}  // namespace talus

// Sleeping bodies (nscd/sleep_speed, kernels/grains/sleep.hpp): a pile at rest leaves the
// contact problem with its loads held, and comes back when a support goes or an impact
// reaches it, so that what moves does as it would without sleeping.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "helpers.hpp"

namespace talus {
namespace {
using test::host;
using test::line;
using test::read;
using test::settings;

constexpr double g = 9.81;

EngineSettings sleepy(double mu_grain, double mu_wall) {
  EngineSettings s = settings(0, -g, mu_grain, mu_wall);
  s.sleep_speed = 0.01;  // x sqrt(g d)
  s.sleep_steps = 20;
  return s;
}

// A column of disks standing on the floor falls asleep: nothing is left to solve, nothing
// moves, and the held contacts keep the weights they carried.
TEST(Sleep, StackSleepsWithItsLoadsHeld) {
  const int n = 10;
  const double r = 0.01, rho = 1000.0, m = rho * M_PI * r * r, dt = 1e-3;
  Engine e(sleepy(0.9, 0.3));
  std::vector<BodySpec> b;
  for (int i = 0; i < n; ++i) b.push_back(line(0.0, r + 2 * r * i, 1, r, 0.0, rho));
  e.build(b, {{-1.0, 0.0, 1.0, 0.0, 1, false}});
  const auto h0 = read(e);
  StepStats st;
  for (int i = 0; i < 100; ++i) st = e.step(dt);
  EXPECT_EQ(st.asleep, n);
  EXPECT_EQ(e.contacts.n, 0);  // static with static: no contact to solve
  EXPECT_EQ(st.nscd.iterations, 0);
  const auto h = read(e);
  for (int i = 0; i < n; ++i) EXPECT_LT(std::hypot(h.x[i] - h0.x[i], h.y[i] - h0.y[i]), 1e-9) << i;
  ASSERT_EQ(e.held.n, n);
  auto key = host(e.held.key);
  auto f = host(e.held.force);
  const long long stride = e.disks.n + e.segments.n;
  for (int k = 0; k < n; ++k) {
    // Disk-disk keys are (lower disk, upper disk); the floor's is (disk, n + segment).
    const int i = int(key(k) / stride), col = int(key(k) % stride);
    const int above = col < e.disks.n ? n - col : n - i;  // bodies resting on this contact
    EXPECT_NEAR(f(k, 0), above * m * g, 1e-6 * above * m * g) << "held contact " << k;
  }
}

// The floor under a sleeping column goes (a gate): the column wakes and falls freely,
// exactly as the scheme's free fall (v_n = -n g dt, y_n = y_0 - g dt^2 n (n + 1) / 2).
TEST(Sleep, RemovedSupportWakesAFreeFall) {
  const int n = 5;
  const double r = 0.01, dt = 1e-3;
  Engine e(sleepy(0.9, 0.3));
  std::vector<BodySpec> b;
  for (int i = 0; i < n; ++i) b.push_back(line(0.0, r + 2 * r * i, 1, r));
  e.build(b, {{-1.0, 0.0, 1.0, 0.0, 1, true}});
  StepStats st;
  for (int i = 0; i < 60; ++i) st = e.step(dt);
  ASSERT_EQ(st.asleep, n);
  const auto h0 = read(e);
  e.set_segment_active(0, false);
  const int steps = 10;
  for (int i = 0; i < steps; ++i) st = e.step(dt);
  EXPECT_EQ(st.asleep, 0);
  // The held weights warm-start the first solve after the wake, which takes them back to
  // zero within its tolerance (tol, a length: tol / dt in the velocities), each step's error
  // adding up.
  const auto h = read(e);
  const double tol = e.settings.tol;
  for (int i = 0; i < n; ++i) {
    EXPECT_NEAR(h.vy[i], -steps * g * dt, 2 * steps * tol / dt) << i;
    EXPECT_NEAR(h.y[i], h0.y[i] - g * dt * dt * steps * (steps + 1) / 2, steps * steps * tol) << i;
  }
}

// A disk fired along a frictionless floor into a sleeping row of touching disks: a
// perfectly inelastic impact sets the whole row moving at V / (n + 1) with the momentum
// conserved, as without sleeping. A row that stayed asleep would stop the disk dead.
TEST(Sleep, ImpactOnASleepingRowSharesTheMomentum) {
  const int n = 6;
  const double r = 0.01, dt = 1e-3, V = 0.5;
  for (bool sleep : {false, true}) {
    EngineSettings s = sleepy(0.0, 0.0);
    if (!sleep) s.sleep_speed = 0;
    Engine e(s);
    std::vector<BodySpec> b;
    for (int i = 0; i < n; ++i) b.push_back(line(2 * r * i, r, 1, r));
    BodySpec shot = line(-0.04, r, 1, r);
    shot.vx = V;
    b.push_back(shot);
    e.build(b, {{-1.0, 0.0, 1.0, 0.0, 1, false}});
    StepStats st;
    int most_asleep = 0;
    for (int i = 0; i < 75; ++i) {  // the shot meets the row after about 60 steps
      st = e.step(dt);
      most_asleep = std::max(most_asleep, st.asleep);
    }
    if (sleep) EXPECT_EQ(most_asleep, n) << "the row fell asleep before the impact";
    const auto h = read(e);
    double p = 0;
    for (int i = 0; i <= n; ++i) p += h.vx[i];  // equal masses
    EXPECT_NEAR(p, V, 1e-9) << (sleep ? "sleeping" : "awake");
    for (int i = 0; i <= n; ++i) EXPECT_NEAR(h.vx[i], V / (n + 1), 1e-6) << (sleep ? "sleeping " : "awake ") << i;
    EXPECT_LT(test::measured_overlap(e), 1e-3 * r);
  }
}

}  // namespace
}  // namespace talus

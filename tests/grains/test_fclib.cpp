// The exported FCLIB problem is the one talus solved: W and q agree with an assembly
// from the body and contact data made here, u = W r + q (recomputed from the stored
// CSC matrix) is the relative velocity of the solved bodies, and it satisfies the
// Signorini-Coulomb law at talus' impulses.
#include <gtest/gtest.h>

#include <cmath>
#include <unistd.h>

#include <cstdio>

#include "helpers.hpp"
#include "io/fclib.hpp"
#include "io/h5.hpp"

namespace talus {
namespace {

TEST(Fclib, ExportedProblemIsSolvedByTheImpulses) {
  // A small heap of 3-disk grains on a floor, staggered rows like bricks: contacts
  // share bodies, and the arms of off-centre contacts give the W entries a torque part.
  const int nd = 3;
  const double r = 0.005, rho = 1000.0, dt = 1e-3;
  Engine e(test::settings(0, -9.81, 0.5, 0.3));
  std::vector<BodySpec> b;
  for (int i = 0; i < 12; ++i)
    b.push_back(test::line(0.032 * (i % 4) + 0.016 * (i / 4 % 2), r + 0.0001 + 0.0101 * (i / 4), nd, r, 0.0, rho));
  e.build(b, {{-1, 0, 1, 0, 1, false}});
  for (int i = 0; i < 50; ++i) e.step(dt);
  std::string path = "fclib_test_" + std::to_string(::getpid()) + ".h5";
  e.after_solve = [path](const Engine& en, double h) { write_fclib(path, en, h); };
  ASSERT_EQ(e.step(dt).substeps, 1);  // the exported contacts are still the engine's
  h5::File f(path, false);
  int m = 0, dim = 0;
  f.read("fclib_local/W/m", &m);
  f.read("fclib_local/spacedim", &dim);
  EXPECT_EQ(dim, 2);
  EXPECT_EQ(f.attr_num("talus_dt"), dt);
  const int nc = e.contacts.n;
  ASSERT_GT(m, 20);
  ASSERT_EQ(m, 2 * nc);
  std::vector<int> p(m + 1);
  f.read("fclib_local/W/p", p.data());
  ASSERT_EQ(p[0], 0);
  std::vector<int> rows(p[m]);
  std::vector<double> x(p[m]), q(m), mu(nc), rr(m), u(m);
  f.read("fclib_local/W/i", rows.data());
  f.read("fclib_local/W/x", x.data());
  f.read("fclib_local/vectors/q", q.data());
  f.read("fclib_local/vectors/mu", mu.data());
  f.read("solution/r", rr.data());
  f.read("solution/u", u.data());
  std::remove(path.c_str());

  // Independent assembly. Mass and inertia of a line of nd touching disks of radius r:
  // m = nd rho pi r^2, I = m r^2 (1/2 + (nd^2 - 1)/3) (parallel axes, offsets 2 r k).
  const double mass = nd * rho * M_PI * r * r, inertia = mass * r * r * (0.5 + (nd * nd - 1) / 3.0);
  auto cb = test::host(e.contacts.body);
  auto nrm = test::host(e.contacts.normal);
  auto arm_a = test::host(e.contacts.arm_a);
  auto arm_b = test::host(e.contacts.arm_b);
  auto gap = test::host(e.contacts.gap);
  auto R = test::host(e.contacts.impulse);
  auto vf = test::host(e.bodies.v_free);
  auto vend = test::host(e.bodies.v);
  const int nb = e.bodies.n;
  // Velocity (n, t) of body b's point at the contact relative to body a's, t = (-n_y, n_x),
  // from body velocities V (vx, vy, omega per body): a point at arm s moves at v + omega x s.
  auto relative = [&](int k, const std::vector<double>& V, int row) {
    const double nx = nrm(k, 0), ny = nrm(k, 1), dx = row ? -ny : nx, dy = row ? nx : ny;
    auto point = [&](int body, double sx, double sy) {
      return (V[3 * body] - V[3 * body + 2] * sy) * dx + (V[3 * body + 1] + V[3 * body + 2] * sx) * dy;
    };
    double s = point(cb(k, 1), arm_b(k, 0), arm_b(k, 1));
    if (cb(k, 0) >= 0) s -= point(cb(k, 0), arm_a(k, 0), arm_a(k, 1));
    return s;
  };
  auto velocities = [&](const auto& v) {
    std::vector<double> V(3 * nb);
    for (int k = 0; k < nb; ++k)
      for (int a = 0; a < 3; ++a) V[3 * k + a] = v(k, a);
    return V;
  };
  auto gap_term = [&](int k, int row) { return row == 0 && gap(k) > 0 ? gap(k) / dt : 0.0; };
  const auto Vfree = velocities(vf), Vend = velocities(vend);
  double scale = 0;
  for (int c = 0; c < m; ++c) scale = std::max(scale, std::fabs(relative(c / 2, Vfree, c % 2) + gap_term(c / 2, c % 2)));
  ASSERT_GT(scale, 0);
  const double exact = 1e-10 * scale;  // identities: round-off only
  const double tol = 1e-6 * scale;     // the contact law, solved to nscd/tol
  // Column (l, j) of W: the relative velocities caused by a unit impulse along n (j = 0)
  // or t (j = 1) of contact l, +P on body b and -P on body a at the contact point.
  std::vector<double> Wcol(m);
  double wscale = 0;
  for (int col = 0; col < m; ++col) {
    const int l = col / 2;
    const double nx = nrm(l, 0), ny = nrm(l, 1);
    const double Px = col % 2 ? -ny : nx, Py = col % 2 ? nx : ny;
    std::vector<double> dV(3 * nb, 0.0);
    for (int side = 0; side < 2; ++side) {
      const int body = cb(l, side);
      if (body < 0) continue;
      const double sign = side ? 1.0 : -1.0, sx = side ? arm_b(l, 0) : arm_a(l, 0), sy = side ? arm_b(l, 1) : arm_a(l, 1);
      dV[3 * body] += sign * Px / mass;
      dV[3 * body + 1] += sign * Py / mass;
      dV[3 * body + 2] += sign * (sx * Py - sy * Px) / inertia;
    }
    for (int row = 0; row < m; ++row) Wcol[row] = relative(row / 2, dV, row % 2);
    // The stored column, dense.
    std::vector<double> stored(m, 0.0);
    for (int e2 = p[col]; e2 < p[col + 1]; ++e2) {
      ASSERT_GE(rows[e2], 0);
      ASSERT_LT(rows[e2], m);
      stored[rows[e2]] += x[e2];
    }
    for (int row = 0; row < m; ++row) {
      wscale = std::max(wscale, std::fabs(Wcol[row]));
      EXPECT_NEAR(stored[row], Wcol[row], 1e-12 / mass) << "W(" << row << ", " << col << ")";
    }
  }
  EXPECT_GT(wscale, 1.0 / mass);  // W is not trivially small
  // q: the free relative velocity with the gap prediction; r: the engine's impulses.
  for (int c = 0; c < m; ++c) {
    EXPECT_NEAR(q[c], relative(c / 2, Vfree, c % 2) + gap_term(c / 2, c % 2), exact) << "q " << c;
    EXPECT_EQ(rr[c], R(c / 2, c % 2)) << "r " << c;
  }
  // u = W r + q from the stored problem: the exported u, and the relative velocity of
  // the bodies as the solve left them.
  std::vector<double> Wr = q;
  for (int col = 0; col < m; ++col)
    for (int e2 = p[col]; e2 < p[col + 1]; ++e2) Wr[rows[e2]] += x[e2] * rr[col];
  for (int c = 0; c < m; ++c) {
    EXPECT_NEAR(Wr[c], u[c], exact) << "u " << c;
    EXPECT_NEAR(Wr[c], relative(c / 2, Vend, c % 2) + gap_term(c / 2, c % 2), exact) << "u " << c;
  }
  int pressed = 0;
  for (int k = 0; k < nc; ++k) {
    double un = Wr[2 * k], ut = Wr[2 * k + 1], rn = rr[2 * k], rt = rr[2 * k + 1];
    EXPECT_GE(rn, 0);
    EXPECT_GE(un, -tol) << k;
    if (rn > 0) {
      ++pressed;
      EXPECT_LT(std::fabs(un), tol) << k;
    }
    EXPECT_LE(std::fabs(rt), mu[k] * rn * (1 + 1e-9) + 1e-300);
    if (std::fabs(ut) > tol) {
      EXPECT_NEAR(std::fabs(rt), mu[k] * rn, 1e-9 * rn) << k;
    }
  }
  EXPECT_GT(pressed, nc / 4);  // the heap rests on many of its contacts
}

}  // namespace
}  // namespace talus

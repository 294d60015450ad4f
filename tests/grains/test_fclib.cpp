// The exported FCLIB problem is the one talus solved: u = W r + q satisfies the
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
  // A small heap of 3-disk grains on a floor: coupled contacts (shared bodies).
  Engine e(test::settings(0, -9.81, 0.5, 0.3));
  std::vector<BodySpec> b;
  for (int i = 0; i < 12; ++i) b.push_back(test::line(0.021 * (i % 4) + 0.01 * (i / 4 % 2), 0.0101 + 0.0201 * (i / 4), 1, 0.01));
  e.build(b, {{-1, 0, 1, 0, 1, false}});
  for (int i = 0; i < 50; ++i) e.step(1e-3);
  std::string path = "fclib_test_" + std::to_string(::getpid()) + ".h5";
  e.export_path = path;
  e.step(1e-3);
  h5::File f(path, false);
  int m = 0, dim = 0;
  f.read("fclib_local/W/m", &m);
  f.read("fclib_local/spacedim", &dim);
  EXPECT_EQ(dim, 2);
  ASSERT_GT(m, 20);
  std::vector<double> q(m), mu(m / 2), r(m), u(m);
  f.read("fclib_local/vectors/q", q.data());
  f.read("fclib_local/vectors/mu", mu.data());
  f.read("solution/r", r.data());
  f.read("solution/u", u.data());
  double scale = 0;
  for (double x : q) scale = std::max(scale, std::fabs(x));
  const double tol = 1e-6 * scale;
  for (int k = 0; k < m / 2; ++k) {
    double un = u[2 * k], ut = u[2 * k + 1], rn = r[2 * k], rt = r[2 * k + 1];
    EXPECT_GE(rn, 0);
    EXPECT_GE(un, -tol) << k;
    if (rn > 0) {
      EXPECT_LT(std::fabs(un), tol) << k;
    }
    EXPECT_LE(std::fabs(rt), mu[k] * rn * (1 + 1e-9) + 1e-300);
    if (std::fabs(ut) > tol) {
      EXPECT_NEAR(std::fabs(rt), mu[k] * rn, 1e-9 * rn) << k;
    }
  }
  std::remove(path.c_str());
}

}  // namespace
}  // namespace talus

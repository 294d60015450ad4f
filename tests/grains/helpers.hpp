#pragma once
// Small builders shared by the grain tests.
#include <cmath>
#include <vector>

#include "engine.hpp"
#include "diagnostics.hpp"

namespace talus::test {

inline BodySpec line(double x, double y, int n, double r, double angle = 0.0, double rho = 1000.0) {
  BodySpec b;
  b.x = x;
  b.y = y;
  b.angle = angle;
  b.radii.assign(n, r);
  b.density = rho;
  return b;
}

struct HostBodies {
  std::vector<double> x, y, th, vx, vy, w;
};
inline HostBodies read(const Engine& e) {
  auto q = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), e.bodies.q);
  auto v = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), e.bodies.v);
  HostBodies h;
  for (int k = 0; k < e.bodies.n; ++k) {
    h.x.push_back(q(k, 0));
    h.y.push_back(q(k, 1));
    h.th.push_back(q(k, 2));
    h.vx.push_back(v(k, 0));
    h.vy.push_back(v(k, 1));
    h.w.push_back(v(k, 2));
  }
  return h;
}

inline EngineSettings settings(double gx, double gy, double mu_grain, double mu_wall) {
  EngineSettings s;
  s.gx = gx;
  s.gy = gy;
  s.mu_grain = mu_grain;
  s.mu_wall = mu_wall;
  s.tol = 1e-12;
  s.max_iterations = 10000;
  s.substep_fraction = 1.0;
  return s;
}

}  // namespace talus::test

#pragma once
// Small builders shared by the grain tests.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "grains/engine.hpp"
#include "sim/diagnostics.hpp"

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

// A host copy of a View.
template <class V>
auto host(const V& v) {
  return Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), v);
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

// World centre of a disk at offset (ox, oy) in the frame of a body at (bx, by, angle th).
inline void disk_centre(double bx, double by, double th, double ox, double oy, double& cx, double& cy) {
  const double c = std::cos(th), s = std::sin(th);
  cx = bx + c * ox - s * oy;
  cy = by + s * ox + c * oy;
}

// Largest overlap of two disks of different bodies, or of a disk and an active segment,
// measured here from the body poses and the disk offsets (brute force: independent of the
// detector and of the engine's disk positions).
inline double measured_overlap(const Engine& e) {
  auto q = host(e.bodies.q);
  auto off = host(e.disks.offset);
  auto rad = host(e.disks.radius);
  auto body = host(e.disks.body);
  auto ends = host(e.segments.ends);
  auto active = host(e.segments.active);
  Kokkos::View<double* [2], Kokkos::HostSpace> x("x", e.disks.n);
  for (int i = 0; i < e.disks.n; ++i) {
    const int k = body(i);
    disk_centre(q(k, 0), q(k, 1), q(k, 2), off(i, 0), off(i, 1), x(i, 0), x(i, 1));
  }
  double o = 0;
  for (int i = 0; i < e.disks.n; ++i) {
    for (int j = i + 1; j < e.disks.n; ++j) {
      const double dx = x(j, 0) - x(i, 0), dy = x(j, 1) - x(i, 1), reach = rad(i) + rad(j);
      if (body(i) == body(j) || std::fabs(dx) > reach || std::fabs(dy) > reach) continue;
      o = std::max(o, rad(i) + rad(j) - std::hypot(dx, dy));
    }
    for (int s = 0; s < e.segments.n; ++s) {
      if (!active(s)) continue;
      const double ax = ends(s, 0), ay = ends(s, 1), ex = ends(s, 2) - ax, ey = ends(s, 3) - ay;
      const double t = std::clamp(((x(i, 0) - ax) * ex + (x(i, 1) - ay) * ey) / (ex * ex + ey * ey), 0.0, 1.0);
      o = std::max(o, rad(i) - std::hypot(x(i, 0) - ax - t * ex, x(i, 1) - ay - t * ey));
    }
  }
  return o;
}

// TALUS_NSCD_VARIANT selects a solver option bundle on top of the defaults, so the same
// physics tests run with each option of the coloured Gauss-Seidel (tests/grains/CMakeLists.txt).
inline void apply_variant(EngineSettings& s) {
  const char* v = std::getenv("TALUS_NSCD_VARIANT");
  const std::string name = v ? v : "";
  if (name.empty() || name == "baseline") return;
  if (name == "legacy") {  // the solver before the options: every iteration checked, one launch per colour
    s.legacy();
  } else if (name == "overrelaxed") {
    s.omega = 1.4;
    s.alternate_order = true;
  } else if (name == "active_set") {
    s.active_set = true;
  } else if (name == "nesterov") {
    s.nesterov = true;
  } else if (name == "tail") {
    s.tail_after = 5;
  } else if (name == "checked") {
    s.check_every = 5;
    s.stagnation_exit = true;
    s.max_splits = 1;
  } else if (name == "fused") {
    s.omega = 1.4;
    s.alternate_order = true;
    s.check_every = 5;
    s.fused_sweep = true;
  } else if (name == "fast") {
    s.omega = 1.4;
    s.alternate_order = true;
    s.active_set = true;
    s.check_every = 5;
  } else {
    throw std::invalid_argument("unknown TALUS_NSCD_VARIANT " + name);
  }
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
  // Tolerances near round-off are not always reached: accept at the cap rather than
  // splitting (a split of every step would multiply the cost by up to 7).
  s.max_splits = 0;
  apply_variant(s);
  return s;
}

}  // namespace talus::test

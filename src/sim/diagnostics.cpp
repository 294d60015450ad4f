// Energies and host copies of the state (the column's measures are in
// src/scenes/column/measures.cpp).
#include "sim/diagnostics.hpp"

#include <cmath>
#include <cstdio>

namespace talus {

Energies energies(const Engine& e) {
  auto H = Kokkos::HostSpace();
  auto q = Kokkos::create_mirror_view_and_copy(H, e.bodies.q);
  auto v = Kokkos::create_mirror_view_and_copy(H, e.bodies.v);
  auto m = Kokkos::create_mirror_view_and_copy(H, e.bodies.mass);
  auto I = Kokkos::create_mirror_view_and_copy(H, e.bodies.inertia);
  auto flags = Kokkos::create_mirror_view_and_copy(H, e.bodies.flags);
  const double gx = e.settings.gx, gy = e.settings.gy;
  Energies en;
  for (int k = 0; k < e.bodies.n; ++k) {
    if (flags(k) & kFixed) continue;
    en.ep -= m(k) * (gx * q(k, 0) + gy * q(k, 1));
    en.ekx += 0.5 * m(k) * v(k, 0) * v(k, 0);
    en.eky += 0.5 * m(k) * v(k, 1) * v(k, 1);
    en.ekr += 0.5 * I(k) * v(k, 2) * v(k, 2);
    en.mass += m(k);
  }
  return en;
}

HostState host_state(const Engine& e) {
  HostState s;
  auto x = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), e.disks.x);
  auto r = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), e.disks.radius);
  auto body = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), e.disks.body);
  auto q = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), e.bodies.q);
  auto v = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), e.bodies.v);
  for (int i = 0; i < e.disks.n; ++i) {
    s.disk_x.push_back(x(i, 0));
    s.disk_y.push_back(x(i, 1));
    s.disk_r.push_back(r(i));
    s.disk_body.push_back(body(i));
  }
  for (int k = 0; k < e.bodies.n; ++k) {
    s.body_x.push_back(q(k, 0));
    s.body_y.push_back(q(k, 1));
    s.body_angle.push_back(q(k, 2));
    s.speed.push_back(std::hypot(v(k, 0), v(k, 1)));
  }
  return s;
}

}  // namespace talus

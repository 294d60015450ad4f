// Removing bodies from the engine (grains that left the domain, src/scenes/column/removal.cpp).
#include <cmath>

#include "grains/engine.hpp"

namespace talus {

void Engine::remove_bodies(const std::vector<char>& gone) {
  auto H = Kokkos::HostSpace();
  auto q = Kokkos::create_mirror_view_and_copy(H, bodies.q);
  auto v = Kokkos::create_mirror_view_and_copy(H, bodies.v);
  auto mass = Kokkos::create_mirror_view_and_copy(H, bodies.mass);
  auto flags = Kokkos::create_mirror_view_and_copy(H, bodies.flags);
  auto begin = Kokkos::create_mirror_view_and_copy(H, bodies.disk_begin);
  auto radius = Kokkos::create_mirror_view_and_copy(H, disks.radius);
  auto material = Kokkos::create_mirror_view_and_copy(H, disks.material);
  std::vector<BodySpec> keep;
  for (int k = 0; k < bodies.n; ++k) {
    if (gone[k]) continue;
    BodySpec b;
    double area = 0;
    for (int i = begin(k); i < begin(k + 1); ++i) {
      b.radii.push_back(radius(i));
      area += M_PI * radius(i) * radius(i);
    }
    b.x = q(k, 0);
    b.y = q(k, 1);
    b.angle = q(k, 2);
    b.vx = v(k, 0);
    b.vy = v(k, 1);
    b.omega = v(k, 2);
    b.density = mass(k) / area;
    b.fixed = flags(k) & kFixed;
    b.frozen = flags(k) & kRotationFrozen;
    b.material = material(begin(k));
    keep.push_back(b);
  }
  auto ends = Kokkos::create_mirror_view_and_copy(H, segments.ends);
  auto smat = Kokkos::create_mirror_view_and_copy(H, segments.material);
  auto active = Kokkos::create_mirror_view_and_copy(H, segments.active);
  auto gate = Kokkos::create_mirror_view_and_copy(H, segments.gate);
  std::vector<SegmentSpec> segs;
  for (int k = 0; k < segments.n; ++k) segs.push_back({ends(k, 0), ends(k, 1), ends(k, 2), ends(k, 3), smat(k), gate(k) != 0});
  build(keep, segs);
  for (int k = 0; k < segments.n; ++k)
    if (!active(k)) set_segment_active(k, false);
}

}  // namespace talus

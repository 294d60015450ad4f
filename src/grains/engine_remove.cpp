// The engine's bodies as specs, and removing bodies (grains that left the domain,
// src/scenes/column/removal.cpp).
#include <cmath>

#include "grains/engine.hpp"

namespace talus {

std::vector<BodySpec> Engine::body_specs() const {
  const auto hb = host_copy(bodies);
  const auto hd = host_copy(disks);
  std::vector<BodySpec> out;
  for (int k = 0; k < bodies.n; ++k) {
    BodySpec b;
    double area = 0;
    for (int i = hb.disk_begin(k); i < hb.disk_begin(k + 1); ++i) {
      b.radii.push_back(hd.radius(i));
      area += M_PI * hd.radius(i) * hd.radius(i);
    }
    b.x = hb.q(k, 0);
    b.y = hb.q(k, 1);
    b.angle = hb.q(k, 2);
    b.vx = hb.v(k, 0);
    b.vy = hb.v(k, 1);
    b.omega = hb.v(k, 2);
    b.density = hb.mass(k) / area;
    b.fixed = hb.flags(k) & kFixed;
    b.frozen = hb.flags(k) & kRotationFrozen;
    b.material = hd.material(hb.disk_begin(k));
    out.push_back(b);
  }
  return out;
}

std::vector<SegmentSpec> Engine::segment_specs() const {
  const auto hs = host_copy(segments);
  std::vector<SegmentSpec> segs;
  for (int k = 0; k < segments.n; ++k) segs.push_back({hs.ends(k, 0), hs.ends(k, 1), hs.ends(k, 2), hs.ends(k, 3), hs.material(k), hs.gate(k) != 0});
  return segs;
}

void Engine::remove_bodies(const std::vector<char>& gone) {
  const auto hs = host_copy(segments);
  std::vector<BodySpec> keep;
  auto all = body_specs();
  for (int k = 0; k < bodies.n; ++k)
    if (!gone[k]) keep.push_back(all[k]);
  build(keep, segment_specs());
  for (int k = 0; k < segments.n; ++k)
    if (!hs.active(k)) set_segment_active(k, false);
}

}  // namespace talus

// The engine's bodies as specs, removing bodies (grains that left the domain,
// src/scenes/column/removal.cpp) and the warm start by body (a rebuild with other bodies).
#include <algorithm>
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

std::vector<Engine::CarriedImpulse> Engine::carried_impulses() const {
  std::vector<CarriedImpulse> out;
  if (last_solve.n == 0 || last_solve.dt <= 0) return out;
  const auto hb = host_copy(bodies);
  const auto hd = host_copy(disks);
  auto key = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), last_solve.key);
  auto R = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), last_solve.impulse);
  const long long stride = disks.n + segments.n;
  for (int k = 0; k < last_solve.n; ++k) {
    const int i = int(key(k) / stride), col = int(key(k) % stride);
    CarriedImpulse c;
    c.body_a = hd.body(i);
    c.disk_a = i - hb.disk_begin(c.body_a);
    if (col < disks.n) {
      c.body_b = hd.body(col);
      c.disk_b = col - hb.disk_begin(c.body_b);
      c.y = 0.5 * (hd.x(i, 1) + hd.x(col, 1));
    } else {
      c.body_b = -1;
      c.disk_b = col - disks.n;
      c.y = hd.x(i, 1);
    }
    c.fn = R(k, 0) / last_solve.dt;
    c.ft = R(k, 1) / last_solve.dt;
    out.push_back(c);
  }
  return out;
}

void Engine::seed_warm_start(const std::vector<CarriedImpulse>& carried, double dt) {
  const auto hb = host_copy(bodies);
  const long long stride = disks.n + segments.n;
  auto disk = [&](int b, int m) { return hb.disk_begin(b) + m; };
  auto valid = [&](int b, int m) { return b >= 0 && b < bodies.n && m >= 0 && disk(b, m) < hb.disk_begin(b + 1); };
  std::vector<std::pair<long long, int>> order;  // key, record
  for (size_t r = 0; r < carried.size(); ++r) {
    const CarriedImpulse& c = carried[r];
    if (!valid(c.body_a, c.disk_a)) continue;
    const long long i = disk(c.body_a, c.disk_a);
    long long col;
    if (c.body_b < 0) {
      if (c.disk_b < 0 || c.disk_b >= segments.n) continue;
      col = disks.n + c.disk_b;
    } else {
      if (!valid(c.body_b, c.disk_b)) continue;
      col = disk(c.body_b, c.disk_b);
      if (col <= i) continue;  // the detector's side a is the lower disk index
    }
    order.emplace_back(i * stride + col, int(r));
  }
  std::sort(order.begin(), order.end());
  order.erase(std::unique(order.begin(), order.end(), [](auto& a, auto& b) { return a.first == b.first; }), order.end());
  const int n = int(order.size());
  if (int(last_solve.key.extent(0)) < n) {
    last_solve.key = key_v("Engine::old_key", n);
    last_solve.impulse = vec2_v("Engine::old_impulse", n);
  }
  auto key = Kokkos::create_mirror_view(last_solve.key);
  auto R = Kokkos::create_mirror_view(last_solve.impulse);
  for (int k = 0; k < n; ++k) {
    key(k) = order[k].first;
    R(k, 0) = carried[order[k].second].fn * dt;
    R(k, 1) = carried[order[k].second].ft * dt;
  }
  Kokkos::deep_copy(last_solve.key, key);
  Kokkos::deep_copy(last_solve.impulse, R);
  last_solve.n = n;
  last_solve.dt = dt;
  seeded_ = n > 0;
}

}  // namespace talus

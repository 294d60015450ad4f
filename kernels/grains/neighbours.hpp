#pragma once
// Neighbour list with a skin (Verlet list): candidate pairs with gap < alert + skin, found
// by the full detection and kept while no disk has moved more than skin / 2 since, so a
// pair that comes within the alert distance is always a candidate. Each sub-step only
// tests the candidates: the contacts are those of Detector::run, bit for bit and in the
// same key order (same narrow phase, candidate rows sorted), at a fraction of the cost.
#include "kernels/grains/detect.hpp"

namespace talus {

class NeighbourList {
 public:
  NeighbourList() { full_.static_mask = kFixed; }
  // Contacts with gap < alert into `c`; skin > 0 (a length, like alert).
  void run(const Bodies& b, const Disks& d, const Segments& s, const Materials& m, double alert,
           double skin, Contacts& c);
  void invalidate() { alert_ = -1; }
  int rebuilds = 0;  // full detections so far

  // Public only because nvcc requires a public enclosing function for an extended
  // __host__ __device__ lambda; not part of the interface.
  bool stale(const Disks& d, const Segments& s, double alert, double skin) const;

 private:
  Detector full_;
  Contacts cand_;   // candidate pairs (only their keys are used)
  vec2_v x_ref_;    // disk positions when the candidates were found
  int_v all_active_;  // every segment on, for the candidate search
  double alert_ = -1, skin_ = -1;
  int ns_ = -1;
  const void* x_data_ = nullptr;
  const void* ends_data_ = nullptr;
};

inline bool NeighbourList::stale(const Disks& d, const Segments& s, double alert, double skin) const {
  // New views (a rebuilt or reloaded state) or new settings: the candidates are not theirs.
  if (alert != alert_ || skin != skin_ || s.n != ns_ || int(x_ref_.extent(0)) != d.n ||
      d.x.data() != x_data_ || s.ends.data() != ends_data_)
    return true;
  auto x = d.x, x0 = x_ref_;
  double worst = 0;
  Kokkos::parallel_reduce(
      "NeighbourList::displacement", range_t(0, d.n),
      KOKKOS_LAMBDA(int i, double& w) {
        const double dx = x(i, 0) - x0(i, 0), dy = x(i, 1) - x0(i, 1);
        const double r2 = dx * dx + dy * dy;
        if (r2 > w) w = r2;
      },
      Kokkos::Max<double>(worst));
  // Two disks that each moved less than skin/2 closed their gap by less than skin.
  return !(4 * worst < skin * skin);
}

inline void NeighbourList::run(const Bodies& b, const Disks& d, const Segments& s, const Materials& m,
                               double alert, double skin, Contacts& c) {
  if (stale(d, s, alert, skin)) {
    // Inactive gates stay candidates (a segment may be switched on again).
    Segments all = s;
    if (int(all_active_.extent(0)) != s.n) {
      all_active_ = int_v("NeighbourList::all_active", s.n);
      Kokkos::deep_copy(all_active_, 1);
    }
    all.active = all_active_;
    full_.run(b, d, all, m, alert + skin, cand_);
    if (int(x_ref_.extent(0)) != d.n) x_ref_ = vec2_v("NeighbourList::x_ref", d.n);
    Kokkos::deep_copy(x_ref_, d.x);
    alert_ = alert;
    skin_ = skin;
    ns_ = s.n;
    x_data_ = d.x.data();
    ends_data_ = s.ends.data();
    ++rebuilds;
  }
  reserve_contacts(c, cand_.n);
  const ContactWriter write(b, d, s, m, c);
  auto ckey = cand_.key;
  auto dbody = d.body;
  auto flags = b.flags;
  const long long stride = d.n + s.n;
  const int nd = d.n;
  int total = 0;
  // One scan over the candidates: count the hits, and write them in the final pass.
  Kokkos::parallel_scan(
      "NeighbourList::filter", range_t(0, cand_.n),
      KOKKOS_LAMBDA(int k, int& acc, bool final) {
        const int i = int(ckey(k) / stride), col = int(ckey(k) % stride);
        auto visit = [&](int, double g, double nx, double ny, double px, double py) {
          if (final) write(acc, i, col, g, nx, ny, px, py);
          ++acc;
        };
        // Sleepers stay candidates (no rebuild when one wakes) but are no contacts with
        // other static bodies or walls.
        const bool static_i = flags(dbody(i)) & kStatic;
        if (col < nd) {
          if (!(static_i && (flags(dbody(col)) & kStatic))) disk_pair(i, col, d, alert, visit);
        } else if (!static_i) {
          disk_segment(i, col - nd, d, s, alert, visit);
        }
      },
      total);
  c.n = total;
}

}  // namespace talus

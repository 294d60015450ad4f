#pragma once
// Contact detection: cell-list binning (Kokkos::BinSort), candidate pairs per disk in
// compressed-row form, narrow phase disk-disk (different bodies) and disk-segment.
// O(N) in the number of disks. Each row is sorted by partner, so the contact list is
// in key order whatever the thread count, and warm start is a binary search.
#include <Kokkos_Sort.hpp>

#include "kernels/common/scan.hpp"
#include "kernels/grains/integrate.hpp"
#include "kernels/types.hpp"

namespace talus {

// Two-dimensional bin operator for BinSort (Kokkos 3.4 has no BinOp2D).
struct BinOp2D {
  int nx = 1, ny = 1;
  double x0 = 0, y0 = 0, inv_h = 1;
  KOKKOS_INLINE_FUNCTION int cell_x(double x) const {
    int c = int((x - x0) * inv_h);
    return c < 0 ? 0 : (c >= nx ? nx - 1 : c);
  }
  KOKKOS_INLINE_FUNCTION int cell_y(double y) const {
    int c = int((y - y0) * inv_h);
    return c < 0 ? 0 : (c >= ny ? ny - 1 : c);
  }
  template <class V>
  KOKKOS_INLINE_FUNCTION int bin(V& keys, const int& i) const {
    return cell_x(keys(i, 0)) * ny + cell_y(keys(i, 1));
  }
  KOKKOS_INLINE_FUNCTION int max_bins() const { return nx * ny; }
  template <class V, class I1, class I2>
  KOKKOS_INLINE_FUNCTION bool operator()(V& keys, I1& a, I2& b) const {
    return keys(a, 0) > keys(b, 0) || (keys(a, 0) == keys(b, 0) && keys(a, 1) > keys(b, 1));
  }
};

// Closest point of segment (a, b) to p.
KOKKOS_INLINE_FUNCTION void closest_on_segment(double ax, double ay, double bx, double by, double px,
                                               double py, double& cx, double& cy) {
  double ex = bx - ax, ey = by - ay;
  double len2 = ex * ex + ey * ey;
  double t = len2 > 0 ? ((px - ax) * ex + (py - ay) * ey) / len2 : 0.0;
  t = t < 0 ? 0 : (t > 1 ? 1 : t);
  cx = ax + t * ex;
  cy = ay + t * ey;
}

struct Detector {
  int_v row_count;  // contacts found for each disk (row)
  int_v row_start;  // exclusive scan of row_count, size n+1
  BinOp2D op;
  Kokkos::View<int*, device_t> perm, bin_offsets, bin_count;
  // Pairs of two bodies with one of these flags are not contacts (nor is a wall with one):
  // fixed and sleeping bodies; the neighbour list's candidate search keeps the sleepers'.
  int static_mask = kStatic;

  // Finds all contacts with gap < alert into `c` (resized as needed).
  void run(const Bodies& b, const Disks& d, const Segments& s, const Materials& m, double alert,
           Contacts& c);

  // The cell binning: public only because nvcc requires a public enclosing function for an
  // extended __host__ __device__ lambda; not part of the interface.
  void bin(const Disks& d, double h);
};

// Disk-disk narrow phase: row disk i against disk j. The full detection and the neighbour
// list both call it, so their contacts agree bit for bit.
template <class Visit>
KOKKOS_INLINE_FUNCTION void disk_pair(int i, int j, const Disks& d, double alert, Visit&& visit) {
  const double xi = d.x(i, 0), yi = d.x(i, 1), ri = d.radius(i);
  double dx = d.x(j, 0) - xi, dy = d.x(j, 1) - yi;
  double dist = Kokkos::Experimental::sqrt(dx * dx + dy * dy);
  double gap = dist - ri - d.radius(j);
  if (gap >= alert || dist <= 0) return;
  double nx = dx / dist, ny = dy / dist, a = ri + 0.5 * gap;
  visit(j, gap, nx, ny, xi + a * nx, yi + a * ny);
}

// Disk-segment narrow phase: disk i against segment k (partner column d.n + k).
template <class Visit>
KOKKOS_INLINE_FUNCTION void disk_segment(int i, int k, const Disks& d, const Segments& s, double alert,
                                         Visit&& visit) {
  if (!s.active(k)) return;
  const double xi = d.x(i, 0), yi = d.x(i, 1);
  double px, py;
  closest_on_segment(s.ends(k, 0), s.ends(k, 1), s.ends(k, 2), s.ends(k, 3), xi, yi, px, py);
  double dx = xi - px, dy = yi - py;
  double dist = Kokkos::Experimental::sqrt(dx * dx + dy * dy);
  double gap = dist - d.radius(i);
  if (gap >= alert || dist <= 0) return;
  double nx = dx / dist, ny = dy / dist;
  visit(d.n + k, gap, nx, ny, px + 0.5 * gap * nx, py + 0.5 * gap * ny);
}

// Narrow phase for one disk: visit(col, gap, nx, ny, px, py) for every partner of i.
template <class Visit>
KOKKOS_INLINE_FUNCTION void visit_partners(int i, const BinOp2D& op, const int_v& perm,
                                           const int_v& bin_offsets, const int_v& bin_count,
                                           const Disks& d, const Segments& s, const int_v& flags,
                                           int mask, double alert, Visit&& visit) {
  const int bi = d.body(i);
  const bool fixed_i = flags(bi) & mask;
  const int cx = op.cell_x(d.x(i, 0)), cy = op.cell_y(d.x(i, 1));
  for (int gx = cx - 1; gx <= cx + 1; ++gx) {
    if (gx < 0 || gx >= op.nx) continue;
    for (int gy = cy - 1; gy <= cy + 1; ++gy) {
      if (gy < 0 || gy >= op.ny) continue;
      const int cell = gx * op.ny + gy;
      for (int k = bin_offsets(cell); k < bin_offsets(cell) + bin_count(cell); ++k) {
        const int j = perm(k);
        if (j <= i) continue;
        const int bj = d.body(j);
        if (bj == bi || (fixed_i && (flags(bj) & mask))) continue;
        disk_pair(i, j, d, alert, visit);
      }
    }
  }
  if (fixed_i) return;
  for (int k = 0; k < s.n; ++k) disk_segment(i, k, d, s, alert, visit);
}

// Writes one detected contact into slot `slot` of the list (disk i is side a of a
// disk-disk contact, side b of a disk-segment one).
struct ContactWriter {
  Contacts c;
  vec3_v q;
  int_v body, dmat, smat;
  real_v mu_table;
  int nd = 0, nmat = 1;
  long long stride = 1;
  ContactWriter(const Bodies& b, const Disks& d, const Segments& s, const Materials& m, const Contacts& cc)
      : c(cc), q(b.q), body(d.body), dmat(d.material), smat(s.material), mu_table(m.mu), nd(d.n),
        nmat(m.n), stride(d.n + s.n) {}
  KOKKOS_INLINE_FUNCTION void operator()(int slot, int i, int col, double g, double nx, double ny,
                                         double px, double py) const {
    const int bi = body(i);
    c.key(slot) = i * stride + col;
    c.gap(slot) = g;
    c.normal(slot, 0) = nx;
    c.normal(slot, 1) = ny;
    if (col < nd) {
      const int bj = body(col);
      c.body(slot, 0) = bi;
      c.body(slot, 1) = bj;
      c.arm_a(slot, 0) = px - q(bi, 0);
      c.arm_a(slot, 1) = py - q(bi, 1);
      c.arm_b(slot, 0) = px - q(bj, 0);
      c.arm_b(slot, 1) = py - q(bj, 1);
      c.mu(slot) = mu_table(dmat(i) * nmat + dmat(col));
    } else {  // the segment is side a (fixed)
      c.body(slot, 0) = -1;
      c.body(slot, 1) = bi;
      c.arm_a(slot, 0) = c.arm_a(slot, 1) = 0.0;
      c.arm_b(slot, 0) = px - q(bi, 0);
      c.arm_b(slot, 1) = py - q(bi, 1);
      c.mu(slot) = mu_table(dmat(i) * nmat + smat(col - nd));
    }
  }
};

// Grows the contact arrays to hold `total` contacts (with slack: the count changes every step).
inline void reserve_contacts(Contacts& c, int total) {
  if (total <= c.capacity) return;
  int cap = total + total / 2 + 16;
  c.capacity = cap;
  c.key = key_v("Contacts::key", cap);
  c.body = int2_v("Contacts::body", cap);
  c.normal = vec2_v("Contacts::normal", cap);
  c.arm_a = vec2_v("Contacts::arm_a", cap);
  c.arm_b = vec2_v("Contacts::arm_b", cap);
  c.gap = real_v("Contacts::gap", cap);
  c.mu = real_v("Contacts::mu", cap);
  c.delassus = mat2_v("Contacts::delassus", cap);
  c.impulse = vec2_v("Contacts::impulse", cap);
  c.colour = int_v("Contacts::colour", cap);
}

inline void Detector::bin(const Disks& d, double h) {
  auto x = d.x;
  double lo[2], hi[2];
  Kokkos::parallel_reduce(
      "Detect::lower_bounds", range_t(0, d.n),
      KOKKOS_LAMBDA(int i, double& x0, double& y0) {
        if (x(i, 0) < x0) x0 = x(i, 0);
        if (x(i, 1) < y0) y0 = x(i, 1);
      },
      Kokkos::Min<double>(lo[0]), Kokkos::Min<double>(lo[1]));
  Kokkos::parallel_reduce(
      "Detect::upper_bounds", range_t(0, d.n),
      KOKKOS_LAMBDA(int i, double& x1, double& y1) {
        if (x(i, 0) > x1) x1 = x(i, 0);
        if (x(i, 1) > y1) y1 = x(i, 1);
      },
      Kokkos::Max<double>(hi[0]), Kokkos::Max<double>(hi[1]));
  op.x0 = lo[0];
  op.y0 = lo[1];
  op.inv_h = 1.0 / h;
  // Cap the grid at ~4 cells per disk: a grain that flew far away must not blow memory.
  long nx = long((hi[0] - lo[0]) / h) + 1, ny = long((hi[1] - lo[1]) / h) + 1;
  while (nx * ny > 4L * d.n + 16) {
    op.inv_h *= 0.5;
    nx = (nx + 1) / 2;
    ny = (ny + 1) / 2;
  }
  op.nx = int(nx);
  op.ny = int(ny);
  Kokkos::BinSort<vec2_v, BinOp2D, device_t, int> sorter(d.x, op, false);
  sorter.create_permute_vector();
  perm = sorter.get_permute_vector();
  bin_offsets = sorter.get_bin_offsets();
  auto count = sorter.get_bin_count();
  bin_count = int_v("Detect::bin_count", count.extent(0));
  Kokkos::deep_copy(bin_count, count);
}

inline void Detector::run(const Bodies& b, const Disks& d, const Segments& s, const Materials& m,
                          double alert, Contacts& c) {
  c.n = 0;
  if (d.n == 0) return;
  double rmax = 0;
  auto radius = d.radius;
  Kokkos::parallel_reduce(
      "Detect::max_radius", range_t(0, d.n),
      KOKKOS_LAMBDA(int i, double& r) {
        if (radius(i) > r) r = radius(i);
      },
      Kokkos::Max<double>(rmax));
  bin(d, 2 * rmax + alert);
  if (int(row_count.extent(0)) != d.n) {
    row_count = int_v("Detect::row_count", d.n);
    row_start = int_v("Detect::row_start", d.n + 1);
  }
  auto op_ = op;
  auto perm_ = perm, off_ = bin_offsets, cnt_ = bin_count, rc = row_count, rs = row_start;
  auto flags = b.flags;
  const int mask = static_mask;
  Kokkos::parallel_for("Detect::count", range_t(0, d.n), KOKKOS_LAMBDA(int i) {
    int n = 0;
    visit_partners(i, op_, perm_, off_, cnt_, d, s, flags, mask, alert,
                   [&](int, double, double, double, double, double) { ++n; });
    rc(i) = n;
  });
  const int total =
      exclusive_scan("Detect::offsets", d.n, rs, KOKKOS_LAMBDA(int i) { return rc(i); });
  reserve_contacts(c, total);
  c.n = total;
  const ContactWriter write(b, d, s, m, c);
  auto key = c.key;
  auto cb = c.body;
  auto nrm = c.normal, arm_a = c.arm_a, arm_b = c.arm_b;
  auto gap_ = c.gap, mu_ = c.mu;
  Kokkos::parallel_for("Detect::fill", range_t(0, d.n), KOKKOS_LAMBDA(int i) {
    int slot = rs(i);
    visit_partners(i, op_, perm_, off_, cnt_, d, s, flags, mask, alert,
                   [&](int col, double g, double nx, double ny, double px, double py) {
                     write(slot++, i, col, g, nx, ny, px, py);
                   });
    // Insertion sort of the row by key: the bin order within a cell is not deterministic.
    for (int u = rs(i) + 1; u < rs(i + 1); ++u) {
      for (int w = u; w > rs(i) && key(w - 1) > key(w); --w) {
        auto swap1 = [&](auto& v) {
          auto t = v(w);
          v(w) = v(w - 1);
          v(w - 1) = t;
        };
        auto swap2 = [&](auto& v) {
          for (int e = 0; e < 2; ++e) {
            auto t = v(w, e);
            v(w, e) = v(w - 1, e);
            v(w - 1, e) = t;
          }
        };
        swap1(key);
        swap1(gap_);
        swap1(mu_);
        swap2(cb);
        swap2(nrm);
        swap2(arm_a);
        swap2(arm_b);
      }
    }
  });
}

}  // namespace talus

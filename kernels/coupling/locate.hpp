#pragma once
// Disk centres located in the coupling mesh (element and P1 weights), the element ->
// disks rows, and the gather over a node's disks that every nodal sum uses.
#include "kernels/coupling/coupling_mesh.hpp"

namespace talus {

using w3_v = Kokkos::View<double* [3], device_t>;

// Where each disk centre lies: element (-1 outside the mesh), P1 weights, and the
// element -> disks rows (disks ascending).
struct DiskLocation {
  int_v elem;
  w3_v weight;
  Rows elem_disks;
};

// Returns the number of disks outside the mesh. A centre on an edge shared by two
// elements goes to the lower element id, whatever order the cell lists are in.
inline int locate_disks(const CouplingMesh& m, const Disks& d, DiskLocation& loc) {
  if (int(loc.elem.extent(0)) != d.n) {
    loc.elem = int_v("Coupling::disk_elem", d.n);
    loc.weight = w3_v("Coupling::disk_weight", d.n);
  }
  auto elem = loc.elem;
  auto wgt = loc.weight;
  auto x = d.x;
  const double eps = 1e-12;  // relative to the element: points on edges are inside
  int outside = 0;
  Kokkos::parallel_reduce(
      "Coupling::locate_disks", range_t(0, d.n),
      KOKKOS_LAMBDA(int i, int& out) {
        const double px = x(i, 0), py = x(i, 1);
        // Compare in floating point first: a grain far away must not overflow an int.
        const double fx = (px - m.x0) * m.inv_h, fy = (py - m.y0) * m.inv_h;
        int best = -1;
        double wb[3] = {0, 0, 0};
        if (fx >= 0 && fx < m.nx && fy >= 0 && fy < m.ny) {
          const int c = int(fx) * m.ny + int(fy);
          const auto& r = m.cell_elems;
          for (int k = r.begin(c); k < r.begin(c) + r.count(c); ++k) {
            const int e = r.item(k);
            double w[3];
            barycentric(m, e, px, py, w);
            if (w[0] >= -eps && w[1] >= -eps && w[2] >= -eps) {
              best = e;  // rows are ascending: the first hit is the lowest id
              for (int a = 0; a < 3; ++a) wb[a] = w[a];
              break;
            }
          }
        }
        elem(i) = best;
        for (int a = 0; a < 3; ++a) wgt(i, a) = wb[a];
        if (best < 0) ++out;
      },
      outside);
  loc.elem_disks = rows_by_key(elem, m.n_tri);
  return outside;
}

// Gather over node n's elements and their disks: visit(disk, weight of n).
template <class Visit>
KOKKOS_INLINE_FUNCTION void visit_node_disks(const CouplingMesh& m, const DiskLocation& loc, int n,
                                             Visit&& visit) {
  const auto& ne = m.node_elems;
  const auto& ed = loc.elem_disks;
  for (int k = ne.begin(n); k < ne.begin(n) + ne.count(n); ++k) {
    const int e = ne.item(k) / 3, slot = ne.item(k) % 3;
    for (int j = ed.begin(e); j < ed.begin(e) + ed.count(e); ++j) {
      const int i = ed.item(j);
      visit(i, loc.weight(i, slot));
    }
  }
}

}  // namespace talus

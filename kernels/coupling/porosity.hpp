#pragma once
// Nodal porosity from the disks' areas (docs/coupling.md).
#include "kernels/coupling/locate.hpp"

namespace talus {

// phi_n = 1 - sum_i w_n(i) pi r_i^2 / A_n, clamped to [phi_min, 1]; returns the number
// of clamped nodes. The solid area is conserved exactly when nothing is clamped:
// sum_n (1 - phi_n) A_n = sum_i pi r_i^2 (the weights of a disk sum to one).
inline int porosity(const CouplingMesh& m, const Disks& d, const DiskLocation& loc, double phi_min,
                    const real_v& phi) {
  auto radius = d.radius;
  auto na = m.node_area;
  int clamped = 0;
  Kokkos::parallel_reduce(
      "Coupling::porosity", range_t(0, m.n_nodes),
      KOKKOS_LAMBDA(int n, int& c) {
        double solid = 0;
        visit_node_disks(m, loc, n,
                         [&](int i, double w) { solid += w * M_PI * radius(i) * radius(i); });
        double p = 1.0 - solid / na(n);
        if (p < phi_min) {
          p = phi_min;
          ++c;
        }
        phi(n) = p > 1.0 ? 1.0 : p;
      },
      clamped);
  return clamped;
}

}  // namespace talus

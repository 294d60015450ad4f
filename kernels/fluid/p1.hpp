#pragma once
// Geometry of a P1 triangle, shared by the fluid assembly, the coupling mesh and the
// host-side measurements, so the three agree to the bit.
#include <Kokkos_Core.hpp>

namespace talus {

// Gradients b[a] of the barycentric coordinates N_a of the triangle x[0], x[1], x[2]
// (constant on it); returns the signed Jacobian det (twice the area, positive if
// counter-clockwise). N_a = 1 at x[a], grad N_a = perp(x[a+1] - x[a+2]) / det.
KOKKOS_INLINE_FUNCTION double p1_gradients(const double x[3][2], double b[3][2]) {
  const double det =
      (x[1][0] - x[0][0]) * (x[2][1] - x[0][1]) - (x[2][0] - x[0][0]) * (x[1][1] - x[0][1]);
  for (int a = 0; a < 3; ++a) {
    const int a1 = (a + 1) % 3, a2 = (a + 2) % 3;
    b[a][0] = (x[a1][1] - x[a2][1]) / det;
    b[a][1] = (x[a2][0] - x[a1][0]) / det;
  }
  return det;
}

// Barycentric coordinates of p from the gradients of N_1 and N_2 (b1, b2) and vertex x0.
KOKKOS_INLINE_FUNCTION void p1_barycentric(const double x0[2], const double b1[2],
                                           const double b2[2], double px, double py, double* w) {
  const double dx = px - x0[0], dy = py - x0[1];
  w[1] = b1[0] * dx + b1[1] * dy;
  w[2] = b2[0] * dx + b2[1] * dy;
  w[0] = 1.0 - w[1] - w[2];
}

}  // namespace talus

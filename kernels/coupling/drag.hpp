#pragma once
// Drag law on one disk: Dallavalle's coefficient with the phi^-1.8 porosity correction
// (the paper's eq. A1 made dimensionally consistent, docs/coupling.md).
#include "kernels/types.hpp"

namespace talus {

// Drag per unit depth on a disk of diameter dia (eq. A1 made dimensionally consistent in
// 2D): f = phi^-1.8 (1/2) rho C d |w| w, w = v/phi - u, C = (0.63 + 4.8/sqrt(Re))^2,
// Re = d rho phi |w| / eta. Written as C |w| = (0.63 sqrt|w| + 4.8 sqrt(eta/(d rho phi)))^2
// it is smooth at w = 0 (the Stokes-like limit 11.52 eta phi^-2.8 w) with no division.
// k_out (optional) receives the coefficient k of f = k w (semi-implicit drag on the fluid).
KOKKOS_INLINE_FUNCTION void drag_force(double rho, double eta, double dia, double phi, double wx,
                                       double wy, double* f, double* k_out = nullptr) {
  const double s =
      Kokkos::Experimental::sqrt(Kokkos::Experimental::sqrt(wx * wx + wy * wy));  // sqrt|w|
  const double b = 0.63 * s + 4.8 * Kokkos::Experimental::sqrt(eta / (dia * rho * phi));
  const double k = Kokkos::Experimental::pow(phi, -1.8) * 0.5 * rho * dia * b * b;
  f[0] = k * wx;
  f[1] = k * wy;
  if (k_out) *k_out = k;
}

}  // namespace talus

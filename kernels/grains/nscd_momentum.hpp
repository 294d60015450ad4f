#pragma once
// Nesterov momentum on the iterates of the contact solve (nscd/acceleration: nesterov).
// Between two convergence checks the solver is a fixed map T (k Gauss-Seidel sweeps, or
// k Jacobi iterations) of the impulses R; on its linear part (sticking contacts) T is a
// preconditioned gradient step, whose slow modes Gauss-Seidel removes in about H^2
// iterations for a pile H layers tall. Extrapolating x_{j+1} = T(y_j) to
// y_{j+1} = x_{j+1} + beta_j (x_{j+1} - x_j), beta_j = (j - 1) / (j + 2), takes about H
// (Nesterov; O'Donoghue and Candes' adaptive restart for the nonsmooth part: beta
// starts again from 0 when the measured change grows). The body velocities are affine
// in R, so they are extrapolated with the same beta instead of gathered again. The
// extrapolated impulses may leave the Coulomb cone; every contact is solved again in
// the next sweep, and the solve never ends on an extrapolated state. Elementwise
// updates and a restart from a maximum: the same bits on any thread count.
#include "kernels/types.hpp"

namespace talus {

struct Momentum {
  vec2_v r_old;  // impulses at the last check (the solver's order: packed or contact)
  vec3_v v_old;  // body velocities at the last check
  int j = 0;     // checks since the last restart

  void reset() { j = 0; }

  // At an unconverged check: x (impulses in r, columns col0 and col0 + 1, and the body
  // velocities v) becomes y; restart (beta = 0) when the change grew since the last check.
  template <class RView>
  void extrapolate(const RView& r, int col0, int n, const vec3_v& v, int nbodies, bool change_grew) {
    if (int(r_old.extent(0)) < n) r_old = vec2_v("Momentum::r_old", n + n / 2 + 16);
    if (int(v_old.extent(0)) != nbodies) v_old = vec3_v("Momentum::v_old", nbodies);
    j = (j == 0 || change_grew) ? 1 : j + 1;
    const double beta = (j - 1.0) / (j + 2.0);
    auto ro = r_old;
    auto vo = v_old;
    Kokkos::parallel_for("Momentum::impulses", range_t(0, n), KOKKOS_LAMBDA(int e) {
      for (int c = 0; c < 2; ++c) {
        const double x = r(e, col0 + c);
        r(e, col0 + c) = x + beta * (x - ro(e, c));
        ro(e, c) = x;
      }
    });
    Kokkos::parallel_for("Momentum::velocities", range_t(0, nbodies), KOKKOS_LAMBDA(int k) {
      for (int c = 0; c < 3; ++c) {
        const double x = v(k, c);
        v(k, c) = x + beta * (x - vo(k, c));
        vo(k, c) = x;
      }
    });
  }
};

}  // namespace talus

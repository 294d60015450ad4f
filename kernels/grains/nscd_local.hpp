#pragma once
// The local problem of one contact: relative velocity, the exact 2x2 Signorini-Coulomb
// solve, over-relaxation projected back onto the cone, and the impulse's effect on the
// two bodies. Shared by the Gauss-Seidel and Jacobi sweeps.
#include "kernels/grains/integrate.hpp"
#include "kernels/types.hpp"

namespace talus {

// Exact solution of the local problem U = xi + W R with U_n >= 0 (gap prediction in
// xi_n), R_n >= 0, U_n R_n = 0 and Coulomb's law |R_t| <= mu R_n, sliding opposite U_t.
KOKKOS_INLINE_FUNCTION void local_solve(double wnn, double wnt, double wtn, double wtt, double xin,
                                        double xit, double mu, double& rn, double& rt) {
  if (xin >= 0) {  // separating without any impulse
    rn = rt = 0;
    return;
  }
  double det = wnn * wtt - wnt * wtn;
  double sn = (-xin * wtt + xit * wnt) / det, st = (-xit * wnn + xin * wtn) / det;
  if (sn >= 0 && Kokkos::Experimental::fabs(st) <= mu * sn) {  // sticking
    rn = sn;
    rt = st;
    return;
  }
  // Sliding: R_t = -s mu R_n with s the sign of the tangential velocity after.
  double s = (sn >= 0) ? (st > 0 ? -1.0 : 1.0) : (xit > 0 ? 1.0 : -1.0);
  double den = wnn - s * mu * wnt;
  if (den <= 0) den = wnn;
  rn = -xin / den;
  rt = -s * mu * rn;
}

// r <- proj_C(r0 + omega (r - r0)): over-relaxation of a local solution r from the old
// impulse r0, projected back onto the Coulomb cone (needed once omega > 1). omega = 1
// leaves r untouched, bit for bit.
KOKKOS_INLINE_FUNCTION void relax_onto_cone(double omega, double mu, double r0n, double r0t, double& rn,
                                            double& rt) {
  if (omega == 1.0) return;
  rn = r0n + omega * (rn - r0n);
  if (rn < 0) rn = 0;
  rt = r0t + omega * (rt - r0t);
  const double lim = mu * rn;
  if (rt > lim) rt = lim;
  if (rt < -lim) rt = -lim;
}

// Relative velocity of side b with respect to side a, in (n, t), from the normal, the
// two lever arms and the body velocities.
KOKKOS_INLINE_FUNCTION void relative_velocity(const vec3_v& v, int a, int b, double nx, double ny, double aax,
                                              double aay, double abx, double aby, double& un, double& ut) {
  double ux = v(b, 0) - v(b, 2) * aby, uy = v(b, 1) + v(b, 2) * abx;
  if (a >= 0) {
    ux -= v(a, 0) - v(a, 2) * aay;
    uy -= v(a, 1) + v(a, 2) * aax;
  }
  un = ux * nx + uy * ny;
  ut = -ux * ny + uy * nx;
}

// Relative velocity of contact k from the contact arrays (Jacobi, diagnostics).
struct RelVel {
  int2_v body;
  vec2_v normal, arm_a, arm_b;
  vec3_v v;
  KOKKOS_INLINE_FUNCTION void operator()(int k, double& un, double& ut) const {
    relative_velocity(v, body(k, 0), body(k, 1), normal(k, 0), normal(k, 1), arm_a(k, 0), arm_a(k, 1), arm_b(k, 0),
                      arm_b(k, 1), un, ut);
  }
};

// Local update of contact k from the current body velocities: the new impulse.
struct LocalUpdate {
  RelVel rel;
  mat2_v W;
  vec2_v R;
  real_v gap, mu;
  double inv_dt;
  KOKKOS_INLINE_FUNCTION void operator()(int k, double& rn, double& rt) const {
    double un, ut;
    rel(k, un, ut);
    double xin = un - W(k, 0) * R(k, 0) - W(k, 1) * R(k, 1);
    double xit = ut - W(k, 2) * R(k, 0) - W(k, 3) * R(k, 1);
    // Gap prediction: an open contact may close by gap/dt during the step.
    if (gap(k) > 0) xin += gap(k) * inv_dt;
    local_solve(W(k, 0), W(k, 1), W(k, 2), W(k, 3), xin, xit, mu(k), rn, rt);
  }
};

}  // namespace talus

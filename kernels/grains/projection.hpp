#pragma once
// Overlap projection (nscd/overlap_projection): after the position update, contacts
// predicted deeper than an allowance are pushed back to it by moving the bodies, not by
// changing their velocities. Moreau-Jean keeps a closed contact closed (U_n >= 0) but
// never removes the overlap that unconverged solves leave, so in long contacts it
// accumulates; a velocity that removed it would inject kinetic energy, a position shift
// does not. Normal-only projected Gauss-Seidel on position impulses P >= 0, over the
// colours of the contact solve (a colour's contacts share no body: no races, and the
// result does not depend on the thread count).
#include "kernels/grains/nscd_local.hpp"
#include "kernels/grains/nscd_sweep.hpp"

namespace talus {

// Predicted gap after the step, in sweep order: gap + dt U_n(v+), to first order.
struct PredictGap {
  int2_v pb;
  pack_v pd;
  int_v ord;
  real_v gap, g, P;
  vec3_v v;
  double dt;
  KOKKOS_INLINE_FUNCTION void operator()(int e, double& depth) const {
    double un, ut;
    relative_velocity(v, pb(e, 0), pb(e, 1), pd(e, kNx), pd(e, kNx + 1), pd(e, kAax), pd(e, kAax + 1), pd(e, kAbx),
                      pd(e, kAbx + 1), un, ut);
    g(e) = gap(ord(e)) + dt * un;
    P(e) = 0;
    depth = -g(e);
  }
};

// One contact's projection: the gap with the shifts dq so far, raised to -allow.
struct ProjectContact {
  int2_v pb;
  pack_v pd;
  real_v g, P;
  vec3_v dq;  // accumulated (dx, dy, dtheta) per body
  real_v im, ii;
  double allow;

  KOKKOS_INLINE_FUNCTION double gap_now(int e) const {
    double dn, dtan;
    relative_velocity(dq, pb(e, 0), pb(e, 1), pd(e, kNx), pd(e, kNx + 1), pd(e, kAax), pd(e, kAax + 1), pd(e, kAbx),
                      pd(e, kAbx + 1), dn, dtan);
    return g(e) + dn;
  }
  // How much deeper than the allowance contact e still is (the stopping test).
  KOKKOS_INLINE_FUNCTION void operator()(int e, double& excess) const {
    const double x = -gap_now(e) - allow;
    if (x > excess) excess = x;
  }
  KOKKOS_INLINE_FUNCTION void operator()(int e) const {
    const int a = pb(e, 0), b = pb(e, 1);
    const double nx = pd(e, kNx), ny = pd(e, kNx + 1);
    const double p0 = P(e);
    double p = p0 - (gap_now(e) + allow) / pd(e, kW);  // W_nn: the normal compliance
    if (p < 0) p = 0;
    const double dp = p - p0;
    if (dp == 0) return;
    P(e) = p;
    const double px = dp * nx, py = dp * ny;
    dq(b, 0) += im(b) * px;
    dq(b, 1) += im(b) * py;
    dq(b, 2) += ii(b) * cross(pd(e, kAbx), pd(e, kAbx + 1), px, py);
    if (a >= 0) {
      dq(a, 0) -= im(a) * px;
      dq(a, 1) -= im(a) * py;
      dq(a, 2) -= ii(a) * cross(pd(e, kAax), pd(e, kAax + 1), px, py);
    }
  }
};

}  // namespace talus

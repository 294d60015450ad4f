#pragma once
// Nonsmooth contact dynamics (Moreau-Jean): local frames and Delassus blocks, the exact
// 2x2 Signorini-Coulomb solve, coloured nonlinear Gauss-Seidel sweeps and a relaxed
// Jacobi variant. Body velocities hold v_free + M^-1 H R throughout the iterations.
#include <string>
#include <vector>

#include "kernels/colour.hpp"
#include "kernels/integrate.hpp"
#include "kernels/types.hpp"

namespace talus {

struct NscdStats {
  int iterations = 0;
  double error = 0;          // change of the velocity correction times dt (m)
  int contacts = 0;
  int colours = 0;
  double penetration = 0;    // largest predicted overlap after the step (m)
  bool topology_reused = false;  // incidence and colours kept from the last solve
};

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

struct Nscd {
  std::string solver = "gauss_seidel";
  double tol = 1e-6;
  int max_iterations = 2000;
  double relaxation = 0.3;
  bool same_topology = false;  // set by the caller: contacts (keys, rows) as in the last solve
  Incidence inc;
  Colouring colouring;
  vec3_v v_prev;   // body velocities at the start of an iteration
  vec2_v r_next;   // Jacobi: new impulses
  std::vector<int> colour_lo_;  // host copy of the colour offsets
  int topology_n_ = -1, topology_bodies_ = -1;
  bool colours_valid_ = false;

  NscdStats solve(const Bodies& b, Contacts& c, double dt);

 private:
  void prepare(const Bodies& b, const Contacts& c);
  void gather(const Bodies& b, const Contacts& c);
  void sweep_colour(const Bodies& b, const Contacts& c, int colour, double dt);
  void jacobi_iteration(const Bodies& b, const Contacts& c, double dt);
  double change(const Bodies& b, double dt);
  double predicted_penetration(const Bodies& b, const Contacts& c, double dt);
};

// Relative velocity of side b with respect to side a at contact k, in (n, t).
struct RelVel {
  int2_v body;
  vec2_v normal, arm_a, arm_b;
  vec3_v v;
  KOKKOS_INLINE_FUNCTION void operator()(int k, double& un, double& ut) const {
    const double nx = normal(k, 0), ny = normal(k, 1), tx = -ny, ty = nx;
    const int a = body(k, 0), bb = body(k, 1);
    double ux = v(bb, 0) - v(bb, 2) * arm_b(k, 1), uy = v(bb, 1) + v(bb, 2) * arm_b(k, 0);
    if (a >= 0) {
      ux -= v(a, 0) - v(a, 2) * arm_a(k, 1);
      uy -= v(a, 1) + v(a, 2) * arm_a(k, 0);
    }
    un = ux * nx + uy * ny;
    ut = ux * tx + uy * ty;
  }
};

// Adds the effect of impulse change (dn, dt_) at contact k to the body velocities.
struct ApplyImpulse {
  int2_v body;
  vec2_v normal, arm_a, arm_b;
  vec3_v v;
  real_v im, ii;
  KOKKOS_INLINE_FUNCTION void operator()(int k, double dn, double dtan) const {
    const double nx = normal(k, 0), ny = normal(k, 1);
    const double px = dn * nx - dtan * ny, py = dn * ny + dtan * nx;
    const int a = body(k, 0), bb = body(k, 1);
    v(bb, 0) += im(bb) * px;
    v(bb, 1) += im(bb) * py;
    v(bb, 2) += ii(bb) * cross(arm_b(k, 0), arm_b(k, 1), px, py);
    if (a >= 0) {
      v(a, 0) -= im(a) * px;
      v(a, 1) -= im(a) * py;
      v(a, 2) -= ii(a) * cross(arm_a(k, 0), arm_a(k, 1), px, py);
    }
  }
};

inline void Nscd::prepare(const Bodies& b, const Contacts& c) {
  auto cb = c.body;
  auto nrm = c.normal, aa = c.arm_a, ab = c.arm_b;
  auto W = c.delassus;
  auto im = b.inv_mass, ii = b.inv_inertia;
  Kokkos::parallel_for("Nscd::delassus", range_t(0, c.n), KOKKOS_LAMBDA(int k) {
    const double n[2] = {nrm(k, 0), nrm(k, 1)}, t[2] = {-nrm(k, 1), nrm(k, 0)};
    const double* dir[2] = {n, t};
    double w[4] = {0, 0, 0, 0};
    for (int side = 0; side < 2; ++side) {
      int bd = cb(k, side);
      if (bd < 0) continue;
      double m = im(bd), i = ii(bd);
      double rx = side ? ab(k, 0) : aa(k, 0), ry = side ? ab(k, 1) : aa(k, 1);
      for (int p = 0; p < 2; ++p)
        for (int q = 0; q < 2; ++q)
          w[2 * p + q] += m * (dir[p][0] * dir[q][0] + dir[p][1] * dir[q][1]) +
                          i * cross(rx, ry, dir[p][0], dir[p][1]) * cross(rx, ry, dir[q][0], dir[q][1]);
    }
    for (int e = 0; e < 4; ++e) W(k, e) = w[e];
  });
}

// v = v_free + M^-1 H R, summed per body over its sorted contacts (no atomics).
inline void Nscd::gather(const Bodies& b, const Contacts& c) {
  auto v = b.v, vf = b.v_free;
  auto st = inc.start, li = inc.list;
  auto cb = c.body;
  auto nrm = c.normal, aa = c.arm_a, ab = c.arm_b, R = c.impulse;
  auto im = b.inv_mass, ii = b.inv_inertia;
  Kokkos::parallel_for("Nscd::gather", range_t(0, b.n), KOKKOS_LAMBDA(int bd) {
    double w[3] = {vf(bd, 0), vf(bd, 1), vf(bd, 2)};
    for (int e = st(bd); e < st(bd + 1); ++e) {
      int k = li(e);
      double sgn = cb(k, 1) == bd ? 1.0 : -1.0;
      double rx = cb(k, 1) == bd ? ab(k, 0) : aa(k, 0), ry = cb(k, 1) == bd ? ab(k, 1) : aa(k, 1);
      double px = sgn * (R(k, 0) * nrm(k, 0) - R(k, 1) * nrm(k, 1));
      double py = sgn * (R(k, 0) * nrm(k, 1) + R(k, 1) * nrm(k, 0));
      w[0] += im(bd) * px;
      w[1] += im(bd) * py;
      w[2] += ii(bd) * cross(rx, ry, px, py);
    }
    v(bd, 0) = w[0];
    v(bd, 1) = w[1];
    v(bd, 2) = w[2];
  });
}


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

inline void Nscd::sweep_colour(const Bodies& b, const Contacts& c, int colour, double dt) {
  auto ord = colouring.order;
  auto R = c.impulse;
  RelVel rel{c.body, c.normal, c.arm_a, c.arm_b, b.v};
  LocalUpdate upd{rel, c.delassus, c.impulse, c.gap, c.mu, 1.0 / dt};
  ApplyImpulse apply{c.body, c.normal, c.arm_a, c.arm_b, b.v, b.inv_mass, b.inv_inertia};
  Kokkos::parallel_for("Nscd::gauss_seidel_colour", range_t(colour_lo_[colour], colour_lo_[colour + 1]),
                       KOKKOS_LAMBDA(int e) {
                         int k = ord(e);
                         double rn, rt;
                         upd(k, rn, rt);
                         apply(k, rn - R(k, 0), rt - R(k, 1));
                         R(k, 0) = rn;
                         R(k, 1) = rt;
                       });
}

// All contacts from the same velocities, relaxed, then velocities rebuilt per body.
inline void Nscd::jacobi_iteration(const Bodies& b, const Contacts& c, double dt) {
  if (int(r_next.extent(0)) < c.n) r_next = vec2_v("Nscd::r_next", c.capacity);
  auto rn_ = r_next, R = c.impulse;
  RelVel rel{c.body, c.normal, c.arm_a, c.arm_b, b.v};
  LocalUpdate upd{rel, c.delassus, c.impulse, c.gap, c.mu, 1.0 / dt};
  const double w = relaxation;
  Kokkos::parallel_for("Nscd::jacobi_local", range_t(0, c.n), KOKKOS_LAMBDA(int k) {
    double rn, rt;
    upd(k, rn, rt);
    rn_(k, 0) = rn;
    rn_(k, 1) = rt;
  });
  Kokkos::parallel_for("Nscd::jacobi_relax", range_t(0, c.n), KOKKOS_LAMBDA(int k) {
    R(k, 0) += w * (rn_(k, 0) - R(k, 0));
    R(k, 1) += w * (rn_(k, 1) - R(k, 1));
  });
  gather(b, c);
}

// dt max_b (|dv| + |d omega| reach): the change of the velocity correction, a length.
inline double Nscd::change(const Bodies& b, double dt) {
  auto v = b.v, vp = v_prev;
  auto reach = b.reach;
  double m = 0;
  Kokkos::parallel_reduce(
      "Nscd::change", range_t(0, b.n),
      KOKKOS_LAMBDA(int k, double& e) {
        double dx = v(k, 0) - vp(k, 0), dy = v(k, 1) - vp(k, 1);
        double s = Kokkos::Experimental::sqrt(dx * dx + dy * dy) +
                   Kokkos::Experimental::fabs(v(k, 2) - vp(k, 2)) * reach(k);
        if (s > e) e = s;
      },
      Kokkos::Max<double>(m));
  return m * dt;
}

inline double Nscd::predicted_penetration(const Bodies& b, const Contacts& c, double dt) {
  RelVel rel{c.body, c.normal, c.arm_a, c.arm_b, b.v};
  auto gap = c.gap;
  double m = 0;
  Kokkos::parallel_reduce(
      "Nscd::penetration", range_t(0, c.n),
      KOKKOS_LAMBDA(int k, double& p) {
        double un, ut;
        rel(k, un, ut);
        double g = -(gap(k) + dt * un);
        if (g > p) p = g;
      },
      Kokkos::Max<double>(m));
  return m;
}

inline NscdStats Nscd::solve(const Bodies& b, Contacts& c, double dt) {
  NscdStats st;
  st.contacts = c.n;
  // Incidence and colours follow the contact keys only: rebuilt when these changed.
  const bool rebuild = !same_topology || topology_n_ != c.n || topology_bodies_ != b.n;
  if (rebuild) {
    inc.build(b.n, c);
    colours_valid_ = false;
    topology_n_ = c.n;
    topology_bodies_ = b.n;
  }
  prepare(b, c);
  gather(b, c);  // warm-started impulses act on the free velocities
  if (c.n == 0) return st;
  const bool gs = solver == "gauss_seidel";
  if (gs && !colours_valid_) {
    colours_valid_ = true;
    colouring.run(b, c, inc);
    // Only the ncolours + 1 offsets cross to the host, into a vector kept across steps.
    colour_lo_.resize(colouring.ncolours + 1);
    Kokkos::View<int*, Kokkos::HostSpace, Kokkos::MemoryTraits<Kokkos::Unmanaged>> lo(colour_lo_.data(),
                                                                                       colour_lo_.size());
    Kokkos::deep_copy(lo, Kokkos::subview(colouring.colour_start, Kokkos::make_pair(0, colouring.ncolours + 1)));
  }
  if (gs) st.colours = colouring.ncolours;
  st.topology_reused = !rebuild;
  if (int(v_prev.extent(0)) != b.n) v_prev = vec3_v("Nscd::v_prev", b.n);
  for (int it = 1; it <= max_iterations; ++it) {
    Kokkos::deep_copy(v_prev, b.v);
    if (gs)
      for (int col = 0; col < colouring.ncolours; ++col) sweep_colour(b, c, col, dt);
    else
      jacobi_iteration(b, c, dt);
    st.iterations = it;
    st.error = change(b, dt);
    if (st.error < tol) break;
  }
  st.penetration = predicted_penetration(b, c, dt);
  return st;
}

}  // namespace talus

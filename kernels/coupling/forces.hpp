#pragma once
// Fluid forces on the disks (drag at the disk centre and the pressure gradient, summed
// per grain by the grain engine) and their reaction on the mesh nodes (docs/coupling.md).
#include "kernels/coupling/drag.hpp"
#include "kernels/coupling/locate.hpp"

namespace talus {

// Nodal fields the forces read: superficial velocity, pressure, porosity.
struct NodalFluid {
  vec2_v v;
  real_v p;
  real_v phi;
};

struct FluidProps {
  double rho = 1000, eta = 1e-3;
  bool pore_response = false;  // refresh with the pore fluid's response, k / phi^2 (refresh_drag)
};

// Per-disk drag coefficient k (f_d = k w) and centre velocity, for the fluid's
// semi-implicit drag; kr, the coefficient the grain steps between two exchanges refresh
// the force with (refresh_drag). disk_forces fills all three when k is allocated.
struct DiskDrag {
  real_v k;
  vec2_v u;
  real_v kr;
};

// Velocity of a disk centre (x, y) of body k: the body's velocity plus omega x the lever arm.
template <class Q, class V>
KOKKOS_INLINE_FUNCTION void disk_centre_velocity(const Q& q, const V& v, int k, double x, double y, double& ux,
                                                 double& uy) {
  const double rx = x - q(k, 0), ry = y - q(k, 1);
  ux = v(k, 0) - v(k, 2) * ry;
  uy = v(k, 1) + v(k, 2) * rx;
}

// Per-disk drag (at the interpolated v/phi and phi) and pressure-gradient force
// -pi r^2 grad p (grad p constant on the element). Disks outside the mesh get none.
// phi_disk receives the interpolated porosity (diagnostics, tests); dd (if allocated)
// the drag coefficient, the disk-centre velocity and the refresh coefficient: k, or with
// props.pore_response k / phi^2 (refresh_drag says why).
inline void disk_forces(const CouplingMesh& m, const Bodies& b, const Disks& d,
                        const DiskLocation& loc, const NodalFluid& fl, FluidProps props,
                        const vec2_v& drag, const vec2_v& pressure, const real_v& phi_disk,
                        DiskDrag dd = DiskDrag()) {
  const bool keep = dd.k.extent(0) > 0;
  auto q = b.q, bv = b.v;
  auto body = d.body;
  auto x = d.x;
  auto radius = d.radius;
  auto elem = loc.elem;
  auto wgt = loc.weight;
  Kokkos::parallel_for(
      "Coupling::disk_forces", range_t(0, d.n), KOKKOS_LAMBDA(int i) {
        const int e = elem(i);
        if (e < 0) {
          drag(i, 0) = drag(i, 1) = pressure(i, 0) = pressure(i, 1) = phi_disk(i) = 0.0;
          if (keep) dd.k(i) = dd.u(i, 0) = dd.u(i, 1) = dd.kr(i) = 0.0;
          return;
        }
        double vx = 0, vy = 0, phi = 0, gpx = 0, gpy = 0;
        for (int a = 0; a < 3; ++a) {
          const int n = m.tri(e, a);
          vx += wgt(i, a) * fl.v(n, 0);
          vy += wgt(i, a) * fl.v(n, 1);
          phi += wgt(i, a) * fl.phi(n);
        }
        // grad p = sum_a p_a grad N_a, grad N_0 = -(grad N_1 + grad N_2).
        const double p0 = fl.p(m.tri(e, 0)), p1 = fl.p(m.tri(e, 1)), p2 = fl.p(m.tri(e, 2));
        gpx = (p1 - p0) * m.grad(e, 0) + (p2 - p0) * m.grad(e, 2);
        gpy = (p1 - p0) * m.grad(e, 1) + (p2 - p0) * m.grad(e, 3);
        double ux, uy;
        disk_centre_velocity(q, bv, body(i), x(i, 0), x(i, 1), ux, uy);
        double f[2], kd = 0;
        drag_force(props.rho, props.eta, 2 * radius(i), phi, vx / phi - ux, vy / phi - uy, f, &kd);
        if (keep) {
          dd.k(i) = kd;
          dd.u(i, 0) = ux;
          dd.u(i, 1) = uy;
          dd.kr(i) = props.pore_response ? kd / (phi * phi) : kd;
        }
        drag(i, 0) = f[0];
        drag(i, 1) = f[1];
        const double vol = M_PI * radius(i) * radius(i);
        pressure(i, 0) = -vol * gpx;
        pressure(i, 1) = -vol * gpy;
        phi_disk(i) = phi;
      });
}

// Reaction on the fluid as a nodal force density (N/m^3 per unit depth):
// s_n = -sum_i w_n(i) (c1 f1_i + c2 f2_i) / A_n, so sum_n s_n A_n = -sum_i (c1 f1_i + c2 f2_i).
inline void reaction(const CouplingMesh& m, const DiskLocation& loc, const vec2_v& f1, double c1,
                     const vec2_v& f2, double c2, const vec2_v& source) {
  auto na = m.node_area;
  Kokkos::parallel_for(
      "Coupling::reaction", range_t(0, m.n_nodes), KOKKOS_LAMBDA(int n) {
        double sx = 0, sy = 0;
        visit_node_disks(m, loc, n, [&](int i, double w) {
          sx += w * (c1 * f1(i, 0) + c2 * f2(i, 0));
          sy += w * (c1 * f1(i, 1) + c2 * f2(i, 1));
        });
        source(n, 0) = -sx / na(n);
        source(n, 1) = -sy / na(n);
      });
}

// Semi-implicit drag on the fluid: K_n = sum_i w_n(i) k_i / A_n and the k-weighted grain
// velocity U_n, so that K_n (U_n - v_n/phi_n) is the nodal density of sum_i k_i (u_i - v/phi).
inline void drag_to_nodes(const CouplingMesh& m, const DiskLocation& loc, const DiskDrag& dd,
                          const real_v& K, const vec2_v& U) {
  auto na = m.node_area;
  Kokkos::parallel_for(
      "Coupling::drag_to_nodes", range_t(0, m.n_nodes), KOKKOS_LAMBDA(int n) {
        double k = 0, ux = 0, uy = 0;
        visit_node_disks(m, loc, n, [&](int i, double w) {
          k += w * dd.k(i);
          ux += w * dd.k(i) * dd.u(i, 0);
          uy += w * dd.k(i) * dd.u(i, 1);
        });
        K(n) = k / na(n);
        U(n, 0) = k > 0 ? ux / k : 0.0;
        U(n, 1) = k > 0 ? uy / k : 0.0;
      });
}

// Between two exchanges: the force of each disk at its velocity now, with the fluid and
// the coefficients of the exchange held, f_i = f_ex,i + kr_i (u_ex,i - u_i) (f_ex: the drag
// and pressure force of the exchange, u_ex the disk-centre velocity then). Holding the
// whole force instead is explicit in the grain velocity over the fluid step, which diverges
// once it exceeds the drag's relaxation time (docs/coupling.md "Fluid step").
// kr = k refreshes the drag alone, the fluid's velocity and pressure held. In a dense pack a
// change du of the grains' velocity also drives the pore fluid: at zero mixture flux
// (phi v_f + (1 - phi) u = const, a pack compacting on a floor) the fluid counterflows,
// dv_f = -(1 - phi)/phi du, so the drag changes by -k du / phi, and the pore pressure that
// pushes it through the pack, grad p = sum f_d / (phi V), adds (1 - phi)/phi of that on the
// disks: -k du / phi^2 in all. kr = k / phi^2 (fluid/grain_pressure: refreshed) refreshes that
// response at every grain step instead of holding it over the fluid step: explicit over one
// grain step, as the drag, so stable while kr dt / m < 2 (docs/coupling.md).
inline void refresh_drag(const Bodies& b, const Disks& d, const vec2_v& f_ex, const DiskDrag& dd) {
  auto q = b.q, bv = b.v;
  auto body = d.body;
  auto x = d.x, out = d.force;
  Kokkos::parallel_for(
      "Coupling::refresh_drag", range_t(0, d.n), KOKKOS_LAMBDA(int i) {
        double ux, uy;
        disk_centre_velocity(q, bv, body(i), x(i, 0), x(i, 1), ux, uy);
        out(i, 0) = f_ex(i, 0) + dd.kr(i) * (dd.u(i, 0) - ux);
        out(i, 1) = f_ex(i, 1) + dd.kr(i) * (dd.u(i, 1) - uy);
      });
}

// out = a + b (per disk: the total fluid force handed to the grain engine).
inline void add_forces(const vec2_v& a, const vec2_v& b, const vec2_v& out) {
  Kokkos::parallel_for(
      "Coupling::add_forces", range_t(0, int(out.extent(0))), KOKKOS_LAMBDA(int i) {
        out(i, 0) = a(i, 0) + b(i, 0);
        out(i, 1) = a(i, 1) + b(i, 1);
      });
}

}  // namespace talus

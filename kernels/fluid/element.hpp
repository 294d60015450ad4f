#pragma once
// Element kernel of the volume-averaged Navier-Stokes equations (paper eqs. 1-2) on
// P1-P1 triangles with SUPG, PSPG and LSIC terms (Tezduyar 1992; Tezduyar & Osawa 2000).
// Unknown v is the superficial velocity, u = v / phi the interstitial one.
//
// Momentum (test w), continuity (test q), backward Euler:
//   (w, rho (v - v^n)/dt + rho [(grad v) u + v div u] - f - phi rho g)
//   + (grad w, 2 eta phi d(u)) - (P(w), p) + <w, p_bc n> - <w, beta rho (u.n)_- v>
//   + sum_K (tau_s u.grad w, r_M) + sum_K (rho tau_c div w, div v + dphi/dt) = 0
//   (q, div v + dphi/dt) + sum_K (tau_p / rho grad q, r_M) = 0
// with P(w) = div w (total form, eq. 2) or div(phi w) (phase form) and the strong
// momentum residual r_M (second derivatives of P1 fields vanish and are dropped).
// The Jacobian freezes tau and the advecting velocity of the SUPG test function; the
// convection (both terms of the conservative form) is linearised exactly when `newton`
// (Picard/Oseen otherwise).
// Orthogonal subscales (Codina 2000): SUPG and PSPG see r_M - Pi_h(r_M), Pi_h the
// lumped-mass L2 projection onto P1 nodes (project_residual), lagged in the Jacobian.
#include <Kokkos_Core.hpp>

#include "kernels/fluid/p1.hpp"
#include "kernels/fluid/tpetra_types.hpp"

namespace talus::fluid {

// Everything the element kernel reads. Node arrays are indexed by overlap (owned +
// ghost) local node index; dof arrays by overlap dof index 3 * node + c.
struct AssemblyData {
  Kokkos::View<lo_t* [3], fdevice_t> elem_nodes;  // owned elements, overlap node ids
  Kokkos::View<lo_t* [9], fdevice_t> elem_cols;   // matrix column ids of the 9 dofs
  Kokkos::View<double* [2], fdevice_t> x;         // node coordinates
  Kokkos::View<double*, fdevice_t> porosity;      // phi at t^{n+1}
  Kokkos::View<double*, fdevice_t> porosity_old;  // phi at t^n
  Kokkos::View<double* [2], fdevice_t> source;    // momentum source f (N/m^3)
  // Semi-implicit drag f_d = K (u_grain - v / phi): K (kg/m^3/s), u_grain (m/s).
  Kokkos::View<double* [3], fdevice_t> drag;
  Kokkos::View<int*, fdevice_t> dirichlet;  // 1 if the overlap dof is Dirichlet
  // Owned Dirichlet dofs and their values, applied once by the owner.
  Kokkos::View<lo_t*, fdevice_t> bc_dofs;
  Kokkos::View<lo_t*, fdevice_t> bc_cols;
  Kokkos::View<double*, fdevice_t> bc_values;
  Kokkos::View<double*, fdevice_t> traction;  // owned dofs: weak boundary residual
  // Owned nodes on open boundaries: beta L n (L the node's share of the boundary length,
  // n the outward normal), zero elsewhere; and the matrix columns of the node's velocity.
  Kokkos::View<double* [2], fdevice_t> backflow;
  Kokkos::View<lo_t* [2], fdevice_t> backflow_cols;
  // Overlap dofs: lumped L2 projection Pi_h(r_M) at 3 n, 3 n + 1 (read if orthogonal).
  Kokkos::View<double*, fdevice_t> projection;
};

struct AssemblyParams {
  double rho = 1.0;
  double eta = 1e-3;
  double g[2] = {0.0, 0.0};
  double inv_dt = 0.0;         // 1/dt (0: steady)
  double inv_dt_pseudo = 0.0;  // pseudo-transient continuation, Jacobian only
  double c_supg = 1.0, c_pspg = 1.0, c_lsic = 1.0;
  double c_visc = 12.0;  // tau viscous limit h^2 / (c_visc nu)
  bool newton = true;
  bool phase_pressure = false;
  bool conservative = true;
  bool orthogonal = false;  // SUPG/PSPG see r_M - Pi_h(r_M) (Pi_h lagged in the Jacobian)
  bool matrix = true;       // false: residual only
};

using local_matrix_t = matrix_t::local_matrix_device_type;
using view2_t = Kokkos::View<double**, Kokkos::LayoutLeft, fdevice_t>;
using cview2_t = Kokkos::View<const double**, Kokkos::LayoutLeft, fdevice_t>;

// Nodal values and element-constant gradients of one triangle.
struct Element {
  lo_t n[3];
  double b[3][2], v[3][2], vn[3][2], p[3], phi[3], phin[3], f[3][2], kd[3][3];
  double area;
  double G[2][2], gp[2], gphi[2];  // grad v, grad p, grad phi
};

KOKKOS_INLINE_FUNCTION void gather(const AssemblyData& d, const cview2_t& s, const cview2_t& s_old,
                                   const int e, Element& el) {
  double xa[3][2];
  for (int a = 0; a < 3; ++a) {
    const lo_t n = el.n[a] = d.elem_nodes(e, a);
    xa[a][0] = d.x(n, 0);
    xa[a][1] = d.x(n, 1);
    for (int i = 0; i < 2; ++i) {
      el.v[a][i] = s(kDofs * n + i, 0);
      el.vn[a][i] = s_old(kDofs * n + i, 0);
      el.f[a][i] = d.source(n, i);
    }
    for (int c = 0; c < 3; ++c) el.kd[a][c] = d.drag(n, c);
    el.p[a] = s(kDofs * n + 2, 0);
    el.phi[a] = d.porosity(n);
    el.phin[a] = d.porosity_old(n);
  }
  const double det = p1_gradients(xa, el.b);
  el.area = 0.5 * (det > 0 ? det : -det);
  for (int i = 0; i < 2; ++i) {
    el.gp[i] = el.gphi[i] = 0.0;
    for (int j = 0; j < 2; ++j) el.G[i][j] = 0.0;
  }
  for (int a = 0; a < 3; ++a)
    for (int j = 0; j < 2; ++j) {
      for (int i = 0; i < 2; ++i) el.G[i][j] += el.v[a][i] * el.b[a][j];
      el.gp[j] += el.p[a] * el.b[a][j];
      el.gphi[j] += el.phi[a] * el.b[a][j];
    }
}

// Fields at one of the three quadrature points (mid-way to the vertices, weight |K|/3),
// with the Galerkin part rgal and the whole strong residual rm of the momentum equation.
struct QuadPoint {
  double N[3];
  double vq[2], pq, phq, Kq;
  double uq[2], gu[2][2];  // interstitial velocity and grad(v / phi)
  double divu, dphi, P;    // div u (conservative form only), dphi/dt, pressure factor
  double rgal[2], rm[2];
};

KOKKOS_INLINE_FUNCTION void evaluate(const Element& el, const AssemblyParams& prm, const int q,
                                     QuadPoint& qp) {
  const double rho = prm.rho;
  double vnq[2] = {0, 0}, fq[2] = {0, 0}, phnq = 0, upq[2] = {0, 0};
  qp.vq[0] = qp.vq[1] = qp.pq = qp.phq = qp.Kq = 0.0;
  for (int a = 0; a < 3; ++a) {
    const double N = qp.N[a] = (a == q) ? 2.0 / 3.0 : 1.0 / 6.0;
    for (int i = 0; i < 2; ++i) {
      qp.vq[i] += N * el.v[a][i];
      vnq[i] += N * el.vn[a][i];
      fq[i] += N * el.f[a][i];
    }
    qp.pq += N * el.p[a];
    qp.Kq += N * el.kd[a][0];
    upq[0] += N * el.kd[a][1];
    upq[1] += N * el.kd[a][2];
    qp.phq += N * el.phi[a];
    phnq += N * el.phin[a];
  }
  const double phq = qp.phq;
  qp.uq[0] = qp.vq[0] / phq;
  qp.uq[1] = qp.vq[1] / phq;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) qp.gu[i][j] = (el.G[i][j] - qp.uq[i] * el.gphi[j]) / phq;
  qp.divu = prm.conservative ? qp.gu[0][0] + qp.gu[1][1] : 0.0;
  qp.dphi = (phq - phnq) * prm.inv_dt;
  qp.P = prm.phase_pressure ? phq : 1.0;
  for (int i = 0; i < 2; ++i) {
    const double conv = rho * (el.G[i][0] * qp.uq[0] + el.G[i][1] * qp.uq[1] + qp.vq[i] * qp.divu);
    qp.rgal[i] = rho * (qp.vq[i] - vnq[i]) * prm.inv_dt + conv - fq[i] - phq * rho * prm.g[i] -
                 qp.Kq * (upq[i] - qp.uq[i]);
    qp.rm[i] = qp.rgal[i] + qp.P * el.gp[i];
  }
}

struct ElementKernel {
  AssemblyData d;
  AssemblyParams prm;
  cview2_t s, s_old;
  view2_t r;
  local_matrix_t A;

  KOKKOS_INLINE_FUNCTION void operator()(const int e) const {
    Element el;
    gather(d, s, s_old, e, el);
    const lo_t* n = el.n;
    const double(*b)[2] = el.b;
    const double(*G)[2] = el.G;
    const double* gphi = el.gphi;
    const double area = el.area;
    const double divv = G[0][0] + G[1][1];

    // Stabilisation parameters from centroid values.
    const double rho = prm.rho, nu = prm.eta / prm.rho;
    double uc[2], phic = (el.phi[0] + el.phi[1] + el.phi[2]) / 3.0;
    for (int i = 0; i < 2; ++i) uc[i] = (el.v[0][i] + el.v[1][i] + el.v[2][i]) / (3.0 * phic);
    const double umag = Kokkos::Experimental::sqrt(uc[0] * uc[0] + uc[1] * uc[1]);
    const double h = Kokkos::Experimental::sqrt(2.0 * area);
    double sum_ub = 0.0;
    for (int a = 0; a < 3; ++a) {
      const double ub = uc[0] * b[a][0] + uc[1] * b[a][1];
      sum_ub += ub > 0 ? ub : -ub;
    }
    const double hu = (sum_ub > 1e-300) ? 2.0 * umag / sum_ub : h;  // streamline length
    const double t_adv = 2.0 * umag / hu, t_visc = prm.c_visc * nu / (h * h);
    const double t_dt = 2.0 * prm.inv_dt;
    const double tau_steady = 1.0 / Kokkos::Experimental::sqrt(t_adv * t_adv + t_visc * t_visc);
    const double tau =
        1.0 / Kokkos::Experimental::sqrt(t_dt * t_dt + t_adv * t_adv + t_visc * t_visc);
    const double tau_s = prm.c_supg * tau, tau_p = prm.c_pspg * tau;
    const double tau_c = prm.c_lsic * h * h / (8.0 * tau_steady);

    double Re[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
    double Ke[9][9];
    for (int I = 0; I < 9; ++I)
      for (int J = 0; J < 9; ++J) Ke[I][J] = 0.0;

    const double w = area / 3.0;
    for (int q = 0; q < 3; ++q) {
      QuadPoint qp;
      evaluate(el, prm, q, qp);
      const double* N = qp.N;
      const double* uq = qp.uq;
      const double* vq = qp.vq;
      const double phq = qp.phq, pq = qp.pq, Kq = qp.Kq, P = qp.P;
      const double divu = qp.divu, dphi = qp.dphi;
      const double* rgal = qp.rgal;
      // Residual seen by SUPG and PSPG: r_M, or its part orthogonal to the P1 space.
      double rm[2] = {qp.rm[0], qp.rm[1]};
      if (prm.orthogonal)
        for (int a = 0; a < 3; ++a)
          for (int i = 0; i < 2; ++i) rm[i] -= N[a] * d.projection(kDofs * n[a] + i);
      double sig[2][2];
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) sig[i][j] = prm.eta * phq * (qp.gu[i][j] + qp.gu[j][i]);
      double ub[3];
      for (int a = 0; a < 3; ++a) ub[a] = uq[0] * b[a][0] + uq[1] * b[a][1];

      // Residual.
      for (int a = 0; a < 3; ++a) {
        for (int i = 0; i < 2; ++i) {
          double pw = P * b[a][i] + (prm.phase_pressure ? N[a] * gphi[i] : 0.0);
          Re[3 * a + i] +=
              w * (N[a] * rgal[i] + sig[i][0] * b[a][0] + sig[i][1] * b[a][1] - pq * pw +
                   tau_s * ub[a] * rm[i] + rho * tau_c * b[a][i] * (divv + dphi));
        }
        Re[3 * a + 2] +=
            w * (N[a] * (divv + dphi) + tau_p / rho * (b[a][0] * rm[0] + b[a][1] * rm[1]));
      }
      if (!prm.matrix) continue;

      // Jacobian.
      for (int bb = 0; bb < 3; ++bb) {
        // d r_M,i / d v_{bb,j} = Dd delta_ij + Dn_ij
        const double Dd = rho * (N[bb] * prm.inv_dt + ub[bb] + divu * N[bb]) + Kq * N[bb] / phq;
        double gb[2];  // d(grad u)/d v_b: (grad N_b - N_b grad phi / phi) / phi
        for (int j = 0; j < 2; ++j) gb[j] = (b[bb][j] - N[bb] * gphi[j] / phq) / phq;
        double Dn[2][2];  // Newton part: (grad v) dv/phi and v d(div u)
        for (int i = 0; i < 2; ++i)
          for (int j = 0; j < 2; ++j)
            Dn[i][j] =
                prm.newton
                    ? rho * (G[i][j] * N[bb] / phq + (prm.conservative ? vq[i] * gb[j] : 0.0))
                    : 0.0;
        for (int a = 0; a < 3; ++a) {
          const double visc_aa = prm.eta * phq * (gb[0] * b[a][0] + gb[1] * b[a][1]);
          for (int i = 0; i < 2; ++i) {
            const double pw = P * b[a][i] + (prm.phase_pressure ? N[a] * gphi[i] : 0.0);
            for (int j = 0; j < 2; ++j) {
              const double D = (i == j ? Dd : 0.0) + Dn[i][j];
              double k = N[a] * D + (i == j ? visc_aa : 0.0) + prm.eta * phq * gb[i] * b[a][j] +
                         tau_s * ub[a] * D + rho * tau_c * b[a][i] * b[bb][j];
              Ke[3 * a + i][3 * bb + j] += w * k;
            }
            Ke[3 * a + i][3 * bb + 2] += w * (-N[bb] * pw + tau_s * ub[a] * P * b[bb][i]);
          }
          for (int j = 0; j < 2; ++j) {
            double k = N[a] * b[bb][j] + tau_p / rho * b[a][j] * Dd;
            for (int i = 0; i < 2; ++i) k += tau_p / rho * b[a][i] * Dn[i][j];
            Ke[3 * a + 2][3 * bb + j] += w * k;
          }
          Ke[3 * a + 2][3 * bb + 2] +=
              w * tau_p / rho * P * (b[a][0] * b[bb][0] + b[a][1] * b[bb][1]);
        }
      }
    }
    if (prm.matrix && prm.inv_dt_pseudo > 0.0)
      for (int a = 0; a < 3; ++a)
        for (int i = 0; i < 2; ++i) Ke[3 * a + i][3 * a + i] += rho * prm.inv_dt_pseudo * w;

    // Scatter: Dirichlet rows get nothing in column 0 and in the matrix.
    lo_t cols[9];
    for (int J = 0; J < 9; ++J) cols[J] = d.elem_cols(e, J);
    for (int a = 0; a < 3; ++a)
      for (int c = 0; c < 3; ++c) {
        const int I = 3 * a + c;
        const lo_t row = kDofs * n[a] + c;
        Kokkos::atomic_add(&r(row, 1), Re[I]);
        if (d.dirichlet(row)) continue;
        Kokkos::atomic_add(&r(row, 0), Re[I]);
        if (prm.matrix) A.sumIntoValues(row, cols, 9, Ke[I], true, true);
      }
  }
};

// Sums (N_a, r_M) into dofs 3a, 3a+1 and the lumped mass (N_a, 1) into dof 3a+2.
struct ProjectionKernel {
  AssemblyData d;
  AssemblyParams prm;
  cview2_t s, s_old;
  view2_t r;

  KOKKOS_INLINE_FUNCTION void operator()(const int e) const {
    Element el;
    gather(d, s, s_old, e, el);
    const double w = el.area / 3.0;
    double Re[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
    for (int q = 0; q < 3; ++q) {
      QuadPoint qp;
      evaluate(el, prm, q, qp);
      for (int a = 0; a < 3; ++a) {
        Re[a][0] += w * qp.N[a] * qp.rm[0];
        Re[a][1] += w * qp.N[a] * qp.rm[1];
        Re[a][2] += w * qp.N[a];
      }
    }
    for (int a = 0; a < 3; ++a)
      for (int c = 0; c < 3; ++c) Kokkos::atomic_add(&r(kDofs * el.n[a] + c, 0), Re[a][c]);
  }
};

}  // namespace talus::fluid

// Element kernel of the volume-averaged Navier-Stokes equations (paper eqs. 1-2) on
// P1-P1 triangles with SUPG, PSPG and LSIC terms (Tezduyar 1992; Tezduyar & Osawa 2000).
// Unknown v is the superficial velocity, u = v / phi the interstitial one.
//
// Momentum (test w), continuity (test q), backward Euler:
//   (w, rho (v - v^n)/dt + rho [(grad v) u + v div u] - f - phi rho g)
//   + (grad w, 2 eta phi d(u)) - (P(w), p) + <w, p_bc n>
//   + sum_K (tau_s u.grad w, r_M) + sum_K (rho tau_c div w, div v + dphi/dt) = 0
//   (q, div v + dphi/dt) + sum_K (tau_p / rho grad q, r_M) = 0
// with P(w) = div w (total form, eq. 2) or div(phi w) (phase form) and the strong
// momentum residual r_M (second derivatives of P1 fields vanish and are dropped).
// The Jacobian freezes tau and the advecting velocity of the SUPG test function; the
// convection (both terms of the conservative form) is linearised exactly when `newton`
// (Picard/Oseen otherwise).
// Orthogonal subscales (Codina 2000): SUPG and PSPG see r_M - Pi_h(r_M), Pi_h the
// lumped-mass L2 projection onto P1 nodes (project_residual), lagged in the Jacobian.
#include "fluid/assembly.hpp"

namespace talus::fluid {

namespace {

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
  const double det =
      (xa[1][0] - xa[0][0]) * (xa[2][1] - xa[0][1]) - (xa[2][0] - xa[0][0]) * (xa[1][1] - xa[0][1]);
  el.area = 0.5 * (det > 0 ? det : -det);
  for (int a = 0; a < 3; ++a) {
    const int a1 = (a + 1) % 3, a2 = (a + 2) % 3;
    el.b[a][0] = (xa[a1][1] - xa[a2][1]) / det;
    el.b[a][1] = (xa[a2][0] - xa[a1][0]) / det;
  }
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

}  // namespace

int colour_elements(const std::vector<long long>& tri_nodes, std::vector<int>& colour) {
  const size_t ne = tri_nodes.size() / 3;
  long long nmax = 0;
  for (long long n : tri_nodes) nmax = std::max(nmax, n);
  // Colours already taken around each node, as a bit set of 64-colour words.
  std::vector<std::vector<unsigned long long>> used(nmax + 1);
  colour.assign(ne, 0);
  int ncol = 0;
  for (size_t e = 0; e < ne; ++e) {
    int c = 0;
    for (;; ++c) {
      bool taken = false;
      for (int a = 0; a < 3 && !taken; ++a) {
        const auto& u = used[tri_nodes[3 * e + a]];
        taken = size_t(c / 64) < u.size() && ((u[c / 64] >> (c % 64)) & 1ull);
      }
      if (!taken) break;
    }
    colour[e] = c;
    ncol = std::max(ncol, c + 1);
    for (int a = 0; a < 3; ++a) {
      auto& u = used[tri_nodes[3 * e + a]];
      if (u.size() <= size_t(c / 64)) u.resize(c / 64 + 1, 0ull);
      u[c / 64] |= 1ull << (c % 64);
    }
  }
  return ncol;
}

void assemble(const AssemblyData& data, const ElementColours& colours, const AssemblyParams& params,
              const mv_t& state, const mv_t& state_old, matrix_t* A, femv_t& R) {
  if (A) {
    A->beginAssembly();
    A->setAllToScalar(0.0);
  }
  R.beginAssembly();
  R.putScalar(0.0);
  {
    ElementKernel k;
    k.d = data;
    k.prm = params;
    k.prm.matrix = params.matrix && A != nullptr;
    k.s = state.getLocalViewDevice(Tpetra::Access::ReadOnly);
    k.s_old = state_old.getLocalViewDevice(Tpetra::Access::ReadOnly);
    k.r = R.getLocalViewDevice(Tpetra::Access::ReadWrite);
    if (A) k.A = A->getLocalMatrixDevice();
    for (size_t c = 0; c + 1 < colours.size(); ++c)
      Kokkos::parallel_for("fluid::assemble_elements",
                           Kokkos::RangePolicy<fexec_t>(colours[c], colours[c + 1]), k);

    // Owned Dirichlet dofs: identity row, residual = value now - prescribed value;
    // the weak boundary terms of owned dofs.
    auto r = k.r;
    auto s = k.s;
    auto Am = k.A;
    auto bc_dofs = data.bc_dofs, bc_cols = data.bc_cols;
    auto bc_values = data.bc_values;
    const bool with_matrix = k.prm.matrix;
    Kokkos::parallel_for(
        "fluid::apply_dirichlet", Kokkos::RangePolicy<fexec_t>(0, bc_dofs.extent(0)),
        KOKKOS_LAMBDA(const int k2) {
          const lo_t row = bc_dofs(k2);
          r(row, 0) += s(row, 0) - bc_values(k2);
          if (with_matrix) {
            const lo_t col = bc_cols(k2);
            const double one = 1.0;
            Am.sumIntoValues(row, &col, 1, &one, true, true);
          }
        });
    auto tr = data.traction;
    auto dir = data.dirichlet;
    Kokkos::parallel_for(
        "fluid::boundary_traction", Kokkos::RangePolicy<fexec_t>(0, tr.extent(0)),
        KOKKOS_LAMBDA(const int i) {
          r(i, 1) += tr(i);
          if (!dir(i)) r(i, 0) += tr(i);
        });
    Kokkos::fence();
  }
  if (A) A->endAssembly();
  R.endAssembly();
}

}  // namespace talus::fluid

namespace talus::fluid {

void project_residual(const AssemblyData& data, const ElementColours& colours,
                      const AssemblyParams& params, const mv_t& state, const mv_t& state_old,
                      femv_t& P) {
  P.beginAssembly();
  P.putScalar(0.0);
  {
    ProjectionKernel k;
    k.d = data;
    k.prm = params;
    k.s = state.getLocalViewDevice(Tpetra::Access::ReadOnly);
    k.s_old = state_old.getLocalViewDevice(Tpetra::Access::ReadOnly);
    k.r = P.getLocalViewDevice(Tpetra::Access::ReadWrite);
    for (size_t c = 0; c + 1 < colours.size(); ++c)
      Kokkos::parallel_for("fluid::project_residual",
                           Kokkos::RangePolicy<fexec_t>(colours[c], colours[c + 1]), k);
    Kokkos::fence();
  }
  P.endAssembly();  // shared nodes summed on their owners: whole patches, then divide
  auto p = P.getLocalViewDevice(Tpetra::Access::ReadWrite);
  const int nn = static_cast<int>(p.extent(0)) / kDofs;
  Kokkos::parallel_for(
      "fluid::divide_lumped_mass", Kokkos::RangePolicy<fexec_t>(0, nn), KOKKOS_LAMBDA(const int i) {
        const double m = p(kDofs * i + 2, 0);
        p(kDofs * i, 0) /= m;
        p(kDofs * i + 1, 0) /= m;
        p(kDofs * i + 2, 0) = 0.0;  // the pressure dof carries no projection
      });
  Kokkos::fence();
}

}  // namespace talus::fluid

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
#include "fluid/assembly.hpp"

namespace talus::fluid {

namespace {

using local_matrix_t = matrix_t::local_matrix_device_type;
using view2_t = Kokkos::View<double**, Kokkos::LayoutLeft, fdevice_t>;
using cview2_t = Kokkos::View<const double**, Kokkos::LayoutLeft, fdevice_t>;

struct ElementKernel {
  AssemblyData d;
  AssemblyParams prm;
  cview2_t s, s_old;
  view2_t r;
  local_matrix_t A;

  KOKKOS_INLINE_FUNCTION void operator()(const int e) const {
    lo_t n[3];
    double xa[3][2], b[3][2], v[3][2], vn[3][2], p[3], phi[3], phin[3], f[3][2], kd[3][3];
    for (int a = 0; a < 3; ++a) {
      n[a] = d.elem_nodes(e, a);
      xa[a][0] = d.x(n[a], 0);
      xa[a][1] = d.x(n[a], 1);
      for (int i = 0; i < 2; ++i) {
        v[a][i] = s(kDofs * n[a] + i, 0);
        vn[a][i] = s_old(kDofs * n[a] + i, 0);
        f[a][i] = d.source(n[a], i);
      }
      for (int c = 0; c < 3; ++c) kd[a][c] = d.drag(n[a], c);
      p[a] = s(kDofs * n[a] + 2, 0);
      phi[a] = d.porosity(n[a]);
      phin[a] = d.porosity_old(n[a]);
    }
    const double det = (xa[1][0] - xa[0][0]) * (xa[2][1] - xa[0][1]) -
                       (xa[2][0] - xa[0][0]) * (xa[1][1] - xa[0][1]);
    const double area = 0.5 * (det > 0 ? det : -det);
    for (int a = 0; a < 3; ++a) {
      const int a1 = (a + 1) % 3, a2 = (a + 2) % 3;
      b[a][0] = (xa[a1][1] - xa[a2][1]) / det;
      b[a][1] = (xa[a2][0] - xa[a1][0]) / det;
    }
    // Element-constant gradients.
    double G[2][2] = {{0, 0}, {0, 0}}, gp[2] = {0, 0}, gphi[2] = {0, 0};
    for (int a = 0; a < 3; ++a)
      for (int j = 0; j < 2; ++j) {
        for (int i = 0; i < 2; ++i) G[i][j] += v[a][i] * b[a][j];
        gp[j] += p[a] * b[a][j];
        gphi[j] += phi[a] * b[a][j];
      }
    const double divv = G[0][0] + G[1][1];

    // Stabilisation parameters from centroid values.
    const double rho = prm.rho, nu = prm.eta / prm.rho;
    double uc[2], phic = (phi[0] + phi[1] + phi[2]) / 3.0;
    for (int i = 0; i < 2; ++i) uc[i] = (v[0][i] + v[1][i] + v[2][i]) / (3.0 * phic);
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
      double N[3];
      for (int a = 0; a < 3; ++a) N[a] = (a == q) ? 2.0 / 3.0 : 1.0 / 6.0;
      double vq[2] = {0, 0}, vnq[2] = {0, 0}, fq[2] = {0, 0}, pq = 0, phq = 0, phnq = 0;
      double Kq = 0, upq[2] = {0, 0};
      for (int a = 0; a < 3; ++a) {
        for (int i = 0; i < 2; ++i) {
          vq[i] += N[a] * v[a][i];
          vnq[i] += N[a] * vn[a][i];
          fq[i] += N[a] * f[a][i];
        }
        pq += N[a] * p[a];
        Kq += N[a] * kd[a][0];
        upq[0] += N[a] * kd[a][1];
        upq[1] += N[a] * kd[a][2];
        phq += N[a] * phi[a];
        phnq += N[a] * phin[a];
      }
      const double uq[2] = {vq[0] / phq, vq[1] / phq};
      double gu[2][2];  // grad(v / phi)
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) gu[i][j] = (G[i][j] - uq[i] * gphi[j]) / phq;
      const double divu = prm.conservative ? gu[0][0] + gu[1][1] : 0.0;
      const double dphi = (phq - phnq) * prm.inv_dt;
      const double P = prm.phase_pressure ? phq : 1.0;
      double rm[2], rgal[2];
      for (int i = 0; i < 2; ++i) {
        const double conv = rho * (G[i][0] * uq[0] + G[i][1] * uq[1] + vq[i] * divu);
        rgal[i] = rho * (vq[i] - vnq[i]) * prm.inv_dt + conv - fq[i] - phq * rho * prm.g[i] -
                  Kq * (upq[i] - uq[i]);
        rm[i] = rgal[i] + P * gp[i];
      }
      double sig[2][2];
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) sig[i][j] = prm.eta * phq * (gu[i][j] + gu[j][i]);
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

}  // namespace

void assemble(const AssemblyData& data, const AssemblyParams& params, const mv_t& state,
              const mv_t& state_old, matrix_t* A, femv_t& R) {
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
    const int ne = static_cast<int>(data.elem_nodes.extent(0));
    Kokkos::parallel_for("fluid::assemble_elements", Kokkos::RangePolicy<fexec_t>(0, ne), k);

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

// Host side of the element assembly: colouring, the colour-by-colour launches of the
// kernels of kernels/fluid/element.hpp, Dirichlet rows and the FE assembly bracket.
#include "fluid/assembly.hpp"

#include <algorithm>

namespace talus::fluid {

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
      Kokkos::parallel_for("Assembly::elements",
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
        "Assembly::dirichlet", Kokkos::RangePolicy<fexec_t>(0, bc_dofs.extent(0)),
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
        "Assembly::traction", Kokkos::RangePolicy<fexec_t>(0, tr.extent(0)),
        KOKKOS_LAMBDA(const int i) {
          r(i, 1) += tr(i);
          if (!dir(i)) r(i, 0) += tr(i);
        });
    // Backflow: residual -rho min(v.W, 0) v / phi, W = beta L n; Newton Jacobian
    // -rho / phi [min(v.W, 0) I + H(-v.W) v W^T] (the min frozen for Picard).
    auto bf = data.backflow;
    auto bfc = data.backflow_cols;
    auto phi = data.porosity;
    const double rho = k.prm.rho;
    const bool newton = k.prm.newton;
    Kokkos::parallel_for(
        "Assembly::backflow", Kokkos::RangePolicy<fexec_t>(0, bf.extent(0)),
        KOKKOS_LAMBDA(const int i) {
          const double W[2] = {bf(i, 0), bf(i, 1)};
          const double v[2] = {s(kDofs * i, 0), s(kDofs * i + 1, 0)};
          const double vw = v[0] * W[0] + v[1] * W[1];
          if (!(vw < 0.0)) return;  // outflow, tangential or off the open boundary
          const double c0 = rho / phi(i);
          for (int c = 0; c < 2; ++c) {
            const lo_t row = kDofs * i + c;
            r(row, 1) -= c0 * vw * v[c];
            if (dir(row)) continue;
            r(row, 0) -= c0 * vw * v[c];
            if (!with_matrix) continue;
            double vals[2];
            for (int d = 0; d < 2; ++d)
              vals[d] = -c0 * ((c == d ? vw : 0.0) + (newton ? v[c] * W[d] : 0.0));
            lo_t cols[2] = {bfc(i, 0), bfc(i, 1)};
            Am.sumIntoValues(row, cols, 2, vals, true, true);
          }
        });
    Kokkos::fence();
  }
  if (A) A->endAssembly();
  R.endAssembly();
}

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
      Kokkos::parallel_for("Assembly::project_residual",
                           Kokkos::RangePolicy<fexec_t>(colours[c], colours[c + 1]), k);
    Kokkos::fence();
  }
  P.endAssembly();  // shared nodes summed on their owners: whole patches, then divide
  auto p = P.getLocalViewDevice(Tpetra::Access::ReadWrite);
  const int nn = static_cast<int>(p.extent(0)) / kDofs;
  Kokkos::parallel_for(
      "Assembly::divide_lumped_mass", Kokkos::RangePolicy<fexec_t>(0, nn),
      KOKKOS_LAMBDA(const int i) {
        const double m = p(kDofs * i + 2, 0);
        p(kDofs * i, 0) /= m;
        p(kDofs * i + 1, 0) /= m;
        p(kDofs * i + 2, 0) = 0.0;  // the pressure dof carries no projection
      });
  Kokkos::fence();
}

}  // namespace talus::fluid

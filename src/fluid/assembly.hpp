#pragma once
// Element loop of the stabilised P1-P1 VANS equations: residual and (approximate
// Newton or Picard) Jacobian into an FECrsMatrix and FEMultiVector.
#include <Kokkos_Core.hpp>
#include <vector>

#include "fluid/fluid_types.hpp"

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

// Assembles into `A` (if params.matrix) and into column 0 (with boundary conditions)
// and column 1 (raw residual: reactions at Dirichlet nodes) of `R`. `state` and
// `state_old` are the current iterate and the previous time level on the overlap map.
// Returns the number of elements assembled.
// Elements are stored sorted by colour, colour c in [start[c], start[c + 1]): no two
// elements of a colour share a node, so every entry gets at most one (atomic, hence
// uncontended) add per colour, in colour order: the sums have the same bits for any
// thread count.
using ElementColours = std::vector<int>;

// Greedy colouring of triangles (3 node ids each) by shared nodes; returns the colour
// of each and the number of colours.
int colour_elements(const std::vector<long long>& tri_nodes, std::vector<int>& colour);

void assemble(const AssemblyData& data, const ElementColours& colours, const AssemblyParams& params,
              const mv_t& state, const mv_t& state_old, matrix_t* A, femv_t& R);

// Lumped-mass L2 projection of the strong momentum residual onto the P1 nodes,
// Pi_a = (N_a, r_M) / (N_a, 1), into dofs 3 a and 3 a + 1 of the owned vector `P`
// (one column; dof 3 a + 2 is set to 0). Every element counts, Dirichlet nodes too.
void project_residual(const AssemblyData& data, const ElementColours& colours,
                      const AssemblyParams& params, const mv_t& state, const mv_t& state_old,
                      femv_t& P);

}  // namespace talus::fluid

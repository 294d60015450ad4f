#pragma once
// Element loop of the stabilised P1-P1 VANS equations: residual and (approximate
// Newton or Picard) Jacobian into an FECrsMatrix and FEMultiVector.
// The kernels and the data they read are in kernels/fluid/element.hpp.
#include <vector>

#include "kernels/fluid/element.hpp"

namespace talus::fluid {

// Elements are stored sorted by colour, colour c in [start[c], start[c + 1]): no two
// elements of a colour share a node, so every entry gets at most one (atomic, hence
// uncontended) add per colour, in colour order: the sums have the same bits for any
// thread count.
using ElementColours = std::vector<int>;

// Greedy colouring of triangles (3 node ids each) by shared nodes; returns the colour
// of each and the number of colours.
int colour_elements(const std::vector<long long>& tri_nodes, std::vector<int>& colour);

// Assembles into `A` (if params.matrix) and into column 0 (with boundary conditions)
// and column 1 (raw residual: reactions at Dirichlet nodes) of `R`. `state` and
// `state_old` are the current iterate and the previous time level on the overlap map.
void assemble(const AssemblyData& data, const ElementColours& colours, const AssemblyParams& params,
              const mv_t& state, const mv_t& state_old, matrix_t* A, femv_t& R);

// Lumped-mass L2 projection of the strong momentum residual onto the P1 nodes,
// Pi_a = (N_a, r_M) / (N_a, 1), into dofs 3 a and 3 a + 1 of the owned vector `P`
// (one column; dof 3 a + 2 is set to 0). Every element counts, Dirichlet nodes too.
void project_residual(const AssemblyData& data, const ElementColours& colours,
                      const AssemblyParams& params, const mv_t& state, const mv_t& state_old,
                      femv_t& P);

}  // namespace talus::fluid

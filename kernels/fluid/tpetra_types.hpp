#pragma once
// Tpetra types of the fluid, taken from the Map defaults (OpenMP, Serial or CUDA node).
#include <Tpetra_Assembly_Helpers.hpp>
#include <Tpetra_FECrsGraph.hpp>
#include <Tpetra_FECrsMatrix.hpp>
#include <Tpetra_FEMultiVector.hpp>
#include <Tpetra_Import.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_MultiVector.hpp>

namespace talus::fluid {

using map_t = Tpetra::Map<>;
using lo_t = map_t::local_ordinal_type;
using go_t = map_t::global_ordinal_type;
using fnode_t = map_t::node_type;
using fdevice_t = map_t::device_type;
using fexec_t = fdevice_t::execution_space;
using scalar_t = double;
using graph_t = Tpetra::FECrsGraph<lo_t, go_t, fnode_t>;
using matrix_t = Tpetra::FECrsMatrix<scalar_t, lo_t, go_t, fnode_t>;
using crs_t = Tpetra::CrsMatrix<scalar_t, lo_t, go_t, fnode_t>;
using mv_t = Tpetra::MultiVector<scalar_t, lo_t, go_t, fnode_t>;
using femv_t = Tpetra::FEMultiVector<scalar_t, lo_t, go_t, fnode_t>;
using import_t = Tpetra::Import<lo_t, go_t, fnode_t>;
using op_t = Tpetra::Operator<scalar_t, lo_t, go_t, fnode_t>;

// Unknowns are interleaved per node: dof = 3 * node + {0: v_x, 1: v_y, 2: p}.
constexpr int kDofs = 3;

}  // namespace talus::fluid

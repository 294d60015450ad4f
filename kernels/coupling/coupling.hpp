#pragma once
// Fluid-grain coupling kernels (the paper's appendix eqs A1-A5, docs/coupling.md), one file per
// term:
//   mesh.hpp      the P1 mesh, its geometry and bin grid
//   locate.hpp    disk centres in the mesh
//   porosity.hpp  nodal porosity
//   drag.hpp      drag law (Dallavalle x phi^-1.8)
//   forces.hpp    per-disk drag and pressure gradient, reaction on the nodes
// Every nodal sum is a gather over compressed rows whose entries are in ascending index
// order (node -> elements, element -> disks), so results do not depend on the thread
// count: no float atomics anywhere.
#include "kernels/coupling/drag.hpp"
#include "kernels/coupling/forces.hpp"
#include "kernels/coupling/locate.hpp"
#include "kernels/coupling/coupling_mesh.hpp"
#include "kernels/coupling/porosity.hpp"

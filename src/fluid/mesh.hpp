#pragma once
// The fluid mesh: P1 triangles from gmsh, replicated on every rank (fluid meshes are
// small next to the grains), renumbered so that each rank owns a contiguous block of
// node ids; elements belong to the owner of their lowest node id.
#include <mpi.h>

#include <string>
#include <vector>

#include "fluid/fluid_config.hpp"

namespace talus::fluid {

struct Mesh {
  std::vector<double> x;                            // 2 per node
  std::vector<long long> tri;                       // 3 per triangle (node ids)
  std::vector<std::string> group_names;             // boundary physical groups (dim 1)
  std::vector<std::vector<long long>> group_edges;  // 2 node ids per edge, per group
  std::vector<long long> owned_begin;  // node-id block of each rank: [begin[r], begin[r+1])

  long long num_nodes() const { return static_cast<long long>(x.size() / 2); }
  long long num_triangles() const { return static_cast<long long>(tri.size() / 3); }
  int group(const std::string& name) const;         // -1 if absent
  std::vector<long long> group_nodes(int g) const;  // sorted, unique
  int owner_of_node(long long n) const;
  int owner_of_triangle(long long t) const;
};

// Rank 0 meshes (gmsh errors become std::runtime_error), then the mesh is broadcast and
// partitioned among the ranks of comm.
Mesh build_mesh(const MeshSpec& spec, MPI_Comm comm);

// Serial part, exposed for tests: gmsh only, no renumbering.
Mesh generate_mesh_gmsh(const MeshSpec& spec);
// A .msh file as a deck names it (checked when the deck is loaded): unreadable holds gmsh's
// reason, unsound what makes its mesh unusable (a flat triangle, a boundary edge off the
// triangles), groups the names of its boundary groups; both strings empty when it is usable.
struct MeshFileCheck {
  std::string unreadable, unsound;
  std::vector<std::string> groups;
};
MeshFileCheck check_mesh_file(const std::string& file);
// Renumber nodes along the longer axis of the bounding box and split them into
// nranks contiguous blocks.
void partition_mesh(Mesh& m, int nranks);

}  // namespace talus::fluid

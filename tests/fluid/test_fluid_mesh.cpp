// gmsh meshes, physical groups and the node/element partition.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "fluid/mesh.hpp"

using namespace talus::fluid;

TEST(FluidMesh, StructuredRectangleHasFourSides) {
  MeshSpec s;
  s.structured = true;
  s.cells[0] = 8;
  s.cells[1] = 4;
  Mesh m = generate_mesh_gmsh(s);
  EXPECT_EQ(m.num_nodes(), 45);
  EXPECT_EQ(m.num_triangles(), 64);
  for (auto [name, edges] :
       {std::pair<const char*, size_t>{"bottom", 8}, {"right", 4}, {"top", 8}, {"left", 4}}) {
    const int g = m.group(name);
    ASSERT_GE(g, 0) << name;
    EXPECT_EQ(m.group_edges[g].size(), 2 * edges) << name;
  }
  // Counter-clockwise triangles, total area 1.
  double area = 0;
  for (long long t = 0; t < m.num_triangles(); ++t) {
    const long long* n = &m.tri[3 * t];
    const double a = (m.x[2 * n[1]] - m.x[2 * n[0]]) * (m.x[2 * n[2] + 1] - m.x[2 * n[0] + 1]) -
                     (m.x[2 * n[2]] - m.x[2 * n[0]]) * (m.x[2 * n[1] + 1] - m.x[2 * n[0] + 1]);
    EXPECT_GT(a, 0);
    area += 0.5 * a;
  }
  EXPECT_NEAR(area, 1.0, 1e-12);
}

TEST(FluidMesh, PartitionGivesContiguousBlocksAndOwnedElementNodes) {
  MeshSpec s;
  s.h = 0.1;
  s.refine_h = 0.03;
  s.refine_box[0] = 0.4;
  s.refine_box[2] = 0.6;
  s.refine_box[3] = 0.5;
  Mesh m = generate_mesh_gmsh(s);
  const long long n = m.num_nodes();
  partition_mesh(m, 3);
  ASSERT_EQ(m.owned_begin.size(), 4u);
  EXPECT_EQ(m.owned_begin[0], 0);
  EXPECT_EQ(m.owned_begin[3], n);
  for (long long t = 0; t < m.num_triangles(); ++t) {
    const int r = m.owner_of_triangle(t);
    bool owns_one = false;
    for (int a = 0; a < 3; ++a) owns_one |= m.owner_of_node(m.tri[3 * t + a]) == r;
    EXPECT_TRUE(owns_one);
  }
  // Nodes are sorted along x (the longer axis ties; then y).
  for (long long i = 1; i < n; ++i) EXPECT_LE(m.x[2 * (i - 1)], m.x[2 * i]);
}

TEST(FluidMesh, RefinementBoxAddsNodes) {
  MeshSpec s;
  s.h = 0.1;
  const long long coarse = generate_mesh_gmsh(s).num_nodes();
  s.refine_h = 0.02;
  s.refine_box[0] = 0.2;
  s.refine_box[2] = 0.4;
  s.refine_box[3] = 0.3;
  EXPECT_GT(generate_mesh_gmsh(s).num_nodes(), coarse + 100);
}

TEST(FluidMesh, ChannelWithCylinder) {
  MeshSpec s;
  s.type = "channel_cylinder";
  s.size[0] = 2.2;
  s.size[1] = 0.41;
  s.h = 0.03;
  s.cylinder_h = 0.005;
  Mesh m = generate_mesh_gmsh(s);
  for (const char* g : {"inlet", "outlet", "walls", "cylinder"}) EXPECT_GE(m.group(g), 0) << g;
  auto cyl = m.group_nodes(m.group("cylinder"));
  EXPECT_GT(cyl.size(), 50u);
  for (long long n : cyl)
    EXPECT_NEAR(std::hypot(m.x[2 * n] - 0.2, m.x[2 * n + 1] - 0.2), 0.05, 1e-9);
}

TEST(FluidMesh, MissingFileIsAnError) {
  MeshSpec s;
  s.type = "file";
  s.file = "/nonexistent/mesh.msh";
  EXPECT_THROW(build_mesh(s, MPI_COMM_WORLD), std::runtime_error);
}

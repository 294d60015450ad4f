// gmsh meshes, physical groups and the node/element partition.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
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

namespace {

// Edge lengths of the triangles whose centroid passes `where`, measured from the mesh nodes.
struct Edges {
  double mean = 0, longest = 0;
  long long triangles = 0;
};

template <class Where>
Edges edges_where(const Mesh& m, Where where) {
  Edges e;
  double sum = 0;
  for (long long t = 0; t < m.num_triangles(); ++t) {
    const long long* n = &m.tri[3 * t];
    const double cx = (m.x[2 * n[0]] + m.x[2 * n[1]] + m.x[2 * n[2]]) / 3;
    const double cy = (m.x[2 * n[0] + 1] + m.x[2 * n[1] + 1] + m.x[2 * n[2] + 1]) / 3;
    if (!where(cx, cy)) continue;
    ++e.triangles;
    for (int a = 0; a < 3; ++a) {
      const long long p = n[a], q = n[(a + 1) % 3];
      const double l = std::hypot(m.x[2 * p] - m.x[2 * q], m.x[2 * p + 1] - m.x[2 * q + 1]);
      sum += l;
      e.longest = std::max(e.longest, l);
    }
  }
  if (e.triangles) e.mean = sum / (3.0 * e.triangles);
  return e;
}

// The paper-scale a = 1 tank of inputs/immersed/column_a1.yaml: 0.032 m (4.7 grain lengths)
// up to 2 L0 along the floor and 1.2 H0 high, 0.1 m from one L0 beyond that box.
MeshSpec graded_tank() {
  MeshSpec s;
  s.size[0] = 1.74;
  s.size[1] = 0.435;
  s.h = 0.032;
  s.h_far = 0.1;
  const double box[4] = {0, 0, 0.87, 0.348};
  std::copy(box, box + 4, s.fine_box);
  s.grow_length = 0.29;
  return s;
}

bool in_fine_box(double x, double y) { return x < 0.87 && y < 0.348; }
bool beyond_growth(double x, double) { return x > 0.87 + 0.29; }

}  // namespace

// Sizes measured on the nodes: in the box as fine as h (mean edge <= 1.1 h, longest <= 1.5 h:
// gmsh's edges scatter about 30 % around the size it is given), far away coarse (mean edge
// >= 0.8 h_far), and fewer nodes than the uniform fine mesh of the same tank.
TEST(FluidMesh, GradedTankIsFineInItsBoxAndCoarseFarAway) {
  const MeshSpec s = graded_tank();
  MeshSpec uniform = s;
  uniform.h_far = 0;
  const Mesh g = generate_mesh_gmsh(s), u = generate_mesh_gmsh(uniform);
  const Edges fine = edges_where(g, in_fine_box), far = edges_where(g, beyond_growth);
  ASSERT_GT(fine.triangles, 100);
  ASSERT_GT(far.triangles, 10);
  EXPECT_LE(fine.mean, 1.1 * s.h);
  EXPECT_LE(fine.longest, 1.5 * s.h);
  EXPECT_GE(far.mean, 0.8 * s.h_far);
  EXPECT_LT(g.num_nodes(), 0.7 * u.num_nodes());
  std::printf("graded tank: %lld nodes, %lld triangles (uniform h: %lld nodes); mean edge %.4f m in the box, %.4f m far away\n",
              g.num_nodes(), g.num_triangles(), u.num_nodes(), fine.mean, far.mean);
}

// A refinement box inside a graded tank is kept (Min of the two fields), and the grading
// outside it too: the refinement fades into h_far, not into h.
TEST(FluidMesh, RefinementBoxInsideAGradedTank) {
  MeshSpec s = graded_tank();
  s.refine_h = 0.01;
  const double box[4] = {0.2, 0, 0.4, 0.1};
  std::copy(box, box + 4, s.refine_box);
  const Mesh m = generate_mesh_gmsh(s);
  // Away from the box's edges by two sizes: elements straddling an edge belong to the fade.
  auto in_refinement = [](double x, double y) { return x > 0.22 && x < 0.38 && y < 0.08; };
  EXPECT_LE(edges_where(m, in_refinement).longest, 1.5 * s.refine_h);
  EXPECT_GE(edges_where(m, beyond_growth).mean, 0.8 * s.h_far);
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

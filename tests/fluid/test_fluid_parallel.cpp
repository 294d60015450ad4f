// The same problem on all ranks of MPI_COMM_WORLD and on each rank alone gives the same
// answer to solver tolerance (node ids do not depend on the number of ranks).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "scenes/fluid_case.hpp"
#include "scenes/fluid_cases.hpp"
#include "fluid/linear_solver.hpp"

#include <Teuchos_DefaultMpiComm.hpp>
#include <stdexcept>

using namespace talus::fluid;

namespace {

double max_difference(const std::vector<double>& a, const std::vector<double>& b, int comp) {
  double d = 0;
  for (size_t i = comp; i < a.size(); i += 3) d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}

void compare(const FluidConfig& c, double tol) {
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  FluidSolver world(c, MPI_COMM_WORLD);
  auto st = world.solve_steady();
  EXPECT_TRUE(st.converged);
  FluidSolver alone(c, MPI_COMM_SELF);
  auto st1 = alone.solve_steady();
  EXPECT_TRUE(st1.converged);
  const auto a = world.gather_solution(), b = alone.gather_solution();
  ASSERT_EQ(a.size(), b.size());
  const double du = std::max(max_difference(a, b, 0), max_difference(a, b, 1));
  const double dp = max_difference(a, b, 2);
  if (rank == 0)
    std::printf(
        "[ fluid    ] %s on %d ranks vs 1: max |du| %.2e, max |dp| %.2e (%d vs %d its, "
        "%d vs %d linear)\n",
        c.case_name.c_str(), size, du, dp, st.iterations, st1.iterations, st.linear_iterations,
        st1.linear_iterations);
  EXPECT_LT(du, tol);
  EXPECT_LT(dp, tol);
}

}  // namespace

TEST(FluidParallel, CavityDirectSolverSameOnAllRankCounts) {
  compare(cases::cavity(24, 100, "klu2"), 1e-8);
}

TEST(FluidParallel, CavityKrylovSameOnAllRankCounts) {
  FluidConfig c = cases::cavity(24, 100, "belos");
  c.preconditioner = "SCHWARZ";
  c.belos.set("Convergence Tolerance", 1e-11);
  compare(c, 1e-7);
}

TEST(FluidParallel, ChannelWithPressureBoundarySameOnAllRankCounts) {
  compare(cases::poiseuille_p1(6, "belos"), 1e-8);
}

// Orthogonal subscales: the projection sums element patches across the rank boundary.
TEST(FluidParallel, OrthogonalSubscalesSameOnAllRankCounts) {
  FluidConfig channel = cases::poiseuille_p1(6, "belos");
  channel.projection = SubscaleProjection::Orthogonal;
  channel.nl_max_iterations = 60;
  compare(channel, 1e-8);
  FluidConfig cavity = cases::cavity(24, 100, "klu2");
  cavity.projection = SubscaleProjection::Orthogonal;
  compare(cavity, 1e-8);
}

// The assembled Jacobian does not depend on the number of ranks.
TEST(FluidParallel, JacobianSameOnAllRankCounts) {
  FluidConfig c = cases::cavity(8, 100, "belos");
  FluidSolver world(c, MPI_COMM_WORLD), alone(c, MPI_COMM_SELF);
  auto init = [](double x, double y, double* v) {
    v[0] = std::sin(3 * x) * y;
    v[1] = std::cos(2 * y) * x;
    v[2] = x * y;
  };
  world.set_state(init);
  alone.set_state(init);
  std::vector<double> x(3 * world.mesh().num_nodes());
  for (size_t i = 0; i < x.size(); ++i) x[i] = std::sin(0.37 * i);
  auto a = world.apply_jacobian(x, true), b = alone.apply_jacobian(x, true);
  double d = 0, m = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    d = std::max(d, std::abs(a[i] - b[i]));
    m = std::max(m, std::abs(b[i]));
  }
  EXPECT_LT(d, 1e-12 * m);
}

// A singular matrix on several ranks: rank 0 alone factors it (the matrix gathered there),
// and every rank must throw, not only rank 0 (the others would wait in their next
// collective call for a rank that has left).
TEST(FluidParallel, SingularMatrixThrowsOnEveryRank) {
  auto comm = Teuchos::rcp(new Teuchos::MpiComm<int>(MPI_COMM_WORLD));
  const size_t n = 8;
  auto map = Teuchos::rcp(new map_t(n, 0, comm));
  auto A = Teuchos::rcp(new crs_t(map, 2));
  for (size_t i = 0; i < map->getNodeNumElements(); ++i) {
    const go_t row = map->getGlobalElement(i);
    // Rows 6 and 7 equal: singular.
    const go_t col = row == 7 ? 6 : row;
    A->insertGlobalValues(row, Teuchos::tuple<go_t>(col), Teuchos::tuple<scalar_t>(1.0 + (row == 7 ? 0 : row)));
  }
  A->fillComplete();
  FluidConfig cfg;
  cfg.solver = "klu2";
  LinearSolver solver(cfg, A);
  EXPECT_THROW(solver.update(), std::runtime_error) << "rank " << comm->getRank();
}

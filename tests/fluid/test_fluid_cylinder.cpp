// Schafer & Turek (1996) 2D-1 (its own binary: the slowest validation case).
#include <gtest/gtest.h>

#include <cstdio>

#include "scenes/fluid_case.hpp"
#include "scenes/fluid_cases.hpp"

using namespace talus::fluid;

// Schafer & Turek (1996) 2D-1, Re = 20: C_D in [5.57, 5.59], C_L in [0.0104, 0.0110].
TEST(FluidValidation, SchaferTurek2D1DragAndLift) {
  FluidConfig c = cases::cylinder();
  FluidSolver s(c, MPI_COMM_WORLD);
  auto st = s.solve_steady();
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0)
    std::printf(
        "[ fluid    ] cylinder: %d nonlinear its, |R| %.2e -> %.2e, assembly %.3f s, solve %.3f "
        "s\n",
        st.iterations, st.residual0, st.residual, st.assembly_seconds, st.solve_seconds);
  ASSERT_TRUE(st.converged);
  auto cf = cylinder_coefficients(s, 0.2, 0.1, c.mesh.cylinder_center, c.mesh.cylinder_radius);
  if (rank == 0)
    std::printf("[ fluid    ] Schafer-Turek 2D-1 (%lld nodes): C_D %.5f C_L %.5f dp %.5f\n",
                s.mesh().num_nodes(), cf.cd, cf.cl, cf.dp);
  EXPECT_GE(cf.cd, 5.57);
  EXPECT_LE(cf.cd, 5.59);
  EXPECT_GE(cf.cl, 0.0104);
  EXPECT_LE(cf.cl, 0.0110);
}

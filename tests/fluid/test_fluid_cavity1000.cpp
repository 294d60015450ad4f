// Lid-driven cavity at Re = 1000 (Ghia, Ghia & Shin 1982): both centre-line profiles
// within 5 % of the lid speed. 64 x 64 cells graded towards the walls (gmsh Bump 0.1),
// steady Newton with pseudo-transient continuation from rest.
#include <gtest/gtest.h>

#include <cstdio>

#include "scenes/fluid_case.hpp"
#include "scenes/fluid_cases.hpp"

using namespace talus::fluid;

TEST(FluidValidation, CavityRe1000MatchesGhia) {
  FluidSolver s(cases::cavity(64, 1000), MPI_COMM_WORLD);
  auto st = s.solve_steady();
  ASSERT_TRUE(st.converged);
  auto e = ghia_errors(s, 1000);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0)
    std::printf("[ fluid    ] cavity Re 1000 (%d its): max error u %.4f v %.4f\n", st.iterations,
                e.u, e.v);
  EXPECT_LT(e.u, 0.05);
  EXPECT_LT(e.v, 0.05);
}

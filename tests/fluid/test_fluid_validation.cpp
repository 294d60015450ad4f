// Validation of the fluid solver against analytic solutions and published benchmarks
// (references: docs/fluid.md and docs/validation.md; tolerances: issue 5).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <mpi.h>

#include "scenes/fluid_case.hpp"
#include "scenes/fluid_cases.hpp"

using namespace talus::fluid;

namespace {

int world_rank() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

void report(const char* what, const NonlinearStats& st) {
  if (world_rank() == 0)
    std::printf(
        "[ fluid    ] %s: %d nonlinear its, %d linear its, |R| %.2e -> %.2e, assembly %.3f s, "
        "solve %.3f s\n",
        what, st.iterations, st.linear_iterations, st.residual0, st.residual, st.assembly_seconds,
        st.solve_seconds);
}

double poiseuille_error(FluidSolver& s) {
  const auto sol = s.gather_solution();
  double err = 0;
  for (long long n = 0; n < s.mesh().num_nodes(); ++n) {
    const double y = s.mesh().x[2 * n + 1];
    err = std::max({err, std::abs(sol[3 * n] - y * (1 - y)), std::abs(sol[3 * n + 1])});
  }
  return err / 0.25;
}

}  // namespace

// Pressure-driven plane Poiseuille flow, G = 2, mu = 1: u = y (1 - y), u_max = 0.25.
// Default stabilisation (projection none) is not exact: P1 residual-based terms (PSPG,
// SUPG) miss the viscous term of the strong residual, an O(h^2) consistency error.
// Measured: 8.8e-5 and 1.7e-5 of u_max for ny = 8 and 16. Direct and Krylov solvers agree
// to solver tolerance.
TEST(FluidValidation, PoiseuilleNodalErrorIsSmallAndSecondOrder) {
  double err[2], sol_klu = 0;
  for (int k = 0; k < 2; ++k) {
    FluidSolver s(cases::poiseuille_p1(8 << k, "klu2"), MPI_COMM_WORLD);
    auto st = s.solve_steady();
    report("Poiseuille klu2", st);
    EXPECT_TRUE(st.converged);
    err[k] = poiseuille_error(s);
    if (k == 0) sol_klu = s.gather_solution()[3 * (s.mesh().num_nodes() / 2)];
    if (world_rank() == 0)
      std::printf("[ fluid    ] Poiseuille ny = %d: max nodal error / u_max = %.3e\n", 8 << k,
                  err[k]);
  }
  EXPECT_LT(err[0], 1e-3);
  EXPECT_GT(std::log2(err[0] / err[1]), 2.0);
  FluidSolver s(cases::poiseuille_p1(8, "belos"), MPI_COMM_WORLD);
  auto st = s.solve_steady();
  report("Poiseuille belos", st);
  EXPECT_TRUE(st.converged);
  EXPECT_NEAR(s.gather_solution()[3 * (s.mesh().num_nodes() / 2)], sol_klu, 1e-8);
  EXPECT_NEAR(poiseuille_error(s), err[0], 1e-7);
}

// With orthogonal subscales r_M = grad p is constant, equals its projection, and the
// stabilisation vanishes: the discrete solution is the nodal interpolant of the parabola.
// The lagged projection converges linearly (|R| halves per iteration): 32 iterations to
// tol 1e-10, measured error 6.5e-12 and 3.1e-12 of u_max at ny = 8 and 16 (5.8e-14 and
// 2.5e-14 at tol 1e-12: the error follows the solver tolerance).
TEST(FluidValidation, PoiseuilleWithOrthogonalSubscalesIsExact) {
  for (int k = 0; k < 2; ++k) {
    FluidSolver s(cases::poiseuille(8 << k, "klu2"), MPI_COMM_WORLD);
    auto st = s.solve_steady();
    report("Poiseuille OSS klu2", st);
    EXPECT_TRUE(st.converged);
    const double err = poiseuille_error(s);
    if (world_rank() == 0)
      std::printf("[ fluid    ] Poiseuille OSS ny = %d: max nodal error / u_max = %.3e\n", 8 << k,
                  err);
    EXPECT_LT(err, 1e-10);
  }
}

// Closed box, gravity, porosity 0.6 + 0.3 sin(2 pi x) cos(2 pi y), phase pressure form:
// the fluid stays at rest and the pressure is hydrostatic to solver tolerance, with and
// without orthogonal subscales (r_M vanishes at rest; OSS: 26 lagged iterations in the
// first step, none after).
TEST(FluidValidation, RestWithNonUniformPorosityStaysHydrostatic) {
  for (auto projection : {SubscaleProjection::None, SubscaleProjection::Orthogonal}) {
    FluidConfig c = cases::rest(12);
    c.projection = projection;
    FluidSolver s(c, MPI_COMM_WORLD);
    s.set_porosity([](double x, double y) {
      return 0.6 + 0.3 * std::sin(2 * M_PI * x) * std::cos(2 * M_PI * y);
    });
    for (int k = 0; k < 3; ++k) report("rest step", s.step(c.dt));
    auto e = rest_errors(s);
    if (world_rank() == 0)
      std::printf("[ fluid    ] rest%s: max |v| %.3e m/s, max |p - p_hydro| %.3e Pa\n",
                  c.projection == SubscaleProjection::Orthogonal ? " OSS" : "", e.max_velocity,
                  e.max_pressure_error);
    EXPECT_LT(e.max_velocity, 1e-10);
    EXPECT_LT(e.max_pressure_error, 1e-6 * 1000 * 9.81);
  }
}

// Ghia, Ghia & Shin (1982), Re = 100: both centre-line profiles within 2 % of the lid speed.
TEST(FluidValidation, CavityRe100MatchesGhia) {
  FluidSolver s(cases::cavity(64, 100), MPI_COMM_WORLD);
  auto st = s.solve_steady();
  report("cavity Re 100", st);
  ASSERT_TRUE(st.converged);
  auto e = ghia_errors(s, 100);
  if (world_rank() == 0)
    std::printf("[ fluid    ] cavity Re 100: max error u %.4f v %.4f\n", e.u, e.v);
  EXPECT_LT(e.u, 0.02);
  EXPECT_LT(e.v, 0.02);
}

// The same with orthogonal subscales: u 0.0052, v 0.0093 (39 iterations, the lagged
// projection converges linearly, rate ~0.56).
TEST(FluidValidation, CavityRe100WithOrthogonalSubscalesMatchesGhia) {
  FluidConfig c = cases::cavity(64, 100);
  c.projection = SubscaleProjection::Orthogonal;
  FluidSolver s(c, MPI_COMM_WORLD);
  auto st = s.solve_steady();
  report("cavity Re 100 OSS", st);
  ASSERT_TRUE(st.converged);
  auto e = ghia_errors(s, 100);
  if (world_rank() == 0)
    std::printf("[ fluid    ] cavity Re 100 OSS: max error u %.4f v %.4f\n", e.u, e.v);
  EXPECT_LT(e.u, 0.02);
  EXPECT_LT(e.v, 0.02);
}

// Kovasznay flow, Re = 40, on 4 structured meshes (h halves): L2 velocity rate ~2,
// pressure rate >= 1.
TEST(FluidValidation, KovasznayConvergesAtExpectedRates) {
  const int ns[4] = {4, 8, 16, 32};
  KovasznayErrors e[4];
  for (int k = 0; k < 4; ++k) {
    FluidSolver s(cases::kovasznay(ns[k]), MPI_COMM_WORLD);
    auto st = s.solve_steady();
    report("kovasznay", st);
    ASSERT_TRUE(st.converged);
    e[k] = kovasznay_errors(s, 40.0);
    if (world_rank() == 0)
      std::printf("[ fluid    ] Kovasznay h = 1/%d: |u|_L2 %.3e |u|_H1 %.3e |p|_L2 %.3e\n",
                  2 * ns[k], e[k].u_l2, e[k].u_h1, e[k].p_l2);
  }
  for (int k = 1; k < 4; ++k) {
    const double ru = std::log2(e[k - 1].u_l2 / e[k].u_l2),
                 rh = std::log2(e[k - 1].u_h1 / e[k].u_h1);
    const double rp = std::log2(e[k - 1].p_l2 / e[k].p_l2);
    if (world_rank() == 0)
      std::printf("[ fluid    ] Kovasznay rates: u_L2 %.2f u_H1 %.2f p_L2 %.2f\n", ru, rh, rp);
    if (k == 3) {
      EXPECT_GT(ru, 1.85);  // measured 1.78, 1.85, 1.93
      EXPECT_GT(rh, 0.9);
      EXPECT_GT(rp, 1.0);
    }
  }
}

// Semi-implicit drag: a channel with slip walls and traction-free ends, fluid at rest,
// uniform K and grain velocity U: one backward-Euler step gives the uniform
// v = K U / (rho / dt + K / phi) exactly (the flow is P1 and r_M vanishes). With the
// backflow term left on at the inlet the step is 6.5e-5 v off (its traction rho v^2).
TEST(FluidValidation, SemiImplicitDragStepIsExact) {
  FluidConfig c = cases::poiseuille_p1(4);
  c.steady = false;
  c.dt = 0.1;
  c.density = 1000.0;
  c.viscosity = 1e-3;
  c.bcs = {cases::bc("bottom", BcType::Slip), cases::bc("top", BcType::Slip),
           cases::bc("left", BcType::Outflow), cases::bc("right", BcType::Outflow)};
  c.bcs[2].backflow = 0.0;  // the stream enters on the left: an inflow, not a backflow
  FluidSolver s(c, MPI_COMM_WORLD);
  s.set_porosity([](double, double) { return 0.5; });
  const long long n = s.num_owned_nodes();
  const double K = 2000.0, U = 0.3, phi = 0.5;
  std::vector<double> k(n, K), ug(2 * n, 0.0);
  for (long long i = 0; i < n; ++i) ug[2 * i] = U;
  s.set_drag(k, ug);
  auto st = s.step(c.dt);
  EXPECT_TRUE(st.converged);
  const double v = K * U / (c.density / c.dt + K / phi);
  const auto sol = s.gather_solution();
  double err = 0;
  for (size_t i = 0; i < sol.size(); i += 3)
    err = std::max({err, std::abs(sol[i] - v), std::abs(sol[i + 1])});
  EXPECT_LT(err, 1e-10 * v);
}

namespace {
// The impulsively started Re = 100 cavity (16 x 16), Newton to 1e-10: the nonlinear steps.
FluidConfig cavity_from_rest() {
  FluidConfig c = cases::cavity(16, 100.0);
  c.steady = false;
  c.nl_rtol = 1e-10;
  return c;
}

// Two solutions agree to 1e-7 of the lid speed (the Newton tolerance), and the lid moves.
void expect_same_flow(const std::vector<double>& a, const std::vector<double>& b) {
  double du = 0, umax = 0;
  for (size_t i = 0; i < a.size(); i += 3) {
    du = std::max({du, std::abs(a[i] - b[i]), std::abs(a[i + 1] - b[i + 1])});
    umax = std::max(umax, std::hypot(a[i], a[i + 1]));
  }
  EXPECT_GT(umax, 0.5);  // the lid moves at 1
  EXPECT_LT(du, 1e-7 * umax);
}
}  // namespace

// A time step's first factorisation serving its later Newton iterations
// (fluid/nonlinear/reuse_factorisation): one set-up per step instead of one per iteration,
// every step converged, and the flow the same to the Newton tolerance, with KLU2 and with
// Belos (both then iterate with the step's first Jacobian). Unsteady Re = 100 cavity from
// rest, 5 steps of 0.05 (the lid's impulsive start: the nonlinear steps).
TEST(FluidValidation, ReusedFactorisationGivesTheSameFlow) {
  for (const char* solver : {"klu2", "belos"}) {
    SCOPED_TRACE(solver);
    std::vector<double> u[2];
    for (int reuse = 0; reuse < 2; ++reuse) {
      FluidConfig c = cavity_from_rest();
      c.solver = solver;
      c.reuse_factorisation = reuse == 1;
      FluidSolver s(c, MPI_COMM_WORLD);
      for (int k = 0; k < 5; ++k) {
        auto st = s.step(0.05);
        ASSERT_TRUE(st.converged) << "reuse " << reuse << " step " << k;
        EXPECT_GE(st.iterations, 2);
        if (reuse) EXPECT_EQ(st.setups, 1);
        else EXPECT_EQ(st.setups, st.iterations);
      }
      u[reuse] = s.gather_solution();
    }
    expect_same_flow(u[0], u[1]);
  }
}

// Belos preconditioned by a KLU2 factorisation kept for 3 set-ups (fluid/preconditioner
// KLU2, fluid/direct/lag): the same flow as the exact direct solve to the Newton
// tolerance, every step converged, fresh factorisations at steps 1, 4, 7 and 10 only, and
// GMRES doing real work on the steps that use an older factorisation. The impulsively
// started Re = 100 cavity, 10 steps of 0.05.
TEST(FluidValidation, LaggedDirectPreconditionerGivesTheSameFlow) {
  std::vector<double> u[2];
  for (int lagged = 0; lagged < 2; ++lagged) {
    FluidConfig c = cavity_from_rest();
    if (lagged) {
      c.solver = "belos";
      c.preconditioner = "KLU2";
      c.direct_lag = 3;
    }
    FluidSolver s(c, MPI_COMM_WORLD);
    int newton = 0, linear = 0;
    for (int k = 0; k < 10; ++k) {
      auto st = s.step(0.05);
      ASSERT_TRUE(st.converged) << "lagged " << lagged << " step " << k;
      newton += st.iterations;
      linear += st.linear_iterations;
    }
    if (lagged) {
      EXPECT_GT(linear, 2 * newton);  // one GMRES iteration each would mean an exact preconditioner
      int rank = 0;
      MPI_Comm_rank(MPI_COMM_WORLD, &rank);
      const auto* d = s.direct_stats();
      ASSERT_EQ(d != nullptr, rank == 0);  // rank 0 factors
      if (d) {
        EXPECT_EQ(d->fresh, 4);
        EXPECT_EQ(d->kept, 6);
      }
    }
    u[lagged] = s.gather_solution();
  }
  expect_same_flow(u[0], u[1]);
}

// fluid/nonlinear/tol is a relative residual reduction; the decks choose it from the error
// it leaves in the flow, so that error must follow it: the impulsively started Re = 100
// cavity, 5 steps of 0.05 with the step's Jacobian reused (the decks' chord iteration),
// against the same run converged to 1e-10. Measured: 1e-5 and 1e-3 leave 1.8e-7 and 8.7e-6
// of the lid speed with 17 and 11 solves (1e-10: 36). Asserted: under 0.1 tol, and fewer
// solves at 1e-3 than at 1e-5 than at 1e-10. Seen failing with the stop planted to end after
// one solve whatever the residual, and with it taken against the last iterate's residual
// instead of the step's first.
TEST(FluidValidation, NewtonToleranceBoundsTheFlowError) {
  const double tols[] = {1e-10, 1e-5, 1e-3};
  std::vector<double> u[3];
  int solves[3] = {0, 0, 0};
  for (int t = 0; t < 3; ++t) {
    FluidConfig c = cavity_from_rest();
    c.nl_rtol = tols[t];
    c.nl_atol = 0.0;
    FluidSolver s(c, MPI_COMM_WORLD);
    for (int k = 0; k < 5; ++k) {
      auto st = s.step(0.05);
      ASSERT_TRUE(st.converged) << "tol " << tols[t] << " step " << k;
      ASSERT_LE(st.residual, tols[t] * st.residual0);
      solves[t] += st.iterations;
    }
    u[t] = s.gather_solution();
  }
  double umax = 0;
  for (size_t i = 0; i < u[0].size(); i += 3) umax = std::max(umax, std::hypot(u[0][i], u[0][i + 1]));
  ASSERT_GT(umax, 0.5);  // the lid moves at 1
  for (int t = 1; t < 3; ++t) {
    double du = 0;
    for (size_t i = 0; i < u[0].size(); i += 3)
      du = std::max({du, std::abs(u[t][i] - u[0][i]), std::abs(u[t][i + 1] - u[0][i + 1])});
    if (world_rank() == 0)
      std::printf("[ fluid    ] tol %.0e: %d solves (1e-10: %d), flow error %.2e of the lid speed\n",
                  tols[t], solves[t], solves[0], du / umax);
    EXPECT_LT(du, 0.1 * tols[t] * umax) << "tol " << tols[t];
    EXPECT_LT(solves[t], solves[t - 1]) << "tol " << tols[t];
  }
}

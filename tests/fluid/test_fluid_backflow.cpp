// Backflow stabilisation of open boundaries (fluid/bc/*/backflow): a box of water with an
// open top (pressure 0) and a flow that enters it fast on a narrow strip and leaves slowly
// on a wide one. Through such a boundary the fluid brings in its kinetic energy,
// 1/2 rho |u|^2 |u.n| per unit length; the traction beta rho (u.n)_- v takes it out again
// for beta >= 1/2 (the instability that blew up tall immersed columns: docs/fluid.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <mpi.h>

#include "fluid/fluid_solver.hpp"
#include "scenes/fluid_cases.hpp"

using namespace talus::fluid;

namespace {

int world_rank() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

// The unit box of the rest deck, water without gravity, porosity 1, the top open.
FluidConfig open_box(double beta) {
  FluidConfig c = cases::rest(16);
  c.gravity[0] = c.gravity[1] = 0.0;
  c.viscosity = 1e-5;  // Re ~ 1e8: the viscous loss is far below the inflow's energy
  c.porosity_base = 1.0;
  c.porosity_amplitude = 0.0;
  c.dt = 0.002;
  for (auto& bc : c.bcs)
    if (bc.group == "top") {
      bc.type = BcType::Pressure;
      bc.pressure = 0.0;
      bc.backflow = beta;
    }
  return c;
}

// v = curl psi, psi = f(x) g(y): f = C x^2 (1 - x)^6 rises steeply near x = 0 and decays
// slowly, so -f' (v_y at the top, g(1) = 1) is a narrow fast inflow and a wide slow
// outflow; g = y^2 (3 - 2 y) leaves v = 0 on the walls and v_x = 0 on the top.
void inflow_state(double x, double y, double* v) {
  const double C = 200.0;
  const double f = C * x * x * std::pow(1 - x, 6);
  const double df = C * (2 * x * std::pow(1 - x, 6) - 6 * x * x * std::pow(1 - x, 5));
  const double g = y * y * (3 - 2 * y), dg = 6 * y - 6 * y * y;
  v[0] = f * dg;
  v[1] = -df * g;
  v[2] = 0.0;
}

// 1/2 rho sum |v|^2 A_n (lumped nodal areas; porosity 1).
double kinetic_energy(const FluidSolver& s) {
  const auto& m = s.mesh();
  std::vector<double> area(m.num_nodes(), 0.0);
  for (long long t = 0; t < m.num_triangles(); ++t) {
    const long long a = m.tri[3 * t], b = m.tri[3 * t + 1], c = m.tri[3 * t + 2];
    const double A = 0.5 * std::abs((m.x[2 * b] - m.x[2 * a]) * (m.x[2 * c + 1] - m.x[2 * a + 1]) -
                                    (m.x[2 * c] - m.x[2 * a]) * (m.x[2 * b + 1] - m.x[2 * a + 1]));
    for (long long n : {a, b, c}) area[n] += A / 3.0;
  }
  const auto sol = s.gather_solution();
  double e = 0.0;
  for (long long n = 0; n < m.num_nodes(); ++n)
    e += 0.5 * s.config().density * (sol[3 * n] * sol[3 * n] + sol[3 * n + 1] * sol[3 * n + 1]) *
         area[n];
  return e;
}

// The largest step-to-step gain of kinetic energy over `steps` steps, relative to the start.
double largest_gain(double beta, int steps) {
  FluidConfig c = open_box(beta);
  FluidSolver s(c, MPI_COMM_WORLD);
  s.set_porosity([](double, double) { return 1.0; });
  s.set_state(inflow_state);
  const double e0 = kinetic_energy(s);
  double e = e0, gain = -1e300;
  for (int k = 0; k < steps; ++k) {
    s.step(c.dt);
    const double en = kinetic_energy(s);
    if (!std::isfinite(en)) return HUGE_VAL;  // diverged: energy without bound
    gain = std::max(gain, (en - e) / e0);
    e = en;
  }
  if (world_rank() == 0)
    std::printf("[ backflow ] beta %.2f: E0 %.4e J/m, largest gain per step %+.3e E0, E/E0 %.4f\n",
                beta, e0, gain, e / e0);
  return gain;
}

}  // namespace

// Without the term the inflow raises the energy of an unforced flow; with beta = 1/2 (the
// bound) and 1 it never rises from one step to the next.
TEST(FluidBackflow, OpenTopLetsNoKineticEnergyIn) {
  EXPECT_GT(largest_gain(0.0, 10), 1e-4);
  EXPECT_LE(largest_gain(0.5, 10), 1e-12);
  EXPECT_LE(largest_gain(1.0, 10), 1e-12);
}

// The boundary term's share of the Newton Jacobian, (J_1 - J_0) x, against central
// differences of R_1 - R_0 (the element terms, whose Jacobian freezes tau, cancel).
TEST(FluidBackflow, JacobianMatchesFiniteDifferences) {
  FluidConfig c1 = open_box(1.0), c0 = open_box(0.0);
  FluidSolver s1(c1, MPI_COMM_WORLD), s0(c0, MPI_COMM_WORLD);
  const long long nn = s1.mesh().num_nodes();
  std::vector<double> dir(3 * nn);
  for (size_t i = 0; i < dir.size(); ++i) dir[i] = std::sin(0.37 * i + 0.1);
  auto at = [&](FluidSolver& s, double eps) {
    s.set_porosity([](double, double) { return 1.0; });
    s.set_state([&](double x, double y, double* v) { inflow_state(x, y, v); });
    // Shift by eps * dir, node by node (set_state takes a function of x).
    const auto& m = s.mesh();
    auto base = s.gather_solution();
    for (long long n = 0; n < nn; ++n)
      for (int k = 0; k < 3; ++k) base[3 * n + k] += eps * dir[3 * n + k];
    s.set_state([&](double x, double y, double* v) {
      for (long long n = 0; n < nn; ++n)
        if (m.x[2 * n] == x && m.x[2 * n + 1] == y)
          for (int k = 0; k < 3; ++k) v[k] = base[3 * n + k];
    });
    return s.residual(false);
  };
  const double eps = 1e-6;
  auto r1p = at(s1, eps), r0p = at(s0, eps), r1m = at(s1, -eps), r0m = at(s0, -eps);
  at(s1, 0.0);
  at(s0, 0.0);
  auto j1 = s1.apply_jacobian(dir, false), j0 = s0.apply_jacobian(dir, false);
  double err = 0.0, scale = 0.0;
  for (size_t i = 0; i < j1.size(); ++i) {
    const double fd = ((r1p[i] - r0p[i]) - (r1m[i] - r0m[i])) / (2 * eps);
    err = std::max(err, std::abs((j1[i] - j0[i]) - fd));
    scale = std::max(scale, std::abs(fd));
  }
  if (world_rank() == 0)
    std::printf("[ backflow ] Jacobian: |(J1 - J0) x| max %.3e, error against FD %.3e\n", scale,
                err);
  EXPECT_GT(scale, 1.0);  // the term is there
  EXPECT_LT(err, 1e-6 * scale);
}

// Settling in a still fluid: the terminal velocity of the coupled explicit step against
// the same drag law solved by bisection; the exchange with a FluidSolver on 1 or 2 ranks.
#include <gtest/gtest.h>

#include <cmath>

#include "fluid/fluid_solver.hpp"
#include "helpers.hpp"

using namespace talus;
using namespace talus::test;

namespace {

constexpr double kRhoF = 1000, kRhoS = 2500, kG = 9.81, kR = 0.5e-3;

// Terminal speed U of disks with porosities phi_i falling at the same speed:
// sum_i phi_i^-1.8 (1/2) rho C(Re_i) d U^2 = n (rho_s - rho_f) pi r^2 g, written
// independently of the kernel (C from Re, not the smooth rewrite). Bisection to 1e-15.
double terminal_speed(const std::vector<double>& phi, double eta) {
  const double d = 2 * kR, weight = phi.size() * (kRhoS - kRhoF) * M_PI * kR * kR * kG;
  auto excess = [&](double u) {
    double f = 0;
    for (double p : phi) {
      const double re = d * kRhoF * p * u / eta, c = std::pow(0.63 + 4.8 / std::sqrt(re), 2);
      f += std::pow(p, -1.8) * 0.5 * kRhoF * c * d * u * u;
    }
    return f - weight;
  };
  double lo = 1e-9, hi = 10;
  while (hi - lo > 1e-15 * hi) {
    const double mid = 0.5 * (lo + hi);
    (excess(mid) > 0 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

struct Settled {
  double v = 0, u_root = 0, phi_min = 1;
};

// One body of n disks (rotation frozen) released at rest; each step: exchange with the
// fluid at rest (v = 0, hydrostatic p), then one grain step with the forces held.
Settled settle(int n, double eta, double dt, double t_end) {
  // 4 cm cells: 1 - phi < 1e-3 per disk, so phi hardly changes along the fall and the
  // velocity lags its quasi-steady value by little.
  const auto mesh = grid_mesh(5, 10, 0.2, 0.4);
  CouplingParams p;
  p.rho = kRhoF;
  p.eta = eta;
  Coupler c(mesh, p);
  const auto rest = nodal_solution(mesh, [](double, double y, double* s) {
    s[0] = s[1] = 0;
    s[2] = kRhoF * kG * (0.4 - y);
  });
  BodySpec b = disk_body(0.1013, 0.37, kR, kRhoS, n);
  b.frozen = true;
  Engine e{EngineSettings{}};
  e.build({b}, {});
  for (int k = 0; k < int(std::lround(t_end / dt)); ++k) {
    const auto st = c.update(rest, e.bodies, e.disks);
    EXPECT_EQ(st.outside + st.clamped, 0);
    e.step(dt);
  }
  c.update(rest, e.bodies, e.disks);  // phi at the final position
  auto phi = host(c.phi_disk);
  std::vector<double> ph(phi.data(), phi.data() + n);
  Settled s;
  s.v = -host(e.bodies.v)(0, 1);
  s.u_root = terminal_speed(ph, eta);
  for (double x : ph) s.phi_min = std::min(s.phi_min, x);
  return s;
}

}  // namespace

TEST(CouplingSettling, SingleDiskReachesTheLawsTerminalVelocity) {
  const Settled s = settle(1, 1e-3, 2e-4, 0.3);
  std::printf("single disk: v = %.8f, root = %.8f, rel %.2e, phi %.6f, Re %.1f\n", s.v, s.u_root,
              s.v / s.u_root - 1, s.phi_min, 1e-3 * kRhoF * s.phi_min * s.v / 1e-3);
  EXPECT_LT(s.phi_min, 1.0);
  EXPECT_NEAR(s.v, s.u_root, 1e-4 * s.u_root);
}

TEST(CouplingSettling, ThreeDiskGrainAtLowerReynolds) {
  const Settled s = settle(3, 1e-2, 2e-4, 0.2);
  std::printf("3-disk grain: v = %.8f, root = %.8f, rel %.2e, phi %.6f, Re %.2f\n", s.v, s.u_root,
              s.v / s.u_root - 1, s.phi_min, 1e-3 * kRhoF * s.phi_min * s.v / 1e-2);
  EXPECT_NEAR(s.v, s.u_root, 1e-4 * s.u_root);
}

// The owned slices handed to a FluidSolver are its porosity (1 or 2 ranks), and the
// fluid step that follows converges.
TEST(CouplingExchange, FluidSolverTakesPorosityAndSource) {
  fluid::FluidConfig cfg;
  cfg.density = kRhoF;
  cfg.viscosity = 1e-3;
  cfg.gravity[1] = -kG;
  cfg.dt = 1e-3;
  cfg.solver = "klu2";
  cfg.mesh.size[0] = 0.1;
  cfg.mesh.size[1] = 0.2;
  cfg.mesh.structured = true;
  cfg.mesh.cells[0] = 5;
  cfg.mesh.cells[1] = 10;
  for (const char* g : {"bottom", "right", "top", "left"}) {
    fluid::BoundaryCondition bc;
    bc.group = g;
    cfg.bcs.push_back(bc);
  }
  fluid::FluidSolver solver(cfg, MPI_COMM_WORLD);
  CouplingParams p;
  p.rho = kRhoF;
  Coupler c(solver.mesh(), p);
  std::vector<BodySpec> b;
  for (int i = 0; i < 20; ++i) b.push_back(disk_body(0.01 + 0.004 * i, 0.1 + 0.002 * i, 2e-3));
  Engine e{EngineSettings{}};
  e.build(b, {});
  c.exchange(solver, e.bodies, e.disks);
  auto phi = host(c.porosity);
  const auto gathered = solver.gather_porosity();
  ASSERT_EQ(gathered.size(), phi.extent(0));
  double lowest = 1;
  for (size_t n = 0; n < gathered.size(); ++n) {
    EXPECT_EQ(gathered[n], phi(n)) << n;
    lowest = std::min(lowest, phi(n));
  }
  EXPECT_LT(lowest, 0.99);
  EXPECT_TRUE(solver.step(cfg.dt).converged);
}

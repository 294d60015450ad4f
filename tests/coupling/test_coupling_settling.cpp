// Settling in a still fluid: the terminal velocity of the coupled explicit step against
// the same drag law solved by bisection; the exchange with a FluidSolver on 1 or 2 ranks.
#include <gtest/gtest.h>

#include <cmath>

#include "core/deck.hpp"
#include "coupling/immersed.hpp"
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
Settled settle(int n, const CouplingParams& p, double eta_law, double dt, double t_end) {
  // 4 cm cells: 1 - phi < 1e-3 per disk, so phi hardly changes along the fall and the
  // velocity lags its quasi-steady value by little.
  const auto mesh = grid_mesh(5, 10, 0.2, 0.4);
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
  s.u_root = terminal_speed(ph, eta_law);
  for (double x : ph) s.phi_min = std::min(s.phi_min, x);
  return s;
}

// Water in a closed 0.1 m x 0.2 m tank (no-slip walls, the pressure pinned), nx x ny
// structured cells, KLU2, steps of 1 ms.
fluid::FluidConfig closed_tank(int nx, int ny) {
  fluid::FluidConfig cfg;
  cfg.density = kRhoF;
  cfg.viscosity = 1e-3;
  cfg.gravity[1] = -kG;
  cfg.dt = 1e-3;
  cfg.solver = "klu2";
  cfg.mesh.size[0] = 0.1;
  cfg.mesh.size[1] = 0.2;
  cfg.mesh.structured = true;
  cfg.mesh.cells[0] = nx;
  cfg.mesh.cells[1] = ny;
  for (const char* g : {"bottom", "right", "top", "left"}) {
    fluid::BoundaryCondition bc;
    bc.group = g;
    cfg.bcs.push_back(bc);
  }
  return cfg;
}

Settled settle(int n, double eta, double dt, double t_end) {
  CouplingParams p;
  p.rho = kRhoF;
  p.eta = eta;
  return settle(n, p, eta, dt, t_end);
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

// The coupling of an immersed deck (coupling_params, what ImmersedFluid builds its Coupler
// with) settles a disk at the law's speed for the deck's fluid: density and viscosity reach
// the drag (the law takes 1000 kg/m^3 and 0.01 Pa s as written here, not from the code).
TEST(CouplingSettling, DeckFluidReachesTheDrag) {
  const Deck deck = load_deck(TALUS_SOURCE_DIR "/tests/decks_ok/tiny_immersed.yaml",
                              {"fluid/density=1000", "fluid/viscosity=0.01"});
  const Settled s = settle(1, coupling_params(deck), 0.01, 2e-4, 0.2);
  EXPECT_NEAR(s.v, s.u_root, 1e-4 * s.u_root);
}

// The owned slices handed to a FluidSolver are its porosity (1 or 2 ranks), and the
// fluid step that follows converges.
TEST(CouplingExchange, FluidSolverTakesPorosityAndSource) {
  const fluid::FluidConfig cfg = closed_tank(5, 10);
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

namespace {

// The fluid's force on a uniform pack of disks (porosity about 0.5, filling the width of a
// closed tank) moving down at speed U, after `steps` fluid steps of 1 ms with the pack
// shifted by U dt each step (its own drag coefficients k_i and refresh coefficients kr_i of
// the last exchange summed too): F_y, sum k_i, sum kr_i over the pack's inner rows (6-33).
struct PackForce {
  double fy = 0, k = 0, kr = 0, phi = 0;
};
PackForce compacting_pack(double U, int steps) {
  fluid::FluidConfig cfg = closed_tank(10, 20);
  cfg.nl_rtol = 1e-10;
  fluid::FluidSolver solver(cfg, MPI_COMM_WORLD);
  solver.set_state([](double, double y, double* vp) {
    vp[0] = vp[1] = 0;
    vp[2] = kRhoF * kG * (0.2 - y);
  });
  CouplingParams p;
  p.rho = kRhoF;
  p.pore_response = true;
  Coupler c(solver.mesh(), p);
  const double r = 1e-3, pitch = 2.5e-3;  // pi r^2 / pitch^2 = 0.50 of the area is solid
  auto pack = [&](double shift) {
    std::vector<BodySpec> b;
    for (int j = 0; j < 40; ++j)
      for (int i = 0; i < 40; ++i) b.push_back(disk_body(0.5 * pitch + i * pitch, 0.03 + j * pitch - shift, r));
    Engine e{EngineSettings{}};
    e.build(b, {});
    auto v = Kokkos::create_mirror_view(e.bodies.v);
    for (int k = 0; k < e.bodies.n; ++k) v(k, 1) = -U;
    Kokkos::deep_copy(e.bodies.v, v);
    return e;
  };
  for (int s = 0; s < steps; ++s) {
    Engine e = pack(U * cfg.dt * s);
    c.exchange(solver, e.bodies, e.disks);
    EXPECT_TRUE(solver.step(cfg.dt).converged) << s;
  }
  Engine e = pack(U * cfg.dt * steps);
  c.update(solver.gather_solution(), e.bodies, e.disks);
  const auto f = host(e.disks.force);
  const auto k = host(c.disk_drag.k), kr = host(c.disk_drag.kr), phi = host(c.phi_disk);
  const auto x = host(e.disks.x);
  PackForce out;
  int n = 0;
  for (int i = 0; i < e.disks.n; ++i) {
    if (i / 40 < 6 || i / 40 > 33) continue;  // rows away from the pack's top and bottom edges
    out.fy += f(i, 1);
    out.k += k(i);
    out.kr += kr(i);
    out.phi += phi(i);
    ++n;
  }
  out.phi /= n;
  return out;
}

}  // namespace

// fluid/grain_pressure: refreshed rests on this: a pack compacting on a closed floor drives
// its pore fluid up through it (zero mixture flux), and the fluid's force on the grains
// grows by k U / phi^2 (the counterflow's drag k U / phi and the pore pressure that pushes
// it, (1 - phi)/phi of that), not by the k U of the drag alone with the fluid held. Solved
// here with the fluid solver itself: the force on the pack moving at U less the force on the
// pack at rest, against sum kr_i U = sum k_i U / phi_i^2 and against sum k_i U.
TEST(CouplingPore, CompactingPackFeelsTheDragOverPhiSquared) {
  const double U = 2e-3;
  const PackForce moving = compacting_pack(U, 30), rest = compacting_pack(0.0, 30);
  const double df = moving.fy - rest.fy, pore = moving.kr * U, drag = moving.k * U;
  std::printf("pack phi %.3f: dF %.4e N/m, sum k/phi^2 U %.4e (ratio %.3f), sum k U %.4e (ratio %.3f)\n", moving.phi,
              df, pore, df / pore, drag, df / drag);
  EXPECT_GT(moving.phi, 0.4);
  EXPECT_LT(moving.phi, 0.6);
  EXPECT_NEAR(df / pore, 1.0, 0.2);
  EXPECT_GT(df / drag, 2.5);  // the drag alone misses most of it
}

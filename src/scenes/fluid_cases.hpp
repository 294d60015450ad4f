#pragma once
// The fluid validation cases of the tests and perf/fluid (beside scenes/fluid_case.*, the
// cases a deck runs) are the decks inputs/fluid_<case>.yaml. What a test varies (mesh
// size, linear solver, Reynolds number, steps, solver tolerances) is set here in code, each
// with its reason; nothing else differs from the deck.
#include "core/deck.hpp"
#include "fluid/fluid_config.hpp"

namespace talus::fluid::cases {

inline BoundaryCondition bc(const char* group, BcType type, double vx = 0, double vy = 0,
                            Profile profile = Profile::Uniform, double p = 0) {
  BoundaryCondition b;
  b.group = group;
  b.type = type;
  b.velocity[0] = vx;
  b.velocity[1] = vy;
  b.profile = profile;
  b.pressure = p;
  return b;
}

// The deck of `name` with the test's linear solver: errors are measured down to 1e-13,
// so Newton runs to an absolute residual of 1e-13 (decks: 1e-12) and Belos to 1e-10.
inline FluidConfig deck(const std::string& name, const std::string& solver) {
  FluidConfig c =
      config_from_deck(load_deck(std::string(TALUS_SOURCE_DIR) + "/inputs/fluid_" + name + ".yaml"));
  c.solver = solver;
  c.nl_atol = 1e-13;
  c.belos.set("Convergence Tolerance", 1e-10);
  return c;
}

// Pressure-driven channel [0, 4] x [0, 1], mu = 1, G = 2, u_max = 0.25, with the deck's
// orthogonal subscales; `ny` cells across (convergence studies).
inline FluidConfig poiseuille(int ny, const std::string& solver = "klu2") {
  FluidConfig c = deck("poiseuille", solver);
  c.mesh.cells[0] = 4 * ny;
  c.mesh.cells[1] = ny;
  return c;
}

// The same channel without the deck's orthogonal subscales: plain P1 stabilisation, whose
// O(h^2) error the tests measure, and the case of the rank and solver comparisons.
inline FluidConfig poiseuille_p1(int ny, const std::string& solver = "klu2") {
  FluidConfig c = poiseuille(ny, solver);
  c.projection = SubscaleProjection::None;
  c.nl_max_iterations = 30;  // the deck's 60 is for the lagged projection
  return c;
}

// Lid-driven cavity (deck: Re = 100); n x n cells. Re > 500 takes the deck's recipe for
// Re = 1000: cells graded towards the walls, pseudo-transient start, 80 iterations.
inline FluidConfig cavity(int n, double re, const std::string& solver = "klu2") {
  FluidConfig c = deck("cavity", solver);
  c.viscosity = 1.0 / re;
  c.mesh.cells[0] = c.mesh.cells[1] = n;
  if (re > 500) {
    c.mesh.grading = 0.1;
    c.pseudo_dt = 0.2;
    c.nl_max_iterations = 80;
  }
  return c;
}

// Kovasznay flow at Re = 40 (deck); 3n x 4n cells (convergence studies).
inline FluidConfig kovasznay(int n, const std::string& solver = "klu2") {
  FluidConfig c = deck("kovasznay", solver);
  c.mesh.cells[0] = 3 * n;
  c.mesh.cells[1] = 4 * n;
  return c;
}

// Schafer & Turek (1996) 2D-1 with the deck's mesh, which its tolerances were set on.
inline FluidConfig cylinder(const std::string& solver = "klu2") {
  return deck("cylinder", solver);
}

// Closed box of water at rest, porosity 0.6 + 0.3 sin(2 pi x) cos(2 pi y), on an n x n
// mesh; three steps (deck: five) show spurious currents as well. The hydrostatic
// residual (rho g ~ 1e4) is converged to 1e-10 relative or 1e-9 absolute (deck: 1e-8).
inline FluidConfig rest(int n, const std::string& solver = "klu2") {
  FluidConfig c = deck("rest", solver);
  c.mesh.h = 1.0 / n;
  c.end_time = 0.03;
  c.nl_rtol = 1e-10;
  c.nl_atol = 1e-9;
  return c;
}

}  // namespace talus::fluid::cases

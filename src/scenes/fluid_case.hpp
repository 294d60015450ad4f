#pragma once
// Fluid-only runs (decks with fluid/case != none and no grains) and the measurements of
// the validation cases, shared by run_case and the tests.
#include <string>
#include <vector>

#include "core/deck.hpp"
#include "fluid/fluid_solver.hpp"
#include "io/output.hpp"

namespace talus::fluid {

void run_case(const Deck& deck, Output& out);
// The same from settings; `out` may be null (no files).
void run_case(const FluidConfig& cfg, Output* out, MPI_Comm comm);

// Lid-driven cavity on [0,1]^2, lid speed 1: largest deviation from Ghia, Ghia & Shin
// (1982) along both centre lines, as a fraction of the lid speed.
struct GhiaErrors {
  double u = 0, v = 0;  // max |u_h - u_ref| on x = 0.5, max |v_h - v_ref| on y = 0.5
};
GhiaErrors ghia_errors(const FluidSolver& s, int re);  // re = 100 or 1000

// Kovasznay flow: errors against the exact solution (pressure with its mean removed).
struct KovasznayErrors {
  double u_l2 = 0, u_h1 = 0, p_l2 = 0;
};
KovasznayErrors kovasznay_errors(const FluidSolver& s, double re);

// Schafer-Turek 2D-1: drag and lift coefficients from the consistent reaction forces on
// the "cylinder" group, and the pressure difference between the front and back points.
struct CylinderCoefficients {
  double cd = 0, cl = 0, dp = 0;
};
CylinderCoefficients cylinder_coefficients(const FluidSolver& s, double u_mean, double diameter,
                                           const double center[2], double radius);

// Largest nodal |v| and largest |p - p_hydrostatic| (phase form: p = p_pin + rho g.(x - x_pin)).
struct RestErrors {
  double max_velocity = 0, max_pressure_error = 0;
};
RestErrors rest_errors(const FluidSolver& s);

}  // namespace talus::fluid

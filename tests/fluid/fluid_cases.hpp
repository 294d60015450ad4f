#pragma once
// Settings of the fluid validation cases, shared by the tests and perf/fluid. The decks
// inputs/fluid_<case>.yaml hold the same settings.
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

inline FluidConfig base(const std::string& name, const std::string& solver) {
  FluidConfig c;
  c.case_name = name;
  c.solver = solver;
  c.steady = true;
  c.nl_rtol = 1e-10;
  c.nl_atol = 1e-13;
  c.belos.set("Convergence Tolerance", 1e-10);
  return c;
}

// Pressure-driven channel [0, 4] x [0, 1], mu = 1, rho = 1, G = 2: u_max = 0.25.
// Structured "Left" triangles (no mirrored cells: smallest stabilisation error).
inline FluidConfig poiseuille(int ny, const std::string& solver = "klu2") {
  FluidConfig c = base("poiseuille", solver);
  c.density = 1.0;
  c.viscosity = 1.0;
  c.mesh.size[0] = 4.0;
  c.mesh.size[1] = 1.0;
  c.mesh.structured = true;
  c.mesh.cells[0] = 4 * ny;
  c.mesh.cells[1] = ny;
  c.mesh.arrangement = "Left";
  c.bcs = {bc("bottom", BcType::NoSlip), bc("top", BcType::NoSlip),
           bc("left", BcType::Pressure, 0, 0, Profile::Uniform, 8.0),
           bc("right", BcType::Pressure, 0, 0, Profile::Uniform, 0.0)};
  return c;
}

// Lid-driven cavity [0,1]^2, lid speed 1, Re = 1 / viscosity; walls win at the corners.
inline FluidConfig cavity(int n, double re, const std::string& solver = "klu2") {
  FluidConfig c = base("cavity", solver);
  c.density = 1.0;
  c.viscosity = 1.0 / re;
  c.mesh.structured = true;
  c.mesh.cells[0] = c.mesh.cells[1] = n;
  c.mesh.grading = re > 500 ? 0.1 : 1.0;
  c.bcs = {bc("top", BcType::Velocity, 1.0, 0.0), bc("bottom", BcType::NoSlip),
           bc("left", BcType::NoSlip), bc("right", BcType::NoSlip)};
  c.pin_point[0] = 0.5;
  c.pin_point[1] = 0.0;
  c.pseudo_dt = re > 500 ? 0.2 : 0.0;
  c.nl_max_iterations = 80;
  return c;
}

// Kovasznay flow on [-0.5, 1] x [-0.5, 1.5], exact velocity on the whole boundary.
inline FluidConfig kovasznay(int n, double re = 40, const std::string& solver = "klu2") {
  FluidConfig c = base("kovasznay", solver);
  c.density = 1.0;
  c.viscosity = 1.0 / re;
  c.mesh.origin[0] = -0.5;
  c.mesh.origin[1] = -0.5;
  c.mesh.size[0] = 1.5;
  c.mesh.size[1] = 2.0;
  c.mesh.structured = true;
  c.mesh.cells[0] = 3 * n;
  c.mesh.cells[1] = 4 * n;
  for (const char* g : {"bottom", "right", "top", "left"})
    c.bcs.push_back(bc(g, BcType::Velocity, 0, 0, Profile::Kovasznay));
  c.pin_point[0] = 1.0;
  c.pin_point[1] = 0.5;
  return c;
}

// Schafer & Turek (1996) 2D-1: U_m = 0.3, rho = 1, nu = 1e-3, Re = 20.
inline FluidConfig cylinder(double h_cyl, double h_far, const std::string& solver = "klu2") {
  FluidConfig c = base("cylinder", solver);
  c.density = 1.0;
  c.viscosity = 1e-3;
  c.mesh.type = "channel_cylinder";
  c.mesh.size[0] = 2.2;
  c.mesh.size[1] = 0.41;
  c.mesh.h = h_far;
  c.mesh.cylinder_h = h_cyl;
  c.mesh.growth = 0.04;
  c.nl_rtol = 1e-7;
  c.bcs = {bc("walls", BcType::NoSlip), bc("cylinder", BcType::NoSlip),
           bc("inlet", BcType::Velocity, 0.3, 0.0, Profile::Parabolic),
           bc("outlet", BcType::Outflow)};
  return c;
}

// Closed box of water under gravity with porosity 0.6 + 0.3 sin(2 pi x) cos(2 pi y).
inline FluidConfig rest(int n, const std::string& solver = "klu2") {
  FluidConfig c = base("rest", solver);
  c.steady = false;
  c.dt = 0.01;
  c.end_time = 0.03;
  c.density = 1000.0;
  c.viscosity = 1e-3;
  c.gravity[1] = -9.81;
  c.pressure_form = PressureForm::Phase;
  c.mesh.h = 1.0 / n;
  c.bcs = {bc("bottom", BcType::NoSlip), bc("top", BcType::Slip), bc("left", BcType::NoSlip),
           bc("right", BcType::NoSlip)};
  c.porosity_base = 0.6;
  c.porosity_amplitude = 0.3;
  c.porosity_wavelength = 1.0;
  c.nl_atol = 1e-9;
  return c;
}

}  // namespace talus::fluid::cases

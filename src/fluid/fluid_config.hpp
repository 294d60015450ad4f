#pragma once
// Settings of the fluid solver as plain data: filled from a deck (fluid_schema.cpp)
// or directly by tests and benchmarks, so nothing below needs a validated deck.
#include <Teuchos_ParameterList.hpp>
#include <string>
#include <vector>

namespace talus {
struct Deck;
}

namespace talus::fluid {

// Mesh description: built with gmsh on rank 0, or read from a .msh file.
struct MeshSpec {
  std::string type = "rectangle";  // rectangle | channel_cylinder | file
  std::string file;                // .msh path (type == file)
  double origin[2] = {0.0, 0.0};
  double size[2] = {1.0, 1.0};  // rectangle or channel extent
  double h = 0.05;              // element size away from refinement
  bool structured = false;      // transfinite rectangle (cells[] per side)
  int cells[2] = {20, 20};
  std::string arrangement = "AlternateLeft";
  double grading = 1.0;                 // transfinite "Bump" coefficient (<1 refines at both ends)
  double refine_box[4] = {0, 0, 0, 0};  // xmin ymin xmax ymax
  double refine_h = 0.0;                // 0: no refinement box
  double h_far = 0.0;                   // 0: no grading; else h in fine_box growing to h_far
  double fine_box[4] = {0, 0, 0, 0};    // xmin ymin xmax ymax
  double grow_length = 0.0;             // distance from fine_box at which the size is h_far
  double cylinder_center[2] = {0.2, 0.2};
  double cylinder_radius = 0.05;
  double cylinder_h = 0.005;  // element size on the cylinder
  double growth = 0.2;        // size growth per unit distance from the cylinder
};

enum class BcType { NoSlip, Slip, Velocity, Pressure, Outflow };
enum class Profile { Uniform, Parabolic, Kovasznay };

// One boundary condition on one physical group (gmsh name). Dirichlet conditions are
// applied in deck order: at a node shared by two groups the later one wins.
struct BoundaryCondition {
  std::string group;
  BcType type = BcType::NoSlip;
  Profile profile = Profile::Uniform;
  double velocity[2] = {0.0, 0.0};  // uniform value, or the peak of the parabola
  double pressure = 0.0;            // Pressure: normal traction -p n (weak)
  // Pressure/Outflow: traction beta rho (u.n)_- v where the fluid flows in, so an
  // inflow brings in no kinetic energy (the backflow instability of open boundaries).
  double backflow = 1.0;
};

// Total: eq. (2) of the paper, -grad p. Phase: -phi grad p, i.e. eq. (2) with the
// grains' share of the pressure gradient (V_d grad p, eq. A5) folded in; a fluid at rest
// in any porosity field is then exactly hydrostatic.
enum class PressureForm { Total, Phase };
enum class Convection { Conservative, Advective };
// Residual seen by SUPG and PSPG: the full strong residual r_M (None), or its part
// orthogonal to the P1 space, r_M - Pi_h(r_M) (Orthogonal subscales, Codina 2000).
enum class SubscaleProjection { None, Orthogonal };

struct FluidConfig {
  std::string deck_file;  // for errors found once the mesh exists (a gmsh file's groups)
  std::string case_name = "none";
  double density = 1000.0;
  double viscosity = 1e-3;
  double gravity[2] = {0.0, 0.0};
  bool steady = false;
  double dt = 0.01;
  double end_time = 1.0;
  int output_every = 0;  // snapshots every n steps (0: first and last only)

  bool newton = true;  // false: Picard (Oseen) linearisation
  double nl_rtol = 1e-8;
  double nl_atol = 1e-12;
  int nl_max_iterations = 30;
  bool reuse_factorisation = true;   // time steps: one factorisation / preconditioner per step
  double pseudo_dt = 0.0;  // steady: pseudo-transient continuation start step, 0 = off

  double c_supg = 1.0;
  double c_pspg = 1.0;
  double c_lsic = 1.0;
  double c_visc = 12.0;  // tau viscous limit h^2 / (c_visc nu)
  SubscaleProjection projection = SubscaleProjection::None;
  PressureForm pressure_form = PressureForm::Total;
  Convection convection = Convection::Conservative;

  std::string solver = "belos";          // belos | klu2
  int direct_refresh_every = 50;         // KLU2: fresh pivots every this many factorisations
  int direct_lag = 20;                   // KLU2 preconditioner: set-ups one factorisation serves
  std::string direct_ordering = "amd";   // KLU2's fill-reducing ordering: amd or colamd
  std::string krylov = "GMRES";          // Belos solver name
  std::string preconditioner = "RILUK";  // Ifpack2 name, KLU2 or NONE
  Teuchos::ParameterList belos;
  Teuchos::ParameterList ifpack2;
  bool verbose_solver = false;

  MeshSpec mesh;
  std::vector<BoundaryCondition> bcs;
  std::string pin_mode = "auto";  // auto | on | off
  double pin_point[2] = {0.0, 0.0};

  double porosity_base = 1.0;  // initial porosity field for fluid-only cases
  double porosity_amplitude = 0.0;
  double porosity_wavelength = 1.0;
};

FluidConfig config_from_deck(const Deck& deck);

}  // namespace talus::fluid

#pragma once
// Fluid-grain coupling, host side: owns the mesh search structure and runs the coupling
// kernels (kernels/coupling/coupling.hpp) in the order of one explicit exchange:
//   locate disks -> porosity -> disk forces (into Disks::force) -> reaction on the nodes.
// The mesh and the grains are replicated on every rank, so every rank computes the same
// nodal fields and keeps its owned slice: no reduction over ranks is needed.
#include <vector>

#include "fluid/fluid_config.hpp"
#include "fluid/mesh.hpp"
#include "kernels/coupling/coupling.hpp"

namespace talus {

namespace fluid {
class FluidSolver;
}

struct CouplingParams {
  double rho = 1000, eta = 1e-3;  // fluid density and dynamic viscosity
  double phi_min = 0.2;           // porosity clamp
  // Total pressure form: the fluid sees -grad p, so the reaction carries +V_d grad p of
  // every disk; phase form (-phi grad p): the pressure share is already in the fluid.
  fluid::PressureForm pressure_form = fluid::PressureForm::Total;
  // Semi-implicit drag (the paper's ref. [49], docs/coupling.md): the fluid gets K (U - v/phi) through
  // FluidSolver::set_drag, implicit in v, instead of the explicit reaction of the drag;
  // explicit drag is unstable once dt_f exceeds about rho_f phi / K (~1 ms in dense packs).
  bool implicit_drag = true;
  // Between two exchanges, refresh the grains' force with the pore fluid's response to their
  // velocity (k / phi^2) instead of the drag's alone (k): fluid/grain_pressure.
  bool pore_response = false;
};

struct CouplingStats {
  int outside = 0;  // disks whose centre is outside the mesh (no fluid force)
  int clamped = 0;  // nodes whose porosity was raised to phi_min
};

class Coupler {
 public:
  Coupler(const fluid::Mesh& mesh, const CouplingParams& p);

  // One exchange from the fluid solution (3 per node, node-id order: vx, vy, p, as
  // FluidSolver::gather_solution gives it) and the grain state; writes d.force.
  CouplingStats update(const std::vector<double>& solution, const Bodies& b, const Disks& d);
  // The same with a FluidSolver: gathers its solution, then hands it the porosity and
  // the reaction on its owned nodes (for its next step).
  CouplingStats exchange(fluid::FluidSolver& solver, const Bodies& b, const Disks& d);
  // Between two exchanges: d.force from the exchange's fluid and drag coefficients at the
  // disks' velocities now (kernels/coupling/forces.hpp refresh_drag). False (d.force left
  // as it is) when the disks changed since the exchange (grains removed) or none was held.
  bool refresh(const Bodies& b, const Disks& d);

  // Owned slices of the nodal fields, for FluidSolver::set_porosity / set_momentum_source.
  std::vector<double> porosity_owned(long long begin, long long count) const;
  std::vector<double> source_owned(long long begin, long long count) const;
  std::vector<double> drag_coefficient_owned(long long begin, long long count) const;
  std::vector<double> grain_velocity_owned(long long begin, long long count) const;

  const CouplingMesh& mesh() const { return mesh_; }
  CouplingParams params;
  real_v porosity;              // nodal, of the last update
  vec2_v source;                // nodal reaction force density (N/m^3), drag excluded if implicit
  real_v drag_K;                // implicit drag: nodal coefficient (kg/m^3/s) and grain velocity
  vec2_v drag_U;
  DiskDrag disk_drag;
  vec2_v drag, pressure_force;  // per disk (N/m)
  vec2_v exchange_force;        // drag + pressure force of the last exchange, per disk
  real_v phi_disk;              // porosity interpolated at each disk
  DiskLocation location;

 private:
  CouplingMesh mesh_;
  NodalFluid fluid_;
};

}  // namespace talus

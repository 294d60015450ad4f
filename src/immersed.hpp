#pragma once
// The fluid of an immersed column: built at the release (the sample is made dry, so dry
// and immersed runs start from identical columns), then one fluid step every k grain
// steps with the coupling forces held in between (explicit coupling, physics.md).
// Only a column deck with a `fluid` section builds one: a dry column has no mesh.
#include <memory>
#include <string>
#include <vector>

#include "coupling/coupler.hpp"
#include "deck.hpp"
#include "engine.hpp"
#include "fluid/fluid_output.hpp"
#include "fluid/fluid_solver.hpp"
#include "io/output.hpp"

namespace talus {

class ImmersedFluid {
 public:
  // Builds the mesh, the solver (fluid at rest, hydrostatic) and the coupler; the tank
  // was checked against the column when the deck was loaded (check_scene).
  ImmersedFluid(const Deck& deck, Output& out, double floor_end, double column_top);

  // Before grain step `step` (counted from the release): a fluid step when due.
  void before_step(Engine& e, long step);
  double kinetic_energy() const;  // E_kf = 1/2 rho_f sum v_n^2 A_n / phi_n (per unit depth)
  void snapshot(double time);
  void summarise(Summary& s) const;
  double density() const { return solver_->config().density; }

 private:
  Output& out_;
  std::unique_ptr<fluid::FluidSolver> solver_;
  std::unique_ptr<Coupler> coupler_;
  std::unique_ptr<fluid::SnapshotWriter> writer_;
  int every_ = 1;        // grain steps per fluid step
  double fluid_dt_ = 0;  // = every_ x grain dt
  long fluid_steps_ = 0, newton_its_ = 0, linear_its_ = 0, unconverged_ = 0;
  int max_clamped_ = 0, max_outside_ = 0;
  std::vector<double> node_area_;  // lumped nodal areas, host copy
};

}  // namespace talus

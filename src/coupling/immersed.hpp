#pragma once
// The fluid of an immersed column: built at the release (the sample is made dry, so dry
// and immersed runs start from identical columns), then one fluid step every k grain
// steps with the coupling forces held in between (explicit coupling, docs/coupling.md).
// Only a column deck with a `fluid` section builds one: a dry column has no mesh.
// ImmersedStepper (immersed_stepper.hpp) states the coupled order of a step.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "coupling/coupler.hpp"
#include "core/deck.hpp"
#include "grains/engine.hpp"
#include "fluid/fluid_output.hpp"
#include "fluid/fluid_solver.hpp"
#include "io/h5.hpp"
#include "io/output.hpp"

namespace talus {

// The coupling's parameters from an immersed deck (fluid density and viscosity, porosity
// floor, pore response): the one place the deck reaches the drag and pressure forces.
CouplingParams coupling_params(const Deck& deck);

class ImmersedFluid {
 public:
  // Builds the mesh, the solver (fluid at rest, hydrostatic) and the coupler; the tank
  // was checked against the column when the deck was loaded (the column's deck check).
  ImmersedFluid(const Deck& deck, Output& out, double floor_end, double column_top, long release_step);

  // A fluid step is due before grain step `step` (Simulation::step) every k grain steps
  // counted from the release.
  bool due(long step) const { return (step - release_step_) % every_ == 0; }
  // Porosity and coupling forces on the grains from the grains now and the fluid of the
  // last step.
  void exchange(Engine& e);
  // The fluid advances by k grain steps with that porosity.
  void advance();
  // Before a grain step with no exchange (fluid/grain_drag: refreshed): the drag at the
  // grains' velocities now, the fluid and drag coefficients of the exchange held.
  void refresh(Engine& e);
  // Checkpoint: the solver's state, the release step (the phase of the fluid steps) and
  // the counters of the summary. save is collective (the fields are gathered); `f` is
  // null on the ranks that do not write. restore takes each rank's owned slice.
  void save(h5::File* f);
  void restore(const h5::File& f);
  static bool in_checkpoint(const h5::File& f) { return f.exists("fluid"); }
  double kinetic_energy() const;  // E_kf = 1/2 rho_f sum v_n^2 A_n / phi_n (per unit depth)
  void snapshot(double time);
  // `collapse_seconds`: the collapse's stepping wall time in this invocation, of which the
  // fluid's share is reported (the timers, like it, are not checkpointed).
  void summarise(Summary& s, double collapse_seconds);
  double density() const { return solver_->config().density; }

 private:
  Output& out_;
  std::unique_ptr<fluid::FluidSolver> solver_;
  std::unique_ptr<Coupler> coupler_;
  std::unique_ptr<fluid::SnapshotWriter> writer_;
  int every_ = 1;        // grain steps per fluid step
  bool refresh_drag_ = true;
  double fluid_dt_ = 0;  // = every_ x grain dt
  long release_step_ = 0;
  long fluid_steps_ = 0, newton_its_ = 0, linear_its_ = 0, unconverged_ = 0;
  long max_clamped_ = 0, max_outside_ = 0;
  long max_step_linear_ = 0;  // the most Krylov iterations of one fluid step (all its Newton iterations)
  // Wall time of this invocation: porosity, forces and drag refresh; the fluid step.
  double exchange_seconds_ = 0, solve_seconds_ = 0;
  // The counters above by checkpoint name.
  std::vector<std::pair<const char*, long*>> counters();
  std::vector<double> node_area_;  // lumped nodal areas, host copy
};

}  // namespace talus

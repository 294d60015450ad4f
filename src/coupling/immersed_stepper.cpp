// The immersed step (see immersed_stepper.hpp).
#include "coupling/immersed_stepper.hpp"

#include "sim/simulation.hpp"

namespace talus {

void ImmersedStepper::step(Simulation& sim) {
  if (fluid_.due(sim.step)) {      // every k grain steps from the release
    fluid_.exchange(sim.engine);   // porosity and forces from the grains now, the fluid of the last step
    fluid_.advance();              // the fluid: one step of k grain dt
  } else {
    fluid_.refresh(sim.engine);    // the drag at the grains' velocities now
  }
  sim.grain_step();  // the grains, holding the forces until the next exchange; BlowUp if unsound
}

}  // namespace talus

// The dry step (see stepper.hpp).
#include "sim/stepper.hpp"

#include "sim/simulation.hpp"

namespace talus {

void DryStepper::step(Simulation& sim) {
  sim.grain_step();                  // NSCD: detect, solve, integrate; BlowUp if unsound
  if (remove_fallen) remove_fallen();  // grains below the floor's open end
}

}  // namespace talus

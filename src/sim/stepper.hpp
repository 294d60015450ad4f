#pragma once
// One time step of a scene kind, its order stated top to bottom in step(): the
// Simulation loop calls it and keeps the bookkeeping around it (series rows,
// snapshots, checkpoints, stops). Dry grains use DryStepper; an immersed collapse
// ImmersedStepper (src/coupling/immersed_stepper.hpp) from the release on.
#include <functional>

namespace talus {

namespace h5 {
class File;
}
class Simulation;

class Stepper {
 public:
  virtual ~Stepper() = default;
  virtual void step(Simulation& sim) = 0;  // from sim.time to sim.time + sim.dt

  // What the step carries besides the grains (dry: nothing): its snapshot, its part of the
  // checkpoint (collective; `f` is null on the ranks that do not write) and its kinetic
  // energy in the energy balance.
  virtual void snapshot(double /*time*/) {}
  virtual void save(h5::File* /*f*/) {}
  virtual double kinetic_energy() const { return 0.0; }
};

class DryStepper : public Stepper {
 public:
  void step(Simulation& sim) override;

  // The one hook, orthogonal to the scheme: grains that left the domain (column/open_end)
  // are removed after the step that let them fall. The scene owns the reference positions
  // that go with them, so it supplies the removal.
  std::function<void()> remove_fallen;
};

}  // namespace talus

#pragma once
// The step of an immersed collapse (explicit coupling, physics.md): every k grain steps
// the grains give the fluid its porosity and take the coupling forces, the fluid steps
// over k grain dt, and the k grain steps that follow hold those forces.
#include <memory>

#include "coupling/immersed.hpp"
#include "sim/stepper.hpp"

namespace talus {

class ImmersedStepper : public Stepper {
 public:
  // The fluid of ImmersedFluid's constructor, owned by the stepper.
  ImmersedStepper(const Deck& deck, Output& out, double floor_end, double column_top, long release_step)
      : fluid_(deck, out, floor_end, column_top, release_step) {}

  void step(Simulation& sim) override;
  void snapshot(double time) override { fluid_.snapshot(time); }
  void save(h5::File* f) override { fluid_.save(f); }
  double kinetic_energy() const override { return fluid_.kinetic_energy(); }

  ImmersedFluid& fluid() { return fluid_; }

 private:
  ImmersedFluid fluid_;
};

}  // namespace talus

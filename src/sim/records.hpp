#pragma once
// What a run keeps besides the state: the energy balance and the largest overlap, each
// listing its checkpointed fields once (sim/checkpoint.cpp saves and loads through them;
// app/run.cpp reports them in summary.json). The run totals: Simulation::for_each_total.
namespace talus {

// The energy balance from Simulation::energy_reference() on: E_d = E_0 - (scale E_p + E_k +
// the stepper's kinetic energy (the fluid's)) - the removed grains' energy, the energy
// dissipated; its lowest value at the series rows is kept (a scheme that injects energy
// drives it below 0).
struct EnergyBalance {
  double scale = 1;                    // g*/g: buoyancy folded into E_p (immersed), set by the scene
  bool has_e0 = false;                 // a reference was taken
  double e0 = 0, ep0 = 0, m0 = 0;      // E_0, scale E_p and the grains' mass at the reference
  double ed_min = 0, ed_min_time = 0;  // the lowest E_d at a series row, and when
  double ed_last = 0;                  // E_d at the last series row (each row sets it)
  // f(checkpoint attribute, member); a checkpoint from before the balance lacks them.
  template <class F>
  void fields(F&& f) {
    f("has_e0", has_e0);
    f("e0", e0);
    f("ep0", ep0);
    f("m0", m0);
    f("ed_min", ed_min);
    f("ed_min_time", ed_min_time);
  }
};

// Where an overlap was: the deepest contact of a sub-step (body a -1: a wall).
struct OverlapAt {
  double depth = 0, time = 0, x = 0, y = 0;
  long step = 0;
  int a = -1, b = -1;
};

// The largest overlap measured from the positions since the energy reference (the release
// of a column: the preparation's artificial disks are not the grains), and where it was.
struct OverlapReport {
  double since = 0;
  OverlapAt at;
  // f(checkpoint attribute, member); a checkpoint from before the report lacks them.
  template <class F>
  void fields(F&& f) {
    f("overlap_since", since);
    f("overlap_depth", at.depth);
    f("overlap_time", at.time);
    f("overlap_x", at.x);
    f("overlap_y", at.y);
    f("overlap_step", at.step);
    f("overlap_a", at.a);
    f("overlap_b", at.b);
  }
};

}  // namespace talus

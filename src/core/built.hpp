#pragma once
// What a run has built, counted by the builders themselves (a grain engine, a mesh, a fluid
// solver, a coupler): no dependency, so any module counts itself (io/output.hpp reports them).
namespace talus {

struct Built {
  int grain_engines = 0, meshes = 0, fluid_solvers = 0, couplers = 0;
};
Built& built();  // the counts of the run in progress (run_deck resets them)

}  // namespace talus

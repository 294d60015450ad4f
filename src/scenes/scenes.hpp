#pragma once
// The scene kinds (scene/kind), each run on a prepared simulation by app/run.cpp. They
// return an ExitCode: kInterrupted when a signal stopped the run at a checkpoint.
#include "core/deck.hpp"
#include "core/exit_code.hpp"
#include "io/output.hpp"

namespace talus {

class Simulation;
int run_bodies(Simulation& sim, bool restart);  // scenes/bodies.cpp
int run_column(Simulation& sim, bool restart);  // scenes/column/scene.cpp
namespace fluid {
void run_case(const Deck& deck, Output& out);  // scenes/fluid_case.cpp: a fluid-only case
}

}  // namespace talus

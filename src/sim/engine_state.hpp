#pragma once
// The engine's dynamic state: bodies, disks and segments (their saved fields), the warm start
// and the last colouring. A checkpoint holds it, and so does a cached sample, so that a run
// continues bit for bit from either (src/sim/checkpoint.cpp).
#include "grains/engine.hpp"
#include "io/h5.hpp"

namespace talus {

void save_engine_state(h5::File& f, const Engine& e);
// Into an engine built with the same bodies; the contacts are found again at the next step.
void load_engine_state(h5::File& f, Engine& e);
// Whether f holds it (samples made before 2026-12-16 hold the positions only).
bool has_engine_state(const h5::File& f);

}  // namespace talus

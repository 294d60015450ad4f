#pragma once
// FNV-1a of the bits of every body's pose and velocity: equal states, equal hashes (the
// summary's state_hash; bench_grains prints it, so builds on other backends compare).
#include <string>

#include "grains/engine.hpp"

namespace talus {
std::string state_hash(const Engine& e);
}  // namespace talus

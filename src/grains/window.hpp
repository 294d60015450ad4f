#pragma once
// A window of a run for benchmarks: the engine's bodies (pose, velocity, radii), walls and
// settings, and the step, as text (doubles to 17 digits, so a window read back builds the
// same state bit for bit). talus writes one at run/export_window_step; perf/bench_window
// reads it on any backend, with no HDF5 (a CUDA build carries it to the GPU machine). The
// warm start and colours are not in it: a window's first step starts cold.
#include <string>
#include <vector>

#include "grains/engine.hpp"

namespace talus {

struct Window {
  EngineSettings settings;
  double dt = 0;
  std::vector<BodySpec> bodies;
  std::vector<SegmentSpec> segments;
  std::vector<bool> active;  // per segment (a released gate is inactive)
};

std::string window_text(const Engine& e, double dt);
// Throws std::runtime_error naming the line on a malformed window.
Window parse_window(const std::string& text);
// An engine built from the window, its walls switched as they were.
void build_from(Engine& e, const Window& w);

}  // namespace talus

// scene/kind: bodies — explicit bodies and walls from the deck (validation scenes).
#include <cmath>

#include "core/sections.hpp"
#include "scenes/scenes.hpp"
#include "sim/simulation.hpp"

namespace talus {

namespace {
constexpr double kDeg = M_PI / 180.0;
[[maybe_unused]] const bool unread = register_unread_sections("bodies", {"column", "fluid"});
}

int run_bodies(Simulation& sim, bool restart) {
  const Deck& deck = sim.deck;
  std::vector<BodySpec> specs;
  std::vector<std::string> names;
  for (const auto& name : deck.names("scene/bodies")) {
    std::string p = "scene/bodies/" + name + "/";
    auto pos = deck.array(p + "position"), vel = deck.array(p + "velocity"), pitch = deck.array(p + "pitch");
    for (int c = 0; c < deck.integer(p + "count"); ++c) {
      BodySpec b;
      b.radii.assign(deck.integer(p + "disks"), deck.num(p + "radius"));
      b.x = pos[0] + c * pitch[0];
      b.y = pos[1] + c * pitch[1];
      b.angle = deck.num(p + "angle") * kDeg;
      b.vx = vel[0];
      b.vy = vel[1];
      b.omega = deck.num(p + "omega");
      b.fixed = deck.flag(p + "fixed");
      b.frozen = deck.flag(p + "frozen_rotation");
      b.density = deck.num("physics/density");
      specs.push_back(b);
      names.push_back(deck.integer(p + "count") > 1 ? name + "." + std::to_string(c) : name);
    }
  }
  std::vector<SegmentSpec> segs;
  std::vector<double> remove_at;
  for (const auto& name : deck.names("scene/walls")) {
    std::string p = "scene/walls/" + name + "/";
    auto a = deck.array(p + "a"), b = deck.array(p + "b");
    double t = deck.num(p + "remove_at");
    segs.push_back({a[0], a[1], b[0], b[1], 1, t >= 0});
    remove_at.push_back(t);
  }
  // Walls alone make an empty scene (0 grains): it runs to its end with nothing to solve.
  if (specs.empty() && segs.empty())
    throw DeckError("deck " + deck.file + ": key 'scene/bodies': a bodies scene needs at least one body or wall");
  sim.engine.build(specs, segs);
  if (!(restart && sim.restore())) {
    sim.energy_reference();
    sim.start();
  }
  const double end = deck.num("run/end_time");
  // Advance piecewise so walls disappear exactly at their removal time.
  while (sim.time < end - 0.5 * sim.dt) {
    double next = end;
    for (size_t k = 0; k < segs.size(); ++k)
      if (remove_at[k] >= 0 && remove_at[k] > sim.time + 0.5 * sim.dt) next = std::min(next, remove_at[k]);
    for (size_t k = 0; k < segs.size(); ++k)
      if (remove_at[k] >= 0 && remove_at[k] <= sim.time + 0.5 * sim.dt) sim.engine.set_segment_active(int(k), false);
    if (sim.advance(next) == Simulation::Result::Interrupted) return kExitInterrupted;
  }
  sim.write_series_row();
  auto q = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), sim.engine.bodies.q);
  auto v = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), sim.engine.bodies.v);
  for (size_t k = 0; k < names.size() && k < 64; ++k) {
    auto& s = sim.out.summary();
    s.set_array("body." + names[k] + ".position", {q(k, 0), q(k, 1), q(k, 2)});
    s.set_array("body." + names[k] + ".velocity", {v(k, 0), v(k, 1), v(k, 2)});
  }
  sim.write_grain_snapshot();
  return 0;
}

}  // namespace talus

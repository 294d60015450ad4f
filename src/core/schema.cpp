// The run, physics and scene parts of the deck schema (the nscd keys: src/sim/nscd_keys.cpp;
// the column's: src/scenes/column/column_schema.cpp).
#include "core/deck.hpp"
#include "core/presets.hpp"

namespace talus {

namespace {

void run_schema(Schema& s) {
  s.section("run", "run control and outputs");
  s.text("run/title", "", "free text copied into summary.json");
  std::vector<std::string> names;
  for (const auto& p : accuracy_presets()) names.push_back(p.name);
  s.text("run/accuracy", "none",
         "solver settings preset, for keys the deck leaves unset (docs/accuracy.md): " + accuracy_presets_doc(),
         names);
  s.integer("run/seed", 1, "seed of every random draw (sample generation)", 0, 2147483647);
  s.num("run/end_time", 1.0, "simulated time of a 'bodies' scene (s)", 0.0, 1e6);
  s.integer("run/series_every", 50, "steps between two rows of series.csv", 1, 100000000);
  s.num("run/snapshot_every", 0.05, "simulated time between HDF5 snapshots, 0 for none (s)", 0.0, 1e6);
  s.flag("run/snapshot_contacts", false, "also write the contact network into snapshots");
  s.num("run/checkpoint_every", 0.0, "simulated time between checkpoints, 0 for end and signals only (s)",
        0.0, 1e6);
  s.num("run/progress_every", 2.0, "wall-clock seconds between progress lines", 0.0, 1e6);
  s.integer("run/export_contact_step", -1,
            "write the contact problem of this step in FCLIB layout (-1: none)", -1, 2147483647);
  s.integer("run/export_window_step", -1,
            "write the grains' state after this step as window.txt, the input of perf/bench_window "
            "on any backend (-1: none)", -1, 2147483647);
  s.flag("run/plot", false, "run talus plot on the output folder at the end");
  s.integer("run/max_steps", 0, "stop with a checkpoint after this many steps of this invocation, 0 for no limit",
            0, 2147483647);
  s.num("run/max_grain_speed", 100.0,
        "a grain faster than this stops the run as a blow-up, exit 1 (m/s; 0: no limit; 10x the free-fall "
        "speed of the paper's tallest column)", 0.0, 1e12);
  s.num("run/max_energy_gain", 1.0,
        "E_d below -this x E_p(0) at a series row (the grains and fluid gained more than this fraction of "
        "the released column's potential energy) stops the run as a blow-up, exit 1 (0: no limit)",
        0.0, 1e12);
  s.num("run/max_overlap", 0.5,
        "an interpenetration deeper than this fraction of the smallest disk diameter, measured from the "
        "positions, stops the run as a blow-up, exit 1 (0: no limit)", 0.0, 1e6);
  s.num("run/overlap_report", 0.01,
        "an interpenetration deeper than this fraction of the smallest disk diameter, measured from the "
        "positions, is reported at the end: a warning naming the step, the time and the contact, and "
        "summary overlap.* (0: never)", 0.0, 1e6);
  s.num("run/max_wall_time", 0.0, "stop with a checkpoint after this many wall seconds, 0 for no limit",
        0.0, 1e9);
}

void physics_schema(Schema& s) {
  s.section("physics", "gravity and materials");
  s.array("physics/gravity", "[0.0, -9.81]", "gravity vector (m/s^2)", 2);
  s.num("physics/density", 1840.0, "grain density (kg/m^3)", 1e-6, 1e6);
  s.num("physics/friction_grain", 0.9, "grain-grain Coulomb friction coefficient mu_g", 0.0, 100.0);
  s.num("physics/friction_wall", 0.3, "grain-wall Coulomb friction coefficient mu_w", 0.0, 100.0);

}

// The scene and its kinds (after the nscd keys of src/sim/nscd_keys.cpp), with the bodies
// and walls of the bodies scene.
void scene_schema(Schema& s) {
  s.section("scene", "what is simulated");
  s.text("scene/kind", "column", "column: the paper's collapse (immersed when the deck has a fluid section); "
                                 "bodies: explicit bodies and walls; fluid: a fluid-only case (fluid/case)",
         {"column", "bodies", "fluid"});

  s.section("scene/bodies", "explicit bodies (kind: bodies), one named entry each", true);
  s.section("scene/bodies/*", "a line of disks (a grain) or a stack of them");
  s.array("scene/bodies/*/position", "!", "centre of the first body (m)", 2);
  s.num("scene/bodies/*/angle", 0.0, "orientation of the line of disks (degrees)", -1e4, 1e4);
  s.integer("scene/bodies/*/disks", 1, "disks in the line", 1, 1000);
  s.num("scene/bodies/*/radius", 1.075e-3, "disk radius (m)", 1e-9, 1e3);
  s.array("scene/bodies/*/velocity", "[0.0, 0.0]", "initial velocity (m/s)", 2);
  s.num("scene/bodies/*/omega", 0.0, "initial angular velocity (rad/s)", -1e6, 1e6);
  s.flag("scene/bodies/*/fixed", false, "never moves");
  s.flag("scene/bodies/*/frozen_rotation", false, "translates only");
  s.integer("scene/bodies/*/count", 1, "copies, each shifted by pitch (a stack)", 1, 10000000);
  s.array("scene/bodies/*/pitch", "[0.0, 0.0]", "shift between copies (m)", 2);

  s.section("scene/walls", "fixed segments (kind: bodies)", true);
  s.section("scene/walls/*", "one segment");
  s.array("scene/walls/*/a", "!", "first end point (m)", 2);
  s.array("scene/walls/*/b", "!", "second end point (m)", 2);
  s.num("scene/walls/*/remove_at", -1.0, "time at which the segment is removed, -1 for never (s)", -1.0, 1e9);
}

}  // namespace

[[maybe_unused]] const bool run_registered = register_schema(0, run_schema);
[[maybe_unused]] const bool physics_registered = register_schema(1, physics_schema);
[[maybe_unused]] const bool scene_registered = register_schema(3, scene_schema);

}  // namespace talus

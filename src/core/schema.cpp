// The run, physics and scene parts of the deck schema (the nscd keys: src/sim/nscd_keys.cpp).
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

// The scene and its kinds (after the nscd keys of src/sim/nscd_keys.cpp).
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

  s.section("column", "the column of elongated grains (kind: column)");
  s.num("column/width", 0.29, "initial column width L0 (m)", 1e-4, 100.0);
  s.num("column/aspect_ratio", 1.0, "initial aspect ratio H0/L0", 0.01, 100.0);
  s.num("column/disk_diameter", 2.15e-3, "disk diameter d (m)", 1e-6, 1.0);
  s.num("column/polydispersity", 0.05, "disk diameters drawn in [d, (1 + p) d]", 0.0, 1.0);
  s.num("column/four_disk_fraction", 0.21, "fraction of 4-disk grains (others have 3)", 0.0, 1.0);
  s.text("column/orientation", "random", "initial grain orientation: random in [0, 360) or theta0",
         {"random", "oriented"});
  s.num("column/theta0", 0.0, "main initial orientation for 'oriented' (degrees)", -90.0, 90.0);
  s.num("column/theta_spread", 0.0, "uniform spread around theta0 (degrees)", 0.0, 180.0);
  s.num("column/floor_length", 0.0, "floor length to the right of the gate, 0 for automatic (m)", 0.0, 1e3);
  s.flag("column/open_end", false,
         "no wall at the floor's far end after the release: grains that run off it fall and are removed once "
         "their centre is two grain lengths below the floor (summary removal.*: count, mass, energy kept in "
         "the balance); dry columns only");
  s.num("column/preparation_friction", 0.0,
        "grain-grain and grain-wall friction while the sample is made (deposit and settling); 0 packs "
        "densely (porosity ~0.24, as the paper's samples); the collapse uses physics/friction_*",
        0.0, 10.0);
  s.text("column/preparation_solver", "legacy",
         "NSCD settings while the sample is made: legacy (one colour order, a check every iteration, fresh "
         "colourings, no splits: the samples of the paper's porosity and a brick wall that stands) or nscd "
         "(the deck's nscd section)", {"legacy", "nscd"});
  s.num("column/preparation_dt", 0.0,
        "time step while the sample is made (0: nscd/dt); sub-steps still bound each move, so a larger "
        "step costs accuracy only where grains are slow (s)", 0.0, 1.0);
  s.num("column/preparation_substep_fraction", 0.0,
        "sub-step fraction while the sample is made (0: nscd/substep_fraction); the alert distance grows "
        "with it (preparation_alert)", 0.0, 1.0);
  s.num("column/preparation_alert", 0.0,
        "alert distance while the sample is made, fraction of the smallest radius (0: nscd/alert, or "
        "2.5 x preparation_substep_fraction when that is larger)", 0.0, 10.0);
  s.num("column/preparation_tol", 0.0, "nscd/tol while the sample is made (0: nscd/tol) (m)", 0.0, 1.0);
  s.num("column/preparation_damping", 0.0,
        "damping while the sample is made (1/s; 0: none): after each solve, v and omega of every grain "
        "pressed by a contact scaled by 1 / (1 + c dt) (free or only near grains are not); stops tall "
        "packings ringing; the collapse is undamped",
        0.0, 1e4);
  s.num("column/layer_height", 0.0,
        "the sample made in layers about this high (m; 0: the whole column at once): each layer's grains "
        "go through the three stages on the settled ones, of which all but the top layers_free are held "
        "fixed, so a stage solves a few layers whatever the column's height; then the whole column settles "
        "freely (layer_final_settle)", 0.0, 1e3);
  s.integer("column/layers_free", 1,
            "with layer_height: the settled layers left free under a new one (the others are held fixed)", 0, 1000);
  s.num("column/layer_final_settle", 0.2,
        "with layer_height: the longest free settling of the whole column, none held fixed, after its last "
        "layer's stages (s)", 0.0, 1e3);
  s.text("column/layer_carry", "final",
         "with layer_height: which rebuilds start from the contact forces carried by grain: final (the whole "
         "column's freeing, each force times the growth of the mass above it) or all (every layer's too: a "
         "quieter release of a tall column, a looser packing; docs/numerics.md, \"In layers\")",
         {"final", "all"});
  s.num("column/layer_final_tol", 1e-8,
        "with layer_height: nscd/tol of the whole column's free settling (m; 0: the preparation's); the "
        "legacy check every iteration stops early in a tall column, which then creeps into itself "
        "(docs/numerics.md, \"In layers\")", 0.0, 1.0);
  s.num("column/settle_ke", 1e-5, "a settling stage ends when E_k/(M g d) is below this", 1e-14, 1.0);
  s.num("column/settle_max_time", 2.0, "longest time of one settling stage (s)", 1e-3, 1e3);
  s.num("column/settle_drop", 0.0,
        "a settling stage also ends once the grains' mean height moved less than this fraction of d over "
        "settle_window while E_k/(M g d) < 1e-2 (the packing no longer changes; what is left of E_k is the "
        "solver's jitter); 0: E_k criterion only", 0.0, 1.0);
  s.num("column/settle_window", 0.1, "time over which settle_drop is measured (s)", 1e-3, 10.0);
  s.num("column/rest_ke", 1e-5, "the collapse ends when E_k/(M g d) is below this (after t > tau)",
        1e-14, 1.0);
  s.num("column/max_time", 10.0, "longest collapse time after release (s)", 1e-3, 1e4);
  s.text("column/sample_dir", "out/samples", "folder of saved samples reused by identical requests");
  s.flag("column/reuse_sample", true, "reuse a saved sample with the same parameters and seed");
  s.integer("column/profile_bins", 64, "bins of the deposit profile h(x)", 4, 100000);
  s.integer("column/fabric_bins", 36, "bins of the orientation histogram P(theta) on [-90, 90]", 4, 3600);
}

// Momentum moves every body between checks, so an active set would sweep them all.
void check_solver(const Deck& deck) {
  if (deck.text("nscd/acceleration") != "none" && deck.flag("nscd/active_set"))
    throw DeckError("deck " + deck.file + ": key 'nscd/acceleration': " + deck.text("nscd/acceleration") +
                    " does not combine with nscd/active_set: true (set one of them off)");
}

}  // namespace

[[maybe_unused]] const bool solver_checked = register_deck_check("*", check_solver);
[[maybe_unused]] const bool run_registered = register_schema(0, run_schema);
[[maybe_unused]] const bool physics_registered = register_schema(1, physics_schema);
[[maybe_unused]] const bool scene_registered = register_schema(3, scene_schema);

}  // namespace talus

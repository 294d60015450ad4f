// The column scene's deck keys (kind: column), registered by the scene itself.
#include "core/deck.hpp"

namespace talus {

namespace {

void column_schema(Schema& s) {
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

}  // namespace

// After the scene's keys (core/schema.cpp, 3), before the fluid's (5).
[[maybe_unused]] const bool column_registered = register_schema(4, column_schema);

}  // namespace talus

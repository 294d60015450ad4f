// scene/kind: column — its deck checks and where a run starts (run_column, in stages.cpp,
// runs it: deposit artificial disks -> replace by grains -> settle (rotation frozen) ->
// settle (free) -> release the gate -> collapse until rest). Samples are saved and reused,
// so dry and immersed runs start from identical columns.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "core/sections.hpp"
#include "scenes/column/column.hpp"
#include "scenes/scenes.hpp"

namespace talus {

namespace {

// An immersed column: the tank holds the column and its floor, one fluid step per k grain steps.
// The tank's top is at least 1.2 H0: a settled column stands up to 5 % above its target
// height (tiny_immersed: 0.0315 m for 0.03), and grains outside the mesh feel no fluid.
void check_immersed_column(const Deck& deck) {
  if (!deck.has("fluid")) return;
  auto bad = [&](const std::string& key, const std::string& why) {
    throw DeckError("deck " + deck.file + ": key '" + key + "': " + why);
  };
  if (deck.text("fluid/case") != "none") bad("fluid/case", "an immersed column needs case 'none'");
  if (deck.text("fluid/mesh/type") != "rectangle") bad("fluid/mesh/type", "an immersed column needs a rectangle tank");
  if (deck.flag("column/open_end")) bad("column/open_end", "grains leaving the tank are removed in dry columns only");
  if (deck.flag("fluid/steady")) bad("fluid/steady", "an immersed column is time dependent");
  if (deck.num("physics/density") <= deck.num("fluid/density"))
    bad("fluid/density", "must be below physics/density (grains that do not sink make no column)");
  if (deck.num("fluid/dt") < deck.num("nscd/dt") * (1 - 1e-9))
    bad("fluid/dt", "must be at least nscd/dt (one fluid step per k grain steps)");
  const double floor_end = column_floor_end(deck);
  const double top = 1.2 * deck.num("column/aspect_ratio") * deck.num("column/width");
  auto o = deck.array("fluid/mesh/origin"), s = deck.array("fluid/mesh/size");
  if (o[0] > 1e-12 || o[1] > 1e-12) bad("fluid/mesh/origin", "the tank must start at or left of and below the left wall's foot [0, 0]");
  if (o[0] + s[0] < floor_end * (1 - 1e-9))
    bad("fluid/mesh/size", "the tank is too short: it must reach the floor's end, x = " + std::to_string(floor_end) + " m");
  if (o[1] + s[1] < top * (1 - 1e-9))
    bad("fluid/mesh/size", "the tank is too low: its top must be at least 1.2 H0 = " + std::to_string(top) + " m");
}
// A column a grain could not stand in, a floor shorter than a grain, or more grains than a
// run can hold: answered before anything is allocated. The count estimate: L0 H0 (1 - 0.25)
// over a grain's area (3.2 disks of pi d^2 / 4 on average).
void check_column_size(const Deck& deck) {
  auto bad = [&](const std::string& key, const std::string& why) {
    throw DeckError("deck " + deck.file + ": key '" + key + "': " + why);
  };
  auto g = [](double x) {
    char b[32];
    std::snprintf(b, sizeof b, "%.4g", x);
    return std::string(b);
  };
  const double L0 = deck.num("column/width"), a = deck.num("column/aspect_ratio");
  const double d = deck.num("column/disk_diameter"), p = deck.num("column/polydispersity");
  const double longest = (deck.num("column/four_disk_fraction") > 0 ? 4 : 3) * d * (1 + p);
  if (L0 < longest)
    bad("column/width", g(L0) + " m is narrower than a grain (up to " + g(longest) +
                            " m long): no column can stand in it");
  const double fl = deck.num("column/floor_length");
  if (fl > 0 && fl < longest)
    bad("column/floor_length", g(fl) + " m is shorter than a grain (" + g(longest) + " m)");
  const double grains = L0 * a * L0 * 0.75 / (3.2 * M_PI * d * d / 4);
  constexpr double kMaxGrains = 2e7;  // the paper's largest column has 89,000
  if (grains > kMaxGrains)
    bad("column/aspect_ratio", "about " + g(grains) + " grains (column/width " + g(L0) +
                                   " m, H0/L0 " + g(a) + "): more than the " +
                                   g(kMaxGrains) + " a run can hold");
}
[[maybe_unused]] const bool sized = register_deck_check("column", check_column_size);
[[maybe_unused]] const bool registered = register_deck_check("column", check_immersed_column);
[[maybe_unused]] const bool unread = register_unread_sections("column", {"scene/bodies", "scene/walls"});

}  // namespace

// Where the run starts: a checkpoint (--restart), the cached sample (column/reuse_sample)
// ready for the release, or a fresh deposit. True when a checkpoint was resumed.
bool start_column(ColumnRun& run, bool restart) {
  Simulation& sim = run.sim;
  const Deck& deck = sim.deck;
  Output& out = sim.out;
  bool resumed = false;
  const bool have_sample = deck.flag("column/reuse_sample") && std::filesystem::exists(run.sample_path);
  if (restart) {
    // The body set differs between stages: rebuild the right one, then load the state.
    run.col.wall_top = 0;
    auto lattice = lattice_of_disks(deck, run.col);
    sim.engine.build(lattice, box(run.col));
    resumed = sim.restore();
    sim.stage_marks.resize(std::max<size_t>(sim.stage_marks.size(), kStageMarks), 0.0);  // older checkpoints hold fewer
    if (!resumed) out.log("no checkpoint in " + out.dir() + "; starting afresh");
  }
  if (!resumed && have_sample) {
    auto grains = load_sample(run.sample_path, deck.num("physics/density"));
    lattice_of_disks(deck, run.col);
    sim.engine.build(grains, box(run.col));
    sim.stage = kCollapse;
    out.log("reusing sample " + run.sample_path);
    if (!load_sample_state(run.sample_path, sim.engine))
      out.log("the sample holds positions only (made by a talus before 2026-12-16): released from rest, so this "
              "run differs from one that makes the sample; remove the file to make it again");
  } else if (!resumed) {
    if (deck.flag("column/reuse_sample")) out.log("making the sample (it will be cached as " + run.sample_path + ")");
    auto lattice = lattice_of_disks(deck, run.col);  // sets the wall height: before box()
    sim.engine.build(lattice, box(run.col));
    sim.stage = kDeposit;
    sim.stage_marks[kStageStart] = 0;
    sim.start();
  }
  return resumed;
}

// Samples are made with their own friction (dense packing), and may be made with their own
// sub-steps, alert distance and tolerance: the collapse's come back at the release.
void use_preparation_settings(ColumnRun& run) {
  Simulation& sim = run.sim;
  const Deck& deck = sim.deck;
  const double mu_prep = deck.num("column/preparation_friction");
  sim.engine.set_friction(mu_prep, mu_prep);
  run.collapse_settings = sim.engine.settings;
  run.collapse_dt = sim.dt;
  if (deck.num("column/preparation_dt") > 0) sim.dt = deck.num("column/preparation_dt");
  auto& es = sim.engine.settings;
  const double f = deck.num("column/preparation_substep_fraction"), al = deck.num("column/preparation_alert");
  const double tp = deck.num("column/preparation_tol");
  if (f > 0) es.substep_fraction = f;
  if (al > 0) es.alert = al;
  else if (f > 0) es.alert = std::max(es.alert, 2.5 * f);
  if (tp > 0) es.tol = tp;
  es.damping = deck.num("column/preparation_damping");
  es.sleep_speed = 0;  // the sample does not depend on the collapse's sleep settings (its key lacks them)
  if (deck.text("column/preparation_solver") == "legacy") {
    // Measured: every option of the fast-flow solver, each alone, loosened the oriented
    // sample (porosity 0.199 -> 0.205-0.213) and let its brick wall fall (docs/validation.md).
    es.legacy();
  }
}

}  // namespace talus

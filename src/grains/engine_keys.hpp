#pragma once
// The nscd/* deck keys and the EngineSettings member each one sets, listed once: bind_nscd
// calls b.num / integer / flag / text / choice(key, member, doc, ...) for each, so the
// schema and deck reading (src/sim/nscd_keys.cpp) and a benchmark window's text
// (grains/window.hpp) go through the same list. No dependency beyond the engine.
#include "grains/engine.hpp"

namespace talus {

template <class Bind>
void bind_nscd(Bind& b, EngineSettings& s) {
  b.text("nscd/solver", s.solver,
         "contact solver: coloured nonlinear Gauss-Seidel or relaxed Jacobi",
         {"gauss_seidel", "jacobi"});
  b.num("nscd/tol", s.tol, "convergence: change of the velocity correction times dt, a length (m)",
        1e-16, 1.0);
  b.integer("nscd/max_iterations", s.max_iterations, "iteration cap per step", 1, 100000000);
  b.num("nscd/jacobi_relaxation", s.relaxation, "relaxation of the Jacobi variant", 1e-3, 1.0);
  b.num("nscd/omega", s.omega,
        "over-relaxation of the coloured Gauss-Seidel (1: none); the relaxed impulse is projected "
        "back "
        "onto the Coulomb cone, and a growing change falls back to 1 for the rest of the step",
        0.05, 1.95);
  b.flag("nscd/alternate_order", s.alternate_order,
         "Gauss-Seidel: sweep the colours in reverse order every other iteration");
  b.integer("nscd/alternate_after", s.alternate_after,
            "alternate only once this many iterations of the step did not converge (easy steps "
            "keep one order: "
            "at rest, alternating slows the convergence)",
            0, 100000000);
  b.integer("nscd/check_every", s.check_every,
            "iterations between two convergence checks (one reduction each)", 1, 100000);
  b.flag("nscd/active_set", s.active_set,
         "Gauss-Seidel: sweep only contacts one of whose bodies moved in the last iteration; "
         "convergence "
         "is accepted only after a full confirming sweep");
  b.num("nscd/active_fraction", s.active_fraction,
        "active set: a body moved when a contact changed its velocity by more than this fraction "
        "of tol/dt",
        0.0, 1.0);
  b.flag(
      "nscd/stagnation_exit", s.stagnation_exit,
      "stop a solve early when the measured rate of change cannot reach tol within max_iterations "
      "(the step is then split, or accepted and counted)");
  b.flag("nscd/cycle_exit", s.cycle_exit,
         "stop a solve as soon as its measured change repeats exactly (Gauss-Seidel locked in a "
         "cycle, which "
         "no further iteration breaks; the step is then split, or accepted and counted in "
         "nscd.cycles)");
  b.integer("nscd/plateau_window", s.plateau_window,
            "stop a solve whose measured change has not halved in this many iterations (0: off; "
            "Gauss-Seidel "
            "wandering on a plateau, which no further iteration helps; the step is then split, or "
            "accepted and "
            "counted in nscd.plateaus)",
            0, 1000000);
  b.num("nscd/sleep_speed", s.sleep_speed,
        "sleeping bodies: a body whose every point is slower than this times sqrt(|g| d) (d: the "
        "smallest "
        "disk's diameter) for nscd/sleep_steps steps in a row, pressed by a contact, after a "
        "converged solve, "
        "is static (out of the contact problem, its contacts held) until an awake partner moves "
        "faster than "
        "twice this or presses it harder than before (the sub-step is then solved again with it "
        "awake), or a "
        "wall, the friction or gravity changes (0: off; the column's preparation never sleeps; "
        "docs/numerics.md)",
        0.0, 1.0);
  b.integer("nscd/sleep_steps", s.sleep_steps,
            "sleeping bodies: steps in a row below nscd/sleep_speed before a body sleeps", 1,
            1000000);
  b.flag("nscd/fused_sweep", s.fused_sweep,
         "Gauss-Seidel without active set, on more than one host thread: run the iterations "
         "between two checks "
         "in one launch (one team, a barrier between colours) instead of one launch per colour; "
         "same result; "
         "1.2x faster on the small decks on 2 idle cores, 0.95x when the second core is slowed by "
         "other work. "
         "A launch far slower than its work (spinning barriers when the cores are shared) turns it "
         "off for a "
         "while, longer after each stall (nscd.fused_stalls in summary.json)");
  b.flag("nscd/incremental_colours", s.incremental_colours,
         "Gauss-Seidel: contacts that persist from the last step keep their colour and only new "
         "contacts "
         "are coloured (a fresh colouring when the count grows by a quarter); the colouring is "
         "checkpointed");
  b.num(
      "nscd/band_height", s.band_height,
      "Gauss-Seidel: sweep the contacts by horizontal bands of this height (m), from the lowest up "
      "(reversed with the colour order), each band by colours: an order along gravity; measured "
      "0.67x the iterations at a = 4 but 1.6x at a = 8 (docs/performance.md; 0: by colours alone)",
      0.0, 1e3);
  b.choice("nscd/acceleration", s.nesterov, "none", "nesterov",
           "Nesterov momentum on the iterates between two convergence checks, restarted when the "
           "measured "
           "change grows (not with the active set, which it would defeat: the deck is refused)");
  b.integer("nscd/tail_after", s.tail_after,
            "Gauss-Seidel: once a solve's measured change has not halved in this many iterations, "
            "sweep only "
            "the contacts of bodies that still move (the active set, nscd/active_fraction) for the "
            "rest of it, "
            "with a full confirming sweep before acceptance (0: off; below nscd/plateau_window to "
            "act); a "
            "stalled solve is held by a few bodies: 1.2-1.9x on the tall column's flow "
            "(docs/performance.md)",
            0, 1000000);
  b.integer("nscd/max_splits", s.max_splits,
            "a solve that does not converge is redone as two sub-steps of dt/2 and tol/2, at most "
            "this many "
            "levels deep; past that it is accepted and counted (summary: nscd.unconverged_steps)",
            0, 20);
  b.flag("nscd/warm_start", s.warm_start,
         "start each step from the previous impulses (matched by contact key)");
  b.num("nscd/alert", s.alert, "alert distance as a fraction of the smallest disk radius", 0.0,
        10.0);
  b.num("nscd/skin", s.skin,
        "neighbour-list skin, fraction of the smallest radius: candidate pairs are found again "
        "only once "
        "a disk moved half of it (0: full detection every sub-step; the contacts are the same "
        "either way)",
        0.0, 10.0);
  b.num("nscd/overlap_projection", s.overlap_projection,
        "Gauss-Seidel: after each position update, contacts predicted deeper than this fraction of "
        "the "
        "smallest diameter are pushed back to it by shifting the grains (velocities untouched, so "
        "no kinetic "
        "energy is injected; summary: nscd.projected_contacts); 0 for off, as in the paper",
        0.0, 0.5);
  b.integer("nscd/projection_sweeps", s.projection_sweeps,
            "most Gauss-Seidel sweeps of one overlap projection (it stops once no contact is "
            "deeper than the "
            "allowance by a tenth of it; a tall pile settling under gravity needs hundreds)",
            1, 100000);
  b.num("nscd/substep_fraction", s.substep_fraction,
        "sub-step when the fastest grain would move more than this fraction of the smallest radius",
        1e-3, 1.0);
  b.integer("nscd/max_substeps", s.max_substeps, "most sub-steps in one step", 1, 100000);
}

}  // namespace talus

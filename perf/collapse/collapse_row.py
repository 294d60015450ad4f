#!/usr/bin/env python3
"""One CSV row of the collapse benchmark from a restarted window run.

usage: collapse_row.py [--header] RUN_DIR DECK_NAME VARIANT THREADS "SETS"
Reads RUN_DIR/summary.json (timers of this invocation), RUN_DIR/series.csv (one row per
step in the window) and RUN_DIR/deck.yaml (the time step and the iteration cap).
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
import talus_read  # noqa: E402

import yaml

COLS = ["deck", "variant", "threads", "grains", "contacts", "steps", "it_mean", "it_median", "it_p95",
        "it_per_substep", "capped_fraction", "splits", "unconverged", "worst_error", "ms_per_step",
        "us_per_grain_step", "sweep_updates_per_s", "wall_s_per_sim_s", "max_overlap_m", "max_overlap_over_d",
        "state_hash", "sets"]


def percentile(xs, p):
    xs = sorted(xs)
    if not xs:
        return 0.0
    k = (len(xs) - 1) * p
    lo = int(k)
    hi = min(lo + 1, len(xs) - 1)
    return xs[lo] + (xs[hi] - xs[lo]) * (k - lo)


def main(argv):
    header = argv and argv[0] == "--header"
    if header:
        argv = argv[1:]
        print(",".join(COLS))
    run, deck, variant, threads, sets = argv
    sm = talus_read.read_summary(f"{run}/summary.json")
    with open(f"{run}/deck.yaml") as f:
        dk = yaml.safe_load(f)["talus"]
    dt = float(dk["nscd"]["dt"])
    d = float(dk["column"]["disk_diameter"])
    rows = talus_read.read_rows(f"{run}/series.csv")
    steps = int(sm["run.steps_this_invocation"])
    # The window's rows: the last `steps` step numbers (series_every = 1 in the window).
    last_step = int(float(rows[-1]["step"]))
    win = [r for r in rows if int(float(r["step"])) > last_step - steps]
    seen, uniq = set(), []
    for r in win:
        s = int(float(r["step"]))
        if s not in seen:
            seen.add(s)
            uniq.append(r)
    it = [float(r["iterations"]) for r in uniq]
    sub = [float(r["substeps"]) for r in uniq]
    spl = sum(float(r["splits"]) for r in uniq)
    unc = sum(float(r["unconverged"]) for r in uniq)
    solves = sum(sub) + spl
    wall = float(sm["run.stepping_seconds"])
    sweep = float(sm["nscd.sweep_seconds"])
    grains = float(sm["grains"])
    ms = 1e3 * wall / max(steps, 1)
    vals = [deck, variant, threads, int(grains), int(sum(float(r["contacts"]) for r in uniq) / max(len(uniq), 1)),
            steps, sum(it) / max(len(it), 1), percentile(it, 0.5), percentile(it, 0.95), sum(it) / max(solves, 1),
            (spl + unc) / max(solves, 1), int(spl), int(unc), max([float(r["error"]) for r in uniq if float(r["unconverged"]) > 0] or [0.0]), ms,
            1e3 * ms / grains, float(sm["nscd.contact_updates"]) / sweep if sweep > 0 else 0.0,
            wall / (steps * dt), max(float(r["overlap"]) for r in uniq), max(float(r["overlap"]) for r in uniq) / d,
            sm["state_hash"], sets.replace(",", ";")]
    out = []
    for v in vals:
        out.append(f"{v:.6g}" if isinstance(v, float) else str(v))
    print(",".join(out))


if __name__ == "__main__":
    main(sys.argv[1:])

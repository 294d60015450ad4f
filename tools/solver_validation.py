#!/usr/bin/env python3
"""Table of tools/solver_validation.sh: per aspect ratio and solver, the mean and the
seed-to-seed standard deviation of runout, Hf/H0 and t_r/tau; the difference of the means
against the reference's spread.  usage: solver_validation.py OUT_DIR [REFERENCE CANDIDATE]
(legacy and default unless named)"""
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import talus_read  # noqa: E402

KEYS = [("collapse.runout", "(Lf-L0)/L0"), ("collapse.Hf_over_H0", "Hf/H0"), ("collapse.t_r_over_tau", "t_r/tau")]


def main(out, ref="legacy", cand="default"):
    print(f"| a | quantity | {ref} (seeds 1-3) | {cand} (seeds 1-3) | difference of means / {ref} std |")
    print("|---|---|---|---|---|")
    for a in (1, 4):
        runs = {}
        for solver in (ref, cand):
            runs[solver] = [talus_read.read_summary(f"{out}/a{a}_s{s}_{solver}/summary.json") for s in (1, 2, 3)
                            if os.path.exists(f"{out}/a{a}_s{s}_{solver}/summary.json")]
            runs[solver] = [r for r in runs[solver] if "collapse.runout" in r]  # finished runs only
        if min(len(r) for r in runs.values()) < 2:
            print(f"| {a} | (fewer than 2 seeds finished) | | | |")
            continue
        for key, label in KEYS:
            cells = []
            stats = {}
            for solver in (ref, cand):
                xs = [r[key] for r in runs[solver]]
                stats[solver] = (statistics.mean(xs), statistics.stdev(xs))
                cells.append(f"{stats[solver][0]:.3f} +/- {stats[solver][1]:.3f} ({', '.join(f'{x:.3f}' for x in xs)})")
            ratio = abs(stats[cand][0] - stats[ref][0]) / max(stats[ref][1], 1e-12)
            print(f"| {a} | {label} | {cells[0]} | {cells[1]} | {ratio:.2f} |")
        # The collapse's own wall: a run that made its sample would count the preparation too.
        w = {s: sum(r["collapse.stepping_seconds"] for r in runs[s]) for s in runs}
        it = {s: statistics.mean(r["nscd.mean_iterations"] for r in runs[s]) for s in runs}
        print(f"| {a} | collapse wall (s, 3 runs) / iterations per sub-step | {w[ref]:.0f} / {it[ref]:.1f} | "
              f"{w[cand]:.0f} / {it[cand]:.1f} | {w[ref] / w[cand]:.2f}x faster |")


if __name__ == "__main__":
    main(*sys.argv[1:])

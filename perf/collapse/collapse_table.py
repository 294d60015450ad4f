#!/usr/bin/env python3
"""The collapse benchmark as a markdown table: per variant and thread count, the median
over the repeated rows of ms per step, and the iteration figures (the same in every repeat:
the solver is deterministic).  usage: collapse_table.py collapse.csv"""
import os
import statistics
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
import talus_read  # noqa: E402


def medians(rows):
    groups = {}
    for r in rows:
        groups.setdefault((r["deck"], r["variant"], int(r["threads"])), []).append(r)
    return groups


def main(src):
    rows = talus_read.read_rows(src)
    g = medians(rows)
    base = {(d, t): statistics.median(float(r["ms_per_step"]) for r in rs)
            for (d, v, t), rs in g.items() if v == "baseline"}
    print("| deck | variant | threads | runs | ms/step (median) | vs baseline | it/step mean | median | p95 | "
          "it/sub-step | at cap | us/grain-step | sweep M updates/s | wall s / sim s | max overlap / d |")
    print("|" + "---|" * 15)
    for (d, v, t), rs in g.items():
        ms = statistics.median(float(r["ms_per_step"]) for r in rs)
        r = rs[0]
        up = statistics.median(float(x["sweep_updates_per_s"]) for x in rs) / 1e6
        ws = statistics.median(float(x["wall_s_per_sim_s"]) for x in rs)
        gr = float(r["grains"])
        print(f"| {d} | {v} | {t} | {len(rs)} | {ms:.1f} | {base.get((d, t), ms) / ms:.2f}x | "
              f"{float(r['it_mean']):.1f} | {float(r['it_median']):.0f} | {float(r['it_p95']):.0f} | "
              f"{float(r['it_per_substep']):.1f} | {100 * float(r['capped_fraction']):.1f} % | {1e3 * ms / gr:.1f} | "
              f"{up:.1f} | {ws:.0f} | {float(r['max_overlap_over_d']):.4f} |")


if __name__ == "__main__":
    main(sys.argv[1])

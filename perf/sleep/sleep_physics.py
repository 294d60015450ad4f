#!/usr/bin/env python3
"""The physics of sleeping runs (perf/sleep/run_sleep.sh CSVs) against the same decks run by a
study with the default settings (its runs.csv): per aspect ratio and variant, each measure's
values over the seeds, their mean, and whether they stay inside the default seeds' range.

usage: sleep_physics.py RUNS_CSV SLEEP_CSV [SLEEP_CSV ...]
"""
import csv
import re
import statistics
import sys

MEASURES = [("runout", "runout"), ("Hf/H0", "Hf_H0"), ("t_r/tau", "t_r_tau"), ("t_f/tau", "t_f_tau")]


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    ref = {}
    for r in csv.DictReader(open(sys.argv[1])):
        if r["status"] == "done":
            ref[r["run"].split("/")[-1]] = r  # e.g. dry_a2_s1
    runs = {}
    for path in sys.argv[2:]:
        for r in csv.DictReader(open(path)):
            m = re.match(r"(dry|immersed)_a([0-9.]+)_s(\d+)$", r["deck"])
            if not m:
                continue
            runs.setdefault((m.group(1), float(m.group(2)), r["variant"]), []).append((int(m.group(3)), r))
    print("| condition, a | variant | measure | default (seeds) | variant (same seeds) | variant mean - default mean | inside the default's range |")
    print("|---|---|---|---|---|---|---|")
    for (cond, a, variant), rows in sorted(runs.items()):
        rows.sort()
        base = [ref.get(r["deck"]) for _, r in rows]
        if any(b is None for b in base):
            continue
        for name, key in MEASURES:
            d = [float(b[key]) for b in base]
            v = [float(r[key]) for _, r in rows]
            inside = sum(min(d) <= x <= max(d) for x in v)
            print(f"| {cond}, {a:g} | {variant} | {name} | {', '.join(f'{x:.3f}' for x in d)} | "
                  f"{', '.join(f'{x:.3f}' for x in v)} | {statistics.mean(v) - statistics.mean(d):+.3f} | "
                  f"{inside} of {len(v)} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())

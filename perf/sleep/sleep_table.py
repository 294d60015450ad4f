#!/usr/bin/env python3
"""Rows of perf/sleep/run_sleep.sh: each run's physics and the wall of its collapse windows.

The windows come from the progress lines of the run's log ("collapse  t = T / ... wall W s"),
in units of tau = sqrt(H0 / g) after the release: the fast flow [0.5, 1.5] tau and the late
deposition [2.5 tau, end]. Prints a table with each variant's ratio to the deck's default.
"""
import argparse
import csv
import json
import math
import re
import sys

FAST = (0.5, 1.5)
LATE = 2.5


def flat(d, p=""):
    for k, v in d.items():
        if isinstance(v, dict):
            yield from flat(v, p + k + ".")
        else:
            yield p + k, v


def progress(log):
    """(release time, [(t, wall)]) of the collapse from a run's log."""
    release, rows = None, []
    for line in open(log):
        m = re.match(r"release at t = ([0-9.eE+-]+) s", line)
        if m:
            release = float(m.group(1))
        m = re.match(r"collapse\s+t = ([0-9.eE+-]+) /.* wall ([0-9.eE+-]+) s", line)
        if m:
            rows.append((float(m.group(1)), float(m.group(2))))
    return release, rows


def wall_at(rows, t):
    """The wall when the run reached t (linear between progress lines)."""
    for (t0, w0), (t1, w1) in zip(rows, rows[1:]):
        if t0 <= t <= t1:
            return w0 + (w1 - w0) * (t - t0) / (t1 - t0) if t1 > t0 else w1
    return rows[-1][1] if rows and t > rows[-1][0] else float("nan")


def row(out, log, deck, variant, threads):
    s = dict(flat(json.load(open(out + "/summary.json"))))
    release, rows = progress(log)
    tau = math.sqrt(s["column.H0"] / 9.81)
    if release is None or len(rows) < 2:
        raise SystemExit(f"sleep_table: no collapse progress in {log}")
    fast = wall_at(rows, release + FAST[1] * tau) - wall_at(rows, release + FAST[0] * tau)
    late = rows[-1][1] - wall_at(rows, release + LATE * tau)
    return {
        "deck": deck, "variant": variant, "threads": threads,
        "grains": s.get("grains"), "runout": s.get("collapse.runout"), "Hf_H0": s.get("collapse.Hf_over_H0"),
        "t_r_tau": s.get("collapse.t_r_over_tau"), "t_f_tau": s.get("collapse.t_f_over_tau"),
        "collapse_s": s.get("collapse.stepping_seconds"), "fast_s": fast, "late_s": late,
        "end_tau": (rows[-1][0] - release) / tau, "iterations": s.get("nscd.total_iterations"),
        "slept": s.get("nscd.slept", 0), "woke": s.get("nscd.woke", 0), "resolves": s.get("nscd.sleep_resolves", 0),
        "most_asleep": s.get("nscd.most_asleep", 0), "max_overlap": s.get("nscd.max_overlap"),
        "state_hash": s.get("state_hash"),
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("jobs")
    ap.add_argument("work")
    ap.add_argument("--csv", required=True)
    ap.add_argument("--threads", default="2")
    a = ap.parse_args()
    rows = []
    for line in open(a.jobs):
        deck, name, variant = line.rstrip("\n").split("|")[:3]
        out = f"{a.work}/{name}/{variant}-t{a.threads}"
        rows.append(row(out, out + ".log", name, variant, a.threads))
    with open(a.csv + ".tmp", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    import os
    os.replace(a.csv + ".tmp", a.csv)
    base = {r["deck"]: r for r in rows if r["variant"] == "default"}
    print("| run | variant | runout | Hf/H0 | t_r/tau | t_f/tau | collapse s | fast-flow s | late s | most asleep | re-solves |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        b = base.get(r["deck"])
        ratio = lambda k: f" ({b[k] / r[k]:.2f}x)" if b and r is not b and r[k] > 0 else ""
        print(f"| {r['deck']} | {r['variant']} | {r['runout']:.3f} | {r['Hf_H0']:.3f} | {r['t_r_tau']:.2f} | "
              f"{r['t_f_tau']:.2f} | {r['collapse_s']:.1f}{ratio('collapse_s')} | {r['fast_s']:.1f}{ratio('fast_s')} | "
              f"{r['late_s']:.1f}{ratio('late_s')} | {r['most_asleep']} | {r['resolves']} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())

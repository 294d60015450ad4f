#!/usr/bin/python3
"""Keep a study's results in the repository: its table, figures and claims, every run's
summary.json, and the series.csv of the runs the series figures draw (Figs. 5, 11, 12), in
the study's own layout, so that a later machine without out/ regenerates the figures and
the claims from them (study_figures.py KEPT KEPT/figures; study_claims.py KEPT KEPT/claims.md).

Usage: study_keep.py STUDY_DIR KEPT_DIR
"""
import csv
import os
import shutil
import sys

# The runs whose series a figure reads (target aspect ratios, theta0).
SERIES = {("random", "0.5"), ("random", "2"), ("random", "8"), ("oriented-60", "8")}


def near(a):
    """The target aspect ratio nearest the measured one (the table holds the measured)."""
    targets = [0.125, 0.25, 0.5, 1, 2, 4, 8, 16]
    try:
        x = float(a)
    except ValueError:
        return a
    return "%g" % min(targets, key=lambda t: abs(t - x) / t)


def main(study, kept):
    with open(os.path.join(study, "runs.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    os.makedirs(kept, exist_ok=True)
    for name in ("runs.csv", "claims.md"):
        if os.path.exists(os.path.join(study, name)):
            shutil.copy2(os.path.join(study, name), kept)
    if os.path.isdir(os.path.join(study, "figures")):
        shutil.copytree(os.path.join(study, "figures"), os.path.join(kept, "figures"), dirs_exist_ok=True)
    n_series = 0
    for r in rows:
        src, dst = os.path.join(study, r["run"]), os.path.join(kept, r["run"])
        if not os.path.exists(os.path.join(src, "summary.json")):
            continue
        os.makedirs(dst, exist_ok=True)
        shutil.copy2(os.path.join(src, "summary.json"), dst)
        group = r["group"] if r["theta0"] == "random" else "oriented" + r["theta0"]
        if (group, near(r["aspect_ratio"])) in SERIES and os.path.exists(os.path.join(src, "series.csv")):
            shutil.copy2(os.path.join(src, "series.csv"), dst)
            n_series += 1
    print(f"{kept}: {len(rows)} runs in the table, {n_series} series kept")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(*sys.argv[1:])

#!/usr/bin/python3
"""The dry collapse against published laws, bounded on both sides (label physics).

Runs the reduced-scale study's dry random columns at a = 0.5, 1 and 2, three seeds each
(`talus study inputs/study/paper.yaml --scale reduced --select ...`, about 3 min on one
core), and bounds the seed means:

- Lube et al. 2005 (2D columns, Phys. Rev. E 72, 041301): (L_f - L_0)/L_0 = 1.2 a for
  short columns (a < 2.3), checked at a = 1 and a = 2;
- H_f/H_0 = 1 for a <= 1 (the top of a short column does not move; Lube: up to a = 1.15),
  checked at a = 0.5 and a = 1.

Each bound is the law +- 3 standard errors of a 3-seed mean, sigma / sqrt(3), with sigma
the seed standard deviation of the same point in the kept 3-seed reduced study
(docs/study/reduced/runs.csv, talus 7ccc89a). Not bounded here: the runout at a = 0.5 (the
reduced column, 6 grain lengths tall, jams on some seeds: 0.33, 0.002, 0.08 against Lube's
0.6; docs/study/README.md), and the tall-column exponent and eq. (12) slope, which need the
a >= 4 columns (hours; claims 10-13 and 35-36 of the study).
usage: collapse_laws.py TALUS STUDY OUT
"""
import csv
import math
import os
import statistics
import subprocess
import sys

talus, study, out = sys.argv[1:4]
# (quantity, target a, law, seed sigma in the kept reduced study)
BOUNDS = [
    ("runout", 1, 1.2 * 1, 0.111),
    ("runout", 2, 1.2 * 2, 0.344),
    ("Hf_H0", 0.5, 1.0, 0.031),
    ("Hf_H0", 1, 1.0, 0.028),
]
cmd = [talus, "study", study, "--scale", "reduced", "--seeds", "3", "--out", out, "--kokkos-threads=1",
       "--select", "group=random", "--select", "condition=dry", "--select", "aspect_ratio=0.5,1,2"]
print("+", " ".join(cmd), flush=True)
r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
if r.returncode != 0:
    sys.exit("FAIL: the study exited %d:\n%s" % (r.returncode, r.stdout[-3000:]))
rows = list(csv.DictReader(open(os.path.join(out, "runs.csv"))))
fails = []
for q, a, law, sigma in BOUNDS:
    v = [float(x[q]) for x in rows if float(x["aspect_ratio"]) > 0 and x["status"] == "done"
         and abs(math.log2(float(x["aspect_ratio"]) / a)) < 0.25]
    if len(v) != 3:
        fails.append("%s at a = %g: %d runs done, 3 wanted" % (q, a, len(v)))
        continue
    m, half = statistics.mean(v), 3 * sigma / math.sqrt(3)
    ok = law - half <= m <= law + half
    print("%-7s a = %-4g seeds %s  mean %.3f  law %.3f  bound [%.3f, %.3f] %s"
          % (q, a, " ".join("%.3f" % x for x in v), m, law, law - half, law + half, "ok" if ok else "FAIL"))
    if not ok:
        fails.append("%s at a = %g: mean %.3f outside [%.3f, %.3f]" % (q, a, m, law - half, law + half))
if fails:
    sys.exit("FAIL: " + "; ".join(fails))

#!/usr/bin/python3
"""The dry collapse against published laws, bounded on both sides (label physics).

Runs the reduced-scale study's dry random columns at a = 0.5, 1, 2 and 4, three seeds each
(`talus study inputs/study/paper.yaml --scale reduced --select ...`, about 8 min on one
core), and bounds:

- Lube et al. 2005 (2D columns, Phys. Rev. E 72, 041301): (L_f - L_0)/L_0 = 1.2 a for
  short columns (a < 2.3), checked at a = 1 and a = 2;
- H_f/H_0 = 1 for a <= 1 (the top of a short column does not move; Lube: up to a = 1.15),
  checked at a = 0.5 and a = 1;
- the paper's "in dry columns, t_r/tau is nearly constant" (a free fall whatever H_0/L_0):
  the seed means at a = 2 and 4 equal within 3 standard errors of their difference. Not
  from a = 1: there the reduced column's t_r/tau (2.36) is 0.6 below a = 2's (2.98), 3.0
  standard errors, the short-column side of the transition;
- eq. (12), the runout against (1/L_0) sqrt(E_k^fr) in log-log: the slope of the 9 runs of
  a = 1, 2, 4 is the paper's 0.995 within 3 standard errors of the fit (0.047 in the kept
  study, where it is 1.094).

Each bound is the law +- 3 standard errors of a 3-seed mean, sigma / sqrt(3), with sigma
the seed standard deviation of the same point in the kept 3-seed reduced study
(docs/study/reduced/runs.csv, talus 7ccc89a). Not bounded here: the runout at a = 0.5 (the
reduced column, 6 grain lengths tall, jams on some seeds: 0.33, 0.002, 0.08 against Lube's
0.6; docs/study/README.md).

With `tall` (test collapse_laws_tall, label slow: about 2 h of a core, or seconds on an
OUT where the study has run them), the tall columns instead: a = 4, 8 and 16, three seeds
each, and the tall-column exponent, the slope of log (L_f - L_0)/L_0 against log a over
their 9 runs, bounded by Lube et al. 2005's 2D branch, (L_f - L_0)/L_0 = 1.9 a^(2/3) for
a > 2.3, +- 3 standard errors of the fit (0.066 in the kept reduced study, where the slope
is 0.773).
usage: collapse_laws.py TALUS STUDY OUT [tall]
"""
import csv
import json
import math
import os
import statistics
import subprocess
import sys

talus, study, out = sys.argv[1:4]
tall = sys.argv[4:5] == ["tall"]
# (quantity, target a, law, seed sigma in the kept reduced study)
BOUNDS = [
    ("runout", 1, 1.2 * 1, 0.111),
    ("runout", 2, 1.2 * 2, 0.344),
    ("Hf_H0", 0.5, 1.0, 0.031),
    ("Hf_H0", 1, 1.0, 0.028),
]
cmd = [talus, "study", study, "--scale", "reduced", "--seeds", "3", "--out", out, "--kokkos-threads=1",
       "--select", "group=random", "--select", "condition=dry",
       "--select", "aspect_ratio=" + ("4,8,16" if tall else "0.5,1,2,4")]
print("+", " ".join(cmd), flush=True)
r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
if r.returncode != 0:
    sys.exit("FAIL: the study exited %d:\n%s" % (r.returncode, r.stdout[-3000:]))
rows = list(csv.DictReader(open(os.path.join(out, "runs.csv"))))
fails = []


def done_at(a):
    return [x for x in rows if float(x["aspect_ratio"]) > 0 and x["status"] == "done"
            and abs(math.log2(float(x["aspect_ratio"]) / a)) < 0.25]


def slope(xs, ys):
    mx, my = statistics.mean(xs), statistics.mean(ys)
    return sum((u - mx) * (v - my) for u, v in zip(xs, ys)) / sum((v - mx) ** 2 for v in xs)


if tall:
    runs = done_at(4) + done_at(8) + done_at(16)
    if len(runs) != 9:
        sys.exit("FAIL: the tall-column exponent: %d runs done at a = 4, 8, 16, 9 wanted" % len(runs))
    # The measured aspect ratio of each run (its H0 over L0), not the nominal one.
    s = slope([math.log(float(x["aspect_ratio"])) for x in runs], [math.log(float(x["runout"])) for x in runs])
    law, half = 2 / 3, 3 * 0.066
    for a in (4, 8, 16):
        print("runout a = %-2g seeds %s" % (a, " ".join("%.2f" % float(x["runout"]) for x in done_at(a))))
    ok = abs(s - law) <= half
    print("tall-column exponent over a = 4, 8, 16 (9 runs) %.3f  Lube 2/3  bound [%.3f, %.3f] %s"
          % (s, law - half, law + half, "ok" if ok else "FAIL"))
    sys.exit(0 if ok else "FAIL: the tall-column exponent %.3f outside [%.3f, %.3f]" % (s, law - half, law + half))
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

# t_r/tau nearly constant: a = 2 against a = 4 (seed sigma 0.177 and 0.074 in the kept study).
t2, t4 = [float(x["t_r_tau"]) for x in done_at(2)], [float(x["t_r_tau"]) for x in done_at(4)]
if len(t2) == 3 and len(t4) == 3:
    d, half = statistics.mean(t4) - statistics.mean(t2), 3 * math.sqrt((0.177 ** 2 + 0.074 ** 2) / 3)
    ok = abs(d) <= half
    print("t_r/tau a = 2: %s, a = 4: %s  difference %+.3f  bound +-%.3f %s"
          % (" ".join("%.3f" % x for x in t2), " ".join("%.3f" % x for x in t4), d, half, "ok" if ok else "FAIL"))
    if not ok:
        fails.append("t_r/tau at a = 4 differs from a = 2 by %+.3f, beyond +-%.3f" % (d, half))
else:
    fails.append("t_r/tau: %d and %d runs done at a = 2 and 4, 3 each wanted" % (len(t2), len(t4)))

# eq. (12): log runout against log of (1/L0) sqrt(E_k^fr), dry (rho/(rho - rho_f) = 1).
xs, ys = [], []
for x in done_at(1) + done_at(2) + done_at(4):
    with open(os.path.join(out, x["run"], "summary.json")) as f:
        s = json.load(f)
    xs.append(math.log(math.sqrt(s["collapse.Ek_fr"]) / s["column.L0"]))
    ys.append(math.log(float(x["runout"])))
if len(xs) == 9:
    k, half = slope(xs, ys), 3 * 0.047
    ok = abs(k - 0.995) <= half
    print("eq. (12) slope over a = 1, 2, 4 (9 runs) %.3f  paper 0.995  bound [%.3f, %.3f] %s"
          % (k, 0.995 - half, 0.995 + half, "ok" if ok else "FAIL"))
    if not ok:
        fails.append("eq. (12) slope %.3f outside [%.3f, %.3f]" % (k, 0.995 - half, 0.995 + half))
else:
    fails.append("eq. (12): %d runs done at a = 1, 2, 4, 9 wanted" % len(xs))

if fails:
    sys.exit("FAIL: " + "; ".join(fails))

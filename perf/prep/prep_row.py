#!/usr/bin/env python3
"""One CSV row of the preparation study: stage wall times from the log, sample statistics
from summary.json and sample.h5 (porosity, H0, nematic order <cos 2 theta> of the grain axes).
usage: prep_row.py [--header] RUN DECK VARIANT SEED THREADS "SETS" """
import csv, math, os, re, sys

import h5py

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
import talus_read  # noqa: E402

args = sys.argv[1:]
header = args and args[0] == "--header"
if header:
    args = args[1:]
run, deck, variant, seed, threads, sets = args
s = talus_read.read_summary(f"{run}/summary.json")
stages = {}
for line in open(f"{run}/log.txt"):
    m = re.search(r"(deposit|settle_frozen|settle_free) ended at t = ([0-9.e+-]+) s, E_k/\(M g d\) = ([0-9.e+-]+) "
                  r"\((\d+) steps, (\d+) sub-steps, (\d+) iterations, ([0-9.e+-]+) s\)", line)
    if m:
        stages[m.group(1)] = dict(t=float(m.group(2)), ke=float(m.group(3)), steps=int(m.group(4)),
                                  wall=float(m.group(7)))
with h5py.File(f"{run}/sample.h5", "r") as f:
    theta = f["q"][:, 2]
order = sum(math.cos(2 * t) for t in theta) / len(theta)
row = dict(deck=deck, variant=variant, seed=seed, threads=threads, sets=sets, grains=int(s["grains"]),
           porosity=s["sample.porosity"], H0=s.get("column.H0", float("nan")), order=order,
           prep_wall=sum(v["wall"] for v in stages.values()), sample_hash=s.get("sample.state_hash", ""))
prev = 0.0
for name in ("deposit", "settle_frozen", "settle_free"):
    st = stages.get(name, dict(t=float("nan"), ke=float("nan"), steps=0, wall=float("nan")))
    row[f"{name}_sim_s"] = st["t"] - prev
    prev = st["t"]
    row[f"{name}_wall_s"] = st["wall"]
    row[f"{name}_ke"] = st["ke"]
w = csv.DictWriter(sys.stdout, fieldnames=list(row))
if header:
    w.writeheader()
w.writerow(row)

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
prev_t = 0.0
for line in open(f"{run}/log.txt"):
    # A layered sample (column/layer_height) runs each stage once a layer: summed here.
    m = re.search(r"(deposit|settle_frozen|settle_free)(?: \(layer \d+ of \d+\))? ended at t = ([0-9.e+-]+) s, "
                  r"E_k/\(M g d\) = ([0-9.e+-]+) \((\d+) steps, (\d+) sub-steps, (\d+) iterations, ([0-9.e+-]+) s\)", line)
    if m:
        t = float(m.group(2))
        st = stages.setdefault(m.group(1), dict(sim=0.0, ke=0.0, steps=0, wall=0.0))
        st["sim"] += t - prev_t
        st["ke"] = float(m.group(3))  # the last layer's
        st["steps"] += int(m.group(4))
        st["wall"] += float(m.group(7))
        prev_t = t
with h5py.File(f"{run}/sample.h5", "r") as f:
    theta = f["q"][:, 2]
order = sum(math.cos(2 * t) for t in theta) / len(theta)
row = dict(deck=deck, variant=variant, seed=seed, threads=threads, sets=sets, grains=int(s["grains"]),
           porosity=s["sample.porosity"], H0=s.get("column.H0", float("nan")), order=order,
           prep_wall=sum(v["wall"] for v in stages.values()), sample_hash=s.get("sample.state_hash", ""),
           layers=int(s.get("sample.layers", 1)))
for name in ("deposit", "settle_frozen", "settle_free"):
    st = stages.get(name, dict(sim=float("nan"), ke=float("nan"), steps=0, wall=float("nan")))
    row[f"{name}_sim_s"] = st["sim"]
    row[f"{name}_wall_s"] = st["wall"]
    row[f"{name}_ke"] = st["ke"]
w = csv.DictWriter(sys.stdout, fieldnames=list(row))
if header:
    w.writeheader()
w.writerow(row)

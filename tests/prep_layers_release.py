#!/usr/bin/env python3
"""A tall column made in layers is released at rest: over the last 0.1 s of the whole
column's free settling the median kinetic energy (series.csv; a single instant is noisy, a
packing at rest jitters) is below KE_MAX M g d, and in the released sample no two disks (nor
a disk and a wall) overlap by more than OVERLAP_MAX d, measured here from sample.h5's
positions, not from the solver's estimate.
usage: prep_layers_release.py TALUS DECK OUT KE_MAX OVERLAP_MAX [key=value ...] (TALUS "-": measure OUT's run)"""
import csv, json, os, subprocess, sys

import h5py
import numpy as np

talus, deck, out = sys.argv[1:4]
ke_max, overlap_max = float(sys.argv[4]), float(sys.argv[5])
sets = [a for kv in sys.argv[6:] for a in ("--set", kv)]
cmd = [talus, "run", deck, "--out", out, "--quiet", "--kokkos-threads=1"] + sets
r = subprocess.run(cmd, capture_output=True, text=True) if talus != "-" else None  # "-": OUT as it is
if r and r.returncode != 0:
    sys.exit(f"{' '.join(cmd)} failed ({r.returncode}): {r.stdout}{r.stderr}")
summary = json.load(open(os.path.join(out, "summary.json")))
if summary["sample.layers"] < 2:
    sys.exit(f"{out}: made in {summary['sample.layers']} layer(s), not in layers")

with h5py.File(os.path.join(out, "sample.h5"), "r") as f:
    q, v = f["bodies/q"][:], f["bodies/v"][:]
    mass, inertia = f["bodies/mass"][:], f["bodies/inertia"][:]
    body, offset, radius = f["disks/body"][:], f["disks/offset"][:], f["disks/radius"][:]
    ends = f["segments/ends"][:]
d = 2 * radius.mean()
g = 9.81
mgd = mass.sum() * g * d
ke = 0.5 * (mass * (v[:, 0] ** 2 + v[:, 1] ** 2) + inertia * v[:, 2] ** 2).sum()
# The whole column's last 0.1 s: settle_free rows (stage 2) before the release (stage 3),
# with all the grains in the engine (E_p of the whole column, not of the top layers).
rows = list(csv.DictReader(open(os.path.join(out, "series.csv"))))
release = next(float(r["time"]) for r in rows if r["stage"] == "3")
ep_end = float([r for r in rows if r["stage"] == "2"][-1]["ep"])
last = [r for r in rows if r["stage"] == "2" and float(r["time"]) >= release - 0.1 - 1e-9 and float(r["ep"]) > 0.5 * ep_end]
kes = sorted(sum(float(r[k]) for k in ("ekx", "eky", "ekr")) / mgd for r in last)
relative_ke = kes[len(kes) // 2]

# Disk centres from the bodies' poses.
c, s = np.cos(q[body, 2]), np.sin(q[body, 2])
x = q[body, 0] + c * offset[:, 0] - s * offset[:, 1]
y = q[body, 1] + s * offset[:, 0] + c * offset[:, 1]
# Disk pairs of different bodies, by cells of the largest diameter.
h = 2 * radius.max()
cell = {}
for i, key in enumerate(zip((x // h).astype(int), (y // h).astype(int))):
    cell.setdefault(key, []).append(i)
deepest = 0.0
for (cx, cy), members in cell.items():
    a = np.array(members)
    near = [j for dx in (-1, 0, 1) for dy in (-1, 0, 1) for j in cell.get((cx + dx, cy + dy), [])]
    b = np.array(near)
    dist = np.hypot(x[a, None] - x[None, b], y[a, None] - y[None, b])
    depth = radius[a, None] + radius[None, b] - dist
    depth[body[a, None] == body[None, b]] = -1.0
    deepest = max(deepest, depth.max())
for ax, ay, bx, by in ends:  # the box's walls
    ex, ey = bx - ax, by - ay
    t = np.clip(((x - ax) * ex + (y - ay) * ey) / (ex * ex + ey * ey), 0, 1)
    deepest = max(deepest, (radius - np.hypot(x - ax - t * ex, y - ay - t * ey)).max())

print(f"{summary['sample.layers']} layers; the last 0.1 s ({len(last)} rows): median E_k/(M g d) = {relative_ke:.3g} "
      f"(at most {ke_max:g}; {ke / mgd:.3g} at the release), largest overlap {deepest / d:.4f} d (at most {overlap_max:g} d)")
fail = []
if len(last) < 5:
    fail.append(f"{len(last)} rows of the whole column's settling in its last 0.1 s")
elif relative_ke > ke_max:
    fail.append(f"the released column moves: E_k/(M g d) = {relative_ke:.3g} > {ke_max:g}")
if deepest > overlap_max * d:
    fail.append(f"the released column overlaps {deepest / d:.4f} d > {overlap_max:g} d")
if fail:
    sys.exit("; ".join(fail))

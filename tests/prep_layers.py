#!/usr/bin/env python3
"""The sample made in layers (column/layer_height) has the statistics of the one made at
once: for seeds 1-6 of a deck, the layered samples' mean porosity and order <cos 2 theta>
lie within the seed spread (max - min) of the unlayered samples' mean and within two standard
errors of it, and the released column holds no grain still held fixed.
usage: prep_layers.py TALUS DECK OUT LAYER_HEIGHT [key=value ...: more settings of the layered runs]"""
import json, math, os, statistics, subprocess, sys

import h5py

talus, deck, out, height = sys.argv[1:5]
more = [a for kv in sys.argv[5:] for a in ("--set", kv)]
stats = {}
for variant, sets in (("at once", []), ("layered", ["--set", f"column/layer_height={height}"] + more)):
    for seed in range(1, 7):
        run = os.path.join(out, f"{variant.replace(' ', '_')}_s{seed}")
        cmd = [talus, "run", deck, "--out", run, "--quiet", "--set", f"run/seed={seed}", "--set", "column/reuse_sample=false",
               "--set", "column/max_time=0.001", "--set", "run/snapshot_every=0", "--set", "run/plot=false", "--kokkos-threads=1"] + sets
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != 0:
            sys.exit(f"{' '.join(cmd)} failed ({r.returncode}): {r.stdout}{r.stderr}")
        s = json.load(open(os.path.join(run, "summary.json")))
        layers = s["sample.layers"]
        if (variant == "layered") != (layers > 1):
            sys.exit(f"{run}: sample.layers = {layers}")
        stats.setdefault(variant, []).append((s["sample.porosity"], s["sample.order"], s["sample.stepping_seconds"]))
        # The released column holds no fixed grain (a fixed body's inverse mass is 0).
        with h5py.File(os.path.join(run, "sample.h5"), "r") as f:
            held = int((f["bodies/inv_mass"][:] <= 0).sum())
        if held:
            sys.exit(f"{run}: {held} grains of the released column are held fixed")
fail = False
for i, name in ((0, "porosity"), (1, "order <cos 2 theta>")):
    ref = [v[i] for v in stats["at once"]]
    lay = [v[i] for v in stats["layered"]]
    mean_ref, mean_lay, spread = sum(ref) / len(ref), sum(lay) / len(lay), max(ref) - min(ref)
    # ... and within two standard errors of the difference of the two means (the spread of
    # six seeds alone is wide: a preparation with no free layer under a new one passed it).
    se = math.sqrt(statistics.variance(ref) / len(ref) + statistics.variance(lay) / len(lay))
    bound = min(spread, 2 * se)
    ok = abs(mean_lay - mean_ref) <= bound
    print(f"{name}: at once {mean_ref:.4f} (seeds {min(ref):.4f}-{max(ref):.4f}), layered {mean_lay:.4f} "
          f"({min(lay):.4f}-{max(lay):.4f}): difference {mean_lay - mean_ref:+.4f}, {'within' if ok else 'beyond'} "
          f"min(spread {spread:.4f}, 2 standard errors {2 * se:.4f})")
    fail |= not ok
print("preparation wall (s): at once " + " ".join(f"{v[2]:.1f}" for v in stats["at once"]) +
      ", layered " + " ".join(f"{v[2]:.1f}" for v in stats["layered"]))
sys.exit(1 if fail else 0)

#!/usr/bin/python3
"""The immersed column's tank is hydrostatic where no grain is (labels physics, coupling).

Runs an immersed column (the deck as given, through talus run: the deck's gravity handed to
the fluid, its pressure boundary at the top) through its release and into the collapse, and
reads every fluid snapshot: on the wall opposite the column, which no grain reaches in that
time, the pressure must be rho_f g (y_top - y) to 0.5 % of rho_f g H at every node. Without
the fluid feeling gravity the grains lose their buoyancy and that wall reads 0 (planted in
tests/mutants: `buoyancy`).
usage: hydrostatic.py TALUS DECK OUT
"""
import glob
import json
import os
import subprocess
import sys

import h5py
import numpy as np

talus, deck, out = sys.argv[1:4]
r = subprocess.run([talus, "run", deck, "--out", out, "--quiet", "--set", "column/max_time=0.1",
                    "--set", "run/snapshot_every=0.025"], capture_output=True, text=True)
if r.returncode != 0:
    sys.exit("FAIL: talus run exited %d\n%s%s" % (r.returncode, r.stdout, r.stderr))
resolved = subprocess.run([talus, "check", os.path.join(out, "deck.yaml"), "--print"], capture_output=True,
                          text=True, check=True).stdout
import yaml  # noqa: E402  (python3-yaml, installed by cmake/bootstrap.sh)
t = yaml.safe_load(resolved)["talus"]
rho, g = t["fluid"]["density"], -t["physics"]["gravity"][1]
x = h5py.File(os.path.join(out, "snapshots", "fluid_mesh.h5"), "r")["nodes"][:]
top, far = x[:, 1].max(), x[:, 0].max()
wall = np.abs(x[:, 0] - far) < 1e-9
snaps = sorted(glob.glob(os.path.join(out, "snapshots", "fluid_0*.h5")))
runout = json.load(open(os.path.join(out, "summary.json")))["collapse.Lf"]
if len(snaps) < 3 or runout > 0.5 * far:
    sys.exit("FAIL: %d snapshots (3 wanted), front at %.3f m (the far wall at %.3f m)" % (len(snaps), runout, far))
scale, worst = rho * g * top, 0.0
for s in snaps:
    p = h5py.File(s, "r")["pressure"][:].ravel()[wall]
    worst = max(worst, float(np.max(np.abs(p - rho * g * (top - x[wall, 1])))) / scale)
print("%d snapshots, %d nodes on the far wall: largest |p - rho g (top - y)| = %.2e rho g H (bound 5e-3)"
      % (len(snaps), int(wall.sum()), worst))
if not worst <= 5e-3:
    sys.exit("FAIL: the far wall is not hydrostatic")

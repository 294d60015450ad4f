#!/usr/bin/python3
"""`talus run inputs/validation/stack.yaml` exports the contact problem of step 500
(run/export_contact_step) as FCLIB. This checks that file against what the stack is:
ten disks of radius r on a floor, at rest.

- W against an assembly made here from the geometry alone (disk centres from summary.json,
  the radius and density from the resolved deck, m = rho pi r^2, I = m r^2 / 2, the floor and the nine disk-disk contacts on the vertical
  line): W = H M^-1 H^T. The solver's contact order and the sign of its frames are its own,
  so the two are compared through what neither changes: the eigenvalues, the sorted
  diagonal and the sorted absolute off-diagonal entries.
- mu: nine contacts with physics/friction_grain and one with physics/friction_wall.
- r: the floor carries the weight of ten disks over the step, the contact above disk k the
  weight of the 9 - k above it: sorted normal impulses m g dt (1 .. 10), no tangential one.
usage: fclib_cli.py TALUS DECK OUT
"""
import json
import os
import re
import subprocess
import sys

import h5py
import numpy as np

talus, deck, out = sys.argv[1:4]
subprocess.run([talus, "run", deck, "--out", out, "--quiet"], check=True)
resolved = open(os.path.join(out, "deck.yaml")).read()


def num(key):
    m = re.search(r"\n\s+%s: ([-+0-9.eE]+)" % key, resolved)
    assert m, "deck.yaml has no %s" % key
    return float(m.group(1))


rho, dt = num("density"), num("dt")
g = -float(re.search(r"\n\s+gravity: \[[-+0-9.eE]+, ([-+0-9.eE]+)\]", resolved).group(1))
mu_g, mu_w = num("friction_grain"), num("friction_wall")
s = json.load(open(os.path.join(out, "summary.json")))
y = sorted(s["body.column.%d.position" % i][1] for i in range(10))
x = [s["body.column.%d.position" % i][0] for i in range(10)]
r_disk = num("radius")
m = rho * np.pi * r_disk**2
inv_m = np.tile([1 / m, 1 / m, 1 / (0.5 * m * r_disk**2)], 10)

# H: two rows (n, t) per contact over (vx, vy, omega) of the ten disks.
H = np.zeros((20, 30))
for k in range(10):  # contact k under disk k: the floor (k = 0) or disk k - 1
    n, t = np.array([0.0, 1.0]), np.array([-1.0, 0.0])
    c = np.array([x[k], y[k] - r_disk])  # the contact point (disks touch: y[k] - y[k-1] = 2 r)
    for body, sign in ((k, 1.0), (k - 1, -1.0)):
        if body < 0:
            continue  # the floor does not move
        arm = c - np.array([x[body], y[body]])
        for row, d in ((2 * k, n), (2 * k + 1, t)):
            H[row, 3 * body:3 * body + 2] += sign * d
            H[row, 3 * body + 2] += sign * (d[1] * arm[0] - d[0] * arm[1])  # d . (omega x arm)
W_here = H @ np.diag(inv_m) @ H.T

with h5py.File(os.path.join(out, "contact_problem.h5"), "r") as f:
    Wg = f["fclib_local/W"]
    n_rows, n_cols = int(Wg["m"][0]), int(Wg["n"][0])
    W = np.zeros((n_rows, n_cols))
    p, rows, vals = Wg["p"][:], Wg["i"][:], Wg["x"][:]
    for col in range(n_cols):
        for e in range(p[col], p[col + 1]):
            W[rows[e], col] += vals[e]
    mu = np.sort(f["fclib_local/vectors/mu"][:])
    r = f["solution/r"][:]

fails = []


def same(what, a, b, tol):
    err = np.max(np.abs(np.asarray(a) - np.asarray(b))) if np.shape(a) == np.shape(b) else np.inf
    print("%-34s max |difference| %.3g (tolerance %.3g)" % (what, err, tol))
    if not err <= tol:
        fails.append(what)


scale = 1 / m
same("W shape", [n_rows, n_cols], [20, 20], 0)
if not fails:
    same("W symmetric", W, W.T, 1e-12 * scale)
    same("W eigenvalues", np.linalg.eigvalsh(0.5 * (W + W.T)), np.linalg.eigvalsh(W_here), 1e-7 * scale)  # positions at rest to ~1e-11 m
    same("W sorted diagonal", np.sort(np.diag(W)), np.sort(np.diag(W_here)), 1e-7 * scale)  # positions at rest to ~1e-11 m
    off = lambda A: np.sort(np.abs(A[~np.eye(20, dtype=bool)]))
    same("W sorted |off-diagonal|", off(W), off(W_here), 1e-7 * scale)  # positions at rest to ~1e-11 m
same("mu", mu, np.sort([mu_w] + [mu_g] * 9), 1e-12)
weight = m * g * dt
same("normal impulses / (m g dt)", np.sort(r[0::2]) / weight, np.arange(1, 11), 1e-6)
same("tangential impulses / (m g dt)", r[1::2] / weight, np.zeros(10), 1e-6)
if fails:
    sys.exit("FAILED: " + ", ".join(fails))
print("the exported problem is the stack's")

#!/usr/bin/env python3
"""Runs one deck of inputs/ shortened, and checks what its scene promises.

Paper-scale columns make 5,000-89,000 grains and run for minutes to hours, so a column deck
is shrunk with --set overrides, the same for every column deck (printed with the command):
  column/width            0.04 / sqrt(aspect_ratio): about 100 grains at every aspect ratio,
                          the deck's aspect ratio, orientation and physics kept
  column/settle_max_time  0.1 s per preparation stage (the sample is not at rest: its
                          porosity is not checked here, tests/core_tests.cmake does that)
  column/max_time         0.05 s of collapse dry, 0.01 s immersed (not run to rest)
  column/reuse_sample     false, column/sample_dir in the test's folder (no shared cache)
  fluid/mesh/size         immersed: the tank scaled by the same factor as the width, and
  fluid/mesh/h            no coarser than a quarter of its height (the tank of the paper-scale
                          a = 16 deck has 100,000 nodes)
A fluid deck keeps its mesh and runs 2 nonlinear iterations (steady) or 2 time steps.
A bodies deck (inputs/validation/) runs as it is: a few bodies for at most a second.
run/plot is off everywhere (figures are tested by the plot tests, and cost a Python start).

Checks: exit code 0, status "done", the scene's keys in summary.json, no non-finite value in
summary.json (talus writes them as null) or series.csv, no temporary file left behind.
"""
import argparse
import json
import math
import os
import re
import shutil
import subprocess
import sys

COMMON = ["deck", "scene", "status", "wall_seconds"]
ENGINE = ["time", "steps", "grains", "disks", "state_hash", "final.ek", "final.ep",
          "nscd.total_iterations", "nscd.max_penetration"]
COLUMN = ["column.H0", "column.L0", "column.tau", "sample.grains", "sample.porosity",
          "sample.state_hash", "collapse.Lf", "collapse.runout", "collapse.Hf",
          "collapse.Hf_over_H0", "collapse.t_r", "collapse.U_fr", "fabric.theta_star",
          "fabric.anisotropy", "fabric.histogram", "profile.x", "profile.h"]
IMMERSED = ["fluid.nodes", "fluid.steps", "fluid.nonlinear_iterations", "fluid.final_ek"]
FLUID = ["fluid.case", "fluid.nodes", "fluid.triangles", "fluid.nonlinear_iterations",
         "fluid.linear_iterations", "fluid.converged"]
FLUID_CASE = {"cavity": ["fluid.ghia.u_error", "fluid.ghia.v_error"],
              "kovasznay": ["fluid.kovasznay.u_l2", "fluid.kovasznay.p_l2"],
              "cylinder": ["fluid.cylinder.cd", "fluid.cylinder.cl"],
              "rest": ["fluid.rest.max_velocity", "fluid.rest.max_pressure_error"],
              "poiseuille": ["fluid.poiseuille.max_error"]}
MAX_GRAINS = 400  # a shrunk column above this means the overrides stopped working


def value(text, key, default=None):
    """The first `key: value` of the deck text (decks are ours: one such key per file)."""
    m = re.search(r"^\s*" + re.escape(key) + r":\s*([^#\n]+)", text, re.M)
    return m.group(1).strip().strip("'\"") if m else default


def body_names(text):
    """Names of scene/bodies' items (6-space keys under '    bodies:')."""
    m = re.search(r"^    bodies:\n((?:      .*\n|\s*\n)*)", text, re.M)
    return re.findall(r"^      (\w+):", m.group(1), re.M) if m else []


def plan(text, out):
    """(scene, overrides, required keys) of a deck."""
    kind = value(text, "kind", "column")
    immersed = kind == "column" and re.search(r"^  fluid:", text, re.M) is not None
    sets, keys = {"run/plot": "false"}, COMMON[:]
    if kind == "column":
        a = float(value(text, "aspect_ratio", "1"))
        width = 0.04 / math.sqrt(a)
        sets.update({"column/width": "%.4g" % width, "column/settle_max_time": "0.1",
                     "column/max_time": "0.01" if immersed else "0.05",
                     "column/reuse_sample": "false", "column/sample_dir": out + "/samples"})
        keys += ENGINE + COLUMN
        if immersed:
            size = [float(v) for v in value(text, "size").strip("[]").split(",")]
            f = width / float(value(text, "width", "0.29"))
            size = [s * f for s in size]
            h = min(float(value(text, "h", "0.05")), min(size) / 4)
            sets.update({"fluid/mesh/size": "[%.4g,%.4g]" % tuple(size), "fluid/mesh/h": "%.4g" % h})
            keys += IMMERSED
    elif kind == "fluid":
        if value(text, "steady", "false") == "true":
            sets["fluid/nonlinear/max_iterations"] = "2"
        else:
            sets["fluid/end_time"] = "%.6g" % (2 * float(value(text, "dt", "0.01")))
        keys += FLUID + FLUID_CASE.get(value(text, "case", "none"), [])
    else:
        keys += ENGINE + ["body.%s" % n for n in body_names(text)]
    return kind, sets, keys


def non_finite(x, path=""):
    """Paths of the null (non-finite) values in a parsed summary."""
    if x is None:
        return [path]
    if isinstance(x, dict):
        return [p for k, v in x.items() for p in non_finite(v, k)]
    if isinstance(x, list):
        return [p for i, v in enumerate(x) for p in non_finite(v, "%s[%d]" % (path, i))]
    return []


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--talus", required=True)
    ap.add_argument("--deck", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    text = open(a.deck).read()
    shutil.rmtree(a.out, ignore_errors=True)
    kind, sets, keys = plan(text, a.out)
    cmd = [a.talus, "run", a.deck, "--out", a.out, "--quiet"]
    for k, v in sets.items():
        cmd += ["--set", "%s=%s" % (k, v)]
    print(" ".join(cmd), flush=True)
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    fail = []
    if r.returncode != 0:
        sys.exit("talus exited %d:\n%s" % (r.returncode, r.stdout))

    def no_nan(s):  # NaN / Infinity tokens are not JSON, and talus never writes them
        raise ValueError("summary.json holds " + s)
    s = json.load(open(os.path.join(a.out, "summary.json")), parse_constant=no_nan)
    if s.get("status") != "done" or s.get("scene") != kind:
        fail.append("status %s, scene %s (expected done, %s)" % (s.get("status"), s.get("scene"), kind))
    for k in keys:  # body.NAME: a key body.NAME.position or body.NAME.<i>.position
        if k not in s and not any(x.startswith(k + ".") for x in s):
            fail.append("summary.json has no " + k)
    fail += ["summary.json: %s is not finite" % p for p in non_finite(s)]
    if kind == "column" and s.get("grains", 0) > MAX_GRAINS:
        fail.append("%d grains: the run was not shrunk" % s["grains"])
    if kind == "column" and "fluid/mesh/size" in sets and not s.get("fluid.steps"):
        fail.append("the immersed run made no fluid step")
    series = os.path.join(a.out, "series.csv")
    if kind != "fluid" or os.path.exists(series):
        rows = open(series).read().split("\n")[1:]
        bad = [i for i, row in enumerate(rows) for v in row.split(",") if v and not math.isfinite(float(v))]
        fail += ["series.csv row %d is not finite" % (i + 1) for i in bad[:5]]
    left = [os.path.join(d, f) for d, _, fs in os.walk(a.out) for f in fs if ".tmp" in f]
    fail += ["temporary file left: " + f for f in left]
    print("%s: %s scene, %s grains, %s steps, %.1f s" % (a.deck, kind, s.get("grains", "-"),
          s.get("steps", s.get("fluid.steps", "-")), s.get("wall_seconds", 0)))
    if fail:
        sys.exit("\n".join(fail))


if __name__ == "__main__":
    main()

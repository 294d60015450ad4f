#!/usr/bin/env python3
"""Regression test: run a deck and compare summary.json with stored reference values.

Each reference carries its tolerance (|value - ref| <= atol + rtol |ref|). The collapse is
chaotic, so the tolerances are those of a change of compiler or platform, not of a bit-for-bit
rerun (determinism and restart tests cover that). Regenerate after an intended change of the
physics with `--regenerate` or `TALUS_REGENERATE=1 ctest -R regression`: the values are
rewritten (atomically), the tolerances kept, and the diff goes into the commit.
"""
import argparse
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
import talus_read  # noqa: E402

# Tolerances used when a key has none yet (a first --regenerate).
DEFAULT_TOLERANCES = {
    "grains": {"atol": 0},
    "disks": {"atol": 0},
    "sample.porosity": {"atol": 0.01},
    "column.H0": {"rtol": 0.02},
    "collapse.runout": {"rtol": 0.25, "atol": 0.05},
    "collapse.Hf_over_H0": {"rtol": 0.1},
    "collapse.t_r_over_tau": {"rtol": 0.3},
    "fabric.anisotropy": {"atol": 0.3},
    "final.ep": {"rtol": 0.05},
    "nscd.mean_iterations": {"rtol": 0.5},
}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--talus", required=True)
    ap.add_argument("--deck", required=True)
    ap.add_argument("--reference", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--regenerate", action="store_true")
    a = ap.parse_args()
    regenerate = a.regenerate or os.environ.get("TALUS_REGENERATE", "") not in ("", "0")

    r = subprocess.run([a.talus, "run", a.deck, "--out", a.out, "--quiet"], capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"talus run failed ({r.returncode}):\n{r.stdout}{r.stderr}")
    summary = talus_read.read_summary(os.path.join(a.out, "summary.json"))

    ref = {"deck": os.path.basename(a.deck), "values": {}}
    if os.path.exists(a.reference):
        with open(a.reference) as f:
            ref = json.load(f)
    elif not regenerate:
        sys.exit(f"no reference file {a.reference}: run with --regenerate (TALUS_REGENERATE=1)")

    if regenerate:
        values = ref.get("values", {})
        for key in sorted(set(values) | set(DEFAULT_TOLERANCES)):
            entry = values.get(key, dict(DEFAULT_TOLERANCES[key]))
            entry["value"] = summary[key]
            values[key] = entry
        ref["values"] = values
        tmp = a.reference + ".tmp"
        with open(tmp, "w") as f:
            json.dump(ref, f, indent=2, sort_keys=True)
            f.write("\n")
        os.replace(tmp, a.reference)
        print(f"regenerated {a.reference} ({len(values)} values)")
        return

    failed = []
    print(f"{'key':24s} {'reference':>14s} {'value':>14s} {'allowed':>10s}")
    for key, e in sorted(ref["values"].items()):
        if key not in summary:
            failed.append(f"{key}: missing from summary.json")
            continue
        v, r0 = float(summary[key]), float(e["value"])
        allowed = e.get("atol", 0.0) + e.get("rtol", 0.0) * abs(r0)
        ok = abs(v - r0) <= allowed
        print(f"{key:24s} {r0:14.6g} {v:14.6g} {allowed:10.3g} {'' if ok else 'FAIL'}")
        if not ok:
            failed.append(f"{key} = {v:.6g}, reference {r0:.6g} +/- {allowed:.3g}")
    if failed:
        sys.exit("regression against " + a.reference + " failed:\n  " + "\n  ".join(failed))


if __name__ == "__main__":
    main()

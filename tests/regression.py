#!/usr/bin/env python3
"""Regression test: run a deck at its own seed and hold summary.json to a seed-spread reference.

The reference (tests/regression/*.json) holds, for each key, the band [mean - 3 sd, mean + 3 sd]
of the deck run at several seeds; it is made only by tests/regression/make_reference.py, and
its diff is reviewed like code. The collapse is chaotic: the band is that of the seeds, which
also covers a change of compiler or platform; determinism and restart tests cover the bits.
"""
import argparse
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
import talus_read  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--talus", required=True)
    ap.add_argument("--deck", required=True)
    ap.add_argument("--reference", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    with open(a.reference) as f:
        ref = json.load(f)
    if ref.get("made_by") != "tests/regression/make_reference.py":
        sys.exit(f"{a.reference} was not made by tests/regression/make_reference.py")

    r = subprocess.run([a.talus, "run", a.deck, "--out", a.out, "--quiet"], capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"talus run failed ({r.returncode}):\n{r.stdout}{r.stderr}")
    summary = talus_read.read_summary(os.path.join(a.out, "summary.json"))

    failed = []
    print(f"{'key':24s} {'seed mean':>12s} {'sd':>10s} {'value':>12s}   band (over seeds {ref['seeds']})")
    for key, e in sorted(ref["values"].items()):
        if key not in summary:
            failed.append(f"{key}: missing from summary.json")
            continue
        v = float(summary[key])
        ok = e["lo"] <= v <= e["hi"]
        print(f"{key:24s} {e['mean']:12.6g} {e['sd']:10.3g} {v:12.6g}   [{e['lo']:.6g}, {e['hi']:.6g}] {'' if ok else 'FAIL'}")
        if not ok:
            failed.append(f"{key} = {v:.6g}, outside [{e['lo']:.6g}, {e['hi']:.6g}] (seed mean {e['mean']:.6g})")
    if failed:
        sys.exit("regression against " + a.reference + " failed:\n  " + "\n  ".join(failed))


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""Make a regression reference from a seed spread (the only way one is made).

Runs DECK at each seed of --seeds (run/seed), and writes REFERENCE: for each key its mean,
standard deviation and value per seed, and the band [mean - 3 sd, mean + 3 sd] (at least
1e-6 of the mean wide, for keys the seeds do not move) that tests/regression.py holds a run
of the deck at its own seed to. Review the diff before committing it: a band that moved is a
change of the physics to explain.

  make_reference.py --talus build/talus --deck tests/decks_ok/tiny_column.yaml \\
      --reference tests/regression/tiny_column.json --seeds 1-8
  make_reference.py --talus build/talus --deck tests/decks_ok/tiny_immersed.yaml \\
      --reference tests/regression/tiny_immersed.json --seeds 1-8 \\
      --extra-keys collapse.U_fr,collapse.t_f_over_tau,fluid.final_ek
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile

KEYS = ["grains", "disks", "sample.porosity", "column.H0", "collapse.runout", "collapse.Hf_over_H0",
        "collapse.t_r_over_tau", "fabric.anisotropy", "final.ep", "nscd.mean_iterations"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--talus", required=True)
    ap.add_argument("--deck", required=True)
    ap.add_argument("--reference", required=True)
    ap.add_argument("--seeds", default="1-8", help="first-last")
    ap.add_argument("--extra-keys", default="", help="comma-separated keys beyond the default list")
    a = ap.parse_args()
    keys = KEYS + [k for k in a.extra_keys.split(",") if k]
    first, last = (int(x) for x in a.seeds.split("-"))
    seeds = list(range(first, last + 1))
    by_seed = {}
    with tempfile.TemporaryDirectory() as tmp:
        for s in seeds:
            out = os.path.join(tmp, "seed_%d" % s)
            cmd = [a.talus, "run", a.deck, "--out", out, "--quiet", "--set", "run/seed=%d" % s,
                   "--set", "column/sample_dir=" + os.path.join(tmp, "samples")]
            r = subprocess.run(cmd, capture_output=True, text=True)
            if r.returncode != 0:
                sys.exit("seed %d: talus exited %d\n%s%s" % (s, r.returncode, r.stdout, r.stderr))
            summary = json.load(open(os.path.join(out, "summary.json")))
            by_seed[s] = {k: summary[k] for k in keys}
            print("seed %d: %s" % (s, " ".join("%s=%.4g" % (k, v) for k, v in by_seed[s].items())), flush=True)
    values = {}
    for k in keys:
        v = [by_seed[s][k] for s in seeds]
        m, sd = statistics.mean(v), statistics.stdev(v)
        half = max(3 * sd, 1e-6 * abs(m))
        values[k] = {"mean": m, "sd": sd, "lo": m - half, "hi": m + half,
                     "by_seed": {str(s): by_seed[s][k] for s in seeds}}
    ref = {"deck": os.path.basename(a.deck), "seeds": seeds, "made_by": "tests/regression/make_reference.py",
           "values": values}
    tmp = a.reference + ".tmp"
    with open(tmp, "w") as f:
        json.dump(ref, f, indent=2, sort_keys=True)
        f.write("\n")
    os.replace(tmp, a.reference)
    print("wrote %s (%d keys over %d seeds)" % (a.reference, len(values), len(seeds)))


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""The seed spread of an extreme: where the two-sided bounds of tests/extremes/CMakeLists.txt
come from (docs/extremes.md). Runs DECK with the extreme's --set overrides at each seed and
prints, per key, the mean, the standard deviation, the seed of the test (run/seed of the deck)
and the band [mean - 3 sd, mean + 3 sd] the test holds that seed's run to.

  spread.py --talus build/talus --deck tests/extremes/column.yaml --seeds 1-8 \\
      --set nscd/dt=1e-3 --set column/preparation_dt=2e-4 --keys collapse.runout,collapse.Hf_over_H0
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--talus", required=True)
    ap.add_argument("--deck", required=True)
    ap.add_argument("--set", action="append", default=[], dest="sets")
    ap.add_argument("--keys", required=True, help="comma-separated summary keys")
    ap.add_argument("--seeds", default="1-8", help="first-last")
    a = ap.parse_args()
    first, last = (int(x) for x in a.seeds.split("-"))
    keys = a.keys.split(",")
    by_seed = {}
    with tempfile.TemporaryDirectory() as tmp:
        for s in range(first, last + 1):
            out = os.path.join(tmp, "seed_%d" % s)
            cmd = [a.talus, "run", a.deck, "--out", out, "--quiet", "--set", "run/seed=%d" % s]
            for kv in a.sets:
                cmd += ["--set", kv]
            r = subprocess.run(cmd, capture_output=True, text=True, env=dict(os.environ, OMP_NUM_THREADS="1"))
            if r.returncode != 0:
                sys.exit("seed %d: talus exited %d\n%s%s" % (s, r.returncode, r.stdout, r.stderr))
            summary = json.load(open(os.path.join(out, "summary.json")))
            by_seed[s] = [summary[k] for k in keys]
            print("seed %d: %s" % (s, " ".join("%s=%.4g" % kv for kv in zip(keys, by_seed[s]))), flush=True)
    for i, k in enumerate(keys):
        v = [by_seed[s][i] for s in by_seed]
        m, sd = statistics.mean(v), statistics.stdev(v)
        print("%s: mean %.4g sd %.3g band [%.4g, %.4g] min %.4g max %.4g" % (k, m, sd, m - 3 * sd, m + 3 * sd,
                                                                          min(v), max(v)))


if __name__ == "__main__":
    main()

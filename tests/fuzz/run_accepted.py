#!/usr/bin/python3
"""Run a sample of the decks the fuzzer accepts, a few steps each (docs/reliability.md).

deck_fuzz mutates the seed decks and keeps the first --count it accepts; each is then run by
talus for --steps steps (run/max_steps, also bounded by run/max_wall_time and a timeout). The
contract on a run: exit 0 (done) or 3 (stopped at the step cap, its checkpoint written), or
a clean refusal or fault (exit 2 or 1 with a "talus: " message on stderr); never a signal, a timeout, or a sanitizer report (in a TALUS_SANITIZE build every
talus object is instrumented, so a memory error anywhere in the run aborts it).

  run_accepted.py --fuzz build/tests/fuzz/deck_fuzz --talus build/talus --out DIR \\
      --count 40 --seed 5 SEED_DECK...
"""
import argparse
import os
import shutil
import subprocess
import sys

SANITIZER = ("AddressSanitizer", "LeakSanitizer", "UndefinedBehaviorSanitizer", "runtime error:")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fuzz", required=True)
    ap.add_argument("--talus", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--count", type=int, default=40)
    ap.add_argument("--seed", type=int, default=5)
    ap.add_argument("--iterations", type=int, default=3000)
    ap.add_argument("--steps", type=int, default=20)
    ap.add_argument("--timeout", type=float, default=300)
    ap.add_argument("decks", nargs="+")
    a = ap.parse_args()

    shutil.rmtree(a.out, ignore_errors=True)
    kept, cwd = os.path.join(a.out, "decks"), os.path.join(a.out, "cwd")
    os.makedirs(kept)
    os.makedirs(cwd)  # relative paths a mutation put in a deck land here
    env = dict(os.environ, OMP_NUM_THREADS="1")
    r = subprocess.run([a.fuzz, "--iterations", str(a.iterations), "--seed", str(a.seed), "--keep", kept,
                        "--keep-max", str(a.count)] + a.decks, capture_output=True, text=True, env=env)
    if r.returncode != 0:
        sys.exit("run_accepted: deck_fuzz failed (%d)\n%s%s" % (r.returncode, r.stdout, r.stderr))
    decks = sorted(os.listdir(kept))
    if len(decks) < a.count:
        sys.exit("run_accepted: only %d accepted decks of %d wanted" % (len(decks), a.count))
    counts, failures = {0: 0, 1: 0, 2: 0, 3: 0}, []
    for name in decks:
        deck = os.path.join(kept, name)
        out = os.path.join(a.out, "runs", name[:-5])
        cmd = [a.talus, "run", deck, "--out", out, "--quiet",
               "--set", "run/max_steps=%d" % a.steps, "--set", "run/max_wall_time=60"]
        try:
            p = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, env=env, timeout=a.timeout)
        except subprocess.TimeoutExpired:
            failures.append("%s: no end within %g s" % (name, a.timeout))
            continue
        err = p.stderr
        if any(s in err or s in p.stdout for s in SANITIZER):
            failures.append("%s: sanitizer report\n%s" % (name, err[-3000:]))
        elif p.returncode == 0:
            counts[0] += 1
        elif p.returncode == 3:
            if os.path.isfile(os.path.join(out, "checkpoint.h5")):
                counts[3] += 1
            else:
                failures.append("%s: exit 3 (stopped) without %s/checkpoint.h5" % (name, out))
        elif p.returncode in (1, 2) and "talus: " in err:
            counts[p.returncode] += 1
        else:
            failures.append("%s: exit %d without a talus message\n%s" % (name, p.returncode, err[-3000:]))
    print("run_accepted: %d accepted decks run up to %d steps: %d ended, %d stopped at the cap with a checkpoint, "
          "%d refused (exit 2), %d faulted (exit 1), %d broke the contract"
          % (len(decks), a.steps, counts[0], counts[3], counts[2], counts[1], len(failures)))
    for f in failures:
        print("run_accepted: " + f)
    if counts[0] + counts[3] == 0:
        print("run_accepted: no deck ran: the sample tests nothing")
        return 1
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

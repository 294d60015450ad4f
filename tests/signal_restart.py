#!/usr/bin/env python3
"""A run stopped by SIGTERM or SIGINT in its collapse writes a checkpoint and exits 3, and
--restart continues it bit for bit: the grains' and (immersed) the fluid's state hashes and
series.csv byte for byte as the uninterrupted run's. The signal is sent a moment after the
run's progress shows the collapse, so it lands at an arbitrary step of it.
usage: signal_restart.py TALUS DECK OUT [key=value ...]"""
import json, os, shutil, signal, subprocess, sys, time

talus, deck, out = sys.argv[1:4]
sets = [a for kv in sys.argv[4:] for a in ("--set", kv)]
base = [talus, "run", deck, "--quiet", "--kokkos-threads=1"] + sets


def run(path, *extra):
    r = subprocess.run(base + ["--out", path] + list(extra), capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"{path}: exit {r.returncode}: {r.stdout}{r.stderr}")


def result(path):
    s = json.load(open(os.path.join(path, "summary.json")))
    return {k: s.get(k) for k in ("state_hash", "fluid.state_hash", "steps")}, open(os.path.join(path, "series.csv"), "rb").read()


full = os.path.join(out, "full")
shutil.rmtree(out, ignore_errors=True)
os.makedirs(out)
run(full)
want, want_series = result(full)
for sig in (signal.SIGTERM, signal.SIGINT):
    path = os.path.join(out, sig.name)
    # Progress lines every 0.05 s of wall: the first of the collapse says it has begun.
    p = subprocess.Popen([a for a in base if a != "--quiet"] + ["--out", path, "--set", "run/progress_every=0.05"],
                         stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    for line in p.stdout:
        if line.startswith("collapse  t ="):
            time.sleep(0.1)
            p.send_signal(sig)
            break
    p.stdout.read()
    rc = p.wait()
    if rc != 3 or not os.path.exists(os.path.join(path, "checkpoint.h5")):
        sys.exit(f"{path}: {sig.name} in the collapse should exit 3 with a checkpoint (exit {rc}; the collapse too short?)")
    log = open(os.path.join(path, "log.txt")).read()
    if "release at" not in log:
        sys.exit(f"{path}: {sig.name} landed before the release")
    stopped = json.load(open(os.path.join(path, "summary.json"))).get("steps")
    run(path, "--restart")
    got, got_series = result(path)
    if got != want or got_series != want_series:
        sys.exit(f"{path}: resumed after {sig.name} (stopped at step {stopped}) gives {got}, series "
                 f"{'equal' if got_series == want_series else 'different'}; uninterrupted {want}")
    print(f"{sig.name} at step {stopped} of {want['steps']}: resumed bit for bit ({got})")

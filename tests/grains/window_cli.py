#!/usr/bin/python3
"""A run's window (run/export_window_step) read back by perf/bench_window.

1. The tiny column stopped by run/max_steps at the step it exports: bench_window with 0
   steps rebuilds exactly the state talus had there (the same state hash, bit for bit);
2. 150 steps from the window on 1 and 2 threads end in the same state (the solver's
   determinism holds from a window's cold start too);
3. a window cut short is refused with exit 2 and a message naming its line.
usage: window_cli.py TALUS BENCH_WINDOW DECK OUT
"""
import json
import os
import shutil
import subprocess
import sys

talus, bench_exe, deck, out = sys.argv[1:5]
MAX = 3800  # steps of the run, into the collapse of the tiny column (stage 3 from step 3540)


def run(extra):
    shutil.rmtree(out, ignore_errors=True)
    r = subprocess.run([talus, "run", deck, "--out", out, "--quiet", "--kokkos-threads=1",
                        "--set", f"run/max_steps={MAX}"] + extra,
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if r.returncode != 3:
        sys.exit(f"FAIL: the run should stop at run/max_steps (exit 3), got {r.returncode}:\n{r.stdout[-2000:]}")
    with open(os.path.join(out, "summary.json")) as f:
        return json.load(f)


# The step the run stops at (run/max_steps counts this invocation's steps; the step index
# counts every stage's), then the same run writing its window there.
STEP = int(run([])["steps"])
s = run(["--set", f"run/export_window_step={STEP}"])
window = os.path.join(out, "window.txt")
if not os.path.isfile(window):
    sys.exit("FAIL: no window.txt at run/export_window_step")


def bench(steps, threads, path=window):
    b = subprocess.run([bench_exe, path, str(steps), f"--kokkos-threads={threads}"],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    return b.returncode, b.stdout.strip().split(",")[-1] if b.stdout.strip() else "", b.stderr


rc, h0, err = bench(0, 1)
if rc != 0 or h0 != s["state_hash"]:
    sys.exit(f"FAIL: the window read back is state {h0} (exit {rc}, {err}), talus was at {s['state_hash']}")
print(f"ok: the window rebuilds talus' state at step {STEP}: {h0}")
_, h1, _ = bench(150, 1)
_, h2, _ = bench(150, 2)
if not h1 or h1 != h2:
    sys.exit(f"FAIL: 150 steps from the window: {h1} on 1 thread, {h2} on 2")
if h1 == h0:
    sys.exit("FAIL: 150 steps did not move the state")
print(f"ok: 150 steps from the window end in {h1} on 1 and 2 threads")
with open(window) as f:
    lines = f.readlines()
cut = os.path.join(out, "cut.txt")
with open(cut, "w") as f:
    f.writelines(lines[: len(lines) - 3])
rc, _, err = bench(10, 1, cut)
if rc != 2 or "window line" not in err:
    sys.exit(f"FAIL: a window cut short: exit {rc}, '{err.strip()}'")
print(f"ok: a window cut short is refused: {err.strip()}")

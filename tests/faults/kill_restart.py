#!/usr/bin/env python3
"""SIGKILL a run at random moments; the folder must stay resumable and lose nothing.

A small column writes a checkpoint every step and a snapshot every 10 steps, so many kills
land inside a write. After each kill: checkpoint.h5 (if any) is whole for HDF5, its step
never goes back, every snapshot file and grains.xdmf under its final name is whole. The run
is then resumed with --restart (killed again later, and must say it resumed); after the last
kill it runs to the end: status done, series.csv rows in time order with none missing, every
snapshot file in grains.xdmf once and in order, no temporary file left. Whether it also ends
bit for bit as the uninterrupted run is printed (--bitwise, which the ctest passes, requires
it). An immersed deck also writes fluid snapshots (fluid_*.h5, fluid.xdmf) and checkpoints its
fluid state: the same checks hold for them, and --bitwise requires the fluid's hash too. The seed (TALUS_FAULT_SEED, else --seed) is
printed: a failure reruns with it.
"""
import argparse
import json
import os
import random
import re
import shutil
import signal
import subprocess
import sys
import time
import xml.etree.ElementTree as ET

# A checkpoint every step; 100 snapshots, whose index (grains.xdmf) outgrows 64 KiB.
SETS = ["run/checkpoint_every=0.0002", "run/snapshot_every=0.01", "run/progress_every=0"]
checked = set()  # (snapshot, mtime, size) already found whole


def fail(msg):
    sys.exit("FAIL: " + msg)


def h5_whole(checker, path):
    r = subprocess.run([checker, path], stdout=subprocess.PIPE, text=True)
    if r.returncode != 0:
        fail("%s is not whole: %s" % (path, r.stdout.strip()))
    m = re.search(r"step (\d+)", r.stdout)
    return int(m.group(1)) if m else None


def check_folder(checker, run):
    """Every file under its final name is whole; returns (checkpoint step, temporaries)."""
    step = None
    if os.path.exists(run + "/checkpoint.h5"):
        step = h5_whole(checker, run + "/checkpoint.h5")
    snaps = run + "/snapshots"
    names = sorted(os.listdir(snaps)) if os.path.isdir(snaps) else []
    for n in names:
        st = os.stat(snaps + "/" + n)
        if re.fullmatch(r"(grains|fluid)_(\d+|mesh)\.h5", n) and (n, st.st_mtime_ns, st.st_size) not in checked:
            h5_whole(checker, snaps + "/" + n)
            checked.add((n, st.st_mtime_ns, st.st_size))
    for index in ("grains.xdmf", "fluid.xdmf"):
        if index not in names:
            continue
        try:
            doc = ET.parse(snaps + "/" + index)
        except ET.ParseError as e:
            fail("%s is not whole XML: %s" % (index, e))
        for item in doc.iter("DataItem"):
            if not os.path.exists(snaps + "/" + item.text.strip().split(":")[0]):
                fail("%s names a missing file %s" % (index, item.text))
    if os.path.exists(run + "/summary.json"):
        json.load(open(run + "/summary.json"))
    temps = [n for d, _, fs in os.walk(run) for n in fs if ".tmp" in n]
    return step, temps


def temporaries(run):
    """The temporary files (a write in progress) in the run folder and its snapshots."""
    out = []
    for d in (run, run + "/snapshots"):
        try:
            out += [n for n in os.listdir(d) if ".tmp." in n]
        except FileNotFoundError:
            pass
    return out


def lost_rows(run, ref):
    """series.csv rows in time order (a stage end repeats its time), about as many as uninterrupted."""
    t = [float(r.split(",")[0]) for r in open(run + "/series.csv").read().split("\n")[1:] if r]
    n = len(open(ref + "/series.csv").read().split("\n")) - 2
    out = ["series.csv times go back at row %d" % (i + 1) for i in range(1, len(t)) if t[i] < t[i - 1]]
    return out[:3] + (["series.csv has %d rows, the uninterrupted run %d" % (len(t), n)]
                      if abs(len(t) - n) > 0.5 * n else [])


def lost_snapshots(run, ref):
    """Every snapshot written is in its index (grains.xdmf, fluid.xdmf), once, in time order, its file there."""
    out = []
    for kind in ("grains", "fluid"):
        index = run + "/snapshots/%s.xdmf" % kind
        if kind == "fluid" and not os.path.exists(ref + "/snapshots/fluid.xdmf"):
            continue
        times = [float(e.get("Value")) for e in ET.parse(index).iter("Time")]
        files = sorted(f for f in os.listdir(run + "/snapshots") if re.fullmatch(kind + r"_\d+\.h5", f))
        if len(times) != len(files):
            out.append("%d %s snapshot files, %d in %s.xdmf" % (len(files), kind, len(times), kind))
        out += ["%s.xdmf times go back at %d" % (kind, i) for i in range(1, len(times)) if times[i] <= times[i - 1]]
    return out


def same_files(run, ref):
    files = ["series.csv", "snapshots/grains.xdmf"]
    if os.path.exists(ref + "/snapshots/fluid.xdmf"):
        files.append("snapshots/fluid.xdmf")
    return all(open(run + "/" + f).read() == open(ref + "/" + f).read() for f in files)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--talus", required=True)
    ap.add_argument("--checker", required=True)
    ap.add_argument("--deck", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--kills", type=int, default=20)
    ap.add_argument("--seed", type=int, default=11)
    ap.add_argument("--start-step", type=int, default=0,
                    help="each chain first runs this many steps (stopped with a checkpoint), so the kills land after")
    ap.add_argument("--bitwise", action="store_true", help="also require the uninterrupted state, bit for bit")
    ap.add_argument("--min-mid-write", type=int, default=1,
                    help="fail unless at least this many kills left a temporary file (landed inside a write)")
    ap.add_argument("--default-checkpoints", action="store_true",
                    help="keep the deck's checkpoint interval (0: at the end only), so a kill loses the run so far "
                         "and it starts again; kills are timed from the first snapshot")
    a = ap.parse_args()
    seed = int(os.environ.get("TALUS_FAULT_SEED", a.seed))
    print("seed %d (rerun with TALUS_FAULT_SEED=%d)" % (seed, seed), flush=True)
    rng = random.Random(seed)
    shutil.rmtree(a.out, ignore_errors=True)
    os.makedirs(a.out)
    base = [a.talus, "run", a.deck, "--kokkos-threads=1"]
    sets = [s for s in SETS if not (a.default_checkpoints and s.startswith("run/checkpoint_every"))]
    for s in sets + ["column/sample_dir=" + a.out + "/samples"]:
        base += ["--set", s]

    ref = a.out + "/reference"
    subprocess.run(base + ["--out", ref, "--quiet"], check=True)
    want = json.load(open(ref + "/summary.json"))
    # Each kill lets the run step for up to 1.2/kills of its stepping time (about 0.6 of the
    # run in all), counted from its first checkpoint write, so start-up and load do not matter.
    span = 1.2 * want["run.stepping_seconds"] * (1 - a.start_step / want["steps"]) / a.kills
    print("uninterrupted run: %d steps, %.1f s stepping" % (want["steps"], want["run.stepping_seconds"]), flush=True)

    kills, mid_write, chains = 0, 0, 0
    while kills < a.kills:  # a chain ends when its run ends: by itself, or after the last kill
        chains += 1
        run, last_step = "%s/run_%d" % (a.out, chains), -1
        if a.start_step:  # e.g. past the release of an immersed column, where the fluid is checkpointed
            r = subprocess.run(base + ["--out", run, "--quiet", "--set", "run/max_steps=%d" % a.start_step])
            if r.returncode != 3:
                fail("the run to step %d should stop with a checkpoint (exit %d)" % (a.start_step, r.returncode))
        while True:
            ckpt = run + "/checkpoint.h5"
            restart = os.path.exists(ckpt)
            # the kill is timed from the next write of the checkpoint (or of the first snapshot)
            marker = run + "/snapshots/grains_000001.h5" if a.default_checkpoints else ckpt
            before = os.stat(marker).st_mtime_ns if os.path.exists(marker) else None
            log = "%s/stdout_%02d.txt" % (a.out, kills)
            p = subprocess.Popen(base + ["--out", run] + (["--restart"] if restart else []),
                                 stdout=open(log, "w"), stderr=subprocess.STDOUT)
            if kills < a.kills:
                while p.poll() is None and (not os.path.exists(marker) or os.stat(marker).st_mtime_ns == before):
                    time.sleep(0.005)
                if a.kills - kills <= 4 and mid_write < a.min_mid_write:
                    # the last kills, while none has landed inside a write: aimed, the moment a
                    # temporary file shows (writes are short, random delays may all miss them)
                    while p.poll() is None and not temporaries(run):
                        pass
                else:
                    time.sleep(rng.uniform(0.0, span))
                p.send_signal(signal.SIGKILL)
            rc = p.wait()
            if restart and rc in (0, -signal.SIGKILL) and "resumed from" not in open(log).read():
                fail("--restart did not resume from the checkpoint (%s)" % log)
            if rc == 0:
                break
            if rc != -signal.SIGKILL:
                fail("exit %d (%s)" % (rc, log))
            kills += 1
            step, temps = check_folder(a.checker, run)
            mid_write += bool(temps)
            if step is not None and step < last_step:
                fail("kill %d: the checkpoint went back from step %d to %d" % (kills, last_step, step))
            last_step = step if step is not None else last_step
            print("kill %2d: checkpoint step %s, temporaries %s" % (kills, step, temps or "none"), flush=True)
        if check_folder(a.checker, run)[1]:
            fail("temporary files are left after the run ended")
        done = json.load(open(run + "/summary.json"))
        if done["status"] != "done":
            fail("run %d ended with status %s" % (chains, done["status"]))
        lost = lost_rows(run, ref) + lost_snapshots(run, ref)
        if lost:
            fail("run %d lost output: %s" % (chains, "; ".join(lost)))
        same = (done["state_hash"] == want["state_hash"] and done.get("fluid.state_hash") == want.get("fluid.state_hash")
                and same_files(run, ref))
        if a.bitwise and not same:
            fail("run %d ends in state %s, the uninterrupted one in %s" % (chains, done["state_hash"], want["state_hash"]))
        print("run %d ended: every series row and snapshot there; state %s %s the uninterrupted %s"
              % (chains, done["state_hash"], "equal to" if same else "NOT bit for bit", want["state_hash"]), flush=True)
    print("%d kills (%d inside a write) over %d runs, every one resumed and ended: nothing lost"
          % (kills, mid_write, chains))
    if mid_write < a.min_mid_write:
        fail("only %d of %d kills landed inside a write (wanted >= %d): the test did not try what it names"
             % (mid_write, kills, a.min_mid_write))

if __name__ == "__main__":
    main()

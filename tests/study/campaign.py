#!/usr/bin/python3
"""Campaign tests (talus study / talus sweep, src/app/campaign.cpp) on the tiny study.

  campaign.py TALUS MPIRUN OUT seq     the tiny study in one process: the reference
  campaign.py TALUS MPIRUN OUT ranks   mpirun -n 2 study == the sequential study: every
                                       run's state hashes, runs.csv but wall times; both
                                       groups ran jobs; dry and immersed share a sample
  campaign.py TALUS MPIRUN OUT groups  mpirun -n 4 --ranks-per-run 2 == mpirun -n 2 (one
                                       group of 2): each group's fluid on its own ranks
  campaign.py TALUS MPIRUN OUT list    --list through xargs -P 2, then --table == the
                                       sequential study's runs.csv and hashes
  campaign.py TALUS MPIRUN OUT kill    kill -9 in the middle of a run (a run done, one
                                       with a checkpoint), the same command again: done
                                       runs skipped, the checkpointed one resumed, the
                                       same hashes and table as uninterrupted
  campaign.py TALUS MPIRUN OUT stale   the study moved: the same table; an override edited:
                                       the runs start afresh, not resumed
  campaign.py TALUS MPIRUN OUT sweep   mpirun -n 2 sweep over 4 points == sequential
"""
import csv
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
STUDY = os.path.join(HERE, "tiny.yaml")
TIMING = ("seconds", "wall")  # columns that differ from one run of the same work to the next


def run(cmd, **kw):
    print("+", " ".join(cmd), flush=True)
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, **kw)
    if p.returncode != 0:
        print(p.stdout)
        sys.exit(f"FAIL: exit {p.returncode}: {' '.join(cmd)}")
    return p.stdout


def table(path, drop_timing=True):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    keep = [i for i, h in enumerate(rows[0]) if not (drop_timing and any(t in h for t in TIMING))]
    return [[r[i] for i in keep] for r in rows]


def hashes(out):
    """run folder -> (state_hash, fluid.state_hash) of every run under out."""
    found = {}
    for root, _, files in os.walk(out):
        if "summary.json" in files and os.path.basename(os.path.dirname(root)) != "samples":
            with open(os.path.join(root, "summary.json")) as f:
                s = json.load(f)
            found[os.path.relpath(root, out)] = (s.get("state_hash"), s.get("fluid.state_hash"), s.get("status"))
    return found


def same(a, b, what):
    if a != b:
        for x, y in zip(a, b):
            if x != y:
                print("  differs:", x, "\n       vs:", y)
        sys.exit(f"FAIL: {what}")
    print(f"ok: {what}")


def sequential(talus, out):
    """The reference: the tiny study in one process (made by the `seq` fixture)."""
    ref = os.path.join(out, "seq")
    if not os.path.exists(os.path.join(ref, "runs.csv")):
        sys.exit(f"FAIL: no reference study in {ref} (run the `seq` step first)")
    return ref


def test_seq(talus, mpirun, out):
    ref = os.path.join(out, "seq")
    shutil.rmtree(ref, ignore_errors=True)
    run([talus, "study", STUDY, "--out", ref, "--kokkos-threads=1"])
    # The table step drew the figures and checked the claims from the runs.
    figs = set(os.listdir(os.path.join(ref, "figures")))
    for f in ("fig6_runout_height.png", "fig9_times_theta.png", "fig10_runout_theta.png", "fig13_eq12.png"):
        if f not in figs:
            sys.exit(f"FAIL: no {f} among the study's figures {sorted(figs)}")
    with open(os.path.join(ref, "claims.md")) as f:
        claims = f.read()
    if "| # | section |" not in claims or "brick wall" not in claims:
        sys.exit("FAIL: claims.md has no claims table")
    print(f"ok: the reference study in {ref}, its figures and claims")


def check_against(ref, other, what):
    same(table(os.path.join(ref, "runs.csv")), table(os.path.join(other, "runs.csv")), f"{what}: runs.csv but wall times")
    h_ref, h_other = hashes(ref), hashes(other)
    if len(h_ref) != 8 or any(v[2] != "done" for v in h_ref.values()):
        sys.exit(f"FAIL: the sequential study has {len(h_ref)} runs, not 8 done: {h_ref}")
    same(sorted(h_ref.items()), sorted(h_other.items()), f"{what}: every run's state hashes")


def test_ranks(talus, mpirun, out):
    ref = sequential(talus, out)
    par = os.path.join(out, "np2")
    shutil.rmtree(par, ignore_errors=True)
    log = run(mpirun + ["2", talus, "study", STUDY, "--out", par, "--ranks-per-run", "1", "--kokkos-threads=1"])
    check_against(ref, par, "mpirun -n 2 against sequential")
    for g in ("group 0:", "group 1:"):
        if g not in log:
            sys.exit(f"FAIL: no job ran in {g[:-1]} of 2:\n{log}")
    # Dry and immersed runs of one seed are one job: one sample file for each pair.
    samples = [f for f in os.listdir(os.path.join(par, "samples")) if f.endswith(".h5")]
    if len(samples) != 4:
        sys.exit(f"FAIL: {len(samples)} samples for 4 dry/immersed pairs: {samples}")
    print("ok: both groups ran jobs; 4 samples for 8 runs")


def test_list(talus, mpirun, out):
    ref = sequential(talus, out)
    lst = os.path.join(out, "list")
    shutil.rmtree(lst, ignore_errors=True)
    cmds = run([talus, "study", STUDY, "--out", lst, "--kokkos-threads=1", "--list"]).strip().splitlines()
    if len(cmds) != 4 or len({c.split("--job ")[1] for c in cmds}) != 4:
        sys.exit(f"FAIL: --list gave {len(cmds)} commands, expected 4 distinct jobs:\n" + "\n".join(cmds))
    if os.path.exists(lst) and os.listdir(lst):
        sys.exit("FAIL: --list ran something")
    subprocess.run(["xargs", "-d", "\n", "-P", "2", "-n", "1", "sh", "-c"], input="\n".join(cmds) + "\n",
                   text=True, check=True, stdout=subprocess.DEVNULL)
    run([talus, "study", STUDY, "--out", lst, "--kokkos-threads=1", "--table"])
    check_against(ref, lst, "--list | xargs -P 2, then --table, against sequential")


def test_kill(talus, mpirun, out):
    ref = sequential(talus, out)
    cmd = [talus, "study", STUDY, "--kokkos-threads=1"]
    for attempt in range(6):
        k = os.path.join(out, f"kill{attempt}")
        shutil.rmtree(k, ignore_errors=True)
        p = subprocess.Popen(cmd + ["--out", k], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                             start_new_session=True)
        # Kill when a run is done and another has a checkpoint but no summary yet.
        caught, t0 = None, time.time()
        while p.poll() is None and time.time() - t0 < 300:
            done = [r for r, v in hashes(k).items() if v[2] == "done"]
            mid = []
            for root, _, files in os.walk(k):
                if "checkpoint.h5" in files and "summary.json" not in files:
                    mid.append(os.path.relpath(root, k))
            if done and mid and time.time() - t0 > 0.3 * attempt:
                os.killpg(p.pid, signal.SIGKILL)
                caught = (done, mid)
                break
            time.sleep(0.02)
        p.wait()
        if caught:
            break
    if not caught:
        sys.exit("FAIL: never caught a run between checkpoints")
    done, mid = caught
    print(f"killed -9 with {done} done and {mid} checkpointed")
    log = run(cmd + ["--out", k])
    for r in done:
        if f"{r} skipped (done before)" not in log:
            sys.exit(f"FAIL: the finished run {r} was not skipped:\n{log}")
    for r in mid:
        with open(os.path.join(k, r, "log.txt")) as f:
            if "resum" not in f.read():
                sys.exit(f"FAIL: {r} did not resume from its checkpoint (log.txt)")
    check_against(ref, k, "killed -9 and started again, against uninterrupted")


def test_groups(talus, mpirun, out):
    """4 ranks in 2 groups of 2: each immersed run's fluid is distributed over its own group
    (over the world it would deadlock or mix two runs), so every run ends bit for bit as in
    a world of 2 ranks, one group (the grains are replicated: the dry runs as on 1 rank)."""
    ref = sequential(talus, out)
    sel = ["--select", "group=random", "--ranks-per-run", "2", "--kokkos-threads=1"]
    one, two = os.path.join(out, "groups1"), os.path.join(out, "groups2")
    for d in (one, two):
        shutil.rmtree(d, ignore_errors=True)
    run(mpirun + ["2", talus, "study", STUDY, "--out", one] + sel)
    log = run(mpirun + ["4", talus, "study", STUDY, "--out", two] + sel)
    for grp in ("group 0:", "group 1:"):
        if grp not in log:
            sys.exit(f"FAIL: no job ran in {grp[:-1]} of 2:\n{log}")
    with open(os.path.join(two, "runs.csv")) as f:
        got = list(csv.DictReader(f))
    if len(got) != 4 or any(r["ranks"] != "2" for r in got):
        sys.exit(f"FAIL: expected the 4 random runs, each on its group's 2 ranks: {got}")
    same(table(os.path.join(one, "runs.csv")), table(os.path.join(two, "runs.csv")),
         "2 groups of 2 ranks against 1 group of 2: runs.csv but wall times")
    h1, h2, h_seq = hashes(one), hashes(two), hashes(ref)
    same(sorted(h1.items()), sorted(h2.items()), "2 groups of 2 ranks against 1 group of 2: state and fluid hashes")
    for r in got:
        if r["condition"] == "dry" and h2[r["run"]] != h_seq[r["run"]]:
            sys.exit(f"FAIL: dry {r['run']} on 2 ranks: {h2[r['run']]} against {h_seq[r['run']]} on 1")
    print("ok: both groups ran jobs; the dry runs as on 1 rank")


def test_stale(talus, mpirun, out):
    """A run folder made by another deck is neither skipped nor resumed: the study's runs
    with an edited override start afresh, then are skipped as done."""
    ref = sequential(talus, out)
    st = os.path.join(out, "stale")
    shutil.rmtree(st, ignore_errors=True)
    shutil.copytree(ref, st)
    # The same study moved to another folder (or gathered from other machines) is the same
    # study, though the sample cache's path in its decks moved with it: done, not stale.
    run([talus, "study", STUDY, "--out", st, "--kokkos-threads=1", "--table"])
    same(table(os.path.join(ref, "runs.csv")), table(os.path.join(st, "runs.csv")), "the study moved: runs.csv")
    cmd = [talus, "study", STUDY, "--out", st, "--kokkos-threads=1", "--select", "group=random",
           "--set", "column/max_time=0.3"]
    # The table of the edited study, before it reruns: the old folders hold no result of it.
    run(cmd + ["--table"])
    with open(os.path.join(st, "runs.csv")) as f:
        stale = list(csv.DictReader(f))
    if len(stale) != 4 or any(r["status"] != "stale (deck changed)" or r["runout"] != "nan" for r in stale):
        sys.exit(f"FAIL: the table of runs whose deck changed: {stale}")
    log = run(cmd)
    if log.count("its deck changed since it ran") != 4:
        sys.exit(f"FAIL: 4 runs had their deck changed, the log says:\n{log}")
    with open(os.path.join(st, "runs.csv")) as f:
        rows = list(csv.DictReader(f))
    if len(rows) != 4 or any(float(r["t_f_tau"]) * 0 != 0 for r in rows):
        sys.exit(f"FAIL: the rerun study's table: {rows}")
    for r in rows:
        with open(os.path.join(st, r["run"], "summary.json")) as f:
            t_f = json.load(f)["collapse.t_f"]
        if t_f > 0.3 + 1e-9:
            sys.exit(f"FAIL: {r['run']} ran {t_f} s after the release, past the new column/max_time 0.3")
    again = run(cmd)
    if again.count("skipped (done before)") != 4:
        sys.exit(f"FAIL: the same command again did not skip the 4 runs:\n{again}")
    # Folders written by an older talus, whose deck.yaml lacks keys added since (at their
    # defaults they are the old behaviour): skipped as done, not rerun.
    for r in rows:
        path = os.path.join(st, r["run"], "deck.yaml")
        with open(path) as f:
            lines = f.readlines()
        kept = [ln for ln in lines if not re.match(r"\s*sleep_(speed|steps):", ln)]
        if len(kept) != len(lines) - 2:
            sys.exit(f"FAIL: {path} has no nscd/sleep_* keys to remove")
        with open(path, "w") as f:
            f.writelines(kept)
    older = run(cmd)
    if older.count("skipped (done before)") != 4:
        sys.exit(f"FAIL: the runs of an older talus (keys added since absent) were not skipped:\n{older}")
    print("ok: runs of a changed deck start afresh, then are skipped; an older talus's runs are skipped")


def test_sweep(talus, mpirun, out):
    deck = os.path.join(HERE, "decks", "dry_a1.yaml")
    grid = ["--grid", "run/seed=5,6", "--grid", "column/aspect_ratio=0.5,1", "--kokkos-threads=1",
            "--set", "column/reuse_sample=false"]
    a, b = os.path.join(out, "sweep_seq"), os.path.join(out, "sweep_np2")
    for d in (a, b):
        shutil.rmtree(d, ignore_errors=True)
    run([talus, "sweep", deck, "--out", a] + grid)
    run(mpirun + ["2", talus, "sweep", deck, "--out", b] + grid)
    ta, tb = table(os.path.join(a, "sweep.csv")), table(os.path.join(b, "sweep.csv"))
    if len(ta) != 5:
        sys.exit(f"FAIL: sweep.csv has {len(ta) - 1} rows, not 4")
    same(ta, tb, "mpirun -n 2 sweep against sequential: sweep.csv but wall times (state_hash included)")


if __name__ == "__main__":
    talus, mpirun, out, which = sys.argv[1], sys.argv[2].split("|"), sys.argv[3], sys.argv[4]
    os.makedirs(out, exist_ok=True)
    {"seq": test_seq, "ranks": test_ranks, "groups": test_groups, "stale": test_stale, "list": test_list, "kill": test_kill, "sweep": test_sweep}[which](talus, mpirun, out)

#!/usr/bin/env python3
"""Planted physics bugs: does the suite catch them?

Each mutation edits the source of a copy of this tree (one physics term changed), the copy
is rebuilt, and the tests of the chosen labels run, the cheapest first (by CTest's measured
costs), until one fails. A mutation is caught when a test that passes on the unmutated
source fails on the mutated one: the catching tests are rerun on the restored copy at the
end, and one that fails there too does not count. Exit 0 when every mutation is caught.

  tests/mutants/mutants.py [--work DIR] [--only NAME ...] [--all] [--report FILE]
  tests/mutants/mutants.py --list

The copy and its build live in --work (default $TMPDIR/talus-mutants) and are kept between
runs, so a second run rebuilds only what each mutation touches. docs/reliability.md
"Planted physics bugs" holds the last table.
"""
import argparse
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor, FIRST_COMPLETED, wait

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


class Mutation:
    def __init__(self, name, what, edits):
        self.name, self.what, self.edits = name, what, edits  # edits: [(file, old, new)]


# Each edit must match its file exactly once (checked before anything is built).
MUTATIONS = [
    Mutation("grain_friction", "grain-grain friction coefficient halved",
             [("kernels/grains/detect.hpp", "c.mu(slot) = mu_table(dmat(i) * nmat + dmat(col));",
               "c.mu(slot) = 0.5 * mu_table(dmat(i) * nmat + dmat(col));")]),
    Mutation("wall_friction", "grain-wall friction coefficient halved",
             [("kernels/grains/detect.hpp", "c.mu(slot) = mu_table(dmat(i) * nmat + smat(col - nd));",
               "c.mu(slot) = 0.5 * mu_table(dmat(i) * nmat + smat(col - nd));")]),
    Mutation("gravity", "vertical gravity 5 % weaker in the free velocity",
             [("kernels/grains/integrate.hpp", "v(k, 1) + dt * (gy + im(k) * force(k, 1))",
               "v(k, 1) + dt * (0.95 * gy + im(k) * force(k, 1))")]),
    Mutation("drag_exponent", "porosity exponent of the drag -1.8 -> -1.6",
             [("kernels/coupling/drag.hpp", "pow(phi, -1.8)", "pow(phi, -1.6)")]),
    Mutation("drag_coefficient", "Dallavalle's 4.8 -> 4.0",
             [("kernels/coupling/drag.hpp", "+ 4.8 * Kokkos", "+ 4.0 * Kokkos")]),
    Mutation("porosity", "solid fraction on the nodes 10 % low",
             [("kernels/coupling/porosity.hpp", "double p = 1.0 - solid / na(n);",
               "double p = 1.0 - 0.9 * solid / na(n);")]),
    Mutation("buoyancy", "the fluid does not feel gravity (no hydrostatic pressure gradient)",
             [("src/coupling/immersed.cpp", "cfg.gravity[1] = g[1];", "cfg.gravity[1] = 0.0;")]),
    Mutation("pore_pressure_force", "pressure-gradient force on a disk halved",
             [("kernels/coupling/forces.hpp", "const double vol = M_PI * radius(i) * radius(i);",
               "const double vol = 0.5 * M_PI * radius(i) * radius(i);")]),
    Mutation("moreau_jean_theta", "theta 1 -> 0.5 in the gap prediction (gap + theta dt U_n >= 0)",
             [("kernels/grains/nscd_local.hpp", "xin += gap(k) * inv_dt;", "xin += 2.0 * gap(k) * inv_dt;"),
              ("kernels/grains/nscd_sweep.hpp", "gap(k) > 0 ? gap(k) * inv_dt : 0.0",
               "gap(k) > 0 ? 2.0 * gap(k) * inv_dt : 0.0")]),
    Mutation("delassus_rotation", "rotational terms dropped from the Delassus block",
             [("kernels/grains/nscd.hpp", "i * cross(rx, ry, dir[p][0], dir[p][1]) * cross(",
               "0.0 * i * cross(rx, ry, dir[p][0], dir[p][1]) * cross(")]),
    Mutation("substep_rule", "no sub-steps: one step whatever the grains' speed",
             [("src/grains/engine.cpp", "n = std::max(1, std::min(n, settings.max_substeps));", "n = 1;")]),
    Mutation("fluid_viscosity", "fluid viscosity doubled in the momentum equation",
             [("src/fluid/fluid_solver.cpp", "prm.eta = cfg_.viscosity;", "prm.eta = 2.0 * cfg_.viscosity;")]),
    Mutation("drag_viscosity", "viscosity doubled in the drag's Reynolds number",
             [("src/coupling/immersed.cpp", 'cp.eta = deck.num("fluid/viscosity");',
               'cp.eta = 2.0 * deck.num("fluid/viscosity");')]),
    Mutation("cluster_inertia", "grain moment of inertia without the parallel-axis term",
             [("src/grains/engine.cpp", "I += mi * (0.5 * s.radii[i] * s.radii[i] + o * o);",
               "I += mi * (0.5 * s.radii[i] * s.radii[i]);")]),
    Mutation("coulomb_direction", "sliding friction along the slip instead of against it",
             [("kernels/grains/nscd_local.hpp", "rt = -s * mu * rn;", "rt = s * mu * rn;")]),
]


def log(msg):
    print(f"[mutants] {msg}", flush=True)


def sh(cmd, cwd=None, logfile=None, env=None):
    with open(logfile, "a") if logfile else open(os.devnull, "w") as out:
        return subprocess.run(cmd, cwd=cwd, stdout=out, stderr=subprocess.STDOUT, env=env).returncode


def sync_tree(src_root, dst_root):
    """Copy the tracked files of this tree (as edited, not as committed) into dst; a file whose
    content is unchanged keeps its time stamp, so the build stays incremental."""
    files = subprocess.run(["git", "ls-files", "-z"], cwd=src_root, check=True,
                           capture_output=True).stdout.decode().split("\0")
    for f in filter(None, files):
        s, d = os.path.join(src_root, f), os.path.join(dst_root, f)
        if not os.path.isfile(s):
            continue
        with open(s, "rb") as fh:
            data = fh.read()
        if os.path.isfile(d):
            with open(d, "rb") as fh:
                if fh.read() == data:
                    continue
        os.makedirs(os.path.dirname(d), exist_ok=True)
        shutil.copy(s, d)  # a new time stamp: newer than objects built from a mutated copy


def check_edits(tree, muts):
    bad = []
    for m in muts:
        for f, old, _ in m.edits:
            n = open(os.path.join(tree, f)).read().count(old)
            if n != 1:
                bad.append(f"{m.name}: '{old}' occurs {n} times in {f} (needs exactly 1)")
    if bad:
        sys.exit("[mutants] ERROR: stale mutations:\n  " + "\n  ".join(bad))


def apply(tree, m):
    saved = {}
    for f, old, new in m.edits:
        p = os.path.join(tree, f)
        text = open(p).read()
        saved.setdefault(p, text)
        with open(p, "w") as fh:
            fh.write(text.replace(old, new, 1))
    return saved


def restore(saved):
    for p, text in saved.items():
        with open(p, "w") as fh:
            fh.write(text)


def list_tests(build, labels, slow):
    cmd = ["ctest", "-N", "-L", labels] + ([] if slow else ["-LE", "slow"])
    out = subprocess.run(cmd, cwd=build, capture_output=True, text=True, check=True).stdout
    return re.findall(r"Test\s+#\d+: (\S+)", out)


def costs(build):
    """CTest's measured seconds per test: the copy's, else this tree's build (a first run)."""
    c = {}
    for b in (os.path.join(REPO, "build"), build):
        p = os.path.join(b, "Testing", "Temporary", "CTestCostData.txt")
        if os.path.isfile(p):
            for line in open(p):
                f = line.split()
                if len(f) == 3:
                    c[f[0]] = float(f[2])
    return c


def run_test(build, name, logfile, env):
    t0 = time.time()
    rc = sh(["ctest", "-R", f"^{name}$", "--output-on-failure", "--timeout", "1800"], build, logfile, env)
    return name, rc, time.time() - t0


def run_until_caught(build, tests, jobs, want, logfile, env):
    """Run tests cheapest first, jobs at a time; stop starting new ones after `want` failures
    (want = 0: run them all). Returns (failed, run, seconds)."""
    order = sorted(tests, key=lambda t: costs(build).get(t, 1e9))
    failed, ran, t0 = [], 0, time.time()
    with ThreadPoolExecutor(jobs) as pool:
        pending, it = set(), iter(order)
        while True:
            while len(pending) < jobs and not (want and len(failed) >= want):
                t = next(it, None)
                if t is None:
                    break
                pending.add(pool.submit(run_test, build, t, logfile, env))
            if not pending:
                break
            done, pending = wait(pending, return_when=FIRST_COMPLETED)
            for fut in done:
                name, rc, _ = fut.result()
                ran += 1
                if rc != 0:
                    failed.append(name)
    return failed, ran, time.time() - t0


def main():
    # SIGTERM unwinds like an exception, so that the mutated file is restored (finally).
    signal.signal(signal.SIGTERM, lambda *_: sys.exit("[mutants] terminated"))
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--work", default=os.path.join(tempfile.gettempdir(), "talus-mutants"))
    ap.add_argument("--only", nargs="*", default=None, help="mutation names")
    ap.add_argument("--labels", default="^(physics|regression|coupling|fluid)$")
    ap.add_argument("--slow", action="store_true", help="include tests labelled slow")
    ap.add_argument("--all", action="store_true", help="run every test of each mutation (every catch)")
    ap.add_argument("--catches", type=int, default=1, help="failures to collect before stopping (default 1)")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 2)
    ap.add_argument("--report", default=None, help="JSON report (default WORK/report.json)")
    ap.add_argument("--list", action="store_true")
    a = ap.parse_args()

    muts = [m for m in MUTATIONS if a.only is None or m.name in a.only]
    if a.only and len(muts) != len(a.only):
        sys.exit(f"[mutants] ERROR: unknown mutation in {a.only}; --list shows them")
    if a.list:
        for m in MUTATIONS:
            print(f"{m.name:22s} {m.what}")
        return 0

    tree, build = os.path.join(a.work, "src"), os.path.join(a.work, "build")
    os.makedirs(tree, exist_ok=True)
    logdir = os.path.join(a.work, "logs")
    os.makedirs(logdir, exist_ok=True)
    sync_tree(REPO, tree)
    check_edits(tree, muts)

    env = dict(os.environ, OMP_PROC_BIND="false")
    if os.geteuid() == 0:
        env.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    blog = os.path.join(logdir, "build.log")
    if not os.path.isfile(os.path.join(build, "CMakeCache.txt")):
        prefix = subprocess.run(["bash", "cmake/bootstrap.sh"], cwd=tree, capture_output=True, text=True,
                                check=True).stdout.strip().splitlines()[-1]
        log(f"configuring the copy in {build} against {prefix}")
        if sh(["cmake", "-S", tree, "-B", build, "-DCMAKE_BUILD_TYPE=Release", f"-DCMAKE_PREFIX_PATH={prefix}",
               "-DCMAKE_C_COMPILER=mpicc", "-DCMAKE_CXX_COMPILER=mpicxx"], logfile=blog):
            sys.exit(f"[mutants] ERROR: configure failed, see {blog}")
    jobs = ["-j", str(os.cpu_count() or 2)]
    log("building the unmutated copy")
    if sh(["cmake", "--build", build] + jobs, logfile=blog):
        sys.exit(f"[mutants] ERROR: the unmutated copy does not build, see {blog}")
    tests = list_tests(build, a.labels, a.slow)
    log(f"{len(tests)} tests in labels {a.labels}{' (slow included)' if a.slow else ''}")

    rows = []
    for m in muts:
        mlog = os.path.join(logdir, f"{m.name}.log")
        open(mlog, "w").close()
        saved = apply(tree, m)
        t0 = time.time()
        try:
            if sh(["cmake", "--build", build] + jobs, logfile=mlog):
                sys.exit(f"[mutants] ERROR: mutation {m.name} does not compile, see {mlog}")
            tb = time.time() - t0
            failed, ran, tt = run_until_caught(build, tests, a.jobs, 0 if a.all else a.catches, mlog, env)
        finally:
            restore(saved)
        rows.append(dict(name=m.name, what=m.what, caught_by=failed, tests_run=ran, build_s=round(tb),
                         test_s=round(tt)))
        log(f"{m.name}: {'caught by ' + ', '.join(failed) if failed else 'NOT CAUGHT'} "
            f"({ran} tests, build {tb:.0f} s, tests {tt:.0f} s)")

    log("rebuilding the unmutated copy and rerunning the catching tests on it")
    if sh(["cmake", "--build", build] + jobs, logfile=blog):
        sys.exit(f"[mutants] ERROR: the restored copy does not build, see {blog}")
    catching = sorted({t for r in rows for t in r["caught_by"]})
    base_fail, _, _ = run_until_caught(build, catching, a.jobs, 0, os.path.join(logdir, "baseline.log"), env)
    for r in rows:
        r["fails_unmutated"] = [t for t in r["caught_by"] if t in base_fail]
        r["caught_by"] = [t for t in r["caught_by"] if t not in base_fail]
    report = a.report or os.path.join(a.work, "report.json")
    tmp = report + ".tmp"
    with open(tmp, "w") as fh:
        json.dump(dict(labels=a.labels, slow=a.slow, all=a.all, rows=rows), fh, indent=1)
    os.replace(tmp, report)

    print("| mutation | what | caught by | tests run | build s | tests s |")
    print("|---|---|---|---|---|---|")
    for r in rows:
        caught = ", ".join(f"`{t}`" for t in r["caught_by"]) or "**not caught**"
        if r["fails_unmutated"]:
            caught += " (fails unmutated: " + ", ".join(r["fails_unmutated"]) + ")"
        print(f"| `{r['name']}` | {r['what']} | {caught} | {r['tests_run']} | {r['build_s']} | {r['test_s']} |")
    missed = [r["name"] for r in rows if not r["caught_by"]]
    log(f"{len(rows) - len(missed)} of {len(rows)} caught; report {report}")
    if missed:
        log("NOT CAUGHT: " + ", ".join(missed))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""Tests of tools/talus_plot.py and tools/sweep_plot.py on synthetic data.

Usage: test_plots.py [TOOLS_DIR] [--keep DIR]

Builds, in a temporary folder, a fake column-collapse run (series.csv,
summary.json, snapshots/grains_NNNNNN.h5 + grains.xdmf), a fake 'bodies' run,
a run with a near-empty summary, and a sweep table following a known piecewise
power law; runs both scripts and checks their output with plain asserts.
--keep DIR writes everything into DIR instead and leaves it there.
"""
import csv
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile

import numpy as np

PY = sys.executable or "/usr/bin/python3"
G = 9.81

# synthetic laws of the sweep table
RUNOUT_SHORT = (1.5, 0.9)   # runout = 1.5 a^0.9 for a < 3
RUNOUT_TALL = (2.2, 0.6)    # runout = 2.2 a^0.6 for a >= 3
HEIGHT_SHORT = (0.95, -0.05)  # Hf/H0 for a < 1
HEIGHT_TALL = (0.95, -0.75)   # Hf/H0 for a >= 1
IMMERSED = {"runout": 0.7, "height": 1.05}  # immersed prefactors = dry ones times these
SCALING_C = 0.8             # runout = 0.8 x, x = (1/L0) rho/(rho-rho_f) sqrt(M U^2/2)
RHO, RHO_F, PHI = 1840.0, 1000.0, 0.22


# --------------------------------------------------------------------------- fake run

def smoothstep(s):
    s = np.clip(s, 0.0, 1.0)
    return s * s * (3 - 2 * s)


def column_grains(L0, H0, d, rng):
    """Grains of 3 disks laid in rows inside [0, L0] x [0, H0] with random tilts."""
    r = 0.5 * d
    length = 3 * d
    centres, angles, nd = [], [], []
    y = r
    row = 0
    while y < H0 - r:
        x = 0.5 * length + (0.25 * length if row % 2 else 0.0)
        while x < L0 - 0.5 * length:
            centres.append((x, y))
            angles.append(rng.normal(0.0, 0.35) + (math.pi if rng.random() < 0.5 else 0.0))
            nd.append(3 if rng.random() < 0.5 else 4)
            x += length * 1.05
        y += d * 1.02
        row += 1
    return np.array(centres), np.array(angles), np.array(nd)


def grain_state(c0, ang0, s, L0, H0, Lf, Hf):
    """Positions/angles at collapse progress s in [0, 1] (a plausible, not physical, flow)."""
    x0, y0 = c0[:, 0], c0[:, 1]
    eta = y0 / H0
    run = (Lf - L0) * eta ** 1.5 * (0.4 + 0.6 * x0 / L0)
    x = x0 + s * run
    y = y0 * (1 - s * (1 - Hf / H0) * eta)
    ang = ang0 * (1 - 0.8 * s * eta)
    return np.column_stack([x, y, np.zeros_like(x)]), ang


def disks_of(cxyz, ang, nd, d, body_speed):
    xs, rs, bodies, sp = [], [], [], []
    for b, (c, a, n) in enumerate(zip(cxyz, ang, nd)):
        offs = (np.arange(n) - 0.5 * (n - 1)) * d
        for o in offs:
            xs.append((c[0] + o * math.cos(a), c[1] + o * math.sin(a), 0.0))
            rs.append(0.5 * d * (1 + 0.05 * ((b * 7 + int(o / d * 3)) % 3 - 1)))
            bodies.append(b)
            sp.append(body_speed[b])
    return np.array(xs), np.array(rs), np.array(bodies), np.array(sp)


def write_snapshot(path, time, cxyz, ang, vel, nd, d):
    import h5py
    speed = np.linalg.norm(vel[:, :2], axis=1)
    dx, dr, db, ds = disks_of(cxyz, ang, nd, d, speed)
    with h5py.File(path, "w") as f:
        f.attrs["time"] = time
        f.create_dataset("disks/xyz", data=dx)
        f.create_dataset("disks/radius", data=dr)
        f.create_dataset("disks/speed", data=ds)
        f.create_dataset("disks/velocity", data=np.column_stack([ds, np.zeros((len(ds), 2))]))
        f.create_dataset("disks/body", data=db.astype(np.int32))
        f.create_dataset("grains/xyz", data=cxyz)
        f.create_dataset("grains/angle", data=ang)
        f.create_dataset("grains/velocity", data=vel)
    return len(dr)


def xdmf_grid(name, time, nd):
    """One temporal entry, as src/sim/snapshot.cpp writes it (time with 6 significant digits)."""
    def item(ds, cols):
        dims = f"{nd} {cols}" if cols > 1 else f"{nd}"
        return f'<DataItem Dimensions="{dims}" NumberType="Float" Precision="8" Format="HDF">{name}:{ds}</DataItem>'
    return (f'    <Grid Name="disks" GridType="Uniform">\n      <Time Value="{time:g}"/>\n'
            f'      <Topology TopologyType="Polyvertex" NumberOfElements="{nd}"/>\n'
            f'      <Geometry GeometryType="XYZ">{item("/disks/xyz", 3)}</Geometry>\n'
            f'      <Attribute Name="radius" Center="Node">{item("/disks/radius", 1)}</Attribute>\n'
            f'      <Attribute Name="speed" Center="Node">{item("/disks/speed", 1)}</Attribute>\n'
            "    </Grid>\n")


def xdmf_doc(grids):
    return ('<?xml version="1.0" ?>\n<Xdmf Version="3.0">\n <Domain>\n'
            '  <Grid Name="grains" GridType="Collection" CollectionType="Temporal">\n'
            + "".join(grids) + "  </Grid>\n </Domain>\n</Xdmf>\n")


def make_fake_run(run, nsnap=2, L0=0.05, H0=0.1, seed=1, full_summary=True):
    """A column-collapse run folder; nsnap snapshots spread over the collapse."""
    rng = np.random.default_rng(seed)
    os.makedirs(os.path.join(run, "snapshots"), exist_ok=True)
    d = 2.15e-3
    tau = math.sqrt(2 * H0 / G)
    t_rel = 0.5
    a = H0 / L0
    runout = 1.5 * a ** 0.9 if a < 3 else 2.2 * a ** 0.6
    Lf = L0 * (1 + runout)
    Hf = H0 * min(0.95, 0.95 * a ** -0.75)
    t_r, t_f = 2.6 * tau, 3.4 * tau
    c0, ang0, nd = column_grains(L0, H0, d, rng)
    m = len(c0)
    mass = RHO * math.pi * (0.5 * d) ** 2 * nd.sum()
    # series: deposit 0-0.3 s, settle frozen 0.3-0.4, settle 0.4-0.5, collapse 0.5-(t_rel + 4 tau)
    time = np.arange(0.0, t_rel + 4 * tau, 2e-3)
    stage = np.select([time < 0.3, time < 0.4, time < t_rel], [0, 1, 2], 3)
    tc = np.clip(time - t_rel, 0, None)
    s = smoothstep(tc / t_r)
    sdot = np.gradient(s, time)
    front = L0 + (Lf - L0) * s
    ep0 = mass * G * 0.5 * H0
    ep = ep0 - 0.6 * ep0 * smoothstep(tc / t_f)
    ep = np.where(stage == 0, ep0 * (1.3 - 0.3 * smoothstep(time / 0.3)), ep)
    ek_scale = 0.15 * ep0 * sdot / (sdot.max() or 1)
    ekx = ek_scale * smoothstep(tc / (0.5 * t_r)) ** 2
    eky = ek_scale * np.exp(-tc / (0.4 * tau)) * (tc > 0)
    ekr = 0.03 * (ekx + eky)
    theta = np.where(stage == 3, -10 * np.exp(-((tc / tau - 0.8) ** 2)) - 3 * s, np.nan)
    aniso = np.where(stage == 3, 0.15 + 0.3 * s, np.nan)
    moving = np.where(stage == 3, (m * 0.6 * smoothstep(tc / (0.3 * tau)) * (1 - smoothstep((tc - t_r) / tau))),
                      0).round()
    it = (50 + 30 * np.sin(time * 40) ** 2 + 100 * (stage == 3) * sdot / (sdot.max() or 1)).round()
    names = ["time", "step", "stage", "ep", "ekx", "eky", "ekr", "iterations", "error", "contacts",
             "colours", "penetration", "substeps", "front", "height", "theta_star", "anisotropy", "moving"]
    cols = [time, np.arange(len(time)), stage, ep, ekx, eky, ekr, it,
            1e-6 * (1 + rng.random(len(time))), (2.1 * m * (1 - 0.3 * sdot / (sdot.max() or 1))).round(),
            np.full(len(time), 6), 1e-6 * (1 + rng.random(len(time))), np.ones(len(time)),
            front, H0 - (H0 - Hf) * s, theta, aniso, moving]
    with open(os.path.join(run, "series.csv"), "w") as f:
        f.write(",".join(names) + "\n")
        for row in zip(*cols):
            f.write(",".join("nan" if not math.isfinite(v) else f"{v:.9g}" for v in row) + "\n")
    # snapshots: one in the settle stage (when nsnap > 2), then over the collapse
    snap_times = list(t_rel + np.linspace(0, t_f, nsnap if nsnap <= 2 else nsnap - 1))
    if nsnap > 2:
        snap_times = [0.45] + snap_times
    xdmf = []
    for i, t in enumerate(snap_times):
        si = float(smoothstep(max(t - t_rel, 0) / t_r))
        sd = float(6 * max(si * (1 - si), 0) / t_r)
        cxyz, ang = grain_state(c0, ang0, si, L0, H0, Lf, Hf)
        c1, _ = grain_state(c0, ang0, 1.0, L0, H0, Lf, Hf)
        vel = (c1 - grain_state(c0, ang0, 0.0, L0, H0, Lf, Hf)[0]) * sd
        name = f"grains_{i:06d}.h5"
        nd_total = write_snapshot(os.path.join(run, "snapshots", name), t, cxyz, ang, vel, nd, d)
        xdmf.append(xdmf_grid(name, t, nd_total))
    with open(os.path.join(run, "snapshots", "grains.xdmf"), "w") as f:
        f.write(xdmf_doc(xdmf))
    # summary
    xp = np.linspace(0, Lf * 1.05, 60)
    hp = np.where(xp <= Lf, Hf * (1 - (xp / Lf) ** 0.7), 0.0)
    final = grain_state(c0, ang0, 1.0, L0, H0, Lf, Hf)[1]
    fold = (np.degrees(final) + 90) % 180 - 90
    hist, _ = np.histogram(fold, bins=18, range=(-90, 90))
    summ = {
        "status": "done",
        "column.L0": L0, "column.H0": H0, "column.tau": tau,
        "collapse.t_release": t_rel, "collapse.Lf": Lf, "collapse.runout": runout, "collapse.Hf": Hf,
        "collapse.t_r": t_r, "collapse.t_f": t_f, "collapse.U_fr": (Lf - L0) / t_r * 1.4,
        "fabric.theta_star": -2.0, "fabric.anisotropy": 0.45, "fabric.histogram": hist.tolist(),
        "fabric.bins": 18, "profile.x": xp.tolist(), "profile.h": hp.tolist(), "sample.porosity": 0.23,
    }
    if not full_summary:
        summ = {"status": "done", "column.L0": None, "fabric.histogram": [], "profile.x": [0.0, 1.0]}
    with open(os.path.join(run, "summary.json"), "w") as f:
        json.dump(summ, f, indent=2)
    return summ


def make_bodies_run(run):
    """A 'bodies' scene: stage 0 throughout, no column columns, a single snapshot."""
    os.makedirs(os.path.join(run, "snapshots"), exist_ok=True)
    time = np.linspace(0, 1, 101)
    names = ["time", "step", "stage", "ep", "ekx", "eky", "ekr", "iterations", "error", "contacts",
             "colours", "penetration", "substeps"]
    ep = 0.1 * (1 - time ** 2)
    cols = [time, np.arange(101), np.zeros(101), ep, 0.01 * time, 0.05 * time ** 2, 0.001 * time,
            20 + 0 * time, 1e-7 + 0 * time, 3 + 0 * time, 2 + 0 * time, 1e-8 + 0 * time, 1 + 0 * time]
    with open(os.path.join(run, "series.csv"), "w") as f:
        f.write(",".join(names) + "\n")
        for row in zip(*cols):
            f.write(",".join(f"{v:.9g}" for v in row) + "\n")
    with open(os.path.join(run, "summary.json"), "w") as f:
        json.dump({"status": "done", "scene": "bodies"}, f)
    c = np.array([[0.0, 0.1, 0.0], [0.01, 0.2, 0.0]])
    write_snapshot(os.path.join(run, "snapshots", "grains_000000.h5"), 0.5, c, np.array([0.0, 1.0]),
                   np.array([[0.0, -1.0, 0.0], [0.0, -2.0, 0.0]]), np.array([3, 4]), 2e-3)
    # no grains.xdmf here: the times come from the HDF5 'time' attribute


# --------------------------------------------------------------------------- fake sweep

def law(a, short, tall, split):
    c, e = short if a < split else tall
    return c * a ** e


def u_front(runout, L0, H0, immersed):
    """U_fr such that runout = SCALING_C (1/L0) rho/(rho-rho_f) sqrt(M U^2/2), M = rho (1-phi) L0 H0."""
    M = RHO * (1 - PHI) * L0 * H0
    g_ratio = RHO / (RHO - RHO_F) if immersed else 1.0
    return runout / SCALING_C * L0 / g_ratio / math.sqrt(0.5 * M)


def make_fake_sweep(path):
    rows = []
    noise = [-0.05, 0.0, 0.05]  # zero-mean per (a): seed means follow the law exactly
    L0 = 0.05
    for immersed in (0, 1):
        for a in (0.125, 0.25, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0):
            for k, seed in enumerate((1, 2, 3)):
                H0 = a * L0
                ro = law(a, RUNOUT_SHORT, RUNOUT_TALL, 3.0) * (1 + noise[k])
                hf = law(a, HEIGHT_SHORT, HEIGHT_TALL, 1.0) * (1 + noise[k])
                if immersed:
                    ro *= IMMERSED["runout"]
                    hf *= IMMERSED["height"]
                U = u_front(ro, L0, H0, immersed)
                tau = math.sqrt(2 * H0 / (G * (1 - RHO_F / RHO if immersed else 1.0)))
                rows.append({"aspect_ratio": a, "seed": seed, "theta0": "random", "runout": ro,
                             "Hf_over_H0": hf, "t_r_over_tau": 2.5 + 0.3 * immersed * math.log(a + 1),
                             "t_f_over_tau": 3.5 + 0.5 * immersed * math.log(a + 1), "U_fr": U,
                             "L0": L0, "H0": H0, "immersed": immersed, "tau": tau})
    # oriented columns (excluded from the power-law fits, kept in the scaling)
    for th in (-45, 0, 45):
        a = 0.5
        ro = 0.1 if th == 0 else law(a, RUNOUT_SHORT, RUNOUT_TALL, 3.0)
        rows.append({"aspect_ratio": a, "seed": 1, "theta0": th, "runout": ro, "Hf_over_H0": 1.0,
                     "t_r_over_tau": 2.0, "t_f_over_tau": 3.0, "U_fr": u_front(ro, L0, a * L0, 0),
                     "L0": L0, "H0": a * L0,
                     "immersed": 0, "tau": 0.1})
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)


# --------------------------------------------------------------------------- checks

def run_script(script, *args):
    if script.endswith("talus_plot.py"):
        args = (*args, "--strict")  # a figure that raises fails the test
    p = subprocess.run([PY, script, *args], capture_output=True, text=True, timeout=300)
    return p.returncode, p.stdout + p.stderr


def assert_png(path):
    assert os.path.isfile(path), f"missing {path}"
    with open(path, "rb") as f:
        head = f.read(8)
    assert head == b"\x89PNG\r\n\x1a\n", f"{path} is not a PNG"
    assert os.path.getsize(path) > 2000, f"{path} is nearly empty"


def close(x, y, tol=1e-6):
    return abs(x - y) <= tol


def main():
    args = sys.argv[1:]
    keep = None
    if "--keep" in args:
        i = args.index("--keep")
        keep = args[i + 1]
        del args[i:i + 2]
    here = os.path.dirname(os.path.abspath(__file__))
    tools = os.path.abspath(args[0]) if args else os.path.join(here, "..", "..", "tools")
    plot = os.path.join(tools, "talus_plot.py")
    sweep = os.path.join(tools, "sweep_plot.py")
    assert os.path.isfile(plot) and os.path.isfile(sweep), f"scripts not found in {tools}"

    root = keep or tempfile.mkdtemp(prefix="talus_tools_")
    os.makedirs(root, exist_ok=True)
    try:
        # 1. full column run: every figure
        run = os.path.join(root, "run")
        make_fake_run(run, nsnap=2)
        rc, out = run_script(plot, run)
        assert rc == 0, f"talus_plot failed:\n{out}"
        figs = os.path.join(run, "figures")
        for name in ("front", "energies", "fabric", "polar", "profile", "solver", "grains_0", "grains_1"):
            assert_png(os.path.join(figs, name + ".png"))

        # 1b. snapshot times are read from grains.xdmf, matching the HDF5 attribute
        sys.path.insert(0, tools)
        import talus_plot
        listed = talus_plot.xdmf_times(os.path.join(run, "snapshots", "grains.xdmf"))
        assert sorted(listed) == ["grains_000000.h5", "grains_000001.h5"], listed
        for name, t in listed.items():
            t5 = talus_plot.snapshot_time(os.path.join(run, "snapshots", name))
            assert abs(t - t5) <= 1e-5 * abs(t5), (name, t, t5)
        assert len(talus_plot.Run(run).collapse_snapshots()) == 2

        # 2. missing keys: summary with nulls, empty lists, no collapse keys -> no crash
        bare = os.path.join(root, "bare")
        make_fake_run(bare, nsnap=2, full_summary=False)
        rc, out = run_script(plot, bare)
        assert rc == 0, f"talus_plot failed on a bare summary:\n{out}"
        assert "Traceback" not in out, out
        assert not os.path.exists(os.path.join(bare, "figures", "profile.png"))
        assert_png(os.path.join(bare, "figures", "solver.png"))
        assert_png(os.path.join(bare, "figures", "front.png"))  # from series.csv alone

        # 2b. no summary.json and no snapshots at all
        nosum = os.path.join(root, "nosum")
        os.makedirs(nosum, exist_ok=True)
        shutil.copy(os.path.join(run, "series.csv"), nosum)
        rc, out = run_script(plot, nosum)
        assert rc == 0 and "Traceback" not in out, out
        assert not os.path.exists(os.path.join(nosum, "figures", "grains_0.png"))

        # 2c. junk: header-only series.csv, unparsable summary.json, a corrupt snapshot
        junk = os.path.join(root, "junk")
        os.makedirs(os.path.join(junk, "snapshots"), exist_ok=True)
        with open(os.path.join(junk, "series.csv"), "w") as f:
            f.write("time,step,stage,ep,ekx,eky,ekr,iterations,error,contacts,colours,penetration,substeps\n")
        with open(os.path.join(junk, "summary.json"), "w") as f:
            f.write("{not json")
        with open(os.path.join(junk, "snapshots", "grains_000000.h5"), "wb") as f:
            f.write(b"not an hdf5 file")
        rc, out = run_script(plot, junk)
        assert rc == 0 and "Traceback" not in out, out

        # 3. bodies scene: energies, solver and renderings only
        bodies = os.path.join(root, "bodies")
        make_bodies_run(bodies)
        rc, out = run_script(plot, bodies)
        assert rc == 0 and "Traceback" not in out, out
        for name in ("energies", "solver", "grains_0"):
            assert_png(os.path.join(bodies, "figures", name + ".png"))
        for name in ("front", "fabric", "polar", "profile"):
            assert not os.path.exists(os.path.join(bodies, "figures", name + ".png")), name

        # 4. sweep table with known power laws
        table = os.path.join(root, "sweep.csv")
        make_fake_sweep(table)
        outdir = os.path.join(root, "sweep_figs")
        rc, out = run_script(sweep, table, outdir)
        assert rc == 0, f"sweep_plot failed:\n{out}"
        for name in ("runout", "height", "scaling", "times"):
            assert_png(os.path.join(outdir, name + ".png"))
        with open(os.path.join(outdir, "fits.json")) as f:
            fits = json.load(f)
        for cond in ("dry", "immersed"):
            for key, short, tall in (("runout", RUNOUT_SHORT, RUNOUT_TALL),
                                     ("height", HEIGHT_SHORT, HEIGHT_TALL)):
                fs, ft = fits[key][cond]["short"], fits[key][cond]["tall"]
                k = IMMERSED[key] if cond == "immersed" else 1.0
                assert close(fs["exponent"], short[1]), (key, cond, fs)
                assert close(fs["prefactor"], k * short[0]), (key, cond, fs)
                assert close(ft["exponent"], tall[1]), (key, cond, ft)
                assert close(ft["prefactor"], k * tall[0]), (key, cond, ft)
                assert fs["exponent_se"] is not None and fs["exponent_se"] < 1e-6, fs
        assert fits["runout"]["dry"]["short"]["n"] == 5 and fits["runout"]["dry"]["tall"]["n"] == 3
        assert fits["height"]["dry"]["short"]["n"] == 3 and fits["height"]["dry"]["tall"]["n"] == 5
        sc = fits["scaling"]["fit"]
        # eq. (12): runout = 0.8 x exactly; the theta0 = 0 short column (runout 0.1) is left out,
        # the +-45 deg columns are kept (they average into their own groups)
        assert close(sc["exponent"], 1.0) and close(sc["prefactor"], SCALING_C), sc
        assert sc["n"] == 2 * 8 + 2, sc
        rc, out = run_script(sweep, table, outdir + "_split", "--split", "2.5")
        assert rc == 0, out
        with open(os.path.join(outdir + "_split", "fits.json")) as f:
            assert json.load(f)["runout"]["split"] == 2.5

        # 5. sweep table without the optional columns: no crash, runout still fitted
        small = os.path.join(root, "sweep_small.csv")
        with open(small, "w") as f:
            f.write("aspect_ratio,seed,runout\n0.5,1,1.0\n1,1,1.9\n2,1,3.5\n4,1,5\n8,1,7\n")
        rc, out = run_script(sweep, small, outdir + "_small")
        assert rc == 0 and "Traceback" not in out, out
        assert_png(os.path.join(outdir + "_small", "runout.png"))
        assert not os.path.exists(os.path.join(outdir + "_small", "scaling.png"))
    finally:
        if keep is None:
            shutil.rmtree(root, ignore_errors=True)
    print("test_plots: all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())

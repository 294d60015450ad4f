#!/usr/bin/python3
"""Figures of one talus run.

Usage: talus_plot.py DIR [--quiet] [--strict]

Reads DIR/series.csv, DIR/summary.json and DIR/snapshots/grains_NNNNNN.h5 and
writes PNG figures into DIR/figures/:

  front.png     L(t)/L0 against t/tau over the collapse (Fig. 5 of Coppin et al. 2023)
  energies.png  E_p - E_p(t_release), E_kx, E_ky, E_kr, E_d (Fig. 12)
  fabric.png    main orientation theta* and anisotropy a of the moving grains (Fig. 7)
  polar.png     polar histograms P(theta) of grain orientations at a few instants
  profile.png   deposit profile h(x) and the initial column outline (Fig. 8)
  grains_<i>.png  disks coloured by speed at a few instants (Fig. 3)
  solver.png    NSCD iterations, contacts and penetration against time

Every figure is made only if the data it needs is present; a missing key,
column or file skips that figure and never stops the others.
"""
import argparse
import glob
import math
import os
import re
import sys
import traceback

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import talus_read  # noqa: E402

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import EllipseCollection  # noqa: E402

DPI = 120
STAGE_NAMES = {0: "deposit", 1: "settle (no rotation)", 2: "settle", 3: "collapse"}
STAGE_COLOURS = {0: "#e8eef7", 1: "#eef5e8", 2: "#f7f1e3", 3: "#ffffff"}
MAX_EXACT_DISKS = 20000  # above this, disks are drawn with scatter

talus_read.plot_style(plt, DPI)


# --------------------------------------------------------------------------- input

def num(summary, key):
    """A finite float from the summary, or None."""
    v = summary.get(key)
    if isinstance(v, bool) or v is None:
        return None
    try:
        v = float(v)
    except (TypeError, ValueError):
        return None
    return v if math.isfinite(v) else None


def arr(summary, key):
    """A float array from the summary, or None."""
    v = summary.get(key)
    if not isinstance(v, (list, tuple)) or len(v) == 0:
        return None
    try:
        return np.array([math.nan if x is None else float(x) for x in v], dtype=float)
    except (TypeError, ValueError):
        return None


def has(series, *cols):
    return all(c in series and len(series[c]) > 0 for c in cols)


def snapshot_files(run):
    files = glob.glob(os.path.join(run, "snapshots", "grains_*.h5"))

    def idx(p):
        m = re.search(r"grains_(\d+)\.h5$", p)
        return int(m.group(1)) if m else -1

    return sorted(files, key=idx)


def snapshot_time(path):
    import h5py
    try:
        with h5py.File(path, "r") as f:
            t = f.attrs.get("time")
            if t is None:
                return None
            return float(np.asarray(t).ravel()[0])
    except (OSError, KeyError, ValueError, IndexError):
        return None


def xdmf_times(path):
    """file name -> time, from the temporal collection written by talus (empty if absent)."""
    out = {}
    try:
        with open(path) as f:
            text = f.read()
    except OSError:
        return out
    for block in re.findall(r"<Grid\b[^>]*GridType=\"Uniform\"[^>]*>(.*?)</Grid>", text, flags=re.S):
        tm = re.search(r'<Time\s+Value="([^"]+)"', block)
        fm = re.search(r">\s*([^<>:\s]+\.h5):/", block)
        if tm and fm:
            try:
                out[os.path.basename(fm.group(1))] = float(tm.group(1))
            except ValueError:
                pass
    return out


def read_snapshot(path, what):
    """Datasets named in `what` (e.g. 'disks/xyz') -> dict, missing ones absent."""
    import h5py
    out = {}
    with h5py.File(path, "r") as f:
        for k in what:
            if k in f:
                out[k] = np.asarray(f[k][()])
        t = f.attrs.get("time")
        out["time"] = float(np.asarray(t).ravel()[0]) if t is not None else math.nan
    return out


def pick(items, n):
    """n items evenly spread over a list, first and last included."""
    if len(items) <= n:
        return list(items)
    idx = np.unique(np.round(np.linspace(0, len(items) - 1, n)).astype(int))
    return [items[i] for i in idx]


# --------------------------------------------------------------------------- context

class Run:
    def __init__(self, run_dir):
        self.dir = run_dir
        self.fig_dir = os.path.join(run_dir, "figures")
        self.s = talus_read.read_series(os.path.join(run_dir, "series.csv"))
        self.summary = talus_read.read_summary(os.path.join(run_dir, "summary.json"), strict=False)
        self.L0 = num(self.summary, "column.L0")
        self.H0 = num(self.summary, "column.H0")
        self.tau = num(self.summary, "column.tau")
        self.t_release = num(self.summary, "collapse.t_release")
        self.collapse = None  # boolean mask of collapse rows
        if has(self.s, "time", "stage"):
            mask = self.s["stage"] == 3
            if mask.any():
                self.collapse = mask
                if self.t_release is None:
                    self.t_release = float(self.s["time"][mask][0])
        self._snaps = None

    # collapse time axis: t/tau if tau known, else t in s
    def t_axis(self, time):
        t = np.asarray(time, dtype=float) - (self.t_release or 0.0)
        if self.tau:
            return t / self.tau
        return t

    @property
    def t_label(self):
        return r"$t/\tau$" if self.tau else r"$t$ (s)"

    def t_str(self, time):
        if self.t_release is None:
            return f"t = {time:.3g} s"
        t = time - self.t_release
        if self.tau:
            return rf"$t/\tau$ = {t / self.tau:.2f}"
        return f"t = {t:.3g} s"

    def rows(self, *cols):
        """Collapse rows of the given columns (None if unavailable)."""
        if self.collapse is None or not has(self.s, *cols):
            return None
        return [self.s[c][self.collapse] for c in cols]

    def snapshots(self):
        """[(time, path)] of all readable snapshots, sorted by time.

        Times come from snapshots/grains.xdmf when it lists the file (cheap: no HDF5 open),
        else from the 'time' attribute of the file."""
        if self._snaps is None:
            listed = xdmf_times(os.path.join(self.dir, "snapshots", "grains.xdmf"))
            snaps = []
            for p in snapshot_files(self.dir):
                t = listed.get(os.path.basename(p))
                if t is None:
                    t = snapshot_time(p)
                if t is not None:
                    snaps.append((t, p))
            snaps.sort()
            self._snaps = snaps
        return self._snaps

    def collapse_snapshots(self):
        snaps = self.snapshots()
        if self.collapse is None or self.t_release is None:
            return []
        eps = max(1e-9, 1e-5 * abs(self.t_release))  # xdmf times have 6 significant digits
        return [sp for sp in snaps if sp[0] >= self.t_release - eps]

    def save(self, fig, name):
        os.makedirs(self.fig_dir, exist_ok=True)
        path = os.path.join(self.fig_dir, name)
        fig.savefig(path, dpi=DPI, bbox_inches="tight")
        plt.close(fig)
        return path


# --------------------------------------------------------------------------- figures

def fig_front(run):
    r = run.rows("time", "front")
    if r is None:
        return None
    time, front = r
    ok = np.isfinite(front)
    if ok.sum() < 2:
        return None
    L0 = run.L0 or float(front[ok][0])
    t = run.t_axis(time[ok])
    y = front[ok] / L0
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(t, y, color="tab:red", lw=1.8, label=r"front $L(t)/L_0$")
    Lf = num(run.summary, "collapse.Lf")
    if Lf is not None:
        ax.axhline(Lf / L0, color="0.4", ls=":", lw=1, label=rf"$L_f/L_0$ = {Lf / L0:.2f}")
    for key, lab, c in (("collapse.t_r", "t_r", "tab:blue"), ("collapse.t_f", "t_f", "tab:green")):
        tv = num(run.summary, key)
        if tv is not None:
            x = tv / run.tau if run.tau else tv
            ax.axvline(x, color=c, ls="--", lw=1,
                       label=(rf"${lab}/\tau$ = {x:.2f}" if run.tau else rf"${lab}$ = {x:.3g} s"))
    U = num(run.summary, "collapse.U_fr")
    if U is not None and Lf is not None and U > 0:
        # segment of slope U_fr between 30% and 70% of the runout (definition of U_fr)
        L30 = L0 + 0.3 * (Lf - L0)
        L70 = L0 + 0.7 * (Lf - L0)
        i30 = np.argmax(front[ok] >= L30) if (front[ok] >= L30).any() else None
        if i30 is not None:
            t30 = t[i30]
            dt = (L70 - L30) / U
            dt = dt / run.tau if run.tau else dt
            ax.plot([t30, t30 + dt], [L30 / L0, L70 / L0], color="k", lw=2.5, alpha=0.5,
                    label=rf"$U^{{fr}}$ = {U:.3g} m/s")
    ax.set_xlabel(run.t_label)
    ax.set_ylabel(r"$L/L_0$")
    ax.set_title("Front position")
    ax.set_xlim(left=min(0.0, float(t[0])))
    ax.legend(loc="lower right", fontsize=9)
    fig.tight_layout()
    return run.save(fig, "front.png")


def fig_energies(run):
    cols = ["time", "ep", "ekx", "eky", "ekr"]
    if not has(run.s, *cols):
        return None
    if run.collapse is not None:
        time, ep, ekx, eky, ekr = run.rows(*cols)
        t = run.t_axis(time)
        xlabel = run.t_label
        title = "Energies during the collapse"
    else:
        time, ep, ekx, eky, ekr = (run.s[c] for c in cols)
        t = time
        xlabel = r"$t$ (s)"
        title = "Energies"
    if len(t) < 2:
        return None
    ek = ekx + eky + ekr
    ep0 = ep[0]
    ed = ep0 - ep - ek
    fig, ax = plt.subplots(figsize=(6.5, 4))
    ax.plot(t, ep - ep0, color="k", lw=1.8, label=r"$E_p - E_p(0)$")
    ax.plot(t, ekx, color="tab:red", lw=1.5, label=r"$E_{kx}$")
    ax.plot(t, eky, color="tab:blue", lw=1.5, label=r"$E_{ky}$")
    ax.plot(t, ekr, color="tab:green", lw=1.5, label=r"$E_{kr}$")
    immersed = has(run.s, "ekf", "ed")
    if immersed:  # E_p with g*, the fluid's kinetic energy counted: the run's own E_d column
        ekf, ed = run.rows("ekf", "ed") if run.collapse is not None else (run.s["ekf"], run.s["ed"])
        ax.plot(t, ekf, color="tab:cyan", lw=1.5, label=r"$E_{kf}$ (fluid)")
        ax.plot(t, ed, color="tab:purple", lw=1.8, ls="--", label=r"$E_d$ (buoyant $E_p$, with $E_{kf}$)")
    else:
        ax.plot(t, ed, color="tab:purple", lw=1.8, ls="--", label=r"$E_d = E_p(0) - E_p - E_k$")
    ax.axhline(0, color="0.5", lw=0.6)
    ax.set_xlabel(xlabel)
    ax.set_ylabel("energy per unit depth (J/m)")
    ax.set_title(title)
    ax.legend(loc="center left", bbox_to_anchor=(1.01, 0.5), fontsize=9)
    fig.tight_layout()
    out = run.save(fig, "energies.png")
    if immersed:  # grains and fluid kinetic energy on a log axis: the slow immersed creep
        fig, ax = plt.subplots(figsize=(6.5, 4))
        ax.semilogy(t, np.maximum(ek, 1e-12), color="tab:red", lw=1.5, label=r"$E_k$ grains")
        ax.semilogy(t, np.maximum(ekf, 1e-12), color="tab:cyan", lw=1.5, label=r"$E_{kf}$ fluid")
        ax.set_xlabel(xlabel)
        ax.set_ylabel("kinetic energy per unit depth (J/m)")
        ax.set_title("Kinetic energy of the grains and the fluid")
        ax.legend(fontsize=9)
        fig.tight_layout()
        run.save(fig, "kinetic.png")
    return out


def fig_fabric(run):
    r = run.rows("time", "theta_star", "anisotropy")
    if r is None:
        return None
    time, th, a = r
    ok = np.isfinite(th) | np.isfinite(a)
    if ok.sum() < 2:
        return None
    t = run.t_axis(time)
    mv = run.s["moving"][run.collapse] if has(run.s, "moving") else None
    if mv is not None and not (np.isfinite(mv).any() and np.nanmax(mv) > 0):
        mv = None
    if mv is not None:
        fig, (ax, axm) = plt.subplots(2, 1, figsize=(6.5, 4.8), sharex=True,
                                      gridspec_kw={"height_ratios": [3, 1]})
    else:
        fig, ax = plt.subplots(figsize=(6.5, 4))
        axm = None
    l1, = ax.plot(t, th, color="tab:red", lw=1.6, label=r"$\theta^*$")
    ax.set_ylabel(r"main orientation $\theta^*$ (deg)", color="tab:red")
    ax.set_ylim(-90, 90)
    ax.set_yticks(np.arange(-90, 91, 30))
    ax2 = ax.twinx()
    ax2.spines["right"].set_visible(True)
    ax2.grid(False)
    l2, = ax2.plot(t, a, color="tab:blue", lw=1.6, ls="--", label="$a$")
    ax2.set_ylabel("anisotropy $a$", color="tab:blue")
    amax = np.nanmax(a) if np.isfinite(a).any() else 1.0
    ax2.set_ylim(0, max(1.0, 1.05 * amax))
    handles = [l1, l2]
    if axm is not None:
        axm.plot(t, mv, color="0.35", lw=1.2)
        axm.set_ylabel("moving\ngrains")
        axm.set_ylim(bottom=0)
        axm.set_xlabel(run.t_label)
    else:
        ax.set_xlabel(run.t_label)
    fth = num(run.summary, "fabric.theta_star")
    fa = num(run.summary, "fabric.anisotropy")
    if fth is not None or fa is not None:
        txt = "final: " + ", ".join(
            s for s in ((rf"$\theta^*$ = {fth:.1f}°" if fth is not None else ""),
                        (f"$a$ = {fa:.2f}" if fa is not None else "")) if s)
        ax.text(0.02, 0.04, txt, transform=ax.transAxes, fontsize=9)
    ax.legend(handles=handles, loc="upper right", fontsize=9)
    ax.set_title("Fabric of the moving grains")
    fig.tight_layout()
    return run.save(fig, "fabric.png")


def fold_deg(angle_rad):
    d = np.degrees(np.asarray(angle_rad, dtype=float))
    return (d + 90.0) % 180.0 - 90.0


def fig_polar(run, nbins=18, nframes=4):
    panels = []  # (title, bin edges deg, relative frequency)
    snaps = run.collapse_snapshots()
    if snaps:
        chosen = pick(snaps, nframes)
        data = []
        for t, p in chosen:
            try:
                d = read_snapshot(p, ["grains/angle", "grains/xyz"])
            except OSError:
                continue
            if "grains/angle" in d and d["grains/angle"].size:
                data.append((t, d))
        # moving grains: displaced more than one disk diameter between first and last
        moving = None
        if len(data) >= 2:
            first, last = data[0][1], data[-1][1]
            if ("grains/xyz" in first and "grains/xyz" in last
                    and first["grains/xyz"].shape == last["grains/xyz"].shape):
                dmin = 2.0 * radius_guess(run)
                disp = np.linalg.norm(last["grains/xyz"][:, :2] - first["grains/xyz"][:, :2], axis=1)
                m = disp > dmin
                if m.sum() >= 10:
                    moving = m
        edges = np.linspace(-90, 90, nbins + 1)
        for t, d in data:
            ang = fold_deg(d["grains/angle"])
            if moving is not None and moving.shape == ang.shape:
                ang = ang[moving]
            h, _ = np.histogram(ang, bins=edges)
            if h.sum() > 0:
                panels.append((run.t_str(t), edges, h / h.sum()))
        sel = "moving grains" if moving is not None else "all grains"
    else:
        sel = ""
    hist = arr(run.summary, "fabric.histogram")
    if hist is not None and np.nansum(hist) > 0:
        nb = int(num(run.summary, "fabric.bins") or len(hist))
        if nb == len(hist):
            h = np.nan_to_num(hist)
            panels.append(("deposit (summary)", np.linspace(-90, 90, nb + 1), h / h.sum()))
    if not panels:
        return None
    n = len(panels)
    fig, axes = plt.subplots(1, n, figsize=(2.3 * n + 0.3, 2.9), subplot_kw={"projection": "polar"},
                             squeeze=False)
    rmax = max(float(np.max(p[2])) for p in panels) * 1.08
    for ax, (title, edges, freq) in zip(axes[0], panels):
        # an orientation is a direction: the rose shows theta and theta + 180 deg
        centres = np.radians(0.5 * (edges[1:] + edges[:-1]))
        width = np.radians(np.diff(edges))
        for shift in (0.0, np.pi):
            ax.bar(centres + shift, freq, width=width, color="tab:red", alpha=0.8,
                   edgecolor="white", lw=0.4)
        ax.set_ylim(0, rmax)
        ax.set_thetagrids([0, 30, 60, 90, 120, 150], labels=["0°", "30°", "60°", "±90°", "-60°", "-30°"],
                          fontsize=7)
        ticks = [t for t in (np.array([0.5, 1.0]) * rmax / 1.08)]
        ax.set_rticks(ticks)
        ax.set_yticklabels([f"{t:.2f}" for t in ticks], fontsize=6, color="0.35")
        ax.set_rlabel_position(112)
        ax.set_title(title, fontsize=9, pad=6)
    fig.suptitle(r"Orientation distribution $P(\theta)$, relative frequency"
                 + (f" ({sel})" if sel else ""), fontsize=10)
    fig.tight_layout()
    return run.save(fig, "polar.png")


def radius_guess(run):
    d = num(run.summary, "grains.d") or num(run.summary, "grain.d")
    if d:
        return 0.5 * d
    snaps = run.snapshots()
    if snaps:
        try:
            r = read_snapshot(snaps[0][1], ["disks/radius"]).get("disks/radius")
            if r is not None and r.size:
                return float(np.median(r))
        except OSError:
            pass
    return 1e-3


def fig_profile(run):
    x = arr(run.summary, "profile.x")
    h = arr(run.summary, "profile.h")
    if x is None or h is None or len(x) != len(h) or len(x) < 2:
        return None
    fig, ax = plt.subplots(figsize=(7, 3.6))
    ax.fill_between(x, 0, h, color="tab:orange", alpha=0.35, lw=0)
    ax.plot(x, h, color="tab:orange", lw=1.8, label="deposit $h(x)$")
    L0, H0 = run.L0, run.H0
    if L0 is not None and H0 is not None:
        ax.plot([0, L0, L0, 0], [H0, H0, 0, 0], color="k", ls="--", lw=1.2,
                label=rf"initial column $L_0\times H_0$ = {L0:.3g} m $\times$ {H0:.3g} m")
    Lf = num(run.summary, "collapse.Lf")
    if Lf is not None:
        ax.axvline(Lf, color="tab:red", ls=":", lw=1.2, label=rf"$L_f$ = {Lf:.3g} m")
    Hf = num(run.summary, "collapse.Hf")
    if Hf is not None:
        ax.axhline(Hf, color="tab:blue", ls=":", lw=1.2, label=rf"$H_f$ = {Hf:.3g} m")
    ax.axvline(0, color="0.2", lw=2)
    ax.set_xlim(left=-0.01 * (np.nanmax(x) if np.isfinite(x).any() else 1))
    ax.set_ylim(bottom=0)
    ax.set_xlabel("$x$ (m)")
    ax.set_ylabel("$h$ (m)")
    title = "Deposit profile"
    ro = num(run.summary, "collapse.runout")
    if ro is not None:
        title += rf"   $(L_f-L_0)/L_0$ = {ro:.2f}"
    if L0 and H0:
        title += rf"   $H_0/L_0$ = {H0 / L0:.2g}"
    ax.set_title(title)
    ax.legend(loc="upper right", fontsize=8)
    fig.tight_layout()
    return run.save(fig, "profile.png")


def draw_disks(ax, xy, r, c, norm, cmap):
    n = len(r)
    if n <= MAX_EXACT_DISKS:
        coll = EllipseCollection(2 * r, 2 * r, np.zeros(n), units="xy", offsets=xy,
                                 transOffset=ax.transData, cmap=cmap, norm=norm, linewidths=0)
        coll.set_array(c)
        ax.add_collection(coll)
        return coll
    # many disks: scatter with marker area from the radius in data units (approximate:
    # exact for the layout at this point, which the caller has already fixed)
    fig = ax.figure
    fig.canvas.draw()
    p0 = ax.transData.transform((0.0, 0.0))
    p1 = ax.transData.transform((1.0, 0.0))
    pts_per_m = abs(p1[0] - p0[0]) * 72.0 / fig.dpi
    s = (2 * r * pts_per_m) ** 2
    return ax.scatter(xy[:, 0], xy[:, 1], s=s, c=c, cmap=cmap, norm=norm, linewidths=0)


def fig_grains(run, nframes=4):
    snaps = run.collapse_snapshots() or run.snapshots()
    if not snaps:
        return []
    chosen = pick(snaps, nframes)
    frames = []
    for t, p in chosen:
        try:
            d = read_snapshot(p, ["disks/xyz", "disks/radius", "disks/speed"])
        except OSError:
            continue
        if "disks/xyz" in d and "disks/radius" in d and d["disks/radius"].size:
            if "disks/speed" not in d:
                d["disks/speed"] = np.zeros(len(d["disks/radius"]))
            frames.append(d)
    if not frames:
        return []
    # common frame and colour scale so the instants compare
    xmin = min(float(np.min(f["disks/xyz"][:, 0] - f["disks/radius"])) for f in frames)
    xmax = max(float(np.max(f["disks/xyz"][:, 0] + f["disks/radius"])) for f in frames)
    ymin = min(float(np.min(f["disks/xyz"][:, 1] - f["disks/radius"])) for f in frames)
    ymax = max(float(np.max(f["disks/xyz"][:, 1] + f["disks/radius"])) for f in frames)
    if run.collapse is not None:
        xmin, ymin = min(xmin, 0.0), min(ymin, 0.0)
    pad = 0.03 * max(xmax - xmin, ymax - ymin)
    xmin, xmax, ymin, ymax = xmin - pad, xmax + pad, ymin - pad, ymax + pad
    vmax = max(float(np.nanmax(f["disks/speed"])) if f["disks/speed"].size else 0.0 for f in frames)
    vmax = vmax if vmax > 0 else 1.0
    norm = matplotlib.colors.Normalize(vmin=0.0, vmax=vmax)
    cmap = plt.get_cmap("viridis")
    W, H = xmax - xmin, ymax - ymin
    aspect = H / W if W > 0 else 1.0
    if aspect < 1.0:
        width, height = 8.0, min(max(8.0 * aspect, 2.2), 8.0)
    else:
        height = 6.5
        width = min(max(height / aspect, 3.0), 10.0)
    out = []
    for i, f in enumerate(frames):
        fig, ax = plt.subplots(figsize=(width + 1.2, height + 0.8))
        ax.set_xlim(xmin, xmax)
        ax.set_ylim(ymin, ymax)
        ax.set_aspect("equal", adjustable="datalim")  # keeps the colour bar against the axes
        ax.grid(False)
        if run.collapse is not None:
            ax.axvline(0, color="0.2", lw=2)
            ax.axhline(0, color="0.2", lw=2)
            if run.L0 and run.H0:
                ax.plot([0, run.L0, run.L0], [run.H0, run.H0, 0], color="0.5", ls="--", lw=0.8,
                        label="initial column")
        # colour bar as tall as the axes, laid out before the disks are sized
        from mpl_toolkits.axes_grid1 import make_axes_locatable
        cax = make_axes_locatable(ax).append_axes("right", size="3%", pad=0.12)
        cax.grid(False)
        cb = fig.colorbar(matplotlib.cm.ScalarMappable(norm=norm, cmap=cmap), cax=cax)
        cb.set_label("disk speed (m/s)")
        ax.set_xlabel("$x$ (m)")
        ax.set_ylabel("$y$ (m)")
        ax.set_title(f"{run.t_str(f['time'])}   ({len(f['disks/radius'])} disks)")
        fig.tight_layout()
        draw_disks(ax, f["disks/xyz"][:, :2], f["disks/radius"], f["disks/speed"], norm, cmap)
        out.append(run.save(fig, f"grains_{i}.png"))
    return out


def fig_solver(run):
    if not has(run.s, "time"):
        return None
    panels = [(c, lab) for c, lab in (("iterations", "NSCD iterations"), ("error", "residual"),
                                      ("contacts", "contacts"), ("penetration", "penetration (m)"))
              if has(run.s, c) and np.isfinite(run.s[c]).any()]
    if not panels or not any(c != "error" for c, _ in panels):
        return None
    t = run.s["time"]
    fig, axes = plt.subplots(len(panels), 1, figsize=(7, 1.7 * len(panels) + 0.8), sharex=True,
                             squeeze=False)
    axes = axes[:, 0]
    stage = run.s.get("stage")
    for ax, (c, lab) in zip(axes, panels):
        y = run.s[c]
        ax.plot(t, y, color="tab:red" if c == "error" else "tab:blue", lw=0.9,
                marker="." if len(t) < 50 else None)
        ax.set_ylabel(lab)
        fin = y[np.isfinite(y)]
        if c == "error" and fin.size and np.all(fin > 0):
            ax.set_yscale("log")
        elif c == "penetration":
            ax.ticklabel_format(axis="y", style="sci", scilimits=(-3, 3))
        if stage is not None and len(stage) == len(t):
            shade_stages(ax, t, stage)
        ax.set_xlim(t[0], t[-1] if len(t) > 1 else t[0] + 1)
    axes[-1].set_xlabel("$t$ (s)")
    fig.suptitle("Contact solver (NSCD)", fontsize=11)
    fig.tight_layout()
    if stage is not None and len(np.unique(stage[np.isfinite(stage)])) > 1:
        from matplotlib.patches import Patch
        st = [int(v) for v in np.unique(stage[np.isfinite(stage)]) if int(v) in STAGE_NAMES]
        fig.subplots_adjust(top=1 - 0.75 / fig.get_figheight())
        fig.legend(handles=[Patch(facecolor=STAGE_COLOURS[v], edgecolor="0.7", label=STAGE_NAMES[v])
                            for v in st], loc="upper center", fontsize=8, ncol=len(st),
                   bbox_to_anchor=(0.5, 1 - 0.3 / fig.get_figheight()))
    return run.save(fig, "solver.png")


def shade_stages(ax, t, stage):
    if len(t) < 2:
        return
    change = np.flatnonzero(np.diff(stage) != 0) + 1
    starts = np.concatenate(([0], change))
    ends = np.concatenate((change, [len(t)]))
    for a, b in zip(starts, ends):
        v = stage[a]
        if not np.isfinite(v) or int(v) not in STAGE_COLOURS:
            continue
        t1 = t[b] if b < len(t) else t[-1]
        ax.axvspan(t[a], t1, color=STAGE_COLOURS[int(v)], zorder=0, lw=0)


# --------------------------------------------------------------------------- main

FIGURES = [fig_front, fig_energies, fig_fabric, fig_polar, fig_profile, fig_grains, fig_solver]


def make_all(run_dir, quiet=False):
    run = Run(run_dir)
    made, failed = [], []
    for fn in FIGURES:
        try:
            res = fn(run)
        except Exception:  # one bad figure must not stop the others
            failed.append(fn.__name__)
            plt.close("all")
            if not quiet:
                traceback.print_exc()
            continue
        if res:
            made.extend(res if isinstance(res, list) else [res])
    if not quiet:
        for p in made:
            print("wrote", p)
        if failed:
            print("failed:", ", ".join(failed), file=sys.stderr)
    return made, failed


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("dir", help="run folder (with series.csv, summary.json, snapshots/)")
    ap.add_argument("--quiet", action="store_true", help="print nothing but errors")
    ap.add_argument("--strict", action="store_true",
                    help="exit with status 1 when a figure fails (by default a failed figure is "
                         "reported and skipped, and the exit status stays 0)")
    args = ap.parse_args(argv)
    if not os.path.isdir(args.dir):
        print(f"talus_plot: {args.dir} is not a folder", file=sys.stderr)
        return 2
    made, failed = make_all(args.dir, args.quiet)
    if failed and args.quiet:
        print("talus_plot: failed figures: " + ", ".join(failed), file=sys.stderr)
    return 1 if (failed and args.strict) else 0


if __name__ == "__main__":
    sys.exit(main())

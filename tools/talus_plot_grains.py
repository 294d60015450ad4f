"""Figures of one talus run drawn from its snapshots and deposit: polar histograms of the
grain orientations, the deposit profile and the grains coloured by speed (talus_plot.py
makes them with the others)."""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from talus_read import arr, num, pick, read_snapshot  # noqa: E402

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import EllipseCollection  # noqa: E402

MAX_EXACT_DISKS = 20000  # above this, disks are drawn with scatter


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

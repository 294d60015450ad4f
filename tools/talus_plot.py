#!/usr/bin/python3
"""Figures of one talus run.

Usage: talus_plot.py DIR [--quiet] [--strict]

Reads DIR/series.csv, DIR/summary.json and DIR/snapshots/grains_NNNNNN.h5 (through
talus_read.py) and writes PNG figures into DIR/figures/ (the snapshot figures are drawn by
talus_plot_grains.py):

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
import os
import sys
import traceback

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import talus_read  # noqa: E402
from talus_plot_grains import fig_grains, fig_polar, fig_profile  # noqa: E402
from talus_read import arr, has, num, snapshot_files, snapshot_time, xdmf_times  # noqa: E402,F401 (arr, num: also for the study tools)

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

DPI = 120
STAGE_NAMES = {0: "deposit", 1: "settle (no rotation)", 2: "settle", 3: "collapse"}
STAGE_COLOURS = {0: "#e8eef7", 1: "#eef5e8", 2: "#f7f1e3", 3: "#ffffff"}

talus_read.plot_style(plt, DPI)


# --------------------------------------------------------------------------- input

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

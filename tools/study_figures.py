#!/usr/bin/python3
"""Figures of a talus study (Coppin et al., Phys. Rev. Fluids 8, 094303, 2023, Figs. 5-13).

Usage: study_figures.py STUDY_DIR OUT_DIR [--scale paper|reduced]

Reads STUDY_DIR/runs.csv (one row per run, written by `talus study`) and, where a figure
needs them, each run's STUDY_DIR/<run>/summary.json and series.csv. Writes into OUT_DIR:

  fig5_front_a8.png     (L - L0)/L0 against t/tau at a = 8, random, one line per seed
  fig5_times.png        t_r/tau (open) and t_f/tau (filled) against a
  fig6_runout_height.png runout and Hf/H0 against a, piecewise power laws fitted
  fig8_profiles.png     final deposit profiles by theta0 (a = 0.5 and 8, dry and immersed)
  fig9_times_theta.png  t_r/tau, t_f/tau against theta0, random columns as bands
  fig10_runout_theta.png runout against theta0, random columns as a band
  fig11_fabric.png      theta*(t), a(t) at a = 8, theta0 = -60, and the final a against theta0
  fig12_energies.png    energies / E_p(0) over t/tau at a = 0.5, 2, 8 (random)
  fig13_eq12.png        runout against (1/L0) rho/(rho - rho_f) sqrt(E_k^fr), eq. (12)
  fits.json             the fitted exponents (fig. 6) and the slope of eq. (12)

Points are means over the seeds of one (group, condition, target a, theta0), bars one
standard deviation (none for a single seed). Runs whose status is not `done` are left out
of the means; where they have a value it is drawn as an x. A figure whose data are absent
is skipped with a line on stderr. The run's aspect ratio is the measured H0/L0; runs are
grouped by the nearest target of TARGETS.
"""
import argparse
import json
import math
import os
import sys
import traceback

import numpy as np

TOOLS = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, TOOLS)
import talus_read  # noqa: E402
import talus_plot  # noqa: E402  (Run: the series' collapse rows and time axis; num, arr)
import sweep_plot  # noqa: E402  (power_fit, nice_log_axis)

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402

from study_data import *  # noqa: E402,F401,F403  (rows, statistics, fits; study_claims reads them here too)

talus_read.plot_style(plt, DPI)


# --------------------------------------------------------------------------- drawing helpers

def bars(s):
    return np.where(np.isfinite(s), s, 0.0)


def draw(ax, pts, colour, marker, filled=True, label=None, line=True):
    if not pts:
        return
    x, m, s = (np.array([p[i] for p in pts], float) for i in (1, 2, 3))
    ax.errorbar(x, m, yerr=bars(s), fmt=marker + ("-" if line else ""), color=colour, ms=6, capsize=3,
                lw=0.8, mfc=colour if filled else "white", label=label)


def draw_unfinished(ax, rows, xfn, key, colour):
    """The not-done runs that have a value, as x (left out of the means)."""
    xy = [(xfn(r), r.get(key)) for r in rows if not r.done]
    xy = [(x, y) for x, y in xy if x is not None and math.isfinite(x) and math.isfinite(y)]
    if xy:
        ax.plot(*zip(*xy), "x", color=colour, ms=7, mew=1.5)


def unfinished_note(ax, n):
    if n:
        h, lab = ax.get_legend_handles_labels()
        h.append(Line2D([], [], marker="x", ls="", color="0.3"))
        lab.append(f"{n} run(s) not done: left out of means (x: their value)")
        ax.legend(h, lab, fontsize=7)
    else:
        ax.legend(fontsize=7)


def save(fig, out_dir, name):
    path = os.path.join(out_dir, name)
    fig.tight_layout()
    fig.savefig(path, dpi=DPI, bbox_inches="tight")
    plt.close(fig)
    return path


def log_axes(ax, y=True):
    ax.set_xscale("log")
    if y:
        ax.set_yscale("log")
    sweep_plot.nice_log_axis(ax.xaxis)
    if y:
        sweep_plot.nice_log_axis(ax.yaxis)


def first_with_series(rows):
    """The done run with a series (lowest seed), else any run with one, else None."""
    rs = sorted(rows, key=lambda r: (not r.done, fnum(r.seed)))
    return next((r for r in rs if r.has_series()), None)


# --------------------------------------------------------------------------- figures

def fig5_front(rows, out_dir, fits):
    sel = [r for r in select(rows, "random", target=8) if r.has_series()]
    sel = [r for r in sel if r.run.rows("time", "front") is not None]
    if not sel:
        raise Skip("no series.csv with a front at a = 8 (random)")
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    styles = ["-", "--", "-.", ":"]
    for cond in CONDS:
        for i, r in enumerate(r for r in sel if r.cond == cond):
            t, L = r.run.rows("time", "front")
            L0 = r.run.L0 or L[0]
            ax.plot(r.run.t_axis(t), (L - L0) / L0, color=COLOUR[cond], ls=styles[i % 4], lw=1.5 if r.done else 0.8,
                    label=f"{cond}, a = {r.a:.3g}, {r.label()}")
            for key in ("t_r_tau", "t_f_tau"):  # the paper's dotted t_r, t_f
                if math.isfinite(r.get(key)):
                    ax.axvline(r.get(key), color=COLOUR[cond], ls=":", lw=0.8)
    ax.set_xlabel(r"$t/\tau$")
    ax.set_ylabel(r"$(L - L_0)/L_0$")
    ax.set_title(r"Front position, $H_0/L_0 \approx 8$, random (dotted: $t_r/\tau$, $t_f/\tau$)")
    ax.legend(fontsize=7)
    return save(fig, out_dir, "fig5_front_a8.png")


def fig5_times(rows, out_dir, fits):
    sel = select(rows, "random")
    if not any(stats(sel, k)[2] for k in ("t_r_tau", "t_f_tau")):
        raise Skip("no t_r/tau or t_f/tau of random columns")
    fig, ax = plt.subplots(figsize=(6, 4.2))
    for cond in CONDS:
        rs = select(sel, cond=cond)
        for key, filled in (("t_r_tau", False), ("t_f_tau", True)):
            draw(ax, means(rs, key, lambda r: r.target, "aspect_ratio"), COLOUR[cond], MARK[cond], filled,
                 rf"{cond}, ${'t_f' if filled else 't_r'}/\tau$")
            draw_unfinished(ax, rs, lambda r: r.a, key, COLOUR[cond])
    log_axes(ax, y=False)
    ax.set_xlabel(r"$H_0/L_0$")
    ax.set_ylabel(r"$t/\tau$")
    ax.set_title(r"Runout time $t_r$ (open) and final time $t_f$ (filled)")
    unfinished_note(ax, sum(not r.done for r in sel))
    return save(fig, out_dir, "fig5_times.png")


def fig6(rows, out_dir, fits):
    sel = select(rows, "random")
    if not stats(sel, "runout")[2] and not stats(sel, "Hf_H0")[2]:
        raise Skip("no runout or Hf/H0 of random columns")
    fits["fig6"] = dict(fig6_fits(rows), model="log y = log C + s_short min(log(a/a_c), 0) + s_tall "
                        "max(log(a/a_c), 0) on the random columns' seed means; runout: a_c of least residual, "
                        "Hf_H0: a_c = 1")
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.4))
    for ax, key, ylab in zip(axes, ("runout", "Hf_H0"), (r"$(L_f - L_0)/L_0$", r"$H_f/H_0$")):
        for cond in CONDS:
            rs = select(sel, cond=cond)
            draw(ax, means(rs, key, lambda r: r.target, "aspect_ratio"), COLOUR[cond], MARK[cond], False, cond,
                 line=False)
            draw_unfinished(ax, rs, lambda r: r.a, key, COLOUR[cond])
            draw_hinge(ax, fits["fig6"][cond][key], COLOUR[cond])
        log_axes(ax)
        ax.set_xlabel(r"$H_0/L_0$")
        ax.set_ylabel(ylab)
        unfinished_note(ax, sum(not r.done for r in sel))
    axes[0].set_title("Runout, random orientation (break: best fit)")
    axes[1].set_title(r"Final height, random orientation ($a_c$ = 1)")
    return save(fig, out_dir, "fig6_runout_height.png")


def draw_hinge(ax, f, colour):
    if not f:
        return
    lo, hi = f["a_range"][0] / 1.3, f["a_range"][1] * 1.3
    ac = f["a_c"]
    for x0, x1, s, ls, name in ((lo, ac, f["short_exponent"], "-", "short"),
                                (ac, hi, f["tall_exponent"], "--", "tall")):
        xx = np.geomspace(x0, x1, 20)
        ax.plot(xx, f["C_at_a_c"] * (xx / ac) ** s, color=colour, ls=ls, lw=1, alpha=0.8,
                label=rf"  {name}: $a^{{{s:.2f}}}$" + (rf", $a_c$ = {ac:.2g}" if name == "short" else ""))


def mean_profile(rs):
    """Mean h/H0 over the seeds on a common x/L0 grid (h = 0 past a profile's end)."""
    prof = []
    for r in rs:
        x, h = talus_plot.arr(r.summary, "profile.x"), talus_plot.arr(r.summary, "profile.h")
        L0, H0 = talus_plot.num(r.summary, "column.L0"), talus_plot.num(r.summary, "column.H0")
        if r.done and x is not None and h is not None and len(x) == len(h) > 1 and L0 and H0:
            prof.append((x / L0, h / H0))
    if not prof:
        return None
    grid = np.linspace(0, max(p[0].max() for p in prof), 300)
    return grid, np.mean([np.interp(grid, x, h, right=0.0) for x, h in prof], axis=0), len(prof)


def oriented_targets(rows):
    """The oriented group's aspect ratios (the paper's 0.5 and 8 when it has none)."""
    return sorted({r.target for r in select(rows, "oriented") if r.target}) or [0.5, 8]


def fig8_profiles(rows, out_dir, fits):
    ts = oriented_targets(rows)
    panels = [(a, c) for a in ts for c in CONDS]
    if not any(mean_profile(select(rows, "oriented", c, a)) for a, c in panels):
        raise Skip("no deposit profiles (summary profile.x, profile.h) of oriented runs")
    fig, axes = plt.subplots(len(ts), 2, figsize=(12, 3.5 * len(ts)), squeeze=False)
    cmap = plt.get_cmap("viridis")
    for ax, (a, cond) in zip(axes.ravel(), panels):
        for th, rs in bucket(select(rows, "oriented", cond, a), lambda r: r.theta0).items():
            p = mean_profile(rs)
            if p:
                ax.plot(p[0], p[1], color="k" if th == 0 else cmap((th + 90) / 180), lw=1.3,
                        ls=":" if th == 0 else "-",
                        label=rf"$\theta_0$ = {th:g}° (n={p[2]})")
        p = mean_profile(select(rows, "random", cond, a))
        if p:
            ax.plot(p[0], p[1], color="tab:red", ls="--", lw=1.5, label=f"random (n={p[2]})")
        ax.set_title(rf"{cond}, $H_0/L_0 \approx {a:g}$")
        ax.set_xlabel(r"$x/L_0$")
        ax.set_ylabel(r"$h/H_0$")
        ax.set_ylim(bottom=0)
        if ax.has_data():
            ax.legend(fontsize=6, ncol=2)
        else:
            ax.text(0.5, 0.5, "no profiles", transform=ax.transAxes, ha="center", color="0.4")
    fig.suptitle("Final deposit profiles, mean over the seeds done (dotted: brick wall, theta0 = 0)")
    return save(fig, out_dir, "fig8_profiles.png")


def random_band(ax, rows, cond, a, key, hatch):
    m, s, n = stats(select(rows, "random", cond, a), key)
    if n:
        s = s if math.isfinite(s) else 0.0
        kw = dict(hatch=hatch, fill=False, edgecolor=COLOUR[cond], lw=0) if hatch else dict(color=COLOUR[cond],
                                                                                              alpha=0.15, lw=0)
        ax.axhspan(m - s, m + s, **kw)
        ax.axhline(m, color=COLOUR[cond], lw=0.6, alpha=0.6)


def theta_figure(rows, out_dir, keys, ylabel, name, title):
    ori = select(rows, "oriented")
    ts = oriented_targets(rows)
    if not any(stats(select(ori, target=a), k)[2] for a in ts for k in keys):
        raise Skip(f"no oriented runs with {', '.join(keys)}")
    fig, axes = plt.subplots(1, len(ts), figsize=(5.5 * len(ts), 4.2), squeeze=False)
    for ax, a in zip(axes[0], ts):
        for cond in CONDS:
            rs = select(ori, cond=cond, target=a)
            for key in keys:
                filled = key != "t_r_tau"
                draw(ax, means(rs, key, lambda r: r.theta0), COLOUR[cond], MARK[cond], filled,
                     f"{cond}, {KEY_LABEL[key]}")
                draw_unfinished(ax, rs, lambda r: r.theta0, key, COLOUR[cond])
                random_band(ax, rows, cond, a, key, "///" if key == "t_r_tau" else None)
        ax.set_xticks(THETAS)
        ax.set_xlabel(r"$\theta_0^*$ (deg)")
        ax.set_ylabel(ylabel)
        ax.set_title(rf"$H_0/L_0 \approx {a:g}$")
        unfinished_note(ax, sum(not r.done for r in select(ori, target=a)))
    fig.suptitle(title)
    return save(fig, out_dir, name)


def fig9(rows, out_dir, fits):
    return theta_figure(rows, out_dir, ("t_r_tau", "t_f_tau"), r"$t/\tau$", "fig9_times_theta.png",
                        r"$t_r/\tau$ (open), $t_f/\tau$ (filled); bands: random columns, mean $\pm$ std "
                        r"(hatched $t_r$)")


def fig10(rows, out_dir, fits):
    return theta_figure(rows, out_dir, ("runout",), r"$(L_f - L_0)/L_0$", "fig10_runout_theta.png",
                        r"Runout against the initial orientation; bands: random columns, mean $\pm$ std")


def fabric_rows(r):
    """(t/tau, theta*, a) of the collapse rows where grains have moved (before, no fabric)."""
    rr = r.run.rows("time", "theta_star", "anisotropy", "moving")
    if rr is None:
        return None
    t, th, an, mv = rr
    ok = mv >= 10
    return (r.run.t_axis(t[ok]), th[ok], an[ok]) if ok.sum() > 1 else None


def polar(ax, edges_deg, freq, colour, title):
    c = np.radians(0.5 * (edges_deg[1:] + edges_deg[:-1]))
    w = np.radians(np.diff(edges_deg))
    for shift in (0.0, np.pi):  # a direction: theta and theta + 180
        ax.bar(c + shift, freq, width=w, color=colour, alpha=0.75, lw=0)
    ax.set_xticks(np.radians([0, 90]))
    ax.set_xticklabels(["0°", "90°"], fontsize=6)
    ax.set_yticks([])
    ax.set_title(title, fontsize=7, pad=2)


def eq5(theta_star, a, nb=36):
    """P(theta) of eq. (5) from (theta*, a), as relative frequencies of nb bins over [-90, 90)."""
    e = np.linspace(-90, 90, nb + 1)
    c = np.radians(0.5 * (e[1:] + e[:-1]))
    p = 1 + a * np.cos(2 * (c - math.radians(theta_star)))
    return e, p / p.sum()


def final_histogram(r):
    h = talus_plot.arr(r.summary, "fabric.histogram")
    if h is None or not np.nansum(h) > 0:
        return None
    return np.linspace(-90, 90, len(h) + 1), np.nan_to_num(h) / np.nansum(h)


def fig11(rows, out_dir, fits):
    tall = oriented_targets(rows)[-1]
    runs = {c: first_with_series(select(rows, "oriented", c, tall, -60.0)) for c in CONDS}
    runs = {c: r for c, r in runs.items() if r is not None and fabric_rows(r) is not None}
    if not runs and not stats(select(rows, "oriented"), "anisotropy")[2]:
        raise Skip(f"no fabric series at a = {tall:g}, theta0 = -60, nor final anisotropies of oriented runs")
    fig = plt.figure(figsize=(12, 6.6))
    gs = fig.add_gridspec(2, 6, height_ratios=[3, 1.3])
    axl, axr = fig.add_subplot(gs[0, :3]), fig.add_subplot(gs[0, 3:])
    axa = axl.twinx()
    inset = 0
    for cond, r in runs.items():
        t, th, an = fabric_rows(r)
        axl.plot(t, th, color=COLOUR[cond], lw=1.4, label=rf"{cond} $\theta^*$ ({r.label()})")
        axa.plot(t, an, color=COLOUR[cond], lw=1.2, ls="--", label=rf"{cond} $a$")
        tf = r.get("t_f_tau") if math.isfinite(r.get("t_f_tau")) else t[-1]
        for frac in (0.25, 0.5):  # eq. (5) from the series: no per-time histogram is stored
            i = int(np.argmin(abs(t - frac * tf)))
            polar(fig.add_subplot(gs[1, inset], projection="polar"), *eq5(th[i], an[i]), COLOUR[cond],
                  f"{cond} {frac:g} $t_f$ (eq. 5)")
            inset += 1
        h = final_histogram(r)
        if h:
            polar(fig.add_subplot(gs[1, inset], projection="polar"), *h, COLOUR[cond], f"{cond} $t_f$ (measured)")
        inset += 1
    if runs:
        axl.set_xlabel(r"$t/\tau$")
        axl.set_ylabel(r"$\theta^*$ (deg, solid)")
        axl.set_ylim(-90, 90)
        axa.set_ylabel("anisotropy $a$ (dashed)")
        axa.set_ylim(0, 1)
        axa.grid(False)
        axa.spines["right"].set_visible(True)
        h1, l1 = axl.get_legend_handles_labels()
        h2, l2 = axa.get_legend_handles_labels()
        axl.legend(h1 + h2, l1 + l2, fontsize=7)
        fig.text(0.01, 0.005, "Insets: at 0.25 and 0.5 t_f the orientation distribution is eq. (5) drawn from the "
                 "series' theta*(t), a(t) (series.csv stores no per-time histogram); at t_f it is the measured "
                 "fabric.histogram of summary.json (moving grains).", fontsize=7, color="0.3")
    else:
        axa.remove()
    axl.set_title(rf"Fabric of the moving grains, $H_0/L_0 \approx {tall:g}$, $\theta_0^* = -60°$" if runs
                  else f"no fabric series at a = {tall:g}, theta0 = -60")
    fabric_right(axr, rows)
    return save(fig, out_dir, "fig11_fabric.png")


def fabric_right(ax, rows):
    ori, ts = select(rows, "oriented"), oriented_targets(rows)
    for cond in CONDS:
        for a in ts:
            rs, filled = select(ori, cond=cond, target=a), a == ts[-1]
            draw(ax, means(rs, "anisotropy", lambda r: r.theta0), COLOUR[cond], MARK[cond], filled,
                 f"{cond}, a = {a:g}")
            draw_unfinished(ax, rs, lambda r: r.theta0, "anisotropy", COLOUR[cond])
        m, s, n = stats([r for r in select(rows, "random", cond) if r.target in ts], "anisotropy")
        if n:
            s = s if math.isfinite(s) else 0.0
            ax.axhspan(m - s, m + s, hatch="///", fill=False, edgecolor=COLOUR[cond], lw=0)
            ax.axhline(m, color=COLOUR[cond], lw=0.6, alpha=0.6)
    ax.axhspan(0.54, 0.62, color="0.5", alpha=0.2, lw=0, label="paper: 0.54 - 0.62")
    ax.set_xticks(THETAS)
    ax.set_xlabel(r"$\theta_0^*$ (deg)")
    ax.set_ylabel("final anisotropy $a$")
    ax.set_title(f"Final anisotropy (hatched: random a = {' and '.join(f'{a:g}' for a in ts)}, mean ± std)")
    unfinished_note(ax, sum(not r.done for r in ori))


def energy_curves(r):
    """t/tau and {name: E/E_p(0)} of the collapse rows; E_p scaled by g*/g when immersed."""
    rr = r.run.rows("time", "ep", "ekx", "eky", "ed")
    if rr is None:
        return None
    t, ep, ekx, eky, ed = rr
    ep0 = talus_plot.num(r.summary, "energy.Ep0")
    scale = ep0 / ep[0] if ep0 and ep[0] else 1.0 / ep_ratio(r)  # the reference is the release row
    ep0 = ep0 or scale * ep[0]
    if not ep0:
        return None
    c = {r"$E_p - E_p(0)$": scale * (ep - ep[0]), "$E_d$": ed, "$E_{kx}$": ekx, "$E_{ky}$": eky}
    ekf = r.run.rows("ekf")
    if ekf is not None:
        c["$E_{kf}$"] = ekf[0]
    return r.run.t_axis(t), {k: v / ep0 for k, v in c.items()}


def fig12(rows, out_dir, fits):
    panels = [(c, a, first_with_series(select(rows, "random", c, a))) for c in CONDS for a in (0.5, 2, 8)]
    panels = [(c, a, r) for c, a, r in panels if r is not None and energy_curves(r) is not None]
    if not panels:
        raise Skip("no series.csv with energies at a = 0.5, 2 or 8 (random)")
    fig, axes = plt.subplots(2, 3, figsize=(13, 6.5), squeeze=False)
    style = {r"$E_p - E_p(0)$": ("k", "-"), "$E_d$": ("tab:purple", "--"), "$E_{kx}$": (None, "-"),
             "$E_{ky}$": (None, ":"), "$E_{kf}$": ("tab:cyan", "-")}
    for ax in axes.ravel():
        ax.set_visible(False)
    for cond, a, r in panels:
        ax = axes[CONDS.index(cond), (0.5, 2, 8).index(a)]
        ax.set_visible(True)
        axk = ax.twinx()  # kinetic energies are a few % of E_p(0): their own scale
        t, c = energy_curves(r)
        for k, v in c.items():
            col, ls = style[k]
            (axk if k.startswith("$E_{k") else ax).plot(t, v, color=col or COLOUR[cond], ls=ls, lw=1.3, label=k)
        ax.set_title(rf"{cond}, $H_0/L_0$ = {r.a:.3g}, {r.label()}", fontsize=9)
        ax.set_xlabel(r"$t/\tau$")
        ax.set_ylabel(r"$E/E_p(0)$")
        axk.set_ylabel(r"$E_k/E_p(0)$ (right)")
        axk.grid(False)
        axk.spines["right"].set_visible(True)
        h1, l1 = ax.get_legend_handles_labels()
        h2, l2 = axk.get_legend_handles_labels()
        ax.legend(h1 + h2, l1 + l2, fontsize=7, loc="center right")
    fig.suptitle("Energies during the collapse, random orientation (left axis: potential and dissipated; "
                 "right: kinetic)")
    return save(fig, out_dir, "fig12_energies.png")


def fig13(rows, out_dir, fits):
    f, pts = eq12_fit(rows)
    if not pts:
        raise Skip("no runs with collapse.Ek_fr and column.L0 in summary.json (eq. 12)")
    fits["eq12"] = f
    fig, ax = plt.subplots(figsize=(6.5, 4.8))
    for cond in CONDS:
        for grp, filled in (("random", True), ("oriented", False)):
            p = [q for q in pts if q[0][0] == grp and q[0][1] == cond]
            if p:
                x, xs, y, ys = (np.array([q[i] for q in p]) for i in (1, 2, 3, 4))
                ax.errorbar(x, y, xerr=bars(xs), yerr=bars(ys), fmt=MARK[cond], color=COLOUR[cond], ms=5,
                            capsize=2, lw=0.7, mfc=COLOUR[cond] if filled else "white", label=f"{cond}, {grp}")
        draw_unfinished(ax, select(rows, cond=cond), lambda r: r.get("eq12_x"), "runout", COLOUR[cond])
    if f:
        xx = np.geomspace(f["x_range"][0] / 1.3, f["x_range"][1] * 1.3, 50)
        se = f" ± {f['exponent_se']:.3f}" if f["exponent_se"] is not None else ""
        ax.plot(xx, f["prefactor"] * xx ** f["exponent"], "k-", lw=1,
                label=f"fit: slope {f['exponent']:.3f}{se} (paper {PAPER_EQ12_SLOPE})")
    log_axes(ax)
    ax.set_xlabel(r"$\frac{1}{L_0}\,\frac{\rho}{\rho-\rho_f}\,\sqrt{E_k^{fr}}$ (kg$^{1/2}$ s$^{-1}$ m$^{-1/2}$)")
    ax.set_ylabel(r"$(L_f - L_0)/L_0$")
    ax.set_title(r"Eq. (12), $(\alpha,\beta,\gamma,\delta) = (1, 0, 1, 1/2)$; short $\theta_0 = 0$ left out")
    unfinished_note(ax, sum(not r.done for r in rows))
    return save(fig, out_dir, "fig13_eq12.png")


FIGURES = [("fig5_front_a8.png", fig5_front), ("fig5_times.png", fig5_times), ("fig6_runout_height.png", fig6),
           ("fig8_profiles.png", fig8_profiles), ("fig9_times_theta.png", fig9),
           ("fig10_runout_theta.png", fig10), ("fig11_fabric.png", fig11), ("fig12_energies.png", fig12),
           ("fig13_eq12.png", fig13)]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("study_dir")
    ap.add_argument("out_dir")
    ap.add_argument("--scale", help="paper or reduced (default: the scale with the most runs done)")
    args = ap.parse_args(argv)
    rows, scale = pick_scale(load(args.study_dir), args.scale)
    print(f"study_figures: scale {scale or '?'}: {sum(r.done for r in rows)} of {len(rows)} runs done",
          file=sys.stderr)
    os.makedirs(args.out_dir, exist_ok=True)
    fits = {"scale": scale, "runs": len(rows), "done": sum(r.done for r in rows)}
    failed = 0
    for name, fn in FIGURES:
        try:
            print("wrote", fn(rows, args.out_dir, fits))
        except Skip as e:
            print(f"study_figures: skip {name}: {e}", file=sys.stderr)
        except Exception:  # a bug in one figure must not stop the others
            plt.close("all")
            failed += 1
            print(f"study_figures: {name} failed:", file=sys.stderr)
            traceback.print_exc()
    with open(os.path.join(args.out_dir, "fits.json"), "w") as f:
        json.dump(fits, f, indent=2)
    print("wrote", os.path.join(args.out_dir, "fits.json"))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""Figures and power-law fits of a talus sweep of column collapses.

Usage: sweep_plot.py TABLE.csv OUTDIR [--split A_C] [--height-split A_C]
                     [--rho RHO] [--rho-f RHO_F] [--porosity PHI] [--quiet]

TABLE.csv has one row per run, with columns among
  aspect_ratio (a = H0/L0), seed, theta0 (deg; empty/nan/'random' = random),
  runout ((Lf-L0)/L0), Hf_over_H0, t_r_over_tau, t_f_over_tau, U_fr (m/s),
  L0, H0 (m), immersed (0/1), and optionally mass / M (kg per unit depth),
  porosity, rho, rho_f.

Rows sharing (immersed, aspect_ratio, theta0) are averaged over seeds (error
bars: one standard deviation). Writes into OUTDIR:

  runout.png   (Lf-L0)/L0 against H0/L0, log-log, with a piecewise power law
               C a^alpha fitted separately for a < a_c and a >= a_c (Fig. 6 left)
  height.png   Hf/H0 against H0/L0, same fits, a_c = 1 by default (Fig. 6 right)
  times.png    t_r/tau and t_f/tau against H0/L0 (Fig. 5 right), if present
  scaling.png  runout against (1/L0) rho/(rho-rho_f) sqrt(E_k^fr), E_k^fr = M U_fr^2/2,
               i.e. eq. (12) of Coppin et al. (2023) with the exponents
               (alpha, beta, gamma, delta) = (1, 0, 1, 1/2) of Polania et al. (2022)
  fits.json    fitted exponents and prefactors with standard errors (also printed)

Fits are least squares of log y = log C + alpha log a on the seed means; the
standard errors are those of the linear regression in log space (C's through
the delta method). A point exactly at a_c belongs to the tall branch. The fits use
the randomly oriented columns when the table has any, else all rows.
"""
import argparse
import json
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import talus_read  # noqa: E402

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

DPI = 120
G = 9.81
COLOURS = {0: "tab:red", 1: "tab:blue"}
MARKERS = {0: "o", 1: "s"}
LABELS = {0: "dry", 1: "immersed"}

talus_read.plot_style(plt, DPI)

RANDOM_WORDS = {"", "nan", "random", "none", "rand", "r", "null"}


# --------------------------------------------------------------------------- table

def to_float(x):
    try:
        v = float(x)
    except (TypeError, ValueError):
        return math.nan
    return v


class Table:
    def __init__(self, path):
        raw, self.n = talus_read.read_columns(path)
        self.raw = raw
        self.num = {k: np.array([to_float(v) for v in vals], dtype=float) for k, vals in raw.items()}
        if "aspect_ratio" in self.num:
            self.a = self.num["aspect_ratio"]
        elif "H0" in self.num and "L0" in self.num:
            self.a = self.num["H0"] / self.num["L0"]
        else:
            self.a = np.full(self.n, math.nan)
        self.immersed = (np.nan_to_num(self.num["immersed"]).astype(int) if "immersed" in self.num
                         else np.zeros(self.n, dtype=int))
        self.immersed = np.where(self.immersed != 0, 1, 0)
        # theta0: random (None) or a number in degrees
        if "theta0" in raw:
            th = []
            for s in raw["theta0"]:
                v = to_float(s)
                th.append(None if (s.lower() in RANDOM_WORDS or not math.isfinite(v)) else v)
        else:
            th = [None] * self.n
        self.theta0 = th

    def has(self, col):
        return col in self.num and np.isfinite(self.num[col]).any()

    def col(self, col):
        return self.num.get(col, np.full(self.n, math.nan))


def group_means(keys, values):
    """keys: list of hashable; values: array. -> dict key -> (mean, std, count), NaNs skipped."""
    out = {}
    buckets = {}
    for k, v in zip(keys, values):
        if math.isfinite(v):
            buckets.setdefault(k, []).append(v)
    for k, vs in buckets.items():
        vs = np.array(vs)
        out[k] = (float(vs.mean()), float(vs.std(ddof=1)) if len(vs) > 1 else 0.0, len(vs))
    return out


# --------------------------------------------------------------------------- fits

def power_fit(x, y):
    """y = C x^alpha by least squares in log space. None if fewer than 2 usable points."""
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    ok = np.isfinite(x) & np.isfinite(y) & (x > 0) & (y > 0)
    x, y = x[ok], y[ok]
    if len(np.unique(x)) < 2:
        return None
    X = np.column_stack([np.ones(len(x)), np.log(x)])
    Y = np.log(y)
    coef, *_ = np.linalg.lstsq(X, Y, rcond=None)
    lnC, alpha = float(coef[0]), float(coef[1])
    n = len(x)
    res = Y - X @ coef
    if n > 2:
        s2 = float(res @ res) / (n - 2)
        cov = s2 * np.linalg.inv(X.T @ X)
        se_lnC, se_alpha = math.sqrt(max(cov[0, 0], 0.0)), math.sqrt(max(cov[1, 1], 0.0))
    else:
        se_lnC = se_alpha = math.nan
    C = math.exp(lnC)
    ss_tot = float(((Y - Y.mean()) ** 2).sum())
    r2 = 1.0 - float(res @ res) / ss_tot if ss_tot > 0 else 1.0
    return {
        "exponent": alpha,
        "exponent_se": None if not math.isfinite(se_alpha) else se_alpha,
        "prefactor": C,
        "prefactor_se": None if not math.isfinite(se_lnC) else C * se_lnC,
        "r2": r2,
        "n": n,
        "x_range": [float(x.min()), float(x.max())],
    }


def piecewise_fits(a, y, split):
    a = np.asarray(a)
    y = np.asarray(y)
    return {
        "short": power_fit(a[a < split], y[a < split]),
        "tall": power_fit(a[a >= split], y[a >= split]),
    }


# --------------------------------------------------------------------------- figures

def fit_set(t):
    """Rows used for the fits: the randomly oriented columns if any, else all."""
    rnd = np.array([th is None for th in t.theta0], dtype=bool)
    return rnd if rnd.any() else np.ones(t.n, dtype=bool), bool(rnd.any())


def theta_key(th):
    return "random" if th is None else f"{th:g}"


def plot_vs_a(t, col, split, ylabel, title, fname, outdir, fits_out, key):
    if not t.has(col) or not np.isfinite(t.a).any():
        return None
    y = t.col(col)
    use, random_only = fit_set(t)
    fig, ax = plt.subplots(figsize=(6, 4.4))
    fits_out[key] = {"split": split, "column": col, "rows": "random orientation" if random_only else "all"}
    have_any = False
    for imm in (0, 1):
        sel = (t.immersed == imm) & use & np.isfinite(t.a) & (t.a > 0)
        if not sel.any():
            continue
        keys = [(float(a), theta_key(th)) for a, th, s in zip(t.a, t.theta0, sel) if s]
        g = group_means(keys, y[sel])
        if not g:
            continue
        have_any = True
        ks = sorted(g)
        am = np.array([k[0] for k in ks])
        ym = np.array([g[k][0] for k in ks])
        ys = np.array([g[k][1] for k in ks])
        ax.errorbar(am, ym, yerr=ys, fmt=MARKERS[imm], color=COLOURS[imm], mfc="white", ms=6,
                    capsize=3, lw=1, label=f"{LABELS[imm]}")
        fits = piecewise_fits(am, ym, split)
        fits_out[key][LABELS[imm]] = fits
        for branch, ls in (("short", "-"), ("tall", "--")):
            f = fits[branch]
            if f is None:
                continue
            lo, hi = f["x_range"]
            xx = np.geomspace(lo / 1.3, hi * 1.3, 50)
            se = f["exponent_se"]
            se_txt = f" (± {se:.3f})" if se is not None else ""
            rng = rf"$a < {split:g}$" if branch == "short" else rf"$a \geq {split:g}$"
            ax.plot(xx, f["prefactor"] * xx ** f["exponent"], ls=ls, color=COLOURS[imm], lw=1.2,
                    alpha=0.8,
                    label=rf"  fit {rng}: ${f['prefactor']:.3g}\,a^{{{f['exponent']:.3f}}}${se_txt}")
    if not have_any:
        plt.close(fig)
        return None
    ax.axvline(split, color="0.6", ls=":", lw=1)
    ax.text(split, 0.02, rf" $a_c$ = {split:g}", transform=ax.get_xaxis_transform(), color="0.4",
            fontsize=9)
    ax.set_xscale("log")
    ax.set_yscale("log")
    nice_log_axis(ax.xaxis)
    nice_log_axis(ax.yaxis)
    ax.set_xlabel(r"column aspect ratio $a = H_0/L_0$")
    ax.set_ylabel(ylabel)
    ax.set_title(title + " (mean ± std over seeds)")
    ax.legend(fontsize=8, loc="best")
    fig.tight_layout()
    path = os.path.join(outdir, fname)
    fig.savefig(path, dpi=DPI, bbox_inches="tight")
    plt.close(fig)
    return path


def nice_log_axis(axis):
    """Plain-number labels on a log axis, with 2 and 5 minor labels when it spans few decades."""
    from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter

    def fmt(v, _pos=None):
        if v <= 0:
            return ""
        return f"{v:g}"

    axis.axes.autoscale_view()
    lo, hi = axis.get_view_interval()
    decades = math.log10(hi / lo) if lo > 0 and hi > lo else 10
    axis.set_major_locator(LogLocator(base=10))
    axis.set_major_formatter(FuncFormatter(fmt))
    if decades <= 2.5:
        axis.set_minor_locator(LogLocator(base=10, subs=(2.0, 5.0)))
        axis.set_minor_formatter(FuncFormatter(fmt))
    else:
        axis.set_minor_formatter(NullFormatter())


def plot_times(t, outdir):
    cols = [c for c in ("t_r_over_tau", "t_f_over_tau") if t.has(c)]
    if not cols or not np.isfinite(t.a).any():
        return None
    use, _ = fit_set(t)
    fig, ax = plt.subplots(figsize=(6, 4.2))
    for imm in (0, 1):
        sel = (t.immersed == imm) & use & np.isfinite(t.a) & (t.a > 0)
        if not sel.any():
            continue
        for c in cols:
            keys = [float(a) for a, s in zip(t.a, sel) if s]
            g = group_means(keys, t.col(c)[sel])
            if not g:
                continue
            ks = sorted(g)
            filled = c == "t_f_over_tau"
            ax.errorbar(ks, [g[k][0] for k in ks], yerr=[g[k][1] for k in ks], fmt=MARKERS[imm] + "-",
                        color=COLOURS[imm], mfc=COLOURS[imm] if filled else "white", ms=6, capsize=3,
                        lw=0.8, label=rf"{LABELS[imm]}, ${'t_f' if filled else 't_r'}/\tau$")
    ax.set_xscale("log")
    nice_log_axis(ax.xaxis)
    ax.set_xlabel(r"column aspect ratio $a = H_0/L_0$")
    ax.set_ylabel(r"dimensionless time $t/\tau$")
    ax.set_title("Runout time $t_r$ (open) and final time $t_f$ (filled)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    path = os.path.join(outdir, "times.png")
    fig.savefig(path, dpi=DPI, bbox_inches="tight")
    plt.close(fig)
    return path


def column_mass(t, rho, porosity):
    """Column mass per unit depth (kg/m): a mass column, else rho (1 - phi) L0 H0."""
    for c in ("mass", "M"):
        if t.has(c):
            return t.col(c), c
    phi = t.col("porosity") if t.has("porosity") else np.full(t.n, porosity)
    phi = np.where(np.isfinite(phi), phi, porosity)
    return rho * (1.0 - phi) * t.col("L0") * t.col("H0"), "rho (1 - phi) L0 H0"


def scaling_x(t, rho, rho_f, porosity):
    """x = (1/L0) (rho/(rho - rho_f))^gamma sqrt(E_k^fr), eq. (12) with (1, 0, 1, 1/2)."""
    M, how = column_mass(t, rho, porosity)
    rs = t.col("rho") if t.has("rho") else np.full(t.n, rho)
    rf = t.col("rho_f") if t.has("rho_f") else np.full(t.n, rho_f)
    rs = np.where(np.isfinite(rs), rs, rho)
    rf = np.where(np.isfinite(rf), rf, rho_f)
    rf = np.where(t.immersed == 1, rf, 0.0)
    ek = 0.5 * M * t.col("U_fr") ** 2
    return (rs / (rs - rf)) * np.sqrt(ek) / t.col("L0"), how


def plot_scaling(t, outdir, fits_out, rho, rho_f, porosity, split):
    if not all(t.has(c) for c in ("runout", "U_fr", "L0")):
        return None
    if not (t.has("H0") or t.has("mass") or t.has("M")):
        return None
    x, how = scaling_x(t, rho, rho_f, porosity)
    y = t.col("runout")
    # as in Fig. 13: short columns of horizontal grains (theta0 = 0) do not collapse
    keep = np.array([not (th is not None and abs(th) < 1e-9 and a < split)
                     for th, a in zip(t.theta0, t.a)], dtype=bool)
    ok = keep & np.isfinite(x) & np.isfinite(y) & (x > 0) & (y > 0)
    if ok.sum() < 2:
        return None
    fig, ax = plt.subplots(figsize=(6, 4.4))
    allx, ally = [], []
    for imm in (0, 1):
        sel = ok & (t.immersed == imm)
        if not sel.any():
            continue
        keys = [(float(a), theta_key(th)) for a, th, s in zip(t.a, t.theta0, sel) if s]
        gx = group_means(keys, x[sel])
        gy = group_means(keys, y[sel])
        ks = sorted(set(gx) & set(gy))
        xm = np.array([gx[k][0] for k in ks])
        xs = np.array([gx[k][1] for k in ks])
        ym = np.array([gy[k][0] for k in ks])
        ys = np.array([gy[k][1] for k in ks])
        allx += list(xm)
        ally += list(ym)
        ax.errorbar(xm, ym, xerr=xs, yerr=ys, fmt=MARKERS[imm], color=COLOURS[imm], mfc="white", ms=6,
                    capsize=2, lw=0.8, label=LABELS[imm])
    f = power_fit(allx, ally)
    fits_out["scaling"] = {
        "x": "(1/L0) * rho/(rho - rho_f) * sqrt(M U_fr^2 / 2)",
        "exponents_eq12": {"alpha": 1, "beta": 0, "gamma": 1, "delta": 0.5},
        "mass": how,
        "rho": rho, "rho_f": rho_f,
        "fit": f,
    }
    if f is not None:
        lo, hi = f["x_range"]
        xx = np.geomspace(lo / 1.3, hi * 1.3, 50)
        se = f["exponent_se"]
        se_txt = f" ± {se:.3f}" if se is not None else ""
        ax.plot(xx, f["prefactor"] * xx ** f["exponent"], color="k", lw=1.2,
                label=f"fit: slope {f['exponent']:.3f}{se_txt}")
        # guide of slope 1 through the geometric centre of the data
        xc = math.exp(np.mean(np.log(allx)))
        yc = math.exp(np.mean(np.log(ally)))
        ax.plot(xx, yc * xx / xc, color="0.5", ls="--", lw=1, label="slope 1")
    ax.set_xscale("log")
    ax.set_yscale("log")
    nice_log_axis(ax.xaxis)
    nice_log_axis(ax.yaxis)
    ax.set_xlabel(r"$\frac{1}{L_0}\,\frac{\rho}{\rho-\rho_f}\,\sqrt{E_k^{fr}}$  (kg$^{1/2}$ s$^{-1}$ m$^{-1/2}$)")
    ax.set_ylabel(r"runout $(L_f - L_0)/L_0$")
    ax.set_title(r"Runout scaling, eq. (12): $E_k^{fr} = M\,U_{fr}^2/2$")
    ax.legend(fontsize=8, loc="upper left")
    fig.tight_layout()
    path = os.path.join(outdir, "scaling.png")
    fig.savefig(path, dpi=DPI, bbox_inches="tight")
    plt.close(fig)
    return path


def print_fits(fits):
    def fmt(v, p=4):
        return "   n/a" if v is None else f"{v:.{p}g}"
    for key in ("runout", "height"):
        if key not in fits:
            continue
        print(f"{key} ({fits[key]['column']}, a_c = {fits[key]['split']:g}, rows: {fits[key]['rows']}):")
        for cond in ("dry", "immersed"):
            if cond not in fits[key]:
                continue
            for branch in ("short", "tall"):
                f = fits[key][cond][branch]
                if f is None:
                    print(f"  {cond:8s} {branch:5s}: too few points")
                    continue
                print(f"  {cond:8s} {branch:5s}: {fmt(f['prefactor'])} (± {fmt(f['prefactor_se'], 2)}) "
                      f"a^{fmt(f['exponent'])} (± {fmt(f['exponent_se'], 2)})  n={f['n']}  "
                      f"a in [{f['x_range'][0]:g}, {f['x_range'][1]:g}]")
    if "scaling" in fits and fits["scaling"]["fit"]:
        f = fits["scaling"]["fit"]
        print(f"scaling eq. (12): runout = {fmt(f['prefactor'])} x^{fmt(f['exponent'])} "
              f"(± {fmt(f['exponent_se'], 2)}), n={f['n']}")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("table", help="sweep table (CSV, one row per run)")
    ap.add_argument("outdir", help="folder for the figures and fits.json")
    ap.add_argument("--split", type=float, default=3.0, help="a_c between short and tall columns for the runout (3)")
    ap.add_argument("--height-split", type=float, default=1.0, help="a_c for the final height (1)")
    ap.add_argument("--rho", type=float, default=1840.0, help="grain density (kg/m^3) if no rho column")
    ap.add_argument("--rho-f", type=float, default=1000.0, help="fluid density (kg/m^3) of immersed rows")
    ap.add_argument("--porosity", type=float, default=0.22,
                    help="porosity for the column mass when the table has neither mass nor porosity")
    ap.add_argument("--quiet", action="store_true")
    args = ap.parse_args(argv)
    if not os.path.isfile(args.table):
        print(f"sweep_plot: no table {args.table}", file=sys.stderr)
        return 2
    t = Table(args.table)
    os.makedirs(args.outdir, exist_ok=True)
    fits = {"table": os.path.abspath(args.table), "rows": t.n}
    made = []
    steps = [
        lambda: plot_vs_a(t, "runout", args.split, r"runout $(L_f - L_0)/L_0$", "Normalised runout",
                          "runout.png", args.outdir, fits, "runout"),
        lambda: plot_vs_a(t, "Hf_over_H0", args.height_split, r"final height $H_f/H_0$",
                          "Normalised final height", "height.png", args.outdir, fits, "height"),
        lambda: plot_times(t, args.outdir),
        lambda: plot_scaling(t, args.outdir, fits, args.rho, args.rho_f, args.porosity, args.split),
    ]
    failed = 0
    for s in steps:
        try:
            p = s()
        except Exception as e:  # one bad figure must not stop the others
            plt.close("all")
            failed += 1
            print(f"sweep_plot: figure failed: {e!r}", file=sys.stderr)
            continue
        if p:
            made.append(p)
    with open(os.path.join(args.outdir, "fits.json"), "w") as f:
        json.dump(fits, f, indent=2)
    if not args.quiet:
        print_fits(fits)
        for p in made:
            print("wrote", p)
        print("wrote", os.path.join(args.outdir, "fits.json"))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())

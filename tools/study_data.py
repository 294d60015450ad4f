#!/usr/bin/python3
"""The data of a talus study for its figures and claims (study_figures.py, study_claims.py):
runs.csv read into rows, seed means and spreads, the quantities the paper derives (eq. 12's
x, the dissipated fraction) and the piecewise power-law fits of its Fig. 6."""
import json
import math
import os
import sys

import numpy as np

TOOLS = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, TOOLS)
import talus_read  # noqa: E402
import talus_plot  # noqa: E402  (Run: the series' collapse rows and time axis; num, arr)
import sweep_plot  # noqa: E402  (power_fit, nice_log_axis)

DPI = 120
G = 9.81  # the decks' gravity: summary.json has g* (column.g_star) but not g
TARGETS = (0.125, 0.25, 0.5, 1, 2, 4, 8, 16)
THETAS = (-90, -60, -45, -30, 0, 30, 45, 60, 90)
CONDS = ("dry", "immersed")
COLOUR = {"dry": "tab:red", "immersed": "tab:blue"}
MARK = {"dry": "o", "immersed": "s"}
NUMERIC = ("aspect_ratio", "grains", "runout", "Hf_H0", "t_r_tau", "t_f_tau", "anisotropy", "theta_star",
           "U_fr", "wall_seconds")
PAPER_EQ12_SLOPE = 0.995
KEY_LABEL = {"t_r_tau": r"$t_r/\tau$", "t_f_tau": r"$t_f/\tau$", "runout": "runout"}



class Skip(Exception):
    """A figure without its data: one line on stderr, not an error."""


# --------------------------------------------------------------------------- table

def fnum(x):
    try:
        v = float(x)
    except (TypeError, ValueError):
        return math.nan
    return v


def nearest_target(a):
    if not (math.isfinite(a) and a > 0):
        return None
    return min(TARGETS, key=lambda t: abs(math.log(a / t)))


class Row:
    """One run of runs.csv; its summary and series are read on first use."""

    def __init__(self, d, study_dir):
        self.group = d.get("group", "").strip()
        self.scale = d.get("scale", "").strip()
        self.cond = d.get("condition", "").strip()
        self.v = {k: fnum(d.get(k)) for k in NUMERIC}
        self.a = self.v["aspect_ratio"]
        self.target = nearest_target(self.a)
        th = (d.get("theta0") or "").strip()
        self.theta0 = None if th.lower() in ("", "random", "nan") else fnum(th)
        self.seed = d.get("seed", "").strip()
        self.status = (d.get("status") or "").strip()
        self.done = self.status == "done"
        self.dir = os.path.join(study_dir, (d.get("run") or "").strip())
        self._summary = None
        self._run = None

    @property
    def summary(self):
        if self._summary is None:
            self._summary = talus_read.read_summary(os.path.join(self.dir, "summary.json"), strict=False)
        return self._summary

    @property
    def run(self):
        """talus_plot.Run of the folder (series.csv, summary.json)."""
        if self._run is None:
            self._run = talus_plot.Run(self.dir)
            self._summary = self._run.summary
        return self._run

    def has_series(self):
        return os.path.isfile(os.path.join(self.dir, "series.csv")) and self.run.collapse is not None

    def get(self, key):
        """A runs.csv column, else a summary.json key, else a derived value; nan if none."""
        if key in self.v:
            return self.v[key]
        if key in DERIVED:
            return DERIVED[key](self)
        x = talus_plot.num(self.summary, key)
        return math.nan if x is None else x

    def label(self):
        return f"seed {self.seed}" + ("" if self.done else f" ({self.status})")


def load(study_dir):
    path = os.path.join(study_dir, "runs.csv")
    if not os.path.isfile(path):
        raise SystemExit(f"no {path}")
    return [Row(d, study_dir) for d in talus_read.read_rows(path)]


def pick_scale(rows, want=None):
    """The rows of one scale: `want`, else paper if any of its runs is done, else the scale
    with the most runs done."""
    scales = sorted({r.scale for r in rows})
    if want:
        return [r for r in rows if r.scale == want], want
    if not scales:
        return [], ""
    best = max(scales, key=lambda s: (s == "paper" and any(r.done for r in rows if r.scale == s),
                                      sum(r.done for r in rows if r.scale == s)))
    return [r for r in rows if r.scale == best], best


def select(rows, group=None, cond=None, target=None, theta0="any"):
    return [r for r in rows if (group is None or r.group == group) and (cond is None or r.cond == cond)
            and (target is None or r.target == target) and (theta0 == "any" or r.theta0 == theta0)]


def stats(rows, key):
    """(mean, std, n) of the done rows' finite values; std nan below 2 seeds."""
    v = np.array([r.get(key) for r in rows if r.done], dtype=float)
    v = v[np.isfinite(v)]
    if v.size == 0:
        return math.nan, math.nan, 0
    return float(v.mean()), float(v.std(ddof=1)) if v.size > 1 else math.nan, int(v.size)


def bucket(rows, by):
    out = {}
    for r in rows:
        k = by(r)
        if k is not None:
            out.setdefault(k, []).append(r)
    return dict(sorted(out.items()))


def means(rows, key, by, xkey=None):
    """[(bucket key, x, mean, std, n)]: x the mean of xkey over the bucket's done rows, else the key."""
    pts = []
    for k, rs in bucket(rows, by).items():
        m, s, n = stats(rs, key)
        if n:
            pts.append((k, stats(rs, xkey)[0] if xkey else k, m, s, n))
    return pts


# --------------------------------------------------------------------------- derived values

def ep_ratio(r):
    """rho/(rho - rho_f) = g/g*: 1 dry, G/column.g_star immersed."""
    gs = talus_plot.num(r.summary, "column.g_star")
    return G / gs if (r.cond == "immersed" and gs) else 1.0


def eq12_x(r):
    """(1/L0) rho/(rho - rho_f) sqrt(E_k^fr), eq. (12) with (alpha, beta, gamma, delta) = (1, 0, 1, 1/2)."""
    L0 = talus_plot.num(r.summary, "column.L0")
    ek = talus_plot.num(r.summary, "collapse.Ek_fr")
    if ek is None:  # E_k^fr = M U_fr^2 / 2 from the released mass
        M = talus_plot.num(r.summary, "energy.M0") or talus_plot.num(r.summary, "final.mass")
        ek = 0.5 * M * r.v["U_fr"] ** 2 if M and math.isfinite(r.v["U_fr"]) else None
    if not L0 or ek is None or ek <= 0:
        return math.nan
    return ep_ratio(r) * math.sqrt(ek) / L0


def ed_fraction(r):
    """E_d at the end over E_p(0)."""
    ed, ep0 = talus_plot.num(r.summary, "energy.Ed_final"), talus_plot.num(r.summary, "energy.Ep0")
    return ed / ep0 if ed is not None and ep0 else math.nan


DERIVED = {"eq12_x": eq12_x, "ed_fraction": ed_fraction}


# --------------------------------------------------------------------------- fits

def hinge_fit(a, y, breaks):
    """Continuous piecewise power law y = C (a/a_c)^s1 below a_c, C (a/a_c)^s2 above, least
    squares in log space; a_c the break of `breaks` with the least residual (each branch needs
    two points strictly on its side). None if no break qualifies."""
    a, y = np.asarray(a, float), np.asarray(y, float)
    ok = np.isfinite(a) & np.isfinite(y) & (a > 0) & (y > 0)
    x, Y = np.log(a[ok]), np.log(y[ok])
    best = None
    for b in breaks:
        xb = math.log(b)
        if (x < xb).sum() < 2 or (x > xb).sum() < 2:
            continue
        X = np.column_stack([np.ones_like(x), np.minimum(x - xb, 0), np.maximum(x - xb, 0)])
        coef, *_ = np.linalg.lstsq(X, Y, rcond=None)
        rss = float(((Y - X @ coef) ** 2).sum())
        if best is None or rss < best[0] - 1e-12:
            best = (rss, b, coef, X)
    if best is None:
        return None
    rss, b, coef, X = best
    dof = len(x) - 3
    se = (np.sqrt(np.clip(np.diag(rss / dof * np.linalg.pinv(X.T @ X)), 0, None)) if dof > 0
          else np.full(3, math.nan))
    nan2none = lambda v: None if not math.isfinite(v) else float(v)  # noqa: E731
    return {"a_c": float(b), "short_exponent": float(coef[1]), "short_se": nan2none(se[1]),
            "tall_exponent": float(coef[2]), "tall_se": nan2none(se[2]), "C_at_a_c": math.exp(coef[0]),
            "rss_log": rss, "n": int(len(x)), "a_range": [float(np.exp(x.min())), float(np.exp(x.max()))]}


def fit_vs_a(rows, cond, key, breaks=None):
    """Two-branch fit of the random columns' seed means against a; breaks None: the best
    break on a fine log grid over the data's span (the paper: runout break between 2 and 4
    dry, 1 and 2 immersed)."""
    pts = means(select(rows, "random", cond), key, lambda r: r.target, "aspect_ratio")
    if len(pts) < 4:
        return None
    x, y = [p[1] for p in pts], [p[2] for p in pts]
    return hinge_fit(x, y, np.geomspace(min(x), max(x), 241)[1:-1] if breaks is None else breaks)


def fig6_fits(rows):
    return {c: {"runout": fit_vs_a(rows, c, "runout"), "Hf_H0": fit_vs_a(rows, c, "Hf_H0", [1.0])} for c in CONDS}


def eq12_points(rows):
    """Seed means (x, y) of eq. (12) per (group, condition, target, theta0); short columns of
    horizontal grains (theta0 = 0) left out, as in Fig. 13."""
    keep = [r for r in rows if not (r.theta0 == 0 and r.target is not None and r.target < 1)]
    by = lambda r: r.target and (r.group, r.cond, r.target, -999 if r.theta0 is None else r.theta0)  # noqa: E731
    out = []
    for k, rs in bucket(keep, by).items():
        (xm, xs, n), (ym, ys, _) = stats(rs, "eq12_x"), stats(rs, "runout")
        if n and xm > 0 and ym > 0:
            out.append((k, xm, xs, ym, ys, n))
    return out


def eq12_fit(rows):
    pts = eq12_points(rows)
    f = sweep_plot.power_fit([p[1] for p in pts], [p[3] for p in pts])
    if f:
        f = dict(f, paper_slope=PAPER_EQ12_SLOPE,
                 x="(1/L0) * rho/(rho - rho_f) * sqrt(collapse.Ek_fr), rho/(rho-rho_f) = g/column.g_star")
    return f, pts

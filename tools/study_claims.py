#!/usr/bin/python3
"""The statements of Coppin et al. (2023), Sections II-V, checked against a talus study.

Usage: study_claims.py STUDY_DIR OUT.md [--scale paper|reduced]

Reads STUDY_DIR/runs.csv and the runs' summary.json / series.csv (through
study_figures.py) and writes a markdown table, one row per statement: what talus
measures, its value (seed means ± std, n), and whether the statement holds, computed
with the criterion listed under the table. `not run`: the data are missing. Runs whose
status is not `done` are left out. One table per scale in the study unless --scale.
"""
import argparse
import math
import os
import sys
import traceback

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import study_figures as sf  # noqa: E402

from study_figures import select, stats  # noqa: E402

CLAIMS = []
ORIENTED = (0.5, 8)


class NotRun(Exception):
    pass


def claim(section, statement, measures, criterion):
    def reg(fn):
        CLAIMS.append((section, statement, measures, criterion, fn))
        return fn
    return reg


# --------------------------------------------------------------------------- helpers

def fmt(m, s=math.nan, n=None, p=3):
    if not math.isfinite(m):
        return "nan"
    t = f"{m:.{p}g}" + (f" ± {s:.2g}" if math.isfinite(s) else "")
    return t + (f" (n={n})" if n is not None else "")


def need(x, what):
    if not x:
        raise NotRun(what)
    return x


def by_target(rows, cond, key, group="random"):
    """{target: (mean, std, n)} of a group's seed means."""
    return {k: (m, s, n) for k, _, m, s, n in sf.means(select(rows, group, cond), key, lambda r: r.target)}


def by_theta(rows, cond, a, key):
    return {k: (m, s, n) for k, _, m, s, n in sf.means(select(rows, "oriented", cond, a), key, lambda r: r.theta0)}


def spearman(x, y):
    if len(x) < 3:
        return math.nan
    rx, ry = (np.argsort(np.argsort(v)).astype(float) for v in (x, y))
    return float(np.corrcoef(rx, ry)[0, 1])


def sd(s):
    return s if math.isfinite(s) else 0.0


def tally(ok, what="cases"):
    """yes if all, partly if at least half, else no: over the cases tested."""
    ok = [bool(o) for o in ok]
    need(ok, "no cases")
    k, n = sum(ok), len(ok)
    return "yes" if k == n else (f"partly ({k}/{n} {what})" if 2 * k >= n else "no")


def close(m, s, ref, ref_s=0.0, tol=0.0):
    """|m - ref| <= max(2 sqrt(s^2 + ref_s^2), tol)."""
    return abs(m - ref) <= max(2 * math.hypot(sd(s), ref_s), tol)


def gap_str(d):
    return ", ".join(f"{k:g}: {fmt(*v[:2])}" for k, v in d.items())


# --------------------------------------------------------------------------- II

def porosity(rows, group, ref, ref_s):
    m, s, n = need_stats(select(rows, group), "sample.porosity")
    return fmt(m, s, n), "yes" if close(m, s, ref, ref_s) else "no"


def need_stats(rows, key, where=""):
    m, s, n = stats(rows, key)
    need(n, f"no {key}" + (f" {where}" if where else ""))
    return m, s, n


@claim("II",
       "random columns: porosity φ = 0.237 ± 0.014",
       "sample.porosity, random runs",
       "|mean − 0.237| ≤ 2·√(std² + 0.014²)")
def c_phi_random(rows):
    return porosity(rows, "random", 0.237, 0.014)


@claim("II",
       "oriented columns: porosity φ = 0.207 ± 0.017",
       "sample.porosity, oriented runs",
       "|mean − 0.207| ≤ 2·√(std² + 0.017²)")
def c_phi_oriented(rows):
    return porosity(rows, "oriented", 0.207, 0.017)


# --------------------------------------------------------------------------- III

@claim("III",
       "“The differences between dry and immersed collapses vanish for short columns”",
       "D(a) = (R_dry − R_imm)/R_dry, R = (L_f−L_0)/L_0, random",
       "D at the smallest a tested is the smallest D and ≤ 0.25 (yes); one of the two (partly)")
def c_short_same(rows):
    dry, imm = by_target(rows, "dry", "runout"), by_target(rows, "immersed", "runout")
    d = {a: ((dry[a][0] - imm[a][0]) / dry[a][0],) for a in sorted(set(dry) & set(imm)) if dry[a][0] > 0}
    need(len(d) >= 2, "dry and immersed at 2 aspect ratios")
    a0 = min(d)
    ok = [d[a0][0] <= min(v[0] for v in d.values()), d[a0][0] <= 0.25]
    return "D: " + ", ".join(f"{a:g}: {v[0]:.2f}" for a, v in d.items()), tally(ok, "tests")


@claim("III",
       "“In dry columns, t_r/τ is nearly constant”",
       "t_r/τ seed means over a, dry random",
       "coefficient of variation of the seed means over a ≤ 0.2 (yes), ≤ 0.35 (partly)")
def c_tr_const(rows):
    v = [m for m, _, _ in by_target(rows, "dry", "t_r_tau").values()]
    need(len(v) >= 3, "3 aspect ratios")
    cv = float(np.std(v, ddof=1) / np.mean(v))
    txt = f"{fmt(float(np.mean(v)), float(np.std(v, ddof=1)))} over {len(v)} a, CV {cv:.2f}"
    return txt, "yes" if cv <= 0.2 else ("partly (CV ≤ 0.35)" if cv <= 0.35 else "no")


@claim("III",
       "dry “t_f/τ … after a maximum at H_0/L_0 = 1”",
       "argmax over a of the dry t_f/τ seed means",
       "the maximum is at a = 1 (yes), at a neighbouring target 0.5 or 2 (partly)")
def c_tf_peak(rows):
    d = need(by_target(rows, "dry", "t_f_tau"), "dry t_f")
    need(len(d) >= 3 and 1 in d, "dry t_f at a = 1 and 2 others")
    top = max(d, key=lambda a: d[a][0])
    v = "yes" if top == 1 else ("partly (peak at a = %g)" % top if top in (0.5, 2) else "no")
    return f"peak at a = {top:g}: {fmt(*d[top])}" + ("" if top == 1 else f"; a = 1: {fmt(*d[1])}"), v


@claim("III",
       "dry tall columns: “t_f/τ gets closer to t_r/τ”",
       "(t_f − t_r)/τ, dry random, at a = 1 and the tallest a",
       "the gap at the tallest a < the gap at a = 1")
def c_tf_tr_close(rows):
    tf, tr = by_target(rows, "dry", "t_f_tau"), by_target(rows, "dry", "t_r_tau")
    g = {a: (tf[a][0] - tr[a][0],) for a in sorted(set(tf) & set(tr))}
    need(1 in g and max(g) > 1, "dry t_r, t_f at a = 1 and a taller one")
    return f"gap a=1: {g[1][0]:.2f}, a={max(g):g}: {g[max(g)][0]:.2f}", "yes" if g[max(g)][0] < g[1][0] else "no"


@claim("III",
       "immersed: “both t_r/τ and t_f/τ increase with H_0/L_0”",
       "Spearman ρ of the seed means against a, immersed random",
       "ρ ≥ 0.8 for both t_r and t_f (yes); no if both < 0.4; else partly")
def c_imm_increase(rows):
    rho = {}
    for key in ("t_r_tau", "t_f_tau"):
        d = by_target(rows, "immersed", key)
        need(len(d) >= 3, "3 immersed aspect ratios")
        rho[key] = spearman(list(d), [v[0] for v in d.values()])
    ok = [r >= 0.8 for r in rho.values()]
    v = "yes" if all(ok) else ("no" if all(r < 0.4 for r in rho.values()) else "partly (one ρ < 0.8)")
    return f"ρ(t_r) = {rho['t_r_tau']:.2f}, ρ(t_f) = {rho['t_f_tau']:.2f}", v


@claim("III",
       "immersed tallest columns: “the associated decrease of both t_r/τ and t_f/τ”",
       "immersed random t_r/τ, t_f/τ at the tallest a against their maximum over a",
       "the tallest a's mean is below the maximum, for t_r and t_f (k/2)")
def c_imm_decrease(rows):
    out, ok = [], []
    for key in ("t_r_tau", "t_f_tau"):
        d = by_target(rows, "immersed", key)
        need(len(d) >= 3, "3 immersed aspect ratios")
        top = max(d, key=lambda a: d[a][0])
        ok.append(top != max(d))
        out.append(f"{key}: max at a={top:g}, tallest a={max(d):g}")
    return "; ".join(out), tally(ok, "times")


@claim("III",
       "“leading to longer collapses in the immersed cases”",
       "t_r/τ and t_f/τ, immersed − dry, random, per a",
       "immersed mean > dry mean at every a and time (all: yes; ≥ half: partly)")
def c_imm_longer(rows):
    ok = []
    for key in ("t_r_tau", "t_f_tau"):
        dry, imm = by_target(rows, "dry", key), by_target(rows, "immersed", key)
        ok += [imm[a][0] > dry[a][0] for a in set(dry) & set(imm)]
    return f"{sum(ok)}/{len(ok)} (a, time) pairs longer immersed", tally(ok, "pairs")


@claim("III",
       "runout: “piecewise power law … steeper for the case of short columns”",
       "(L_f−L_0)/L_0 ∝ a^s, continuous two-branch fit in log space (break: least residual), random",
       "short exponent > tall exponent, dry and immersed (k/2)")
def c_runout_branches(rows):
    f = {c: v["runout"] for c, v in sf.fig6_fits(rows).items() if v["runout"]}
    need(f, "4 aspect ratios")
    txt = "; ".join(f"{c}: {fmt(v['short_exponent'], v['short_se'] or math.nan)} | "
                    f"{fmt(v['tall_exponent'], v['tall_se'] or math.nan)}" for c, v in f.items())
    return txt, tally([v["short_exponent"] > v["tall_exponent"] for v in f.values()], "conditions")


@claim("III",
       "runout transition “between 2 and 4 for the dry case and between 1 and 2 for the immersed case”",
       "break a_c of the runout fit",
       "2 ≤ a_c ≤ 4 dry, 1 ≤ a_c ≤ 2 immersed (k/2)")
def c_runout_break(rows):
    f = {c: v["runout"] for c, v in sf.fig6_fits(rows).items() if v["runout"]}
    need(f, "4 aspect ratios")
    rng = {"dry": (2, 4), "immersed": (1, 2)}
    ok = [rng[c][0] <= v["a_c"] <= rng[c][1] for c, v in f.items()]
    return "; ".join(f"{c}: a_c = {v['a_c']:.2g}" for c, v in f.items()), tally(ok, "conditions")


@claim("III",
       "H_f/H_0: piecewise power law, “the transition occurs at H_0/L_0 = 1 in both cases”",
       "break a_c of the H_f/H_0 fit with a free break",
       "1/√2 ≤ a_c ≤ √2, dry and immersed (k/2)")
def c_hf_break(rows):
    f = {c: sf.fit_vs_a(rows, c, "Hf_H0") for c in sf.CONDS}
    f = need({c: v for c, v in f.items() if v}, "4 aspect ratios")
    ok = [2 ** -0.5 <= v["a_c"] <= 2 ** 0.5 for v in f.values()]
    return "; ".join(f"{c}: a_c = {v['a_c']:.2g}" for c, v in f.items()), tally(ok, "conditions")


@claim("III",
       "H_f/H_0 tall branch: “a lower slope for the immersed case”",
       "tall exponent of the H_f/H_0 fit (a_c = 1)",
       "|tall exponent| immersed < dry")
def c_hf_slope(rows):
    f = {c: v["Hf_H0"] for c, v in sf.fig6_fits(rows).items() if v["Hf_H0"]}
    need(len(f) == 2, "dry and immersed fits")
    s = {c: v["tall_exponent"] for c, v in f.items()}
    return f"dry {s['dry']:.3f}, immersed {s['immersed']:.3f}", "yes" if abs(s["immersed"]) < abs(s["dry"]) else "no"


@claim("III",
       "the fluid prevents sliding, “leading to higher final heights”",
       "H_f/H_0, immersed − dry, random, a ≥ 2",
       "immersed mean > dry mean at every a ≥ 2")
def c_hf_higher(rows):
    dry, imm = by_target(rows, "dry", "Hf_H0"), by_target(rows, "immersed", "Hf_H0")
    common = sorted(a for a in set(dry) & set(imm) if a >= 2)
    need(common, "dry and immersed at a ≥ 2")
    ok = [imm[a][0] > dry[a][0] for a in common]
    return ", ".join(f"a={a:g}: {dry[a][0]:.3f} → {imm[a][0]:.3f}" for a in common), tally(ok, "a")


@claim("III/VI",
       "“the fluid phase reducing the runout”",
       "(L_f−L_0)/L_0, immersed − dry, random, per a",
       "immersed mean < dry mean at every a")
def c_runout_lower(rows):
    dry, imm = by_target(rows, "dry", "runout"), by_target(rows, "immersed", "runout")
    common = sorted(set(dry) & set(imm))
    need(common, "dry and immersed at one a")
    return f"{sum(imm[a][0] < dry[a][0] for a in common)}/{len(common)} a", tally(
        [imm[a][0] < dry[a][0] for a in common], "a")


def shape_ratio(r):
    """∫_0^Lf h dx / (h(0) Lf / 2): < 1 hollow (concave), ≈ 1 triangular."""
    x, h = sf.talus_plot.arr(r.summary, "profile.x"), sf.talus_plot.arr(r.summary, "profile.h")
    Lf = sf.talus_plot.num(r.summary, "collapse.Lf")
    if x is None or h is None or len(x) != len(h) or not Lf or not h[0] > 0:
        return math.nan
    k = x <= Lf
    return float(np.trapz(h[k], x[k]) / (0.5 * h[0] * Lf)) if k.sum() > 1 else math.nan


@claim("III",
       "“Tall columns form a concave deposit shape in dry collapses and a roughly triangular shape in immersed”",
       "r = ∫h dx / (h(0) L_f/2) of the deposit (r < 1 hollow, 1 triangle), random, a ≥ 4",
       "dry r < 1 and dry r < immersed r at each a ≥ 4")
def c_deposit_shape(rows):
    out, ok = [], []
    for a in (4, 8, 16):
        d, i = (stats([r for r in select(rows, "random", c, a)], "shape_ratio") for c in sf.CONDS)
        if d[2] and i[2]:
            ok.append(d[0] < 1 and d[0] < i[0])
            out.append(f"a={a:g}: dry {fmt(*d)}, imm {fmt(*i)}")
    need(out, "dry and immersed profiles at a ≥ 4")
    return "; ".join(out), tally(ok, "a")


sf.DERIVED["shape_ratio"] = shape_ratio


@claim("III",
       "“the initial random orientation is slightly anisotropic and aligned along the horizontal”",
       "sample.order = ⟨cos 2θ⟩ at the release, random runs",
       "mean − 2·std > 0 (n = 1: value > 0)")
def c_initial_order(rows):
    m, s, n = need_stats(select(rows, "random"), "sample.order")
    return fmt(m, s, n), "yes" if m - 2 * sd(s) > 0 else "no"


def fabric_run(rows, cond, a, theta0):
    r = sf.first_with_series(select(rows, "random" if theta0 is None else "oriented", cond, a, theta0))
    return (r, sf.fabric_rows(r)) if r is not None and sf.fabric_rows(r) is not None else (None, None)


@claim("III",
       "“the moving grains’ anisotropy increases with time, having a steeper increase in dry collapses” (a = 8)",
       "a(t) of series.csv (rows with ≥ 10 moving grains), random a = 8, one seed",
       "a(end) > a(start) in both; the mean rate over the first half of t_f larger dry (3 tests)")
def c_aniso_time(rows):
    rate, ok = {}, []
    for c in sf.CONDS:
        r, fr = fabric_run(rows, c, 8, None)
        need(r, f"{c} a = 8 fabric series")
        t, _, an = fr
        ok.append(an[-1] > an[0])
        half = t <= t[0] + 0.5 * (t[-1] - t[0])
        rate[c] = (an[half][-1] - an[0]) / max(t[half][-1] - t[0], 1e-12)
    ok.append(rate["dry"] > rate["immersed"])
    return f"da/d(t/τ): dry {rate['dry']:.3f}, immersed {rate['immersed']:.3f}", tally(ok, "tests")


@claim("III",
       "“the final values of θ* and a are similar for both cases [dry, immersed]” (a = 8, random)",
       "fabric.theta_star, fabric.anisotropy at the end, random a = 8",
       "|Δθ*| ≤ max(10°, 2 std), |Δa| ≤ max(0.1, 2 std) (k/2)")
def c_final_fabric_same(rows):
    th = [need_stats(select(rows, "random", c, 8), "theta_star", f"{c} a = 8") for c in sf.CONDS]
    an = [need_stats(select(rows, "random", c, 8), "anisotropy", f"{c} a = 8") for c in sf.CONDS]
    ok = [close(th[0][0], th[0][1], th[1][0], sd(th[1][1]), 10),
          close(an[0][0], an[0][1], an[1][0], sd(an[1][1]), 0.1)]
    return (f"θ*: {fmt(*th[0])} / {fmt(*th[1])}; a: {fmt(*an[0])} / {fmt(*an[1])}", tally(ok, "quantities"))


@claim("III/VI",
       "grains align with the flow, “nearly horizontal orientations”, “a nematic configuration”",
       "final θ* (fabric.theta_star), random, a ≥ 2, per (condition, a)",
       "|mean θ*| ≤ 15° for every (condition, a)")
def c_horizontal_random(rows):
    d = [(c, a, v) for c in sf.CONDS for a, v in by_target(rows, c, "theta_star").items() if a >= 2]
    need(d, "random a ≥ 2")
    return ", ".join(f"{c[0]}{a:g}: {v[0]:.1f}°" for c, a, v in d), tally([abs(v[0]) <= 15 for *_, v in d], "cases")


# --------------------------------------------------------------------------- IV

def theta_panels(rows, key):
    """{(cond, a): {theta0: (mean, std, n)}} for the oriented panels with data."""
    out = {(c, a): by_theta(rows, c, a, key) for c in sf.CONDS for a in ORIENTED}
    return need({k: v for k, v in out.items() if v}, f"oriented runs with {key}")


def moving_fraction(r):
    m, n = sf.talus_plot.num(r.summary, "fabric.moving_grains"), sf.talus_plot.num(r.summary, "sample.grains")
    return m / n if m is not None and n else math.nan


sf.DERIVED["moving_fraction"] = moving_fraction


@claim("IV",
       "θ0 = 0 “brick wall”: “only a few grains are released from the column, forming a steplike deposit”",
       "runout and moving-grain fraction (fabric.moving_grains / sample.grains) at θ0 = 0 against the other θ0",
       "in each (condition, a) panel θ0 = 0 has the least runout and the least moving fraction")
def c_brick_wall(rows):
    R = theta_panels(rows, "runout")
    F = {(c, a): by_theta(rows, c, a, "moving_fraction") for c, a in R}
    ok, out = [], []
    for k, d in R.items():
        if 0 in d and len(d) > 1:
            f = F.get(k, {})
            ok.append(min(d, key=lambda t: d[t][0]) == 0 and (not f or min(f, key=lambda t: f[t][0]) == 0))
            out.append(f"{k[0][0]}{k[1]:g}: R(0) {d[0][0]:.3g} vs min other "
                       f"{min(v[0] for t, v in d.items() if t != 0):.3g}"
                       + (f", moving {f[0][0]:.2f}" if 0 in f else ""))
    need(out, "θ0 = 0 and another θ0")
    return "; ".join(out), tally(ok, "panels")


@claim("IV",
       "“a longer runout when the main grain orientation favors the slide at release (θ0 < 0)”",
       "runout at −θ against +θ, θ ∈ {30, 45, 60}, per (condition, a)",
       "R(−θ) > R(+θ) for every pair")
def c_negative_further(rows):
    ok = []
    for d in theta_panels(rows, "runout").values():
        ok += [d[-t][0] > d[t][0] for t in (30, 45, 60) if t in d and -t in d]
    need(ok, "±θ pairs")
    return f"{sum(ok)}/{len(ok)} pairs", tally(ok, "pairs")


def random_stats(rows, cond, a, key):
    return stats(select(rows, "random", cond, a), key)


@claim("IV",
       "θ0 ≈ 90°: “the runout distance is almost that of columns with initially randomly oriented grains”",
       "runout at θ0 = ±90 (pooled) against random, same (condition, a)",
       "|R(±90) − R_random| ≤ max(2·√(std² + std_random²), 0.1·R_random)")
def c_vertical_random(rows):
    ok, out = [], []
    for c in sf.CONDS:
        for a in ORIENTED:
            v = stats([r for r in select(rows, "oriented", c, a) if r.theta0 in (90, -90)], "runout")
            rnd = random_stats(rows, c, a, "runout")
            if v[2] and rnd[2]:
                ok.append(close(v[0], v[1], rnd[0], sd(rnd[1]), 0.1 * rnd[0]))
                out.append(f"{c[0]}{a:g}: {fmt(*v)} vs {fmt(*rnd)}")
    need(out, "θ0 = ±90 and random at the same a")
    return "; ".join(out), tally(ok, "panels")


@claim("IV",
       "“the column runout is slightly affected by θ0, with a marked difference when θ0 = 0”",
       "runout at θ0 ≠ 0 against random, same (condition, a)",
       "|R(θ0) − R_random| ≤ 0.3·R_random for every θ0 ≠ 0")
def c_runout_slight(rows):
    ok = []
    for (c, a), d in theta_panels(rows, "runout").items():
        rnd = random_stats(rows, c, a, "runout")
        if rnd[2]:
            ok += [abs(v[0] - rnd[0]) <= 0.3 * rnd[0] for t, v in d.items() if t != 0]
    need(ok, "oriented and random at the same a")
    return f"{sum(ok)}/{len(ok)} (θ0, panel) within 30 %", tally(ok, "cases")


@claim("IV",
       "tall columns: “collapses consistently last longer than in columns with an initially random grain "
       "orientation”",
       "t_f/τ at a = 8, θ0 ≠ 0, against random a = 8",
       "t_f(θ0) > t_f(random) mean for every θ0 ≠ 0 and condition")
def c_tall_longer(rows):
    ok = []
    for c in sf.CONDS:
        rnd = random_stats(rows, c, 8, "t_f_tau")
        if rnd[2]:
            ok += [v[0] > rnd[0] for t, v in by_theta(rows, c, 8, "t_f_tau").items() if t != 0]
    need(ok, "oriented and random a = 8")
    return f"{sum(ok)}/{len(ok)} longer", tally(ok, "cases")


@claim("IV",
       "tall columns: “longer collapses for θ0 = −30°”",
       "argmax over θ0 of t_f/τ at a = 8",
       "the maximum is at θ0 = −30, per condition (k/2)")
def c_minus30(rows):
    out, ok = [], []
    for c in sf.CONDS:
        d = by_theta(rows, c, 8, "t_f_tau")
        if len(d) > 1:
            top = max(d, key=lambda t: d[t][0])
            ok.append(top == -30)
            out.append(f"{c}: max at {top:g}° ({fmt(*d[top])})")
    need(out, "oriented a = 8 t_f")
    return "; ".join(out), tally(ok, "conditions")


@claim("IV",
       "short columns: “longer collapse durations … when θ0 ≠ [0°; 90°]”",
       "t_f/τ at a = 0.5: mean over θ0 ∉ {0, ±90} against mean over θ0 ∈ {0, ±90}",
       "the former larger, per condition (k/2)")
def c_short_longer(rows):
    out, ok = [], []
    for c in sf.CONDS:
        d = by_theta(rows, c, 0.5, "t_f_tau")
        inside = [v[0] for t, v in d.items() if t in (0, 90, -90)]
        other = [v[0] for t, v in d.items() if t not in (0, 90, -90)]
        if inside and other:
            ok.append(np.mean(other) > np.mean(inside))
            out.append(f"{c}: {np.mean(other):.3g} vs {np.mean(inside):.3g}")
    need(out, "oriented a = 0.5 t_f")
    return "; ".join(out), tally(ok, "conditions")


@claim("IV",
       "final anisotropy: “a peak at θ0 = 0°”",
       "argmax over θ0 of fabric.anisotropy, per (condition, a)",
       "the maximum is at θ0 = 0 in every panel")
def c_aniso_peak(rows):
    ok = [max(d, key=lambda t: d[t][0]) == 0 for d in theta_panels(rows, "anisotropy").values() if 0 in d]
    need(ok, "θ0 = 0 anisotropy")
    return f"{sum(ok)}/{len(ok)} panels peak at 0°", tally(ok, "panels")


@claim("IV",
       "“the attraction to the common value a ∈ [0.54 : 0.62] indicates a behavior independent of θ0”",
       "fabric.anisotropy at θ0 ≠ 0, per (condition, a, θ0)",
       "mean within [0.54 − 2·std, 0.62 + 2·std] (std = 0.015 for one seed)")
def c_aniso_common(rows):
    v = [x for d in theta_panels(rows, "anisotropy").values() for t, x in d.items() if t != 0]
    need(v, "θ0 ≠ 0 anisotropy")
    tol = [2 * (x[1] if math.isfinite(x[1]) else 0.015) for x in v]
    ok = [0.54 - e <= x[0] <= 0.62 + e for x, e in zip(v, tol)]
    m = [x[0] for x in v]
    return (f"{fmt(float(np.mean(m)), float(np.std(m)))} over {len(v)}, range {min(m):.2f}–{max(m):.2f}",
            tally(ok, "cases"))


@claim("IV",
       "oriented columns “transition towards a main horizontal orientation”",
       "final θ* at θ0 ≠ 0, per (condition, a, θ0)",
       "|mean θ*| ≤ 15°")
def c_horizontal_oriented(rows):
    v = [x for d in theta_panels(rows, "theta_star").values() for t, x in d.items() if t != 0]
    need(v, "θ0 ≠ 0 θ*")
    return f"max |θ*| {max(abs(x[0]) for x in v):.1f}° over {len(v)}", tally([abs(x[0]) <= 15 for x in v], "cases")


# --------------------------------------------------------------------------- V

@claim("V",
       "“Short columns dissipate a smaller fraction of their initial potential energy”",
       "energy.Ed_final / energy.Ep0, random, against a",
       "Spearman ρ ≥ 0.8, dry and immersed (k/2)")
def c_dissipation(rows):
    out, ok = [], []
    for c in sf.CONDS:
        d = by_target(rows, c, "ed_fraction")
        if len(d) >= 3:
            rho = spearman(list(d), [v[0] for v in d.values()])
            ok.append(rho >= 0.8)
            out.append(f"{c}: {d[min(d)][0]:.2f} (a={min(d):g}) → {d[max(d)][0]:.2f} (a={max(d):g}), ρ = {rho:.2f}")
    need(out, "3 aspect ratios with energy.Ed_final")
    return "; ".join(out), tally(ok, "conditions")


def series_runs(rows):
    return [r for r in rows if r.done and r.has_series() and r.run.rows("ekx", "eky", "ekr") is not None]


@claim("V",
       "“the rotational kinetic energy E_kr is negligible when compared to … E_kx and E_ky”",
       "max E_kr / max (E_kx + E_ky) over the collapse, runs with series.csv",
       "< 0.1 in every run")
def c_ekr(rows):
    v = []
    for r in need(series_runs(rows), "series.csv"):
        ekx, eky, ekr = r.run.rows("ekx", "eky", "ekr")
        if np.nanmax(ekx + eky) > 0:
            v.append(float(np.nanmax(ekr) / np.nanmax(ekx + eky)))
    need(v, "series with kinetic energies")
    return f"max {max(v):.3f} over {len(v)} runs", tally([x < 0.1 for x in v], "runs")


@claim("V",
       "tall columns: “a rapid increase in E_ky, … then transitioning to E_kx rising”",
       "times of the maxima of E_ky and E_kx, random a = 8, runs with series.csv",
       "t(max E_ky) < t(max E_kx) in every run")
def c_eky_first(rows):
    ok, out = [], []
    for r in series_runs(select(rows, "random", target=8)):
        t, ekx, eky = r.run.rows("time", "ekx", "eky")
        ty, tx = t[np.nanargmax(eky)], t[np.nanargmax(ekx)]
        ok.append(ty < tx)
        out.append(f"{r.cond}: {r.run.t_axis(ty):.2f} vs {r.run.t_axis(tx):.2f} τ")
    need(out, "a = 8 series")
    return "; ".join(out), tally(ok, "runs")


@claim("V",
       "immersed: “the fluid keeps the kinetic energy for much longer than the grains … E_kf > 0 at t = t_f”",
       "fluid.final_ek against final.ek (grains) at the end, immersed runs",
       "fluid.final_ek > final.ek in every run")
def c_ekf(rows):
    v = [(r.get("fluid.final_ek"), r.get("final.ek")) for r in select(rows, cond="immersed") if r.done]
    v = [x for x in v if all(map(math.isfinite, x))]
    need(v, "immersed fluid.final_ek")
    ratio = [f / max(g, 1e-300) for f, g in v]
    return (f"E_kf/E_k grains at t_f: median {np.median(ratio):.3g} (n={len(v)})",
            tally([f > g for f, g in v], "runs"))


@claim("V",
       "eq. (12): the data “collapses on a single trend for both dry and immersed cases, whatever the column aspect"
       " ratio or the initial main grain orientation”",
       "r² of the log-log fit of runout against eq. (12)'s x, all groups",
       "r² ≥ 0.9 (yes), ≥ 0.8 (partly)")
def c_eq12_collapse(rows):
    f, _ = sf.eq12_fit(rows)
    need(f, "2 points of eq. (12)")
    v = "yes" if f["r2"] >= 0.9 else ("partly (r² ≥ 0.8)" if f["r2"] >= 0.8 else "no")
    return f"r² = {f['r2']:.3f} (n={f['n']})", v


@claim("V",
       "eq. (12): “the best fitting line has a slope of 0.995”",
       "slope of that fit ± its standard error",
       "|slope − 0.995| ≤ max(2·se, 0.05)")
def c_eq12_slope(rows):
    f, _ = sf.eq12_fit(rows)
    need(f, "2 points of eq. (12)")
    se = f["exponent_se"] if f["exponent_se"] is not None else math.nan
    return fmt(f["exponent"], se, f["n"]), "yes" if abs(f["exponent"] - 0.995) <= max(2 * sd(se), 0.05) else "no"


# --------------------------------------------------------------------------- table

def cell(s):
    return str(s).replace("|", "\\|").replace("\n", " ")


def table(rows, scale, study_dir):
    done = sum(r.done for r in rows)
    groups = ", ".join(f"{g}: {sum(r.done for r in rows if r.group == g)}/{sum(r.group == g for r in rows)}"
                       for g in ("random", "oriented"))
    out = [f"## Scale `{scale}`: {done} of {len(rows)} runs done ({groups})",
           "", f"From `{os.path.join(study_dir, 'runs.csv')}`; runs not `done` are left out; values are seed means "
           "± std over the seeds of one (group, condition, target a, θ0).", "",
           "| # | section | statement (brief quote) | what talus measures | talus value (mean ± std, n seeds) "
           "| holds? |",
           "|---|---|---|---|---|---|"]
    crit = []
    for i, (sec, stmt, meas, criterion, fn) in enumerate(CLAIMS, 1):
        try:
            val, ok = fn(rows)
        except NotRun as e:
            val, ok = f"— ({e})", "not run"
        except Exception as e:  # a row must not stop the table: say so, and where
            traceback.print_exc()
            val, ok = f"— (error: {e!r})", "not run"
        out.append(f"| {i} | {sec} | {cell(stmt)} | {cell(meas)} | {cell(val)} | {ok} |")
        crit.append(f"{i}. {criterion}")
    return out + ["", "Criteria of the `holds?` column (`partly`: the share of the cases that hold):", ""] + crit \
        + [""]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("study_dir")
    ap.add_argument("out_md")
    ap.add_argument("--scale", help="paper or reduced (default: every scale in runs.csv)")
    args = ap.parse_args(argv)
    rows = sf.load(args.study_dir)
    scales = [args.scale] if args.scale else sorted({r.scale for r in rows}, key=lambda s: s != "paper")
    lines = ["# Coppin et al. (2023), Sections II-V, against talus", ""]
    for s in scales:
        lines += table([r for r in rows if r.scale == s], s, args.study_dir)
    if not scales:
        lines.append(f"No runs in `{os.path.join(args.study_dir, 'runs.csv')}`: nothing to check.")
    os.makedirs(os.path.dirname(os.path.abspath(args.out_md)), exist_ok=True)
    with open(args.out_md, "w") as f:
        f.write("\n".join(lines))
    print("wrote", args.out_md)
    return 0


if __name__ == "__main__":
    sys.exit(main())

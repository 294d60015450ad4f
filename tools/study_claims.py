#!/usr/bin/python3
"""The statements of Coppin et al. (2023), Sections II-V, checked against a talus study.

Usage: study_claims.py STUDY_DIR OUT.md [--scale paper|reduced]

Reads STUDY_DIR/runs.csv and the runs' summary.json / series.csv (through
study_figures.py) and writes a markdown table, one row per statement: what talus
measures, its value (seed means ± std, n), and whether the statement holds, computed
with the criterion listed under the table. `not run`: the data are missing. Runs whose
status is not `done` are left out. One table per scale in the study unless --scale.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from study_claims_base import *  # noqa: E402,F401,F403
import argparse  # noqa: E402
import traceback  # noqa: E402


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


import study_claims_oriented  # noqa: E402,F401  (Sections IV-V, registered after II-III)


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

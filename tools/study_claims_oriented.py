"""The claims of Sections IV (oriented columns) and V (energies, eq. 12): registered on import,
after those of Sections II-III in study_claims.py."""
from study_claims_base import *  # noqa: F401,F403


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

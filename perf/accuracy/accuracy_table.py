#!/usr/bin/python3
"""Tables and Pareto plots of the speed/accuracy study (run_accuracy.sh).

usage: accuracy_table.py OUT_DIR VARIANTS_TXT PREFIX
Reads OUT_DIR/<variant>_s<seed>/summary.json. For every run: the cost (wall time, NSCD
iterations) and the error of each measure against the reference run of the same seed, which
must have released the same sample (sample.state_hash; a row that did not is an error).
The seed spread of a measure is the standard deviation of the reference over the seeds: an
error below it does not matter. Writes PREFIX.csv (one row per run), PREFIX_summary.csv (one
row per variant: median cost ratio to `none`, mean |error|, mean |error| / spread) and
PREFIX.png (mean |error| / spread against the cost ratio, one panel per measure). The cost
is the CPU time (RUN/cpu_seconds, written by run_accuracy.sh) when every run has it, else the
NSCD iterations (which miss the fluid's share).
"""
import csv
import json
import os
import statistics
import sys

MEASURES = [("runout", "collapse.runout"), ("Hf/H0", "collapse.Hf_over_H0"), ("t_r/tau", "collapse.t_r_over_tau"),
            ("t_f/tau", "collapse.t_f_over_tau"), ("Ed/Ep0", None), ("overlap/d", None),
            ("anisotropy", "fabric.anisotropy")]


def collapse_overlap(run, sm):
    """Largest overlap measured from the positions in the collapse (series rows from 0.01 s
    after the release), over d: the released sample's own overlap, the same for every
    variant of a seed, is left out."""
    if not sm.get("overlap.max_over_d"):
        return float("nan")
    d = sm["overlap.max"] / sm["overlap.max_over_d"]
    t0 = sm["collapse.t_release"] + 0.01
    rows = read_rows(run + "/series.csv")
    return max((float(r["overlap"]) for r in rows if float(r["time"]) >= t0), default=float("nan")) / d


def read_rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def value(sm, name, key):
    if name == "Ed/Ep0":
        return sm["energy.Ed_final"] / sm["energy.Ep0"]
    if name == "overlap/d":
        return sm["_overlap"]
    v = sm.get(key)
    return float("nan") if v is None else float(v)


def variants(path):
    out = []
    for line in open(path):
        line = line.strip()
        if line and not line.startswith("#"):
            out.append(line.split("|")[0].strip())
    return out


def main(out_dir, variants_txt, prefix):
    names = variants(variants_txt)
    runs = {}
    for v in names:
        for entry in sorted(os.listdir(out_dir)):
            if entry.startswith(v + "_s") and entry[len(v) + 2:].isdigit():
                p = os.path.join(out_dir, entry, "summary.json")
                if os.path.exists(p):
                    sm = json.load(open(p))
                    if sm.get("status") == "done":
                        sm["_overlap"] = collapse_overlap(os.path.join(out_dir, entry), sm)
                        cpu = os.path.join(out_dir, entry, "cpu_seconds")
                        sm["_cpu"] = float(open(cpu).read()) if os.path.exists(cpu) else None
                        runs[(v, int(entry[len(v) + 2:]))] = sm
    seeds = sorted({s for (v, s) in runs if v == "reference"})
    if not seeds:
        sys.exit("accuracy_table: no finished reference run in " + out_dir)
    spread = {}
    for name, key in MEASURES:
        xs = [value(runs[("reference", s)], name, key) for s in seeds]
        spread[name] = statistics.stdev(xs) if len(xs) > 1 else float("nan")
    rows = []
    for (v, s), sm in sorted(runs.items()):
        if ("reference", s) not in runs:
            continue
        ref = runs[("reference", s)]
        if sm.get("sample.state_hash") != ref.get("sample.state_hash"):
            print(f"accuracy_table: {v} seed {s} released another sample than the reference: left out")
            continue
        row = {"variant": v, "seed": s, "wall_s": sm["wall_seconds"], "cpu_s": sm["_cpu"],
               "iterations": sm["nscd.total_iterations"], "steps": sm["steps"],
               "fluid_linear_iterations": sm.get("fluid.linear_iterations", 0)}
        for name, key in MEASURES:
            row[name] = value(sm, name, key)
            row["err " + name] = row[name] - value(ref, name, key)
        rows.append(row)
    os.makedirs(os.path.dirname(prefix) or ".", exist_ok=True)
    cols = list(rows[0].keys())
    with open(prefix + ".csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=cols)
        w.writeheader()
        w.writerows(rows)
    by_cpu = all(r["cpu_s"] is not None for r in rows)
    # Costs are relative to "none" (the deck's own settings), or to the reference where the
    # variants file has no "none" row (a study whose reference is the deck's setting).
    bv = "none" if "none" in names else "reference"
    base = {r["seed"]: r["wall_s"] for r in rows if r["variant"] == bv}
    base_cpu = {r["seed"]: r["cpu_s"] for r in rows if r["variant"] == bv} if by_cpu else {}
    base_it = {r["seed"]: r["iterations"] for r in rows if r["variant"] == bv}
    summary = []
    for v in names:
        rs = [r for r in rows if r["variant"] == v]
        if not rs:
            continue
        srow = {"variant": v, "seeds": len(rs),
                "wall_s_median": statistics.median(r["wall_s"] for r in rs),
                "cost_vs_none": statistics.median(r["wall_s"] / base[r["seed"]] for r in rs if r["seed"] in base)
                if any(r["seed"] in base for r in rs) else float("nan"),
                "iterations_vs_none": statistics.median(r["iterations"] / base_it[r["seed"]] for r in rs
                                                        if r["seed"] in base_it) if base_it else float("nan"),
                "cpu_vs_none": statistics.median(r["cpu_s"] / base_cpu[r["seed"]] for r in rs if r["seed"] in base_cpu)
                if any(r["seed"] in base_cpu for r in rs) else float("nan"),
                "iterations_median": statistics.median(r["iterations"] for r in rs)}
        srow["cost"] = srow["cpu_vs_none"] if by_cpu else srow["iterations_vs_none"]
        for name, _ in MEASURES:
            errs = [abs(r["err " + name]) for r in rs]
            srow["value " + name] = statistics.mean(r[name] for r in rs)
            srow["|err| " + name] = statistics.mean(errs)
            srow["|err|/spread " + name] = statistics.mean(errs) / spread[name] if spread[name] > 0 else float("nan")
        summary.append(srow)
    with open(prefix + "_summary.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(summary[0].keys()))
        w.writeheader()
        w.writerows(summary)
    print(f"cost: {'CPU seconds' if by_cpu else 'NSCD iterations'} relative to {bv}")
    print(f"{'variant':10s} {'wall':>6s} {'cost':>6s} " + " ".join(f"{n:>11s}" for n, _ in MEASURES))
    print(f"{'spread':10s} {'':>6s} {'':>6s} " + " ".join(f"{spread[n]:11.3g}" for n, _ in MEASURES))
    for s in summary:
        print(f"{s['variant']:10s} {s['cost_vs_none']:6.2f} {s['cost']:6.2f} " +
              " ".join(f"{s['|err| ' + n]:11.3g}" for n, _ in MEASURES))
    print("mean value:")
    for s in summary:
        print(f"{s['variant']:10s} {'':>6s} {'':>6s} " + " ".join(f"{s['value ' + n]:11.3g}" for n, _ in MEASURES))
    plot(summary, prefix + ".png", "CPU time / none" if by_cpu else "NSCD iterations / none")


def plot(summary, path, xlabel):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(2, 4, figsize=(14, 6.5))
    for ax, (name, _) in zip(axes.flat, MEASURES):
        # The overlap has an absolute target (1 % of d), not a seed spread.
        absolute = name == "overlap/d"
        pts = [(s["cost"], s[("value " if absolute else "|err|/spread ") + name], s["variant"])
               for s in summary if s["variant"] != "reference"]
        for x, y, v in pts:
            ax.plot(x, y, "o", color="C0")
            ax.annotate(v, (x, y), fontsize=7, xytext=(3, 3), textcoords="offset points")
        front, best = [], float("inf")  # Pareto front: no cheaper point is more accurate
        for x, y, v in sorted(pts):
            if y < best:
                front.append((x, y))
                best = y
        if front:
            ax.plot(*zip(*front), "-", color="C1", lw=1)
        ax.axhline(0.01 if absolute else 1.0, color="grey", ls="--", lw=0.8)
        ax.set_xscale("log")
        ax.set_title(name + (" in the collapse (dashed: 1 %)" if absolute else ""), fontsize=9)
        ax.set_xlabel(xlabel, fontsize=8)
        ax.set_ylabel("largest overlap / d" if absolute else "|error| / seed spread", fontsize=8)
    axes.flat[-1].axis("off")
    fig.suptitle("speed against accuracy: error against the reference of the same sample (dashed: seed spread)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    main(*sys.argv[1:])

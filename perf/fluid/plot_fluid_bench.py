#!/usr/bin/env python3
"""Plot perf/fluid/fluid_bench CSV files: assembly throughput and GMRES iterations/time
against node count. Usage: plot_fluid_bench.py OUT.png a.csv [b.csv ...]
(Debian's matplotlib lives under /usr/bin/python3.)"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
import talus_read  # noqa: E402

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def main():
    out, files = sys.argv[1], sys.argv[2:]
    fig, ax = plt.subplots(1, 3, figsize=(13, 4))
    for f in files:
        rows = talus_read.read_rows(f)
        if not rows:
            continue
        label = "%s rank(s) x %s thread(s)" % (rows[0]["ranks"], rows[0]["threads"])
        n = [float(r["nodes"]) for r in rows]
        ax[0].plot(n, [float(r["elements_per_s_per_core"]) / 1e6 for r in rows], "o-", label=label)
        ax[1].plot(n, [float(r["krylov_its"]) for r in rows], "o-", label=label)
        ax[2].plot(n, [float(r["krylov_solve_s"]) + float(r["prec_setup_s"]) for r in rows], "o-", label=label)
    ax[0].set_ylabel("assembly (M elements / s / core)")
    ax[1].set_ylabel("GMRES iterations (RILUK(1))")
    ax[2].set_ylabel("preconditioner + GMRES time (s)")
    for a in ax:
        a.set_xscale("log")
        a.set_xlabel("nodes")
        a.grid(True, which="both", alpha=0.3)
    ax[2].set_yscale("log")
    ax[0].legend()
    fig.tight_layout()
    fig.savefig(out, dpi=100)


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Figures of the collapse benchmark: ms per step and iterations per step per variant.

usage: plot_collapse.py collapse.csv collapse.png
"""
import os
import statistics
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
import talus_read  # noqa: E402

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(src, dst):
    rows = talus_read.read_rows(src)
    decks = sorted({r["deck"] for r in rows})
    fig, axes = plt.subplots(len(decks), 2, figsize=(12, 3.2 * len(decks) + 1), squeeze=False)
    for i, deck in enumerate(decks):
        rs = [r for r in rows if r["deck"] == deck]
        variants = list(dict.fromkeys(r["variant"] for r in rs))
        threads = sorted({int(r["threads"]) for r in rs})
        w = 0.8 / len(threads)
        ax = axes[i][0]
        for j, t in enumerate(threads):
            ys = [statistics.median([float(r["ms_per_step"]) for r in rs
                                     if r["variant"] == v and int(r["threads"]) == t] or [0.0])
                  for v in variants]
            ax.bar([x + j * w for x in range(len(variants))], ys, w, label=f"{t} thread(s)")
        ax.set_xticks([x + 0.4 - w / 2 for x in range(len(variants))])
        ax.set_xticklabels(variants, rotation=30, ha="right", fontsize=8)
        ax.set_ylabel("ms per step (median of repeats)")
        ax.set_title(f"{deck}: time per step in the fast flow")
        ax.legend(fontsize=8)
        ax = axes[i][1]
        t1 = list({r["variant"]: r for r in rs if int(r["threads"]) == threads[0]}.values())
        xs = range(len(t1))
        ax.bar(xs, [float(r["it_mean"]) for r in t1], 0.4, label="mean")
        ax.bar([x + 0.4 for x in xs], [float(r["it_p95"]) for r in t1], 0.4, label="95th percentile")
        ax.set_xticks([x + 0.2 for x in xs])
        ax.set_xticklabels([r["variant"] for r in t1], rotation=30, ha="right", fontsize=8)
        ax.set_yscale("log")
        ax.set_ylabel("NSCD iterations per step")
        ax.set_title(f"{deck}: iterations per step")
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(dst, dpi=110)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])

#!/usr/bin/env python3
"""Markdown table of the preparation study: per variant, the mean and spread over seeds of the
porosity, H0 and orientation order, and the median preparation wall time.
usage: prep_table.py perf/results/prep.csv"""
import os, statistics as st, sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
import talus_read  # noqa: E402

rows = talus_read.read_rows(sys.argv[1])
by = {}
for r in rows:
    by.setdefault((r["deck"], r["variant"]), []).append(r)
base = {}
print("| deck | variant | seeds | porosity mean (min-max) | H0 mean (m) | <cos 2 theta> mean (min-max) | "
      "prep wall s (median) | vs first | deposit / frozen / free sim s (mean) |")
print("|---|---|---|---|---|---|---|---|---|")
for (deck, v), rs in by.items():
    f = lambda k: [float(r[k]) for r in rs]
    wall = st.median(f("prep_wall"))
    base.setdefault(deck, wall)
    sim = " / ".join(f"{st.mean(f(k + '_sim_s')):.2f}" for k in ("deposit", "settle_frozen", "settle_free"))
    print(f"| {deck.split('/')[-1]} | {v} | {len(rs)} | {st.mean(f('porosity')):.4f} ({min(f('porosity')):.4f}-"
          f"{max(f('porosity')):.4f}) | {st.mean(f('H0')):.4f} | {st.mean(f('order')):+.3f} ({min(f('order')):+.3f}-"
          f"{max(f('order')):+.3f}) | {wall:.1f} | {base[deck] / wall:.2f}x | {sim} |")

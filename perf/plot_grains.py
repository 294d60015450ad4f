"""Plot perf/results/grains.csv: step time vs grains (log-log slope), throughput, speed-up."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
import talus_read  # noqa: E402

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

rows = talus_read.read_rows(sys.argv[1])
fig, ax = plt.subplots(1, 3, figsize=(13, 4))
for t in sorted({r["threads"] for r in rows}):
    sel = [r for r in rows if r["threads"] == t]
    n = np.array([float(r["grains"]) for r in sel])
    step = np.array([float(r["step_ms"]) for r in sel])
    ups = np.array([float(r["updates_per_s"]) for r in sel])
    slope = np.polyfit(np.log(n), np.log(step), 1)[0] if len(n) > 1 else float("nan")
    ax[0].loglog(n, step, "o-", label=f"{t} thread(s), slope {slope:.2f}")
    ax[1].semilogx(n, ups / 1e6, "o-", label=f"{t} thread(s)")
    print(f"threads {t}: step-time slope {slope:.3f}")
ax[0].set(xlabel="grains", ylabel="step time (ms)", title="step time")
ax[1].set(xlabel="grains", ylabel="M contact updates / s", title="NSCD throughput")
one = {r["grains"]: float(r["step_ms"]) for r in rows if r["threads"] == "1"}
two = {r["grains"]: float(r["step_ms"]) for r in rows if r["threads"] == "2"}
ns = sorted(set(one) & set(two), key=float)
ax[2].semilogx([float(n) for n in ns], [one[n] / two[n] for n in ns], "o-")
ax[2].set(xlabel="grains", ylabel="speed-up 1 -> 2 threads", title="thread scaling", ylim=(0, 2.2))
for a in ax[:2]:
    a.legend()
for a in ax:
    a.grid(True, which="both", alpha=0.3)
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=120)

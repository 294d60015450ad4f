"""Readers of talus output shared by the plot, sweep, perf and test scripts: summary.json,
series.csv and the CSV tables (sweep.csv, perf results), and the figures' common style.
Scripts elsewhere in the tree add
this folder to sys.path relative to themselves; `cmake --install` puts it next to
talus_plot.py in share/talus."""
import csv
import json
import math
import os


def read_summary(path, strict=True):
    """summary.json -> dict. strict: errors propagate; otherwise {} if absent or unreadable."""
    if strict:
        with open(path) as f:
            return json.load(f)
    if not os.path.isfile(path):
        return {}
    try:
        with open(path) as f:
            s = json.load(f)
        return s if isinstance(s, dict) else {}
    except (OSError, ValueError):
        return {}


def read_rows(path):
    """CSV with a header -> list of dicts (column -> raw string)."""
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def read_columns(path):
    """CSV -> (dict column -> list of stripped strings, row count); blank rows skipped,
    short rows padded with ''."""
    with open(path, newline="") as f:
        rows = [r for r in csv.reader(f) if r and any(c.strip() for c in r)]
    if not rows:
        return {}, 0
    header = [h.strip() for h in rows[0]]
    body = rows[1:]
    cols = {h: [] for h in header}
    for r in body:
        for i, h in enumerate(header):
            cols[h].append(r[i].strip() if i < len(r) else "")
    return cols, len(body)


def read_series(path):
    """series.csv -> dict name -> float array (empty dict if absent or headerless);
    unparsable or missing cells read as nan."""
    import numpy as np

    if not os.path.isfile(path):
        return {}
    with open(path) as f:
        header = f.readline().strip()
        if not header:
            return {}
        names = [h.strip() for h in header.split(",")]
        rows = []
        for line in f:
            line = line.strip()
            if not line:
                continue
            vals = []
            for tok in line.split(","):
                try:
                    vals.append(float(tok))
                except ValueError:
                    vals.append(math.nan)
            if len(vals) < len(names):
                vals += [math.nan] * (len(names) - len(vals))
            rows.append(vals[: len(names)])
    data = np.array(rows, dtype=float).reshape(-1, len(names))
    return {n: data[:, i] for i, n in enumerate(names)}


def plot_style(plt, dpi):
    """The figures' common look (talus_plot.py, sweep_plot.py)."""
    plt.rcParams.update({
        "figure.dpi": dpi,
        "savefig.dpi": dpi,
        "font.size": 10,
        "axes.grid": True,
        "grid.alpha": 0.3,
        "axes.spines.top": False,
        "axes.spines.right": False,
        "legend.frameon": False,
    })

"""Readers of talus output shared by the plot, sweep, perf and test scripts: summary.json,
series.csv, the CSV tables (sweep.csv, perf results), the snapshots (grains_NNNNNN.h5 and
their XDMF times), and the figures' common style.
Scripts elsewhere in the tree add
this folder to sys.path relative to themselves; `cmake --install` puts it next to
talus_plot.py in share/talus."""
import csv
import glob
import json
import math
import os
import re

try:  # the summary and CSV readers above need no numpy
    import numpy as np
except ImportError:  # pragma: no cover
    np = None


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


# --- summary values, series columns and snapshots (numpy needed from here on)

def num(summary, key):
    """A finite float from the summary, or None."""
    v = summary.get(key)
    if isinstance(v, bool) or v is None:
        return None
    try:
        v = float(v)
    except (TypeError, ValueError):
        return None
    return v if math.isfinite(v) else None


def arr(summary, key):
    """A float array from the summary, or None."""
    v = summary.get(key)
    if not isinstance(v, (list, tuple)) or len(v) == 0:
        return None
    try:
        return np.array([math.nan if x is None else float(x) for x in v], dtype=float)
    except (TypeError, ValueError):
        return None


def has(series, *cols):
    return all(c in series and len(series[c]) > 0 for c in cols)


def snapshot_files(run):
    files = glob.glob(os.path.join(run, "snapshots", "grains_*.h5"))

    def idx(p):
        m = re.search(r"grains_(\d+)\.h5$", p)
        return int(m.group(1)) if m else -1

    return sorted(files, key=idx)


def snapshot_time(path):
    import h5py
    try:
        with h5py.File(path, "r") as f:
            t = f.attrs.get("time")
            if t is None:
                return None
            return float(np.asarray(t).ravel()[0])
    except (OSError, KeyError, ValueError, IndexError):
        return None


def xdmf_times(path):
    """file name -> time, from the temporal collection written by talus (empty if absent)."""
    out = {}
    try:
        with open(path) as f:
            text = f.read()
    except OSError:
        return out
    for block in re.findall(r"<Grid\b[^>]*GridType=\"Uniform\"[^>]*>(.*?)</Grid>", text, flags=re.S):
        tm = re.search(r'<Time\s+Value="([^"]+)"', block)
        fm = re.search(r">\s*([^<>:\s]+\.h5):/", block)
        if tm and fm:
            try:
                out[os.path.basename(fm.group(1))] = float(tm.group(1))
            except ValueError:
                pass
    return out


def read_snapshot(path, what):
    """Datasets named in `what` (e.g. 'disks/xyz') -> dict, missing ones absent."""
    import h5py
    out = {}
    with h5py.File(path, "r") as f:
        for k in what:
            if k in f:
                out[k] = np.asarray(f[k][()])
        t = f.attrs.get("time")
        out["time"] = float(np.asarray(t).ravel()[0]) if t is not None else math.nan
    return out


def pick(items, n):
    """n items evenly spread over a list, first and last included."""
    if len(items) <= n:
        return list(items)
    idx = np.unique(np.round(np.linspace(0, len(items) - 1, n)).astype(int))
    return [items[i] for i in idx]

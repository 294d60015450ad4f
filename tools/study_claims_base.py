"""What the claims of study_claims.py share: the registry (@claim), the data (study_figures),
and the helpers that format and test values."""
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

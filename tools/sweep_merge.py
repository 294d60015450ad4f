#!/usr/bin/python3
"""Merge talus sweep tables for sweep_plot.py, marking each one dry or immersed.

Usage: sweep_merge.py OUT.csv TABLE.csv:IMMERSED [TABLE.csv:IMMERSED ...]

IMMERSED is 0 or 1 (the `immersed` column of sweep_plot.py); the columns are the union of
the tables' (a value a table lacks is left empty), rows in the order given.
"""
import csv
import sys


def main(out, *tables):
    rows, names = [], ["immersed"]
    for spec in tables:
        path, flag = spec.rsplit(":", 1)
        with open(path, newline="") as f:
            for r in csv.DictReader(f):
                r["immersed"] = flag
                rows.append(r)
                names += [k for k in r if k not in names]
    with open(out, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=names, restval="")
        w.writeheader()
        w.writerows(rows)
    print(f"{out}: {len(rows)} rows from {len(tables)} tables")


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    main(*sys.argv[1:])

#!/usr/bin/env bash
# NSCD benchmarks: detection time, sweep throughput, step time vs grain count, 1 vs 2
# threads, peak memory. Writes perf/results/grains.csv and grains.png; prints the table.
# usage: bash perf/run_grains.sh [build dir] [sizes...]
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD="${1:-build}"; shift || true
SIZES="${*:-1000 10000 89000}"
mkdir -p perf/results
OUT=perf/results/grains.csv
export OMP_PROC_BIND=spread OMP_PLACES=threads
"$BUILD/perf/bench_grains" --header 1 1 --kokkos-threads=1 | head -1 > "$OUT"
for n in $SIZES; do
  steps=$(( n >= 50000 ? 10 : (n >= 10000 ? 30 : 100) ))
  for t in 1 2; do
    "$BUILD/perf/bench_grains" "$n" "$steps" --kokkos-threads=$t | tail -1 >> "$OUT"
  done
done
column -s, -t "$OUT"
PY=/usr/bin/python3; [ -x "$PY" ] || PY=python3
"$PY" perf/plot_grains.py "$OUT" perf/results/grains.png

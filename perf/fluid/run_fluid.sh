#!/usr/bin/env bash
# Fluid benchmarks: assembly throughput and GMRES + RILUK(1) solves vs node count, on
# 1 rank x 1 thread, 1 rank x 2 threads and 2 ranks x 1 thread. Writes
# perf/fluid/results/fluid_bench_np<R>_t<T>.csv and fluid_bench.png; prints the tables.
# usage: bash perf/fluid/run_fluid.sh [build dir] [nodes, comma separated]
set -euo pipefail
cd "$(dirname "$0")/../.."
BUILD="${1:-build}"
NODES="${2:-10000,25000,50000,100000}"
R=perf/fluid/results
mkdir -p "$R"
export OMP_PROC_BIND=false OMP_WAIT_POLICY=PASSIVE
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
B="$BUILD/perf/fluid/fluid_bench"
for cfg in "1 1" "1 2" "2 1"; do
  set -- $cfg
  mpirun --oversubscribe -np "$1" "$B" --kokkos-threads="$2" --nodes="$NODES" --csv="$R/fluid_bench_np$1_t$2.csv" \
    > /dev/null
  column -s, -t "$R/fluid_bench_np$1_t$2.csv"
done
PY=/usr/bin/python3; [ -x "$PY" ] || PY=python3
"$PY" perf/fluid/plot_fluid_bench.py "$R/fluid_bench.png" "$R"/fluid_bench_np1_t1.csv "$R"/fluid_bench_np1_t2.csv \
  "$R"/fluid_bench_np2_t1.csv

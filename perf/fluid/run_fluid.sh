#!/usr/bin/env bash
# Fluid benchmarks: assembly throughput and GMRES + RILUK(1) solves vs node count, on
# 1 rank x 1 thread, 1 rank x 2 threads and 2 ranks x 1 thread, REPEATS runs each (default
# 3); perf/fluid/results/fluid_bench_np<R>_t<T>.csv holds the per-size medians (raw runs in
# results/raw/), fluid_bench.png the plot; prints the tables.
# mpirun binds a single rank to one core by default: --bind-to none lets its threads spread.
# usage: bash perf/fluid/run_fluid.sh [build dir] [nodes, comma separated]
set -euo pipefail
cd "$(dirname "$0")/../.."
BUILD="${1:-build}"
NODES="${2:-10000,25000,50000,100000}"
REPEATS="${REPEATS:-3}"
R=perf/fluid/results
mkdir -p "$R/raw"
export OMP_PROC_BIND=false OMP_WAIT_POLICY=PASSIVE
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
B="$BUILD/perf/fluid/fluid_bench"
PY=/usr/bin/python3; [ -x "$PY" ] || PY=python3
for k in $(seq 1 "$REPEATS"); do
  for cfg in "1 1" "1 2" "2 1"; do
    set -- $cfg
    mpirun --oversubscribe --bind-to none -np "$1" "$B" --kokkos-threads="$2" --nodes="$NODES" \
      --csv="$R/raw/np$1_t$2_run$k.csv" > /dev/null
  done
done
for cfg in "1 1" "1 2" "2 1"; do
  set -- $cfg
  "$PY" - "$R/fluid_bench_np$1_t$2.csv" "$R"/raw/np$1_t$2_run*.csv <<'PY'
import csv, statistics, sys
out, files = sys.argv[1], sys.argv[2:]
runs = [list(csv.DictReader(open(f))) for f in files]
keys = list(runs[0][0].keys())
timed = {"assembly_residual_s", "assembly_full_s", "prec_setup_s", "krylov_solve_s"}
with open(out, "w") as f:
    w = csv.DictWriter(f, keys)
    w.writeheader()
    for i, row in enumerate(runs[0]):
        m = dict(row)
        for k in timed:
            m[k] = "%.6f" % statistics.median(float(r[i][k]) for r in runs)
        cores = int(row["ranks"]) * int(row["threads"])
        eps = int(row["elements"]) / float(m["assembly_full_s"])
        m["elements_per_s"], m["elements_per_s_per_core"] = "%.4g" % eps, "%.4g" % (eps / cores)
        w.writerow(m)
PY
  column -s, -t "$R/fluid_bench_np$1_t$2.csv"
done
"$PY" perf/fluid/plot_fluid_bench.py "$R/fluid_bench.png" "$R"/fluid_bench_np1_t1.csv "$R"/fluid_bench_np1_t2.csv \
  "$R"/fluid_bench_np2_t1.csv

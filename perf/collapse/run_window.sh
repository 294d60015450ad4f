#!/usr/bin/env bash
# Fast-flow windows of collapses stepped by perf/bench_window: the same binary over thread
# counts (and, with BENCH set to a CUDA build's bench_window, on the GPU). Makes each window
# once (talus run to a step in the fast flow, run/export_window_step; the sample from the
# cache), then times WINDOW steps REPEATS times per thread count. Appends to CSV.
#
# usage: bash perf/collapse/run_window.sh [build dir]
#   WINDOWS="a1p a16r"   a1p: paper-scale dry a = 1, 0.15 s after the release;
#                        a16r: reduced dry a = 16 (the study's seed 1 deck), 0.3 s after
#   THREADS="1 2"  WINDOW=100  REPEATS=3  WORK=out/perf/window  CSV=perf/results/window.csv
#   BENCH=<bench_window of another build>   (default: the build's own)
set -euo pipefail
cd "$(dirname "$0")/../.."
BUILD="${1:-build}"
TALUS="$BUILD/talus"
BENCH="${BENCH:-$BUILD/perf/bench_window}"
WINDOWS="${WINDOWS:-a1p a16r}"
THREADS="${THREADS:-1 2}"
WINDOW="${WINDOW:-100}"
REPEATS="${REPEATS:-3}"
WORK="${WORK:-out/perf/window}"
CSV="${CSV:-perf/results/window.csv}"
export OMP_PROC_BIND=false OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mkdir -p "$WORK" "$(dirname "$CSV")"

# make_window NAME DECK T STEPS SETS...: the window at the end of T s of collapse, STEPS
# steps after the release. The first run makes the column's sample if the cache lacks it
# (its step count then includes the preparation); the second, from the cached sample,
# starts at the release and exports at its last step.
make_window() {
  local name=$1 deck=$2 t=$3 steps=$4
  shift 4
  local dir="$WORK/$name" sets=(--set column/max_time="$t" --set run/snapshot_every=0 --set run/plot=false
                                --set run/checkpoint_every=0)
  [ -f "$dir/window.txt" ] && return 0
  "$TALUS" run "$deck" --out "$dir" --quiet --kokkos-threads=2 "${sets[@]}" "$@" >/dev/null 2>&1 || true
  rm -rf "$dir"
  "$TALUS" run "$deck" --out "$dir" --quiet --kokkos-threads=2 "${sets[@]}" --set run/export_window_step="$steps" \
    "$@" >/dev/null 2>&1 || true
  [ -f "$dir/window.txt" ] || { echo "no window for $name in $dir" >&2; exit 1; }
}
for w in $WINDOWS; do
  case $w in
    a1p) make_window a1p inputs/dry/column_a1.yaml 0.15 1500 ;;
    a16r) make_window a16r inputs/dry_small/column_a16.yaml 0.3 1500 --set run/seed=1 ;;
    *) echo "unknown window $w" >&2; exit 2 ;;
  esac
done

[ -f "$CSV" ] || echo "date,host,$("$BENCH" "$WORK/$(echo $WINDOWS | cut -d' ' -f1)/window.txt" 0 --header | head -1)" > "$CSV"
for w in $WINDOWS; do
  for t in $THREADS; do
    for r in $(seq "$REPEATS"); do
      line=$("$BENCH" "$WORK/$w/window.txt" "$WINDOW" --kokkos-threads="$t" | tail -1)
      echo "$(date -u +%F),$(hostname),$line" | tee -a "$CSV"
    done
  done
done

#!/usr/bin/env bash
# The collapse benchmark: NSCD cost in the fast flow of a column collapse, the workload
# users run. For each deck it makes (or reuses from the sample cache) the sample,
# releases it, runs into the fast flow and writes a checkpoint there once; then every
# solver variant and thread count restarts from that checkpoint and times the same
# window of steps. Writes perf/results/collapse.csv and collapse.png.
#
# usage: bash perf/collapse/run_collapse.sh [build dir]
#   DECKS="inputs/dry/column_a1.yaml"    decks to measure (paper scale a = 1 by default)
#   FAST_STEPS=1500                      steps after the release before the window (0.15 s)
#   WINDOW=200                           steps timed per variant
#   THREADS="1 2"                        thread counts
#   REPEATS=1                            timed runs per variant and thread count (a row each;
#                                        a variant listed twice is also timed twice)
#   VARIANTS=perf/collapse/variants.txt  one line per variant: name and --set arguments
#   WORK=out/perf/collapse               checkpoints and runs (outside the clone is fine)
#   BASE_SETS="key=value ..."            solver settings of the sample and the run into the flow
#                                        (pinned, so the checkpoint does not follow the defaults)
set -euo pipefail
cd "$(dirname "$0")/../.."
BUILD="${1:-build}"
TALUS="$BUILD/talus"
DECKS="${DECKS:-inputs/dry/column_a1.yaml}"
FAST_STEPS="${FAST_STEPS:-1500}"
WINDOW="${WINDOW:-200}"
THREADS="${THREADS:-1 2}"
REPEATS="${REPEATS:-1}"
VARIANTS="${VARIANTS:-perf/collapse/variants.txt}"
WORK="${WORK:-out/perf/collapse}"
CSV="${CSV:-perf/results/collapse.csv}"
BASE_SETS="${BASE_SETS:-nscd/omega=1 nscd/tail_after=0 nscd/alternate_order=false nscd/check_every=1 nscd/active_set=false nscd/max_splits=0 nscd/stagnation_exit=false nscd/fused_sweep=false nscd/incremental_colours=false nscd/skin=0 nscd/cycle_exit=false}"
base_sets=()
for kv in $BASE_SETS; do base_sets+=(--set "$kv"); done
export OMP_PROC_BIND="${OMP_PROC_BIND:-spread}" OMP_PLACES="${OMP_PLACES:-threads}"
if [ "$(id -u)" -eq 0 ]; then export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1; fi
mkdir -p "$WORK" "$(dirname "$CSV")"
PY=/usr/bin/python3; [ -x "$PY" ] || PY=python3
first=1
for deck in $DECKS; do
  name=$(basename "$deck" .yaml)
  base="$WORK/$name/base"
  # 1. The checkpoint in the fast flow: the sample (cached), the release, FAST_STEPS steps.
  if [ ! -f "$base/checkpoint.h5" ] || [ "$(cat "$base/.fast_steps" 2>/dev/null)" != "$FAST_STEPS" ]; then
    rm -rf "$base"
    echo "[collapse] $name: sample (cached in out/samples) and the release" >&2
    "$TALUS" run "$deck" --out "$WORK/$name/sample" --set column/max_time=1e-3 --set run/snapshot_every=0 \
      --set run/plot=false "${base_sets[@]}" --kokkos-threads=2 > /dev/null
    echo "[collapse] $name: $FAST_STEPS steps into the flow, checkpoint" >&2
    set +e
    "$TALUS" run "$deck" --out "$base" --set run/max_steps="$FAST_STEPS" --set run/snapshot_every=0 \
      --set run/plot=false --set run/checkpoint_every=0 "${base_sets[@]}" --kokkos-threads=2 > /dev/null
    rc=$?
    set -e
    [ "$rc" -eq 3 ] || { echo "[collapse] expected exit 3 (stopped with a checkpoint), got $rc" >&2; exit 1; }
    echo "$FAST_STEPS" > "$base/.fast_steps"
  fi
  # 2. The window, per variant and thread count, restarted from the same checkpoint.
  while read -r vname vsets; do
    case "$vname" in ''|\#*) continue ;; esac
    sets=()
    for kv in $vsets; do sets+=(--set "$kv"); done
    for t in $THREADS; do
     for rep in $(seq 1 "$REPEATS"); do
      run="$WORK/$name/$vname-t$t"
      rm -rf "$run"; cp -r "$base" "$run"
      set +e
      "$TALUS" run "$deck" --out "$run" --restart --set run/max_steps="$WINDOW" --set run/series_every=1 \
        --set run/snapshot_every=0 --set run/checkpoint_every=0 --set run/plot=false "${base_sets[@]}" "${sets[@]}" \
        --kokkos-threads="$t" > /dev/null
      rc=$?
      set -e
      [ "$rc" -eq 3 ] || [ "$rc" -eq 0 ] || { echo "[collapse] $vname t$t failed ($rc); see $run/log.txt" >&2; exit 1; }
      hdr=""; [ $first -eq 1 ] && hdr="--header"
      "$PY" perf/collapse/collapse_row.py $hdr "$run" "$name" "$vname" "$t" "$vsets" >> "$CSV.tmp"
      first=0
     done
    done
  done < "$VARIANTS"
done
mv "$CSV.tmp" "$CSV"
column -s, -t "$CSV" | cut -c1-200
"$PY" perf/collapse/plot_collapse.py "$CSV" "${CSV%.csv}.png"
"$PY" perf/collapse/collapse_table.py "$CSV"

#!/usr/bin/env bash
# Sleeping bodies (nscd/sleep_speed) on whole collapses: each deck run to rest with each
# variant, from its cached sample, and the wall of its collapse windows read from the
# progress log (fast flow and late deposition, in units of tau = sqrt(H0 / g)), beside the
# physics (runout, Hf/H0, t_r/tau, t_f/tau). Writes one CSV row per run.
#
# usage: bash perf/sleep/run_sleep.sh [build dir]
#   DECKS="a/deck.yaml b/deck.yaml"   decks (a study's run folders hold theirs: deck.yaml)
#   VARIANTS=perf/sleep/variants.txt  one line per variant: name and --set arguments
#   THREADS=2                         threads of every run
#   JOBS=1                            runs at once (JOBS=2 with THREADS=1 for physics only)
#   WORK=out/perf/sleep               run folders
#   CSV=perf/results/sleep.csv
set -euo pipefail
cd "$(dirname "$0")/../.."
BUILD="${1:-build}"
DECKS="${DECKS:?set DECKS}"
VARIANTS="${VARIANTS:-perf/sleep/variants.txt}"
THREADS="${THREADS:-2}"
JOBS="${JOBS:-1}"
WORK="${WORK:-out/perf/sleep}"
CSV="${CSV:-perf/results/sleep.csv}"
PY=/usr/bin/python3; [ -x "$PY" ] || PY=python3
mkdir -p "$WORK" "$(dirname "$CSV")"
jobs_file="$WORK/jobs.txt"
: > "$jobs_file"
for deck in $DECKS; do
  name=$(basename "$(dirname "$deck")")
  while read -r vname vsets; do
    case "$vname" in ''|\#*) continue ;; esac
    sets=""
    for kv in $vsets; do sets="$sets --set $kv"; done
    echo "$deck|$name|$vname|$sets|$vsets" >> "$jobs_file"
  done < "$VARIANTS"
done
run_one() {
  IFS='|' read -r deck name vname sets vsets <<< "$1"
  out="$WORK/$name/$vname-t$THREADS"
  rm -rf "$out"; mkdir -p "$(dirname "$out")"
  # shellcheck disable=SC2086
  "$BUILD/talus" run "$deck" --out "$out" --set run/plot=false --set run/snapshot_every=0 $sets \
    --kokkos-threads="$THREADS" > "$out.log" 2>&1 || { echo "[sleep] $name $vname failed; see $out.log" >&2; return 1; }
  echo "[sleep] $name $vname done" >&2
}
export -f run_one
export BUILD WORK THREADS
xargs -P "$JOBS" -d '\n' -I{} bash -c 'run_one "$@"' _ {} < "$jobs_file"
"$PY" perf/sleep/sleep_table.py --csv "$CSV" --threads "$THREADS" "$jobs_file" "$WORK"

#!/usr/bin/env bash
# The first FIRST seconds of a collapse as users run it: the deck released from its cached
# sample and run for FIRST s, once per variant and thread count, each from the release (not
# a window restarted from a checkpoint: the whole early flow, its fast phase included).
# Writes CSV (one row per run) and prints it as a table.
#
# usage: bash perf/collapse/run_first.sh [build dir]
#   DECK=inputs/dry/column_a1.yaml   FIRST=0.5   THREADS="2"   REPEATS=1
#   VARIANTS=perf/collapse/variants_first.txt   (name | --set key=value ...)
#   WORK=out/perf/first   CSV=perf/results/first.csv
set -euo pipefail
cd "$(dirname "$0")/../.."
BUILD="${1:-build}"
TALUS="$BUILD/talus"
DECK="${DECK:-inputs/dry/column_a1.yaml}"
FIRST="${FIRST:-0.5}"
THREADS="${THREADS:-2}"
REPEATS="${REPEATS:-1}"
VARIANTS="${VARIANTS:-perf/collapse/variants_first.txt}"
WORK="${WORK:-out/perf/first}"
CSV="${CSV:-perf/results/first.csv}"
export OMP_PROC_BIND="${OMP_PROC_BIND:-false}"
if [ "$(id -u)" -eq 0 ]; then export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1; fi
mkdir -p "$WORK" "$(dirname "$CSV")"
common=(--set run/snapshot_every=0 --set run/plot=false --set run/checkpoint_every=0 --set run/progress_every=0)
# The sample first (a collapse of 1 ms), so that no timed run makes it.
"$TALUS" run "$DECK" --out "$WORK/sample" --quiet "${common[@]}" --set column/max_time=0.001 > /dev/null
rows=()
for r in $(seq 1 "$REPEATS"); do
  while IFS='|' read -r variant sets; do
    variant="${variant//[[:space:]]/}"  # names hold no space (not xargs: it chokes on an apostrophe)
    [[ -z "$variant" || "$variant" == \#* ]] && continue
    for t in $THREADS; do
      run="$WORK/${variant}_t${t}_r${r}"
      args=()
      for s in $sets; do args+=(--set "$s"); done
      echo "== $variant, $t thread(s), round $r: ${sets:-(defaults)}" >&2
      "$TALUS" run "$DECK" --out "$run" --quiet --kokkos-threads="$t" "${common[@]}" \
        --set column/max_time="$FIRST" "${args[@]}" || echo "   exit $?" >&2
      rows+=("$variant,$t,$r,$run")
    done
  done < "$VARIANTS"
done
/usr/bin/python3 - "$CSV" "${rows[@]}" <<'PY'
import csv, json, sys, yaml
out, rows = sys.argv[1], sys.argv[2:]
cols = ["variant", "threads", "round", "collapse_s", "ms_per_step", "it_per_step", "it_per_substep",
        "unconverged", "worst_error_m", "splits", "cycles", "plateaus", "max_overlap_over_d", "runout", "state_hash"]
table = []
for r in rows:
    v, t, rnd, run = r.split(",")
    s = json.load(open(run + "/summary.json"))
    dt = yaml.safe_load(open(run + "/deck.yaml"))["talus"]["nscd"]["dt"]
    steps = round((s["time"] - s["collapse.t_release"]) / dt)
    table.append([v, t, rnd, f'{s["collapse.stepping_seconds"]:.1f}',
                  f'{1e3 * s["collapse.stepping_seconds"] / steps:.2f}',
                  f'{s["nscd.total_iterations"] / steps:.1f}', f'{s["nscd.mean_iterations"]:.1f}',
                  int(s.get("nscd.unconverged_steps", 0)), f'{s.get("nscd.worst_unconverged_error", 0):.2e}',
                  int(s.get("nscd.splits", 0)), int(s.get("nscd.cycles", 0)), int(s.get("nscd.plateaus", 0)),
                  f'{s["overlap.max_over_d"]:.4f}', f'{s["collapse.runout"]:.3f}', s["state_hash"]])
with open(out, "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(cols)
    w.writerows(table)
print("| " + " | ".join(cols) + " |")
print("|" + "---|" * len(cols))
for row in table:
    print("| " + " | ".join(str(x) for x in row) + " |")
PY

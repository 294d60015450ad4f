#!/usr/bin/env bash
# Speed against accuracy: every variant of variants.txt on SEEDS seeds of DECK, one thread,
# then accuracy_table.py: errors against the reference of the same seed, the seed spread of
# the reference, and the Pareto plots (perf/results/accuracy_<deck>.{csv,png}).
#   perf/accuracy/run_accuracy.sh [DECK] [SEEDS]      (defaults: inputs/default.yaml, "1 2 3")
#   VARIANTS=perf/accuracy/variants_immersed.txt perf/accuracy/run_accuracy.sh inputs/immersed_small/column_a1.yaml
# Finished runs (summary.json with status done) are kept, so an interrupted study resumes.
# Each run's CPU seconds (user + system, /usr/bin/time) go to RUN/cpu_seconds: on a shared
# machine they measure the work where wall time does not.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
deck=${1:-$root/inputs/default.yaml}
seeds=${2:-"1 2 3"}
talus=${TALUS:-$root/build/talus}
variants=${VARIANTS:-$here/variants.txt}
name=${NAME:-$(basename "$(dirname "$deck")")_$(basename "$deck" .yaml)}
[[ "$deck" == "$root/inputs/default.yaml" ]] && name=${NAME:-default}
out=${OUT:-$root/out/accuracy/$name}
export OMP_PROC_BIND=false OMP_NUM_THREADS=1
mkdir -p "$out"
# First the sample of each seed (a collapse of 1 ms), so that no variant pays for it.
for seed in $seeds; do
  "$talus" run "$deck" --out "$out/sample_s$seed" --quiet --kokkos-threads=1 --set run/seed="$seed" \
    --set run/snapshot_every=0 --set run/plot=false --set column/max_time=0.001 > /dev/null || true
done
while IFS='|' read -r variant sets; do
  variant="${variant//[[:space:]]/}"  # names hold no space; xargs choked on an apostrophe in a comment
  [[ -z "$variant" || "$variant" == \#* ]] && continue
  for seed in $seeds; do
    run="$out/${variant}_s$seed"
    if [[ -f "$run/summary.json" ]] && grep -q '"status": "done"' "$run/summary.json"; then continue; fi
    args=(--set run/seed="$seed" --set run/snapshot_every=0 --set run/plot=false)
    for s in $sets; do args+=(--set "${s//\~/ }"); done
    echo "== $variant seed $seed: ${sets:-(defaults)}"
    timer=(); [[ -x /usr/bin/time ]] && timer=(/usr/bin/time -f "%U %S" -o "$run.cpu")
    mkdir -p "$run"
    "${timer[@]}" "$talus" run "$deck" --out "$run" --quiet --kokkos-threads=1 "${args[@]}" || echo "   exit $?"
    [[ -f "$run.cpu" ]] && awk '{print $1 + $2}' "$run.cpu" > "$run/cpu_seconds" && rm -f "$run.cpu"
  done
done < "$variants"
/usr/bin/python3 "$here/accuracy_table.py" "$out" "$variants" "$root/perf/results/accuracy_$name"

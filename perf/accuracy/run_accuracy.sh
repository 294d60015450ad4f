#!/usr/bin/env bash
# Speed against accuracy: every variant of variants.txt on SEEDS seeds of DECK, one thread,
# then accuracy_table.py: errors against the reference of the same seed, the seed spread of
# the reference, and the Pareto plots (perf/results/accuracy_<deck>.{csv,png}).
#   perf/accuracy/run_accuracy.sh [DECK] [SEEDS]      (defaults: inputs/default.yaml, "1 2 3")
# Finished runs (summary.json with status done) are kept, so an interrupted study resumes.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
deck=${1:-$root/inputs/default.yaml}
seeds=${2:-"1 2 3"}
talus=${TALUS:-$root/build/talus}
name=$(basename "$deck" .yaml)
out=${OUT:-$root/out/accuracy/$name}
export OMP_PROC_BIND=false OMP_NUM_THREADS=1
mkdir -p "$out"
# First the sample of each seed, so that every variant collapses it as loaded from the cache
# (a run that makes its sample releases it with its settling velocities, one that reuses it
# from rest: the two differ).
for seed in $seeds; do
  "$talus" run "$deck" --out "$out/sample_s$seed" --quiet --kokkos-threads=1 --set run/seed="$seed" \
    --set run/snapshot_every=0 --set run/plot=false --set column/max_time=0.001 > /dev/null || true
done
while IFS='|' read -r variant sets; do
  variant=$(echo "$variant" | xargs)
  [[ -z "$variant" || "$variant" == \#* ]] && continue
  for seed in $seeds; do
    run="$out/${variant}_s$seed"
    if [[ -f "$run/summary.json" ]] && grep -q '"status": "done"' "$run/summary.json"; then continue; fi
    args=(--set run/seed="$seed" --set run/snapshot_every=0 --set run/plot=false)
    for s in $sets; do args+=(--set "$s"); done
    echo "== $variant seed $seed: ${sets:-(defaults)}"
    "$talus" run "$deck" --out "$run" --quiet --kokkos-threads=1 "${args[@]}" || echo "   exit $?"
  done
done < "$here/variants.txt"
/usr/bin/python3 "$here/accuracy_table.py" "$out" "$here/variants.txt" "$root/perf/results/accuracy_$name"

#!/usr/bin/env bash
# The physics does not move with the solver: reduced-scale columns (a = 1 and 4, seeds
# 1-3) with the legacy and the default NSCD settings, two runs at a time on one thread
# each. Prints the table of docs/validation.md (tools/solver_validation.py).
# usage: bash tools/solver_validation.sh [build dir] [out dir]
#   SOLVERS="legacy default"  which runs to (re)make; JOBS=2 runs at a time
#   CANDIDATE_SETS="key=value ..."  the settings of the solver named `candidate`
#                                   (SOLVERS="default candidate": a proposed default)
#   SAMPLE_DIR=OUT/samples    where the samples are made or reused
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD="${1:-build}"
OUT="${2:-out/solver_validation}"
LEGACY="nscd/tail_after=0 nscd/alternate_order=false nscd/check_every=1 nscd/fused_sweep=false nscd/incremental_colours=false nscd/max_splits=0 nscd/stagnation_exit=false"
if [ "$(id -u)" -eq 0 ]; then export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1; fi
export OMP_PROC_BIND=false
mkdir -p "$OUT"
# The samples first (1 ms of collapse each), so that every solver's run loads its sample and
# its summary counts the collapse alone, whichever solver comes first.
samples=() jobs=()
for a in 1 4; do
  for seed in 1 2 3; do
    samples+=("$BUILD/talus run inputs/dry_small/column_a$a.yaml --out $OUT/a${a}_s${seed}_sample --quiet --kokkos-threads=1 --set run/seed=$seed --set run/snapshot_every=0 --set column/max_time=1e-3 --set column/sample_dir=${SAMPLE_DIR:-$OUT/samples}")
    for solver in ${SOLVERS:-legacy default}; do
      sets=(--set run/seed=$seed --set run/snapshot_every=0 --set column/sample_dir="${SAMPLE_DIR:-$OUT/samples}")
      if [ $solver = legacy ]; then for kv in $LEGACY; do sets+=(--set "$kv"); done; fi
      if [ $solver = candidate ]; then for kv in ${CANDIDATE_SETS:?CANDIDATE_SETS names the candidate}; do sets+=(--set "$kv"); done; fi
      jobs+=("$BUILD/talus run inputs/dry_small/column_a$a.yaml --out $OUT/a${a}_s${seed}_$solver --quiet --kokkos-threads=1 ${sets[*]}")
    done
  done
done
printf '%s\n' "${samples[@]}" | xargs -P "${JOBS:-2}" -I{} sh -c '{} > /dev/null || echo "failed: {}" >&2'
printf '%s\n' "${jobs[@]}" | xargs -P "${JOBS:-2}" -I{} sh -c '{} > /dev/null || echo "failed: {}" >&2'
PY=/usr/bin/python3; [ -x "$PY" ] || PY=python3
set -- ${SOLVERS:-legacy default}
"$PY" tools/solver_validation.py "$OUT" "$1" "${2:-default}"

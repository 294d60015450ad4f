#!/usr/bin/env bash
# Sample preparation study: what each way of making the sample cheaper costs in sample
# statistics. For every variant and seed it makes the sample of a deck from scratch (no
# cache), records the wall time of each preparation stage and the sample's porosity,
# height and orientation order, and writes one CSV row (perf/prep/prep_row.py).
#
# usage: bash perf/prep/run_prep.sh [build dir[,build dir...]]
#   several build dirs: each seed's variants are made by each binary in turn (interleaved, so
#   they share the machine's state), the variant named variant@dir (compare sample_hash)
#   DECK=tests/decks_ok/wide_column.yaml   the column (about 400 grains by default)
#   SEEDS="1 2 3"                          seeds (their spread is the band that matters)
#   VARIANTS=perf/prep/variants.txt        one line per variant: name and --set arguments
#   THREADS=1  WORK=out/perf/prep  CSV=perf/results/prep.csv  EXTRA="key=value ..."
set -euo pipefail
cd "$(dirname "$0")/../.."
IFS=, read -r -a BUILDS <<< "${1:-build}"
DECK="${DECK:-tests/decks_ok/wide_column.yaml}"
SEEDS="${SEEDS:-1 2 3}"
VARIANTS="${VARIANTS:-perf/prep/variants.txt}"
THREADS="${THREADS:-1}"
WORK="${WORK:-out/perf/prep}"
CSV="${CSV:-perf/results/prep.csv}"
extra=()
for kv in ${EXTRA:-}; do extra+=(--set "$kv"); done
export OMP_PROC_BIND="${OMP_PROC_BIND:-spread}" OMP_PLACES="${OMP_PLACES:-threads}"
if [ "$(id -u)" -eq 0 ]; then export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1; fi
PY=/usr/bin/python3; [ -x "$PY" ] || PY=python3
mkdir -p "$WORK" "$(dirname "$CSV")"
hdr=--header
: > "$CSV.tmp"
while read -r vname vsets; do
  case "$vname" in ''|\#*) continue ;; esac
  sets=()
  for kv in $vsets; do sets+=(--set "$kv"); done
  for seed in $SEEDS; do
    for build in "${BUILDS[@]}"; do
      name="$vname"; [ "${#BUILDS[@]}" -gt 1 ] && name="$vname@$(basename "$build")"
      run="$WORK/$(basename "$DECK" .yaml)/$name-s$seed"
      rm -rf "$run"
      "$build/talus" run "$DECK" --out "$run" --set run/seed="$seed" --set column/reuse_sample=false \
        --set column/max_time=1e-3 --set run/snapshot_every=0 --set run/plot=false "${extra[@]}" "${sets[@]}" \
        --kokkos-threads="$THREADS" > /dev/null
      "$PY" perf/prep/prep_row.py $hdr "$run" "$DECK" "$name" "$seed" "$THREADS" "$vsets" >> "$CSV.tmp"
      hdr=""
    done
  done
done < "$VARIANTS"
mv "$CSV.tmp" "$CSV"
"$PY" perf/prep/prep_table.py "$CSV"

#!/usr/bin/env bash
# The fluid's linear solver in an immersed collapse: the same first STEPS steps after the
# release (default 300), restarted from the cached sample, one rank, one thread, for each
# variant: KLU2 with fresh pivots every factorisation (the previous default), KLU2 with the
# pivots kept (fluid/direct/refresh_every 50, the default), Belos + RILUK(1), and Belos
# preconditioned by a KLU2 factorisation kept for LAG set-ups (fluid/preconditioner KLU2).
# Each runs REPEATS times (default 3) and the median wall counts. Prints and writes
# perf/results/fluid_collapse.csv: median wall of the run, of the start-up (one step), the
# stepping wall per step, Newton and Krylov iterations, and the largest fluid
# speed at the end (the variants agree to the solver tolerances, not bit for bit). The
# _nl1e-4 variants end a step's Newton iterations at a residual reduction of 1e-4 instead
# of the decks' 1e-6 (one solve a step instead of two where the first already reaches it).
#   [VARIANTS=regex] [CSV=file] perf/fluid/run_collapse_fluid.sh [DECK ...]
#   (default inputs/immersed_small/column_a4.yaml inputs/immersed/column_a1.yaml; VARIANTS
#   picks variants by an extended regex on the name, matched anywhere: anchor it, ^...$; the
#   start-up one always runs)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
talus=${TALUS:-$root/build/talus}
steps=${STEPS:-300}
repeats=${REPEATS:-3}
out=${OUT:-$root/out/fluid_collapse}
pick=${VARIANTS:-.}
# A subset of the variants does not overwrite the full table unless CSV says so.
default_csv=fluid_collapse.csv; [ -n "${VARIANTS:-}" ] && default_csv=fluid_collapse_subset.csv
csv=${CSV:-$root/perf/results/$default_csv}
decks=${*:-"inputs/immersed_small/column_a4.yaml inputs/immersed/column_a1.yaml"}
export OMP_PROC_BIND=false OMP_NUM_THREADS=1
mkdir -p "$out"
variants=("start|run/max_steps=1"
          "klu2_fresh|fluid/solver=klu2 fluid/direct/refresh_every=1"
          "klu2_kept|fluid/solver=klu2"
          "klu2_kept_nl1e-4|fluid/solver=klu2 fluid/nonlinear/tol=1e-4"
          "belos_riluk|fluid/solver=belos fluid/preconditioner=RILUK"
          "belos_klu2_lag5|fluid/solver=belos fluid/preconditioner=KLU2 fluid/direct/lag=5"
          "belos_klu2_lag20|fluid/solver=belos fluid/preconditioner=KLU2 fluid/direct/lag=20"
          "belos_klu2_lag20_nl1e-4|fluid/solver=belos fluid/preconditioner=KLU2 fluid/direct/lag=20 fluid/nonlinear/tol=1e-4"
          "belos_klu2_lag50|fluid/solver=belos fluid/preconditioner=KLU2 fluid/direct/lag=50")
echo "deck,variant,steps,wall_s,stepping_ms_per_step,newton_iterations,linear_iterations,linear_per_newton,max_fluid_speed" > "$csv.tmp"
for deck in $decks; do
  start=0
  for v in "${variants[@]}"; do
    name=${v%%|*}
    [ "$name" = start ] || [[ "$name" =~ $pick ]] || continue
    args=(--set run/snapshot_every=0 --set run/max_steps=$steps --set "column/sample_dir=$root/out/samples")
    for kv in ${v#*|}; do args+=(--set "$kv"); done
    run=$out/$(basename "$deck" .yaml)_$name
    walls=()
    for r in $(seq "$repeats"); do
      rm -rf "$run"
      t0=$(date +%s.%N)
      "$talus" run "$root/$deck" --out "$run" --quiet --kokkos-threads=1 "${args[@]}" > "$run.txt" 2>&1 || true
      walls+=("$(echo "$(date +%s.%N) - $t0" | bc)")
    done
    wall=$(printf '%s\n' "${walls[@]}" | sort -g | awk '{v[NR] = $1} END {print v[int((NR + 1) / 2)]}')
    [ "$name" = start ] && start=$wall
    /usr/bin/python3 - "$run/checkpoint.h5" "$deck" "$name" "$wall" "$start" >> "$csv.tmp" <<'PY'
import sys
import h5py
import numpy as np
f = h5py.File(sys.argv[1], "r")
a = f.attrs
steps = float(a["step"])
wall, start = float(sys.argv[4]), float(sys.argv[5])
per_step = 1e3 * (wall - start) / (steps - 1) if steps > 1 else float("nan")
nl, lin = float(a["fluid.nonlinear_iterations"]), float(a["fluid.linear_iterations"])
u = np.array(f["fluid/solution"])
print(f"{sys.argv[2]},{sys.argv[3]},{steps:.0f},{wall:.2f},{per_step:.2f},{nl:.0f},{lin:.0f},"
      f"{lin / nl if nl else float('nan'):.2f},{np.abs(u[:, :2]).max():.6e}")
PY
  done
done
mv "$csv.tmp" "$csv"
column -s, -t < "$csv"

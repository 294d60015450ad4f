#!/usr/bin/env bash
# The paper-scale immersed tanks (inputs/immersed/column_a*.yaml, graded: 0.032 m near the
# column, 0.1 m far from it): nodes, triangles, and what a KLU2 factorisation and solve of
# the Newton system costs on each, with fresh pivots every time (klu2_fresh:
# fluid/direct/refresh_every 1) and with the pivots kept (klu2: the default), from the
# fluid-only case of water at rest with a porosity field (inputs/fluid_rest.yaml) meshed as
# the tank, STEPS time steps (default 10) of one Newton iteration each (water at rest has
# nothing to converge), one rank, one thread. A direct solve costs the same
# whatever the flow, so this is the immersed step's cost per factorisation; a Krylov solve's
# iterations depend on the flow and are measured in the collapse itself (docs/coupling.md).
# CSV in perf/results/fluid_tanks.csv (or CSV=...); prints the table. ORDERINGS="amd colamd"
# also times KLU2's other fill-reducing ordering (fluid/direct/ordering; default amd only);
# the CSV has the matrix's and the factors' entries (the fill).
#   perf/fluid/run_tanks.sh [ASPECT RATIOS]   (default "0.125 0.25 0.5 1 2 4 8 16")
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
talus=${TALUS:-$root/build/talus}
ratios=${1:-"0.125 0.25 0.5 1 2 4 8 16"}
steps=${STEPS:-10}
out=${OUT:-$root/out/fluid_tanks}
csv=${CSV:-$root/perf/results/fluid_tanks.csv}
orderings=${ORDERINGS:-amd}
export OMP_PROC_BIND=false OMP_NUM_THREADS=1
mkdir -p "$out"
echo "aspect_ratio,solver,nodes,triangles,steps,newton_iterations,assembly_s,solve_s,solve_s_per_newton,solve_s_per_step,ordering,matrix_nonzeros,lu_nonzeros,status" > "$csv.tmp"
for a in $ratios; do
  deck=$root/inputs/immersed/column_a$a.yaml
  # The tank's mesh keys, read from the deck (flow style arrays on one line each).
  mesh=()
  for k in size h h_far fine_box grow_length; do
    v=$(sed -n "s/^ *$k: *\(.*\)$/\1/p" "$deck" | head -1 | tr -d ' ')
    mesh+=(--set "fluid/mesh/$k=$v")
  done
  for ordering in $orderings; do
  for solver in klu2_fresh klu2; do
    run=$out/a${a}_${solver}_$ordering
    refresh=50
    [ $solver = klu2_fresh ] && refresh=1
    "$talus" run "$root/inputs/fluid_rest.yaml" --out "$run" --quiet --kokkos-threads=1 "${mesh[@]}" \
      --set fluid/solver=klu2 --set fluid/direct/ordering=$ordering --set fluid/direct/refresh_every=$refresh --set fluid/dt=2e-4 --set fluid/end_time=$(awk "BEGIN{print $steps * 2e-4}") \
      --set fluid/nonlinear/max_iterations=1 --set fluid/output_every=0 > "$run.txt" 2>&1 || true
    /usr/bin/python3 - "$run/summary.json" "$a" "$solver" "$ordering" >> "$csv.tmp" <<'PY'
import json, sys
try:
    s = json.load(open(sys.argv[1]))
except Exception:
    s = {}
g = lambda k: s.get(k, float("nan"))
st = g("fluid.steps")
nl = g("fluid.nonlinear_iterations")
print(f"{sys.argv[2]},{sys.argv[3]},{g('fluid.nodes'):.0f},{g('fluid.triangles'):.0f},{st},{nl},"
      f"{g('fluid.assembly_seconds'):.3f},{g('fluid.solve_seconds'):.3f},"
      f"{g('fluid.solve_seconds') / nl if nl == nl and nl else float('nan'):.4f},"
      f"{g('fluid.solve_seconds') / st if st == st and st else float('nan'):.4f},{sys.argv[4]},"
      f"{g('fluid.klu_matrix_nonzeros'):.0f},{g('fluid.klu_lu_nonzeros'):.0f},{s.get('status', 'failed')}")
PY
  done
  done
done
mv "$csv.tmp" "$csv"
column -s, -t < "$csv"

#!/usr/bin/env bash
# The kinetic-energy floor of a tall frictionless deposit: a proxy of the paper-scale a = 2
# column's height (H0 = 0.565 m) at a 0.1 m width (about 3,600 grains), the deposit stage
# only (1.5 s), for each variant given, one thread each, run side by side. A variant is a
# comma-separated list of deck settings (default: "column/preparation_tol=1e-6
# column/preparation_tol=1e-7"). Prints each deposit's end line and its E_k, E_p and largest
# overlap series (every 0.06 s), read from the checkpoint the stop after the deposit writes.
#   perf/prep/run_floor.sh [VARIANT ...]
#   e.g. perf/prep/run_floor.sh column/preparation_damping=0 column/preparation_damping=20
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
talus=${TALUS:-$root/build/talus}
out=${OUT:-$root/out/prep_floor}
steps=${STEPS:-15001}
[ $# -gt 0 ] || set -- column/preparation_tol=1e-6 column/preparation_tol=1e-7
export OMP_PROC_BIND=false
mkdir -p "$out"
name() { echo "$1" | tr '/,=' '_+-'; }
for v in "$@"; do
  sets=()
  IFS=, read -ra kv <<< "$v"
  for s in "${kv[@]}"; do sets+=(--set "$s"); done
  "$talus" run "$root/inputs/dry/column_a2.yaml" --out "$out/$(name "$v")" \
    --set column/width=0.1 --set column/aspect_ratio=5.65 --set column/settle_max_time=1.5 \
    --set column/reuse_sample=false --set run/snapshot_every=0 "${sets[@]}" \
    --set run/max_steps=$steps --kokkos-threads=1 > "$out/$(name "$v").log" 2>&1 &
done
wait
for v in "$@"; do
  echo "== $v"
  grep "deposit ended" "$out/$(name "$v").log" || tail -2 "$out/$(name "$v").log"
  /usr/bin/python3 - "$out/$(name "$v")/checkpoint.h5" <<'PY'
import sys
import h5py
import numpy as np
f = h5py.File(sys.argv[1], "r")
cols = bytes(f["series_columns"][()]).decode().split(",")
s = np.array(f["series"])
ek = sum(s[:, cols.index(c)] for c in ("ekx", "eky", "ekr"))
t, ep, ov = s[:, cols.index("time")], s[:, cols.index("ep")], s[:, cols.index("overlap")]
it = s[:, cols.index("iterations")]
print("  t (s)  E_k (J/m)  E_p (J/m)  overlap (m)  iterations")
for i in range(0, len(t), 12):
    print(f"  {t[i]:.2f}  {ek[i]:.3e}  {ep[i]:.3f}  {ov[i]:.2e}  {it[i]:.0f}")
PY
done

#!/usr/bin/env bash
# The kinetic-energy floor of a tall frictionless deposit: a proxy of the paper-scale a = 2
# column's height (H0 = 0.565 m) at a 0.1 m width (about 3,600 grains), the deposit stage
# only (1.5 s), for each preparation tolerance given (default "1e-6 1e-7"), one thread each,
# run side by side. Prints each deposit's end line and its E_k and E_p series (every 0.06 s),
# read from the checkpoint the stop after the deposit writes.
#   perf/prep/run_floor.sh [TOLERANCES]
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
talus=${TALUS:-$root/build/talus}
out=${OUT:-$root/out/prep_floor}
tols=${1:-"1e-6 1e-7"}
export OMP_PROC_BIND=false
mkdir -p "$out"
for tol in $tols; do
  "$talus" run "$root/inputs/dry/column_a2.yaml" --out "$out/tol$tol" \
    --set column/width=0.1 --set column/aspect_ratio=5.65 --set column/settle_max_time=1.5 \
    --set column/reuse_sample=false --set column/preparation_tol=$tol --set run/snapshot_every=0 \
    --set run/max_steps=15001 --kokkos-threads=1 > "$out/tol$tol.log" 2>&1 &
done
wait
for tol in $tols; do
  grep "deposit ended" "$out/tol$tol.log"
  /usr/bin/python3 - "$out/tol$tol/checkpoint.h5" <<'PY'
import sys
import h5py
import numpy as np
f = h5py.File(sys.argv[1], "r")
cols = bytes(f["series_columns"][()]).decode().split(",")
s = np.array(f["series"])
ek = sum(s[:, cols.index(c)] for c in ("ekx", "eky", "ekr"))
t, ep = s[:, cols.index("time")], s[:, cols.index("ep")]
print("  t (s)  E_k (J/m)  E_p (J/m)")
for i in range(0, len(t), 12):
    print(f"  {t[i]:.2f}  {ek[i]:.3e}  {ep[i]:.2f}")
PY
done

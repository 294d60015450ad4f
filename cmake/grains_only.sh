#!/usr/bin/env bash
# The grains module on Kokkos alone (cmake/grains_only/, TALUS_KOKKOS_ONLY): builds it and
# bench_grains against the Kokkos of talus' OpenMP Trilinos, and against Debian's Serial
# Kokkos when trilinos-all-dev is installed (the Serial backend check installs it); checks
# that no header outside Kokkos, the C++ library, kernels/, src/grains/ and
# src/core/built.hpp is compiled in; and that every build ends the benchmark in the same
# state as talus' own bench_grains, and a collapse window (bench_window) too (the state
# hash, bit for bit). docs/build.md.
#   bash cmake/grains_only.sh [TALUS_BUILD]   # default ${TALUS_BUILD_DIR:-build}
set -euo pipefail
cd "$(dirname "$0")/.."
log() { echo "[grains-only] $*" >&2; }
die() { echo "[grains-only] ERROR: $*" >&2; exit 1; }
FULL=$(realpath -m "${1:-${TALUS_BUILD_DIR:-build}}")
[ -x "$FULL/perf/bench_grains" ] || die "no $FULL/perf/bench_grains (cmake/setup.sh build first)"
PREFIX=$(sed -n 's/^Trilinos_DIR:PATH=\(.*\)\/lib\/cmake\/Trilinos$/\1/p' "$FULL/CMakeCache.txt")
[ -d "$PREFIX/lib/cmake/Kokkos" ] || die "no Kokkos config under the Trilinos prefix '$PREFIX'"
export OMP_PROC_BIND=false OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
ARGS=(300 30 --kokkos-threads=1)
want=$("$FULL/perf/bench_grains" "${ARGS[@]}" | tail -1 | awk -F, '{print $NF}')
[ -n "$want" ] || die "talus' bench_grains printed no state hash"
log "talus' bench_grains ${ARGS[*]}: state $want"
# A window of a collapse (the tiny column 200 steps after its release), stepped 100 times.
WIN_DIR=build-grains-window
rm -rf "$WIN_DIR"
"$FULL/talus" run tests/decks_ok/tiny_column.yaml --out "$WIN_DIR" --quiet --kokkos-threads=1 \
  --set run/max_steps=3800 --set run/export_window_step=3740 >/dev/null 2>&1 || true
[ -f "$WIN_DIR/window.txt" ] || die "talus wrote no window (run/export_window_step) in $WIN_DIR"
WARGS=("$WIN_DIR/window.txt" 100 --kokkos-threads=1)
want_w=$("$FULL/perf/bench_window" "${WARGS[@]}" | tail -1 | awk -F, '{print $NF}')
[ -n "$want_w" ] || die "talus' bench_window printed no state hash"
log "talus' bench_window on the tiny column's collapse, 100 steps: state $want_w"

check() {  # NAME KOKKOS_DIR
  local name=$1 kdir=$2 dir=build-grains-$1
  log "$name: configuring against $kdir"
  cmake -S cmake/grains_only -B "$dir" -DKokkos_DIR="$kdir" > "$dir.configure.log" 2>&1 \
    || { cat "$dir.configure.log" >&2; die "$name: configure failed"; }
  make -C "$dir" -j"${TALUS_JOBS:-$(nproc)}" > "$dir.build.log" 2>&1 \
    || { tail -40 "$dir.build.log" >&2; die "$name: build failed"; }
  # Every header a grains source compiles, from the compiler's own dependency files.
  local deps bad
  deps=$(find "$dir" -name '*.d' -path '*talus_grains*')
  [ -n "$deps" ] || die "$name: no dependency files to read in $dir/CMakeFiles"
  bad=$(cat $deps | /usr/bin/python3 -c '
import re, sys
root, kinc = sys.argv[1], sys.argv[2]
ok_src = re.compile(re.escape(root) + r"/(kernels/(grains|common)/[^/]+|kernels/types\.hpp|src/grains/[^/]+|src/core/built\.hpp)$")
kokkos = re.compile(r"^((impl|traits|OpenMP|Serial|Threads|Cuda|HIP|fwd|decl|setup|View|std_algorithms)/)?(Kokkos|KokkosCore|KokkosExp)[A-Za-z0-9_]*\.h(pp)?$")
not_kokkos = re.compile(r"Kokkos(Kernels|Sparse|Blas|Batched|Graph|ODE)")
heads = sorted({t for t in sys.stdin.read().replace("\\", " ").split() if re.search(r"\.h(pp)?$", t)})
for h in heads:
    for inc in (kinc + "/", "/usr/include/trilinos/"):
        if h.startswith(inc):
            rel = h[len(inc):]
            good = kokkos.match(rel) and not not_kokkos.search(rel)
            break
    else:
        good = (ok_src.match(h) or h.startswith("/usr/lib/gcc/")
                or (h.startswith("/usr/include/") and not re.search(r"mpi|hdf5|H5|gmsh|Teuchos|Tpetra|nlohmann", h)))
    if not good:
        print(h)
' "$PWD" "$(dirname "$(dirname "$(dirname "$kdir")")")/include")
  [ -z "$bad" ] || die "$name: the grains module compiles headers outside Kokkos and its own folders:"$'\n'"$bad"
  local got
  got=$("$dir/bench_grains" "${ARGS[@]}" | tail -1 | awk -F, '{print $NF}')
  [ "$got" = "$want" ] || die "$name: bench_grains ended in state $got, talus' build in $want"
  got=$("$dir/bench_window" "${WARGS[@]}" | tail -1 | awk -F, '{print $NF}')
  [ "$got" = "$want_w" ] || die "$name: bench_window ended in state $got, talus' build in $want_w"
  log "$name: built on Kokkos alone, headers clean, bench_grains and bench_window in the same states"
}
check openmp "$PREFIX/lib/cmake/Kokkos"
if [ -f /usr/lib/x86_64-linux-gnu/cmake/Kokkos/KokkosConfig.cmake ]; then
  check serial /usr/lib/x86_64-linux-gnu/cmake/Kokkos
else
  log "Debian's Serial Kokkos not installed (trilinos-all-dev): that build skipped"
fi

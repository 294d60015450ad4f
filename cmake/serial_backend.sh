#!/usr/bin/env bash
# A second backend: builds talus against Debian's own Trilinos 13.2 packages (Kokkos Serial
# only; trilinos-all-dev), runs the unit and physics tests there, and checks that the
# Serial and OpenMP builds end the same decks in the same state (bit for bit; with Belos to
# round-off) (tests/backend/, label backend). docs/build.md, "Serial backend".
#   bash cmake/serial_backend.sh [OPENMP_TALUS]   # default: ${TALUS_BUILD_DIR:-build}/talus,
#                                                 # built first (cmake/setup.sh build) if missing
# Build folder: ${TALUS_SERIAL_BUILD:-build-serial} (git-ignored); exits non-zero on any failure.
set -euo pipefail
cd "$(dirname "$0")/.."
log() { echo "[serial] $*" >&2; }
die() { echo "[serial] ERROR: $*" >&2; exit 1; }
OMP_TALUS=$(realpath -m "${1:-${TALUS_BUILD_DIR:-build}/talus}")
BUILD="${TALUS_SERIAL_BUILD:-build-serial}"
JOBS="${TALUS_JOBS:-$(nproc)}"
CFG=/usr/lib/x86_64-linux-gnu/cmake
if [ ! -x "$OMP_TALUS" ]; then
  [ $# -eq 0 ] || die "no talus at $OMP_TALUS"
  # A fresh clone: the OpenMP build (and with it the Debian packages both builds need).
  log "no OpenMP talus at $OMP_TALUS: building it (bash cmake/setup.sh build)"
  bash cmake/setup.sh build
fi
"$OMP_TALUS" --version 2>/dev/null | grep -q "execution space: OpenMP" \
  || die "$OMP_TALUS does not run on OpenMP ($("$OMP_TALUS" --version 2>&1 | grep 'execution space' || true))"

# ---- 1. Debian's Trilinos ------------------------------------------------------
# Debian's Amesos2 and Ifpack2 configs link libptscotch.so, libscotch.so (and the err
# libraries), which only the -dev packages provide and trilinos-all-dev does not depend on:
# without them the link fails with "No rule to make target .../libptscotch.so".
PKGS=(trilinos-all-dev libptscotch-dev libscotch-dev)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  log "installing Debian packages: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq >&2 || die "apt-get update failed"
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2 \
    || die "apt-get install failed for: ${missing[*]}"
fi
# Every library the configs of the packages talus uses name must exist (the next Debian
# revision may name another one no dependency brings).
libs=$(sed -n 's/^set([A-Za-z0-9]*_TPL_LIBRARIES "\(.*\)")$/\1/p' \
         "$CFG"/{Teuchos,Kokkos,KokkosKernels,Tpetra,Belos,Ifpack2,Amesos2}/*Config.cmake | tr ';' '\n' | sort -u)
for f in $libs; do
  [ -e "$f" ] || die "Debian's Trilinos configs name $f, which is not installed (apt-file search $(basename "$f"))"
done
grep -q "^#define KOKKOS_ENABLE_SERIAL" /usr/include/trilinos/KokkosCore_config.h \
  || die "/usr/include/trilinos/KokkosCore_config.h has no Serial backend"

# ---- 2. configure and build -------------------------------------------------------
# Trilinos_DIR pins Debian's config, whatever CMAKE_PREFIX_PATH the environment holds (the
# OpenMP prefix must not be found first).
t0=$(date +%s)
log "configuring talus against Debian's Trilinos in $BUILD"
cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=Release -DCMAKE_C_COMPILER=mpicc -DCMAKE_CXX_COMPILER=mpicxx \
  -DTrilinos_DIR="$CFG/Trilinos" -DKokkos_DIR="$CFG/Kokkos" -DTALUS_OTHER_BACKEND="$OMP_TALUS" \
  > "$BUILD.configure.log" 2>&1 || { cat "$BUILD.configure.log" >&2; die "configure failed"; }
t1=$(date +%s)
log "building talus (Serial) with $JOBS jobs; log: $BUILD.build.log"
if ! cmake --build "$BUILD" -j"$JOBS" > "$BUILD.build.log" 2>&1; then
  grep -E "error|Error" "$BUILD.build.log" | head -40 >&2; die "build failed; full log in $BUILD.build.log"
fi
t2=$(date +%s)
"$BUILD/talus" --version | grep -q "execution space: Serial" \
  || die "$BUILD/talus does not run on Serial: $("$BUILD/talus" --version | grep 'execution space')"

# ---- 3. tests ---------------------------------------------------------------------
# Left out: the tests that compare 1 and 2 threads or run again with 2 threads: Serial
# ignores --kokkos-threads, so they would repeat the 1-thread run (or, deck_version_threads,
# fail by design: it asserts a concurrency of 2).
export OMP_PROC_BIND="${OMP_PROC_BIND:-false}"
if [ "$(id -u)" -eq 0 ]; then export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1; fi
THREADED='_t2$|^determinism_threads|^coupling_threads$|^deck_version_threads$'
rc=0
log "unit and physics tests (ctest -L 'unit|physics' -LE slow -E '$THREADED')"
(cd "$BUILD" && ctest --output-on-failure -j"$JOBS" -L 'unit|physics' -LE slow -E "$THREADED") \
  > "$BUILD.test.log" 2>&1 || rc=1
t3=$(date +%s)
log "cross-backend state hashes (ctest -L backend)"
(cd "$BUILD" && ctest --output-on-failure -V -j"$JOBS" -L backend) > "$BUILD.backend.log" 2>&1 || rc=1
t4=$(date +%s)

# ---- 4. summary -------------------------------------------------------------------
echo "== Serial backend (Debian trilinos-all-dev $(dpkg-query -W -f='${Version}' trilinos-all-dev)) against $OMP_TALUS"
echo "configure $((t1-t0)) s, build $((t2-t1)) s, unit|physics tests $((t3-t2)) s, backend tests $((t4-t3)) s ($JOBS jobs)"
echo "unit|physics: $(grep -E 'tests passed' "$BUILD.test.log" || echo 'no result')"
grep -E "^\s+[0-9]+ - " "$BUILD.test.log" || true
echo "backend:      $(grep -E 'tests passed' "$BUILD.backend.log" || echo 'no result')"
grep -E ": -- backend_.*: all [0-9]+ runs|end in different states|differs between|steps, |Failed" \
  "$BUILD.backend.log" | sed -E 's/^[0-9]+: (-- )?/  /' || true
[ $rc -eq 0 ] || die "failures above; logs: $BUILD.test.log, $BUILD.backend.log"
echo "== Serial backend: all passed"

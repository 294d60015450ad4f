#!/usr/bin/env bash
# talus: set up everything and build, then either run the default deck or the tests.
#   bash cmake/setup.sh run    # dependencies, build, talus run inputs/default.yaml
#   bash cmake/setup.sh test   # dependencies, build, the test suite (ctest)
set -euo pipefail
cd "$(dirname "$0")/.."
what="${1:-run}"
PREFIX=$(bash cmake/bootstrap.sh | tail -1)
BUILD="${TALUS_BUILD_DIR:-build}"
echo "[setup] configuring talus against $PREFIX" >&2
cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$PREFIX" \
  -DCMAKE_C_COMPILER=mpicc -DCMAKE_CXX_COMPILER=mpicxx > "$BUILD.configure.log" 2>&1 \
  || { cat "$BUILD.configure.log" >&2; echo "[setup] ERROR: configure failed" >&2; exit 1; }
echo "[setup] building talus" >&2
if ! cmake --build "$BUILD" -j"$(nproc)" > "$BUILD.build.log" 2>&1; then
  grep -E "error|Error" "$BUILD.build.log" | head -40 >&2
  echo "[setup] ERROR: build failed; full log in $BUILD.build.log" >&2; exit 1
fi
grep -E "warning:" "$BUILD.build.log" | head -20 >&2 || true
export OMP_PROC_BIND="${OMP_PROC_BIND:-false}"
if [ "$(id -u)" -eq 0 ]; then export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1; fi
case "$what" in
  run)  exec "$BUILD/talus" run inputs/default.yaml "${@:2}" ;;
  test) cd "$BUILD" && exec ctest --output-on-failure -j"$(nproc)" -LE slow "${@:2}" ;;
  build) ;;
  *) echo "usage: bash cmake/setup.sh run|test|build" >&2; exit 2 ;;
esac

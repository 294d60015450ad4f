#!/usr/bin/env bash
# The sanitized build: talus with TALUS_SANITIZE=ON (AddressSanitizer and UBSan in every talus
# object; Trilinos, MPI and HDF5 as installed) and the tests that feed it untrusted or
# extreme input: the deck fuzzer (decks loaded, and a sample of the accepted ones run), the
# bad and raw decks, the validation decks and the extremes. A memory error or undefined
# behaviour anywhere in those runs aborts the run and fails its test. docs/reliability.md,
# "Sanitized build".
#   bash cmake/sanitize.sh    # build folder ${TALUS_SANITIZE_BUILD:-build-sanitize} (git-ignored)
set -euo pipefail
cd "$(dirname "$0")/.."
log() { echo "[sanitize] $*" >&2; }
die() { echo "[sanitize] ERROR: $*" >&2; exit 1; }
PREFIX=$(bash cmake/bootstrap.sh | tail -1)
BUILD="${TALUS_SANITIZE_BUILD:-build-sanitize}"
JOBS="${TALUS_JOBS:-$(nproc)}"
t0=$(date +%s)
log "configuring talus with TALUS_SANITIZE=ON in $BUILD"
cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=Release -DTALUS_SANITIZE=ON -DCMAKE_PREFIX_PATH="$PREFIX" \
  -DCMAKE_C_COMPILER=mpicc -DCMAKE_CXX_COMPILER=mpicxx > "$BUILD.configure.log" 2>&1 \
  || { cat "$BUILD.configure.log" >&2; die "configure failed"; }
log "building talus and deck_fuzz with $JOBS jobs; log: $BUILD.build.log"
if ! cmake --build "$BUILD" -j"$JOBS" --target talus deck_fuzz > "$BUILD.build.log" 2>&1; then
  grep -E "error|Error" "$BUILD.build.log" | head -40 >&2; die "build failed; full log in $BUILD.build.log"
fi
t1=$(date +%s)
export OMP_PROC_BIND="${OMP_PROC_BIND:-false}"
if [ "$(id -u)" -eq 0 ]; then export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1; fi
# Leaks of the libraries' one-time allocations (MPI, Teuchos) are not talus' to fix; every
# other report aborts (UBSan is built with -fno-sanitize-recover).
export ASAN_OPTIONS="detect_leaks=0:abort_on_error=1" UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
TESTS='^(deck_fuzz_short|deck_fuzz_corpus|deck_fuzz_run_accepted|deck_bad_.*|deck_raw_.*|validation_.*|extremes_.*)$'
log "tests: ctest -R '$TESTS'"
rc=0
(cd "$BUILD" && ctest --output-on-failure -j"$JOBS" -R "$TESTS") > "$BUILD.test.log" 2>&1 || rc=1
t2=$(date +%s)
grep -E "tests passed|tests failed|\*\*\*Failed|Timeout" "$BUILD.test.log" >&2 || true
log "build $((t1 - t0)) s, tests $((t2 - t1)) s; log: $BUILD.test.log"
[ "$rc" -eq 0 ] || die "sanitized tests failed (see $BUILD.test.log)"
log "ok"

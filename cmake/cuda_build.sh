#!/usr/bin/env bash
# The grains module compiled for CUDA (docs/build.md, "CUDA"): Debian bookworm's CUDA 11.8
# toolkit (components contrib and non-free) with g++-11 as nvcc's host compiler, Kokkos 3.4.01
# from Trilinos' own source built alone with CUDA (AMPERE80, whose PTX an H100 runs through
# JIT) and cached outside the clone, then cmake/grains_only/ through Kokkos' nvcc_wrapper:
# the module and bench_grains. Nothing runs here (no GPU): the binary is for the GPU machine.
#   bash cmake/cuda_build.sh            # build folder build-grains-cuda
set -euo pipefail
cd "$(dirname "$0")/.."
log() { echo "[cuda] $*" >&2; }
die() { echo "[cuda] ERROR: $*" >&2; exit 1; }
# The toolkit not to be had (no mirror with non-free, no disk): the stage is skipped, said
# loudly, unless TALUS_CUDA_REQUIRE=1; a compile that fails always fails.
unavailable() {
  [ "${TALUS_CUDA_REQUIRE:-0}" = 1 ] && die "$*"
  echo "[cuda] SKIPPED: $* (TALUS_CUDA_REQUIRE=1 makes this an error)" >&2; exit 0
}
SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
JOBS="${TALUS_JOBS:-$(nproc)}"
CACHE_ROOT="${TALUS_DEPS_DIR:-${XDG_CACHE_HOME:-$HOME/.cache}/talus}"
KOKKOS_VERSION=3.4.01
ARCH="${TALUS_CUDA_ARCH:-AMPERE80}"

# ---- 1. the toolkit -------------------------------------------------------------
# Debian's nvcc, not another one on PATH (this machine kind also has a CUDA 13 in
# /usr/local/cuda, which Kokkos 3.4 predates).
CUDA_BIN=/usr/lib/nvidia-cuda-toolkit/bin  # Debian's headers and libraries are in /usr
unset CUDA_ROOT  # nvcc_wrapper and CMake then take the nvcc first on PATH
# nvcc finds ptxas and the rest on PATH (/usr/bin for Debian's), and the other toolkit
# also puts its own in /usr/local/bin: /usr/bin first.
export PATH="$CUDA_BIN:/usr/bin:$PATH"
if [ ! -x "$CUDA_BIN/nvcc" ] || ! command -v g++-11 >/dev/null; then
  if ! apt-cache policy nvidia-cuda-toolkit 2>/dev/null | grep -q "Candidate: [0-9]"; then
    log "enabling Debian's contrib and non-free components (nvidia-cuda-toolkit)"
    URI=$(awk '/^URIs:/{print $2; exit}' /etc/apt/sources.list.d/debian.sources 2>/dev/null || true)
    [ -n "$URI" ] || URI="http://deb.debian.org/debian"
    printf 'Types: deb\nURIs: %s\nSuites: bookworm\nComponents: contrib non-free\nSigned-By: /usr/share/keyrings/debian-archive-keyring.gpg\n' "$URI" \
      | $SUDO tee /etc/apt/sources.list.d/talus-cuda.sources >/dev/null
    $SUDO apt-get update -qq >&2 || unavailable "apt-get update failed"
  fi
  log "installing nvidia-cuda-toolkit and g++-11 (about 1.6 GB)"
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends nvidia-cuda-toolkit g++-11 >&2 \
    || unavailable "apt-get install nvidia-cuda-toolkit g++-11 failed"
fi
NVCC_VERSION=$("$CUDA_BIN/nvcc" --version | sed -n 's/.*release \([0-9.]*\).*/\1/p')
log "nvcc $NVCC_VERSION ($CUDA_BIN/nvcc), host compiler $(g++-11 -dumpversion)"
export NVCC_WRAPPER_DEFAULT_COMPILER=g++-11

# ---- 2. Kokkos with CUDA, from Trilinos' source (cmake/bootstrap.sh fetched it) ----
SRC="$CACHE_ROOT/src/trilinos-13.2.0/packages/kokkos"
if [ ! -f "$SRC/CMakeLists.txt" ]; then
  TARBALL=$(ls "$CACHE_ROOT"/src/trilinos_13.2.0*.orig.tar.* 2>/dev/null | head -1 || true)
  [ -n "$TARBALL" ] || unavailable "no Trilinos source under $CACHE_ROOT/src (bash cmake/bootstrap.sh fetches it)"
  log "unpacking Kokkos from $(basename "$TARBALL")"
  mkdir -p "$CACHE_ROOT/src/trilinos-13.2.0"
  tar -xf "$TARBALL" -C "$CACHE_ROOT/src/trilinos-13.2.0" --strip-components=1 --wildcards '*/packages/kokkos/*'
fi
KOPTS=(-DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_STANDARD=17 -DBUILD_SHARED_LIBS=OFF
       -DKokkos_ENABLE_CUDA=ON -DKokkos_ENABLE_CUDA_LAMBDA=ON -DKokkos_ENABLE_SERIAL=ON
       -DKokkos_ARCH_"$ARCH"=ON -DKokkos_ENABLE_TESTS=OFF -DKokkos_ENABLE_EXAMPLES=OFF)
KEY=$(printf '%s\n' "$KOKKOS_VERSION" "$NVCC_VERSION" "${KOPTS[@]}" | sha1sum | cut -c1-10)
KPREFIX="$CACHE_ROOT/kokkos-$KOKKOS_VERSION-cuda-$KEY"
if [ ! -f "$KPREFIX/.talus-complete" ]; then
  KBUILD="$CACHE_ROOT/build-kokkos-cuda-$KEY"
  rm -rf "$KBUILD"
  t0=$(date +%s)
  log "building Kokkos $KOKKOS_VERSION with CUDA ($ARCH) -> $KPREFIX"
  cmake -S "$SRC" -B "$KBUILD" -DCMAKE_INSTALL_PREFIX="$KPREFIX" -DCMAKE_CXX_COMPILER="$SRC/bin/nvcc_wrapper" \
    -DCUDAToolkit_INCLUDE_DIR=/usr/include "${KOPTS[@]}" > "$KBUILD.configure.log" 2>&1 || { tail -30 "$KBUILD.configure.log" >&2; die "Kokkos configure failed"; }
  make -C "$KBUILD" -j"$JOBS" install > "$KBUILD.build.log" 2>&1 \
    || { tail -30 "$KBUILD.build.log" >&2; die "Kokkos build failed; see $KBUILD.build.log"; }
  echo "kokkos $KOKKOS_VERSION cuda $NVCC_VERSION $ARCH built in $(( $(date +%s) - t0 )) s, $(date -u +%F)" \
    > "$KPREFIX/.talus-complete"
  rm -rf "$KBUILD"
fi
log "Kokkos: $(cat "$KPREFIX/.talus-complete")"

# ---- 3. the grains module and its benchmark -------------------------------------
BUILD="${TALUS_CUDA_BUILD:-build-grains-cuda}"
t0=$(date +%s)
cmake -S cmake/grains_only -B "$BUILD" -DKokkos_DIR="$KPREFIX/lib/cmake/Kokkos" \
  -DCMAKE_CXX_COMPILER="$KPREFIX/bin/nvcc_wrapper" > "$BUILD.configure.log" 2>&1 \
  || { tail -30 "$BUILD.configure.log" >&2; die "configure of the grains module failed"; }
make -C "$BUILD" -j"$JOBS" > "$BUILD.build.log" 2>&1 \
  || { grep -E "error" "$BUILD.build.log" | head -40 >&2; die "the grains module does not compile for CUDA; see $BUILD.build.log"; }
grep -q "KOKKOS_ENABLE_CUDA" "$KPREFIX/include/KokkosCore_config.h" || die "the Kokkos at $KPREFIX has no CUDA"
log "grains module and bench_grains compiled for CUDA in $(( $(date +%s) - t0 )) s: $BUILD/bench_grains"

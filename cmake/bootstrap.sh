#!/usr/bin/env bash
# talus dependency bootstrap: Debian packages + an OpenMP Trilinos 13.2 built from
# Debian's own source package into a prefix outside the clone, keyed by version
# and options. A second run finds the prefix and returns in seconds.
# Prints the prefix on the last line of stdout (used by the README commands).
set -euo pipefail

TRILINOS_VERSION=13.2.0
CACHE_ROOT="${TALUS_DEPS_DIR:-${XDG_CACHE_HOME:-$HOME/.cache}/talus}"
JOBS="${TALUS_JOBS:-$(nproc)}"
log() { echo "[bootstrap] $*" >&2; }
die() { echo "[bootstrap] ERROR: $*" >&2; exit 1; }

# ---- 1. Debian packages ------------------------------------------------------
PKGS=(build-essential cmake git pkg-config dpkg-dev ca-certificates xz-utils
      openmpi-bin libopenmpi-dev libhdf5-openmpi-dev libgmsh-dev
      libblas-dev liblapack-dev libgtest-dev libgmock-dev
      python3 python3-numpy python3-matplotlib python3-h5py python3-yaml
      nlohmann-json3-dev locales)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
if [ ${#missing[@]} -gt 0 ]; then
  log "installing Debian packages: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq >&2 || die "apt-get update failed"
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2 \
    || die "apt-get install failed for: ${missing[*]}"
else
  log "Debian packages present"
fi

# ---- 2. Trilinos prefix, keyed by version and configure options ---------------
CONF_OPTS=(
 -DCMAKE_BUILD_TYPE=Release -DBUILD_SHARED_LIBS=ON
 -DCMAKE_C_COMPILER=mpicc -DCMAKE_CXX_COMPILER=mpicxx -DTPL_ENABLE_MPI=ON -DTrilinos_ENABLE_Fortran=OFF
 -DTrilinos_ENABLE_ALL_OPTIONAL_PACKAGES=OFF -DTrilinos_ENABLE_TESTS=OFF -DTrilinos_ENABLE_EXAMPLES=OFF
 -DTrilinos_ENABLE_OpenMP=ON -DKokkos_ENABLE_OPENMP=ON -DKokkos_ENABLE_SERIAL=ON
 -DTrilinos_ENABLE_Kokkos=ON -DTrilinos_ENABLE_KokkosKernels=ON -DTrilinos_ENABLE_Teuchos=ON
 -DTrilinos_ENABLE_Tpetra=ON -DTrilinos_ENABLE_Belos=ON -DTrilinos_ENABLE_Ifpack2=ON -DTrilinos_ENABLE_Amesos2=ON
 -DTpetra_INST_SERIAL=OFF -DTpetra_INST_OPENMP=ON -DTpetra_INST_DOUBLE=ON -DTpetra_INST_COMPLEX_DOUBLE=OFF
 -DTpetra_INST_FLOAT=OFF -DTpetra_INST_INT_INT=OFF -DTpetra_INST_INT_LONG_LONG=ON -DTpetra_INST_INT_LONG=OFF
 -DTrilinos_ENABLE_Epetra=OFF -DTrilinos_ENABLE_EpetraExt=OFF -DTrilinos_ENABLE_Xpetra=OFF
 -DTrilinos_ENABLE_Zoltan2=OFF -DTrilinos_ENABLE_Zoltan=OFF
 -DTPL_ENABLE_BLAS=ON -DTPL_ENABLE_LAPACK=ON -DTPL_ENABLE_HDF5=OFF -DTPL_ENABLE_Boost=OFF
 -DTPL_ENABLE_MUMPS=OFF -DTPL_ENABLE_Scotch=OFF -DTPL_ENABLE_DLlib=OFF -DTPL_ENABLE_Netcdf=OFF
 -DTPL_ENABLE_Matio=OFF -DTPL_ENABLE_X11=OFF -DTPL_ENABLE_Pthread=OFF
)
KEY=$(printf '%s\n' "$TRILINOS_VERSION" "${CONF_OPTS[@]}" | sha1sum | cut -c1-10)
PREFIX="$CACHE_ROOT/trilinos-$TRILINOS_VERSION-openmp-$KEY"
if [ -f "$PREFIX/.talus-complete" ]; then
  log "reusing Trilinos $TRILINOS_VERSION (OpenMP) at $PREFIX"
  echo "$PREFIX"; exit 0
fi

# ---- 3. Debian source package -------------------------------------------------
SRC_ROOT="$CACHE_ROOT/src"
mkdir -p "$SRC_ROOT"
if ! ls "$SRC_ROOT"/trilinos_"$TRILINOS_VERSION"*.orig.tar.* >/dev/null 2>&1; then
  if ! grep -rqs "deb-src" /etc/apt/sources.list /etc/apt/sources.list.d/ 2>/dev/null \
     && ! grep -rqs "^Types:.*deb-src" /etc/apt/sources.list.d/ 2>/dev/null; then
    URI=$(awk '/^URIs:/{print $2; exit}' /etc/apt/sources.list.d/debian.sources 2>/dev/null || true)
    [ -n "$URI" ] || URI="http://deb.debian.org/debian"
    log "enabling deb-src ($URI bookworm main)"
    printf 'Types: deb-src\nURIs: %s\nSuites: bookworm\nComponents: main\nSigned-By: /usr/share/keyrings/debian-archive-keyring.gpg\n' "$URI" \
      | $SUDO tee /etc/apt/sources.list.d/talus-debian-src.sources >/dev/null
  fi
  $SUDO apt-get update -qq >&2 || die "apt-get update (deb-src) failed"
  log "fetching Debian source package trilinos (about 166 MB)"
  (cd "$SRC_ROOT" && apt-get source --download-only trilinos >&2) \
    || die "apt-get source trilinos failed (is a deb-src entry reachable?)"
fi
TARBALL=$(ls "$SRC_ROOT"/trilinos_"$TRILINOS_VERSION"*.orig.tar.* | head -1)
SRC="$SRC_ROOT/trilinos-$TRILINOS_VERSION"
if [ ! -f "$SRC/CMakeLists.txt" ]; then
  log "unpacking $(basename "$TARBALL")"
  rm -rf "$SRC.tmp"; mkdir -p "$SRC.tmp"
  tar -xf "$TARBALL" -C "$SRC.tmp" --strip-components=1
  mv "$SRC.tmp" "$SRC"
fi

# ---- 4. configure, build, install ---------------------------------------------
BUILD="$CACHE_ROOT/build-trilinos-$KEY"
mkdir -p "$BUILD"
t0=$(date +%s)
log "configuring Trilinos $TRILINOS_VERSION (OpenMP + Serial Kokkos) -> $PREFIX"
(cd "$BUILD" && cmake "$SRC" -DCMAKE_INSTALL_PREFIX="$PREFIX" "${CONF_OPTS[@]}" > configure.log 2>&1) \
  || die "Trilinos configure failed; see $BUILD/configure.log"
log "building Trilinos with $JOBS jobs (about 26 min on 2 cores); log: $BUILD/build.log"
(cd "$BUILD" && make -j"$JOBS" install > build.log 2>&1) \
  || { tail -30 "$BUILD/build.log" >&2; die "Trilinos build failed; see $BUILD/build.log"; }
t1=$(date +%s)
echo "trilinos $TRILINOS_VERSION key $KEY built in $((t1-t0)) s with $JOBS jobs on $(nproc) cores, $(date -u +%F)" \
  > "$PREFIX/.talus-complete"
log "Trilinos installed in $((t1-t0)) s"
rm -rf "$BUILD"
echo "$PREFIX"

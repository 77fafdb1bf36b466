#!/usr/bin/env bash
# Builds the parts of SUNDIALS dustflow uses (CVODE, ARKODE, serial N_Vector, dense and sparse matrices,
# dense and KLU linear solvers; KLU from the system SuiteSparse) with Release flags into
# .deps/sundials/ (docs/performance.md: Debian's SUNDIALS libraries are compiled without
# optimisation, because its build passes CMAKE_C_FLAGS=-fcommon, which replaces the usual flags).
#
# The source is Debian's own source package of the installed libsundials-dev version, fetched
# through a private apt configuration under .deps/apt/ (a deb-src entry derived at run time from
# the machine's apt sources; the system's sources and package lists are not changed).
# Idempotent: .deps/sundials/dustflow-build.stamp records the version and flags; a second run
# with the same ones does nothing. If the source cannot be had, it warns and exits 0: CMake then
# uses the system libraries (dustflow --version says which).
#   scripts/build_sundials.sh            build if needed
#   DUSTFLOW_SUNDIALS_FORCE=1 ...        rebuild
#   DUSTFLOW_SKIP_SUNDIALS_BUILD=1 ...   do nothing (use the system libraries)
set -uo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
DEPS="$ROOT/.deps"
PREFIX="$DEPS/sundials"
STAMP="$PREFIX/dustflow-build.stamp"
OPT_FLAGS="-O2 -DNDEBUG"
EXTRA_FLAGS="-fcommon"
JOBS="${JOBS:-$(nproc)}"

UNAVAILABLE="$DEPS/sundials-unavailable"
warn() {
  echo "build_sundials: WARNING: $*; using the system SUNDIALS libraries (unoptimised)" >&2
  mkdir -p "$DEPS" && echo "${want:-}" > "$UNAVAILABLE"  # not retried until forced
}

[ "${DUSTFLOW_SKIP_SUNDIALS_BUILD:-0}" = 1 ] && { echo "build_sundials: skipped (DUSTFLOW_SKIP_SUNDIALS_BUILD=1)"; exit 0; }

version="$(dpkg-query -W -f='${Version}' libsundials-dev 2>/dev/null)"
if [ -z "$version" ]; then
  warn "libsundials-dev is not installed"
  exit 0
fi
want="version=$version flags=$OPT_FLAGS $EXTRA_FLAGS components=cvode,arkode,nvecserial,dense,sparse,klu static"
if [ "${DUSTFLOW_SUNDIALS_FORCE:-0}" != 1 ] && [ -f "$STAMP" ] && [ "$(cat "$STAMP")" = "$want" ]; then
  echo "build_sundials: $PREFIX is up to date (SUNDIALS $version)"
  exit 0
fi
if [ "${DUSTFLOW_SUNDIALS_FORCE:-0}" != 1 ] && [ -f "$UNAVAILABLE" ] && [ "$(cat "$UNAVAILABLE")" = "$want" ]; then
  echo "build_sundials: WARNING: an earlier attempt failed ($UNAVAILABLE); using the system SUNDIALS libraries (unoptimised); DUSTFLOW_SUNDIALS_FORCE=1 retries" >&2
  exit 0
fi
rm -f "$UNAVAILABLE"
start=$(date +%s)
echo "build_sundials: building SUNDIALS $version (Debian source) into $PREFIX"

# --- a private apt configuration with deb-src entries made from the machine's own sources ---
APT="$DEPS/apt"
rm -rf "$APT"
mkdir -p "$APT/sources.list.d" "$APT/lists/partial" "$APT/cache/archives/partial" "$APT/src"
found=0
for f in /etc/apt/sources.list.d/*.sources; do
  [ -f "$f" ] || continue
  sed -E 's/^Types:.*$/Types: deb-src/' "$f" > "$APT/sources.list.d/$(basename "$f")"
  found=1
done
for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list; do
  [ -f "$f" ] || continue
  grep -E '^[[:space:]]*deb[[:space:]]' "$f" | sed -E 's/^[[:space:]]*deb[[:space:]]/deb-src /' \
    > "$APT/sources.list.d/$(basename "$f" .list).list"
  [ -s "$APT/sources.list.d/$(basename "$f" .list).list" ] && found=1
done
if [ $found = 0 ]; then
  warn "no apt sources found in /etc/apt to derive a deb-src entry from"
  exit 0
fi
APT_OPTS=(-o "Dir::Etc::SourceList=/dev/null" -o "Dir::Etc::SourceParts=$APT/sources.list.d"
          -o "Dir::State::Lists=$APT/lists" -o "Dir::Cache=$APT/cache"
          -o "Dir::Cache::pkgcache=" -o "Dir::Cache::srcpkgcache=" -o "APT::Sandbox::User=root"
          -o "Debug::NoLocking=1" -qq)
if ! apt-get "${APT_OPTS[@]}" update >"$APT/update.log" 2>&1; then
  warn "apt-get update of the private deb-src lists failed (see $APT/update.log)"
  exit 0
fi
if ! (cd "$APT/src" && apt-get "${APT_OPTS[@]}" source "sundials=$version" >"$APT/source.log" 2>&1); then
  warn "apt-get source sundials=$version failed (see $APT/source.log)"
  exit 0
fi
srcdir="$(find "$APT/src" -maxdepth 1 -mindepth 1 -type d -name 'sundials-*' | head -1)"
if [ -z "$srcdir" ] || [ ! -f "$srcdir/CMakeLists.txt" ]; then
  warn "the unpacked source tree was not found under $APT/src"
  exit 0
fi
fetched=$(date +%s)

# --- configure, build and install only the parts dustflow uses ---
BUILD="$DEPS/sundials-build"
rm -rf "$BUILD" "$PREFIX"
if ! cmake -S "$srcdir" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_C_FLAGS="$EXTRA_FLAGS" -DCMAKE_C_FLAGS_RELEASE="$OPT_FLAGS" \
      -DCMAKE_INSTALL_PREFIX="$PREFIX" -DCMAKE_INSTALL_LIBDIR=lib \
      -DCMAKE_POSITION_INDEPENDENT_CODE=ON -DBUILD_SHARED_LIBS=OFF -DBUILD_STATIC_LIBS=ON \
      -DBUILD_CVODE=ON -DBUILD_ARKODE=ON -DBUILD_CVODES=OFF -DBUILD_IDA=OFF -DBUILD_IDAS=OFF \
      -DBUILD_KINSOL=OFF -DBUILD_FORTRAN_MODULE_INTERFACE=OFF -DEXAMPLES_ENABLE_C=OFF \
      -DEXAMPLES_ENABLE_CXX=OFF -DEXAMPLES_INSTALL=OFF -DSUNDIALS_INDEX_SIZE=64 \
      -DENABLE_KLU=ON -DKLU_INCLUDE_DIR=/usr/include/suitesparse \
      -DKLU_LIBRARY_DIR="$(dirname "$(find /usr/lib -name 'libklu.so' -print -quit 2>/dev/null)")" \
      >"$DEPS/sundials-configure.log" 2>&1; then
  warn "configuring SUNDIALS failed (see $DEPS/sundials-configure.log)"
  rm -rf "$PREFIX"
  exit 0
fi
if ! cmake --build "$BUILD" -j "$JOBS" >"$DEPS/sundials-build.log" 2>&1 ||
   ! cmake --install "$BUILD" >>"$DEPS/sundials-build.log" 2>&1; then
  warn "building SUNDIALS failed (see $DEPS/sundials-build.log)"
  rm -rf "$PREFIX"
  exit 0
fi
echo "$want" > "$STAMP"
rm -rf "$BUILD" "$APT/src" "$APT/cache"
end=$(date +%s)
echo "build_sundials: done in $((end - start)) s (fetch $((fetched - start)) s, build $((end - fetched)) s)"

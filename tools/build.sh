#!/bin/bash
# Set up and build PERI_SHALE: Debian packages, the LAMMPS source (cached
# outside the clone), then lmp with the package built in, the plugin and the
# tests. Re-running it only rebuilds what changed.
#
# Environment: PERI_SHALE_BUILD (build folder, default ./build),
#              LAMMPS_SOURCE_DIR (use this LAMMPS tree instead of fetching one),
#              PERI_SHALE_TARGETS (build only these targets, e.g. "lmp";
#              default: everything, tests and the plain LAMMPS included).
# Extra arguments are passed to cmake's configure step.
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD=${PERI_SHALE_BUILD:-$ROOT/build}

bash "$ROOT/tools/install-deps.sh"

# ccache: paths inside the clone are hashed relative to it, so a fresh clone
# elsewhere reuses the objects of an earlier one
export CCACHE_BASEDIR="$ROOT"
export CCACHE_NOHASHDIR=1

args=(-S "$ROOT" -B "$BUILD")
if [ ! -f "$BUILD/CMakeCache.txt" ]; then
  args+=(-DCMAKE_BUILD_TYPE=Release)
fi
if [ -n "${LAMMPS_SOURCE_DIR:-}" ]; then
  args+=(-DLAMMPS_SOURCE_DIR="$LAMMPS_SOURCE_DIR")
fi
cmake "${args[@]}" "$@" > "$BUILD.configure.log" 2>&1 || { cat "$BUILD.configure.log"; exit 1; }
grep -E "^-- PERI_SHALE" "$BUILD.configure.log" || true
if [ -n "${PERI_SHALE_TARGETS:-}" ]; then
  # shellcheck disable=SC2086
  cmake --build "$BUILD" -j"$(nproc)" --target $PERI_SHALE_TARGETS
  echo "build: $PERI_SHALE_TARGETS in $BUILD"
else
  cmake --build "$BUILD" -j"$(nproc)"
  echo "build: lmp, peri_shaleplugin.so and the tests are in $BUILD"
fi

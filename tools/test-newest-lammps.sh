#!/bin/bash
# Build PERI_SHALE against the newest stable LAMMPS checked (4 Jul 2026:
# Debian's source package lammps 20260704+dfsg-2 from sid, fetched into the
# same cache as the default one) and run the whole test suite there, in a
# build folder of its own (build-lammps-20260704 unless PERI_SHALE_BUILD says
# otherwise). The default build (LAMMPS 4 Feb 2025, ./build) is not touched.
#
# Environment: LAMMPS_DEB_VERSION, LAMMPS_DEB_SUITE (another Debian source
# package), or LAMMPS_SOURCE_DIR (a LAMMPS tree of your own).
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
export LAMMPS_DEB_VERSION=${LAMMPS_DEB_VERSION:-20260704+dfsg-2}
export LAMMPS_DEB_SUITE=${LAMMPS_DEB_SUITE:-sid}
bash "$ROOT/tools/install-deps.sh" --tests
if [ -z "${LAMMPS_SOURCE_DIR:-}" ]; then
  LAMMPS_SOURCE_DIR=$(bash "$ROOT/tools/fetch-lammps.sh" | tail -1)
fi
export LAMMPS_SOURCE_DIR
tag=$(sed -n 's/^#define LAMMPS_VERSION "\(.*\)"/\1/p' "$LAMMPS_SOURCE_DIR/src/version.h")
date=$(date -d "$tag" +%Y%m%d 2>/dev/null || echo other)
export PERI_SHALE_BUILD=${PERI_SHALE_BUILD:-$ROOT/build-lammps-$date}
echo "test-newest-lammps: LAMMPS $tag from $LAMMPS_SOURCE_DIR, build in $PERI_SHALE_BUILD"
exec bash "$ROOT/tools/test.sh"

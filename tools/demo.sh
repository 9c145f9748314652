#!/bin/bash
# Set up, build, and run the PERI_SHALE demo deck; prints where its outputs are.
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD=${PERI_SHALE_BUILD:-$ROOT/build}
DEMO_DIR=${PERI_SHALE_DEMO_DIR:-$ROOT/examples/S3_two_ply}
DEMO_DECK=${PERI_SHALE_DEMO_DECK:-in.s3}
start=$(date +%s)
# only what the demo needs: lmp (the tests and the second, plain LAMMPS for
# the plugin test are built by tools/test.sh)
PERI_SHALE_TARGETS=lmp bash "$ROOT/tools/build.sh"
cd "$DEMO_DIR"
# (serial: no Open MPI helper daemon, see examples/launcher.sh)
OMPI_MCA_ess_singleton_isolated=${OMPI_MCA_ess_singleton_isolated:-1} \
  OMP_NUM_THREADS=1 "$BUILD/lmp" -in "$DEMO_DECK" -log log.demo -var beta 30 -var out demo_beta30 "$@"
echo "demo.sh: done in $(( $(date +%s) - start )) s; log and pictures in $DEMO_DIR"
ls "$DEMO_DIR"/demo_beta30_*.png 2>/dev/null

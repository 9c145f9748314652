#!/bin/bash
# Set up, build and run the whole PERI_SHALE test suite (ctest).
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD=${PERI_SHALE_BUILD:-$ROOT/build}
start=$(date +%s)
# the test-only packages first (googletest, libyaml, valgrind, clang-format);
# build.sh then finds them all present
bash "$ROOT/tools/install-deps.sh" --tests
bash "$ROOT/tools/build.sh"
cd "$BUILD"
# (serial programs without Open MPI's singleton helper daemon: 0.2 s less
# per start, see examples/launcher.sh; every test runs on this machine, so
# Open MPI's ob1 messaging layer without probing for UCX: 0.2 s less per
# start again, serial or under mpirun)
export OMPI_MCA_ess_singleton_isolated=${OMPI_MCA_ess_singleton_isolated:-1}
export OMPI_MCA_pml=${OMPI_MCA_pml:-ob1}
ctest -j"$(nproc)" --output-on-failure --timeout 900
echo "test.sh: done in $(( $(date +%s) - start )) s"

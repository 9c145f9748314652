#!/bin/bash
# Set up, build and run the whole PERI_SHALE test suite (ctest).
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD=${PERI_SHALE_BUILD:-$ROOT/build}
start=$(date +%s)
bash "$ROOT/tools/build.sh"
cd "$BUILD"
ctest -j"$(nproc)" --output-on-failure --timeout 900
echo "test.sh: done in $(( $(date +%s) - start )) s"

#!/bin/bash
# clang-format the package and tests with LAMMPS's own style file (from the
# cached LAMMPS tree). With --check, only report files that need formatting.
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
LAMMPS=${LAMMPS_SOURCE_DIR:-$(bash "$ROOT/tools/fetch-lammps.sh" | tail -1)}
STYLE="$LAMMPS/src/.clang-format"
files=$(find "$ROOT/src" "$ROOT/tests" -name '*.cpp' -o -name '*.h' | sort)
if [ "${1:-}" = "--check" ]; then
  clang-format --style="file:$STYLE" --dry-run --Werror $files
  echo "format: all files follow LAMMPS's clang-format style"
else
  clang-format --style="file:$STYLE" -i $files
fi

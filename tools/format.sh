#!/bin/bash
# clang-format the package and tests with the repository's .clang-format
# (LAMMPS's settings). With --check: report files that need formatting, and
# check that .clang-format resolves to the same settings as the LAMMPS tree.
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$ROOT"
files=$(find src tests bench -name '*.cpp' -o -name '*.h' | sort)
if [ "${1:-}" = "--check" ]; then
  clang-format --style=file --dry-run --Werror $files
  LAMMPS=${LAMMPS_SOURCE_DIR:-$(bash tools/fetch-lammps.sh 2>/dev/null | tail -1 || true)}
  if [ -n "$LAMMPS" ] && [ -f "$LAMMPS/src/.clang-format" ]; then
    ours=$(clang-format --style=file --dump-config src/PERI_SHALE/pair_peri_shale.cpp)
    theirs=$(clang-format --style="file:$LAMMPS/src/.clang-format" --dump-config src/PERI_SHALE/pair_peri_shale.cpp)
    [ "$ours" = "$theirs" ] || { echo "format: .clang-format differs from $LAMMPS/src/.clang-format" >&2; exit 1; }
  fi
  echo "format: all files follow LAMMPS's clang-format style"
else
  clang-format --style=file -i $files
fi

#!/bin/bash
# The bond rows alone, without LAMMPS (bench/rows_micro.cpp): S3's 2d rows
# (150 x 300 particles, 47 entries) and the slab's 3d rows (in.slab: 40 x 40
# x 11, horizon 2.25 spacings), and the same rows small enough to stay in the
# caches. Compiled with the
# flags CMakeLists.txt gives the rows file. Prints ns per entry.
# usage: rows.sh [REPS=40] [SRC=src/PERI_SHALE]   (SRC: another version's rows)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"
REPS=${1:-40}
SRC=$(realpath "${2:-../src/PERI_SHALE}")
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
CXX=${CXX:-c++}
$CXX -O3 -std=c++17 -ffp-contract=off -fno-math-errno -fno-trapping-math -I"$SRC" \
  -c "$SRC/peri_shale_bond_rows.cpp" -o "$out/rows.o"
$CXX -O3 -std=c++17 -I"$SRC" rows_micro.cpp "$out/rows.o" -o "$out/rows_micro"
"$out/rows_micro" 2 150 300 1 "$REPS"
"$out/rows_micro" 2 20 30 1 "$((REPS * 50))"
"$out/rows_micro" 3 40 40 11 "$REPS" 2.25
"$out/rows_micro" 3 10 10 6 "$((REPS * 30))" 2.25

#!/bin/bash
# The bond rows alone, without LAMMPS (bench/rows_micro.cpp): S3's 2d rows
# (150 x 300 particles, 47 entries) and the slab's 3d rows (in.slab: 40 x 40
# x 11, horizon 2.25 spacings), and the same rows small enough to stay in the
# caches; then the same particles through the bond blocks (checked bitwise
# against the rows). Compiled with the flags CMakeLists.txt gives the rows
# and the blocks' files (x86-64). Prints ns per entry.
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
objs=("$out/rows.o")
if [ -f "$SRC/peri_shale_lattice_blocks.cpp" ]; then
  # the blocks: each instruction set's unit with its flag, as CMakeLists.txt
  F=(-O3 -std=c++17 -ffp-contract=off -fno-math-errno -fno-trapping-math -I"$SRC")
  $CXX "${F[@]}" -c "$SRC/peri_shale_bond_blocks.cpp" -o "$out/b0.o"
  $CXX "${F[@]}" -mavx2 -c "$SRC/peri_shale_bond_blocks_avx2.cpp" -o "$out/b1.o"
  $CXX "${F[@]}" -mavx512f -c "$SRC/peri_shale_bond_blocks_avx512.cpp" -o "$out/b2.o"
  $CXX -O3 -std=c++17 -I"$SRC" -c "$SRC/peri_shale_lattice_blocks.cpp" -o "$out/lb.o"
  objs+=("$out/b0.o" "$out/b1.o" "$out/b2.o" "$out/lb.o")
fi
EIGEN=$(pkg-config --cflags eigen3 2>/dev/null || echo -I/usr/include/eigen3)
# (the bond store and its shared pairs of lengths and stiffnesses, where
# this version has them)
for f in peri_shale_bond_store peri_shale_entry_constants peri_shale_numerics; do
  if [ -f "$SRC/$f.cpp" ]; then
    $CXX -O3 -std=c++17 -I"$SRC" $EIGEN -c "$SRC/$f.cpp" -o "$out/$f.o"
    objs+=("$out/$f.o")
  fi
done
$CXX -O3 -std=c++17 -I"$SRC" rows_micro.cpp "${objs[@]}" -o "$out/rows_micro"
"$out/rows_micro" 2 150 300 1 "$REPS"
"$out/rows_micro" 2 20 30 1 "$((REPS * 50))"
"$out/rows_micro" 3 40 40 11 "$REPS" 2.25
"$out/rows_micro" 3 10 10 6 "$((REPS * 30))" 2.25

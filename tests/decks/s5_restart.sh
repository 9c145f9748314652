#!/bin/sh
# Scene S5 (3d, coarse) checkpointed and continued: in.s5 writes restart
# files every 10 us of a 20 us run; in.s5_continue goes on from the first
# one. The continued run must be the straight one: the crack-growth rows
# after the restart identical in every printed number (time, broken bonds,
# crack particles, extents) and every particle's position and velocity at
# the end bitwise the same (17 digits). Prints CHECK lines for ctest.
# usage: s5_restart.sh LMP EXAMPLE_DIR OUT_DIR
set -e
LMP=$1
cd "$2"
OUT=$3
mkdir -p "$OUT"
rm -f "$OUT"/s5r_*
common="-var dx 1.5e-3 -var images 0 -var tend 20e-6"
final='write_dump all custom FILE id x y z vx vy vz modify sort id format float %.17g'
printf 'include in.s5\n%s\n' "$(echo "$final" | sed "s|FILE|$OUT/s5r_straight.final|")" > "$OUT/s5r_straight.in"
printf 'include in.s5_continue\n%s\n' "$(echo "$final" | sed "s|FILE|$OUT/s5r_cont.final|")" > "$OUT/s5r_cont.in"
"$LMP" -in "$OUT/s5r_straight.in" -log "$OUT/s5r_straight.log" -screen none $common \
  -var checkpoint 10e-6 -var out "$OUT/s5r_straight"
first=$(ls "$OUT"/s5r_straight.*.restart | sort -t. -k2 -n | head -1)
"$LMP" -in "$OUT/s5r_cont.in" -log "$OUT/s5r_cont.log" -screen none $common \
  -var file "$first" -var out "$OUT/s5r_cont"
t0=$(grep -v '^#' "$OUT/s5r_cont_growth.dat" | head -1 | cut -d' ' -f1)
grep -v '^#' "$OUT/s5r_straight_growth.dat" | awk -v t="$t0" '$1 >= t' > "$OUT/s5r_a.dat"
grep -v '^#' "$OUT/s5r_cont_growth.dat" > "$OUT/s5r_b.dat"
rows=$(wc -l < "$OUT/s5r_b.dat")
if [ "$rows" -gt 5 ] && cmp -s "$OUT/s5r_a.dat" "$OUT/s5r_b.dat"; then
  echo "CHECK growth after the restart (t >= $t0 s, $rows rows) identical"
else
  echo "CHECK growth after the restart FAIL"
fi
tail -n +10 "$OUT/s5r_straight.final" > "$OUT/s5r_a.final"
tail -n +10 "$OUT/s5r_cont.final" > "$OUT/s5r_b.final"
if [ -s "$OUT/s5r_a.final" ] && cmp -s "$OUT/s5r_a.final" "$OUT/s5r_b.final"; then
  echo "CHECK final positions and velocities bitwise the same"
else
  echo "CHECK final positions FAIL"
fi
grep '^CHECK S5' "$OUT/s5r_cont.log"

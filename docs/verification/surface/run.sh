#!/bin/bash
# The surface correction's section of docs/verification.md (section 14):
# the boundary layer of a free edge (energy density and stress per row
# under a uniaxial strain along and across the edge, m = 3 and 4, without
# and with the correction; figure verification_surface_edge.png) and scene
# S1 (dx = 0.5 mm, m = 4, and dx = 2/3 mm, m = 3) without and with it:
# crack start, front, length, branching, the damage at 60 us side by side.
# usage: docs/verification/surface/run.sh   (about 2 minutes here)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"
PYTHON=${PYTHON:-/usr/bin/python3}
[ -x "$PYTHON" ] || PYTHON=python3
LMP=${LMP:-../../../build/lmp}
LMP=$(cd "$(dirname "$LMP")" && pwd)/$(basename "$LMP")
export OMP_NUM_THREADS=1
export LAMMPS_POTENTIALS="$(cd ../../../potentials && pwd)"
OUT=runs
mkdir -p "$OUT"
for m in 3 4; do
  for s in none energy; do
    for d in x y; do
      "$LMP" -in in.edge -log none -screen none -var m $m -var surface $s -var dir $d -var out "$OUT/edge_m${m}_${s}_$d"
    done
  done
done
S1=../../../examples/S1_notched_plate
: > "$OUT/s1_timings.txt"
for run in "m4 0.5e-3 4" "m3 0.66666666667e-3 3"; do
  set -- $run
  for s in none energy; do
    t0=$(date +%s.%N)
    (cd $S1 && "$LMP" -in in.s1 -log none -echo none -var out "verif_surface_$1_$s" -var dx $2 -var m $3 -var surface $s > /dev/null)
    printf "s1_%s_%s %.2f\n" $1 $s "$(echo "$(date +%s.%N) - $t0" | bc)" >> "$OUT/s1_timings.txt"
    for f in tips.dat 60us.dump; do mv "$S1/verif_surface_$1_${s}_$f" "$OUT/s1_$1_${s}_$f"; done
    rm -f "$S1"/verif_surface_"$1"_"$s"*
  done
  "$PYTHON" ../../../tools/peri_shale_plot.py "$OUT/s1_$1_none_60us.dump" "$OUT/s1_$1_energy_60us.dump" \
    -o "../../verification_surface_s1_$1.png" --vmin 0 --vmax 1 --grid 2x1 --size 7.5,6.4 \
    --crack 0,0.02,0.05,0.02 --crack-label notch --legend "lower left" \
    --title "S1, 8.5 MPa, $( [ $1 = m4 ] && echo "dx 0.5 mm, m 4" || echo "dx 0.67 mm, m 3"): no correction (top), surface energy (bottom)" \
    --panel-title "damage at t = {t}" > /dev/null
done
"$PYTHON" report.py "$OUT"

#!/bin/bash
# Generates docs/verification.md and its plots from runs of the package:
# closed-form checks, S1 convergence with cost, options that trade accuracy
# for speed. usage: docs/verification/run.sh   (about 3 minutes here)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"
# the figures need numpy and matplotlib: Debian's python3 (the set-up
# installs python3-numpy and python3-matplotlib), or PYTHON=another one
PYTHON=${PYTHON:-/usr/bin/python3}
[ -x "$PYTHON" ] || PYTHON=python3
LMP=${LMP:-../../build/lmp}
export OMP_NUM_THREADS=1
export LAMMPS_POTENTIALS="$(cd ../../potentials && pwd)"
OUT=runs
mkdir -p "$OUT"
timed() {    # name, then lmp args; appends "name seconds" to runs/timings.txt
  local name=$1
  shift
  local t0=$(date +%s.%N)
  "$LMP" -log "$OUT/log.$name" "$@" > "$OUT/out.$name"
  printf "%s %.2f\n" "$name" "$(echo "$(date +%s.%N) - $t0" | bc)" >> "$OUT/timings.txt"
}
rm -f "$OUT/timings.txt"
for m in 3 4 5; do
  timed stretch_pstress_m$m -in in.stretch -var model plane_stress -var kind 1 -var m $m
  timed stretch_pstrain_m$m -in in.stretch -var model plane_strain -var kind 2 -var m $m
  timed stretch_3d_m$m -in in.stretch -var model 3d -var kind 3 -var m $m
done
for m in 2.5 3 4 5; do timed cut_m$m -in in.cut -var m $m; done
for f in 0.5 0.8 1.0; do (cd "$OUT" && "../$LMP" -in ../in.energy -log none -var safety $f > /dev/null); done
(cd "$OUT" && "../$LMP" -in ../in.wave -log none > /dev/null)

# S1: convergence (the example's six runs plus a finer reference), and the
# time-step safety factor as an accuracy/speed option
S1=../../examples/S1_notched_plate
s1() {    # name, then -var pairs
  local name=$1
  shift
  local t0=$(date +%s.%N)
  (cd $S1 && "../../build/lmp" -in in.s1 -log "log.verif_$name" -var images 0 -var out "verif_$name" "$@" > /dev/null)
  cp "$S1/verif_${name}_tips.dat" "$OUT/${name}_tips.dat"
  printf "%s %.2f\n" "$name" "$(echo "$(date +%s.%N) - $t0" | bc)" >> "$OUT/timings.txt"
}
s1 s1_dx0.8_m2.5 -var dx 0.8e-3 -var m 2.5
s1 s1_dx0.5_m4 -var dx 0.5e-3 -var m 4
s1 s1_dx0.4_m4 -var dx 0.4e-3 -var m 4
s1 s1_dx0.333_m4 -var dx 0.33333333333e-3 -var m 4
s1 s1_dx0.4_m5 -var dx 0.4e-3 -var m 5
s1 s1_dx0.25_m8 -var dx 0.25e-3 -var m 8
s1 s1_dx0.25_m4 -var dx 0.25e-3 -var m 4
for f in 0.5 1.0; do s1 s1_dx0.5_m4_safety$f -var dtfac $f; done

# S1 in 2d plane strain against a 3d slab periodic in z (9 layers, 144 000
# particles; on 2 MPI ranks when mpirun is there), with the damage at 60 us
MPIRUN=()
if command -v mpirun > /dev/null; then
  MPIRUN=(mpirun --oversubscribe -np 2)
  [ "$(id -u)" = 0 ] && MPIRUN+=(--allow-run-as-root)
fi
for v in pstrain slab; do
  deck=in.s1
  args=(-var model plane_strain)
  [ $v = slab ] && deck=in.s1_slab && args=()
  t0=$(date +%s.%N)
  (cd $S1 && "${MPIRUN[@]}" "../../build/lmp" -in $deck -log "log.verif_s1_$v" -var out "verif_s1_$v" \
     "${args[@]}" > /dev/null)
  printf "s1_%s %.2f\n" $v "$(echo "$(date +%s.%N) - $t0" | bc)" >> "$OUT/timings.txt"
  cp "$S1/log.verif_s1_$v" "$OUT/log.s1_$v"
  cp "$S1/verif_s1_${v}_tips.dat" "$OUT/s1_${v}_tips.dat"
  cp "$S1/verif_s1_${v}_branch_tips.local" "$OUT/s1_${v}_branch_tips.local"
done
# the damage at 60 us of both (tools/peri_shale_plot.py, from the decks'
# dumps): viridis 0 to 1, axes in mm, the notch (y = 20 mm, from the left
# edge to x = 50 mm); the slab through its middle layer (z = 2.25 mm)
for v in pstrain slab; do
  case $v in
    pstrain) what="2d plane strain" ;;
    slab) what="3d slab, 9 layers periodic in z, the middle layer" ;;
  esac
  "$PYTHON" ../../tools/peri_shale_plot.py "$S1/verif_s1_${v}_60us.dump" \
    -o "../verification_s1_${v}_60us.png" --vmin 0 --vmax 1 --size 7.5,3.4 \
    --crack 0,0.02,0.05,0.02 --crack-label notch --legend "lower left" \
    --title "S1, step tension 8.5 MPa, dx = 0.5 mm, m = 4: $what" \
    --panel-title "damage at t = {t}" > /dev/null
done
# sections 1 to 7 from these runs; the sections from 8 on come from their
# own scripts (fluid/, softening/, lattice/, surface/, ...) and are kept
keep=$(mktemp)
awk '/^## 8\./{on=1} on' ../verification.md > "$keep"
"$PYTHON" report.py "$OUT" > ../verification.md
cat "$keep" >> ../verification.md
rm -f "$keep"
echo "wrote docs/verification.md"

#!/bin/bash
# The lattice calibration's tables of docs/verification.md (section 13):
# the continuum calibration's errors on the lattice and what calibrate
# lattice leaves, against m (isotropic stretch, uniaxial strain, cut
# energy, wave speed), and scene S1 at m = 3, 3.3 and 4 with both against
# the m = 8 reference, with the wall time of every run (one core).
# usage: docs/verification/lattice/run.sh   (about 4 minutes here)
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
: > "$OUT/results.txt"
: > "$OUT/wave_timings.txt"
timed() {    # name, then lmp args: the VERIF line and the wall time
  local name=$1
  shift
  local t0=$(date +%s.%N)
  local line
  line=$("$LMP" -log none -echo none "$@" | grep '^VERIF')
  printf "%s %s wall %.2f\n" "$name" "$line" "$(echo "$(date +%s.%N) - $t0" | bc)" >> "$OUT/results.txt"
}
for cal in continuum lattice; do
  for m in 2.5 3 3.3 4 5; do
    timed "stretch_2d_${cal}_m$m" -in ../in.stretch -var model plane_stress -var kind 1 -var m $m -var cal $cal
    timed "uniaxial_2d_${cal}_m$m" -in in.uniaxial -var dim 2 -var m $m -var cal $cal
    timed "cut_${cal}_m$m" -in ../in.cut -var m $m -var cal $cal
  done
  for m in 2.5 3 4; do
    timed "stretch_3d_${cal}_m$m" -in ../in.stretch -var model 3d -var kind 3 -var m $m -var cal $cal
    timed "uniaxial_3d_${cal}_m$m" -in in.uniaxial -var dim 3 -var m $m -var cal $cal
  done
done
# the wave speed (in.wave: a step's front between two probe rows) at m = 3 and 4
for cal in continuum lattice; do
  for m in 3 4; do
    t0=$(date +%s.%N)
    "$LMP" -in ../in.wave -log none -screen none -var m $m -var cal $cal -var file "$OUT/wave_${cal}_m$m.dat"
    printf "%s %.2f\n" "wave_${cal}_m$m" "$(echo "$(date +%s.%N) - $t0" | bc)" >> "$OUT/wave_timings.txt"
  done
done
# S1 at delta = 2 mm: m = 3, 3.3, 4 with both calibrations, and the m = 8 reference
S1=../../../examples/S1_notched_plate
s1() {    # name, then -var pairs
  local name=$1
  shift
  local t0=$(date +%s.%N)
  (cd $S1 && "$LMP" -in in.s1 -log none -echo none -var images 0 -var out "verif_lattice_$name" "$@" > /dev/null)
  mv "$S1/verif_lattice_${name}_tips.dat" "$OUT/${name}_tips.dat"
  rm -f "$S1"/verif_lattice_"${name}"*
  printf "%s %.2f\n" "$name" "$(echo "$(date +%s.%N) - $t0" | bc)" >> "$OUT/s1_timings.txt"
}
: > "$OUT/s1_timings.txt"
for cal in continuum lattice; do
  s1 "s1_m3_$cal" -var dx 0.66666666667e-3 -var m 3 -var calibrate $cal
  s1 "s1_m3.3_$cal" -var dx 0.60606060606e-3 -var m 3.3 -var calibrate $cal
  s1 "s1_m4_$cal" -var dx 0.5e-3 -var m 4 -var calibrate $cal
done
s1 s1_m8_continuum -var dx 0.25e-3 -var m 8
s1 s1_m8_lattice -var dx 0.25e-3 -var m 8 -var calibrate lattice
# the two options together (section 14's surface correction)
s1 s1_m3_lattice+surface -var dx 0.66666666667e-3 -var m 3 -var calibrate lattice -var surface energy
s1 s1_m4_lattice+surface -var dx 0.5e-3 -var m 4 -var calibrate lattice -var surface energy
"$PYTHON" report.py "$OUT"

#!/bin/bash
# Runs scene S1 (paper Figs. 8 and 9) at the six resolutions and assembles
# the figures into figs/. usage: ./run.sh [MPI ranks, default 1]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"
# the figures need numpy and matplotlib: Debian's python3 (the set-up
# installs python3-numpy and python3-matplotlib), or PYTHON=another one
PYTHON=${PYTHON:-/usr/bin/python3}
[ -x "$PYTHON" ] || PYTHON=python3
NP=${1:-1}
source ../launcher.sh
run() {    # dx m
  local t0=$(date +%s.%N)
  "${MPI[@]}" "$LMP" -in in.s1 -log "log.s1_dx$1_m$2" -var dx "$1" -var m "$2" > /dev/null
  printf "%s %s %.1f\n" "$1" "$2" "$(echo "$(date +%s.%N) - $t0" | bc)" >> timings_np$NP.txt
}
rm -f timings_np$NP.txt
# delta-convergence at m = 4: delta = 2, 1.6, 1.333 mm
run 0.5e-3 4
run 0.4e-3 4
run 0.33333333333e-3 4
# m-convergence at delta = 2 mm: dx = 0.8, 0.4 mm (0.5 mm is above)
run 0.8e-3 2.5
run 0.4e-3 5
mkdir -p figs
# the paper's Figs. 8 and 9 (tools/peri_shale_plot.py, from the deck's dumps
# at 60 us): damage, three runs stacked with one colour bar, axes in mm, the
# notch (y = 20 mm, from the left edge to x = 50 mm)
plot=("$PYTHON" ../../tools/peri_shale_plot.py --grid 3x1 --vmin 0 --vmax 1 --size 7.5,8.2
  --crack 0,0.02,0.05,0.02 --crack-label notch --legend "lower left")
"${plot[@]}" -o figs/fig8_delta_convergence.png \
  s1_dx0.5e-3_m4_60us.dump s1_dx0.4e-3_m4_60us.dump s1_dx0.33333333333e-3_m4_60us.dump \
  --panel-title "δ = 2 mm, dx = 0.5 mm, t = {t}" --panel-title "δ = 1.6 mm, dx = 0.4 mm, t = {t}" \
  --panel-title "δ = 1.333 mm, dx = 0.333 mm, t = {t}" \
  --title "S1 Longmaxi shale, step tension 8.5 MPa: damage at 60 µs, m = 4 (δ-convergence)"
"${plot[@]}" -o figs/fig9_m_convergence.png \
  s1_dx0.8e-3_m2.5_60us.dump s1_dx0.5e-3_m4_60us.dump s1_dx0.4e-3_m5_60us.dump \
  --panel-title "m = 2.5, dx = 0.8 mm, t = {t}" --panel-title "m = 4, dx = 0.5 mm, t = {t}" \
  --panel-title "m = 5, dx = 0.4 mm, t = {t}" \
  --title "S1 Longmaxi shale, step tension 8.5 MPa: damage at 60 µs, δ = 2 mm (m-convergence)"
# crack front position and speed against time for every run (the speed:
# the least-squares slope of the front over 4 us, ../crack_speed.py), drawn
# by s1_fronts.py (matplotlib): figs/s1_crack_front.png, figs/s1_crack_speed.png
for f in s1_dx0.5e-3_m4 s1_dx0.4e-3_m4 s1_dx0.33333333333e-3_m4 s1_dx0.8e-3_m2.5 s1_dx0.4e-3_m5; do
  "$PYTHON" ../crack_speed.py ${f}_tips.dat 4 > ${f}_speed.dat
done
"$PYTHON" s1_fronts.py figs
"$PYTHON" ../s1_table.py > figs/s1_table.md
cat figs/s1_table.md

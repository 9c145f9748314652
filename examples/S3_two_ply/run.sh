#!/bin/bash
# Runs scene S3 (paper Figs. 13 to 17) for beta = 0, 15, 30, 45, 60 deg and
# the three inter-layer rules at beta = 30 deg, then assembles figs/.
# usage: ./run.sh [MPI ranks, default 1]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"
# the figures need numpy and matplotlib: Debian's python3 (the set-up
# installs python3-numpy and python3-matplotlib), or PYTHON=another one
PYTHON=${PYTHON:-/usr/bin/python3}
[ -x "$PYTHON" ] || PYTHON=python3
NP=${1:-1}
source ../launcher.sh
rm -f timings_np$NP.txt
run() {    # out-prefix, then -var pairs
  local out=$1
  shift
  local t0=$(date +%s.%N)
  "${MPI[@]}" "$LMP" -in in.s3 -log "log.$out" -var out "$out" "$@" > /dev/null
  printf "%s %.1f\n" "$out" "$(echo "$(date +%s.%N) - $t0" | bc)" >> timings_np$NP.txt
}
for b in 0 15 30 45 60; do run "s3_beta$b" -var beta $b; done
for r in energy max; do run "s3_beta30_$r" -var beta 30 -var rule $r; done

mkdir -p figs
# the paper's Figs. 13 to 17 as one sheet (tools/peri_shale_plot.py, from the
# deck's dumps): damage at 40, 54, 60 and 120 us (columns) for beta = 0 to 60
# deg (rows), one colour bar, axes in mm, the flaws of each row (the deck's
# geometry at alpha = 90 deg: inner tips at x = 37.5 mm, y = 82.5 and 67.5
# mm, 15 mm long) and the ply interface (y = 75 mm)
sheet=()
row=0
for b in 0 15 30 45 60; do
  p="$((4 * row + 1))-$((4 * row + 4))"
  sheet+=(--row-label "β = $b°" $(awk -v b="$b" -v p="$p" 'BEGIN {
    r = atan2(0, -1) / 180; c = 15e-3 * cos(b * r); s = 15e-3 * sin(b * r)
    printf "--crack 0.0375,0.0825,%.9g,%.9g@%s --crack 0.0375,0.0675,%.9g,%.9g@%s",
      0.0375 + c, 0.0825 + s, p, 0.0375 - c, 0.0675 - s, p }'))
  sheet+=("s3_beta${b}_40us.dump" "s3_beta${b}_54us.dump" "s3_beta${b}_60us.dump" "s3_beta${b}_end.dump")
  row=$((row + 1))
done
"$PYTHON" ../../tools/peri_shale_plot.py "${sheet[@]}" -o figs/figs13-17_s3_sheet.png \
  --grid 5x4 --vmin 0 --vmax 1 --line y=0.075 --line-label "ply interface" --crack-label flaw \
  --dpi 110 --title "S3 two-ply shale, step compression σ0 = 11 MPa: damage (rows: flaw angle β; columns: time)"
../sheet.sh figs/s3_rules_beta30.png 1 3 250 500 \
  "S3 beta = 30 deg at 120 us: inter-layer break rule" \
  s3_beta30_end.png "min (default)" s3_beta30_energy_end.png "energy" s3_beta30_max_end.png "max"
gnuplot <<'GP'
set terminal pngcairo size 1000,450 font 'Sans,11'
set output 'figs/s3_crack_tips.png'
set multiplot layout 1,2
set xlabel 'time (us)'; set key left top
set title 'ply 1 (upper): highest crack tip'; set ylabel 'y (mm)'
plot for [b in '0 15 30 45 60'] 's3_beta'.b.'_tips.dat' u ($1*1e6):($3>0?$4*1e3:NaN) w l lw 2 t 'beta '.b
set title 'ply 2 (lower): lowest crack tip'
plot for [b in '0 15 30 45 60'] 's3_beta'.b.'_tips.dat' u ($1*1e6):($6>0?$7*1e3:NaN) w l lw 2 t 'beta '.b
unset multiplot
GP
# tip speeds against time in each ply (smoothed over 4 us)
for b in 0 15 30 45 60; do
  "$PYTHON" ../crack_speed.py s3_beta${b}_tips.dat 4 > s3_beta${b}_speed1.dat
  "$PYTHON" ../crack_speed.py s3_beta${b}_tips.dat 7 > s3_beta${b}_speed2.dat
done
gnuplot <<'GP'
set terminal pngcairo size 1000,450 font 'Sans,11'
set output 'figs/s3_crack_speed.png'
set multiplot layout 1,2
set xlabel 'time (us)'; set ylabel 'tip speed (m/s)'; set key left top; set yrange [0:*]
set title 'ply 1 (upper): highest tip'
plot for [b in '0 15 30 45 60'] 's3_beta'.b.'_speed1.dat' u ($1*1e6):2 w l lw 2 t 'beta '.b
set title 'ply 2 (lower): lowest tip'
plot for [b in '0 15 30 45 60'] 's3_beta'.b.'_speed2.dat' u ($1*1e6):2 w l lw 2 t 'beta '.b
unset multiplot
GP
# the von Mises stress at 30 us, before any crack (beta = 30 deg), from the
# deck's dump: magma, 0 to 40 MPa (brighter at the flaw tips, up to 62 MPa),
# the two flaws and the ply interface (y = 75 mm)
"$PYTHON" ../../tools/peri_shale_plot.py s3_beta30_30us.dump -f mises -o figs/s3_beta30_von_mises_30us.png \
  --cmap magma --vmin 0 --vmax 40 --label "von Mises stress (MPa)" \
  --crack 0.0375,0.0825,0.0504903811,0.09 --crack 0.0375,0.0675,0.0245096189,0.06 --crack-label flaw \
  --line y=0.075 --line-label "ply interface" --title "S3 β = 30°, σ0 = 11 MPa: von Mises stress before cracking"
"$PYTHON" ../s3_table.py > figs/s3_table.md
cat figs/s3_table.md

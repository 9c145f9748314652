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
# the three inter-layer rules at beta = 30 deg (tools/peri_shale_plot.py,
# from the deck's dumps at the end, 120 us): damage side by side, one colour
# bar, the flaws and the ply interface
"$PYTHON" ../../tools/peri_shale_plot.py s3_beta30_end.dump s3_beta30_energy_end.dump \
  s3_beta30_max_end.dump -o figs/s3_rules_beta30.png --grid 1x3 --vmin 0 --vmax 1 \
  --crack 0.0375,0.0825,0.0504903811,0.09 --crack 0.0375,0.0675,0.0245096189,0.06 --crack-label flaw \
  --line y=0.075 --line-label "ply interface" --legend "lower left" \
  --panel-title "rule min (default), t = {t}" --panel-title "rule energy, t = {t}" \
  --panel-title "rule max, t = {t}" \
  --title "S3 β = 30°, σ0 = 11 MPa: damage at 120 µs with each inter-layer break rule"
# the farthest crack tip of each ply against time (s3_tips.py, matplotlib)
"$PYTHON" s3_tips.py figs
# tip speeds against time in each ply: the least-squares slope over 7
# consecutive tip samples (6 us), never across a step faster than the ply's
# Rayleigh wave speed (the record passing to another crack, or the damage
# front jumping ahead within a horizon, not a tip moving; crack_speed.py
# lists them in each file's header), with the plies' Rayleigh and bar wave
# speeds (plane stress, nu = 1/3) as lines
read -r cbar1 _ _ cr1 < <("$PYTHON" ../crack_speed.py --waves 40.84e9,2486 | tail -1)
read -r cbar2 _ _ cr2 < <("$PYTHON" ../crack_speed.py --waves 17.12e9,2507 | tail -1)
for b in 0 15 30 45 60; do
  "$PYTHON" ../crack_speed.py s3_beta${b}_tips.dat 4 --points 7 --cmax "$cr1" > s3_beta${b}_speed1.dat
  "$PYTHON" ../crack_speed.py s3_beta${b}_tips.dat 7 --points 7 --cmax "$cr2" > s3_beta${b}_speed2.dat
done
gnuplot -e "cbar1=$cbar1; cr1=$cr1; cbar2=$cbar2; cr2=$cr2" - <<'GP'
set terminal pngcairo size 1100,500 font 'Sans,11'
set output 'figs/s3_crack_speed.png'
set multiplot layout 1,2 title 'S3, σ0 = 11 MPa: crack tip speed (least-squares slope over 7 tip samples, 6 us)'
set xlabel 'time (us)'; set ylabel 'tip speed (m/s)'; set key left top font ',10'
set xrange [25:120]; set yrange [0:4500]
set style line 9 lc rgb 'gray40' dt 2 lw 1.5
set title 'ply 1 (upper, E = 40.84 GPa): highest tip'
set label 1 sprintf('bar wave speed %.0f m/s', cbar1) at graph 0.98, first cbar1 + 120 right tc rgb 'gray30'
set label 2 sprintf('Rayleigh wave speed %.0f m/s', cr1) at graph 0.98, first cr1 + 120 right tc rgb 'gray30'
plot for [b in '0 15 30 45 60'] 's3_beta'.b.'_speed1.dat' u ($1*1e6):2 w l lw 2 t 'β = '.b.'°', \
  cbar1 w l ls 9 notitle, cr1 w l ls 9 notitle
set title 'ply 2 (lower, E = 17.12 GPa): lowest tip'
set label 1 sprintf('bar wave speed %.0f m/s', cbar2) at graph 0.98, first cbar2 + 120 right tc rgb 'gray30'
set label 2 sprintf('Rayleigh wave speed %.0f m/s', cr2) at graph 0.98, first cr2 + 120 right tc rgb 'gray30'
plot for [b in '0 15 30 45 60'] 's3_beta'.b.'_speed2.dat' u ($1*1e6):2 w l lw 2 t 'β = '.b.'°', \
  cbar2 w l ls 9 notitle, cr2 w l ls 9 notitle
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

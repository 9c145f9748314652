#!/bin/bash
# Runs scene S2 (paper Fig. 11) at sigma0 = 10, 20 and 30 MPa and assembles figs/.
# usage: ./run.sh [MPI ranks, default 1]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"
# the figure needs numpy and matplotlib: Debian's python3 (the set-up
# installs python3-numpy and python3-matplotlib), or PYTHON=another one
PYTHON=${PYTHON:-/usr/bin/python3}
[ -x "$PYTHON" ] || PYTHON=python3
NP=${1:-1}
source ../launcher.sh
rm -f timings_np$NP.txt
for s in 10e6 20e6 30e6; do
  t0=$(date +%s.%N)
  "${MPI[@]}" "$LMP" -in in.s2 -log "log.s2_load$s" -var load $s | grep -E "S2 done|CHECK"
  printf "s2_load%s %.1f\n" "$s" "$(echo "$(date +%s.%N) - $t0" | bc)" >> timings_np$NP.txt
done
mkdir -p figs
# the paper's Fig. 11 (tools/peri_shale_plot.py, from the deck's dumps):
# damage at 50 us (top row) and 100 us (bottom row) for 10, 20 and 30 MPa
# (columns), one colour bar, axes in mm, the flaw (25 mm at 45 deg through
# the centre, x = 40 mm, y = 80 mm)
"$PYTHON" ../../tools/peri_shale_plot.py -o figs/fig11_s2_sandstone.png --grid 2x3 --vmin 0 --vmax 1 \
  s2_load10e6_half.dump s2_load20e6_half.dump s2_load30e6_half.dump \
  s2_load10e6_end.dump s2_load20e6_end.dump s2_load30e6_end.dump \
  --panel-title "σ0 = 10 MPa, t = {t}" --panel-title "σ0 = 20 MPa, t = {t}" --panel-title "σ0 = 30 MPa, t = {t}" \
  --panel-title "σ0 = 10 MPa, t = {t}" --panel-title "σ0 = 20 MPa, t = {t}" --panel-title "σ0 = 30 MPa, t = {t}" \
  --crack 0.0311611652,0.0711611652,0.0488388348,0.0888388348 --crack-label flaw --dpi 120 \
  --title "S2 sandstone, 45° flaw, step compression: damage at 50 and 100 µs"
cat timings_np$NP.txt

#!/bin/bash
# Runs scene S5 at the given resolutions and draws, from the deck's dump
# s5_dx${DX}_end.dump, the mid-plane slices figs/s5_dx${DX}_slice.png
# (tools/peri_shale_plot.py) and the crack particles in 3d,
# figs/s5_dx${DX}_cracks.png (s5_cracks.py, matplotlib).
# usage: ./run.sh [MPI ranks, default 1] [DX (mm) ..., default 1 0.5]
#   DX: 1 (48 000 particles, 60 us, about 13 s on 1 rank), 0.5 (384 000,
#   60 us, about 80 s on 2 ranks) or 0.21 (the production body, 5.2 million
#   particles, 30 us: about 24 min on 2 ranks and 20 GB, see README.md)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"
PYTHON=${PYTHON:-/usr/bin/python3}
[ -x "$PYTHON" ] || PYTHON=python3
NP=${1:-1}
shift || true
[ $# -gt 0 ] || set -- 1 0.5
source ../launcher.sh
mkdir -p figs
for d in "$@"; do
  case $d in
    1) dx=1e-3 tend=60e-6 ;;
    0.5) dx=0.5e-3 tend=60e-6 ;;
    0.21) dx=0.21e-3 tend=30e-6 ;;
    *) echo "run.sh: DX is 1, 0.5 or 0.21 (mm), not $d" >&2; exit 2 ;;
  esac
  out=s5_dx$d
  t0=$(date +%s.%N)
  "${MPI[@]}" "$LMP" -in in.s5 -log "log.$out" -var dx $dx -var tend $tend -var out $out | grep CHECK
  printf "%s %.1f\n" "$out" "$(echo "$(date +%s.%N) - $t0" | bc)" >> timings_np$NP.txt
  # the crack surfaces in 3d: the particles with damage above 0.3, coloured
  # by damage, the block's edges, the flaw and the ply interface outlined
  "$PYTHON" s5_cracks.py ${out}_end.dump figs/${out}_cracks.png "S5, dx = $d mm: crack particles"
  # the mid-plane slice: the particle layer nearest y = D/2 = 10 mm from
  # below (D = 20 mm, round(D/dx) layers at (j + 1/2) dx), in the x-z plane;
  # the flaw's trace there (centre x = 20 mm, z = 30 mm, 12 mm at 45 deg) and
  # the ply interface (z = 30 mm)
  y=$(awk -v dx=$dx 'BEGIN { n = int(20e-3 / dx + 0.5); printf "%.9g", (int((n + 1) / 2) - 0.5) * dx }')
  "$PYTHON" ../../tools/peri_shale_plot.py ${out}_end.dump -o figs/${out}_slice.png \
    --slice y=$y --vmin 0 --vmax 1 --size 4.6,5.6 \
    --crack 0.0157573593,0.0257573593,0.0242426407,0.0342426407 --crack-label "flaw (trace)" \
    --line z=0.03 --line-label "ply interface" \
    --title "S5, dx = $d mm: damage in the mid-plane"
done

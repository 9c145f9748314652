#!/bin/bash
# Runs scene S4 (a laminated shale Brazilian disc) at bedding angles 0 to
# 90 deg in 15 deg steps and without bedding planes, with the brittle bond
# law (runs s4_*) and the bilinear softening law (-var soft 1, runs
# s4soft_*); the same runs continued past the split (*_long_*); the
# strength at 0 and 90 deg against the horizon (m = 3, 4, 5 at dx = 0.5
# mm, m = 4 and 8 at dx = 0.25 mm); then draws figs/: the failure
# patterns, the load against time, the strength against the angle and
# against the horizon, and the tables (about 4 minutes on one core).
# usage: ./run.sh [MPI ranks, default 1]   (PYTHON: a python3 with matplotlib)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"
# the figures need numpy and matplotlib: Debian's python3 (the set-up
# installs python3-numpy and python3-matplotlib), or PYTHON=another one
PYTHON=${PYTHON:-/usr/bin/python3}
[ -x "$PYTHON" ] || PYTHON=python3
NP=${1:-1}
source ../launcher.sh
lmp() { "${MPI[@]}" "$LMP" -in in.s4 -log "log.$1" -var out "$1" "${@:2}" > /dev/null; }

for soft in 0 1; do
  pre=s4; [ "$soft" = 1 ] && pre=s4soft
  # the sweep (the disc is split at 10 000 broken bonds); damage maps
  for th in 0 15 30 45 60 75 90; do
    lmp "${pre}_theta$th" -var theta "$th" -var soft "$soft" -var maps 1
  done
  lmp "${pre}_noplanes" -var theta 0 -var kic_bp 0 -var soft "$soft" -var maps 1
  # the same to 40 000 broken bonds: does the disc carry more after the split?
  for th in 0 15 30 45 60 75 90; do
    lmp "${pre}_long_theta$th" -var theta "$th" -var soft "$soft" -var nsplit 40000 -var images 0
  done
  lmp "${pre}_long_noplanes" -var theta 0 -var kic_bp 0 -var soft "$soft" -var nsplit 40000 \
    -var images 0
  # the horizon: the split criterion scaled with the bonds a crack cuts
  # per unit length (~ m^3 / dx): 10 000 at m = 4, dx = 0.5 mm; m = 8 at
  # dx = 0.25 mm is the horizon of m = 4 at 0.5 mm on a finer grid
  for md in "3 0.50" "5 0.50" "4 0.25" "8 0.25"; do
    read -r m dx <<< "$md"
    nsplit=$(awk -v m="$m" -v d="$dx" 'BEGIN { printf "%d", 10000 * (m / 4)^3 * 0.5 / d }')
    for th in 0 90; do
      lmp "${pre}_m${m}_dx${dx}mm_theta$th" -var theta "$th" -var soft "$soft" -var m "$m" \
        -var dx "${dx}e-3" -var nsplit "$nsplit" -var images 0
    done
  done
done

mkdir -p figs
"$PYTHON" s4_plots.py figs

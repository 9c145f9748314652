#!/bin/bash
# Runs scene S4 (a laminated shale Brazilian disc) at bedding angles 0 to
# 90 deg in 15 deg steps and without bedding planes, then draws figs/: the
# failure patterns, the load against time, the strength against the angle.
# usage: ./run.sh [MPI ranks, default 1]   (PYTHON: a python3 with matplotlib)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"
# the figures need numpy and matplotlib: Debian's python3 (the set-up
# installs python3-numpy and python3-matplotlib), or PYTHON=another one
PYTHON=${PYTHON:-/usr/bin/python3}
[ -x "$PYTHON" ] || PYTHON=python3
NP=${1:-1}
source ../launcher.sh
for th in 0 15 30 45 60 75 90; do
  "${MPI[@]}" "$LMP" -in in.s4 -log "log.s4_theta$th" -var theta "$th" > /dev/null
done
"${MPI[@]}" "$LMP" -in in.s4 -log log.s4_noplanes -var theta 0 -var kic_bp 0 \
  -var out s4_noplanes > /dev/null

mkdir -p figs
args=()
for th in 0 15 30 45 60 75 90; do args+=("s4_theta$th.png" "theta = $th deg"); done
args+=("s4_noplanes.png" "no bedding planes")
../sheet.sh figs/s4_failure_patterns.png 2 4 300 300 \
  "S4 Brazilian disc, laminated Longmaxi shale, platens at 1 m/s: damage when the disc is split (theta: bedding to load)" \
  "${args[@]}"
"$PYTHON" s4_plots.py figs > figs/s4_table.md
cat figs/s4_table.md

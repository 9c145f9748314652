#!/bin/bash
# Runs scene S6 (hydraulic fracture towards bedding planes) for six
# fracture-energy ratios of the plane and three stresses across it, writes
# figs/s6_table.md (the outcome of each run) and the figures.
# usage: ./run.sh [MPI ranks, default 1]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"
PYTHON=${PYTHON:-/usr/bin/python3}
[ -x "$PYTHON" ] || PYTHON=python3
NP=${1:-1}
source ../launcher.sh
RATIOS=${RATIOS:-"0.1 0.15 0.2 0.25 0.5 1.0"}
SV=${SV:-"2.0e6 4.0e6 8.0e6"}
rm -f timings_np$NP.txt
mkdir -p figs
for sv in $SV; do
  for r in $RATIOS; do
    out=s6_r${r}_sv${sv}
    "${MPI[@]}" "$LMP" -in in.s6 -log "$out.log" -var out "$out" -var ratio "$r" -var sv "$sv" > /dev/null
    grep "^S6 ratio" "$out.log"
  done
done
"$PYTHON" s6_table.py > figs/s6_table.md
cat figs/s6_table.md
# figures: the damage of each run (a row per stress across the planes), and
# the pressures of the middle stress
"$PYTHON" s6_plot.py --rows "$SV" --ratios "$RATIOS"

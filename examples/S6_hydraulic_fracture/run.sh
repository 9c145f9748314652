#!/bin/bash
# Runs scene S6 (hydraulic fracture towards a bedding plane) for four
# fracture-energy ratios of the plane and three stresses across it, writes
# figs/s6_table.md (the outcome of each run) and the figures.
# usage: ./run.sh [MPI ranks, default 1]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"
PYTHON=${PYTHON:-/usr/bin/python3}
[ -x "$PYTHON" ] || PYTHON=python3
NP=${1:-1}
source ../launcher.sh
RATIOS=${RATIOS:-"0.1 0.25 0.5 1.0"}
SV=${SV:-"2.0e6 4.0e6 8.0e6"}
rm -f timings_np$NP.txt
mkdir -p figs
table=figs/s6_table.md
{
  echo "| G_plane / G_rock | s_v (MPa) | outcome | cracked above the plane | along it | peak pressure (MPa) | wall time (s) |"
  echo "|---|---|---|---|---|---|---|"
} > $table
for sv in $SV; do
  for r in $RATIOS; do
    out=s6_r${r}_sv${sv}
    t0=$(date +%s.%N)
    "${MPI[@]}" "$LMP" -in in.s6 -log "$out.log" -var out "$out" -var ratio "$r" -var sv "$sv" > /dev/null
    t=$(printf "%.0f" "$(echo "$(date +%s.%N) - $t0" | bc)")
    line=$(grep "^S6 ratio" "$out.log")
    outcome=$(echo "$line" | sed 's/.*: \([a-z]*\) (.*/\1/')
    above=$(echo "$line" | sed 's/.*above the plane \([0-9]*\),.*/\1/')
    along=$(echo "$line" | sed 's/.*along it \([0-9]*\),.*/\1/')
    peak=$(awk '/f_frac\[1\]/ {on=1; next} on && NF==7 && $1 ~ /^[0-9]+$/ {if ($3>p) p=$3} END {printf "%.2f", p/1e6}' "$out.log")
    echo "| $r | $(echo "$sv / 1e6" | bc -l | xargs printf "%.0f") | $outcome | $above | $along | $peak | $t |" >> $table
  done
done
cat $table
# figures: the damage of each ratio at the middle stress, and the pressures
mid=$(echo $SV | awk '{print $2}')
prefixes=()
for r in $RATIOS; do prefixes+=("s6_r${r}_sv${mid:-4.0e6}"); done
"$PYTHON" s6_plot.py "${prefixes[@]}"

#!/bin/bash
# Assemble PNG panels into one sheet with gnuplot (pngcairo).
# usage: sheet.sh OUT.png ROWS COLS PANEL_W PANEL_H "TITLE" file1 label1 file2 label2 ...
set -euo pipefail
out=$1 rows=$2 cols=$3 pw=$4 ph=$5 title=$6
shift 6
gp=$(mktemp)
{
  echo "set terminal pngcairo size $((cols * pw)),$((rows * ph + 80)) font 'Sans,11'"
  echo "set output '$out'"
  top=$(awk -v r="$rows" -v h="$ph" 'BEGIN { printf "%.4f", 1 - 80 / (r * h + 80) }')
  echo "set multiplot layout $rows,$cols margins 0.01,0.99,0.01,$top spacing 0.01,0.05 title \"$title\" noenhanced"
  echo "unset border; unset tics; unset key; set size ratio -1"
  while [ $# -ge 2 ]; do
    if [ -f "$1" ]; then
      echo "set title \"$2\" noenhanced"
      echo "plot '$1' binary filetype=png with rgbimage"
    else
      echo "set title \"$2 (missing)\" noenhanced"
      echo "plot [0:1][0:1] NaN"
    fi
    shift 2
  done
  echo "unset multiplot"
} > "$gp"
gnuplot "$gp"
rm -f "$gp"

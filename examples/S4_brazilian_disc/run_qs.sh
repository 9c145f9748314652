#!/bin/bash
# S4 quasi-statically (fix peri/shale/adr) against the dynamic runs at
# 1 m/s: theta 0 and 90, brittle and softening law, and the rate checks
# (the relaxation's platen speed 4 x slower; the dynamic run at 0.25 m/s);
# prints the markdown table of README.md's "Quasi-static" section.
# usage: ./run_qs.sh   (about 6 minutes here, one core)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"
LMP=${LMP:-../../build/lmp}
export OMP_NUM_THREADS=1
OUT=${OUT:-qs_runs}
mkdir -p "$OUT"
run() {    # name, then -var pairs
  local name=$1
  shift
  local t0=$(date +%s.%N)
  "$LMP" -in in.s4 -var images 0 -var out "$OUT/$name" -log "$OUT/log.$name" -echo none \
    -screen none "$@"
  echo "$name $(echo "$(date +%s.%N) - $t0" | bc)" >> "$OUT/timings.txt"
}
rm -f "$OUT/timings.txt"
for th in 0 90; do
  for soft in 0 1; do
    run dyn_t${th}_s${soft} -var theta $th -var soft $soft
    run qs_t${th}_s${soft} -var theta $th -var soft $soft -var adr 1
  done
done
run qs_t90_s0_slow -var theta 90 -var adr 1 -var vqs 0.005
run dyn_t90_s0_slow -var theta 90 -var v 0.25 -var tend 1000e-6
peak() { awk 'NR > 1 && $3 > m {m = $3; t = $1} END {printf "%.2f | %.0f", m / 1e6, t * 1e6}' "$OUT/$1_load.dat"; }
wall() { awk -v n="$1" '$1 == n {printf "%.0f", $2}' "$OUT/timings.txt"; }
echo "| theta (deg) | law | dynamic: peak (MPa) | at (us) | wall (s) | quasi-static: peak (MPa) | at (us of the 1 m/s run's platen travel) | wall (s) |"
echo "|---|---|---|---|---|---|---|---|"
for th in 0 90; do
  for soft in 0 1; do
    law=brittle
    [ $soft = 1 ] && law=softening
    echo "| $th | $law | $(peak dyn_t${th}_s${soft}) | $(wall dyn_t${th}_s${soft}) | $(peak qs_t${th}_s${soft}) | $(wall qs_t${th}_s${soft}) |"
  done
done
echo "| 90 | brittle, platens 4 x slower | $(peak dyn_t90_s0_slow) (0.25 m/s) | $(wall dyn_t90_s0_slow) | $(peak qs_t90_s0_slow) (vqs 0.005 m/s) | $(wall qs_t90_s0_slow) |"

#!/bin/bash
# The softening law's peak-stress table of docs/verification.md (section
# 10): m = 3, 4, 5 at dx = 0.5 mm, strengths 5, 10, 20 MPa and the brittle
# law; prints a markdown table with the wall time of each run.
# usage: docs/verification/softening/run.sh   (about a minute here)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"
LMP=${LMP:-../../../build/lmp}
export OMP_NUM_THREADS=1
echo "| m | delta (mm) | strength (MPa) | quasi-static peak (MPa) | peak / strength | E sc (MPa) | wall (s) |"
echo "|---|---|---|---|---|---|---|"
for m in 3 4 5; do
  for st in 5e6 10e6 20e6 0; do
    n=12000
    [ "$st" = 5e6 ] && n=4000
    [ "$st" = 0 ] && n=14000
    t0=$(date +%s.%N)
    out=$("$LMP" -in in.peak -log none -echo none -var m $m -var st $st -var nsteps $n)
    t=$(echo "$(date +%s.%N) - $t0" | bc)
    # E sc from the log's brittle stretch of type 1
    sc=$(echo "$out" | awk '/type 1 material/{for(i=1;i<=NF;i++) if($i=="s0") {gsub(",","",$(i+2)); print $(i+2)}}')
    echo "$out" | awk -v m=$m -v st=$st -v sc="$sc" -v t="$t" '
      $1 ~ /^[0-9]+$/ && NF == 6 { if ($4 == 0 && $5 < 1e-4 * $6 && $3 > pk) pk = $3 }
      END { esc = 8.58e9 * sc
            ref = (st > 0) ? st : esc
            printf "| %s | %.2f | %s | %.3f | %.4f | %.2f | %.1f |\n", m, m * 0.5, (st > 0) ? st / 1e6 : "brittle", pk / 1e6, pk / ref, esc / 1e6, t }'
  done
done

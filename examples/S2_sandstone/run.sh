#!/bin/bash
# Runs scene S2 (paper Fig. 11) at sigma0 = 10, 20 and 30 MPa and assembles figs/.
# usage: ./run.sh [MPI ranks, default 1]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"
NP=${1:-1}
source ../launcher.sh
rm -f timings_np$NP.txt
for s in 10e6 20e6 30e6; do
  t0=$(date +%s.%N)
  "${MPI[@]}" "$LMP" -in in.s2 -log "log.s2_load$s" -var load $s | grep -E "S2 done|CHECK"
  printf "s2_load%s %.1f\n" "$s" "$(echo "$(date +%s.%N) - $t0" | bc)" >> timings_np$NP.txt
done
mkdir -p figs
../sheet.sh figs/fig11_s2_sandstone.png 2 3 250 500 \
  "S2 sandstone, 45 deg flaw, step compression: damage at 50 and 100 us" \
  s2_load10e6_half.png "10 MPa, 50 us" s2_load20e6_half.png "20 MPa, 50 us" s2_load30e6_half.png "30 MPa, 50 us" \
  s2_load10e6_end.png "10 MPa, 100 us" s2_load20e6_end.png "20 MPa, 100 us" s2_load30e6_end.png "30 MPa, 100 us"
cat timings_np$NP.txt

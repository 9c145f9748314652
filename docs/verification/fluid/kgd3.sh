#!/bin/bash
# the rate runs again, logging the pressure averaged over each 50-step interval (in.kgd)
cd "$(dirname "${BASH_SOURCE[0]}")"
LMP=${LMP:-../../../build/lmp}
for run in "8 6e-4 0.5e-3 4e8" "8 3e-4 0.5e-3 4e8" "8 1.5e-4 0.5e-3 4e8" "16 6e-4 0.5e-3 4e8" "16 3e-4 0.5e-3 4e8" "16 1.5e-4 0.5e-3 4e8" "16 3e-4 0.5e-3 1e8" "32 6e-4 0.25e-3 4e8" "32 3e-4 0.25e-3 4e8"; do
  set -- $run; na=$1; Q=$2; dx=$3; g=$4; tag=na${na}_dx${dx}_Q${Q}_g${g}
  /usr/bin/time -f "%e" -o logs/time_kgd_$tag $LMP -in in.kgd -var na $na -var Q $Q -var dx $dx -var gamma $g -var tag $tag -log logs/kgd_$tag.log -screen none
  echo "$tag wall $(cat logs/time_kgd_$tag) $(grep 'KGD setup' logs/kgd_$tag.log | tail -1)" | tee -a kgd3.txt
done

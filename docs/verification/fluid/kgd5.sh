#!/bin/bash
# dx = 0.25 mm at the slower rate
cd "$(dirname "${BASH_SOURCE[0]}")"
LMP=${LMP:-../../../build/lmp}
for run in "32 1.5e-4 0.25e-3 4e8 50"; do
  set -- $run; na=$1; Q=$2; dx=$3; g=$4; nout=$5; tag=na${na}_dx${dx}_Q${Q}_g${g}
  /usr/bin/time -f "%e" -o logs/time_kgd_$tag $LMP -in in.kgd -var na $na -var Q $Q -var dx $dx -var gamma $g -var nout $nout -var tag $tag -log logs/kgd_$tag.log -screen none
  echo "$tag wall $(cat logs/time_kgd_$tag) $(grep 'KGD setup' logs/kgd_$tag.log | tail -1)" | tee -a kgd3.txt
done

#!/bin/bash
# every step logged (na = 16, Q = 3e-4); lighter damping; slower injection
cd "$(dirname "${BASH_SOURCE[0]}")"
LMP=${LMP:-../../../build/lmp}
for run in "16 3e-4 0.5e-3 4e8 1 _every" "16 3e-4 0.5e-3 2.5e7 50 " "16 7.5e-5 0.5e-3 4e8 50 "; do
  set -- $run; na=$1; Q=$2; dx=$3; g=$4; nout=$5; tag=na${na}_dx${dx}_Q${Q}_g${g}$6
  /usr/bin/time -f "%e" -o logs/time_kgd_$tag $LMP -in in.kgd -var na $na -var Q $Q -var dx $dx -var gamma $g -var nout $nout -var tag $tag -log logs/kgd_$tag.log -screen none
  echo "$tag wall $(cat logs/time_kgd_$tag) $(grep 'KGD setup' logs/kgd_$tag.log | tail -1)" | tee -a kgd3.txt
done

#!/bin/bash
# the same table with the notch ends moved by -+1e-4 dx (bonds through the ends excluded / included)
cd "$(dirname "${BASH_SOURCE[0]}")"
LMP=${LMP:-../../../build/lmp}
for tip in -1e-4 1e-4; do
for m in 3 4 5; do
  for r in 3 4 6 8; do
    na=$((r*m))
    log=logs/sneddon_m${m}_na${na}_tip${tip}.log
    /usr/bin/time -f "%e" -o logs/time_m${m}_na${na}_tip${tip} $LMP -in in.sneddon -var m $m -var na $na -var tip $tip -log $log -screen none
    t=$(cat logs/time_m${m}_na${na}_tip${tip})
    s=$(grep '^SNEDDON' $log | tail -1)
    it=$(grep 'Iterations, force evaluations' $log | awk '{print $5}')
    nat=$(grep 'Created .* atoms' $log | head -1 | awk '{print $2}')
    nb=$(grep -o '[0-9]* created broken' $log | awk '{print $1}')
    echo "$tip $m $r $na $nat $it $t $nb | $s" | tee -a conv2.txt
  done
done
done
# checks: minimizer tolerance and plate height (m = 4, na = 16, ends excluded)
for extra in "etol 1e-16" "hf 4"; do
  set -- $extra
  log=logs/sneddon_m4_na16_check_$1.log
  /usr/bin/time -f "%e" -o logs/time_check_$1 $LMP -in in.sneddon -var m 4 -var na 16 -var tip -1e-4 -var $1 $2 -log $log -screen none
  echo "check $extra $(cat logs/time_check_$1) $(grep 'Iterations, force' $log) | $(grep '^SNEDDON' $log | tail -1)" | tee -a conv2.txt
done

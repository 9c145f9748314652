#!/bin/bash
# static Sneddon/Koiter convergence table: one serial run at a time
cd "$(dirname "${BASH_SOURCE[0]}")"
LMP=${LMP:-../../../build/lmp}
out=conv.txt
for m in 3 4 5; do
  for r in 3 4 6 8; do
    na=$((r*m))
    log=logs/sneddon_m${m}_na${na}.log
    /usr/bin/time -f "%e" -o logs/time_m${m}_na${na} $LMP -in in.sneddon -var m $m -var na $na -log $log -screen none
    t=$(cat logs/time_m${m}_na${na})
    s=$(grep '^SNEDDON' $log | tail -1)
    it=$(grep 'Iterations, force evaluations' $log | awk '{print $5}')
    nat=$(grep 'Created .* atoms' $log | head -1 | awk '{print $2}')
    echo "$m $r $na $nat $it $t | $s" | tee -a $out
  done
done

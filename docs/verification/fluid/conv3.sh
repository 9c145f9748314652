#!/bin/bash
# the runs of conv2.sh that met the binary while it was being relinked
cd "$(dirname "${BASH_SOURCE[0]}")"
LMP=${LMP:-../../../build/lmp}
tip=-1e-4
for mn in "3 8 24" "4 3 12" "4 4 16" "4 6 24"; do
    set -- $mn; m=$1; r=$2; na=$3
    log=logs/sneddon_m${m}_na${na}_tip${tip}.log
    /usr/bin/time -f "%e" -o logs/time_m${m}_na${na}_tip${tip} $LMP -in in.sneddon -var m $m -var na $na -var tip $tip -log $log -screen none
    t=$(cat logs/time_m${m}_na${na}_tip${tip})
    s=$(grep '^SNEDDON' $log | tail -1)
    it=$(grep 'Iterations, force evaluations' $log | awk '{print $5}')
    nat=$(grep 'Created .* atoms' $log | head -1 | awk '{print $2}')
    nb=$(grep -o '[0-9]* created broken' $log | awk '{print $1}')
    echo "$tip $m $r $na $nat $it $t $nb | $s" | tee -a conv2.txt
done

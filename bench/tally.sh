#!/bin/bash
# The cost of steps that tally energy and virial (thermo output, computes of
# pe or pressure): the slab deck printing thermo every 10 steps against
# every STEPS (plain), with the tally on the vectorised rows (the default)
# and on the exact loop (pair_style ... tally exact), interleaved; median
# time per step and the medians of the paired ratios.
# usage: tally.sh [LMP] [REPS=5] [STEPS=300]
set -euo pipefail
export OMPI_MCA_ess_singleton_isolated=${OMPI_MCA_ess_singleton_isolated:-1}
LMP=$(realpath "${1:-../build/lmp}")
cd "$(dirname "${BASH_SOURCE[0]}")"
REPS=${2:-5}
STEPS=${3:-300}
out=$(mktemp -d)
export PYTHONPATH="$PWD${PYTHONPATH:+:$PYTHONPATH}" PYTHONDONTWRITEBYTECODE=1
for rep in $(seq 1 "$REPS"); do
  OMP_NUM_THREADS=1 "$LMP" -in in.slab -log "$out/p.$rep" -screen none -var steps "$STEPS"
  OMP_NUM_THREADS=1 "$LMP" -in in.slab -log "$out/r.$rep" -screen none -var steps "$STEPS" \
    -var eevery 10
  OMP_NUM_THREADS=1 "$LMP" -in in.slab -log "$out/e.$rep" -screen none -var steps "$STEPS" \
    -var eevery 10 -var tally exact
done
python3 -c "
import benchlog
benchlog.paired_table('$out', $REPS, [('p', 'thermo every $STEPS steps (plain)'), ('r', 'thermo every 10, tally on the rows'), ('e', 'thermo every 10, tally exact')],
                      'in.slab, $STEPS steps, $REPS interleaved repetitions (medians): the cost of steps that tally')
"
rm -rf "$out"

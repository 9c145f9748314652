#!/bin/bash
# The cost of the softening law: the slab deck (intact, no bond near its
# onset) with the brittle law on the bond blocks (the default), the brittle
# law on the bond rows (blocks no) and the softening law (which takes the
# rows: the blocks stand aside), interleaved; median time per step of each
# and the medians of the paired ratios. usage: softening.sh [LMP] [REPS=5] [STEPS=200]
set -euo pipefail
export OMPI_MCA_ess_singleton_isolated=${OMPI_MCA_ess_singleton_isolated:-1}
LMP=$(realpath "${1:-../build/lmp}")
cd "$(dirname "${BASH_SOURCE[0]}")"
REPS=${2:-5}
STEPS=${3:-200}
out=$(mktemp -d)
export PYTHONPATH="$PWD${PYTHONPATH:+:$PYTHONPATH}" PYTHONDONTWRITEBYTECODE=1
for rep in $(seq 1 "$REPS"); do
  OMP_NUM_THREADS=1 "$LMP" -in in.slab -log "$out/b.$rep" -screen none -var steps "$STEPS"
  OMP_NUM_THREADS=1 "$LMP" -in in.slab -log "$out/r.$rep" -screen none -var steps "$STEPS" \
    -var blocks no
  OMP_NUM_THREADS=1 "$LMP" -in in.slab -log "$out/s.$rep" -screen none -var steps "$STEPS" \
    -var strength 1.0e7
done
python3 -c "
import benchlog
benchlog.paired_table('$out', $REPS, [('b', 'brittle, bond blocks'), ('r', 'brittle, bond rows'), ('s', 'softening (rows)')],
                      'in.slab, $STEPS steps, $REPS interleaved repetitions (medians): the cost of the softening law')
"
rm -rf "$out"

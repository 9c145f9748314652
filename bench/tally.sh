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
for rep in $(seq 1 "$REPS"); do
  OMP_NUM_THREADS=1 "$LMP" -in in.slab -log "$out/p.$rep" -screen none -var steps "$STEPS"
  OMP_NUM_THREADS=1 "$LMP" -in in.slab -log "$out/r.$rep" -screen none -var steps "$STEPS" \
    -var eevery 10
  OMP_NUM_THREADS=1 "$LMP" -in in.slab -log "$out/e.$rep" -screen none -var steps "$STEPS" \
    -var eevery 10 -var tally exact
done
python3 - "$out" "$REPS" "$STEPS" <<'PY'
import statistics, sys
out, reps, steps = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
def loop(f):
    t = None
    for line in open(f):
        if line.startswith("Loop time of"): t = float(line.split()[3])
    return t
p = [loop(f"{out}/p.{r}") for r in range(1, reps + 1)]
rw = [loop(f"{out}/r.{r}") for r in range(1, reps + 1)]
e = [loop(f"{out}/e.{r}") for r in range(1, reps + 1)]
ms = lambda v: 1e3 * statistics.median(v) / steps
print(f"slab (16000 particles, 3d), {steps} steps, {reps} interleaved repetitions, ms per step (median):")
print(f"  thermo every {steps} steps (plain)        {ms(p):.3f}")
print(f"  thermo every 10, tally on the rows     {ms(rw):.3f}")
print(f"  thermo every 10, tally exact           {ms(e):.3f}")
print(f"  rows tally / plain   {statistics.median([x / y for x, y in zip(rw, p)]):.3f}")
print(f"  exact tally / plain  {statistics.median([x / y for x, y in zip(e, p)]):.3f}")
PY
rm -rf "$out"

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
loop() { awk '/^Loop time of/ {t = $4} END {print t}' "$1"; }
for rep in $(seq 1 "$REPS"); do
  OMP_NUM_THREADS=1 "$LMP" -in in.slab -log "$out/b.$rep" -screen none -var steps "$STEPS"
  OMP_NUM_THREADS=1 "$LMP" -in in.slab -log "$out/r.$rep" -screen none -var steps "$STEPS" \
    -var blocks no
  OMP_NUM_THREADS=1 "$LMP" -in in.slab -log "$out/s.$rep" -screen none -var steps "$STEPS" \
    -var strength 1.0e7
done
python3 - "$out" "$REPS" "$STEPS" <<'PY'
import statistics, sys
out, reps, steps = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
def loop(f):
    t = None
    for line in open(f):
        if line.startswith("Loop time of"): t = float(line.split()[3])
    return t
b = [loop(f"{out}/b.{r}") for r in range(1, reps + 1)]
rw = [loop(f"{out}/r.{r}") for r in range(1, reps + 1)]
s = [loop(f"{out}/s.{r}") for r in range(1, reps + 1)]
ms = lambda v: 1e3 * statistics.median(v) / steps
print(f"slab (16000 particles, 3d), {reps} interleaved repetitions, ms per step (median):")
print(f"  brittle, bond blocks      {ms(b):.3f}")
print(f"  brittle, bond rows        {ms(rw):.3f}")
print(f"  softening (rows)          {ms(s):.3f}")
print(f"  softening / brittle blocks  {statistics.median([x / y for x, y in zip(s, b)]):.3f}")
print(f"  softening / brittle rows    {statistics.median([x / y for x, y in zip(s, rw)]):.3f}")
PY
rm -rf "$out"

#!/bin/bash
# Two builds of lmp side by side (e.g. the previous version's, kept in
# another build folder, against this one), interleaved in one invocation:
# the slab deck (intact bonds) and scene S3 (20 us, cracking), serial and on
# 2 MPI ranks. Prints each build's median time per step and the median of
# the paired per-repetition ratios B/A.
# usage: compare.sh LMP_A LMP_B [REPS=5] [STEPS=300]
set -euo pipefail
# (serial runs without Open MPI's singleton helper daemon, as examples/launcher.sh)
export OMPI_MCA_ess_singleton_isolated=${OMPI_MCA_ess_singleton_isolated:-1}
A=$(realpath "$1")
B=$(realpath "$2")
cd "$(dirname "${BASH_SOURCE[0]}")"
REPS=${3:-5}
STEPS=${4:-300}
MPIRUN=(mpirun --oversubscribe)
[ "$(id -u)" = 0 ] && MPIRUN+=(--allow-run-as-root)
out=$(mktemp -d)
export PYTHONPATH="$PWD${PYTHONPATH:+:$PYTHONPATH}" PYTHONDONTWRITEBYTECODE=1

run_case() {    # name build log
  local name=$1 lmp=$2 log=$3
  case $name in
    slab1) OMP_NUM_THREADS=1 "$lmp" -in in.slab -log "$log" -screen none -var steps "$STEPS" ;;
    slab2) OMP_NUM_THREADS=1 "${MPIRUN[@]}" -np 2 "$lmp" -in in.slab -log "$log" -screen none \
             -var steps "$STEPS" ;;
    s3_1) (cd ../examples/S3_two_ply && OMP_NUM_THREADS=1 "$lmp" -in in.s3 -log "$log" \
             -screen none -var tend 20e-6 -var images 0 -var out "$out/o") ;;
    s3_2) (cd ../examples/S3_two_ply && OMP_NUM_THREADS=1 "${MPIRUN[@]}" -np 2 "$lmp" -in in.s3 \
             -log "$log" -screen none -var tend 20e-6 -var images 0 -var out "$out/o") ;;
  esac
}

cases="slab1 slab2 s3_1 s3_2"
for rep in $(seq 1 "$REPS"); do
  for c in $cases; do
    run_case "$c" "$A" "$out/$c.A.$rep"
    run_case "$c" "$B" "$out/$c.B.$rep"
  done
done

python3 - "$out" "$REPS" "$A" "$B" $cases <<'PY'
import statistics, sys
from benchlog import per_step, ms
out, reps, a, b = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4]
print('A = %s\nB = %s\n%d repetitions, interleaved; ms per step: median [min, max]' % (a, b, reps))
names = {'slab1': 'slab, serial', 'slab2': 'slab, 2 ranks', 's3_1': 'S3 20 us, serial',
         's3_2': 'S3 20 us, 2 ranks'}
for c in sys.argv[5:]:
    ta = [per_step('%s/%s.A.%d' % (out, c, r))[0] for r in range(1, reps + 1)]
    tb = [per_step('%s/%s.B.%d' % (out, c, r))[0] for r in range(1, reps + 1)]
    ratio = statistics.median([y / x for x, y in zip(ta, tb)])
    print('%-18s A %-22s B %-22s B/A %.3f' % (names[c], ms(ta), ms(tb), ratio))
PY
rm -rf "$out"

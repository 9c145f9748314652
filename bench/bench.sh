#!/bin/bash
# Side-by-side benchmark of pair_style peri/shale against the PERI package's
# peri/pmb (and peri/pmb/omp) on the same 3d lattice, horizon and partner
# count, in one invocation, alternating, REPS repetitions each; serial,
# 2 MPI ranks, 2 OpenMP threads. Prints medians with min and max.
# usage: bench.sh [REPS=5] [STEPS=300] [HF=2.25]
# PARTS=slab,weak,s3,callgrind,balance (the default: all) picks the parts to run.
set -euo pipefail
# (serial runs without Open MPI's singleton helper daemon, as examples/launcher.sh)
export OMPI_MCA_ess_singleton_isolated=${OMPI_MCA_ess_singleton_isolated:-1}
cd "$(dirname "${BASH_SOURCE[0]}")"
REPS=${1:-5}
STEPS=${2:-300}
HF=${3:-2.25}
LMP=${LMP:-../build/lmp}
MPIRUN=(mpirun --oversubscribe)
[ "$(id -u)" = 0 ] && MPIRUN+=(--allow-run-as-root)
PARTS=${PARTS:-slab,weak,s3,callgrind,balance}
for p in ${PARTS//,/ }; do
  case $p in
    slab | weak | s3 | callgrind | balance) ;;
    *)
      echo "bench.sh: unknown part '$p' in PARTS (expected slab, weak, s3, callgrind, balance)" >&2
      exit 2
      ;;
  esac
done
part() { [[ ",$PARTS," == *",$1,"* ]]; }
export PYTHONPATH="$PWD${PYTHONPATH:+:$PYTHONPATH}" PYTHONDONTWRITEBYTECODE=1
out=$(mktemp -d)

# name | launcher | lmp args
configs=(
  "pmb serial||-var style pmb"
  "shale serial||-var style shale"
  "pmb serial, 1 mm skin||-var style pmb -var skin 2"
  "shale serial, 1 mm skin||-var style shale -var skin 2"
  "shale+contact serial||-var style shale -var contact yes"
  "shale serial, energy+virial every step||-var style shale -var eevery 1"
  "pmb 2 ranks|${MPIRUN[*]} -np 2|-var style pmb"
  "shale 2 ranks|${MPIRUN[*]} -np 2|-var style shale"
  "pmb/omp 2 threads|OMP2|-var style pmb -sf omp -pk omp 2"
  "shale/omp 2 threads|OMP2|-var style shale -sf omp -pk omp 2"
)
if part slab; then
for rep in $(seq 1 "$REPS"); do
  for k in "${!configs[@]}"; do
    IFS='|' read -r name launch args <<< "${configs[$k]}"
    log="$out/log.$k.$rep"
    if [ "$launch" = OMP2 ]; then
      OMP_NUM_THREADS=2 $LMP -in in.slab -log "$log" -screen none -var steps "$STEPS" -var hf "$HF" $args
    else
      OMP_NUM_THREADS=1 $launch $LMP -in in.slab -log "$log" -screen none -var steps "$STEPS" -var hf "$HF" $args
    fi
  done
done

python3 - "$out" "$REPS" "$STEPS" "$HF" "${configs[@]}" <<'PY'
import re, statistics, sys
from benchlog import per_step
out, reps, steps, hf = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4]
configs = sys.argv[5:]
def parse(path):
    text = open(path).read()
    t, atoms = per_step(path)
    m = re.search(r'per particle: mean ([0-9.]+)', text)
    partners = float(m.group(1)) if m else None
    mem = re.findall(r'Per MPI rank memory allocation \(min/avg/max\) = [0-9.]+ \| ([0-9.]+)', text)
    b = re.search(r'bond lists: ([0-9.eE+-]+) MB on all ranks, ([0-9.]+) bytes per entry', text)
    global bond_bytes
    if b and bond_bytes is None: bond_bytes = (float(b.group(1)), float(b.group(2)))
    return t, atoms, partners, float(mem[-1]) if mem else None
bond_bytes = None
rows = []
partners = None
for k, c in enumerate(configs):
    name = c.split('|')[0]
    vals = [parse('%s/log.%d.%d' % (out, k, r)) for r in range(1, reps + 1)]
    times = [v[0] for v in vals]
    atoms = vals[0][1]
    if vals[0][2]: partners = vals[0][2]
    rows.append((name, statistics.median(times), min(times), max(times), atoms, vals[0][3]))
print('lattice: simple cubic, %d particles, horizon %s spacings, %s partners per particle (mean), %d steps, %d repetitions' % (rows[0][4], hf, partners, steps, reps))
print()
print('| run | time per step (ms), median [min, max] | ns per partner per particle per step | speed-up vs peri/pmb serial | memory per rank (MB) |')
print('|---|---|---|---|---|')
base = rows[0][1]
for name, med, lo, hi, atoms, mem in rows:
    ns = med / (atoms * partners) * 1e9
    print('| %s | %.2f [%.2f, %.2f] | %.2f | %.2f | %s |' % (name, med * 1e3, lo * 1e3, hi * 1e3, ns, base / med, mem))
if bond_bytes:
    print()
    print('peri/shale bond lists (serial): %.3g MB, %.1f bytes per partner entry' % bond_bytes)
PY
fi
rm -rf "$out"

# weak scaling: the slab on 1 rank against a slab twice as long in x on 2
# ranks (the same particles per rank); ideal: the same time per step
if part weak; then
echo
echo "Weak scaling, peri/shale: 40 x 40 x 10 cells on 1 rank, 80 x 40 x 10 on 2 ranks; median [min, max] of $REPS"
wk=$(mktemp -d)
for rep in $(seq 1 "$REPS"); do
  OMP_NUM_THREADS=1 $LMP -in in.slab -log "$wk/one.$rep" -screen none -var steps "$STEPS" -var hf "$HF" -var style shale
  OMP_NUM_THREADS=1 "${MPIRUN[@]}" -np 2 $LMP -in in.slab -log "$wk/two.$rep" -screen none -var steps "$STEPS" -var hf "$HF" -var style shale -var nx 80
done
python3 - "$wk" "$REPS" <<'PY'
import statistics, sys
from benchlog import per_step, ms
d, reps = sys.argv[1], int(sys.argv[2])
print('| run | particles | time per step (ms), median [min, max] | efficiency (1-rank time / this) |')
print('|---|---|---|---|')
med = {}
for k, name in (('one', '1 rank'), ('two', '2 ranks')):
    v = [per_step('%s/%s.%d' % (d, k, r)) for r in range(1, reps + 1)]
    t = [x[0] for x in v]
    med[k] = statistics.median(t)
    print('| %s | %d | %s | %.2f |' % (name, v[0][1], ms(t), med['one'] / med[k]))
PY
rm -rf "$wk"
fi

# the paper's 2d scene S3 (45 000 particles, beta = 30 deg, the first 20 us)
if part s3; then
echo
echo "S3 two-ply scene, 45 000 particles, contact on, 20 us; median [min, max] of $REPS"
s3=$(mktemp -d)
for rep in $(seq 1 "$REPS"); do
  (cd ../examples/S3_two_ply &&
    OMP_NUM_THREADS=1 "../$LMP" -in in.s3 -log "$s3/ser.$rep" -screen none -var tend 20e-6 -var images 0 -var out "$s3/o" &&
    OMP_NUM_THREADS=1 "${MPIRUN[@]}" -np 2 "../$LMP" -in in.s3 -log "$s3/mpi.$rep" -screen none -var tend 20e-6 -var images 0 -var out "$s3/o" &&
    OMP_NUM_THREADS=2 "../$LMP" -in in.s3 -log "$s3/omp.$rep" -screen none -var tend 20e-6 -var images 0 -var out "$s3/o" -sf omp -pk omp 2)
done
python3 - "$s3" "$REPS" <<'PY'
import statistics, sys
from benchlog import per_step, ms
d, reps = sys.argv[1], int(sys.argv[2])
med, runs = {}, {}
print('| run | time per step (ms), median [min, max] | speed-up vs serial (ratio of medians) | speed-up, median [min, max] of the repetitions (each against the serial run just before it) |')
print('|---|---|---|---|')
for k, name in (('ser', 'peri/shale serial'), ('mpi', 'peri/shale 2 ranks'), ('omp', 'peri/shale/omp 2 threads')):
    v = [per_step('%s/%s.%d' % (d, k, r))[0] for r in range(1, reps + 1)]
    runs[k] = v
    med[k] = statistics.median(v)
    paired = [a / b for a, b in zip(runs['ser'], v)]
    print('| %s | %s | %.2f | %.2f [%.2f, %.2f] |' % (
        name, ms(v), med['ser'] / med[k], statistics.median(paired), min(paired), max(paired)))
PY
rm -rf "$s3"
fi

# instruction counts (valgrind callgrind): repeatable whatever else the
# machine runs; the ratio of the pair's work at equal work per step
if part callgrind && command -v valgrind > /dev/null; then
  echo
  echo "Instructions in the time steps (callgrind, Verlet::run only, serial, 20 x 20 x 10 cells, 20 steps)"
  cg=$(mktemp -d)
  for style in pmb shale; do
    OMP_NUM_THREADS=1 valgrind --tool=callgrind --callgrind-out-file="$cg/cg.$style" \
      --toggle-collect='LAMMPS_NS::Verlet::run*' \
      $LMP -in in.slab -log none -screen none -var style $style -var n 20 -var steps 20 \
      -var hf "$HF" > /dev/null 2>&1
  done
  python3 - "$cg" <<'PY'
import re, sys
d = sys.argv[1]
def total(path):
    # inclusive count of Verlet::run (the time steps, without set-up)
    text = open(path).read()
    m = re.search(r'^summary: (\d+)', text, re.M) or re.search(r'^totals: (\d+)', text, re.M)
    return int(m.group(1))
a, b = total(d + '/cg.pmb'), total(d + '/cg.shale')
print('| style | instructions in 20 steps | ratio to peri/pmb |')
print('|---|---|---|')
print('| peri/pmb | %d | 1.00 |' % a)
print('| peri/shale | %d | %.2f |' % (b, b / a))
PY
  rm -rf "$cg"
fi

# work balance on 2 ranks, independent of the machine's load: instructions
# in the pair compute during the first 3 us (27 steps) of S3, serial and
# per rank
if part balance && command -v valgrind > /dev/null && command -v callgrind_annotate > /dev/null; then
  echo
  echo "Work balance, S3 first 3 us (callgrind, Verlet::run only): instructions in the pair compute"
  cg=$(mktemp -d)
  (cd ../examples/S3_two_ply &&
    OMP_NUM_THREADS=1 valgrind --tool=callgrind --callgrind-out-file="$cg/ser" \
      --toggle-collect='LAMMPS_NS::Verlet::run*' "../$LMP" -in in.s3 -log none -screen none \
      -var tend 3e-6 -var images 0 -var out "$cg/o" > /dev/null 2>&1 &&
    OMP_NUM_THREADS=1 "${MPIRUN[@]}" -np 2 valgrind --tool=callgrind --callgrind-out-file="$cg/mpi.%p" \
      --toggle-collect='LAMMPS_NS::Verlet::run*' "../$LMP" -in in.s3 -log none -screen none \
      -var tend 3e-6 -var images 0 -var out "$cg/o" > /dev/null 2>&1)
  python3 - "$cg" <<'PY'
import glob, re, subprocess, sys
d = sys.argv[1]
def pair(path):
    text = subprocess.run(['callgrind_annotate', path], capture_output=True, text=True).stdout
    m = re.search(r'^\s*([0-9,]+) \([ 0-9.]+%\)\s+\S*PairPeriShale::compute', text, re.M)
    return int(m.group(1).replace(',', ''))
ser = pair(d + '/ser')
ranks = [pair(p) for p in sorted(glob.glob(d + '/mpi.*'))]
print('| run | instructions | serial / this |')
print('|---|---|---|')
print('| serial | %d | 1.00 |' % ser)
for k, n in enumerate(ranks):
    print('| 2 ranks, rank %d | %d | %.3f |' % (k, n, ser / n))
PY
  rm -rf "$cg"
fi

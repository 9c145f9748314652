#!/bin/bash
# 2 OpenMP threads (peri/shale/omp) against 2 MPI ranks at equal core count,
# interleaved pair by pair in one invocation: the paper's scene S3 (120 us,
# the directional time step, no pictures) and the 3d slab (in.slab, 300
# steps). Prints, per scene, the median loop times, the medians of the
# paired ratios threads / ranks with their min and max, for the loop time
# and the wall time (the process from start to end: start-up and set-up
# included), and the ratio of the fastest loop times of each (on a machine
# whose load slows some runs, the least disturbed ones).
# usage: threads.sh [LMP=build/lmp] [REPS=8]
#   SCENES="s3 slab" (the default) to choose
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
ROOT=$(pwd)
LMP=$(realpath "${1:-build/lmp}")
REPS=${2:-8}
SCENES=${SCENES:-s3 slab}
export OMPI_MCA_ess_singleton_isolated=${OMPI_MCA_ess_singleton_isolated:-1}
export LAMMPS_POTENTIALS=${LAMMPS_POTENTIALS:-$ROOT/potentials}
# (both on Open MPI's ob1 layer, the threads' process a singleton without
# probing for UCX, the ranks with --mca pml ob1: the same start-up path)
export OMPI_MCA_pml=${OMPI_MCA_pml:-ob1}
MPIRUN=(mpirun -np 2 --mca pml ob1)
[ "$(id -u)" = 0 ] && MPIRUN=(mpirun --allow-run-as-root -np 2 --mca pml ob1)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

run() {    # scene mode log
  local scene=$1 mode=$2 log=$3 dir args=()
  case $scene in
    s3) dir=$ROOT/examples/S3_two_ply
        args=(-in in.s3 -var images 0 -var dtest directional -var out "$out/s3_$mode") ;;
    slab) dir=$ROOT/bench
          args=(-in in.slab -var steps 300) ;;
  esac
  local t0 t1
  t0=$(date +%s.%N)
  if [ "$mode" = ranks ]; then
    (cd "$dir" && OMP_NUM_THREADS=1 "${MPIRUN[@]}" "$LMP" "${args[@]}" -log "$log" -screen none)
  else
    (cd "$dir" && OMP_NUM_THREADS=2 "$LMP" -sf omp -pk omp 2 "${args[@]}" -log "$log" -screen none)
  fi
  t1=$(date +%s.%N)
  echo "$t0 $t1" > "$log.wall"
}

for scene in $SCENES; do
  for rep in $(seq 1 "$REPS"); do
    run "$scene" ranks "$out/$scene.ranks.$rep"
    run "$scene" threads "$out/$scene.threads.$rep"
  done
done

python3 - "$out" "$REPS" $SCENES <<'PY'
import re, statistics, sys
out, reps, scenes = sys.argv[1], int(sys.argv[2]), sys.argv[3:]
def loop(path):
    t = re.findall(r'^Loop time of ([0-9.eE+-]+)', open(path).read(), re.M)
    return float(t[-1])
def wall(path):
    a, b = map(float, open(path + '.wall').read().split())
    return b - a
cpu = ''
for line in open('/proc/cpuinfo'):
    if line.startswith('model name'):
        cpu = line.split(':', 1)[1].strip()
        break
print(f'2 OpenMP threads against 2 MPI ranks ({cpu}), {reps} interleaved pairs')
print('| scene | ranks loop (s) | threads loop (s) | loop threads / ranks: median [min, max] | wall threads / ranks: median [min, max] | fastest loops: threads / ranks |')
print('|---|---|---|---|---|---|')
for s in scenes:
    rl = [loop(f'{out}/{s}.ranks.{r}') for r in range(1, reps + 1)]
    tl = [loop(f'{out}/{s}.threads.{r}') for r in range(1, reps + 1)]
    rw = [wall(f'{out}/{s}.ranks.{r}') for r in range(1, reps + 1)]
    tw = [wall(f'{out}/{s}.threads.{r}') for r in range(1, reps + 1)]
    lr = [t / r for t, r in zip(tl, rl)]
    wr = [t / r for t, r in zip(tw, rw)]
    print(f'| {s} | {statistics.median(rl):.3f} | {statistics.median(tl):.3f} | '
          f'{statistics.median(lr):.3f} [{min(lr):.3f}, {max(lr):.3f}] | '
          f'{statistics.median(wr):.3f} [{min(wr):.3f}, {max(wr):.3f}] | '
          f'{min(tl):.3f} / {min(rl):.3f} = {min(tl) / min(rl):.3f} |')
PY

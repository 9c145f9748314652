#!/bin/bash
# What each time-step choice costs in accuracy and saves in time: scenes S1
# (60 us) and S3 (beta = 30 deg, 120 us) with each stable-time-step estimate
# (pair_style keyword timestep_estimate) and safety factor
# (fix peri/shale/timestep), all on NP ranks in one invocation. Prints a
# markdown table per scene: the time step, steps, wall time, and the scene's
# crack observables (S1: crack front at 60 us, first branching, broken
# bonds; S3: crack initiation in each ply, ply-1 tip at y = 140 mm, broken
# bonds), with the energy-balance residual. S3 also with softer contact
# (pair_style contact_scale, CSCALES; S1 has no contact).
# usage: timestep_table.sh [NP=2] [REPS=1]
#   CHOICES_ONLY="network 0.8" CSCALES="15 7.5 5" SCENES="s3" to run a part
set -euo pipefail
# (serial runs without Open MPI's singleton helper daemon, as examples/launcher.sh)
export OMPI_MCA_ess_singleton_isolated=${OMPI_MCA_ess_singleton_isolated:-1}
cd "$(dirname "${BASH_SOURCE[0]}")"
NP=${1:-2}
REPS=${2:-1}
LMP=$(realpath "${LMP:-../build/lmp}")
MPIRUN=()
if [ "$NP" -gt 1 ]; then
  MPIRUN=(mpirun --oversubscribe -np "$NP")
  [ "$(id -u)" = 0 ] && MPIRUN+=(--allow-run-as-root)
fi
export OMP_NUM_THREADS=1
out=$(mktemp -d)
# (silling at 0.2 and 0.4: references with four and two times the default's
# steps, to tell the choices' errors from the trajectory's
# own sensitivity)
CHOICES=("silling 0.2" "silling 0.4" "silling 0.8" "directional 0.6" "directional 0.8"
         "network 0.8" "network 0.9")
[ -n "${CHOICES_ONLY:-}" ] && IFS=, read -r -a CHOICES <<< "$CHOICES_ONLY"
read -r -a CSCALES <<< "${CSCALES:-15}"
read -r -a SCENES <<< "${SCENES:-s1 s3}"

for rep in $(seq "$REPS"); do
  for c in "${CHOICES[@]}"; do
    set -- $c
    for scene in "${SCENES[@]}"; do
      scales=(15)
      [ $scene = s3 ] && scales=("${CSCALES[@]}")
      for cs in "${scales[@]}"; do
        name="${scene}_$1_$2_${cs}_$rep"
        dir=../examples/S1_notched_plate
        extra=()
        [ $scene = s3 ] && dir=../examples/S3_two_ply && extra=(-var cscale "$cs")
        t0=$(date +%s.%N)
        (cd $dir && "${MPIRUN[@]}" "$LMP" -in in.$scene -log "$out/log.$name" -screen none \
           -var images 0 -var dtest "$1" -var dtfac "$2" -var out "$out/$name" "${extra[@]}")
        echo "$(echo "$(date +%s.%N) - $t0" | bc)" > "$out/wall.$name"
      done
    done
  done
done

python3 - "$out" "$REPS" "${SCENES[*]}" "${CSCALES[*]}" "${CHOICES[@]}" <<'PY'
import re, statistics, sys
out, reps, scenes, cscales, choices = (sys.argv[1], int(sys.argv[2]), sys.argv[3].split(),
                                       sys.argv[4].split(), sys.argv[5:])

def rows(path):
    return [list(map(float, l.split())) for l in open(path) if l.strip() and l[0] != '#']

def log_values(path):
    text = open(path).read()
    dt = float(re.findall(r'timestep ([0-9.eE+-]+) s = ', text)[-1])
    steps = sum(int(n) for n in re.findall(r'Loop time of [0-9.eE+-]+ on \d+ procs for (\d+) steps', text))
    res = float(re.findall(r'residual ([0-9.eE+-]+)\)', text)[-1])
    return dt, steps, res

def first(rs, test):
    for r in rs:
        if test(r):
            return r[0]
    return float('nan')

def wall(name):
    return statistics.median(float(open('%s/wall.%s_%d' % (out, name, k)).read())
                             for k in range(1, reps + 1))

if 's1' in scenes:
    print('S1 (60 us; wall time: median of %d)\n' % reps)
    print('| estimate | factor | time step (s) | steps | wall time (s) | crack front at 60 us (mm) | first branching (us) | broken bonds | energy residual |')
    print('|---|---|---|---|---|---|---|---|---|')
    for c in choices:
        est, fac = c.split()
        name = 's1_%s_%s_15' % (est, fac)
        dt, steps, res = log_values('%s/log.%s_1' % (out, name))
        text = open('%s/log.%s_1' % (out, name)).read()
        m = re.findall(r'crack front x = ([0-9.eE+-]+) m, first branching at ([0-9.eE+-]+) s, (\d+) broken', text)[-1]
        print('| %s | %s | %.4g | %d | %.1f | %.1f | %.1f | %s | %.2f%% |' % (
            est, fac, dt, steps, wall(name), float(m[0]) * 1e3, float(m[1]) * 1e6,
            '{:,}'.format(int(m[2])).replace(',', ' '), 100 * res))

if 's3' in scenes:
    print('\nS3 (beta = 30 deg, 120 us)\n')
    print('| estimate | factor | contact scale | time step (s) | steps | wall time (s) | cracks start ply 1 / ply 2 (us) | ply-1 tip at y = 140 mm (us) | broken bonds at 120 us | energy residual |')
    print('|---|---|---|---|---|---|---|---|---|---|')
    for c in choices:
      for cs in cscales:
        est, fac = c.split()
        name = 's3_%s_%s_%s' % (est, fac, cs)
        dt, steps, res = log_values('%s/log.%s_1' % (out, name))
        rs = rows('%s/%s_1_tips.dat' % (out, name))
        t1 = first(rs, lambda r: r[1] > 0)
        t2 = first(rs, lambda r: r[4] > 0)
        t140 = first(rs, lambda r: r[1] > 0 and r[3] >= 0.140)
        # broken bonds at the end of the run (the deck's closing line; the tip
        # history's last sample is up to 1 us earlier)
        text = open('%s/log.%s_1' % (out, name)).read()
        broken = int(re.findall(r'S3 done: .* (\d+) broken bonds at t', text)[-1])
        print('| %s | %s | %s | %.4g | %d | %.1f | %.1f / %.1f | %.1f | %s | %.2f%% |' % (
            est, fac, cs, dt, steps, wall(name), t1 * 1e6, t2 * 1e6, t140 * 1e6,
            '{:,}'.format(broken).replace(',', ' '), 100 * res))
PY
rm -rf "$out"

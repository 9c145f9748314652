#!/bin/bash
# The state-based model's cost per step side by side, in one invocation,
# alternating, REPS repetitions each, serial, on bench/in.slab's 3d slab
# (intact, small random velocities): the PERI package's peri/pmb and
# peri/lps, peri/shale bond-based (blocks yes and no) and peri/shale with
# nu (the linear peridynamic solid). Prints the median time per step and
# its ratio to peri/pmb and to peri/shale bond-based.
# usage: state.sh [REPS=5] [STEPS=200] [HF=2.25] [NU=0.3]
set -euo pipefail
export OMPI_MCA_ess_singleton_isolated=${OMPI_MCA_ess_singleton_isolated:-1}
cd "$(dirname "${BASH_SOURCE[0]}")"
REPS=${1:-5}
STEPS=${2:-200}
HF=${3:-2.25}
NU=${4:-0.3}
LMP=${LMP:-../build/lmp}
export PYTHONPATH="$PWD${PYTHONPATH:+:$PYTHONPATH}" PYTHONDONTWRITEBYTECODE=1
out=$(mktemp -d)
configs=(
  "peri/pmb|-var style pmb"
  "peri/lps (nu $NU)|-var style lps -var nu $NU"
  "peri/shale bond-based, blocks yes|-var style shale"
  "peri/shale bond-based, blocks no|-var style shale -var blocks no"
  "peri/shale nu $NU (state-based)|-var style shale -var nu $NU"
)
for rep in $(seq 1 "$REPS"); do
  for k in "${!configs[@]}"; do
    IFS='|' read -r name args <<< "${configs[$k]}"
    # shellcheck disable=SC2086
    OMP_NUM_THREADS=1 $LMP -in in.slab -log "$out/log.$k.$rep" -screen none -var steps "$STEPS" \
      -var hf "$HF" $args
  done
done
python3 - "$out" "$REPS" "${configs[@]}" <<'PY'
import statistics, sys, platform
from benchlog import per_step
out, reps, configs = sys.argv[1], int(sys.argv[2]), sys.argv[3:]
med = []
for k, c in enumerate(configs):
    ts = [per_step('%s/log.%d.%d' % (out, k, r))[0] for r in range(1, reps + 1)]
    med.append((c.split('|')[0], statistics.median(ts), min(ts), max(ts)))
cpu = ''
try:
    for line in open('/proc/cpuinfo'):
        if line.startswith('model name'):
            cpu = line.split(':', 1)[1].strip()
            break
except OSError:
    pass
print('# %s, serial, %d repetitions (median, min-max), ms per step' % (cpu or platform.machine(), reps))
print('| style | ms/step | min-max | / peri/pmb | / peri/shale bond-based (blocks yes) |')
print('|---|---|---|---|---|')
for name, m, lo, hi in med:
    print('| %s | %.3f | %.3f-%.3f | %.2f | %.2f |' % (name, 1e3 * m, 1e3 * lo, 1e3 * hi, m / med[0][1], m / med[2][1]))
PY
rm -rf "$out"

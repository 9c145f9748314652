#!/bin/bash
# Bond blocks against bond rows (pair_style peri/shale blocks yes|no) in one
# build, interleaved: the slab deck in.slab (40 x 40 x 10 cells, horizon 2.25
# spacings) and the thin slab of issue 13 (200 x 80 x 1 cells, horizon 4
# spacings), serially. Prints the median [min, max] time per step and ns per
# bond entry per step (the loop's whole time over the entries), and the
# median of the paired ratios yes/no.
# usage: blocks.sh [LMP=build/lmp] [REPS=5] [STEPS=300]
set -euo pipefail
export OMPI_MCA_ess_singleton_isolated=${OMPI_MCA_ess_singleton_isolated:-1}
LMP=$(realpath "${1:-$(dirname "${BASH_SOURCE[0]}")/../build/lmp}")
cd "$(dirname "${BASH_SOURCE[0]}")"
REPS=${2:-5}
STEPS=${3:-300}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for rep in $(seq "$REPS"); do
  for deck in slab thin; do
    for b in yes no; do
      args=(-var steps "$STEPS" -var blocks "$b")
      [ $deck = thin ] && args+=(-var nx 200 -var n 80 -var nz 1 -var hf 4)
      OMP_NUM_THREADS=1 "$LMP" -in in.slab -log "$out/$deck.$b.$rep.log" -screen none "${args[@]}"
    done
  done
done
/usr/bin/python3 - "$out" "$REPS" "$STEPS" <<'PY'
import re, statistics, sys
out, reps, steps = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
def read(path):
    txt = open(path).read()
    loop = [float(x) for x in re.findall(r'Loop time of (\S+) on \d+ procs for %d steps' % steps, txt)]
    ent = float(re.search(r'\((\d+) entries', txt).group(1))
    share = re.search(r'bond blocks \((\S+)\) compute .*?, (\S+) % of the bond entries', txt)
    return loop[-1], ent, share
for deck, name in (('slab', 'in.slab 40x40x10, m 2.25'), ('thin', 'thin slab 200x80x1, m 4')):
    ys, ns, ratios = [], [], []
    for r in range(1, reps + 1):
        ty, ent, share = read('%s/%s.yes.%d.log' % (out, deck, r))
        tn, _, _ = read('%s/%s.no.%d.log' % (out, deck, r))
        ys.append(ty); ns.append(tn); ratios.append(ty / tn)
    def fmt(v):
        return '%.3f [%.3f, %.3f] ms/step, %.2f ns/entry' % (
            statistics.median(v) / steps * 1e3, min(v) / steps * 1e3, max(v) / steps * 1e3,
            statistics.median(v) / steps / ent * 1e9)
    print('%s (%d entries; blocks %s compute %s %%):' % (name, ent, share.group(1), share.group(2)))
    print('  blocks yes  %s' % fmt(ys))
    print('  blocks no   %s' % fmt(ns))
    print('  yes/no median of paired ratios %.3f' % statistics.median(ratios))
PY

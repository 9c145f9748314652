#!/bin/bash
# The scenes with two versions side by side: each version's own decks
# (examples/ of its tree) run with its own build, alternating, in one
# invocation. Prints, per scene, whether the histories are identical (every
# number of every row of the scene's history file: S1-S3 crack tips, S4
# platen loads, S5 crack growth; every thermo row; every CHECK and "done"
# line of the log) and each version's median loop time. A feature that a
# scene does not use must leave both unchanged.
# usage: scenes_unchanged.sh OLD_TREE NEW_TREE [REPS=3]
#   SCENES="s1 s2 s3 s4 s5 bedding" (the default) to choose
#   (each tree with its lmp in TREE/build/lmp; e.g. an older commit checked
#   out with `git worktree add` and built with PERI_SHALE_BUILD=TREE/build)
set -euo pipefail
# (serial runs without Open MPI's singleton helper daemon, as examples/launcher.sh)
export OMPI_MCA_ess_singleton_isolated=${OMPI_MCA_ess_singleton_isolated:-1}
OLD=$(realpath "$1")
NEW=$(realpath "$2")
REPS=${3:-3}
out=$(mktemp -d)
export OMP_NUM_THREADS=1

run() {    # tree tag scene rep
  local tree=$1 tag=$2 scene=$3 rep=$4 dir deck args=()
  case $scene in
    s1) dir=S1_notched_plate deck=in.s1 ;;
    s2) dir=S2_sandstone deck=in.s2 ;;
    s3) dir=S3_two_ply deck=in.s3 args=(-var beta 30) ;;
    s4) dir=S4_brazilian_disc deck=in.s4 ;;
    s5) dir=S5_3d_block deck=in.s5 ;;
    bedding) dir=bedding deck=in.bedding ;;
  esac
  # (the bedding deck always writes its picture: into the scratch folder)
  (cd "$tree/examples/$dir" && "$tree/build/lmp" -in $deck -log "$out/log.$tag.$scene.$rep" \
     -screen none -var images 0 -var out "$out/$tag.$scene.$rep" "${args[@]}")
}

SCENES=${SCENES:-s1 s2 s3 s4 s5 bedding}
for rep in $(seq "$REPS"); do
  for scene in $SCENES; do
    run "$OLD" old $scene "$rep"
    run "$NEW" new $scene "$rep"
  done
done

python3 - "$out" "$REPS" $SCENES <<'PY'
import os, re, statistics, sys
out, reps, scenes = sys.argv[1], int(sys.argv[2]), sys.argv[3:]
HISTORY = {'s1': '_tips.dat', 's2': '_tips.dat', 's3': '_tips.dat', 's4': '_load.dat',
           's5': '_growth.dat'}

def log_rows(tag, scene, rep):
    # thermo rows (between a header that starts with Step and the Loop time
    # line) and the CHECK / done lines
    rows, inside = [], False
    for l in open('%s/log.%s.%s.%d' % (out, tag, scene, rep)):
        w = l.split()
        if w and w[0] == 'Step':
            inside = True
        elif l.startswith('Loop time'):
            inside = False
        elif inside or l.startswith('CHECK') or ' done' in l[:20]:
            # (a warning names the source line it comes from)
            rows.append(re.sub(r' \(\S+:[0-9]+\)$', '', l.rstrip()))
    return rows

def loop(tag, scene, rep):
    text = open('%s/log.%s.%s.%d' % (out, tag, scene, rep)).read()
    return sum(float(t) for t in re.findall(r'Loop time of ([0-9.eE+-]+) on', text))

def rows(tag, scene, rep):
    if scene not in HISTORY:
        return []
    return [l.split() for l in open('%s/%s.%s.%d%s' % (out, tag, scene, rep, HISTORY[scene]))
            if l.strip() and not l.startswith('#')]

def header(scene):
    # the column names of the history file's last comment line
    names = []
    for l in open('%s/%s.%s.1%s' % (out, 'old', scene, HISTORY[scene])):
        if l.startswith('#'):
            names = l[1:].split()
    return names

print('| scene | history | rows | log rows | old loop time (s) | new loop time (s) | new / old |')
print('|---|---|---|---|---|---|---|')
for scene in scenes:
    a, b = rows('old', scene, 1), rows('new', scene, 1)
    # rows by their time to 12 digits (LAMMPS adds the time up run by run,
    # so a deck cut into other runs prints other last digits, and a row
    # twice at a run's boundary); every other column exactly
    def by_time(rs):
        return {float('%.12g' % float(r[0])): [float(v) for v in r[1:]] for r in rs}
    ka, kb = by_time(a), by_time(b)
    same = 'identical'
    if sorted(ka) != sorted(kb):
        same = 'differs (%d sample times against %d)' % (len(ka), len(kb))
    else:
        for t in sorted(ka):
            if ka[t] != kb[t]:
                same = 'differs from t = %g' % t
                break
        if same != 'identical':
            # which columns, by how much (relative to the column's largest
            # value): a last-bit change in an energy is told apart from a
            # changed trajectory
            names = header(scene)
            worst = {}
            for t in ka:
                for c, (u, v) in enumerate(zip(ka[t], kb[t])):
                    if u != v:
                        scale = max(abs(r[c]) for r in ka.values()) or 1.0
                        worst[c] = max(worst.get(c, 0.0), abs(u - v) / scale)
            same += ' (' + ', '.join('%s by %.1e' % (names[c + 1] if c + 1 < len(names)
                                                     else 'column %d' % (c + 2), d)
                                     for c, d in sorted(worst.items())) + ')'
    la, lb = log_rows('old', scene, 1), log_rows('new', scene, 1)
    if la != lb:
        k = next((i for i in range(min(len(la), len(lb))) if la[i] != lb[i]), min(len(la), len(lb)))
        same += '; log differs at row %d' % k
        if k < min(len(la), len(lb)):
            same += ' (%s | %s)' % (' '.join(la[k].split()[:8]), ' '.join(lb[k].split()[:8]))
    to = statistics.median(loop('old', scene, r) for r in range(1, reps + 1))
    tn = statistics.median(loop('new', scene, r) for r in range(1, reps + 1))
    print('| %s | %s | %d | %d | %.2f | %.2f | %.3f |' % (scene, same, len(b), len(lb), to, tn,
                                                         tn / to))
PY
[ -n "${KEEP:-}" ] || rm -rf "$out"; [ -n "${KEEP:-}" ] && echo "outputs kept in $out"

#!/bin/bash
# The largest body on one machine: the 3d block of bench/in.block3d (m = 3,
# N^3 particles; N = 216 gives 10.1 million) on RANKS MPI ranks: the
# families, STEPS steps and a restart file at the end; then a second lmp
# reads the file and runs STEPS more (in.block3d_continue). Prints the
# set-up and step times, the restart file's size and its write and read
# times, the peak memory of each rank (maximum resident set, /usr/bin/time)
# and of the whole machine (MemTotal - MemAvailable sampled every 0.5 s,
# less its value before the run), the bond lists' bytes per entry, and
# whether the state the continued run read is the straight run's last,
# every particle's position and velocity in all 17 digits (DUMP=yes, the
# default: two dumps sorted by ID, compared with cmp; their memory and
# time are in the runs' figures, DUMP=no leaves them out). Its thermo rows
# may differ in the last digits: the energy is summed over the particles in
# their order on each rank, which the restart changes (LAMMPS sorts them at
# the set-up), not the bond forces, which are per particle in a fixed order.
# usage: big_block.sh [N=216] [STEPS=100] [RANKS=2] [EXTRA lmp -var args ...]
#   (e.g. big_block.sh 100 20 2 -var constants full: the per-entry layout)
set -euo pipefail
export OMPI_MCA_ess_singleton_isolated=${OMPI_MCA_ess_singleton_isolated:-1}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
LMP=${LMP:-$here/../build/lmp}
N=${1:-216}
STEPS=${2:-100}
RANKS=${3:-2}
shift $(($# < 3 ? $# : 3))
export LAMMPS_POTENTIALS=${LAMMPS_POTENTIALS:-$here/../potentials}
export OMP_NUM_THREADS=1
MPIRUN=(mpirun --oversubscribe -np "$RANKS")
[ "$(id -u)" = 0 ] && MPIRUN+=(--allow-run-as-root)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

used_kb() { awk '/MemTotal/ {t = $2} /MemAvailable/ {a = $2} END {print t - a}' /proc/meminfo; }
# (the machine's peak use while the command runs, in kB, into $out/peak)
sample() {
  local peak=0 u
  while [ -e "$out/running" ]; do
    u=$(used_kb)
    [ "$u" -gt "$peak" ] && peak=$u
    echo "$peak" > "$out/peak"
    sleep 0.5
  done
}
measure() {    # tag, then the lmp arguments
  local tag=$1 t0 t1
  shift
  touch "$out/running"
  sample &
  local sampler=$!
  t0=$(date +%s.%N)
  (cd "$here" && "${MPIRUN[@]}" /usr/bin/time -f "RSS %M" "$LMP" -log "$out/log.$tag" \
     -screen none "$@" 2> "$out/time.$tag")
  t1=$(date +%s.%N)
  rm -f "$out/running"
  wait "$sampler"
  echo "$tag: wall $(awk -v a="$t0" -v b="$t1" 'BEGIN {printf "%.0f", b - a}') s," \
       "machine peak $(awk -v p="$(cat "$out/peak")" -v i="$idle" 'BEGIN {printf "%.2f", (p - i) / 1048576}') GiB" \
       "above idle, per rank max RSS $(grep -h '^RSS' "$out/time.$tag" | awk '{printf "%s%.2f", s, $2 / 1048576; s = ", "}') GiB"
}

idle=$(used_kb)
echo "block3d: N = $N ($((N * N * N)) particles), $STEPS steps, $RANKS ranks, $(grep -c ^processor /proc/cpuinfo) cores," \
     "$(awk '/MemTotal/ {printf "%.1f", $2 / 1048576}' /proc/meminfo) GiB;" \
     "$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
DUMP=${DUMP:-yes}
measure straight -in in.block3d -var n "$N" -var steps "$STEPS" \
  -var restart yes -var file "$out/block3d.restart" -var dump "$DUMP" \
  -var dumpfile "$out/straight.dump" "$@"
grep -h "PERI_SHALE bond families\|PERI_SHALE bond lists\|stand aside\|bond blocks (" \
  "$out/log.straight" | sed 's/^/  /'
grep -h "Loop time\|^TIMER" "$out/log.straight" | sed 's/^/  /'
grep -h "Total wall time" "$out/log.straight" | sed 's/^/  straight /'
# (the set-up: the deck's start to the run's end, less the steps)
echo "  set-up (atoms, families, first forces): $(awk '/^TIMER deck start/ {t = $(NF - 1)} /^Loop time/ {l = $4} END {printf "%.1f", t - l}' "$out/log.straight") s"
echo "  restart file: $(du -h "$out/block3d.restart" | cut -f1)"
measure continued -in in.block3d_continue -var file "$out/block3d.restart" -var steps "$STEPS" \
  -var dump "$DUMP" -var dumpfile "$out/continued.dump"
grep -h "Loop time\|^TIMER" "$out/log.continued" | sed 's/^/  /'
grep -h "Total wall time" "$out/log.continued" | sed 's/^/  continued /'
# (the straight run's last thermo row and the continued run's first)
last=$(awk '/^ +Step/ {on = 1; next} /^Loop time/ {on = 0} on && NF > 3 {row = $0} END {print row}' \
  "$out/log.straight")
first=$(awk '/^ +Step +Time/ {getline; print; exit}' "$out/log.continued")
echo "  straight, last row:   $last"
echo "  continued, first row: $first"
if [ "$DUMP" = yes ]; then
  # (the dumps' headers name the time step: the same; their rows compared)
  if cmp -s <(tail -n +10 "$out/straight.dump") <(tail -n +10 "$out/continued.dump"); then
    echo "  CHECK the restart file continues the state: $(($(wc -l < "$out/straight.dump") - 9))" \
         "particles' positions and velocities the same in all 17 digits"
  else
    echo "  CHECK the states differ: $(cmp <(tail -n +10 "$out/straight.dump") <(tail -n +10 "$out/continued.dump") | head -1)"
  fi
fi

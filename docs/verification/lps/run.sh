#!/bin/bash
# The bond-based model against the state-based one (a material with its
# Poisson ratio nu: the linear peridynamic solid) on scenes S1 and S4:
#   S1, the notched plate, dx = 0.5 mm, m = 4: Longmaxi at 8.5 MPa (the
#     deck's default; longmaxi against longmaxi_nu, nu = 0.2) and glass at
#     4 MPa (glass against glass_nu, nu = 0.22): when the crack leaves the
#     notch, its speed, branching, front, broken bonds, dissipated energy;
#   S4, the Brazilian disc, at bedding angles 0, 30, 60, 90 deg and without
#     bedding planes, bond-based (the default) and with -var nu 0.2: peak
#     load, Brazilian strength 2P/(pi D h) and its time.
# Prints a markdown table (also WORK/table.md) and draws
#   docs/verification_lps_s1.png       S1 Longmaxi damage at 60 us, both models
#   docs/verification_lps_s4.png       S4 damage when split, both models
#   docs/verification_lps_history.png  S1 crack front and S4 load against time
# Outputs (logs, crack histories, load histories, dumps) go to WORK,
# default /tmp/peri_shale_lps; nothing is written in the repository but
# the three figures.
# usage: docs/verification/lps/run.sh   (about half a minute here, one core)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"
# the figures need numpy and matplotlib: Debian's python3 (the set-up
# installs python3-numpy and python3-matplotlib), or PYTHON=another one
PYTHON=${PYTHON:-/usr/bin/python3}
[ -x "$PYTHON" ] || PYTHON=python3
LMP=${LMP:-../../../build/lmp}
LMP=$(cd "$(dirname "$LMP")" && pwd)/$(basename "$LMP")
export OMP_NUM_THREADS=1
# a serial run of an MPI build without mpirun: no attempt to reach a daemon
export OMPI_MCA_ess_singleton_isolated=${OMPI_MCA_ess_singleton_isolated:-1}
export OMPI_MCA_pml=${OMPI_MCA_pml:-ob1}    # (and no probing for UCX first)
export LAMMPS_POTENTIALS="$(cd ../../../potentials && pwd)"
WORK=${WORK:-/tmp/peri_shale_lps}
mkdir -p "$WORK"
WORK=$(cd "$WORK" && pwd)
S1=$(cd ../../../examples/S1_notched_plate && pwd)
S4=$(cd ../../../examples/S4_brazilian_disc && pwd)
PLOT=$(cd ../../../tools && pwd)/peri_shale_plot.py
FIGS=$(cd ../.. && pwd)

# each deck runs in its example's folder (its ../../potentials resolves
# there); every output path of the decks is ${out}_..., so out = WORK/name
# puts all of them in WORK. Appends "name seconds" (wall) to WORK/timings.txt
run() {    # folder, deck, name, then -var pairs
  local dir=$1 deck=$2 name=$3
  shift 3
  local t0=$(date +%s.%N)
  (cd "$dir" && "$LMP" -in "$deck" -log "$WORK/log.$name" -echo none -var out "$WORK/$name" "$@" > /dev/null)
  printf "%s %.2f\n" "$name" "$(echo "$(date +%s.%N) - $t0" | bc)" >> "$WORK/timings.txt"
}
: > "$WORK/timings.txt"

# S1 (images 1 for the damage dump at 60 us, ${out}_60us.dump; its PNG is
# not used)
run "$S1" in.s1 s1_longmaxi -var material longmaxi
run "$S1" in.s1 s1_longmaxi_nu -var material longmaxi_nu
run "$S1" in.s1 s1_glass_4MPa -var material glass -var load 4e6
run "$S1" in.s1 s1_glass_nu_4MPa -var material glass_nu -var load 4e6

# S4 (maps 1: the damage when the run stops, ${out}_damage.dump)
for nu in 0 0.2; do
  sfx=; [ "$nu" != 0 ] && sfx=_nu
  for th in 0 30 60 90; do
    run "$S4" in.s4 "s4_theta$th$sfx" -var theta "$th" -var nu "$nu" -var images 0 -var maps 1
  done
  run "$S4" in.s4 "s4_noplanes$sfx" -var theta 0 -var kic_bp 0 -var nu "$nu" -var images 0 -var maps 1
done

# the damage maps (tools/peri_shale_plot.py: viridis 0 to 1, axes in mm)
"$PYTHON" "$PLOT" "$WORK/s1_longmaxi_60us.dump" "$WORK/s1_longmaxi_nu_60us.dump" \
  -o "$FIGS/verification_lps_s1.png" --vmin 0 --vmax 1 --grid 1x2 --size 13,3.4 \
  --crack 0,0.02,0.05,0.02 --crack-label notch --legend "lower left" \
  --title "S1 Longmaxi, step tension 8.5 MPa, dx = 0.5 mm, m = 4" \
  --panel-title "bond-based (longmaxi), t = {t}" \
  --panel-title "state-based (longmaxi_nu, nu = 0.2), t = {t}" > /dev/null
# (in.s4's dump has x y but no z, which the tool needs: a copy with z = 0)
withz() {    # name: WORK/name_damage.dump -> WORK/name_damage_z.dump
  awk '/^ITEM: ATOMS/ { sub(/ x y /, " x y z "); atoms = 1; print; next }
       /^ITEM:/ { atoms = 0 }
       atoms { $4 = $4 " 0" } { print }' "$WORK/$1_damage.dump" > "$WORK/$1_damage_z.dump"
  echo "$WORK/$1_damage_z.dump"
}
maps=() titles=()
for sfx in "" _nu; do
  for th in 0 30 60 90; do
    maps+=("$(withz "s4_theta$th$sfx")")
    titles+=(--panel-title "theta = $th deg, t = {t}")
  done
  maps+=("$(withz "s4_noplanes$sfx")")
  titles+=(--panel-title "no bedding planes, t = {t}")
done
"$PYTHON" "$PLOT" "${maps[@]}" -o "$FIGS/verification_lps_s4.png" --vmin 0 --vmax 1 \
  --grid 2x5 --size 17,7.4 --legend none \
  --title "S4 Brazilian disc, platens at 1 m/s, dx = 0.5 mm, m = 4: damage when split (theta: bedding from the load axis)" \
  --row-label "bond-based" --row-label "state-based, nu = 0.2" "${titles[@]}" > /dev/null

# the table (stdout and WORK/table.md) and the histories
"$PYTHON" plots.py "$WORK" "$FIGS/verification_lps_history.png" | tee "$WORK/table.md"

#!/bin/bash
# Runs the four bedding decks of the README and draws figs/ from their dumps
# with tools/peri_shale_plot.py: damage at the end of the run (500 steps,
# 122 us; 155 us in the anisotropic ply), axes in mm, the notch, and the bedding planes (dashed) or
# the bedding direction of the anisotropic ply (a dashed segment at 45 deg in
# the undamaged lower right, where it hides no crack). About 10 s on one core.
# usage: ./run.sh
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"
# the figures need numpy and matplotlib: Debian's python3, or PYTHON=another
PYTHON=${PYTHON:-/usr/bin/python3}
[ -x "$PYTHON" ] || PYTHON=python3
LMP=${LMP:-../../build/lmp}
export OMPI_MCA_ess_singleton_isolated=${OMPI_MCA_ess_singleton_isolated:-1} OMP_NUM_THREADS=1
export OMPI_MCA_pml=${OMPI_MCA_pml:-ob1}    # (serial runs: see ../launcher.sh)
run() {    # out-prefix, then -var pairs
  local out=$1
  shift
  "$LMP" -in in.bedding -log "log.$out" -var out "$out" "$@" > /dev/null
}
run bedding_no_planes -var iface 0
run bedding_theta45_g20
run bedding_iso_3MPa -var iface 0 -var load 3e6
run bedding_aniso45_3MPa -var iface 0 -var load 3e6 -var aniso 1

mkdir -p figs
plot() { "$PYTHON" ../../tools/peri_shale_plot.py --vmin 0 --vmax 1 --dpi 130 \
  --size 5.6,4.6 --crack -1e-3,15.25e-3,10e-3,15.25e-3 --crack-label "notch (10 mm)" "$@"; }
# the bedding planes at 45 deg, 5 mm apart (in.bedding: the plies' boundaries
# -x sin(theta) + y cos(theta) = k t), clipped to the 30 x 30 mm plate
planes=$(awk 'BEGIN { th = 45 * atan2(0, -1) / 180; t = 5e-3; L = 30e-3
  for (k = -10; k <= 10; k++) {           # y = x tan(th) + k t / cos(th)
    c = k * t / cos(th); n = 0
    x1 = 0; y1 = c; if (y1 >= 0 && y1 <= L) { px[n] = x1; py[n] = y1; n++ }
    x1 = L; y1 = L * sin(th) / cos(th) + c; if (y1 >= 0 && y1 <= L) { px[n] = x1; py[n] = y1; n++ }
    y1 = 0; x1 = -c * cos(th) / sin(th); if (x1 > 0 && x1 < L && n < 2) { px[n] = x1; py[n] = y1; n++ }
    y1 = L; x1 = (L - c) * cos(th) / sin(th); if (x1 > 0 && x1 < L && n < 2) { px[n] = x1; py[n] = y1; n++ }
    if (n == 2 && (px[0] != px[1] || py[0] != py[1]))
      printf "--line %.6g,%.6g,%.6g,%.6g ", px[0], py[0], px[1], py[1] } }')
# (damage fills the whole plate: no legend box over it, the overlays are
# named in the title)
# shellcheck disable=SC2086
plot bedding_theta45_g20.dump -o figs/bedding_theta45_g20.png $planes --legend none --size 5.6,4.9 \
  --title $'Bedding planes at 45°, 6 MPa tension: damage\n(white: notch, solid; bedding planes of G0 = 20 J/m², dashed)' \
  --panel-title "t = {t}"
plot bedding_no_planes.dump -o figs/bedding_no_planes.png \
  --title "No bedding planes, 6 MPa tension: damage" --panel-title "t = {t}"
plot bedding_iso_3MPa.dump -o figs/bedding_iso_3MPa.png \
  --title "Isotropic rock, 3 MPa tension: damage" --panel-title "t = {t}"
plot bedding_aniso45_3MPa.dump -o figs/bedding_aniso45_3MPa.png \
  --line 21e-3,2.5e-3,28e-3,9.5e-3 --line-label "bedding direction (45°)" \
  --title "Anisotropic ply, bedding at 45°, 3 MPa tension: damage" --panel-title "t = {t}"

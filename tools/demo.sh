#!/bin/bash
# Set up, build, and run the PERI_SHALE demo deck; prints where its outputs are.
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD=${PERI_SHALE_BUILD:-$ROOT/build}
DEMO_DIR=${PERI_SHALE_DEMO_DIR:-$ROOT/examples/S3_two_ply}
DEMO_DECK=${PERI_SHALE_DEMO_DECK:-in.s3}
start=$(date +%s)
# only what the demo needs: lmp (the tests and the second, plain LAMMPS for
# the plugin test are built by tools/test.sh)
PERI_SHALE_TARGETS=lmp bash "$ROOT/tools/build.sh"
cd "$DEMO_DIR"
# (serial: no Open MPI helper daemon and no probing for UCX, see
# examples/launcher.sh)
# (-var movie 2: the deck also dumps the damage every 2 us for the movie;
# the dump does not change the run)
OMPI_MCA_ess_singleton_isolated=${OMPI_MCA_ess_singleton_isolated:-1} \
  OMPI_MCA_pml=${OMPI_MCA_pml:-ob1} OMP_NUM_THREADS=1 "$BUILD/lmp" -in "$DEMO_DECK" -log log.demo -var beta 30 -var out demo_beta30 \
  -var movie 2 "$@"

# a movie of the crack growing, drawn from that dump by the package's plotting
# tool with Debian's python3 (numpy, matplotlib): MP4 if ffmpeg is on PATH,
# otherwise an animated GIF (matplotlib's Pillow writer; python3-pil comes
# with python3-matplotlib). Overlays: the deck's two flaws at beta = 30 deg
# (inner tips at x = 37.5 mm, y = 82.5 and 67.5 mm, 15 mm long) and the ply
# interface (y = 75 mm); --spacing: the deck's dx, given rather than found in
# each of the 61 frames. About 15 s here.
PYTHON=${PYTHON:-/usr/bin/python3}
[ -x "$PYTHON" ] || PYTHON=python3
movie=demo_beta30_movie.gif
command -v ffmpeg > /dev/null && movie=demo_beta30_movie.mp4
if [ "$DEMO_DECK" = in.s3 ] && [ -f demo_beta30_movie.dump ]; then
  t0=$(date +%s)
  rm -f demo_beta30_movie.gif demo_beta30_movie.mp4
  "$PYTHON" "$ROOT/tools/peri_shale_plot.py" demo_beta30_movie.dump -o "$movie" --fps 8 --dpi 72 --spacing 0.5e-3 \
    --vmin 0 --vmax 1 --crack 0.0375,0.0825,0.0504903811,0.09 --crack 0.0375,0.0675,0.0245096189,0.06 \
    --crack-label flaw --line y=0.075 --line-label "ply interface" --scalebar 20 \
    --title "S3 two-ply shale, β = 30°, σ0 = 11 MPa: damage" > /dev/null \
    && echo "demo.sh: movie $movie in $(( $(date +%s) - t0 )) s" \
    || { echo "demo.sh: the movie could not be drawn (see above); the rest of the demo is done" >&2; movie=; }
else
  movie=
fi

# captions of the pictures (what, where, when, unit), also printed below
# (those of the default deck, in.s3 at beta = 30 deg)
cap=demo_beta30_captions.txt
[ "$DEMO_DECK" = in.s3 ] || cap=
dmap="colours: dark blue 0 (intact), light grey 0.3,
  orange 0.35, red 1"
{
  echo "Captions of the demo's pictures (examples/S3_two_ply, deck $DEMO_DECK, log log.demo)."
  echo "Scene S3: a two-ply shale plate, 75 mm (x) x 150 mm (y), ply 1 (E = 40.84 GPa) above"
  echo "y = 75 mm, ply 2 (E = 17.12 GPa) below, two 15 mm flaws at beta = 30 deg from x with a"
  echo "15 mm rock bridge between their inner tips (x = 37.5 mm, y = 82.5 and 67.5 mm); step"
  echo "compression sigma0 = 11 MPa on the top and bottom edges from t = 0; dx = 0.5 mm,"
  echo "45 000 particles. Each picture shows the whole plate, +y up, 0.25 mm per pixel."
  echo "Time t: after the load step."
  echo
  echo "demo_beta30_stress30us.png: von Mises stress of the shape-tensor strain (MPa) at"
  echo "  t = 30 us, before any crack; colours: dark blue 0, light grey 11 MPa, orange 25 MPa,"
  echo "  red 40 MPa and above (the flaw tips, up to 62 MPa)."
  echo "demo_beta30_40us.png: damage (fraction of broken bonds of each particle, 0 to 1) at"
  echo "  t = 40 us: cracks starting at the flaw tips; $dmap."
  echo "demo_beta30_54us.png: damage (fraction of broken bonds, 0 to 1) at t = 54 us;"
  echo "  $dmap."
  echo "demo_beta30_60us.png: damage (fraction of broken bonds, 0 to 1) at t = 60 us;"
  echo "  $dmap."
  echo "demo_beta30_end.png: damage (fraction of broken bonds, 0 to 1) at t = 120 us, the end"
  echo "  of the run: the outer-tip cracks running vertically toward the top and bottom edges,"
  echo "  the crack in ply 1 (reaching the top edge) ahead of the one in ply 2; $dmap."
  if [ -n "$movie" ]; then
    echo "$movie: movie of the damage (fraction of broken bonds, 0 to 1, viridis colour"
    echo "  bar) from t = 0 to 120 us, one frame every 2 us (8 frames per second), drawn from"
    echo "  demo_beta30_movie.dump by tools/peri_shale_plot.py; axes in mm, the time (us) in"
    echo "  the title, the flaws (white) and the ply interface (dashed, y = 75 mm), a 20 mm"
    echo "  scale bar; grey where there is no material (outside the plate, opened cracks)."
  fi
} > "${cap:-/dev/null}"
echo "demo.sh: done in $(( $(date +%s) - start )) s; log and pictures in $DEMO_DIR"
ls "$DEMO_DIR"/demo_beta30_*.png ${movie:+"$DEMO_DIR/$movie"} ${cap:+"$DEMO_DIR/$cap"} 2>/dev/null
if [ -n "$cap" ]; then
  echo
  cat "$cap"
fi

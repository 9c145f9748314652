#!/bin/bash
# Runs scene S7 (a heterogeneous Brazilian disc, see README.md): the
# homogeneous rock, then Weibull shapes k = 3, 6, 12 (both the modulus and
# the strength factors) for seeds 1 to 10, each to the split (10 000 broken
# bonds, with a damage dump) and again to 40 000 broken bonds (does the disc
# carry more after the split?); at k = 3 the modulus factors alone and the
# strength factors alone (seeds 1 to 10, to the split); then draws figs/ and
# the tables with s7_plots.py (about 5 minutes on one core).
# usage: ./run.sh [MPI ranks, default 1]   (PYTHON: a python3 with matplotlib)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"
PYTHON=${PYTHON:-/usr/bin/python3}
[ -x "$PYTHON" ] || PYTHON=python3
NP=${1:-1}
source ../launcher.sh
lmp() { "${MPI[@]}" "$LMP" -in in.s7 -log "log.$1" -var out "$1" "${@:2}" > /dev/null; }

SHAPES="3 6 12"
SEEDS="1 2 3 4 5 6 7 8 9 10"

lmp s7_homogeneous -var k 0
lmp s7long_homogeneous -var k 0 -var nsplit 40000 -var maps 0
for k in $SHAPES; do
  for s in $SEEDS; do
    lmp "s7_k${k}_seed$s" -var k "$k" -var seed "$s"
    lmp "s7long_k${k}_seed$s" -var k "$k" -var seed "$s" -var nsplit 40000 -var maps 0
  done
done
# which factor matters: only the modulus, only the strength Weibull (k = 3)
for s in $SEEDS; do
  lmp "s7_kE3_seed$s" -var k 3 -var kS 0 -var seed "$s" -var maps 0
  lmp "s7_kS3_seed$s" -var k 3 -var kE 0 -var seed "$s" -var maps 0
done

mkdir -p figs
"$PYTHON" s7_plots.py figs

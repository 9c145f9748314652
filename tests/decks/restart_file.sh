#!/bin/sh
# Continue a stored restart file with tests/decks/in.restart_formats (mode
# read) and compare its CHECK line with the one stored beside the file
# (printed by the straight run of the version that wrote it): bitwise the
# same numbers. usage: restart_file.sh FILE.restart POTENTIAL_FILE LMP [launcher...]
# (the launcher, e.g. mpirun -np 2, goes before LMP)
set -e
file=$1
pot=$2
shift 2
decks=$(dirname "$0")
want=$(cat "${file%.restart}.check")
got=$("$@" -in "$decks/in.restart_formats" -log none -var mode read -var restart "$file" \
  -var pot "$pot" | grep '^CHECK')
echo "stored:    $want"
echo "continued: $got"
[ "$got" = "$want" ] && echo "CHECK restart file continues bitwise"

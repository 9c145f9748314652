#!/bin/bash
# Reproduces section 9 (verification_fluid.md) and fluid_kgd.png, serially, in docs/verification/fluid.
# ~4 min of static runs, ~7 min of rate runs on one core.
set -e
cd "$(dirname "${BASH_SOURCE[0]}")"
mkdir -p logs
rm -f conv.txt conv2.txt kgd3.txt
./conv.sh           # the given deck's notch ends (exactly at -+a): conv.txt
./conv2.sh          # ends moved by -+1e-4 dx, and the two checks (etol, plate height): conv2.txt
/usr/bin/python3 conv_table.py > conv_table.md
./kgd3.sh           # rate runs (in.kgd, 50-step mean pressure)
./kgd4.sh           # every step logged; lighter damping; slower injection
./kgd5.sh           # dx = 0.25 mm at Q = 1.5e-4
/usr/bin/python3 kgd_summary.py na8_dx0.5e-3_Q6e-4_g4e8 na8_dx0.5e-3_Q3e-4_g4e8 na8_dx0.5e-3_Q1.5e-4_g4e8 \
  na16_dx0.5e-3_Q6e-4_g4e8 na16_dx0.5e-3_Q3e-4_g4e8 na16_dx0.5e-3_Q1.5e-4_g4e8 na16_dx0.5e-3_Q7.5e-5_g4e8 \
  na16_dx0.5e-3_Q3e-4_g1e8 na16_dx0.5e-3_Q3e-4_g2.5e7 na32_dx0.25e-3_Q6e-4_g4e8 na32_dx0.25e-3_Q3e-4_g4e8 \
  na32_dx0.25e-3_Q1.5e-4_g4e8 > kgd_summary.md
for t in na16_dx0.5e-3_Q1.5e-4_g4e8 na32_dx0.25e-3_Q1.5e-4_g4e8; do /usr/bin/python3 kgd_analyse.py $t 0.008 > kgd_table_$t.md; done
/usr/bin/python3 kgd_analyse.py na8_dx0.5e-3_Q1.5e-4_g4e8 0.004 > kgd_table_na8_dx0.5e-3_Q1.5e-4_g4e8.md
/usr/bin/python3 plot_fluid_kgd.py

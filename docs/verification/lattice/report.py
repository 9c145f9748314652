"""Prints the tables of docs/verification.md section 13 (calibrate lattice)
from the runs of run.sh (the directory given)."""
import math
import os
import sys

runs = sys.argv[1]
res = {}
for line in open(os.path.join(runs, 'results.txt')):
    w = line.split()
    name = w[0]
    # "<name> VERIF <kind> ... key value ... wall t"
    vals = {w[i]: w[i + 1] for i in range(2, len(w) - 1) if not w[i].replace('.', '').replace('-', '').isdigit()}
    res[name] = vals


def val(name, key):
    return float(res[name][key])


def pct(x):
    return '%+.2f %%' % (100 * (x - 1))


print('| dim | m | C11 continuum | C11 lattice | isotropic W continuum | isotropic W lattice | cut energy continuum | cut energy lattice | wall per run, continuum / lattice (s) |')
print('|---|---|---|---|---|---|---|---|---|')
for dim, ms in ((2, ('2.5', '3', '3.3', '4', '5')), (3, ('2.5', '3', '4'))):
    for m in ms:
        row = ['%dd' % dim, m]
        for kind, key in (('uniaxial', 'C11_ratio'), ('stretch', 'W_ratio')):
            for cal in ('continuum', 'lattice'):
                row.append(pct(val('%s_%dd_%s_m%s' % (kind, dim, cal, m), key)))
        if dim == 2:
            for cal in ('continuum', 'lattice'):
                row.append(pct(val('cut_%s_m%s' % (cal, m), 'G_ratio')))
        else:
            row += ['', '']
        wc = sum(val('%s_%dd_continuum_m%s' % (k, dim, m), 'wall') for k in ('uniaxial', 'stretch'))
        wl = sum(val('%s_%dd_lattice_m%s' % (k, dim, m), 'wall') for k in ('uniaxial', 'stretch'))
        row.append('%.2f / %.2f' % (wc / 2, wl / 2))
        print('| ' + ' | '.join(row) + ' |')
print()

# the wave speed
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..'))
import wave_arrival
wt = dict(l.split() for l in open(os.path.join(runs, 'wave_timings.txt')))
c = wave_arrival.classical_speed()
print('| m | calibration | arrival at 15 mm, 45 mm (us) | speed between the probes / c | wall time (s) |')
print('|---|---|---|---|---|')
for m in ('3', '4'):
    for cal in ('continuum', 'lattice'):
        t1, t2, cm = wave_arrival.arrivals(os.path.join(runs, 'wave_%s_m%s.dat' % (cal, m)))
        print('| %s | %s | %.3f, %.3f | %.4f | %s |' % (m, cal, t1 * 1e6, t2 * 1e6, cm / c, wt['wave_%s_m%s' % (cal, m)]))
print()

# S1 as in section 5: front, crack length, branching time against m = 8
G0 = 0.99e6 ** 2 / 8.58e9
times = dict(l.split() for l in open(os.path.join(runs, 's1_timings.txt')))


def summary(name, dx, m):
    t = [list(map(float, l.split())) for l in open(os.path.join(runs, name + '_tips.dat')) if not l.startswith('#')]
    d = dx * m * 1e-3
    front = t[-1][3]
    tb = next((r[0] for r in t if r[2] > 0 and (r[5] - r[4]) > 4 * d), float('nan'))
    span = t[-1][8] if len(t[-1]) > 8 else float('nan')
    return front * 1e3, tb * 1e6, span * 1e3


ref = summary('s1_m8_lattice', 0.25, 8)
print('| calibration | dx (mm) | m | particles | front (mm) | front error (mm) | crack length (mm) | length error (mm) | branching (us) | branching error (us) | wall time (s) |')
print('|---|---|---|---|---|---|---|---|---|---|---|')
for m, dx in (('3', 2 / 3), ('3.3', 2 / 3.3), ('4', 0.5), ('8', 0.25)):
    for cal in ('continuum', 'lattice', 'lattice+surface'):
        if not os.path.exists(os.path.join(runs, 's1_m%s_%s_tips.dat' % (m, cal))):
            continue
        name = 's1_m%s_%s' % (m, cal)
        if name == 's1_m8_lattice':
            continue
        f, tb, sp = summary(name, dx, float(m))
        atoms = round(100 / dx) * round(40 / dx)
        print('| %s | %.3f | %s | %d | %.2f | %.2f | %.2f | %.2f | %.1f | %.1f | %.2f |' % (
            cal, dx, m, atoms, f, abs(f - ref[0]), sp, abs(sp - ref[2]), tb, abs(tb - ref[1]), float(times[name])))
print('| lattice (reference) | 0.250 | 8 | 64000 | %.2f | 0 | %.2f | 0 | %.1f | 0 | %.2f |' % (
    ref[0], ref[2], ref[1], float(times['s1_m8_lattice'])))

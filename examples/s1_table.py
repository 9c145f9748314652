#!/usr/bin/env python3
"""Table of the S1 runs: crack front at 60 us, branching time, crack speed,
from the *_tips.dat histories and log timings in the current folder."""
import glob, os, re, sys
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from tips_data import load

print('| dx (mm) | m | delta (mm) | particles | front x at 60 us (mm) | branching at (us) | mean speed 30-60 us (m/s) | wall time (s), 1 rank | 2 ranks |')
print('|---|---|---|---|---|---|---|---|---|')
def rank_timings(np_):
    try:
        return {tuple(l.split()[:2]): l.split()[2] for l in open('timings_np%d.txt' % np_)}
    except OSError:
        return {}
t1, t2 = rank_timings(1), rank_timings(2)
for path in sorted(glob.glob('s1_dx*e-3_m*_tips.dat'), key=lambda p: (float(re.search('_m([0-9.]+)_', p).group(1)), -float(re.search('dx([0-9.e-]+)_m', p).group(1)))):
    m_ = re.search(r's1_dx([0-9.e-]+)_m([0-9.]+)_tips', path)
    dx, m = m_.group(1), m_.group(2)
    rows = load(path)
    if not rows:
        continue
    d = float(dx) * float(m)
    front = rows[-1][3] * 1e3
    # branching: the damaged zone spreads in y beyond a single crack's band (4 delta)
    tb = next((r[0] * 1e6 for r in rows if r[2] > 0 and (r[5] - r[4]) > 4 * d), None)
    def at(t):
        best = min(rows, key=lambda r: abs(r[0] - t))
        return best[3]
    speed = (at(60e-6) - at(30e-6)) / 30e-6 if at(30e-6) > 0 else float('nan')
    n = round(0.1 / float(dx)) * round(0.04 / float(dx))
    print('| %.3f | %s | %.3f | %d | %.1f | %s | %.0f | %s | %s |' % (
        float(dx) * 1e3, m, d * 1e3, n, front, '%.1f' % tb if tb else 'none', speed,
        t1.get((dx, m), '-'), t2.get((dx, m), '-')))

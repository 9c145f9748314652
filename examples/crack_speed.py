#!/usr/bin/env python3
"""Crack tip speed against time from a *_tips.dat history.
usage: crack_speed.py FILE COLUMN [WINDOW_S] > speed.dat
COLUMN (1-based) holds a tip coordinate (m); the speed (m/s) is the slope
of a least-squares line through the samples within +-WINDOW/2 (default
4 us), only where the crack exists (the coordinate is not 0)."""
import sys

path, col = sys.argv[1], int(sys.argv[2]) - 1
window = float(sys.argv[3]) if len(sys.argv) > 3 else 4e-6
rows = [list(map(float, l.split())) for l in open(path) if l.strip() and not l.startswith('#')]
rows = [(r[0], r[col]) for r in rows if r[col] != 0.0]
print('# time (s)  tip speed (m/s)')
for t, _ in rows:
    pts = [(a, b) for a, b in rows if abs(a - t) <= window / 2]
    if len(pts) < 3:
        continue
    n = len(pts)
    mt = sum(a for a, _ in pts) / n
    my = sum(b for _, b in pts) / n
    den = sum((a - mt) ** 2 for a, _ in pts)
    if den > 0:
        print('%.9g %.6g' % (t, abs(sum((a - mt) * (b - my) for a, b in pts) / den)))

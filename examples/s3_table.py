#!/usr/bin/env python3
"""Table of the S3 runs from the *_tips.dat histories: crack initiation and
tip speeds in each ply (tip distance from the flaw's outer tip per time,
from first growth until the tip is 5 mm from the plate edge or the run ends)."""
import glob, math, os, re, sys
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from tips_data import load, timings as read_timings

def speed(rows, col, ncol, edge, sign):
    grown = [r for r in rows if r[ncol] > 0]
    if len(grown) < 2:
        return None, None
    t0, y0 = grown[0][0], grown[0][col]
    stop = [r for r in grown if sign * (edge - r[col]) < 5e-3]
    t1, y1 = (stop[0][0], stop[0][col]) if stop else (grown[-1][0], grown[-1][col])
    if t1 <= t0:
        return t0, None
    return t0, abs(y1 - y0) / (t1 - t0)

def final_broken(name, fallback):
    # the deck's closing line: "S3 done: ... N broken bonds at t = ..."
    try:
        m = re.findall(r'S3 done: .* (\d+) broken bonds at t', open('log.' + name).read())
        return int(m[-1]) if m else fallback
    except OSError:
        return fallback

timings = read_timings()
print('| run | cracks start (us), ply 1 / ply 2 | tip speed ply 1 (m/s) | tip speed ply 2 (m/s) | faster | broken bonds at 120 us | wall time (s) (ranks) |')
print('|---|---|---|---|---|---|---|')
for path in sorted(glob.glob('s3_beta*_tips.dat'), key=lambda p: (len(p), p)):
    name = path[:-len('_tips.dat')]
    rows = load(path)
    if not rows:
        continue
    t1, v1 = speed(rows, 3, 1, 0.150, +1)
    t2, v2 = speed(rows, 6, 4, 0.0, -1)
    fmt = lambda v: '%.0f' % v if v else '-'
    faster = 'ply 1' if (v1 or 0) > (v2 or 0) else 'ply 2'
    print('| %s | %s / %s | %s | %s | %s | %d | %s |' % (
        name, '%.0f' % (t1 * 1e6) if t1 else '-', '%.0f' % (t2 * 1e6) if t2 else '-',
        fmt(v1), fmt(v2), faster, final_broken(name, rows[-1][7]), timings.get(name, '-')))

#!/usr/bin/env python3
"""Crack tip speed against time from a *_tips.dat history.
usage: crack_speed.py FILE COLUMN [WINDOW_S] > speed.dat
       crack_speed.py FILE COLUMN --points N --cmax V > speed.dat
       crack_speed.py --waves E,RHO
COLUMN (1-based) holds a tip coordinate (m); the speed (m/s) is the slope
of a least-squares line through the samples within +-WINDOW/2 (default
4 us), only where the crack exists (the coordinate is not 0).

Filtered (--points, --cmax): the slope of a least-squares line through N
consecutive tip samples (a sliding window, centred; N odd, e.g. 7 = 6 us
at the decks' 1 us sampling), only over stretches where the tip moves as
one crack can: a step between two samples faster than V m/s (the Rayleigh
wave speed, which a crack tip does not exceed) is not a tip moving but the
record passing to another crack (a crack starting ahead of the first one,
the flaw's other tip); no window spans such a jump. A fitted speed still
above V (none in S1 or S3) is left out and counted on stderr. The
jumps and the windows left out are listed in the output's header.

--waves E,RHO prints the wave speeds of the package's 2d (plane stress,
Poisson ratio 1/3) model for Young's modulus E (Pa) and density RHO
(kg/m^3): bar sqrt(E/rho), longitudinal sqrt(E/(rho (1 - nu^2))), shear
sqrt(E/(2 rho (1 + nu))) and Rayleigh (the root of the Rayleigh equation,
0.919 of the shear speed), in m/s, on one line."""
import math
import sys


def waves(e, rho, nu=1.0 / 3.0):
    cbar = math.sqrt(e / rho)
    cp = math.sqrt(e / (rho * (1 - nu * nu)))
    cs = math.sqrt(e / (2 * rho * (1 + nu)))
    k2 = (cs / cp) ** 2
    # Rayleigh: (2 - x)^2 = 4 sqrt(1 - x) sqrt(1 - k2 x), x = (c / cs)^2 in (0, 1)
    f = lambda x: (2 - x) ** 2 - 4 * math.sqrt(1 - x) * math.sqrt(1 - k2 * x)
    lo, hi = 0.5, 0.999999
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        if f(lo) * f(mid) <= 0:
            hi = mid
        else:
            lo = mid
    return cbar, cp, cs, cs * math.sqrt(0.5 * (lo + hi))


def slope(pts):
    n = len(pts)
    mt = sum(a for a, _ in pts) / n
    my = sum(b for _, b in pts) / n
    den = sum((a - mt) ** 2 for a, _ in pts)
    return None if den <= 0 else abs(sum((a - mt) * (b - my) for a, b in pts) / den)


def main(argv):
    if argv and argv[0] == "--waves":
        e, rho = map(float, argv[1].split(","))
        print("# bar longitudinal shear Rayleigh (m/s; plane stress, nu = 1/3)")
        print("%.0f %.0f %.0f %.0f" % waves(e, rho))
        return
    opts = {}
    pos = []
    k = 0
    while k < len(argv):
        if argv[k] in ("--points", "--cmax"):
            opts[argv[k]] = float(argv[k + 1])
            k += 2
        else:
            pos.append(argv[k])
            k += 1
    path, col = pos[0], int(pos[1]) - 1
    rows = [list(map(float, l.split())) for l in open(path) if l.strip() and not l.startswith('#')]
    rows = [(r[0], r[col]) for r in rows if r[col] != 0.0]
    dedup = []
    for r in rows:  # a stage boundary may repeat a sample
        if not dedup or r[0] > dedup[-1][0]:
            dedup.append(r)
    rows = dedup
    if not opts:
        window = float(pos[2]) if len(pos) > 2 else 4e-6
        print('# time (s)  tip speed (m/s)')
        for t, _ in rows:
            pts = [(a, b) for a, b in rows if abs(a - t) <= window / 2]
            if len(pts) < 3:
                continue
            v = slope(pts)
            if v is not None:
                print('%.9g %.6g' % (t, v))
        return
    n = int(opts.get("--points", 7))
    h = n // 2
    cmax = opts.get("--cmax", math.inf)
    # stretches of one moving tip: split where a step is faster than cmax
    segs, jumps = [[]], []
    for r in rows:
        if segs[-1]:
            (t0, y0) = segs[-1][-1]
            if abs(r[1] - y0) > cmax * (r[0] - t0):
                jumps.append((r[0], abs(r[1] - y0) / (r[0] - t0)))
                segs.append([])
        segs[-1].append(r)
    out, dropped = [], []
    for s in segs:
        for i in range(h, len(s) - h):
            v = slope(s[i - h:i + h + 1])
            if v is None:
                continue
            if v > cmax:
                dropped.append((s[i][0], v))
            else:
                out.append((s[i][0], v))
    print('# time (s)  tip speed (m/s): least-squares slope over %d consecutive tip samples,' % n)
    print('# windows within stretches where no step exceeds %g m/s' % cmax)
    for t, v in jumps:
        print('# jump at t = %.4g us: %.0f m/s (not a tip moving: another crack takes the lead, or '
              'the damage front jumps within a horizon), no window across it'
              % (t * 1e6, v))
    for t, v in dropped:
        print('# left out: t = %.4g us, %.0f m/s > %g m/s' % (t * 1e6, v, cmax))
    if dropped:
        print('crack_speed.py: %s: %d fitted speeds above %g m/s left out (see the header)'
              % (path, len(dropped), cmax), file=sys.stderr)
    for t, v in out:
        print('%.9g %.6g' % (t, v))


if __name__ == "__main__":
    main(sys.argv[1:])

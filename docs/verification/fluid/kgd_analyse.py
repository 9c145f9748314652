#!/usr/bin/python3
"""Compare a rate-controlled run (in.kgd) with the closed forms of a periodic row of cracks.
usage: kgd_analyse.py TAG a0 [dx]   (reads kgd_TAG.dat, ref_TAG.dump, broken_TAG.local)"""
import math, sys
import numpy as np

E, K = 8.58e9, 0.99e6


def closed(V, a0, b, K=K):
    """LEFM, volume control: before growth p = V / C(a0); after, K(a, p) = K_IC and V(a, p) = V."""
    th0 = math.pi * a0 / (2 * b)
    C0 = -16 * b * b * math.log(math.cos(th0)) / (math.pi * E)    # V/p at a0
    pc = K / math.sqrt(2 * b * math.tan(th0))
    if V <= pc * C0:
        return V / C0, a0
    def vol(a):
        th = math.pi * a / (2 * b)
        p = K / math.sqrt(2 * b * math.tan(th))
        return -16 * p * b * b * math.log(math.cos(th)) / (math.pi * E), p
    lo, hi = a0, 0.91 * b    # V(a) rises to its maximum at a = 0.91 b (then unstable)
    if V >= vol(hi)[0]:
        return float('nan'), float('nan')
    for _ in range(80):
        mid = 0.5 * (lo + hi)
        if vol(mid)[0] < V: lo = mid
        else: hi = mid
    return vol(lo)[1], lo


def load(tag):
    d = np.loadtxt(f'kgd_{tag}.dat')
    if d.shape[1] > 10:    # column 11: the pressure averaged over the output interval: use it
        d = d.copy(); d[:, 2], d[:, 10] = d[:, 10].copy(), d[:, 2].copy()
        d = d[1:]    # (step 0 has no average yet)
    return d


def tip_extent(tag, a0):
    """half-length from the broken bonds that cross the crack line (reference positions), per time"""
    ref = {}
    with open(f'ref_{tag}.dump') as f:
        lines = f.readlines()
    i = lines.index(next(l for l in lines if l.startswith('ITEM: BOX'))) + 1
    xlo, xhi = map(float, lines[i].split()[:2]); L = xhi - xlo
    ylo, yhi = map(float, lines[i + 1].split()[:2])
    start = lines.index(next(l for l in lines if l.startswith('ITEM: ATOMS'))) + 1
    for l in lines[start:]:
        s = l.split(); ref[int(s[0])] = (float(s[1]), float(s[2]))
    ys = sorted(set(round(v[1], 9) for v in ref.values()))
    yc = 0.5 * (ys[len(ys) // 2 - 1] + ys[len(ys) // 2])
    xc0 = 0.5 * (xlo + xhi)
    rows = []
    with open(f'broken_{tag}.local') as f:
        for l in f:
            if l.startswith('ITEM') or len(l.split()) < 8: continue
            s = l.split(); i1, i2, t = int(s[0]), int(s[1]), float(s[2])
            (x1, y1), (x2, y2) = ref[i1], ref[i2]
            dxb = x2 - x1
            if dxb > 0.5 * L: dxb -= L
            if dxb < -0.5 * L: dxb += L
            if (y1 - yc) * (y2 - yc) >= 0: rows.append((t, None)); continue    # off the line
            xcr = x1 + (yc - y1) * dxb / (y2 - y1)
            rows.append((t, xcr - xc0))    # signed: right tip > 0, left tip < 0
    return rows, yc


def extent_at(rows, a0, t):
    """mean of the two tips' farthest crossing points (the notch's own ends: a0)"""
    on = [r for tt, r in rows if tt <= t and r is not None]
    right = max([a0] + [r for r in on if r > 0])
    left = max([a0] + [-r for r in on if r < 0])
    return 0.5 * (right + left)


if __name__ == '__main__':
    tag, a0 = sys.argv[1], float(sys.argv[2])
    b = 2 * a0
    d = load(tag)
    rows, yc = tip_extent(tag, a0)
    off = sum(1 for _, r in rows if r is None)
    print(f'# {tag}: a0 {a0} b {b}; grown broken bonds {len(rows)} ({off} not across the crack line)')
    th0 = math.pi * a0 / (2 * b)
    pc = K / math.sqrt(2 * b * math.tan(th0))
    Vc = -16 * pc * b * b * math.log(math.cos(th0)) / (math.pi * E)
    ip = d[:, 2].argmax()
    print(f'# peak p (interval mean where logged) {d[ip,2]:.4e} Pa at V {d[ip,3]:.4e} (V/Vc {d[ip,3]/Vc:.3f}); LEFM pc {pc:.4e} (ratio {d[ip,2]/pc:.4f}), isolated crack {K/math.sqrt(math.pi*a0):.4e}')
    first = min([tt for tt, r in rows], default=float('nan'))
    print(f'# first grown bond breaks at t {first:.4e}')
    # initiation: the pressure when the first grown bond breaks
    k0 = np.searchsorted(d[:, 1], first)
    print(f'# initiation p {d[min(k0, len(d)-1), 2]:.4e} Pa (/pc {d[min(k0, len(d)-1), 2]/pc:.4f}) at V/Vc {d[min(k0, len(d)-1), 4]/Vc:.3f}')
    mis = np.abs(d[:, 4] - d[:, 3]) / np.maximum(d[:, 4], 1e-300)
    print(f'# largest |Vinj - V|/Vinj {mis.max():.2e}; rows with p = 0 after growth starts: {int(np.sum((d[:, 2] == 0) & (d[:, 1] > first)))} of {int(np.sum(d[:, 1] > first))}')
    C0 = -16 * b * b * math.log(math.cos(th0)) / (math.pi * E)
    def a_compliance(V, p):
        if p <= 0: return float('nan')
        lo, hi = 1e-9, 0.999 * b
        for _ in range(80):
            mid = 0.5 * (lo + hi)
            if -16 * b * b * math.log(math.cos(math.pi * mid / (2 * b))) / (math.pi * E) < V / p: lo = mid
            else: hi = mid
        return lo
    print('# window means over V/Vc +- 0.05; a_C: the crack length of the LEFM compliance V/p; K_app = p sqrt(2b tan(pi a/2b))')
    print('| V/Vc | p PD (MPa) | p LEFM (MPa) | p error (%) | a wet = f_fl[3]/2 (mm) | a broken bonds (mm) | a LEFM (mm) | a wet error (%) | a bonds error (%) | a_C (mm) | K_app/K_IC (a bonds) | K_app/K_IC (a_C) | wet particles |')
    print('|---|---|---|---|---|---|---|---|---|---|---|---|---|')
    for f in [0.5, 1.0, 1.2, 1.4, 1.6, 1.8, 2.0]:
        sel = np.abs(d[:, 4] / Vc - f) <= 0.05
        if not sel.any(): continue
        V = d[sel, 4].mean(); pm = d[sel, 2].mean()
        pl, al = closed(V, a0, b)
        aw = 0.5 * d[sel, 5].mean()
        ab = np.mean([extent_at(rows, a0, t) for t in d[sel, 1][::max(1, int(sel.sum()) // 20)]])
        aC = np.nanmean([a_compliance(v, p) for v, p in zip(d[sel, 3], d[sel, 2])])
        Kb = pm * math.sqrt(2 * b * math.tan(math.pi * ab / (2 * b))) / K
        KC = pm * math.sqrt(2 * b * math.tan(math.pi * aC / (2 * b))) / K
        print(f'| {V/Vc:.2f} | {pm/1e6:.3f} | {pl/1e6:.3f} | {100*(pm/pl-1):+.1f} | {1e3*aw:.2f} | {1e3*ab:.2f} | {1e3*al:.2f} | {100*(aw/al-1):+.1f} | {100*(ab/al-1):+.1f} | {1e3*aC:.2f} | {Kb:.3f} | {KC:.3f} | {d[sel, 7].mean():.0f} |')

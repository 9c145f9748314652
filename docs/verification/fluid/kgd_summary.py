#!/usr/bin/python3
"""One line per rate run: peak and initiation pressure against p_c, apparent toughness during
growth, energy balance (W = U + D + damped), volume mismatch; markdown."""
import math, sys
import numpy as np
import kgd_analyse as ka

E, K = 8.58e9, 0.99e6
G0 = K * K / E
print('| run | dx (mm) | a0/delta | Q (m^2/s) | damping | steps | wall (s) | p at first grown break / p_c | peak p / p_c | V at peak / V_c | K_app / K_IC, V/V_c 1.3-2.0 (a from bonds) | same (a_C from V/p) | D / (G0 x new crack length) | damped + kinetic / W at 2 V_c | max abs(V_inj - V) / V_inj | steps with p = 0 |')
print('|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|')
for tag in sys.argv[1:]:
    na = int(tag.split('_')[0][2:]); dx = float(tag.split('_')[1][2:]); Q = tag.split('_')[2][1:]; g = tag.split('_')[3][1:]
    a0 = na * dx; b = 2 * a0
    d = ka.load(tag); raw = np.loadtxt(f'kgd_{tag}.dat')
    rows, _ = ka.tip_extent(tag, a0)
    th0 = math.pi * a0 / (2 * b)
    pc = K / math.sqrt(2 * b * math.tan(th0))
    C0 = -16 * b * b * math.log(math.cos(th0)) / (math.pi * E); Vc = pc * C0
    first = min(t for t, r in rows)
    # initiation: the interval mean p of the interval in which the first grown bond broke
    k0 = np.searchsorted(d[:, 1], first)
    ip = d[:, 2].argmax()
    Ka, KC = [], []
    for k in range(len(d)):
        f = d[k, 4] / Vc
        if 1.3 <= f <= 2.0 and d[k, 2] > 0:
            a = ka.extent_at(rows, a0, d[k, 1])
            Ka.append(d[k, 2] * math.sqrt(2 * b * math.tan(math.pi * a / (2 * b))) / K)
            lo, hi = 1e-9, 0.999 * b
            for _ in range(60):
                mid = 0.5 * (lo + hi)
                if -16 * b * b * math.log(math.cos(math.pi * mid / (2 * b))) / (math.pi * E) < d[k, 3] / d[k, 2]: lo = mid
                else: hi = mid
            KC.append(d[k, 2] * math.sqrt(2 * b * math.tan(math.pi * lo / (2 * b))) / K)
    k2 = np.argmin(abs(d[:, 4] - 2.0 * Vc))
    a2 = ka.extent_at(rows, a0, d[k2, 1])
    D = d[k2, 9]; W = d[k2, 6]; U = 0.5 * d[k2, 2] * d[k2, 3]
    mis = np.max(np.abs(raw[1:, 4] - raw[1:, 3]) / raw[1:, 4])
    nz = int(np.sum(raw[:, 2] == 0))
    wall = open(f'logs/time_kgd_{tag}').read().strip()
    steps = int(open(f'logs/kgd_{tag}.log').read().split('KGD setup')[-1].split('steps')[1].split()[0])
    print(f'| {tag} | {dx*1e3:.2f} | {a0/(4*dx):.0f} | {Q} | {g} | {steps} | {wall} | {d[min(k0,len(d)-1),2]/pc:.3f} | {d[ip,2]/pc:.3f} | {d[ip,4]/Vc:.2f} | {np.mean(Ka):.3f} +- {np.std(Ka):.3f} | {np.mean(KC):.3f} | {D/(G0*2*(a2-a0)):.3f} | {(W-U-D)/W:.3f} | {mis:.1e} | {nz} (of {len(raw)} logged) |')

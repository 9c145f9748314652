#!/usr/bin/python3
"""p(V) and a(V) of the rate-controlled PD runs (in.kgd) against the closed forms of a periodic
row of cracks (Koiter; Tada, Paris and Irwin) with K = K_IC: draws fluid_kgd.png.
usage: /usr/bin/python3 plot_fluid_kgd.py   (in docs/verification/fluid, after kgd3.sh)"""
import math
import numpy as np
import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt
import kgd_analyse as ka

E, K = 8.58e9, 0.99e6
panels = [
    (0.008, [('na16_dx0.5e-3_Q1.5e-4_g4e8', 'PD, dx 0.5 mm, delta 2 mm (a0/delta 4)', 'C0'),
             ('na32_dx0.25e-3_Q1.5e-4_g4e8', 'PD, dx 0.25 mm, delta 1 mm (a0/delta 8)', 'C1')]),
    (0.004, [('na8_dx0.5e-3_Q1.5e-4_g4e8', 'PD, dx 0.5 mm, delta 2 mm (a0/delta 2)', 'C2')]),
]
fig, ax = plt.subplots(2, 2, figsize=(12, 8.5), sharex='col')
for col, (a0, runs) in enumerate(panels):
    b = 2 * a0
    th0 = math.pi * a0 / (2 * b)
    pc = K / math.sqrt(2 * b * math.tan(th0))
    Vc = -16 * pc * b * b * math.log(math.cos(th0)) / (math.pi * E)
    Vs = np.linspace(1e-3 * Vc, 2.13 * Vc, 400)
    cf = [ka.closed(v, a0, b) for v in Vs]
    ax[0, col].plot(Vs * 1e6, [c[0] / 1e6 for c in cf], 'k-', lw=2.2, label='closed form, periodic row (K = K_IC)')
    ax[1, col].plot(Vs * 1e6, [c[1] * 1e3 for c in cf], 'k-', lw=2.2, label='closed form, periodic row (K = K_IC)')
    # the same with the apparent toughness of the PD runs during growth (docs: K_app = 1.2 K_IC)
    cf12 = [ka.closed(v, a0, b, 1.2 * K) for v in Vs * 1.2]
    ax[0, col].plot(Vs * 1.2 * 1e6, [c[0] / 1e6 for c in cf12], 'k--', lw=1.0, label='closed form, periodic row, K = 1.2 K_IC')
    ax[1, col].plot(Vs * 1.2 * 1e6, [c[1] * 1e3 for c in cf12], 'k--', lw=1.0, label='closed form, periodic row, K = 1.2 K_IC')
    # isolated crack in an infinite plate (KGD, toughness dominated), for scale
    Vi = Vs[Vs > 2 * math.pi * (K / math.sqrt(math.pi * a0)) * a0 ** 2 / E]
    ai = (E * Vi / (2 * math.sqrt(math.pi) * K)) ** (2 / 3)
    ax[0, col].plot(Vi * 1e6, K / np.sqrt(math.pi * ai) / 1e6, 'k:', lw=1.2, label='isolated crack, infinite plate (KGD)')
    for tag, name, c in runs:
        d = ka.load(tag)
        rows, _ = ka.tip_extent(tag, a0)
        ax[0, col].plot(d[:, 4] * 1e6, d[:, 2] / 1e6, '-', color=c, lw=1.0, label=name + ': f_fl[1] (50-step mean)')
        ax[1, col].plot(d[:, 4] * 1e6, d[:, 5] / 2 * 1e3, '-', color=c, lw=1.0, label=name + ': f_fl[3]/2 (wetted)')
        ab = [ka.extent_at(rows, a0, t) for t in d[:, 1]]
        ax[1, col].plot(d[:, 4] * 1e6, np.array(ab) * 1e3, '--', color=c, lw=1.0, label=name + ': broken-bond extent')
    ax[0, col].axhline(pc / 1e6, color='gray', lw=0.6)
    ax[0, col].set_title(f'a0 = {a0*1e3:.0f} mm, period 2b = {2*b*1e3:.0f} mm, plate height {4*b*1e3:.0f} mm, m = 4')
    ax[0, col].set_ylabel('fluid pressure p (MPa)')
    ax[1, col].set_ylabel('crack half-length a (mm)')
    ax[1, col].set_xlabel('injected volume V (mm$^2$ per unit thickness, i.e. 10$^{-6}$ m$^2$)')
    for r in (0, 1):
        ax[r, col].grid(alpha=0.3)
        ax[r, col].legend(fontsize=7.5, loc='upper left' if r else 'lower right')
    ax[0, col].set_ylim(0, None)
fig.suptitle('fix peri/shale/fluid rate 1.5e-4 m$^2$/s, Longmaxi shale (E = 8.58 GPa, K$_{IC}$ = 0.99 MPa m$^{1/2}$, plane stress), fix viscous 4e8', fontsize=10)
fig.tight_layout()
fig.savefig('../../verification_fluid_kgd.png', dpi=130)
print('wrote docs/verification_fluid_kgd.png')

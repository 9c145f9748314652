#!/usr/bin/env python3
"""Scene S3 swept over the flaw angle beta from Python, through LAMMPS's own
Python module (the `lammps` package of the LAMMPS source in use, over a
shared liblammps that loads PERI_SHALE as a plugin).

For every beta it runs this folder's in.s3 (its variables set from here),
then reads as numpy arrays, straight from the running LAMMPS: the per-atom
damage (compute dmg) and positions, the crack-tip computes' global vectors
(compute tips1, tips2) and their branch tips (local arrays), the broken-bond
count (compute nb), the energy-balance residual (variable residual) and the
time, and the deck's crack-tip history file. It draws one summary figure
with matplotlib (damage maps at the end of each run: viridis, one colour
bar, axes in mm, the time, the flaws, the ply interface and ply 1's branch
tips; and the ply-1 tip height against time) and prints a table.

usage: sweep.py [--betas 0 15 30 45 60] [--dx 0.5e-3] [--tend 120e-6]
                [--out figs/s3_sweep.png] [--short]
--short: the quick check run by ctest (dx 1.5 mm, 30 us, beta 0 and 45).

Paths: the build folder is ../../build (or $PERI_SHALE_BUILD); the module
is in BUILD/python, the plugin is BUILD/peri_shaleplugin.so.
"""
import argparse
import os
import sys
import tempfile

# (this process is an Open MPI singleton: without the helper daemon that
# Open MPI 4 would start for it, see ../launcher.sh)
os.environ.setdefault('OMPI_MCA_ess_singleton_isolated', '1')
# (and, one process on one machine, Open MPI's ob1 layer without probing
# for UCX first: 0.2 s less per start)
os.environ.setdefault('OMPI_MCA_pml', 'ob1')
HERE = os.path.dirname(os.path.abspath(__file__))
BUILD = os.environ.get('PERI_SHALE_BUILD', os.path.join(HERE, '..', '..', 'build'))
sys.path.insert(0, os.path.join(BUILD, 'python'))

import numpy as np  # noqa: E402
from lammps import (LMP_STYLE_ATOM, LMP_STYLE_GLOBAL, LMP_STYLE_LOCAL,  # noqa: E402
                    LMP_TYPE_ARRAY, LMP_TYPE_VECTOR, lammps)


def run_case(beta, dx, tend, workdir):
    """one S3 run; returns a dict of numpy arrays and numbers"""
    lmp = lammps(name='plain', cmdargs=['-log', 'none', '-screen', 'none', '-nocite'])
    try:
        lmp.command('plugin load ' + os.path.join(BUILD, 'peri_shaleplugin.so'))
        out = os.path.join(workdir, 's3_beta%g' % beta)
        for name, value in (('beta', beta), ('dx', dx), ('tend', tend), ('images', 0),
                            ('out', out)):
            lmp.command('variable %s index %s' % (name, value))
        cwd = os.getcwd()
        os.chdir(HERE)    # the deck names the material file relative to here
        try:
            lmp.file('in.s3')
        finally:
            os.chdir(cwd)
        nlocal = lmp.extract_global('nlocal')
        x = np.array(lmp.numpy.extract_atom('x')[:nlocal, :2])
        damage = np.array(lmp.numpy.extract_compute('dmg', LMP_STYLE_ATOM, LMP_TYPE_ARRAY)[:, 0])
        tips1 = np.array(lmp.numpy.extract_compute('tips1', LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR))
        tips2 = np.array(lmp.numpy.extract_compute('tips2', LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR))
        branch1 = lmp.numpy.extract_compute('tips1', LMP_STYLE_LOCAL, LMP_TYPE_ARRAY)
        branch1 = np.zeros((0, 6)) if branch1 is None else np.array(branch1).reshape(-1, 6)
        broken = lmp.numpy.extract_compute('nb', LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR)[1]
        residual = lmp.extract_variable('residual')
        time = lmp.get_thermo('time')
        history = np.loadtxt(out + '_tips.dat', comments='#', ndmin=2)
    finally:
        lmp.close()
    return dict(beta=beta, x=x, damage=damage, tips1=tips1, tips2=tips2, branch1=branch1,
                broken=float(broken), residual=float(residual), history=history,
                time=float(time))


def arrival(history, y):
    """first time the ply-1 tip is at or above y (s), nan if never"""
    hit = history[(history[:, 1] > 0) & (history[:, 3] >= y)]
    return hit[0, 0] if len(hit) else float('nan')


W, H = 75e-3, 150e-3  # the deck's plate (m)


def damage_image(x, damage, dx):
    """The damage on the deck's square lattice: each particle fills the cell
    of spacing dx it sits in (its reference cell while strains are small;
    an opened crack can leave a cell empty: NaN, drawn as background)."""
    nx, ny = int(round(W / dx)), int(round(H / dx))
    img = np.full((ny, nx), np.nan)
    i = np.clip(np.floor(x[:, 0] / dx).astype(int), 0, nx - 1)
    j = np.clip(np.floor(x[:, 1] / dx).astype(int), 0, ny - 1)
    order = np.argsort(damage)  # where two share a cell, the larger damage shows
    img[j[order], i[order]] = damage[order]
    return img


def flaws(beta, flaw=15e-3, bridge=15e-3):
    """The deck's two flaws at alpha = 90 deg (m): inner tips one above the
    other, bridge apart about the plate centre, each flaw 15 mm long."""
    c, s = np.cos(np.radians(beta)), np.sin(np.radians(beta))
    ux, uy = W / 2, H / 2 + bridge / 2
    lx, ly = W / 2, H / 2 - bridge / 2
    return [((ux, ux + flaw * c), (uy, uy + flaw * s)), ((lx, lx - flaw * c), (ly, ly - flaw * s))]


def figure(results, path, dx):
    """Damage maps at the end of each run (viridis, one colour bar, axes in
    mm, the flaws and the ply interface, ply 1's branch tips) and the
    ply-1 tip height against time."""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.patheffects as pe
    import matplotlib.pyplot as plt
    from matplotlib import colormaps
    n = len(results)
    fig = plt.figure(figsize=(2.1 * n + 6.0, 5.6))
    # maps, colour bar, a gap for the bar's label and the plot's y axis, plot
    gs = fig.add_gridspec(1, n + 3, width_ratios=[1] * n + [0.07, 0.6, 2.1], wspace=0.12,
                          left=0.05, right=0.985, top=0.83, bottom=0.18)
    cmap = colormaps['viridis'].copy()
    cmap.set_bad('0.82')  # opened cracks (an empty cell)
    halo = [pe.Stroke(linewidth=3.0, foreground='black'), pe.Normal()]
    im = None
    for k, r in enumerate(results):
        ax = fig.add_subplot(gs[0, k])
        img = damage_image(r['x'], r['damage'], dx)
        im = ax.imshow(img, origin='lower', extent=(0, W * 1e3, 0, H * 1e3), cmap=cmap,
                       vmin=0.0, vmax=1.0, interpolation='nearest')
        for fx, fy in flaws(r['beta']):
            ax.plot(np.array(fx) * 1e3, np.array(fy) * 1e3, color='white', lw=1.4,
                    path_effects=halo, solid_capstyle='butt')
        ax.axhline(H / 2 * 1e3, color='white', lw=1.0, ls=(0, (4, 2)), path_effects=halo)
        if len(r['branch1']):
            ax.plot(r['branch1'][:, 1] * 1e3, r['branch1'][:, 2] * 1e3, '^', color='magenta',
                    mec='white', mew=0.6, ms=5)
        ax.set_xlim(0, W * 1e3)
        ax.set_ylim(0, H * 1e3)
        ax.set_aspect('equal')
        ax.set_title('β = %g°, t = %.4g µs' % (r['beta'], r['time'] * 1e6), fontsize=9)
        ax.set_xlabel('x (mm)', fontsize=9)
        ax.tick_params(labelsize=8)
        if k == 0:
            ax.set_ylabel('y (mm)', fontsize=9)
        else:
            ax.tick_params(labelleft=False)
    cax = fig.add_subplot(gs[0, n])
    cb = fig.colorbar(im, cax=cax)
    cb.set_label('damage (fraction of broken bonds)', fontsize=9)
    cb.ax.tick_params(labelsize=8)
    ax = fig.add_subplot(gs[0, n + 2])
    for r in results:
        h = r['history']
        grown = h[:, 1] > 0
        ax.plot(h[grown, 0] * 1e6, h[grown, 3] * 1e3, lw=1.6, label='β = %g°' % r['beta'])
    ax.axhline(H * 1e3, color='0.35', ls=':', lw=1.0)
    ax.text(0.02, H * 1e3 + 0.8, 'top edge', transform=ax.get_yaxis_transform(), fontsize=8,
            color='0.3', va='bottom')
    ax.set_ylim(top=H * 1e3 + 6)
    ax.set_xlabel('time t (µs)')
    ax.set_ylabel('ply 1: highest damaged particle y (mm)')
    ax.grid(alpha=0.3)
    ax.legend(loc='lower right', fontsize=8.5)
    from matplotlib.lines import Line2D
    keys = [Line2D([], [], color='white', lw=1.4, path_effects=halo, label='flaw'),
            Line2D([], [], color='white', lw=1.0, ls=(0, (4, 2)), path_effects=halo,
                   label='ply interface (y = 75 mm)'),
            Line2D([], [], ls='none', marker='^', color='magenta', mec='white', mew=0.6, ms=5,
                   label='branch tips in ply 1 (compute peri/shale/crack/tips)')]
    fig.legend(handles=keys, loc='lower left', bbox_to_anchor=(0.05, 0.0), ncol=3, fontsize=8.5,
               frameon=True, facecolor='0.75', edgecolor='0.4')
    fig.suptitle('S3 two-ply shale, step compression σ0 = 11 MPa, dx = %.3g mm, through the '
                 'Python module:\ndamage at the end of each run (left) and the ply-1 crack tip '
                 'against time (right)' % (dx * 1e3), fontsize=10.5)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main():
    p = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    p.add_argument('--betas', type=float, nargs='+', default=[0, 15, 30, 45, 60])
    p.add_argument('--dx', default='0.5e-3')
    p.add_argument('--tend', default='120e-6')
    p.add_argument('--out', default=os.path.join(HERE, 'figs', 's3_sweep.png'))
    p.add_argument('--short', action='store_true')
    a = p.parse_args()
    if a.short:
        a.betas, a.dx, a.tend = [0, 45], '1.5e-3', '30e-6'
    with tempfile.TemporaryDirectory() as work:
        results = [run_case(b, a.dx, a.tend, work) for b in a.betas]
    print('| beta (deg) | particles | max damage | cracks ply 1 / ply 2 | branch tips ply 1 '
          '| broken bonds | ply-1 tip at y = 140 mm (us) | energy residual |')
    print('|---|---|---|---|---|---|---|---|')
    for r in results:
        print('| %g | %d | %.3f | %d / %d | %d | %d | %.1f | %.2f%% |' % (
            r['beta'], len(r['damage']), r['damage'].max(), r['tips1'][0], r['tips2'][0],
            len(r['branch1']), r['broken'], arrival(r['history'], 0.140) * 1e6,
            100 * r['residual']))
    figure(results, a.out, float(a.dx))
    ok = all(r['residual'] < 0.05 and r['broken'] > 0 and len(r['damage']) == len(r['x'])
             for r in results)
    print('CHECK sweep: %d runs, %s (figure %s)' % (len(results), 'ok' if ok else 'FAIL', a.out))
    return 0 if ok else 1


if __name__ == '__main__':
    sys.exit(main())

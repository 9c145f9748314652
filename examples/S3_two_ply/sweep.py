#!/usr/bin/env python3
"""Scene S3 swept over the flaw angle beta from Python, through LAMMPS's own
Python module (the `lammps` package of the LAMMPS source in use, over a
shared liblammps that loads PERI_SHALE as a plugin).

For every beta it runs this folder's in.s3 (its variables set from here),
then reads as numpy arrays, straight from the running LAMMPS: the per-atom
damage (compute dmg) and positions, the crack-tip computes' global vectors
(compute tips1, tips2) and their branch tips (local arrays), the broken-bond
count (compute nb) and the energy-balance residual (variable residual), and
the deck's crack-tip history file. It draws one summary figure (damage maps
and the ply-1 tip height against time) with matplotlib and prints a table.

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
        history = np.loadtxt(out + '_tips.dat', comments='#', ndmin=2)
    finally:
        lmp.close()
    return dict(beta=beta, x=x, damage=damage, tips1=tips1, tips2=tips2, branch1=branch1,
                broken=float(broken), residual=float(residual), history=history)


def arrival(history, y):
    """first time the ply-1 tip is at or above y (s), nan if never"""
    hit = history[(history[:, 1] > 0) & (history[:, 3] >= y)]
    return hit[0, 0] if len(hit) else float('nan')


def figure(results, path):
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    n = len(results)
    fig, axes = plt.subplots(1, n + 1, figsize=(2.4 * n + 4.5, 5.2),
                             gridspec_kw={'width_ratios': [1] * n + [1.9]})
    for ax, r in zip(axes[:n], results):
        order = np.argsort(r['damage'])
        ax.scatter(r['x'][order, 0] * 1e3, r['x'][order, 1] * 1e3, c=r['damage'][order],
                   s=1.0, cmap='inferno', vmin=0.0, vmax=1.0, linewidths=0)
        if len(r['branch1']):
            ax.plot(r['branch1'][:, 1] * 1e3, r['branch1'][:, 2] * 1e3, 'c^', ms=5)
        ax.set_aspect('equal')
        ax.set_title('beta = %g deg' % r['beta'], fontsize=10)
        ax.set_xticks([])
        ax.set_yticks([])
    ax = axes[n]
    for r in results:
        h = r['history']
        grown = h[:, 1] > 0
        ax.plot(h[grown, 0] * 1e6, h[grown, 3] * 1e3, lw=2, label='beta %g' % r['beta'])
    ax.set_xlabel('time (us)')
    ax.set_ylabel('ply 1: highest crack tip y (mm)')
    ax.legend(loc='upper left', fontsize=9)
    ax.grid(alpha=0.3)
    fig.suptitle('S3 two-ply shale through the Python module: damage at the end '
                 '(cyan: branch tips in ply 1)', fontsize=11)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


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
    figure(results, a.out)
    ok = all(r['residual'] < 0.05 and r['broken'] > 0 and len(r['damage']) == len(r['x'])
             for r in results)
    print('CHECK sweep: %d runs, %s (figure %s)' % (len(results), 'ok' if ok else 'FAIL', a.out))
    return 0 if ok else 1


if __name__ == '__main__':
    sys.exit(main())

#!/usr/bin/env python3
"""Scene S7's summary from the load histories (*_load.dat) and damage dumps
(*_damage.dump) in the current folder (see README.md and run.sh):
  runs s7_homogeneous, s7_k{K}_seed{S}: the disc to the split (10 000 broken
      bonds); s7long_*: the same to the end of the run (250 us);
      s7_kE3_seed{S}, s7_kS3_seed{S}: only the modulus or only the strength
      factors Weibull of shape 3
  FIGS/s7_strength.png: the Brazilian strength 2P/(pi D h) against the
      Weibull shape, every seed and the mean +- one standard deviation;
  FIGS/s7_damage_maps.png: damage at the split, the homogeneous disc and
      seed 1 of each shape; FIGS/s7_all_maps.png: all 30 heterogeneous runs;
  FIGS/s7_load_time.png: the load at the platens against time;
  Markdown tables FIGS/s7_table.md (per shape), s7_runs.md (per run: the
      strength and the failure pattern), s7_patterns.md (the failure
      pattern's measures per shape), s7_factors.md (the two factors apart);
      also printed.
usage: s7_plots.py FIGS
"""
import math, os, statistics, sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..'))
import disc_maps  # noqa: E402
from disc_maps import read_dump  # noqa: E402

SHAPES = (3, 6, 12)
SEEDS = tuple(range(1, 11))
MAP_SEED = 1            # the seed of the damage-map figure (each shape)
DX = 0.5                # particle spacing (mm)
R = 25.0                # disc radius (mm)
CRACK = 0.35            # damage above which a particle counts as cracked
INIT = 100              # crack initiation: 100 broken bonds (1 % of the split)


def load(path):
    return [list(map(float, l.split())) for l in open(path) if l.strip() and not l.startswith('#')]


def summary(rows):
    """peak load (N), its stress 2P/(pi D h) (Pa) and time (s); the stress at
    crack initiation (INIT broken bonds); the load at the stop over the peak;
    the two platens' loads at the peak"""
    peak = max(rows, key=lambda r: r[1])
    init = next((r for r in rows if r[3] >= INIT), rows[-1])
    return dict(P=peak[1], sig=peak[2], t=peak[0], sig_init=init[2], t_init=init[0],
                broken=rows[-1][3], t_stop=rows[-1][0], stop=rows[-1][1] / peak[1],
                bal=abs(peak[4] - peak[5]) / peak[1])


def pattern(path):
    """the failure pattern from the damage at the split (x, y in mm; load
    along y): the central crack (cracked particles within 12 mm of the
    loading diameter on every particle row with |y| <= 10 mm), its largest
    offset from the diameter there (the mean x of a row's cracked particles),
    the X's arms (cracked particles in each quadrant with |y| > 15 mm) and
    their balance (smallest / largest), and the scattered damage (particles
    with damage > 0.2 farther than 13 mm from the loading diameter, outside
    the X)"""
    import numpy as np
    d = read_dump(path)
    x, y, dmg = d['x'] * 1e3, d['y'] * 1e3, d['c_dmg[1]']
    cr = dmg > CRACK
    row = np.round(y / DX).astype(int)
    offs, missing = [], 0
    for r in range(-int(10 / DX), int(10 / DX) + 1):
        c = (row == r) & (np.abs(x) < 12) & cr
        if not c.any():
            missing += 1
            continue
        offs.append(x[c].mean())
    arms = [int(np.sum(cr & (np.sign(x) == sx) & (np.sign(y) == sy) & (np.abs(y) > 15)))
            for sy in (1, -1) for sx in (-1, 1)]
    narms = sum(a >= 5 for a in arms)
    out = dict(cracked=int(cr.sum()), central=(missing == 0), missing=missing,
               offset=max(abs(o) for o in offs) if offs else float('nan'),
               arms=arms, narms=narms, balance=min(arms) / max(max(arms), 1),
               scattered=int(np.sum((dmg > 0.2) & (np.abs(x) > 13))))
    if out['central'] and narms == 4:
        words = 'central crack forked into an X'
    elif out['central']:
        words = 'central crack, %d arm%s' % (narms, '' if narms == 1 else 's')
    else:
        words = 'no continuous central crack (%d rows without)' % missing
    out['words'] = words
    return out


def stats(v):
    m = statistics.mean(v)
    s = statistics.stdev(v) if len(v) > 1 else float('nan')
    return dict(mean=m, sd=s, cv=s / m, min=min(v), max=max(v), n=len(v))


def name(k, s, long=False, which=''):
    return 's7%s_k%s%d_seed%d' % ('long' if long else '', which, k, s)


def collect():
    data = {}
    for pre in ('s7', 's7long'):
        f = pre + '_homogeneous_load.dat'
        if os.path.exists(f):
            data[pre, 0, 0] = summary(load(f))
    for k in SHAPES:
        for s in SEEDS:
            for long in (False, True):
                f = name(k, s, long) + '_load.dat'
                if os.path.exists(f):
                    data['s7long' if long else 's7', k, s] = summary(load(f))
    for which in ('E', 'S'):
        for s in SEEDS:
            f = name(3, s, which=which) + '_load.dat'
            if os.path.exists(f):
                data['s7' + which, 3, s] = summary(load(f))
    return data


# --------------------------------------------------------------- tables

def shape_table(data):
    hom = data.get(('s7', 0, 0))
    homl = data.get(('s7long', 0, 0))
    lines = ['| Weibull shape k | runs | mean (MPa) | standard deviation (MPa) | '
             'coefficient of variation | min (MPa) | max (MPa) | homogeneous (MPa) | '
             'mean / homogeneous | to 250 us: mean +- sd (MPa) | crack initiation: mean +- sd (MPa) |',
             '|---|---|---|---|---|---|---|---|---|---|---|']
    for k in SHAPES:
        v = [data['s7', k, s]['sig'] / 1e6 for s in SEEDS if ('s7', k, s) in data]
        if not v:
            continue
        st = stats(v)
        vl = [data['s7long', k, s]['sig'] / 1e6 for s in SEEDS if ('s7long', k, s) in data]
        vi = [data['s7', k, s]['sig_init'] / 1e6 for s in SEEDS if ('s7', k, s) in data]
        sl, si = (stats(vl) if len(vl) > 1 else None), stats(vi)
        lines.append('| %d | %d | %.2f | %.3f | %.2f %% | %.2f | %.2f | %s | %s | %s | %.2f +- %.2f |'
                     % (k, st['n'], st['mean'], st['sd'], 100 * st['cv'], st['min'], st['max'],
                        '%.2f' % (hom['sig'] / 1e6) if hom else '-',
                        '%.3f' % (st['mean'] / (hom['sig'] / 1e6)) if hom else '-',
                        '%.2f +- %.3f' % (sl['mean'], sl['sd']) if sl else '-',
                        si['mean'], si['sd']))
    if hom:
        lines.append('| homogeneous | 1 | %.2f | - | - | - | - | %.2f | 1 | %s | %.2f |'
                     % (hom['sig'] / 1e6, hom['sig'] / 1e6,
                        '%.2f' % (homl['sig'] / 1e6) if homl else '-', hom['sig_init'] / 1e6))
    return lines


def runs_table(data):
    lines = ['| k | seed | strength (MPa) | at (us) | to 250 us (MPa, at us) | load at the stop / peak | '
             'crack initiation (MPa, at us) | failure pattern at the split | central crack: largest offset (mm) | '
             'arms: cracked particles (upper left, upper right, lower left, lower right) | '
             'scattered damaged particles |',
             '|---|---|---|---|---|---|---|---|---|---|---|']
    items = [(0, 0, 's7_homogeneous')] + [(k, s, name(k, s)) for k in SHAPES for s in SEEDS]
    for k, s, n in items:
        x = data.get(('s7', k, s))
        if not x:
            continue
        xl = data.get(('s7long', k, s))
        p = pattern(n + '_damage.dump') if os.path.exists(n + '_damage.dump') else None
        lines.append('| %s | %s | %.2f | %.1f | %s | %.3f | %.2f at %.1f | %s | %s | %s | %s |'
                     % ('homogeneous' if k == 0 else k, '-' if k == 0 else s, x['sig'] / 1e6,
                        x['t'] * 1e6,
                        '%.2f at %.1f' % (xl['sig'] / 1e6, xl['t'] * 1e6) if xl else '-',
                        x['stop'], x['sig_init'] / 1e6, x['t_init'] * 1e6,
                        p['words'] if p else '-', '%.1f' % p['offset'] if p else '-',
                        ', '.join(map(str, p['arms'])) if p else '-',
                        p['scattered'] if p else '-'))
    return lines


def pattern_summary(data):
    """per shape: the pattern counts and the means of the measures"""
    lines = ['| k | runs with a central crack forked into an X | central crack: largest offset (mm, mean, range) | '
             'arm balance (smallest / largest arm, mean) | scattered damaged particles (mean, range) |',
             '|---|---|---|---|---|']
    groups = [('homogeneous', ['s7_homogeneous'])] + [
        ('%d' % k, [name(k, s) for s in SEEDS]) for k in SHAPES]
    for lab, names in groups:
        ps = [pattern(n + '_damage.dump') for n in names if os.path.exists(n + '_damage.dump')]
        if not ps:
            continue
        nx = sum(p['words'] == 'central crack forked into an X' for p in ps)
        off = [p['offset'] for p in ps]
        sc = [p['scattered'] for p in ps]
        lines.append('| %s | %d of %d | %.1f (%.1f to %.1f) | %.2f | %.0f (%d to %d) |'
                     % (lab, nx, len(ps), statistics.mean(off), min(off), max(off),
                        statistics.mean(p['balance'] for p in ps), statistics.mean(sc), min(sc), max(sc)))
    return lines


def factors_table(data):
    lines = ['| k = 3 on | runs | mean (MPa) | standard deviation (MPa) | coefficient of variation | '
             'mean / homogeneous |', '|---|---|---|---|---|---|']
    hom = data.get(('s7', 0, 0))
    for key, lab in (('s7', 'both factors'), ('s7E', 'modulus factors only (weibull_E 3)'),
                     ('s7S', 'strength factors only (weibull_strength 3)')):
        v = [data[key, 3, s]['sig'] / 1e6 for s in SEEDS if (key, 3, s) in data]
        if len(v) < 2:
            continue
        st = stats(v)
        lines.append('| %s | %d | %.2f | %.3f | %.2f %% | %s |'
                     % (lab, st['n'], st['mean'], st['sd'], 100 * st['cv'],
                        '%.3f' % (st['mean'] / (hom['sig'] / 1e6)) if hom else '-'))
    return lines


# --------------------------------------------------------------- figures

def draw_maps(plt, panels, nrow, ncol, size, title, out, tsep=', '):
    disc_maps.draw_maps(plt, panels, nrow, ncol, size, title, out, dx_mm=DX, tsep=tsep)


def damage_maps(plt, data, out):
    panels = [('s7_homogeneous_damage.dump', 'homogeneous: %.2f MPa' % (data['s7', 0, 0]['sig'] / 1e6)
               if ('s7', 0, 0) in data else 'homogeneous')]
    for k in SHAPES:
        x = data.get(('s7', k, MAP_SEED))
        panels.append((name(k, MAP_SEED) + '_damage.dump', 'Weibull k = %d, seed %d%s'
                       % (k, MAP_SEED, ': %.2f MPa' % (x['sig'] / 1e6) if x else '')))
    draw_maps(plt, panels, 1, 4, (15, 4.9), 'S7 Brazilian disc, softening law (13.16 MPa), '
              'platens at 1 m/s: damage when the disc is split (10 000 broken bonds)', out)


def all_maps(plt, data, out):
    panels = []
    for k in SHAPES:
        for s in SEEDS:
            x = data.get(('s7', k, s))
            panels.append((name(k, s) + '_damage.dump', 'k %d, seed %d%s'
                           % (k, s, ': %.2f MPa' % (x['sig'] / 1e6) if x else '')))
    draw_maps(plt, panels, len(SHAPES), len(SEEDS), (26, 10.2),
              'S7: damage at the split, every run (rows: Weibull shape k = 3, 6, 12; columns: seeds)', out,
              tsep='\n')


def strength_plot(plt, data, out):
    fig, ax = plt.subplots(figsize=(7.5, 5))
    hom = data.get(('s7', 0, 0))
    first = True
    for k in SHAPES:
        v = [data['s7', k, s]['sig'] / 1e6 for s in SEEDS if ('s7', k, s) in data]
        if not v:
            continue
        vl = [data['s7long', k, s]['sig'] / 1e6 for s in SEEDS if ('s7long', k, s) in data]
        jit = [k * (1 + 0.025 * (i - (len(v) - 1) / 2) / len(v) * 2) for i in range(len(v))]
        ax.plot([j * 0.93 for j in jit], v, 'o', color='C0', ms=4, alpha=0.7,
                label='each seed, to the split' if first else None)
        if vl:
            ax.plot([j * 0.93 for j in jit[:len(vl)]], vl, 'x', color='C3', ms=5, alpha=0.7,
                    label='each seed, largest to 250 us' if first else None)
        st = stats(v)
        ax.errorbar([k * 1.05], [st['mean']], yerr=[st['sd']], fmt='s', color='k', ms=6, capsize=5,
                    label='mean +- 1 standard deviation (to the split)' if first else None)
        first = False
    if hom:
        ax.axhline(hom['sig'] / 1e6, color='k', ls='--', lw=1,
                   label='homogeneous rock: %.2f MPa' % (hom['sig'] / 1e6))
    ax.axhline(13.16, color='0.5', ls=':', lw=1, label='input tensile strength (mean): 13.16 MPa')
    ax.set_xscale('log')
    ax.set_xticks(SHAPES)
    ax.set_xticklabels([str(k) for k in SHAPES])
    ax.minorticks_off()
    ax.set_xlim(2.3, 16)
    ax.set_xlabel('Weibull shape k of the modulus and strength factors (homogeneity index, -)')
    ax.set_ylabel('Brazilian strength 2 P / (pi D h) (MPa)')
    ax.set_title('S7: strength of the heterogeneous disc, 10 seeds per shape')
    ax.legend(fontsize=8, loc='lower right')
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    plt.close(fig)


def load_time(plt, out):
    fig, ax = plt.subplots(figsize=(8, 5))
    for k, col in zip(SHAPES, ('C0', 'C1', 'C2')):
        for s in SEEDS:
            f = name(k, s, long=True) + '_load.dat'
            if not os.path.exists(f):
                f = name(k, s) + '_load.dat'
            if not os.path.exists(f):
                continue
            rows = load(f)
            ax.plot([r[0] * 1e6 for r in rows], [r[2] / 1e6 for r in rows], color=col, lw=0.6,
                    label='k = %d (10 seeds)' % k if s == SEEDS[0] else None)
    for f in ('s7long_homogeneous_load.dat', 's7_homogeneous_load.dat'):
        if os.path.exists(f):
            rows = load(f)
            ax.plot([r[0] * 1e6 for r in rows], [r[2] / 1e6 for r in rows], 'k', lw=1.4,
                    label='homogeneous')
            break
    ax.set_xlabel('time (us)')
    ax.set_ylabel('2 P / (pi D h) (MPa), P: mean load of the two platens')
    ax.set_title('S7: load at the platens to 250 us (the split: about 155 us)')
    ax.set_ylim(0, None)
    ax.legend(fontsize=8, loc='lower center')
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    plt.close(fig)


def main(figs):
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    data = collect()
    strength_plot(plt, data, figs + '/s7_strength.png')
    damage_maps(plt, data, figs + '/s7_damage_maps.png')
    all_maps(plt, data, figs + '/s7_all_maps.png')
    load_time(plt, figs + '/s7_load_time.png')
    for fname, lines in (('s7_table.md', shape_table(data)), ('s7_patterns.md', pattern_summary(data)),
                         ('s7_factors.md', factors_table(data)), ('s7_runs.md', runs_table(data))):
        with open(os.path.join(figs, fname), 'w') as f:
            f.write('\n'.join(lines) + '\n')
        print(fname + ':')
        print('\n'.join(lines) + '\n')


if __name__ == '__main__':
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1])

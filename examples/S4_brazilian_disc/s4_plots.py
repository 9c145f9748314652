#!/usr/bin/env python3
"""Scene S4's summary from the load histories (*_load.dat) and damage dumps
(*_damage.dump) in the current folder, for the brittle bond law (runs s4_*)
and the bilinear softening law (runs s4soft_*, in.s4 -var soft 1):
  FIGS/s4_failure_patterns.png, FIGS/s4soft_failure_patterns.png: damage
      maps when the disc is split, per bedding angle;
  FIGS/s4_load_time.png, FIGS/s4soft_load_time.png: the load at the
      platens against time;
  FIGS/s4_strength.png: Brazilian tensile strength 2 P / (pi D h) against
      the bedding angle, both laws, and the measured strengths;
  FIGS/s4_horizon.png: the strength at 0 and 90 deg against the horizon;
  Markdown tables FIGS/s4_table.md, s4soft_table.md, s4_after_split.md,
      s4_horizon.md (also printed).
usage: s4_plots.py FIGS                 (figures and tables)
       s4_plots.py --check [PREFIX]     (the test suite's checks on the coarse
                                        runs PREFIX_theta0 and _theta90)
"""
import glob, math, os, re, sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..'))
import disc_maps  # noqa: E402

ANGLES = (0, 15, 30, 45, 60, 75, 90)
SETS = (('s4', 'brittle'), ('s4soft', 'softening'))
# the horizon study: (m, dx in mm); m = 4 at dx = 0.5 mm are the sweep's runs;
# m = 8 at 0.25 mm has the horizon of m = 4 at 0.5 mm (the grid's share)
HORIZON = ((3, 0.5), (4, 0.5), (5, 0.5), (4, 0.25), (8, 0.25))
# Heng, Li, Liu and Chen, J. Nat. Gas Sci. Eng. 76 (2020) 103161, Longmaxi
# shale: Brazilian strength across the bedding (rock matrix) and along it
MEASURED = {90: 13.16, 0: 4.71}
# the spacing of the sweep's runs, whose damage the maps show (mm)
DX_MAPS = 0.5


def load(path):
    rows = [list(map(float, l.split())) for l in open(path) if l.strip() and not l.startswith('#')]
    return rows


def summary(rows):
    """peak load (N), its stress (Pa) and time (s); the load and time when the
    first 1 % of the final broken bonds had broken (crack initiation)"""
    peak = max(rows, key=lambda r: r[1])
    final = rows[-1][3]
    init = next((r for r in rows if r[3] >= max(1.0, 0.01 * final)), rows[-1])
    return dict(P=peak[1], sig=peak[2], t=peak[0], Pinit=init[1], tinit=init[0],
                sig_init=init[2], broken=final, top=peak[4], bot=peak[5],
                stop=rows[-1][1] / peak[1])


def runs(prefix='s4'):
    out = {}
    for f in glob.glob(prefix + '_theta*_load.dat'):
        m = re.match(re.escape(prefix) + r'_theta(\d+)_load\.dat', f)
        if m:
            out[int(m.group(1))] = load(f)
    return dict(sorted(out.items()))


def check(prefix):
    """coarse runs at 0 and 90 deg (ctest deck.s4_short): the platens carry
    the same load (force balance through the disc, within 5 % at the peak:
    the two platens see the waves at slightly different times), and the disc
    is weaker with the bedding along the load than across it"""
    r = runs(prefix)
    s0, s90 = summary(r[0]), summary(r[90])
    for th, s in ((0, s0), (90, s90)):
        bal = abs(s['top'] - s['bot']) / s['P']
        print('CHECK S4 theta %d: peak %.1f N (%.2f MPa) at %.1f us, platens differ by %.3f'
              % (th, s['P'], s['sig'] / 1e6, s['t'] * 1e6, bal))
        assert bal < 0.05, 'platen loads differ'
        assert s['broken'] > 0, 'the disc did not crack'
    print('CHECK S4 strength ratio 0/90 deg: %.3f' % (s0['sig'] / s90['sig']))
    assert s0['sig'] < 0.95 * s90['sig'], 'bedding along the load is not weaker'
    print('CHECK S4 passed')


def calibration(log):
    """the stretches the log reports: the rock's (type 1) and the planes'
    brittle critical stretch sc and, with softening, s0 and s1"""
    out = {}
    try:
        lines = open(log).read().splitlines()
    except OSError:
        return out
    for i, l in enumerate(lines):
        who = 'm' if 'type 1 material' in l else 'bp' if 'types 1-2 interface' in l else None
        if not who or who + '_sc' in out:
            continue
        m = re.search(r'(?:s0|breaks at s) = ([0-9.eE+-]+)', l)
        if m:
            out[who + '_sc'] = float(m.group(1))
        if i + 1 < len(lines):
            m = re.search(r'elastic to s = ([0-9.eE+-]+), broken at s = ([0-9.eE+-]+)', lines[i + 1])
            if m:
                out[who + '_s0'], out[who + '_s1'] = float(m.group(1)), float(m.group(2))
    return out


# --------------------------------------------------------------- tables

def table(prefix):
    r = runs(prefix)
    lines = ['| theta (deg) | peak load (N) | tensile strength 2P/(pi D h) (MPa) | at (us) | '
             'crack initiation (MPa, at us) | broken bonds at the split | load at the stop / peak |',
             '|---|---|---|---|---|---|---|']
    items = [('%d' % t, rows) for t, rows in r.items()]
    if os.path.exists(prefix + '_noplanes_load.dat'):
        items.append(('no planes', load(prefix + '_noplanes_load.dat')))
    for name, rows in items:
        x = summary(rows)
        lines.append('| %s | %.1f | %.2f | %.1f | %.2f at %.1f | %d | %.3f |'
                     % (name, x['P'], x['sig'] / 1e6, x['t'] * 1e6, x['sig_init'] / 1e6,
                        x['tinit'] * 1e6, x['broken'], x['stop']))
    return lines


def after_split_table():
    """the same runs continued to 40 000 broken bonds (runs PREFIX_long_*):
    is the load at the split the largest the disc carries?"""
    lines = ['| theta (deg) | ' + ' | '.join(
        '%s: peak to the split (MPa) | %s: largest to 40 000 broken bonds (MPa, at us)'
        % (lab, lab) for _, lab in SETS) + ' |', '|---|---|---|---|---|']
    names = ['%d' % t for t in ANGLES] + ['no planes']
    files = ['_theta%d' % t for t in ANGLES] + ['_noplanes']
    for name, f in zip(names, files):
        cells = []
        for pre, _ in SETS:
            try:
                a, b = summary(load(pre + f + '_load.dat')), summary(load(pre + '_long' + f + '_load.dat'))
            except OSError:
                cells += ['', '']
                continue
            cells += ['%.2f' % (a['sig'] / 1e6), '%.2f at %.1f' % (b['sig'] / 1e6, b['t'] * 1e6)]
        lines.append('| %s | %s |' % (name, ' | '.join(cells)))
    return lines


def horizon_name(pre, m, dx, th):
    if (m, dx) == (4, 0.5):
        return '%s_theta%d' % (pre, th)
    return '%s_m%d_dx%.2fmm_theta%d' % (pre, m, dx, th)


def horizon_data():
    out = {}
    for pre, _ in SETS:
        for th in (90, 0):
            for m, dx in HORIZON:
                name = horizon_name(pre, m, dx, th)
                if os.path.exists(name + '_load.dat'):
                    x = summary(load(name + '_load.dat'))
                    x.update(calibration('log.' + name))
                    out[pre, th, m, dx] = x
    return out


def horizon_table(h):
    # (r): the load was within 1 % of its peak when the run stopped
    lines = ['| m | dx (mm) | horizon (mm) | rock: sc, softening s0 / s1 | sc against m = 4, 0.5 mm | '
             'brittle 90 deg (MPa) | softening 90 deg (MPa) | planes: sc, softening s0 / s1 | '
             'brittle 0 deg (MPa) | softening 0 deg (MPa) |',
             '|---|---|---|---|---|---|---|---|---|---|']

    def cell(key):
        x = h.get(key)
        if not x:
            return '-'
        ref = h.get(key[:2] + (4, 0.5))
        rel = '' if key[2:] == (4, 0.5) or not ref else ' (%+.0f %%)' % (100 * (x['sig'] / ref['sig'] - 1))
        flag = '' if x['stop'] < 0.99 else ' (r)'
        return '%.2f%s%s' % (x['sig'] / 1e6, rel, flag)

    def stretches(key, who):
        x = h.get(key, {})
        if who + '_sc' not in x:
            return '-'
        return '%.5f, %.5f / %.5f' % (x[who + '_sc'], x.get(who + '_s0', float('nan')),
                                      x.get(who + '_s1', float('nan')))

    def sc_change(m, dx):
        a, b = h.get(('s4soft', 90, m, dx), {}), h.get(('s4soft', 90, 4, 0.5), {})
        if 'm_sc' not in a or 'm_sc' not in b:
            return '-'
        return '%+.0f %%' % (100 * (a['m_sc'] / b['m_sc'] - 1))

    for m, dx in HORIZON:
        lines.append('| %d | %.2f | %.2f | %s | %s | %s | %s | %s | %s | %s |'
                     % (m, dx, m * dx, stretches(('s4soft', 90, m, dx), 'm'), sc_change(m, dx),
                        cell(('s4', 90, m, dx)), cell(('s4soft', 90, m, dx)),
                        stretches(('s4soft', 0, m, dx), 'bp'),
                        cell(('s4', 0, m, dx)), cell(('s4soft', 0, m, dx))))
    return lines


# --------------------------------------------------------------- figures

def damage_maps(plt, prefix, label, out):
    panels = [(prefix + '_theta%d_damage.dump' % t, 'θ = %d°' % t) for t in ANGLES]
    panels.append((prefix + '_noplanes_damage.dump', 'no bedding planes'))
    disc_maps.draw_maps(plt, panels, 2, 4, (13, 8.0),
                        'S4 Brazilian disc, laminated Longmaxi shale, %s bond law, platens at '
                        '1 m/s: damage when the disc is split\n(10 000 broken bonds; θ: the '
                        'bedding planes to the load)' % label,
                        out, dx_mm=DX_MAPS, cbar_width=0.015)


def load_time(plt, prefix, label, out):
    r = runs(prefix)
    if not r:
        return
    # the load per unit thickness of the disc (the 2d body is one dx = 0.5 mm
    # thick): P / h in kN/m
    per_m = 1e-3 / (DX_MAPS * 1e-3)
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for th, rows in r.items():
        ax.plot([x[0] * 1e6 for x in rows], [x[1] * per_m for x in rows], label='theta %d deg' % th)
    try:
        rows = load(prefix + '_noplanes_load.dat')
        ax.plot([x[0] * 1e6 for x in rows], [x[1] * per_m for x in rows], 'k--', label='no planes')
    except OSError:
        pass
    ax.set_xlabel('time (us)')
    ax.set_ylabel('load per platen and unit thickness P / h (kN/m)')
    ax.set_title('S4, %s law: load at the platens (mean of the two)' % label)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    plt.close(fig)


def strength_plot(plt, out):
    fig, ax = plt.subplots(figsize=(7, 5))
    for (pre, label), col in zip(SETS, ('C0', 'C3')):
        r = runs(pre)
        if not r:
            continue
        th = list(r.keys())
        s = [summary(r[t]) for t in th]
        ax.plot(th, [x['sig'] / 1e6 for x in s], 'o-', color=col, label='%s: peak load' % label)
        ax.plot(th, [x['sig_init'] / 1e6 for x in s], 's--', color=col, mfc='none',
                label='%s: crack initiation' % label)
        if os.path.exists(pre + '_noplanes_load.dat'):
            x = summary(load(pre + '_noplanes_load.dat'))
            ax.axhline(x['sig'] / 1e6, color=col, ls=':', label='%s: no planes, peak' % label)
        lr = runs(pre + '_long')
        if lr:
            ax.plot(list(lr.keys()), [summary(v)['sig'] / 1e6 for v in lr.values()], 'x',
                    color=col, label='%s: largest to 40 000 broken bonds' % label)
    ax.plot(list(MEASURED.keys()), list(MEASURED.values()), 'k*', ms=14,
            label='measured, Heng et al. 2020')
    ax.set_xlabel('bedding angle to the load theta (deg)')
    ax.set_ylabel('2 P / (pi D h) (MPa)')
    ax.set_xticks(ANGLES)
    ax.set_ylim(0, None)
    ax.set_title('S4: Brazilian tensile strength against bedding angle')
    ax.legend(fontsize=7.5, loc='lower right')
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    plt.close(fig)


def horizon_plot(plt, h, out):
    if not h:
        return
    fig, ax = plt.subplots(figsize=(10.5, 5))
    for (pre, label), col in zip(SETS, ('C0', 'C3')):
        for th, mk in ((90, 'o'), (0, 's')):
            pts = sorted((m * dx, h[pre, th, m, dx]['sig'] / 1e6, dx) for m, dx in HORIZON
                         if (pre, th, m, dx) in h)
            if not pts:
                continue
            d05 = [p for p in pts if p[2] == 0.5]
            ax.plot([p[0] for p in d05], [p[1] for p in d05], mk + '-', color=col,
                    label='%s, theta %d deg (dx 0.5 mm, m 3 4 5)' % (label, th))
            d025 = [p for p in pts if p[2] != 0.5]
            ax.plot([p[0] for p in d025], [p[1] for p in d025], mk, color=col, mfc='none', ms=10,
                    label='%s, theta %d deg, dx 0.25 mm, m 4 8' % (label, th))
            if pre == 's4' and (pre, th, 4, 0.5) in h:
                ref = h[pre, th, 4, 0.5]['sig'] / 1e6
                d = [0.9 + 0.02 * k for k in range(81)]
                ax.plot(d, [ref * math.sqrt(2.0 / x) for x in d], ':', color=col, lw=1,
                        label='sc ~ 1/sqrt(delta) through m = 4' if th == 90 else None)
    for th, v in MEASURED.items():
        ax.axhline(v, color='k', lw=0.8, ls='--')
        ax.text(1.62, v + 0.2, 'measured %s the bedding (Heng et al. 2020)'
                % ('across' if th == 90 else 'along'), ha='left', fontsize=8)
    ax.set_xlabel('horizon delta = m dx (mm)')
    ax.set_ylabel('peak 2 P / (pi D h) (MPa)')
    ax.set_ylim(0, None)
    ax.set_title('S4: strength against the horizon (theta 90: across, 0: along the bedding)')
    ax.legend(fontsize=8, loc='upper left', bbox_to_anchor=(1.01, 1.0))
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    plt.close(fig)


def figures(figs):
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    for pre, label in SETS:
        damage_maps(plt, pre, label, '%s/%s_failure_patterns.png' % (figs, pre))
        load_time(plt, pre, label, '%s/%s_load_time.png' % (figs, pre))
    strength_plot(plt, figs + '/s4_strength.png')
    h = horizon_data()
    horizon_plot(plt, h, figs + '/s4_horizon.png')
    tables = [('s4_table.md', table('s4')), ('s4soft_table.md', table('s4soft')),
              ('s4_after_split.md', after_split_table()), ('s4_horizon.md', horizon_table(h))]
    for name, lines in tables:
        with open(os.path.join(figs, name), 'w') as f:
            f.write('\n'.join(lines) + '\n')
        print(name + ':')
        print('\n'.join(lines) + '\n')


if __name__ == '__main__':
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    if sys.argv[1] == '--check':
        check(sys.argv[2] if len(sys.argv) > 2 else 's4')
    else:
        figures(sys.argv[1])

"""Damage maps of the Brazilian-disc scenes (S4, S7): the particles of a
`dump custom` with a damage column (c_dmg[1]) as squares of the particle
spacing, a grid of panels sharing one colour bar (viridis, perceptually
uniform, 0 to 1, the crack threshold 0.35 marked), axes in mm (the disc of
radius 25 mm centred at the origin, the load along y), the time of each
dump (its ITEM: TIME, written with `dump_modify time yes`) in its panel's
title. Debian's /usr/bin/python3 with numpy and matplotlib; imported by
s4_plots.py and s7_plots.py (numpy and matplotlib only when a map is
drawn)."""
import os

# damage above which a particle counts as cracked (the scenes' crack
# threshold, as in compute peri/shale/crack/tips; marked on the colour bar)
CRACK = 0.35


def read_time(path):
    """The simulated time of a one-snapshot text dump in us (its ITEM: TIME,
    in seconds for units si, the decks' units), None without one."""
    with open(path) as f:
        for line in f:
            if line.strip() == 'ITEM: TIME':
                return float(next(f)) * 1e6
            if line.startswith('ITEM: ATOMS'):
                break
    return None


def read_dump(path):
    """The columns of a one-snapshot text dump, by name, as numpy arrays."""
    import numpy as np
    with open(path) as f:
        lines = f.read().splitlines()
    i = next(k for k, l in enumerate(lines) if l.startswith('ITEM: ATOMS'))
    cols = lines[i].split()[2:]
    a = np.array([list(map(float, l.split())) for l in lines[i + 1:] if l.strip()])
    return {c: a[:, k] for k, c in enumerate(cols)}


def draw_maps(plt, panels, nrow, ncol, size, title, out, dx_mm=0.5, cbar_width=0.012,
              tsep=', '):
    """panels: (dump path, title) per panel, row by row; nothing is drawn
    when no dump exists; a missing one is a panel that says so. Each
    panel's title is followed by tsep and the dump's time."""
    if not any(os.path.exists(p) for p, _ in panels):
        return
    from matplotlib import colormaps
    cmap = colormaps['viridis']
    fig, axs = plt.subplots(nrow, ncol, figsize=size, sharex=True, sharey=True, squeeze=False)
    for ax in axs.flat:
        ax.set_aspect('equal')
        ax.set_xlim(-26, 26)
        ax.set_ylim(-26, 26)
    for ax in axs[-1]:
        ax.set_xlabel('x (mm)')
    for ax in axs[:, 0]:
        ax.set_ylabel('y (mm), load along y')
    fig.suptitle(title, fontsize=11)
    for ax, (path, lab) in zip(axs.flat, panels):
        t = read_time(path) if os.path.exists(path) else None
        ax.set_title(lab + (tsep + 't = %.1f µs' % t if t is not None else ''), fontsize=9)
    # (the layout with the titles in place, then the squares at its scale)
    fig.tight_layout(rect=(0, 0, 0.92, 0.95 - 0.03 * title.count('\n')), h_pad=1.6)
    sc = None
    for ax, (path, lab) in zip(axs.flat, panels):
        if not os.path.exists(path):
            ax.text(0, 0, 'missing', ha='center')
            continue
        d = read_dump(path)
        # squares a little wider than the particle spacing (in points)
        w = ax.get_window_extent().width / fig.dpi * 72.0 / 52.0
        sc = ax.scatter(d['x'] * 1e3, d['y'] * 1e3, c=d['c_dmg[1]'], cmap=cmap, vmin=0, vmax=1,
                        s=(1.25 * w * dx_mm) ** 2, marker='s', linewidths=0, rasterized=True)
    if sc is not None:
        cax = fig.add_axes((0.93, 0.12, cbar_width, 0.75))
        cb = fig.colorbar(sc, cax=cax)
        cb.set_label('damage (fraction of broken bonds; crack: > %g, the white line)' % CRACK)
        cb.ax.axhline(CRACK, color='white', lw=1.5)
        cb.set_ticks([0, 0.2, CRACK, 0.6, 0.8, 1.0])
    fig.savefig(out, dpi=100)
    plt.close(fig)

#!/usr/bin/env python3
"""S5: the crack surfaces inside the block in 3d, from the deck's state at
the end (${out}_end.dump: id type x y z damage, time and units in the
header): every particle with damage above 0.3 as a dot coloured by its
damage (viridis, one colour bar), seen from an angle, with the block's
edges, the embedded flaw (the square of fix peri/shale/crack polygon:
side 12 mm at 45 deg through the centre, containing y) and the ply
interface z = 30 mm outlined; axes in mm, the time in the title.

usage: s5_cracks.py DUMP OUT.png [TITLE]   (Debian's /usr/bin/python3 with
       numpy and matplotlib)
Prints one line: the particles drawn, the damage range and the time."""
import math
import sys

import numpy as np

W, D, H = 40.0, 20.0, 60.0      # the block (mm)
CRACK = 0.3                     # the particles drawn: damage above this
FLAW, BETA = 12.0, 45.0         # the flaw's side (mm), its angle to z (deg)


def read(path):
    """(time in us or None, {column: array}) of a one-snapshot text dump"""
    t = None
    with open(path) as f:
        for line in f:
            item = line.strip()
            if item == "ITEM: TIME":
                t = float(next(f)) * 1e6
            elif item == "ITEM: NUMBER OF ATOMS":
                n = int(next(f))
            elif item.startswith("ITEM: ATOMS"):
                cols = item.split()[2:]
                a = np.loadtxt(f, max_rows=n, ndmin=2)
                return t, {c: a[:, k] for k, c in enumerate(cols)}
    sys.exit("s5_cracks.py: %s: no ITEM: ATOMS section" % path)


def flaw_corners():
    cx, cy, cz = W / 2, D / 2, H / 2
    ux = 0.5 * FLAW * math.sin(math.radians(BETA))
    uz = 0.5 * FLAW * math.cos(math.radians(BETA))
    hv = 0.5 * FLAW
    return np.array([(cx - ux, cy - hv, cz - uz), (cx + ux, cy - hv, cz + uz),
                     (cx + ux, cy + hv, cz + uz), (cx - ux, cy + hv, cz - uz),
                     (cx - ux, cy - hv, cz - uz)])


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__)
    t, d = read(argv[1])
    title = argv[3] if len(argv) > 3 else "S5: crack particles"
    dmg = d["damage"]
    sel = dmg > CRACK
    x, y, z, v = d["x"][sel] * 1e3, d["y"][sel] * 1e3, d["z"][sel] * 1e3, dmg[sel]
    # spacing from the particle count (a full cubic lattice of the block)
    dx = (W * D * H / len(dmg)) ** (1.0 / 3.0)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig = plt.figure(figsize=(5.6, 6.8))
    ax = fig.add_axes((-0.03, 0.03, 0.86, 0.82), projection="3d")
    ax.set_box_aspect((W, D, H), zoom=1.02)
    # seen from +x, -y and above: the flaw's lower face and the wing below it
    ax.view_init(elev=22, azim=-38)
    # the block's 12 edges
    for a in (0, W):
        for b in (0, D):
            ax.plot([a, a], [b, b], [0, H], color="0.45", lw=0.8)
    for a in (0, W):
        for c in (0, H):
            ax.plot([a, a], [0, D], [c, c], color="0.45", lw=0.8)
    for b in (0, D):
        for c in (0, H):
            ax.plot([0, W], [b, b], [c, c], color="0.45", lw=0.8)
    # the ply interface and the flaw
    ax.plot([0, W, W, 0, 0], [0, 0, D, D, 0], [H / 2] * 5, color="0.3", lw=0.9, ls="--",
            label="ply interface (z = 30 mm)")
    fc = flaw_corners()
    ax.plot(fc[:, 0], fc[:, 1], fc[:, 2], color="black", lw=1.4,
            label="flaw (12 mm square, 45° to z)")
    order = np.argsort(y)[::-1]  # far particles first
    size = (72.0 * 4.4 / (W + D) * dx) ** 2  # about one spacing across, in points^2
    sc = ax.scatter(x[order], y[order], z[order], c=v[order], cmap="viridis", vmin=CRACK,
                    vmax=1.0, s=size, marker="o", linewidths=0, depthshade=False)
    ax.set_xlim(0, W)
    ax.set_ylim(0, D)
    ax.set_zlim(0, H)
    ax.set_xticks([0, 10, 20, 30, 40])
    ax.set_yticks([0, 10, 20])
    ax.set_zticks([0, 10, 20, 30, 40, 50, 60])
    ax.tick_params(labelsize=7, pad=0)
    ax.set_xlabel("x (mm)", fontsize=8, labelpad=0)
    ax.set_ylabel("y (mm)", fontsize=8, labelpad=0)
    ax.set_zlabel("z (mm), load along z", fontsize=8, labelpad=0)
    fig.legend(*ax.get_legend_handles_labels(), loc="upper center", bbox_to_anchor=(0.45, 0.885),
               ncol=2, fontsize=7.5, frameon=False)
    cax = fig.add_axes((0.84, 0.2, 0.03, 0.55))
    cb = fig.colorbar(sc, cax=cax)
    cb.set_label("damage (fraction of broken bonds), particles above %g" % CRACK, fontsize=8)
    cb.ax.tick_params(labelsize=7)
    when = ", t = %.4g µs" % t if t is not None else ""
    fig.suptitle("%s%s\n%d particles with damage above %g" % (title, when, int(sel.sum()), CRACK),
                 fontsize=10)
    fig.savefig(argv[2], dpi=130)
    print("S5CRACKS particles=%d damage=%.3g..%.3g t_us=%s out=%s"
          % (sel.sum(), v.min() if len(v) else 0, v.max() if len(v) else 0,
             "%.4g" % t if t is not None else "none", argv[2]))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

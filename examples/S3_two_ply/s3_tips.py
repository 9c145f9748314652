#!/usr/bin/env python3
"""S3: the farthest crack tip of each ply against time for beta = 0 to 60
deg, from the deck's crack-tip histories s3_beta<B>_tips.dat (time in s;
ply 1: column 3 its damaged particles, column 4 the y of its highest
damaged particle; ply 2: columns 6 and 7, the lowest; m).

usage: s3_tips.py [FIGS]      (default figs; Debian's /usr/bin/python3
                               with numpy and matplotlib)
writes FIGS/s3_crack_tips.png; a missing history is left out (and named
on stderr)."""
import os
import sys

import numpy as np

BETAS = (0, 15, 30, 45, 60)
COLOURS = ("tab:purple", "tab:green", "tab:blue", "tab:orange", "tab:red")


def main(argv):
    figs = argv[1] if len(argv) > 1 else "figs"
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axs = plt.subplots(1, 2, figsize=(10, 5.0))
    for b, c in zip(BETAS, COLOURS):
        path = "s3_beta%d_tips.dat" % b
        if not os.path.exists(path):
            print("s3_tips.py: %s missing, left out" % path, file=sys.stderr)
            continue
        h = np.loadtxt(path, comments="#", ndmin=2)
        t = h[:, 0] * 1e6
        g1 = h[:, 2] > 0
        g2 = h[:, 5] > 0
        axs[0].plot(t[g1], h[g1, 3] * 1e3, color=c, lw=1.6, label="β = %d°" % b)
        axs[1].plot(t[g2], h[g2, 6] * 1e3, color=c, lw=1.6, label="β = %d°" % b)
    # the plate's edges and the ply interface, named on the lines
    refs = ((axs[0], 75, "ply interface (y = 75 mm)", "--"), (axs[0], 150, "top edge", ":"),
            (axs[1], 75, "ply interface (y = 75 mm)", "--"), (axs[1], 0, "bottom edge", ":"))
    for ax, y, text, ls in refs:
        ax.axhline(y, color="0.35", ls=ls, lw=1.0)
        ax.text(26, y + 0.8, text, fontsize=8, color="0.3", va="bottom")
    for ax in axs:
        ax.set_xlim(25, 121)
        ax.set_xlabel("time t (µs)")
        ax.set_ylabel("y (mm)")
        ax.grid(alpha=0.3)
    axs[0].set_ylim(70, 155)
    axs[1].set_ylim(-3, 80)
    axs[0].set_title("ply 1 (upper, E = 40.84 GPa): the highest damaged particle", fontsize=10)
    axs[1].set_title("ply 2 (lower, E = 17.12 GPa): the lowest damaged particle", fontsize=10)
    handles, labels = axs[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=len(labels), fontsize=9,
               frameon=False)
    fig.subplots_adjust(left=0.07, right=0.98, top=0.86, bottom=0.2, wspace=0.22)
    fig.suptitle("S3 two-ply shale, step compression σ0 = 11 MPa: the farthest crack tip "
                 "of each ply (damage > 0.35)", fontsize=11)
    fig.savefig(os.path.join(figs, "s3_crack_tips.png"), dpi=120)
    plt.close(fig)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

#!/usr/bin/env python3
"""S1: the crack front and its speed against time for the five runs of
run.sh, from the deck's crack-tip histories (<out>_tips.dat: column 4 the
x of the damaged particle farthest along x, m) and the speeds that
../crack_speed.py fits to them (<out>_speed.dat: time in s, speed in m/s).

usage: s1_fronts.py [FIGS]      (default figs; Debian's /usr/bin/python3
                                 with numpy and matplotlib)
writes FIGS/s1_crack_front.png and FIGS/s1_crack_speed.png; a run whose
files are missing is left out (and named on stderr)."""
import os
import sys

import numpy as np

# (out prefix, label, colour, line style): the delta series at m = 4 solid,
# the m series at delta = 2 mm dashed; dx = 0.5 mm, m = 4 belongs to both
RUNS = [
    ("s1_dx0.5e-3_m4", "dx = 0.5 mm, m = 4 (δ = 2 mm)", "tab:green", "-"),
    ("s1_dx0.4e-3_m4", "dx = 0.4 mm, m = 4 (δ = 1.6 mm)", "tab:blue", "-"),
    ("s1_dx0.33333333333e-3_m4", "dx = 0.333 mm, m = 4 (δ = 1.333 mm)", "tab:purple", "-"),
    ("s1_dx0.8e-3_m2.5", "dx = 0.8 mm, m = 2.5 (δ = 2 mm)", "tab:orange", "--"),
    ("s1_dx0.4e-3_m5", "dx = 0.4 mm, m = 5 (δ = 2 mm)", "tab:red", "--"),
]
TITLE = "S1 Longmaxi shale, step tension 8.5 MPa"


def load(path):
    return np.loadtxt(path, comments="#", ndmin=2)


def legend_below(fig, ax):
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=2, fontsize=8.5,
              frameon=False)


def main(argv):
    figs = argv[1] if len(argv) > 1 else "figs"
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    # the front: x of the farthest damaged particle (0 before any crack grows)
    fig, ax = plt.subplots(figsize=(7.5, 5.2), layout="constrained")
    for out, label, c, ls in RUNS:
        path = out + "_tips.dat"
        if not os.path.exists(path):
            print("s1_fronts.py: %s missing, left out" % path, file=sys.stderr)
            continue
        h = load(path)
        grown = h[:, 3] > 0
        ax.plot(h[grown, 0] * 1e6, h[grown, 3] * 1e3, color=c, ls=ls, lw=1.6, label=label)
    ax.axhline(50, color="0.4", ls=":", lw=1.2, label="notch tip (x = 50 mm)")
    ax.set_xlim(0, 62)
    ax.set_ylim(45, 85)
    ax.set_xlabel("time t (µs)")
    ax.set_ylabel("crack front x (mm)")
    ax.set_title("%s: crack front\n(the damaged particle farthest along x, damage > 0.35)" % TITLE,
                 fontsize=10.5)
    ax.grid(alpha=0.3)
    legend_below(fig, ax)
    fig.savefig(os.path.join(figs, "s1_crack_front.png"), dpi=130)
    plt.close(fig)

    # the speed: least-squares slope of the front over 4 us
    fig, ax = plt.subplots(figsize=(7.5, 5.2), layout="constrained")
    for out, label, c, ls in RUNS:
        path = out + "_speed.dat"
        if not os.path.exists(path):
            print("s1_fronts.py: %s missing, left out" % path, file=sys.stderr)
            continue
        s = load(path)
        ax.plot(s[:, 0] * 1e6, s[:, 1], color=c, ls=ls, lw=1.4, label=label)
    # the Rayleigh wave speed of the 2d plane-stress model (E = 8.58 GPa,
    # rho = 2550 kg/m^3, nu = 1/3; ../crack_speed.py --waves 8.58e9,2550),
    # which a crack tip does not exceed
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
    from crack_speed import waves
    cr = waves(8.58e9, 2550.0)[3]
    ax.axhline(cr, color="0.3", ls=(0, (5, 3)), lw=1.0,
               label="Rayleigh wave speed (%.0f m/s)" % cr)
    ax.set_xlim(10, 62)
    ax.set_ylim(bottom=0)
    ax.set_xlabel("time t (µs)")
    ax.set_ylabel("crack front speed (m/s)")
    ax.set_title("%s: crack front speed\n(least-squares slope of the front over 4 µs)" % TITLE,
                 fontsize=10.5)
    ax.grid(alpha=0.3)
    legend_below(fig, ax)
    fig.savefig(os.path.join(figs, "s1_crack_speed.png"), dpi=130)
    plt.close(fig)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

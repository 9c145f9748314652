#!/usr/bin/python3
"""S6 figures: the damage at the end of each run of the sweep (one panel per
fracture-energy ratio of the bedding plane, a colour bar, axes in mm, the
bedding plane and the notch drawn), and the well pressure against the
injected volume of each run.

    /usr/bin/python3 s6_plot.py s6_r0.1 s6_r0.25 s6_r0.5 s6_r1.0

reads PREFIX.log and the last PREFIX.*.dump of each prefix; writes
figs/s6_damage.png and figs/s6_pressure.png.
"""

import glob
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

DX = 0.5e-3
YPLANE = 50e-3
NOTCH = ((40e-3, 34e-3), (40e-3, 42e-3))


def last_dump(prefix):
    files = glob.glob(prefix + ".*.dump")
    if not files:
        sys.exit(f"s6_plot: no dump {prefix}.*.dump")
    step = lambda f: int(re.search(r"\.(\d+)\.dump$", f).group(1))  # noqa: E731
    return max(files, key=step)


def read_dump(path):
    with open(path) as f:
        lines = f.readlines()
    time = None
    for k, line in enumerate(lines):
        if line.startswith("ITEM: TIME"):
            time = float(lines[k + 1])
        if line.startswith("ITEM: ATOMS"):
            cols = line.split()[2:]
            data = np.loadtxt(lines[k + 1:])
            return {c: data[:, i] for i, c in enumerate(cols)}, time
    sys.exit(f"s6_plot: {path} holds no atoms")


def damage_grid(d):
    # each particle into the cell of its current position (displacements are
    # far below a spacing): an image without the moire of a scatter plot
    i = np.floor(d["x"] / DX).astype(int)
    j = np.floor(d["y"] / DX).astype(int)
    grid = np.full((j.max() + 1, i.max() + 1), np.nan)
    grid[j, i] = d["damage"]
    return grid


def read_log(prefix):
    """(injected volume, pressure) rows of the injection run's thermo."""
    rows, header = [], None
    with open(prefix + ".log") as f:
        for line in f:
            w = line.split()
            if w[:2] == ["Step", "Time"] and "f_frac[1]" in w:
                header = w
                continue
            if header and w and w[0].isdigit() and len(w) == len(header):
                rows.append([float(x) for x in w])
            elif header and w and not w[0].isdigit():
                if rows:
                    break
    if not rows:
        sys.exit(f"s6_plot: no injection thermo in {prefix}.log")
    a = np.array(rows)
    t = a[:, header.index("Time")]
    return t - t[0], a[:, header.index("f_frac[1]")], a[:, header.index("f_frac[2]")]


def ratio_of(prefix):
    m = re.search(r"_r([0-9.]+?)(_|$)", prefix)
    return m.group(1) if m else prefix


def main(prefixes):
    os.makedirs("figs", exist_ok=True)
    n = len(prefixes)
    fig, axes = plt.subplots(1, n, figsize=(3.3 * n + 0.8, 3.6), squeeze=False,
                             constrained_layout=True)
    im = None
    for ax, prefix in zip(axes[0], prefixes):
        d, time = read_dump(last_dump(prefix))
        grid = damage_grid(d)
        extent = (0, grid.shape[1] * DX * 1e3, 0, grid.shape[0] * DX * 1e3)
        im = ax.imshow(grid, origin="lower", extent=extent, cmap="viridis", vmin=0, vmax=1,
                       interpolation="nearest")
        ax.axhline(YPLANE * 1e3, color="w", lw=0.8, ls="--")
        (x1, y1), (x2, y2) = NOTCH
        ax.plot([x1 * 1e3, x2 * 1e3], [y1 * 1e3, y2 * 1e3], color="r", lw=1.5)
        title = f"G$_{{plane}}$/G$_{{rock}}$ = {ratio_of(prefix)}"
        if time is not None:
            title += f", t = {time * 1e3:.2f} ms"
        ax.set_title(title, fontsize=9)
        ax.set_xlabel("x (mm)")
        ax.set_ylabel("y (mm)")
        ax.set_xlim(20, 60)
        ax.set_ylim(20, 70)
    cb = fig.colorbar(im, ax=axes[0].tolist(), shrink=0.9)
    cb.set_label("damage")
    fig.savefig("figs/s6_damage.png", dpi=160)

    fig, ax = plt.subplots(figsize=(5.0, 3.6), constrained_layout=True)
    for prefix in prefixes:
        t, p, v = read_log(prefix)
        ax.plot(v * 1e6, p / 1e6, label=f"G$_{{plane}}$/G$_{{rock}}$ = {ratio_of(prefix)}")
    ax.set_xlabel("crack volume (mm$^2$ per unit thickness)")
    ax.set_ylabel("well pressure (MPa)")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.savefig("figs/s6_pressure.png", dpi=160)


if __name__ == "__main__":
    main(sys.argv[1:] or ["s6_r0.1", "s6_r0.25", "s6_r0.5", "s6_r1.0"])

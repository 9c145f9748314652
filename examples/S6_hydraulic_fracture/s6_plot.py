#!/usr/bin/python3
"""S6 figures: the damage at the end of each run of the sweep (a panel per
run: a row per stress across the planes, a column per fracture-energy ratio
of the planes; one colour bar, axes in mm, the planes and the notch drawn,
the outcome in the title), and the well pressure against the crack volume
of the runs of the middle stress.

    /usr/bin/python3 s6_plot.py --rows "2.0e6 4.0e6 8.0e6" --ratios "0.1 0.25 0.5 1.0"
    /usr/bin/python3 s6_plot.py PREFIX ...      (one row of the runs named)

reads PREFIX.log and the last PREFIX.*.dump of each run
(PREFIX = s6_r<ratio>_sv<sv>); writes figs/s6_damage.png and
figs/s6_pressure.png.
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
PLANES = (26e-3, 50e-3)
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
        if line.strip() == "ITEM: TIME":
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


def sv_of(prefix):
    m = re.search(r"_sv([0-9.e+]+)$", prefix)
    return float(m.group(1)) if m else None


def outcome_of(prefix):
    for line in open(prefix + ".log"):
        if line.startswith("S6 ratio"):
            return line.split(":")[1].split()[0]
    return "?"


def main(grid):
    os.makedirs("figs", exist_ok=True)
    nr, nc = len(grid), max(len(row) for row in grid)
    fig, axes = plt.subplots(nr, nc, figsize=(2.6 * nc + 0.9, 2.7 * nr + 0.3), squeeze=False,
                             constrained_layout=True)
    im = None
    cells = [(axes[i][k], p) for i, row in enumerate(grid) for k, p in enumerate(row)]
    for ax, prefix in cells:
        d, time = read_dump(last_dump(prefix))
        img = damage_grid(d)
        extent = (0, img.shape[1] * DX * 1e3, 0, img.shape[0] * DX * 1e3)
        im = ax.imshow(img, origin="lower", extent=extent, cmap="viridis", vmin=0, vmax=1,
                       interpolation="nearest")
        for yp in PLANES:
            ax.axhline(yp * 1e3, color="w", lw=0.8, ls="--")
        (x1, y1), (x2, y2) = NOTCH
        ax.plot([x1 * 1e3, x2 * 1e3], [y1 * 1e3, y2 * 1e3], color="r", lw=1.5)
        title = f"G$_{{plane}}$/G$_{{rock}}$ = {ratio_of(prefix)}"
        sv = sv_of(prefix)
        if sv is not None:
            title += f", $\\sigma_v$ = {sv / 1e6:g} MPa"
        title += f"\n{outcome_of(prefix)}"
        if time is not None:
            title += f" (t = {time * 1e3:.2f} ms)"
        ax.set_title(title, fontsize=8)
        ax.set_xlabel("x (mm)")
        ax.set_ylabel("y (mm)")
        ax.set_xlim(15, 65)
        ax.set_ylim(13, 63)
    cb = fig.colorbar(im, ax=axes.ravel().tolist(), shrink=0.6)
    cb.set_label("damage (fraction of broken bonds)")
    fig.suptitle("S6: hydraulic fracture from a wellbore notch (red) in a ply between two bedding "
                 "planes (dashed), $\\sigma_h$ = 2 MPa", fontsize=9)
    fig.savefig("figs/s6_damage.png", dpi=130)

    fig, ax = plt.subplots(figsize=(5.0, 3.6), constrained_layout=True)
    for prefix in grid[len(grid) // 2]:
        t, p, v = read_log(prefix)
        ax.plot(v * 1e6, p / 1e6, label=f"G$_{{plane}}$/G$_{{rock}}$ = {ratio_of(prefix)}")
    mid = grid[len(grid) // 2][0]
    sv = sv_of(mid)
    ax.set_title(("" if sv is None else f"$\\sigma_v$ = {sv / 1e6:g} MPa, ") +
                 "$\\sigma_h$ = 2 MPa (thermo samples every 1000 steps)", fontsize=9)
    ax.set_xlabel("crack volume (mm$^2$ per unit thickness)")
    ax.set_ylabel("well pressure (MPa)")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.savefig("figs/s6_pressure.png", dpi=160)


if __name__ == "__main__":
    args = sys.argv[1:]
    if args and args[0] == "--rows":
        rows = args[1].split()
        ratios = args[3].split() if len(args) > 3 and args[2] == "--ratios" else ["0.1", "1.0"]
        main([[f"s6_r{r}_sv{sv}" for r in ratios] for sv in rows])
    else:
        main([args or ["s6_r0.1_sv4.0e6", "s6_r1.0_sv4.0e6"]])

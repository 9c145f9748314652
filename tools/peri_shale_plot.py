#!/usr/bin/python3
"""Figures and movies of PERI_SHALE runs from LAMMPS text dumps.

Reads `dump custom` text files (the columns named in each ITEM: ATOMS
header, e.g. `id type x y z c_dmg[1] c_st[13]` or the names set by
`dump_modify colname`; one or several snapshots per file; the ITEM: TIME
and ITEM: UNITS sections of `dump_modify ... time yes units yes` are read
when present) and draws one column as a continuous map:

  * 2d bodies as they are, 3d bodies as a slice (--slice z=0.01
    --thickness 0.5e-3, metres); every particle a square of the lattice
    spacing found from the positions (nearest-particle image, no moire),
    or a smoothed image (--render interp) at a chosen pixel size (--pixel);
  * a colour bar labelled with the quantity and its unit (defaults from
    the column name, --label to set it), axes in mm, the time in us in
    each panel's title, an optional scale bar, the pre-cracks (--crack),
    ply boundaries or any line (--line), the bedding direction (--bedding);
  * perceptually uniform colour maps: viridis (sequential) for damage and
    other one-signed fields, RdBu_r centred at 0 (diverging) for signed
    stresses, strains and displacements (--diverging / --sequential /
    --cmap);
  * PNG, PDF or SVG by the output's extension; several frames (several
    files, or several snapshots through --frames) side by side with one
    shared colour bar (a sheet, --grid ROWSxCOLS);
  * a movie of a run from the snapshots of its dump(s) when the output
    ends in .mp4 (through ffmpeg, if on PATH; otherwise an animated GIF
    beside it, if Pillow is installed) or .gif (Pillow, else ffmpeg).

A dump whose particles spread in z by less than half a spacing is 2d;
a 3d one is sliced (by default through the layer nearest the middle of z,
with a note on stderr). Panels are numbered from 1, row by row, in the
order of the files given and, within a file, of --frames (--sort: by time);
a movie's frames always run in time order.

Lengths on the command line (--crack, --line, --slice, --thickness,
--spacing) are in the dump's length unit (metres for units si, the
package's unit); the figure shows mm and us. A dump without ITEM: UNITS is
read as si. Every output prints one summary line on stdout,

  PLOT field=NAME min=.. max=.. vmin=.. vmax=.. xlim=A,B ylim=C,D frames=N out=PATH

(min/max: the data plotted, after --scale; vmin/vmax: the colour bar's
range; xlim/ylim: the axes' limits in mm), and --summary FILE writes the
same with per-frame details as JSON.

Errors in the input (a missing or unreadable file, an empty dump, a dump
without the requested column, a slice that selects no particle, a bad
option value) exit with status 2 and a message naming the file and the
problem.

Needs Python 3 with numpy and matplotlib (Debian: /usr/bin/python3 with
python3-numpy, python3-matplotlib; python3-pil for GIF movies, ffmpeg for
MP4).
"""

import argparse
import importlib.util
import itertools
import json
import math
import os
import re
import shutil
import subprocess
import sys

import numpy as np

PROG = "peri_shale_plot"
FILL = 1.05  # squares this much larger than the spacing: no gaps under small strains
MAX_PIXELS = 4_000_000  # per panel; the pixel grows beyond


class PlotError(Exception):
    """An error in the input: reported as 'peri_shale_plot: error: ...', exit 2."""


# ---------------------------------------------------------------- reading


def snapshots(path):
    """Yield a dict (step, time or None, units or None, cols, data: N x ncol
    float array) per snapshot of a LAMMPS text dump, reading it line by
    line (the grammar of tools/peri_shale_vtk.py: LAMMPS writes ITEM: UNITS
    and ITEM: TIME before ITEM: TIMESTEP)."""
    try:
        f = open(path)
    except FileNotFoundError:
        raise PlotError(f"{path}: no such file")
    except IsADirectoryError:
        raise PlotError(f"{path}: is a directory, not a dump file")
    except OSError as e:
        raise PlotError(f"{path}: cannot read it ({e.strerror})")
    step = time = natoms = None
    units = None
    try:
        with f:
            for line in f:
                item = line.strip()
                if not item.startswith("ITEM:"):
                    continue
                try:
                    if item == "ITEM: UNITS":
                        units = next(f).strip()
                    elif item == "ITEM: TIME":
                        time = float(next(f))
                    elif item == "ITEM: TIMESTEP":
                        step = int(next(f).split()[0])
                    elif item == "ITEM: NUMBER OF ATOMS":
                        natoms = int(next(f))
                except (StopIteration, ValueError, IndexError):
                    raise PlotError(f"{path}: '{item}' is not followed by its value "
                                    "(a truncated dump?)")
                if item.startswith("ITEM: ATOMS"):
                    if step is None or natoms is None:
                        raise PlotError(f"{path}: a snapshot without its ITEM: TIMESTEP or "
                                        "ITEM: NUMBER OF ATOMS (not a LAMMPS text dump?)")
                    cols = item.split()[2:]
                    block = list(itertools.islice(f, natoms))
                    if len(block) < natoms:
                        raise PlotError(f"{path}: step {step}: {natoms} atoms announced, "
                                        f"{len(block)} rows found (truncated dump)")
                    try:
                        words = "".join(block).split()
                        data = np.array(words, dtype=float)
                    except ValueError:
                        raise PlotError(f"{path}: step {step}: a value that is not a number")
                    if data.size != natoms * len(cols):
                        raise PlotError(f"{path}: step {step}: a row does not have "
                                        f"{len(cols)} columns")
                    yield dict(file=path, step=step, time=time, units=units, cols=cols,
                               data=data.reshape(natoms, len(cols)))
                    step = time = natoms = None
    except UnicodeDecodeError:
        raise PlotError(f"{path}: not a text file (a binary dump? use dump custom, not "
                        "custom/gz or a binary style)")


# ------------------------------------------------------------ quantities

UNITS = {  # dump units: (to mm, to us, length, stress, velocity)
    "si": (1e3, 1e6, "m", "Pa", "m/s"),
    "cgs": (10.0, 1e6, "cm", "dyn/cm^2", "cm/s"),
}
STRAIN_COMPUTE = ("exx", "eyy", "ezz", "exy", "exz", "eyz",
                  "sxx", "syy", "szz", "sxy", "sxz", "syz", "mises")
SUB = {"xx": "xx", "yy": "yy", "zz": "zz", "xy": "xy", "xz": "xz", "yz": "yz"}


def is_damage(name):
    return re.search(r"dmg|damage", name, re.I) is not None


def canonical(name):
    """The package's name for a column: c_s[k], c_st[k], c_str[k],
    c_strain[k] as compute peri/shale/strain/atom's k-th column; otherwise
    the name itself, lower case."""
    m = re.fullmatch(r"c_(s|st|str|strain)\[(\d+)\]", name)
    if m and 1 <= int(m.group(2)) <= 13:
        return STRAIN_COMPUTE[int(m.group(2)) - 1]
    return name.lower()


def quantity(name, units):
    """(label, scale, signed) of a column from its name: the label with its
    unit after scaling by scale; signed: a diverging map by default."""
    si = units in (None, "si")
    ustress = "MPa" if si else UNITS.get(units, UNITS["si"])[3]
    fstress = 1e-6 if si else 1.0
    lfac, _, lunit, _, vunit = UNITS.get(units or "si", UNITS["si"])
    c = canonical(name)
    if is_damage(name):
        m = re.search(r"\[(\d+)\]$", name)
        k = int(m.group(1)) if m else 1
        if k == 2:
            return "intact bonds (count)", 1.0, False
        if k == 3:
            return "grown damage (fraction of broken bonds)", 1.0, False
        return "damage (fraction of broken bonds)", 1.0, False
    if c in ("mises", "von_mises", "vonmises", "vm", "svm"):
        return f"von Mises stress ({ustress})", fstress, False
    m = re.fullmatch(r"(s|sigma|stress_?)(xx|yy|zz|xy|xz|yz)", c)
    if m:
        return f"stress $\\sigma_{{{m.group(2)}}}$ ({ustress})", fstress, True
    m = re.fullmatch(r"(e|eps|strain_?)(xx|yy|zz|xy|xz|yz)", c)
    if m:
        return f"strain $\\varepsilon_{{{m.group(2)}}}$ (-)", 1.0, True
    m = re.fullmatch(r"(u|d|disp_?)([xyz])", c) or re.fullmatch(r"c_\w*disp\w*\[([1-3])\]()", c)
    if m:
        comp = m.group(2) or "xyz"[int(m.group(1)) - 1]
        return f"displacement $u_{comp}$ (mm)", lfac, True
    if re.fullmatch(r"c_\w*disp\w*\[4\]", c) or c in ("umag", "disp", "dmag", "u"):
        return "displacement magnitude (mm)", lfac, False
    if c in ("vx", "vy", "vz"):
        return f"velocity $v_{c[1]}$ ({vunit})", 1.0, True
    if c == "type":
        return "particle type", 1.0, False
    return name, 1.0, False


# ------------------------------------------------------------ option parsing


def parse_selector(text, opt):
    """'1-4,9' -> {1, 2, 3, 4, 9} (panel or movie frame numbers, from 1)."""
    out = set()
    for item in text.split(","):
        try:
            if "-" in item:
                a, b = item.split("-", 1)
                out.update(range(int(a), int(b) + 1))
            else:
                out.add(int(item))
        except ValueError:
            raise PlotError(f"{opt} ...@{text}: panels are numbers from 1 or ranges such as 1-4")
    return out


def split_at(text):
    spec, _, sel = text.partition("@")
    return spec, sel or None


def floats(text, n, opt):
    try:
        v = [float(w) for w in text.split(",")]
    except ValueError:
        v = []
    if len(v) != n:
        raise PlotError(f"{opt} {text}: expected {n} numbers separated by commas")
    return v


def parse_frames(spec):
    items = []
    for w in spec.split(","):
        w = w.strip()
        if w in ("all", "first", "last"):
            items.append((w, None))
        elif w.startswith("step:"):
            items.append(("step", int(w[5:])))
        elif w.startswith("t:"):
            items.append(("t", float(w[2:].replace("us", ""))))
        else:
            try:
                items.append(("index", int(w)))
            except ValueError:
                raise PlotError(f"--frames {spec}: '{w}' is not all, first, last, an index, "
                                "step:N or t:T (us)")
    return items


def select(snaps, items, path):
    """The snapshots of one file that --frames picks, in the order given."""
    if not snaps:
        return []
    out = []
    for kind, v in items:
        if kind == "all":
            out.extend(snaps)
        elif kind == "first":
            out.append(snaps[0])
        elif kind == "last":
            out.append(snaps[-1])
        elif kind == "index":
            if not -len(snaps) <= v < len(snaps):
                raise PlotError(f"{path}: --frames {v}: the dump has {len(snaps)} snapshots")
            out.append(snaps[v])
        elif kind == "step":
            hit = [s for s in snaps if s["step"] == v]
            if not hit:
                raise PlotError(f"{path}: no snapshot at step {v} (steps "
                                f"{', '.join(str(s['step']) for s in snaps[:12])}"
                                f"{' ...' if len(snaps) > 12 else ''})")
            out.append(hit[0])
        elif kind == "t":
            timed = [s for s in snaps if s["time"] is not None]
            if not timed:
                raise PlotError(f"{path}: --frames t:{v}: the dump has no ITEM: TIME "
                                "(dump_modify ... time yes)")
            tf = UNITS.get(timed[0]["units"] or "si", UNITS["si"])[1]
            out.append(min(timed, key=lambda s: abs(s["time"] * tf - v)))
    return out


# ------------------------------------------------------------ geometry


def lattice_spacing(p):
    """Median nearest-neighbour distance of (a sample of) the particles."""
    n = len(p)
    if n < 2:
        return None
    rng = np.random.default_rng(12345)
    sample = rng.choice(n, size=min(n, 256), replace=False)
    best = []
    for k in range(0, len(sample), 32):
        c = sample[k:k + 32]
        d2 = ((p[None, :, :] - p[c, None, :]) ** 2).sum(axis=2)
        d2[np.arange(len(c)), c] = np.inf
        d2[d2 == 0] = np.inf
        best.append(d2.min(axis=1))
    d = np.sqrt(np.concatenate(best))
    d = d[np.isfinite(d)]
    return float(np.median(d)) if d.size else None


def prepare(snap, a, field, info):
    """The panel of one snapshot: plane coordinates (mm), values, spacing."""
    path, step, cols = snap["file"], snap["step"], snap["cols"]
    units = snap["units"]
    if units is not None and units not in UNITS:
        raise PlotError(f"{path}: step {step}: units {units}: only si and cgs dumps are read "
                        "(lengths in m or cm)")
    lfac, tfac = UNITS[units or "si"][:2]
    if field not in cols:
        raise PlotError(f"{path}: step {step}: no column '{field}' "
                        f"(columns: {' '.join(cols)})")
    pos = []
    for c in "xyz":
        if c in cols:
            pos.append(cols.index(c))
        elif c + "u" in cols:
            pos.append(cols.index(c + "u"))
        else:
            raise PlotError(f"{path}: step {step}: no column {c} (dump the positions: "
                            "x y z or xu yu zu)")
    d = snap["data"]
    if len(d) == 0:
        raise PlotError(f"{path}: step {step}: the snapshot holds no particle")
    if a.type:
        if "type" not in cols:
            raise PlotError(f"{path}: step {step}: --type needs a column type")
        d = d[np.isin(d[:, cols.index("type")], a.type)]
        if len(d) == 0:
            raise PlotError(f"{path}: step {step}: no particle of type "
                            f"{','.join(str(t) for t in a.type)}")
    p = d[:, pos] * lfac
    v = d[:, cols.index(field)] * info["scale"]
    s = a.spacing * lfac if a.spacing else lattice_spacing(p)
    if s is None:
        s = 1.0
    span = p.max(axis=0) - p.min(axis=0)
    three_d = span[2] > 0.5 * s
    plane = (0, 1)
    where = None
    if a.slice or three_d:
        if a.slice:
            ax, c0 = a.slice
        else:
            mid = 0.5 * (p[:, 2].min() + p[:, 2].max())
            ax, c0 = 2, p[np.argmin(np.abs(p[:, 2] - mid)), 2] / lfac
            info["notes"].add(f"{path} is 3d: a slice z={c0:.6g} (give --slice)")
        t = (a.thickness * lfac) if a.thickness else s
        keep = np.abs(p[:, ax] - c0 * lfac) <= 0.5 * t * (1 + 1e-9)
        if not keep.any():
            raise PlotError(f"{path}: step {step}: the slice {'xyz'[ax]}={c0:g} thickness "
                            f"{t / lfac:g} selects no particle ({'xyz'[ax]} of the particles "
                            f"from {p[:, ax].min() / lfac:g} to {p[:, ax].max() / lfac:g})")
        p, v = p[keep], v[keep]
        plane = tuple(i for i in range(3) if i != ax)
        where = f"{'xyz'[ax]} = {c0 * lfac:.4g} mm"
    time = snap["time"] * tfac if snap["time"] is not None else None
    return dict(file=path, step=step, time=time, a=p[:, plane[0]], b=p[:, plane[1]], v=v,
                s=s, names=("xyz"[plane[0]], "xyz"[plane[1]]), where=where, lfac=lfac)


def limits(panels):
    """The axes' limits (mm): every panel's particles and their squares."""
    x0 = min(float(f["a"].min()) - 0.5 * f["s"] for f in panels)
    x1 = max(float(f["a"].max()) + 0.5 * f["s"] for f in panels)
    y0 = min(float(f["b"].min()) - 0.5 * f["s"] for f in panels)
    y1 = max(float(f["b"].max()) + 0.5 * f["s"] for f in panels)
    s = min(f["s"] for f in panels)

    step = 10.0 ** math.floor(math.log10(0.5 * s))

    def snap(v, up):  # outwards to a round number within a tenth of a spacing
        r = (math.ceil if up else math.floor)(v / step - (1e-9 if up else -1e-9)) * step
        return r if abs(r - v) < 0.1 * s else v
    return dict(xlim=(snap(x0, False), snap(x1, True)), ylim=(snap(y0, False), snap(y1, True)))


def make_grid(lims, p):
    """One pixel grid (origin, pixel size p, counts) over the limits."""
    (x0, x1), (y0, y1) = lims["xlim"], lims["ylim"]
    while math.ceil((x1 - x0) / p) * math.ceil((y1 - y0) / p) > MAX_PIXELS:
        p *= 1.25
    nx, ny = max(1, round((x1 - x0) / p)), max(1, math.ceil((y1 - y0) / p - 1e-9))
    p = (x1 - x0) / nx
    return dict(x0=x0, y0=y0, p=p, nx=nx, ny=ny, xlim=lims["xlim"], ylim=lims["ylim"],
                extent=(x0, x0 + nx * p, y0, y0 + ny * p))


def pixel_size(a, ax, lims, panels, vector):
    """(pixel in mm, imshow interpolation): --pixel; for PDF/SVG a quarter
    spacing; for PNG and movies the screen pixel of the axes (an image
    drawn 1:1), unless that is coarser than 2/3 spacing: then half a
    spacing, smoothed down to the screen."""
    s = min(f["s"] for f in panels)
    if a.pixel:
        return a.pixel, "nearest" if vector else "antialiased"
    if vector:
        return s / 4, "nearest"
    w = ax.get_window_extent().width
    p = (lims["xlim"][1] - lims["xlim"][0]) / max(1, round(w))
    if p <= s / 1.5:
        return p, "nearest"
    return s / 2, "antialiased"


def _stamps(a, b, g, reach):
    """For chunks of particles: (particle index, flat pixel, x and y offset
    from the particle to the pixel centre) of every pixel whose centre lies
    within reach (in x and in y) of a particle."""
    x0, y0, p, nx, ny = g["x0"], g["y0"], g["p"], g["nx"], g["ny"]
    ilo = np.floor((a - reach - x0) / p - 0.5).astype(np.int64)
    jlo = np.floor((b - reach - y0) / p - 0.5).astype(np.int64)
    k = int(math.ceil(2 * reach / p)) + 2
    oi, oj = (o.ravel() for o in np.meshgrid(np.arange(k), np.arange(k), indexing="ij"))
    m = max(1, 2_000_000 // (k * k))
    for c0 in range(0, len(a), m):
        c = slice(c0, c0 + m)
        i = ilo[c, None] + oi[None, :]
        j = jlo[c, None] + oj[None, :]
        dx = x0 + (i + 0.5) * p - a[c, None]
        dy = y0 + (j + 0.5) * p - b[c, None]
        ok = (i >= 0) & (i < nx) & (j >= 0) & (j < ny) & (np.abs(dx) <= reach) \
            & (np.abs(dy) <= reach)
        who = np.broadcast_to(np.arange(c0, c0 + i.shape[0])[:, None], i.shape)[ok]
        yield who, (j * nx + i)[ok], dx[ok], dy[ok]


def rasterise(f, g, mode):
    """The panel's image on grid g (NaN outside the body): each pixel takes
    the value of the nearest particle whose square (side FILL x spacing)
    holds its centre; with mode interp, a weighted mean of the particles
    within 1.2 spacings instead (inside the same squares)."""
    a, b, v, s = f["a"], f["b"], f["v"], f["s"]
    npix = g["nx"] * g["ny"]
    parts = list(_stamps(a, b, g, 0.5 * FILL * s))
    who = np.concatenate([w[0] for w in parts])
    pix = np.concatenate([w[1] for w in parts])
    dist = np.concatenate([w[2] ** 2 + w[3] ** 2 for w in parts])
    del parts
    order = np.lexsort((dist, pix))
    pix, who = pix[order], who[order]
    first = np.ones(len(pix), bool)
    first[1:] = pix[1:] != pix[:-1]
    img = np.full(npix, np.nan)
    img[pix[first]] = v[who[first]]
    if mode == "interp":
        r = 1.2 * s
        num = np.zeros(npix)
        den = np.zeros(npix)
        for who, q, dx, dy in _stamps(a, b, g, r):
            d = np.sqrt(dx * dx + dy * dy)
            near = d < r
            w = (1 - d[near] / r) ** 2
            num += np.bincount(q[near], w * v[who[near]], minlength=npix)
            den += np.bincount(q[near], w, minlength=npix)
        good = ~np.isnan(img) & (den > 0)
        img[good] = num[good] / den[good]
    return img.reshape(g["ny"], g["nx"])


# ------------------------------------------------------------ drawing


def fmt_time(t):
    return f"{t:.4g} µs"


def panel_title(a, k, f):
    fmts = a.panel_title or []
    if len(fmts) > 1 and len(fmts) < k:
        fmt = ""
    else:
        fmt = fmts[k - 1] if len(fmts) > 1 else (fmts[0] if fmts else None)
    if fmt is None:
        fmt = "t = {t}" if f["time"] is not None else "step {step}"
        if f["where"]:
            fmt += ", {where}"
    try:
        return fmt.format(t=fmt_time(f["time"]) if f["time"] is not None else f"step {f['step']}",
                          step=f["step"], file=os.path.basename(f["file"]), n=k,
                          where=f["where"] or "")
    except (KeyError, IndexError, ValueError):
        raise PlotError(f"--panel-title {fmt}: only {{t}}, {{step}}, {{file}}, {{n}} and {{where}} "
                        "are replaced (write {{ and }} for braces)")


def overlay(ax, a, k, f, g, legend_items):
    """Pre-cracks, lines, bedding arrow, scale bar, note of panel k (from 1)."""
    import matplotlib.patheffects as pe
    from matplotlib.lines import Line2D
    lf = f["lfac"]
    arts = []
    halo = [pe.Stroke(linewidth=3.2, foreground="black"), pe.Normal()]
    names = f["names"]
    for seg, sel in a.crack:
        if sel and k not in sel:
            continue
        x1, y1, x2, y2 = (w * lf for w in seg)
        arts += ax.plot([x1, x2], [y1, y2], color="white", lw=1.6, solid_capstyle="butt",
                        path_effects=halo, zorder=5)
        legend_items["crack"] = Line2D([], [], color="white", lw=1.6, path_effects=halo,
                                       label=a.crack_label)
    for spec, sel in a.line:
        if sel and k not in sel:
            continue
        m = re.fullmatch(r"([xyz])=(.+)", spec)
        if m:
            axis, val = m.group(1), float(m.group(2)) * lf
            if axis not in names:
                raise PlotError(f"--line {spec}: the plot's axes are {names[0]} and {names[1]}")
            if axis == names[1]:
                xs, ys = list(g["xlim"]), [val, val]
            else:
                xs, ys = [val, val], list(g["ylim"])
        else:
            x1, y1, x2, y2 = (w * lf for w in floats(spec, 4, "--line"))
            xs, ys = [x1, x2], [y1, y2]
        arts += ax.plot(xs, ys, color="white", lw=1.2, ls=(0, (4, 2)), path_effects=halo,
                        zorder=4)
        legend_items["line"] = Line2D([], [], color="white", lw=1.2, ls=(0, (4, 2)),
                                      path_effects=halo, label=a.line_label)
    if a.bedding is not None:
        th = math.radians(a.bedding)
        w, h = g["xlim"][1] - g["xlim"][0], g["ylim"][1] - g["ylim"][0]
        r = 0.08 * min(w, h)
        cx, cy = g["xlim"][1] - 2.2 * r, g["ylim"][1] - 1.7 * r
        from matplotlib.patches import Circle
        arts.append(ax.add_patch(Circle((cx, cy), 1.45 * r, fc="white", ec="0.3", alpha=0.85,
                                        zorder=6)))
        arts.append(ax.annotate("", xy=(cx + r * math.cos(th), cy + r * math.sin(th)),
                    xytext=(cx - r * math.cos(th), cy - r * math.sin(th)),
                    arrowprops=dict(arrowstyle="<->", color="black", lw=1.4), zorder=7))
        arts.append(ax.text(cx, cy - 1.5 * r, f"bedding {a.bedding:g}°", ha="center",
                            va="top", fontsize=7, zorder=7,
                            bbox=dict(fc="white", ec="none", alpha=0.85, pad=1.0)))
    if a.scalebar:
        from mpl_toolkits.axes_grid1.anchored_artists import AnchoredSizeBar
        arts.append(ax.add_artist(AnchoredSizeBar(ax.transData, a.scalebar, f"{a.scalebar:g} mm",
                                      "lower right", pad=0.4, borderpad=0.4, sep=3,
                                      frameon=True, size_vertical=0.0, color="black",
                                      fontproperties=dict(size=8))))
    if a.note:
        arts.append(ax.text(0.02, 0.02, a.note, transform=ax.transAxes, fontsize=8,
                            va="bottom", bbox=dict(fc="white", ec="none", alpha=0.8), zorder=8))
    return arts


def colour(a, info, lo, hi):
    """(cmap name, vmin, vmax, diverging)."""
    div = a.diverging or (info["signed"] and not a.sequential)
    if div:
        m = max(abs(lo), abs(hi))
        if a.vmax is not None:
            m = abs(a.vmax)
        elif a.vmin is not None:
            m = abs(a.vmin)
        if m == 0:
            m = 1.0
        return a.cmap or "RdBu_r", -m, m, True
    vmin = lo if a.vmin is None else a.vmin
    vmax = hi if a.vmax is None else a.vmax
    if vmax <= vmin:
        if info["damage"] and vmin == 0:
            vmax = 1.0
        else:
            pad = abs(vmin) * 0.01 or 1.0
            vmin, vmax = vmin - pad, vmax + pad
    return a.cmap or "viridis", vmin, vmax, False


def figure_size(a, g, rows, cols):
    if a.size:
        return a.size
    w = g["xlim"][1] - g["xlim"][0]
    h = g["ylim"][1] - g["ylim"][0]
    pw = min(4.2, 11.0 / cols) if cols > 1 else 5.0
    ph = pw * h / w
    cap = 5.5 if rows == 1 else 4.0  # tall bodies: narrower panels
    if ph > cap:
        pw *= cap / ph
        ph = cap
    left = 0.75 + (0.25 if a.row_label else 0)  # y label and ticks
    return (cols * (pw + 0.1) + left + 1.0,
            rows * (ph + 0.45) + 0.45 + (0.35 if a.title else 0))


def setup_axes(ax, a, f, g, row0=True, col0=True, bottom=True, row_label=None):
    ax.set_xlim(g["xlim"])
    ax.set_ylim(g["ylim"])
    ax.set_aspect("equal")
    ax.set_facecolor("white")
    if a.no_axes:
        ax.set_xticks([])
        ax.set_yticks([])
        for sp in ax.spines.values():
            sp.set_visible(False)
        if row_label and col0:
            ax.set_ylabel(row_label)
        return
    if bottom:
        ax.set_xlabel(f"{f['names'][0]} (mm)")
    if col0:
        ax.set_ylabel((row_label + "\n" if row_label else "") + f"{f['names'][1]} (mm)")
    ax.tick_params(labelsize=8)


def draw(a, panels, info, out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib import colormaps
    from matplotlib.cm import ScalarMappable
    from matplotlib.colors import Normalize

    lims = limits(panels)
    lo = min(float(np.nanmin(f["v"])) for f in panels)
    hi = max(float(np.nanmax(f["v"])) for f in panels)
    cmap_name, vmin, vmax, div = colour(a, info, lo, hi)
    try:
        cmap = colormaps[cmap_name].copy()
    except KeyError:
        raise PlotError(f"--cmap {cmap_name}: no such matplotlib colour map "
                        "(viridis, cividis, magma, inferno, RdBu_r, coolwarm, ...)")
    try:
        bad = a.background or ("0.4" if div else "0.82")
        cmap.set_bad(bad)  # no material: outside the body, open cracks
    except ValueError:
        raise PlotError(f"--background {a.background}: not a matplotlib colour")
    norm = Normalize(vmin, vmax)
    n = len(panels)
    if a.grid:
        rows, cols = a.grid
        if rows * cols < n:
            raise PlotError(f"--grid {rows}x{cols}: {n} frames do not fit")
    else:
        cols = min(n, 5)
        rows = math.ceil(n / cols)
    ext = os.path.splitext(out)[1].lower()
    movie = ext in (".mp4", ".gif")
    if movie:
        rows = cols = 1
    fig, axes = plt.subplots(rows, cols, squeeze=False, sharex=True, sharey=True, dpi=a.dpi,
                             figsize=figure_size(a, lims, rows, cols), layout="constrained")
    legend_items = {}
    used = []
    arts = []
    for k in range(1, rows * cols + 1):
        ax = axes[(k - 1) // cols][(k - 1) % cols]
        if k > (1 if movie else n):
            ax.set_visible(False)
            continue
        f = panels[k - 1]
        r = (k - 1) // cols
        rl = a.row_label[r] if a.row_label and r < len(a.row_label) else None
        setup_axes(ax, a, f, lims, col0=(k - 1) % cols == 0,
                   bottom=(r == rows - 1 or k + cols > n), row_label=rl)
        ax.set_title(panel_title(a, k, f), fontsize=9)
        arts = overlay(ax, a, k, f, lims, legend_items)
        used.append(ax)
    if legend_items and a.legend != "none":
        used[0].legend(handles=list(legend_items.values()), loc=a.legend, fontsize=7,
                       framealpha=0.85, facecolor="0.85", edgecolor="0.4")
    sm = ScalarMappable(norm=norm, cmap=cmap)
    cb = fig.colorbar(sm, ax=used, shrink=min(1.0, 0.9 if rows == 1 else 0.6), aspect=30,
                      extend="neither")
    cb.set_label(info["label"])
    if a.title:
        fig.suptitle(a.title, fontsize=11)
    # the layout first (it does not depend on the images), then the images
    # at the axes' resolution
    fig.canvas.draw()
    fig.set_layout_engine("none")
    p, interp = pixel_size(a, used[0], lims, panels, ext in (".pdf", ".svg"))
    g = make_grid(lims, p)
    images = []
    for k, ax in enumerate(used, 1):
        img = rasterise(panels[k - 1], g, a.render)
        images.append(ax.imshow(np.ma.masked_invalid(img), origin="lower", extent=g["extent"],
                                cmap=cmap, norm=norm, interpolation=interp, zorder=1))
        ax.set_xlim(lims["xlim"])
        ax.set_ylim(lims["ylim"])
    summary = dict(field=info["field"], label=info["label"], min=lo, max=hi,
                   vmin=float(cb.mappable.norm.vmin), vmax=float(cb.mappable.norm.vmax),
                   cmap=cmap_name, xlim=[float(v) for v in used[0].get_xlim()],
                   ylim=[float(v) for v in used[0].get_ylim()], units="mm, us",
                   pixel_mm=g["p"], render=a.render,
                   frames=[dict(file=f["file"], step=f["step"], time_us=f["time"],
                                particles=int(len(f["v"])), spacing_mm=f["s"],
                                min=float(np.nanmin(f["v"])), max=float(np.nanmax(f["v"])),
                                slice=f["where"]) for f in panels])
    if movie:
        out = write_movie(a, fig, used[0], images[0], panels, g, arts, out, ext)
    else:
        try:
            fig.savefig(out, dpi=a.dpi)
        except (ValueError, OSError) as e:
            raise PlotError(f"{out}: cannot write it ({e})")
    plt.close(fig)
    summary["out"] = out
    return summary


def write_movie(a, fig, ax, im, panels, g, arts, out, ext):
    from matplotlib import animation
    have_pil = importlib.util.find_spec("PIL") is not None
    ffmpeg = shutil.which("ffmpeg")
    if ext == ".mp4" and ffmpeg:
        # (codec h264: matplotlib then rounds the frame to even pixel counts
        # and asks for yuv420p, which players expect)
        writer = animation.FFMpegWriter(fps=a.fps, codec="h264")
    elif ext == ".mp4" and have_pil:
        gif = os.path.splitext(out)[0] + ".gif"
        print(f"{PROG}: ffmpeg is not on PATH (Debian: apt-get install ffmpeg): "
              f"writing {gif}, an animated GIF, instead of {out}", file=sys.stderr)
        out, writer = gif, animation.PillowWriter(fps=a.fps)
    elif ext == ".gif" and have_pil:
        writer = animation.PillowWriter(fps=a.fps)
    elif ext == ".gif" and ffmpeg:
        writer = animation.FFMpegWriter(fps=a.fps)
    else:
        raise PlotError(f"{out}: cannot write a movie: no ffmpeg on PATH and no Pillow "
                        "(Debian: apt-get install ffmpeg, or python3-pil for GIFs)")
    try:
        with writer.saving(fig, out, dpi=a.dpi):
            for k, f in enumerate(panels, 1):
                if k > 1:
                    for art in arts:
                        art.remove()
                    im.set_data(np.ma.masked_invalid(rasterise(f, g, a.render)))
                    ax.set_title(panel_title(a, k, f), fontsize=9)
                    arts = overlay(ax, a, k, f, g, {})
                writer.grab_frame()
    except (OSError, RuntimeError, ValueError, subprocess.CalledProcessError) as e:
        if os.path.isfile(out) and os.path.getsize(out) == 0:
            os.remove(out)
        raise PlotError(f"{out}: writing the movie failed ({e})")
    return out


# ------------------------------------------------------------ main


VALUE_OPTS = ("--crack", "--line", "--lines", "--slice", "--vmin", "--vmax", "--scale",
              "--bedding", "--thickness", "--spacing", "--pixel")


def parse_args(argv):
    # '--crack -1e-3,...': a value that starts with a minus sign, not an option
    argv = list(argv)
    k = 0
    while k < len(argv) - 1:
        if argv[k] in VALUE_OPTS and re.match(r"-[\d.]", argv[k + 1]):
            argv[k:k + 2] = [argv[k] + "=" + argv[k + 1]]
        k += 1
    doc = __doc__
    ap = argparse.ArgumentParser(
        prog="peri_shale_plot.py", formatter_class=argparse.RawDescriptionHelpFormatter,
        description=doc,
        epilog="""examples (from examples/minimal, after its deck ran):
  /usr/bin/python3 ../../tools/peri_shale_plot.py minimal_2d.61.dump -o damage.png \\
      --crack -1e-3,5e-3,6e-3,5e-3 --scalebar 5
  ... minimal_2d.61.dump --field syy -o syy.pdf                   (diverging, MPa)
  ... minimal_2d.0.dump minimal_2d.61.dump -o both.png            (two panels, one bar)
  ... run.dump --frames all -o run.mp4 --fps 8                    (a movie)
  ... minimal_3d.32.dump --slice z=1.25e-3 -o slice.svg           (a 3d slice)
  S3's sheet (5 x 4 panels, the flaws per row): examples/S3_two_ply/run.sh""")
    ap.add_argument("dumps", nargs="+", metavar="DUMP",
                    help="LAMMPS text dump files (dump custom); the frames are taken from "
                         "each file in the order given")
    ap.add_argument("-o", "--output", metavar="FILE",
                    help="output: .png, .pdf or .svg (a figure), .mp4 or .gif (a movie); "
                         "default: the first dump's name with _FIELD.png")
    g = ap.add_argument_group("what to plot")
    g.add_argument("-f", "--field", metavar="COLUMN",
                   help="the column to map (as named in ITEM: ATOMS); default: the first "
                        "column whose name holds dmg or damage")
    g.add_argument("--frames", default=None, metavar="SPEC",
                   help="which snapshots of each file: a comma list of all, first, last, "
                        "an index (0 first, -1 last), step:N, t:T (the snapshot nearest T "
                        "us); default last (all for a movie)")
    g.add_argument("--sort", action="store_true",
                   help="order the frames by time (by step without ITEM: TIME); a movie "
                        "always is")
    g.add_argument("--type", metavar="T1,T2",
                   type=lambda s: [int(w) for w in s.split(",")],
                   help="only particles of these types (needs a column type)")
    g.add_argument("--slice", metavar="AXIS=VALUE",
                   help="the particles of a 3d body within --thickness of the plane AXIS = "
                        "VALUE (x, y or z; dump length units, metres); default for a 3d "
                        "dump: the layer nearest the middle of z")
    g.add_argument("--thickness", type=float, metavar="T",
                   help="slab width of --slice (dump units; default one lattice spacing: one "
                        "layer when VALUE is a layer's coordinate)")
    g.add_argument("--spacing", type=float, metavar="DX",
                   help="lattice spacing (dump units); default: the median nearest-"
                        "neighbour distance of the particles")
    g.add_argument("--scale", type=float, metavar="F",
                   help="multiply the column by F (default 1, and 1e-6 for stresses in Pa "
                        "shown in MPa, 1e3 for displacements in m shown in mm)")
    g = ap.add_argument_group("map and colours")
    g.add_argument("--render", choices=("squares", "interp"), default="squares",
                   help="squares: each particle a square of the lattice spacing (the nearest "
                        "particle's value in each pixel, 5%% larger than the spacing so that "
                        "small strains leave no gaps, while a crack's opening shows); interp: "
                        "a smoothed image (weighted mean of the particles within 1.2 "
                        "spacings), inside the same squares. Default squares")
    g.add_argument("--pixel", type=float, metavar="MM",
                   help="image pixel size in mm (default a quarter of the spacing; larger "
                        "if a panel would exceed 4 million pixels)")
    g.add_argument("--label", metavar="TEXT",
                   help="colour bar label with unit (default from the column: damage -> "
                        "'damage (fraction of broken bonds)', sxx -> stress (MPa), mises, "
                        "ux (mm), c_st[k] as compute peri/shale/strain/atom column k, ...)")
    g.add_argument("--cmap", metavar="NAME",
                   help="matplotlib colour map (default viridis, or RdBu_r for a diverging "
                        "map; perceptually uniform: viridis, cividis, magma, inferno)")
    g.add_argument("--background", metavar="COLOUR",
                   help="colour where there is no material: outside the body and in a "
                        "crack opened wider than 5%% of a spacing (a matplotlib colour; "
                        "default light grey, 0.82, or dark grey, 0.4, with a diverging "
                        "map; none for transparent)")
    g.add_argument("--diverging", action="store_true",
                   help="a diverging map centred at 0, range +-max|value| (default for signed "
                        "stresses, strains, displacements, velocities)")
    g.add_argument("--sequential", action="store_true",
                   help="a sequential map even for a signed quantity")
    g.add_argument("--vmin", type=float, help="colour bar minimum (default the data's)")
    g.add_argument("--vmax", type=float, help="colour bar maximum (default the data's)")
    g = ap.add_argument_group("annotations (coordinates in dump units, metres, in the plot's "
                              "plane: x, y for a 2d body or a z slice)")
    g.add_argument("--crack", action="append", default=[], metavar="X1,Y1,X2,Y2[@PANELS]",
                   help="a pre-crack segment (repeatable); @1-4,9 draws it in those panels "
                        "(or movie frames) only, counted from 1")
    g.add_argument("--line", "--lines", action="append", default=[],
                   metavar="y=V|x=V|X1,Y1,X2,Y2[@PANELS]",
                   help="a dashed line across the body at y = V or x = V, or a segment: ply "
                        "boundaries, bedding planes (repeatable)")
    g.add_argument("--crack-label", default="pre-crack", help="legend entry of --crack")
    g.add_argument("--line-label", default="ply boundary", help="legend entry of --line")
    g.add_argument("--bedding", type=float, metavar="ANGLE",
                   help="draw the bedding direction, ANGLE degrees from the x axis")
    g.add_argument("--scalebar", type=float, metavar="MM", help="a scale bar of this length")
    g.add_argument("--no-axes", action="store_true",
                   help="no axes, ticks or labels (with --scalebar)")
    g.add_argument("--legend", default="upper left", metavar="LOC",
                   help="where the overlays' legend goes in the first panel (a matplotlib "
                        "loc, or none); default upper left")
    g.add_argument("--note", metavar="TEXT", help="a text in each panel's lower left corner")
    g = ap.add_argument_group("layout and output")
    g.add_argument("--title", metavar="TEXT", help="figure title")
    g.add_argument("--panel-title", action="append", metavar="FMT",
                   help="panel title: once for all panels or once per panel; {t} (time in "
                        "us), {step}, {file}, {n} (panel number), {where} (slice) are "
                        "replaced; default 't = {t}'")
    g.add_argument("--row-label", action="append", metavar="TEXT",
                   help="a label left of each row (repeatable, top row first)")
    g.add_argument("--grid", metavar="ROWSxCOLS",
                   help="panel layout (default up to 5 panels per row)")
    g.add_argument("--size", metavar="W,H", help="figure size in inches")
    g.add_argument("--dpi", type=float, default=150, help="resolution of PNG and movies "
                   "(default 150)")
    g.add_argument("--fps", type=float, default=5, help="movie frames per second (default 5)")
    g.add_argument("--summary", metavar="FILE.json",
                   help="also write the summary (ranges, limits, frames) as JSON")
    a = ap.parse_intermixed_args(argv)  # options between the dump files too
    try:
        a.crack = [(floats(s, 4, "--crack"), parse_selector(sel, "--crack") if sel else None)
                   for s, sel in map(split_at, a.crack)]
        a.line = [(s, parse_selector(sel, "--line") if sel else None)
                  for s, sel in map(split_at, a.line)]
        for spec, _ in a.line:
            m = re.fullmatch(r"([xyz])=(.+)", spec)
            if m:
                try:
                    float(m.group(2))
                except ValueError:
                    raise PlotError(f"--line {spec}: {m.group(2)} is not a number")
            else:
                floats(spec, 4, "--line")
        if a.slice:
            m = re.fullmatch(r"\s*([xyz])\s*=\s*(\S+)\s*", a.slice)
            if not m:
                raise PlotError(f"--slice {a.slice}: expected x=V, y=V or z=V (dump units)")
            a.slice = ("xyz".index(m.group(1)), float(m.group(2)))
        if a.grid:
            m = re.fullmatch(r"(\d+)x(\d+)", a.grid)
            if not m or int(m.group(1)) < 1 or int(m.group(2)) < 1:
                raise PlotError(f"--grid {a.grid}: expected ROWSxCOLS, e.g. 5x4")
            a.grid = (int(m.group(1)), int(m.group(2)))
        if a.size:
            a.size = tuple(floats(a.size, 2, "--size"))
        if a.diverging and a.sequential:
            raise PlotError("--diverging and --sequential exclude each other")
    except ValueError as e:
        raise PlotError(str(e))
    return a


def main(argv):
    a = parse_args(argv)
    out = a.output
    movie = bool(out) and os.path.splitext(out)[1].lower() in (".mp4", ".gif")
    if out and os.path.splitext(out)[1].lower() not in (".png", ".pdf", ".svg", ".mp4", ".gif"):
        raise PlotError(f"{out}: the output must end in .png, .pdf, .svg, .mp4 or .gif")
    items = parse_frames(a.frames or ("all" if movie else "last"))
    info = dict(notes=set())
    panels = []
    for path in a.dumps:
        snaps = list(snapshots(path))
        if not snaps:
            raise PlotError(f"{path}: empty dump: no snapshot (no ITEM: ATOMS section)")
        chosen = select(snaps, items, path)
        if "field" not in info:
            cols = snaps[0]["cols"]
            field = a.field
            if field is None:
                hits = [c for c in cols if is_damage(c)]
                if not hits:
                    raise PlotError(f"{path}: no damage column (a name with dmg or damage); "
                                    f"choose one with --field (columns: {' '.join(cols)})")
                hits.sort(key=lambda c: (not (c.lower() in ("damage", "dmg")
                                              or c.endswith("[1]")), cols.index(c)))
                field = hits[0]
            label, scale, signed = quantity(field, snaps[0]["units"])
            info.update(field=field, label=a.label or label,
                        scale=a.scale if a.scale is not None else scale, signed=signed,
                        damage=is_damage(field))
        for s in chosen:
            panels.append(prepare(s, a, info["field"], info))
        del snaps
    if a.sort or movie:
        panels.sort(key=lambda f: (f["time"] if f["time"] is not None else -1, f["step"]))
    for note in sorted(info["notes"]):
        print(f"{PROG}: {note}", file=sys.stderr)
    if not out:
        stem = re.sub(r"(\.\d+)?\.dump$", "", a.dumps[0])
        out = f"{stem}_{re.sub(r'[^A-Za-z0-9_]+', '_', info['field']).strip('_')}.png"
    s = draw(a, panels, info, out)
    print(f"PLOT field={s['field']} min={s['min']:.10g} max={s['max']:.10g} "
          f"vmin={s['vmin']:.10g} vmax={s['vmax']:.10g} "
          f"xlim={s['xlim'][0]:.10g},{s['xlim'][1]:.10g} "
          f"ylim={s['ylim'][0]:.10g},{s['ylim'][1]:.10g} frames={len(panels)} out={s['out']}")
    if a.summary:
        try:
            with open(a.summary, "w") as f:
                json.dump(s, f, indent=1)
        except OSError as e:
            raise PlotError(f"{a.summary}: cannot write it ({e.strerror})")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except PlotError as e:
        print(f"{PROG}: error: {e}", file=sys.stderr)
        sys.exit(2)

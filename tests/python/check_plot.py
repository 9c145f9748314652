#!/usr/bin/python3
"""tools/peri_shale_plot.py on small dumps it writes here (no LAMMPS): a 2d
plate of two snapshots (dump_modify time yes units yes) and a 3d block.
The figures (PNG, PDF, SVG, a sheet of two frames, a GIF movie) are made;
the colour bar spans the data's minimum and maximum (symmetric about 0 for
a diverging map); the axes' limits hold the body's extent in mm, within a
spacing; bad input (a missing file, an empty dump, a dump without the
column, a slice that selects no particle) exits with status 2 and a
message naming the file and the problem. Prints CHECK plot passed.

usage: check_plot.py path/to/peri_shale_plot.py"""

import importlib.util
import json
import os
import shutil
import subprocess
import sys
import tempfile

tool = sys.argv[1]
d = tempfile.mkdtemp(prefix="check_plot_")
DX = 0.5e-3


def write_dump(path, snaps, cols):
    """snaps: (step, time or None, rows); rows: tuples matching cols."""
    with open(path, "w") as f:
        for step, time, rows in snaps:
            if time is not None:
                f.write(f"ITEM: UNITS\nsi\nITEM: TIME\n{time!r}\n")
            f.write(f"ITEM: TIMESTEP\n{step}\nITEM: NUMBER OF ATOMS\n{len(rows)}\n")
            f.write("ITEM: BOX BOUNDS ss ss pp\n0 1e-2\n0 5e-3\n-2.5e-4 2.5e-4\n")
            f.write("ITEM: ATOMS " + " ".join(cols) + "\n")
            for r in rows:
                f.write(" ".join(repr(v) for v in r) + "\n")


def run(*args, code=0):
    r = subprocess.run([sys.executable, tool, *args], capture_output=True, text=True,
                       timeout=120)
    assert r.returncode == code, (args, r.returncode, r.stdout, r.stderr)
    return r


def plot_line(r):
    line = [w for w in r.stdout.splitlines() if w.startswith("PLOT ")]
    assert len(line) == 1, r.stdout
    out = {}
    for w in line[0].split()[1:]:
        k, v = w.split("=", 1)
        out[k] = v
    for k in ("min", "max", "vmin", "vmax"):
        out[k] = float(out[k])
    for k in ("xlim", "ylim"):
        out[k] = tuple(float(v) for v in out[k].split(","))
    return out


def close(a, b):
    return abs(a - b) <= 1e-9 * max(1.0, abs(a), abs(b))


def assert_extent(s, xs, ys, dx=DX):
    """The axes hold the particles' extent in mm, within one spacing."""
    for lim, v in ((s["xlim"], xs), (s["ylim"], ys)):
        lo, hi = min(v) * 1e3, max(v) * 1e3
        assert lim[0] <= lo and lim[1] >= hi, (lim, lo, hi)
        assert lim[0] >= lo - dx * 1e3 and lim[1] <= hi + dx * 1e3, (lim, lo, hi)


def magic(path, head):
    with open(path, "rb") as f:
        start = f.read(64)
    assert head in start, (path, start[:16])


# --- a 2d plate, 20 x 10 particles, two snapshots
cols2 = ["id", "type", "x", "y", "z", "c_dmg[1]", "syy"]
snaps2 = []
for step, time in ((0, 0.0), (400, 1.2e-5)):
    rows = []
    for j in range(10):
        for i in range(20):
            x, y = (i + 0.5) * DX, (j + 0.5) * DX * (1 + step * 1e-6)
            dmg = 0.0 if step == 0 else max(0.0, 0.6 - 0.05 * abs(j - 4.5) - 0.02 * i)
            syy = (j - 3) * 1.5e6 + i * 1e5 + step * 1e3
            rows.append((1 + i + 20 * j, 1 + (j >= 5), x, y, 0.0, dmg, syy))
    snaps2.append((step, time, rows))
dump2 = os.path.join(d, "plate.dump")
write_dump(dump2, snaps2, cols2)
last = snaps2[-1][2]
xs, ys = [r[2] for r in last], [r[3] for r in last]

# the default: the last snapshot's damage, PNG, with every overlay
png = os.path.join(d, "plate.png")
js = os.path.join(d, "plate.json")
r = run(dump2, "-o", png, "--crack", "-1e-3,2.5e-3,3e-3,2.5e-3", "--line", "y=2.5e-3",
        "--bedding", "30", "--scalebar", "2", "--summary", js)
s = plot_line(r)
magic(png, b"\x89PNG")
dmg = [row[5] for row in last]
assert s["field"] == "c_dmg[1]", s
assert close(s["min"], min(dmg)) and close(s["max"], max(dmg)), (s, min(dmg), max(dmg))
assert close(s["vmin"], min(dmg)) and close(s["vmax"], max(dmg)), s
assert_extent(s, xs, ys)
j = json.load(open(js))
assert j["label"] == "damage (fraction of broken bonds)", j["label"]
assert len(j["frames"]) == 1 and j["frames"][0]["step"] == 400, j["frames"]
assert abs(j["frames"][0]["time_us"] - 12.0) < 1e-9, j["frames"]
assert abs(j["frames"][0]["spacing_mm"] - 0.5) < 0.01, j["frames"]
assert close(j["vmin"], s["vmin"]) and close(j["xlim"][1], s["xlim"][1]), (j, s)

# both snapshots side by side, one colour bar over both: PDF
pdf = os.path.join(d, "sheet.pdf")
s = plot_line(run(dump2, "--frames", "all", "-o", pdf, "--field", "c_dmg[1]", "--grid", "1x2"))
magic(pdf, b"%PDF")
assert s["frames"] == "2" and close(s["min"], 0.0) and close(s["max"], max(dmg)), s
xs0 = xs + [r[2] for r in snaps2[0][2]]
ys0 = ys + [r[3] for r in snaps2[0][2]]
assert_extent(s, xs0, ys0)

# a signed stress: diverging, centred at 0, in MPa; SVG
svg = os.path.join(d, "syy.svg")
s = plot_line(run(dump2, "--field", "syy", "-o", svg))
magic(svg, b"<?xml")
syy = [row[6] * 1e-6 for row in last]
m = max(abs(min(syy)), abs(max(syy)))
assert close(s["min"], min(syy)) and close(s["max"], max(syy)), (s, min(syy), max(syy))
assert close(s["vmin"], -m) and close(s["vmax"], m), (s, m)
# the same sequential, explicit range and the smoothed image
s = plot_line(run(dump2, "--field", "syy", "--sequential", "--render", "interp", "--vmin", "-5",
                  "-o", os.path.join(d, "syy_seq.png")))
assert close(s["vmin"], -5.0) and close(s["vmax"], max(syy)), s

# a movie of the two snapshots: a GIF through Pillow (or ffmpeg)
gif = os.path.join(d, "plate.gif")
have_pil = importlib.util.find_spec("PIL") is not None
if have_pil or shutil.which("ffmpeg"):
    s = plot_line(run(dump2, "-o", gif, "--fps", "2", "--crack", "-1e-3,2.5e-3,3e-3,2.5e-3@2"))
    assert s["frames"] == "2", s
    magic(gif, b"GIF8")
else:
    r = run(dump2, "-o", gif, code=2)
    assert "cannot write a movie" in r.stderr, r.stderr
# an MP4 through ffmpeg where it is installed (else a GIF beside it, or a message)
mp4 = os.path.join(d, "plate.mp4")
r = run(dump2, "-o", mp4, code=0 if have_pil or shutil.which("ffmpeg") else 2)
if shutil.which("ffmpeg"):
    magic(mp4, b"ftyp")
elif have_pil:
    assert "ffmpeg is not on PATH" in r.stderr and plot_line(r)["out"].endswith(".gif"), r.stderr
    magic(os.path.join(d, "plate.gif"), b"GIF8")

# --- a 3d block, 6 x 6 x 6 particles: the slice through the third layer
cols3 = ["id", "type", "x", "y", "z", "damage"]
rows3 = []
for k in range(6):
    for j in range(6):
        for i in range(6):
            rows3.append((1 + i + 6 * j + 36 * k, 1, (i + 0.5) * DX, (j + 0.5) * DX,
                          (k + 0.5) * DX, 0.01 * (i + j) + 0.1 * k))
dump3 = os.path.join(d, "block.dump")
write_dump(dump3, [(100, 5e-6, rows3)], cols3)
z0 = 2.5 * DX
layer = [r for r in rows3 if abs(r[4] - z0) < 1e-12]
s = plot_line(run(dump3, "--slice", f"z={z0!r}", "-o", os.path.join(d, "block.png")))
v = [r[5] for r in layer]
assert close(s["min"], min(v)) and close(s["max"], max(v)), (s, min(v), max(v))
assert_extent(s, [r[2] for r in layer], [r[3] for r in layer])
# an x slice: the plane's axes are y and z
s = plot_line(run(dump3, "--slice", f"x={z0!r}", "--thickness", repr(3 * DX), "-o",
                  os.path.join(d, "block_x.svg")))
sel = [r for r in rows3 if abs(r[2] - z0) <= 1.5 * DX + 1e-12]
assert close(s["max"], max(r[5] for r in sel)), s
assert_extent(s, [r[3] for r in sel], [r[4] for r in sel])

# --- bad input: status 2, a message naming the file and the problem
missing = os.path.join(d, "nothere.dump")
r = run(missing, "-o", os.path.join(d, "x.png"), code=2)
assert missing in r.stderr and "no such file" in r.stderr, r.stderr
empty = os.path.join(d, "empty.dump")
open(empty, "w").close()
r = run(empty, "-o", os.path.join(d, "x.png"), code=2)
assert empty in r.stderr and "empty dump" in r.stderr, r.stderr
r = run(dump2, "--field", "c_st[13]", "-o", os.path.join(d, "x.png"), code=2)
assert dump2 in r.stderr and "no column 'c_st[13]'" in r.stderr, r.stderr
nodmg = os.path.join(d, "nodamage.dump")
write_dump(nodmg, [(0, None, [(1, 1, 0.0, 0.0, 0.0)])], ["id", "type", "x", "y", "z"])
r = run(nodmg, code=2)
assert nodmg in r.stderr and "no damage column" in r.stderr, r.stderr
r = run(dump3, "--slice", "z=0.05", "-o", os.path.join(d, "x.png"), code=2)
assert dump3 in r.stderr and "selects no particle" in r.stderr, r.stderr
truncated = os.path.join(d, "truncated.dump")
with open(dump2) as f:
    text = f.read()
with open(truncated, "w") as f:
    f.write(text[: len(text) - 200])
r = run(truncated, "--frames", "all", code=2)
assert truncated in r.stderr and "step 400" in r.stderr, r.stderr
assert not os.path.exists(os.path.join(d, "x.png"))
# the help documents the options
r = run("--help")
for opt in ("--field", "--slice", "--thickness", "--crack", "--line", "--bedding", "--scalebar",
            "--diverging", "--frames", "--grid", "--summary", ".mp4", ".gif"):
    assert opt in r.stdout, opt
shutil.rmtree(d)
print("CHECK plot passed")

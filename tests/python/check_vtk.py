#!/usr/bin/python3
"""tools/peri_shale_vtk.py on a dump of two snapshots (one with a time):
the VTK files hold every particle at its position, every other column as
point data with the dump's numbers, the time as TimeValue; a malformed
dump is an error naming the step. Prints CHECK vtk passed."""

import os
import subprocess
import sys
import tempfile

tool = sys.argv[1]
d = tempfile.mkdtemp()
dump = os.path.join(d, "run.dump")
rows0 = [(1, 1, 0.25e-3, 0.25e-3, 0.0, 0.0), (2, 1, 0.75e-3, 0.25e-3, 0.0, 0.125),
         (3, 2, 0.25e-3, 0.75e-3, 0.0, 0.5)]
with open(dump, "w") as f:
    for step, time, shift in ((0, None, 0.0), (200, 4.5e-6, 1e-6)):
        # (as LAMMPS writes them with dump_modify time yes units yes)
        if time is not None:
            f.write(f"ITEM: UNITS\nsi\nITEM: TIME\n{time!r}\n")
        f.write(f"ITEM: TIMESTEP\n{step}\n")
        f.write(f"ITEM: NUMBER OF ATOMS\n{len(rows0)}\n")
        f.write("ITEM: BOX BOUNDS ss ss pp\n0 1e-3\n0 1e-3\n-2.5e-4 2.5e-4\n")
        f.write("ITEM: ATOMS id type x y z damage\n")
        for i, t, x, y, z, dmg in rows0:
            f.write(f"{i} {t} {x + shift!r} {y!r} {z!r} {dmg + step / 1000!r}\n")
r = subprocess.run([sys.executable, tool, dump], capture_output=True, text=True)
assert r.returncode == 0, r.stderr
assert "wrote 2 VTK files" in r.stdout, r.stdout


def parse(path):
    words = open(path).read().split("\n")
    out = {"points": [], "data": {}, "time": None}
    k = 0
    while k < len(words):
        w = words[k].split()
        if w[:1] == ["TimeValue"]:
            out["time"] = float(words[k + 1])
        if w[:1] == ["POINTS"]:
            n = int(w[1])
            out["points"] = [tuple(map(float, words[k + 1 + i].split())) for i in range(n)]
        if w[:1] == ["SCALARS"]:
            out["data"][w[1]] = [float(words[k + 2 + i]) for i in range(len(out["points"]))]
        k += 1
    return out


a = parse(os.path.join(d, "run.0.vtk"))
b = parse(os.path.join(d, "run.200.vtk"))
assert a["time"] is None and b["time"] == 4.5e-6, (a["time"], b["time"])
assert len(a["points"]) == 3 and len(b["points"]) == 3
for (i, t, x, y, z, dmg), p, q, k in zip(rows0, a["points"], b["points"], range(3)):
    assert p == (x, y, z) and q == (x + 1e-6, y, z), (p, q)
    assert a["data"]["id"][k] == i and a["data"]["type"][k] == t
    assert a["data"]["damage"][k] == dmg and b["data"]["damage"][k] == dmg + 0.2
# a row with a column missing
with open(dump, "a") as f:
    f.write("ITEM: TIMESTEP\n300\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS ss ss pp\n0 1\n0 1\n0 1\n"
            "ITEM: ATOMS id type x y z damage\n1 1 0 0\n")
r = subprocess.run([sys.executable, tool, dump], capture_output=True, text=True)
assert r.returncode != 0 and "step 300" in r.stderr, (r.returncode, r.stderr)
print("CHECK vtk passed")

"""Run by ParaView's pvpython (Debian 12: python3-paraview, ParaView 5.11):
a dump of two snapshots converted by tools/peri_shale_vtk.py opens in
ParaView as it is, through the .vtk.series index: two time steps at the
dump's simulation times, at each the dump's particles (count, bounds) and
columns (the damage range of that snapshot). Prints CHECK paraview passed.
usage: pvpython check_paraview.py TOOL PYTHON3"""

import os
import subprocess
import sys
import tempfile

from paraview.simple import OpenDataFile

tool, python3 = sys.argv[1], sys.argv[2]
d = tempfile.mkdtemp()
dump = os.path.join(d, "run.dump")
rows0 = [(1, 1, 0.25e-3, 0.25e-3, 0.0, 0.0), (2, 1, 0.75e-3, 0.25e-3, 0.0, 0.125),
         (3, 2, 0.25e-3, 0.75e-3, 0.0, 0.5), (4, 2, 0.75e-3, 0.75e-3, 0.0, 0.25)]
snaps = ((0, 0.0, 0.0, 0.0), (200, 4.5e-6, 1e-6, 0.3))    # step, time, x shift, damage added
with open(dump, "w") as f:
    for step, time, shift, dd in snaps:
        f.write(f"ITEM: UNITS\nsi\nITEM: TIME\n{time!r}\nITEM: TIMESTEP\n{step}\n")
        f.write(f"ITEM: NUMBER OF ATOMS\n{len(rows0)}\n")
        f.write("ITEM: BOX BOUNDS ss ss pp\n0 1e-3\n0 1e-3\n-2.5e-4 2.5e-4\n")
        f.write("ITEM: ATOMS id type x y z damage\n")
        for i, t, x, y, z, dmg in rows0:
            f.write(f"{i} {t} {x + shift!r} {y!r} {z!r} {dmg + dd!r}\n")
r = subprocess.run([python3, tool, dump], capture_output=True, text=True)
assert r.returncode == 0, r.stderr
series = os.path.join(d, "run.vtk.series")
assert os.path.exists(series), os.listdir(d)

reader = OpenDataFile(series)
assert reader is not None, "ParaView found no reader for " + series
reader.UpdatePipeline()
times = list(reader.TimestepValues)
assert times == [s[1] for s in snaps], times
for step, time, shift, dd in snaps:
    reader.UpdatePipeline(time)
    info = reader.GetDataInformation()
    assert info.GetNumberOfPoints() == len(rows0), info.GetNumberOfPoints()
    b = info.GetBounds()
    assert abs(b[0] - (0.25e-3 + shift)) < 1e-12 and abs(b[1] - (0.75e-3 + shift)) < 1e-12, b
    lo, hi = reader.PointData["damage"].GetRange()
    assert abs(lo - dd) < 1e-12 and abs(hi - (0.5 + dd)) < 1e-12, (time, lo, hi)
    assert set(reader.PointData.keys()) >= {"damage", "id", "type"}, reader.PointData.keys()
print("CHECK paraview passed")

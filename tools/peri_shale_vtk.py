#!/usr/bin/python3
"""LAMMPS text dumps (dump custom, named columns) to legacy VTK files that
ParaView opens (ParaView 5.11 of Debian 12 has no reader for LAMMPS dumps):
one POLYDATA file per snapshot, the particles as vertices at x y z, every
other column as point data (id and type as integers), the simulation time
(dump_modify ... time yes) as the field TimeValue. Files named PREFIX.N.vtk
by their step open in ParaView as one time series; PREFIX.vtk.series (the
JSON file-series index ParaView reads) gives that series the simulation
times (the steps where a dump has no time): open it for time in seconds.

    /usr/bin/python3 tools/peri_shale_vtk.py out.*.dump            -> out.N.vtk beside each
    /usr/bin/python3 tools/peri_shale_vtk.py -o run run.dump       -> run.N.vtk (all snapshots)

Only the Python standard library: no numpy needed.
"""

import argparse
import os
import re
import sys


def snapshots(path):
    """(step, time or None, column names, rows) of each snapshot of a dump
    (LAMMPS writes ITEM: UNITS and ITEM: TIME before ITEM: TIMESTEP)."""
    with open(path) as f:
        lines = f.read().split("\n")
    k, n = 0, len(lines)
    step = time = natoms = None
    while k < n:
        item = lines[k].strip()
        if item == "ITEM: TIME":
            time = float(lines[k + 1])
            k += 2
        elif item == "ITEM: TIMESTEP":
            step = int(lines[k + 1])
            k += 2
        elif item == "ITEM: NUMBER OF ATOMS":
            natoms = int(lines[k + 1])
            k += 2
        elif item.startswith("ITEM: ATOMS"):
            if step is None or natoms is None:
                raise ValueError(f"{path}: a snapshot without its step or atom count")
            cols = item.split()[2:]
            rows = [lines[k + 1 + i].split() for i in range(natoms) if k + 1 + i < n]
            if len(rows) != natoms or any(len(r) != len(cols) for r in rows):
                raise ValueError(f"{path}: step {step}: a row does not have {len(cols)} columns")
            k += 1 + natoms
            yield step, time, cols, rows
            step = time = natoms = None
        else:
            k += 1


def write_vtk(out, step, time, cols, rows, source):
    for c in ("x", "y", "z"):
        if c not in cols:
            raise ValueError(f"{source}: step {step}: no column {c} (dump x y z)")
    ix, iy, iz = cols.index("x"), cols.index("y"), cols.index("z")
    n = len(rows)
    with open(out, "w") as f:
        f.write("# vtk DataFile Version 3.0\n")
        f.write(f"PERI_SHALE dump {os.path.basename(source)} step {step}\nASCII\n")
        f.write("DATASET POLYDATA\n")
        if time is not None:
            f.write(f"FIELD FieldData 1\nTimeValue 1 1 double\n{time!r}\n")
        f.write(f"POINTS {n} double\n")
        for r in rows:
            f.write(f"{r[ix]} {r[iy]} {r[iz]}\n")
        f.write(f"VERTICES {n} {2 * n}\n")
        for i in range(n):
            f.write(f"1 {i}\n")
        f.write(f"POINT_DATA {n}\n")
        for j, c in enumerate(cols):
            if j in (ix, iy, iz):
                continue
            kind = "int" if c in ("id", "type", "mol", "proc") else "double"
            name = re.sub(r"[^A-Za-z0-9_]", "_", c)
            f.write(f"SCALARS {name} {kind} 1\nLOOKUP_TABLE default\n")
            for r in rows:
                f.write(r[j] + "\n")


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("dumps", nargs="+", help="LAMMPS text dump files")
    ap.add_argument("-o", "--prefix", help="output prefix (default: each dump's name less .dump and its step)")
    a = ap.parse_args(argv)
    written = 0
    series = {}    # prefix -> [(time or step, file name)]
    for path in a.dumps:
        base = a.prefix or re.sub(r"(\.\d+)?\.dump$", "", path)
        for step, time, cols, rows in snapshots(path):
            write_vtk(f"{base}.{step}.vtk", step, time, cols, rows, path)
            series.setdefault(base, []).append((time if time is not None else float(step), step))
            written += 1
    for base, files in series.items():
        files.sort(key=lambda f: f[1])
        entries = ",\n".join('    {"name": "%s.%d.vtk", "time": %r}' % (os.path.basename(base), step, t)
                              for t, step in files)
        with open(base + ".vtk.series", "w") as f:
            f.write('{\n  "file-series-version": "1.0",\n  "files": [\n' + entries + "\n  ]\n}\n")
    print(f"peri_shale_vtk: wrote {written} VTK files")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except (OSError, ValueError) as e:
        sys.exit(f"peri_shale_vtk: {e}")

#!/usr/bin/python3
"""S6 outcome table from the logs of the sweep (s6_r<ratio>_sv<sv>.log):
one row per run with the outcome the deck printed, the cracked particles
above and along the plane, the peak of the 1000-step well pressures and the
pressure and crack volume at the end; then the map of outcomes (ratio
against the stress across the plane).

    /usr/bin/python3 s6_table.py > figs/s6_table.md
"""

import glob
import re

LINE = re.compile(
    r"^S6 ratio (\S+) sh (\S+) sv (\S+): (\w+) \(cracked particles beyond the planes (\d+), "
    r"along them (\d+), in the ply (\d+)\); pressure (\S+) Pa, crack volume (\S+) m\^2")


def read(path):
    peak, header, verdict, seconds = 0.0, None, None, None
    for line in open(path):
        w = line.split()
        if w[:3] == ["Step", "Time", "f_frac[1]"]:
            header = w
            continue
        if header and len(w) == len(header) and w[0].isdigit():
            peak = max(peak, float(w[2]))
        elif header and w and not w[0].isdigit():
            header = None
        m = LINE.match(line)
        if m:
            verdict = m.groups()
        if line.startswith("Total wall time:"):
            h, mi, s = (int(x) for x in line.split()[-1].split(":"))
            seconds = 3600 * h + 60 * mi + s
    return verdict, peak, seconds


def main():
    rows = []
    for path in glob.glob("s6_r*_sv*.log"):
        verdict, peak, seconds = read(path)
        if verdict:
            rows.append((float(verdict[0]), float(verdict[2]), verdict, peak, seconds))
    rows.sort(key=lambda r: (r[1], r[0]))
    print("| G_plane / G_rock | s_h (MPa) | s_v (MPa) | outcome | cracked beyond the planes | "
          "along them | peak pressure (MPa, 1000-step samples) | end pressure (MPa) | wall time (s) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for ratio, sv, v, peak, seconds in rows:
        print(f"| {v[0]} | {float(v[1]) / 1e6:.0f} | {sv / 1e6:.0f} | {v[3]} | {v[4]} | {v[5]} | "
              f"{peak / 1e6:.2f} | {float(v[7]) / 1e6:.2f} | {seconds if seconds else ''} |")
    ratios = sorted({r[0] for r in rows})
    svs = sorted({r[1] for r in rows})
    out = {(r[0], r[1]): r[2][3] for r in rows}
    print()
    print("| s_v (MPa) \\ G_plane / G_rock | " + " | ".join(f"{r:g}" for r in ratios) + " |")
    print("|---|" + "---|" * len(ratios))
    for sv in svs:
        print(f"| {sv / 1e6:.0f} | " + " | ".join(out.get((r, sv), "") for r in ratios) + " |")


if __name__ == "__main__":
    main()

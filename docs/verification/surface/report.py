"""Prints the tables of docs/verification.md section 14 (surface correction)
from the runs of run.sh (the directory given) and draws
docs/verification_surface_edge.png."""
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

runs = sys.argv[1]
DX = 0.5e-3


def rows(name):
    """per row y = r dx (x from 15 to 25 spacings): the mean energy density
    and the mean xx / yy virial stress, each over the middle row's (15)"""
    lines = open(os.path.join(runs, name + ".dump")).read().split("ITEM: ATOMS")[-1].split("\n")[1:]
    acc = {}
    for l in lines:
        if not l.strip():
            continue
        _, x, y, e, sxx, syy = map(float, l.split())
        if not (15 * DX - 1e-9 <= x <= 25 * DX + 1e-9):
            continue
        a = acc.setdefault(round(y / DX), [0.0, 0.0, 0.0, 0])
        a[0] += e
        a[1] += sxx
        a[2] += syy
        a[3] += 1
    mean = {r: [v[0] / v[3], v[1] / v[3], v[2] / v[3]] for r, v in acc.items()}
    b = mean[15]
    return {r: [v[0] / b[0], v[1] / b[1], v[2] / b[2]] for r, v in mean.items()}


print("| m | strain | correction | row 0 | row 1 | row 2 | row 3 | row 4 | stress row 0 | stress row 1 |")
print("|---|---|---|---|---|---|---|---|---|---|")
prof = {}
for m in (3, 4):
    for d in ("x", "y"):
        for s in ("none", "energy"):
            p = rows("edge_m%d_%s_%s" % (m, s, d))
            prof[(m, d, s)] = p
            k = 1 if d == "x" else 2
            print("| %d | %s | %s | %s | %.3f | %.3f |" % (
                m, "along the edge (x)" if d == "x" else "across the edge (y)", s,
                " | ".join("%.3f" % p[r][0] for r in range(5)), p[0][k], p[1][k]))
print()

fig, axes = plt.subplots(1, 2, figsize=(8.5, 3.4), sharey=True)
for ax, d in zip(axes, ("x", "y")):
    for m, ls in ((3, "-"), (4, "--")):
        for s, c in (("none", "tab:red"), ("energy", "tab:blue")):
            p = prof[(m, d, s)]
            r = sorted(k for k in p if k <= 10)
            ax.plot([k * DX * 1e3 for k in r], [p[k][0] for k in r], ls, color=c, marker="o", ms=3,
                    label="m = %d, %s" % (m, "no correction" if s == "none" else "surface energy"))
    ax.axhline(1.0, color="0.5", lw=0.8)
    ax.set_xlabel("distance from the free edge y = 0 (mm)")
    ax.set_title("uniaxial strain %s the edge" % ("along" if d == "x" else "across"))
    ax.grid(alpha=0.3)
axes[0].set_ylabel("energy density / bulk's")
axes[1].legend(loc="lower right", fontsize=8)
fig.suptitle("Free edge of a plate, dx = 0.5 mm, Longmaxi shale, strain 1e-4", fontsize=10)
fig.tight_layout()
fig.savefig(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                         "verification_surface_edge.png"), dpi=150)

# S1: first damage, front, crack length, branching
times = dict(l.split() for l in open(os.path.join(runs, "s1_timings.txt")))


def summary(name, d):
    t = [list(map(float, l.split())) for l in open(os.path.join(runs, name + "_tips.dat"))
         if not l.startswith("#")]
    first = next((r[0] for r in t if r[2] > 0), float("nan"))
    tb = next((r[0] for r in t if r[2] > 0 and (r[5] - r[4]) > 4 * d), float("nan"))
    return first * 1e6, t[-1][3] * 1e3, t[-1][8] * 1e3, tb * 1e6, t[-1][6]


print("| run | correction | first damage (us) | front at 60 us (mm) | crack length (mm) | branching (us) | broken bonds | wall time (s) |")
print("|---|---|---|---|---|---|---|---|")
for tag, label in (("m4", "dx = 0.5 mm, m = 4"), ("m3", "dx = 0.67 mm, m = 3")):
    for s in ("none", "energy"):
        f, x, sp, tb, nb = summary("s1_%s_%s" % (tag, s), 2e-3)
        print("| %s | %s | %.2f | %.2f | %.2f | %.1f | %d | %s |" % (
            label, s, f, x, sp, tb, nb, times["s1_%s_%s" % (tag, s)]))

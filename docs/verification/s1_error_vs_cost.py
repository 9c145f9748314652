"""The figure of docs/verification.md section 5: S1's errors against the
finest run of each series (crack front at 60 us in mm, branching time in
us: one panel each) against the wall time of the run (one core), from the
err.dat that report.py writes (wall, front error, branching error,
"series dx D m M"). usage: s1_error_vs_cost.py runs/err.dat out.png"""
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import matplotlib.ticker

rows = []
for line in open(sys.argv[1]):
    head, label = line.split('"')[0].split(), line.split('"')[1]
    rows.append((float(head[0]), float(head[1]), float(head[2]), label))
style = {"delta": ("o", "tab:blue", "delta refinement (m = 4)"),
         "m": ("s", "tab:orange", "m refinement (delta = 2 mm)"),
         "both": ("D", "tab:green", "dx 0.5 mm, m = 4 (both series)")}
fig, axes = plt.subplots(1, 2, figsize=(9, 3.9), sharex=True)
for ax, k, ylabel in ((axes[0], 1, "crack front error at 60 us (mm)"),
                      (axes[1], 2, "branching time error (us)")):
    seen = set()
    for r in rows:
        series = r[3].split()[0]
        mk, c, lab = style[series]
        ax.plot(r[0], r[k], mk, color=c, ms=7, label=None if series in seen else lab)
        seen.add(series)
        words = r[3].split()
        ax.annotate("dx %s, m %s" % (words[2], words[4]), (r[0], r[k]), textcoords="offset points",
                    xytext=(6, 4), fontsize=7)
    ax.set_xscale("log")
    ax.set_xlim(0.7, 15)
    ax.set_xticks([1, 2, 5, 10])
    ax.xaxis.set_major_formatter(matplotlib.ticker.ScalarFormatter())
    ax.set_ylim(0, 1.15 * max(r[k] for r in rows))
    ax.set_xlabel("wall time (s, one core)")
    ax.set_ylabel(ylabel)
    ax.grid(alpha=0.3, which="both")
handles, labels = axes[0].get_legend_handles_labels()
fig.legend(handles, labels, loc="lower center", ncol=3, fontsize=8, frameon=False)
fig.suptitle("S1 (Longmaxi, 8.5 MPa): error against the finest run of each series, and cost",
             fontsize=10)
fig.tight_layout(rect=(0, 0.08, 1, 1))
fig.savefig(sys.argv[2], dpi=150)

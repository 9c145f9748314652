#!/usr/bin/env python3
"""Crack growth of scene S5 from its *_growth.dat histories: broken bonds and
the longest span of the largest crack against time, one curve per file.
usage: s5_plot.py OUT.png FILE LABEL [FILE LABEL ...]   (matplotlib)"""
import sys

import matplotlib

matplotlib.use('Agg')
import matplotlib.pyplot as plt

if len(sys.argv) < 4 or len(sys.argv) % 2:
    sys.exit(__doc__)
fig, ax = plt.subplots(1, 2, figsize=(10, 4.4))
for path, label in zip(sys.argv[2::2], sys.argv[3::2]):
    rows = [list(map(float, l.split())) for l in open(path) if l.strip() and not l.startswith('#')]
    t = [r[0] * 1e6 for r in rows]
    ax[0].plot(t, [r[1] for r in rows], label=label)
    ax[1].plot(t, [r[4] * 1e3 for r in rows], label=label)
ax[0].set_xlabel('time t (µs)')
ax[0].set_ylabel('broken bonds')
ax[1].set_xlabel('time t (µs)')
ax[1].set_ylabel('longest span of the largest crack (mm)')
ax[1].axhline(12.0, color='grey', ls=':')
ax[1].text(0.5, 12.3, 'flaw side (12 mm)', color='0.35', fontsize=8, va='bottom')
for a in ax:
    a.grid(alpha=0.3)
# one legend below the panels, where it hides no curve
handles, labels = ax[0].get_legend_handles_labels()
fig.legend(handles, labels, loc='lower center', ncol=len(labels), frameon=False)
fig.suptitle('S5: growth from the embedded flaw, step compression 10 MPa')
fig.subplots_adjust(left=0.08, right=0.98, top=0.9, bottom=0.22, wspace=0.25)
fig.savefig(sys.argv[1], dpi=100)

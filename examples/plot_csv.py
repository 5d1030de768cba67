#!/usr/bin/env python3
"""plot_csv.py LOG.csv OUT.png col1,col2,... : one subplot per column against the first column."""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

path, out, cols = sys.argv[1], sys.argv[2], sys.argv[3].split(",")
with open(path) as fh:
    rows = list(csv.DictReader(fh))
tkey = list(rows[0].keys())[0]
t = [float(r[tkey]) for r in rows]
fig, axes = plt.subplots(len(cols), 1, figsize=(8, 1.8 * len(cols)), sharex=True)
for ax, c in zip(axes if len(cols) > 1 else [axes], cols):
    ax.plot(t, [float(r[c]) for r in rows])
    ax.set_ylabel(c, fontsize=8)
    ax.grid(True, alpha=0.3)
axes[-1].set_xlabel(tkey + " [s]")
fig.tight_layout()
fig.savefig(out, dpi=110)

#!/usr/bin/env python3
"""plot_scooting_plan.py LOG.csv OUT.png : lambda_x, lambda_z and x_o of the planned scooting
cycles, the intervals in which the board slides shaded red (as the paper's Fig. 1b)."""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

path, out = sys.argv[1], sys.argv[2]
with open(path) as fh:
    rows = list(csv.DictReader(fh))
col = {k: [float(r[k]) for r in rows] for k in rows[0]}
t = col["t"]
dt = t[1] - t[0] if len(t) > 1 else 0.02
fig, axes = plt.subplots(3, 1, figsize=(10, 6.5), sharex=True)
for ax, key, label in ((axes[0], "lambda_x", r"$\lambda_x$ [N]"),
                       (axes[1], "lambda_z", r"$\lambda_z$ [N]"),
                       (axes[2], "x_o", r"$x_o$ [m]")):
    start = None
    for i, s in enumerate(col["slip"] + [0.0]):
        if s > 0.5 and start is None:
            start = i
        elif s < 0.5 and start is not None:
            ax.axvspan(t[start], t[i - 1] + dt, color="red", alpha=0.18, lw=0)
            start = None
    ax.step(t, col[key], where="post", color="C0", lw=1.3)
    ax.set_ylabel(label)
    ax.grid(True, alpha=0.3)
axes[0].set_title("planned scooting cycles (shaded: board slides)")
axes[-1].set_xlabel("t [s]")
fig.tight_layout()
fig.savefig(out, dpi=110)

#!/usr/bin/env python3
"""plot_scooting.py LOG.csv OUT.png : the closed-loop scooting run as the paper's Fig. 1b:
lambda_x, lambda_z (on the wheels, both together; MuJoCo and planned) and the board position
x_o (MuJoCo and planned), the planned sliding intervals shaded red, the measured ones grey."""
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


def shade(ax, flags, color, alpha):
    start = None
    for i, f in enumerate(flags + [False]):
        if f and start is None:
            start = i
        elif not f and start is not None:
            ax.axvspan(t[start], t[min(i, len(t) - 1)], color=color, alpha=alpha, lw=0)
            start = None


planned = [s > 0.5 for s in col["slip_planned"]]
sliding = [abs(v) > 0.02 for v in col["v_o"]]
fig, axes = plt.subplots(3, 1, figsize=(11, 7), sharex=True)
panels = ((axes[0], "lambda_x", "lambda_x_plan", r"$\lambda_x$ [N]"),
          (axes[1], "lambda_z", "lambda_z_plan", r"$\lambda_z$ [N]"),
          (axes[2], "x_o", "x_o_plan", r"$x_o$ [m]"))
for ax, meas, plan, label in panels:
    shade(ax, planned, "red", 0.18)
    shade(ax, sliding, "black", 0.08)
    ax.plot(t, col[plan], color="C1", lw=1.0, ls="--", label="planned")
    ax.plot(t, col[meas], color="C0", lw=0.9, label="MuJoCo")
    ax.set_ylabel(label)
    ax.grid(True, alpha=0.3)
axes[0].legend(loc="upper right", fontsize=8)
axes[0].set_title("scooting in closed loop (red: planned slip, grey: board sliding in MuJoCo)")
axes[-1].set_xlabel("t [s]")
fig.tight_layout()
fig.savefig(out, dpi=110)

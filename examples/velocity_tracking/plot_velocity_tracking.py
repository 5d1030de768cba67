#!/usr/bin/env python3
"""plot_velocity_tracking.py LOG.csv OUTDIR CONE1_X CONE1_Y CONE2_X CONE2_Y

Desired vs measured forward speed and yaw rate with the segments shaded (as the paper's Fig. 2),
and the top view of the path with the two cones."""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

path, out = sys.argv[1], sys.argv[2]
cones = [(float(sys.argv[3]), float(sys.argv[4])), (float(sys.argv[5]), float(sys.argv[6]))]
with open(path) as fh:
    rows = list(csv.DictReader(fh))
col = {k: [float(r[k]) for r in rows] for k in rows[0]}
t = col["t"]
names = ["stand", "spin", "weave", "accelerate", "stop"]
colours = ["#eeeeee", "#dbe9f6", "#e3f1dc", "#fbe5d6", "#eeeeee"]

fig, axes = plt.subplots(2, 1, figsize=(10, 5.5), sharex=True)
for ax, des, meas, label in ((axes[0], "v_des", "v", "forward speed [m/s]"),
                             (axes[1], "w_des", "w", "yaw rate [rad/s]")):
    seg = col["segment"]
    start = 0
    for i in range(1, len(t) + 1):
        if i == len(t) or seg[i] != seg[start]:
            s = int(seg[start])
            if s >= 0:
                ax.axvspan(t[start], t[i - 1], color=colours[s], zorder=0)
                if ax is axes[0]:
                    ax.text(0.5 * (t[start] + t[i - 1]), 1.02, names[s], ha="center", va="bottom",
                            transform=ax.get_xaxis_transform(), fontsize=9)
            start = i
    ax.plot(t, col[des], "k--", lw=1.2, label="desired")
    ax.plot(t, col[meas], "C3", lw=1.2, label="measured")
    ax.set_ylabel(label)
    ax.grid(True, alpha=0.3)
axes[0].legend(loc="upper left", fontsize=8)
axes[1].set_xlabel("t [s]")
fig.tight_layout()
fig.savefig(out + "/velocity_tracking.png", dpi=110)

fig, ax = plt.subplots(figsize=(7, 5))
ax.plot(col["x"], col["y"], "C0", lw=1.2, label="base path")
for i, (cx, cy) in enumerate(cones):
    ax.plot(cx, cy, "^", color="#ff7300", ms=12, label="cones" if i == 0 else None)
ax.set_aspect("equal")
ax.set_xlabel("x [m]")
ax.set_ylabel("y [m]")
ax.grid(True, alpha=0.3)
ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(out + "/path.png", dpi=110)

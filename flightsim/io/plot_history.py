#!/usr/bin/python3
"""Plot history.csv laid out like the paper's figures 7-10 (Alpman et al. 2007):
position, attitude, cyclic, collective/pedals against time.
usage: plot_history.py history.csv out.png [title]"""
import sys
import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

d = np.genfromtxt(sys.argv[1], delimiter=",", names=True)
title = sys.argv[3] if len(sys.argv) > 3 else ""
t = d["time_s"]
rows = [
    ("Fig. 7: position", [("north_ft", "N-S position, ft"), ("east_ft", "E-W position, ft"), ("altitude_ft", "altitude, ft")]),
    ("Fig. 8: attitude", [("roll_deg", "roll, deg"), ("pitch_deg", "pitch, deg"), ("heading_deg", "heading, deg")]),
    ("Fig. 9: cyclic", [("lateral_cyclic_in", "lateral cyclic, in"), ("longitudinal_cyclic_in", "longitudinal cyclic, in")]),
    ("Fig. 10: collective and pedals", [("collective_in", "collective, in"), ("pedals_in", "pedals, in")]),
    ("rotor", [("thrust_lbf", "thrust, lbf"), ("inflow_ratio", "inflow ratio")]),
]
fig, axes = plt.subplots(len(rows), 3, figsize=(13, 2.4 * len(rows)), squeeze=False)
for i, (name, cols) in enumerate(rows):
    for j in range(3):
        ax = axes[i][j]
        if j < len(cols):
            key, label = cols[j]
            ax.plot(t, d[key], "k-", lw=1)
            ax.set_ylabel(label)
            ax.grid(True, alpha=0.3)
            if j == 0:
                ax.set_title(name, loc="left", fontsize=9)
        else:
            ax.axis("off")
    for ax in axes[i]:
        ax.set_xlabel("time, s")
fig.suptitle(title)
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=90)

#!/usr/bin/python3
"""Trim sweep curves (0-140 kt) from sweep.csv. usage: plot_sweep.py sweep.csv out.png"""
import sys
import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

d = np.genfromtxt(sys.argv[1], delimiter=",", names=True)
v = d["speed_kt"]
panels = [("lateral_cyclic_in", "lateral cyclic, in"), ("longitudinal_cyclic_in", "longitudinal cyclic, in"),
          ("collective_in", "collective, in"), ("pedals_in", "pedals, in"), ("pitch_deg", "pitch, deg"),
          ("roll_deg", "roll, deg"), ("power_hp", "main-rotor power, hp"), ("stabilator_deg", "stabilator, deg")]
fig, axes = plt.subplots(2, 4, figsize=(14, 6))
for ax, (k, label) in zip(axes.flat, panels):
    ax.plot(v, d[k], "ko-", ms=3)
    ax.set_xlabel("airspeed, kt")
    ax.set_ylabel(label)
    ax.grid(True, alpha=0.3)
fig.suptitle("rotorship-flightsim UH-60A trim, 16,000 lb, sea level")
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=90)

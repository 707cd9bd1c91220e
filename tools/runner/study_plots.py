"""The study's figures, laid out and labelled like Alpman et al. 2007's:
Figs 7/12 position, 8/13 attitude, 9/14 cyclic, 10/15 collective and pedals
(the modes overlaid, one colour each), and Figs 11/16 the velocity vectors on
the vertical plane through the hangar centre, rotor-free airwake (what the
one-way run flies through) left and two-way right, at four times, with the
rotor disk drawn at the main-rotor hub's position (history.csv's hub_*
columns; the CG's in a history written before they existed). Each PNG
has the CSV of the data drawn in it beside it (same name, .csv).
"""
import csv
import os
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import output_csv  # noqa: E402

LABELS = {"none": "No Coupling", "one-way": "One-Way Coupling", "two-way": "Two-Way Coupling"}
COLOURS = {"none": "black", "one-way": "tab:blue", "two-way": "tab:red"}
HISTORY_FIGURES = [
    ("position", "helicopter position", [("north_ft", "N-S Position (ft)"), ("east_ft", "E-W Position (ft)"),
                                        ("altitude_ft", "Altitude (ft)")]),
    ("attitude", "helicopter attitude", [("roll_deg", "Roll Attitude (deg)"), ("pitch_deg", "Pitch Attitude (deg)"),
                                        ("heading_deg", "Yaw Attitude (deg)")]),
    ("cyclic", "cyclic controls", [("lateral_cyclic_in", "Lateral Cyclic (in)"),
                                   ("longitudinal_cyclic_in", "Longitudinal Cyclic (in)")]),
    ("collective_pedals", "collective/pedal controls", [("collective_in", "Collective (in)"),
                                                        ("pedals_in", "Pedals (in)")]),
]

# The history.csv columns the figures need. The flow figures draw the rotor
# disk at the main-rotor hub (HUB_COLUMNS) when the history has it, else at
# the CG (CG_COLUMNS, required): see rotor_hub_m.
HISTORY_COLUMNS = ["time_s"] + [c for _, _, panels in HISTORY_FIGURES for c, _ in panels]
HUB_COLUMNS = ("hub_north_ft", "hub_east_ft", "hub_altitude_ft")
CG_COLUMNS = ("north_ft", "east_ft", "altitude_ft")
FT = 0.3048
# A plane slice's columns (cfd/io/plane_slice.hpp): the CFD time of the slice, then the points and velocities.
SLICE_COLUMNS = ["time_s", "x_m", "y_m", "z_m", "u_mps", "v_mps", "w_mps"]


def _save(fig, png, dpi=80):
    tmp = png.with_name(png.stem + ".tmp.png")
    fig.savefig(tmp, dpi=dpi)
    plt.close(fig)
    os.replace(tmp, png)


def _write_csv(path, header, rows):
    tmp = path.with_name(path.name + ".tmp")
    with open(tmp, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)
    os.replace(tmp, path)


def history_figures(histories, out, case_name):
    """One PNG + CSV per figure of HISTORY_FIGURES; returns the PNG paths."""
    pngs = []
    modes = [m for m in LABELS if m in histories]
    if not modes:
        return pngs
    for stem, title, panels in HISTORY_FIGURES:
        fig, axes = plt.subplots(len(panels), 1, figsize=(6.4, 2.1 * len(panels) + 0.6), sharex=True)
        for ax, (col, ylabel) in zip(axes, panels):
            for m in modes:
                h = histories[m]
                ax.plot(h["time_s"], h[col], color=COLOURS[m], lw=1.2, label=LABELS[m])
            ax.set_ylabel(ylabel)
            ax.grid(alpha=0.3)
        axes[-1].set_xlabel("Time (s)")
        axes[0].legend(loc="best", fontsize=8, ncol=len(modes))
        fig.suptitle(f"Time history of the {title} ({case_name})", fontsize=10)
        fig.tight_layout()
        png = Path(out) / f"{stem}.png"
        _save(fig, png)
        rows = [[m, f"{t:.6g}"] + [f"{histories[m][c][i]:.6g}" for c, _ in panels]
                for m in modes for i, t in enumerate(histories[m]["time_s"])]
        _write_csv(png.with_suffix(".csv"), ["mode", "time_s"] + [c for c, _ in panels], rows)
        pngs.append(png)
    return pngs


def read_slice(path):
    """A plane slice CSV of rotorship-cfd (cfd/io/plane_slice.hpp): (CFD time s,
    array of x, y, z, u, v, w). output_csv.OutputFormatError (one line) when a
    column is missing or the file holds no points."""
    table = output_csv.read_table(path, SLICE_COLUMNS, "rotorship-cfd", min_rows=1)
    c = table.columns
    times = set(c["time_s"])
    if len(times) != 1:
        raise output_csv.OutputFormatError(f"{path}: column time_s holds {len(times)} times, one expected")
    return times.pop(), np.array([c[k] for k in SLICE_COLUMNS[1:]], dtype=float).T


def slice_times(slice_dir, offset, name=None):
    """{coupled time (s): file} of the slices in slice_dir (only those of the
    slice `name`, files NAME_STEP.csv, when given); coupled time = CFD time - offset."""
    return {round(read_slice(p)[0] - offset, 6): p
            for p in sorted(Path(slice_dir).glob(f"{name}_*.csv" if name else "*.csv"))}


def pick_times(times, duration, count=4):
    """The paper's four times are 4, 8, 12, 16 s of 20: fractions 0.2-0.8 of the
    run; the nearest common slice time to each, without repeats."""
    times = sorted(t for t in times if t >= -1e-9)
    chosen = []
    for frac in np.linspace(0.2, 0.8, count):
        if not times:
            break
        best = min(times, key=lambda t: abs(t - frac * duration))
        chosen.append(best)
        times.remove(best)
    return sorted(chosen)


ROTOR_RADIUS_M = 8.18  # UH-60A main rotor (26.83 ft)


def rotor_hub_m(history, t):
    """(North, East, altitude) in m of the main-rotor hub at coupled time t,
    interpolated in a flight history: its hub columns (the Earth-frame point
    the flight simulation sends the CFD as the hub, about 1.7 m above the CG
    in level flight). A history written before those columns existed has only
    the CG's position, which is used instead (the disk then drawn about 1.7 m
    below the hub and 0.4 m aft of it)."""
    cols = HUB_COLUMNS if all(c in history for c in HUB_COLUMNS) else CG_COLUMNS
    return np.array([np.interp(t, history["time_s"], history[c]) * FT for c in cols])


def flow_figure(sources, duration, out, case_name, rotor=None, stride=(6, 3), slice_name=None):
    """sources: {panel title: (slice folder, CFD time of coupled time 0)},
    two of them (left, right); rotor: {panel title: flight history}: the
    rotor disk is drawn as a line one diameter wide, centred on the hub's East
    position and at its height (rotor_hub_m: the hub columns, or the CG's in
    an older history). Returns the PNG path, or None if they share no slice
    time."""
    (left, (ldir, loff)), (right, (rdir, roff)) = list(sources.items())
    lt, rt = slice_times(ldir, loff, slice_name), slice_times(rdir, roff, slice_name)
    common = sorted(set(lt) & set(rt))
    times = pick_times(common, duration)
    if not times:
        return None
    fig, axes = plt.subplots(len(times), 2, figsize=(10, 2.2 * len(times) + 0.6), sharex=True, sharey=True,
                             squeeze=False)
    rows = []
    for r, t in enumerate(times):
        for c, (title, files) in enumerate(((left, lt), (right, rt))):
            _, d = read_slice(files[t])
            y, z, v, w = d[:, 1], d[:, 2], d[:, 4], d[:, 5]
            # The slice is a (nv x nu) lattice, u fastest: recover it from the points.
            nu = int(np.argmax(np.abs(np.diff(z)) > 1e-9)) + 1 if np.any(np.abs(np.diff(z)) > 1e-9) else y.size
            nv = y.size // nu
            Y, H = y.reshape(nv, nu), -z.reshape(nv, nu)
            V, W = v.reshape(nv, nu), -w.reshape(nv, nu)
            sl = (slice(None, None, stride[1]), slice(None, None, stride[0]))
            ax = axes[r][c]
            inside = ~np.isfinite(V)
            if inside.any():
                ax.contourf(Y, H, inside.astype(float), levels=[0.5, 1.5], colors=["0.75"])
            ax.quiver(Y[sl], H[sl], V[sl], W[sl], angles="xy", scale_units="xy", scale=1.0, width=0.0025)
            h = (rotor or {}).get(title)
            if h is not None:
                _, east, alt = rotor_hub_m(h, t)
                ax.plot([east - ROTOR_RADIUS_M, east + ROTOR_RADIUS_M], [alt, alt], color="tab:red", lw=2.5)
            ax.set_title(f"{title}, t = {t:g} s", fontsize=9)
            if c == 0:
                ax.set_ylabel("Height (m)")
            for yy, hh, vv, ww in zip(Y[sl].ravel(), H[sl].ravel(), V[sl].ravel(), W[sl].ravel()):
                rows.append([title, f"{t:g}", f"{yy:.4g}", f"{hh:.4g}", f"{vv:.5g}", f"{ww:.5g}"])
    for ax in axes[-1]:
        ax.set_xlabel("East (m), hangar's downwind face at 0")
    fig.suptitle(f"Velocity vectors on the vertical plane through the hangar centre ({case_name}); "
                 "arrow length: 1 m per m/s; red: the rotor disk at the hub", fontsize=10)
    fig.tight_layout()
    png = Path(out) / "flow.png"
    _save(fig, png, dpi=64)  # about 250 kB: small enough to commit beside a README
    _write_csv(png.with_suffix(".csv"), ["panel", "coupled_time_s", "east_m", "height_m", "v_east_mps", "w_up_mps"],
               rows)
    return png

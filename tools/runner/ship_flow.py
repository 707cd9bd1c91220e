"""The ship study's flow figure, laid out like Alpman et al. 2007's Fig. 22:
filled contours of the vertical velocity on the vertical plane along the
approach track through the landing spot, the rotor-free airwake (what the
one-way run flies through) left and the two-way run right, at four times.

The plane is the case's first `cfd.output.slices` entry. Its lattice comes
from rotorship-cfd's slice CSV (cfd/io/plane_slice: nu points along u_axis
fastest, then nv along v_axis); the horizontal coordinate drawn is the
distance along u_axis from the slice's origin, the vertical one the height
above the sea (z down in the CFD). Points inside the ship have no velocity
(NaN) and are drawn grey. The rotor disk is drawn where the main-rotor hub
(history.csv's hub_* columns; the CG in a history written before they
existed) is within one rotor radius of the plane, as the chord of the
horizontal disk that the plane cuts, at the hub's height.
"""
from pathlib import Path

import numpy as np

import study_plots

ROTOR_RADIUS_M = study_plots.ROTOR_RADIUS_M


def plane_lattice(points):
    """(origin, unit u, unit v, nu, nv) of a slice's points (x, y, z rows, u fastest)."""
    p = np.asarray(points, dtype=float)
    if p.shape[0] < 2:
        raise ValueError("a slice needs at least two points")
    step = np.linalg.norm(p[1:] - p[:-1], axis=1)
    u = p[1] - p[0]
    u /= np.linalg.norm(u)
    # The first point off the first u line starts the second row.
    along = (p - p[0]) @ u
    off = np.linalg.norm((p - p[0]) - np.outer(along, u), axis=1)
    rows = np.nonzero(off > 1e-6 * max(step.max(), 1.0))[0]
    nu = int(rows[0]) if rows.size else p.shape[0]
    nv = p.shape[0] // nu
    if nu * nv != p.shape[0]:
        raise ValueError(f"slice of {p.shape[0]} points is not a lattice (rows of {nu})")
    v = p[nu] - p[0] if nv > 1 else np.array([0.0, 0.0, -1.0])
    v /= np.linalg.norm(v)
    return p[0], u, v, nu, nv


def hub_on_plane(history, t, origin, u):
    """(distance along u, height, distance from the plane) of the main-rotor
    hub at coupled time t, from a flight history: its hub columns
    (hub_north_ft, hub_east_ft, hub_altitude_ft), or in a history written
    before they existed the CG's (north_ft, east_ft, altitude_ft; see
    study_plots.rotor_hub_m)."""
    north, east, alt = study_plots.rotor_hub_m(history, t)
    hub = np.array([north, east, -alt])  # the CFD's frame: z down
    d = hub - origin
    normal = np.cross(u, [0.0, 0.0, 1.0])
    normal /= np.linalg.norm(normal)
    return float(d @ u), float(-hub[2]), float(abs(d @ normal))


def vertical_velocity_figure(sources, duration, out, case_name, rotor=None, slice_name=None):
    """sources: {panel title: (slice folder, CFD time of coupled time 0)}, two
    of them (left, right); rotor: {panel title: flight history}; slice_name:
    the slice whose files are drawn (all CSVs in the folder when None).
    Writes vertical_velocity.png and .csv; returns the PNG path, or None when
    the two runs share no slice time."""
    plt = study_plots.plt
    (left, (ldir, loff)), (right, (rdir, roff)) = list(sources.items())
    lt = study_plots.slice_times(ldir, loff, slice_name)
    rt = study_plots.slice_times(rdir, roff, slice_name)
    times = study_plots.pick_times(sorted(set(lt) & set(rt)), duration)
    if not times:
        return None
    panels = [[study_plots.read_slice(files[t])[1] for files in (lt, rt)] for t in times]
    origin, u, v, nu, nv = plane_lattice(panels[0][0][:, :3])
    S = ((panels[0][0][:, :3] - origin) @ u).reshape(nv, nu)
    H = (-panels[0][0][:, 2]).reshape(nv, nu)
    w_all = np.concatenate([-d[:, 5] for row in panels for d in row])
    w_all = w_all[np.isfinite(w_all)]
    top = max(float(np.percentile(np.abs(w_all), 99)) if w_all.size else 1.0, 0.1)
    levels = np.linspace(-top, top, 21)
    fig, axes = plt.subplots(len(times), 2, figsize=(10, 2.2 * len(times) + 1.4), sharex=True, sharey=True,
                             squeeze=False, constrained_layout=True)
    rows, filled = [], None
    for r, t in enumerate(times):
        for c, title in enumerate((left, right)):
            d = panels[r][c]
            W = (-d[:, 5]).reshape(nv, nu)
            ax = axes[r][c]
            inside = ~np.isfinite(W)
            filled = ax.contourf(S, H, np.clip(np.where(inside, 0.0, W), -top, top), levels=levels,
                                 cmap="RdBu_r", extend="both")
            if inside.any():
                ax.contourf(S, H, inside.astype(float), levels=[0.5, 1.5], colors=["0.6"])
            h = (rotor or {}).get(title)
            if h is not None:
                s_hub, alt, off = hub_on_plane(h, t, origin, u)
                if off < ROTOR_RADIUS_M:
                    half = np.sqrt(ROTOR_RADIUS_M ** 2 - off ** 2)
                    ax.plot([s_hub - half, s_hub + half], [alt, alt], color="black", lw=2.5)
            ax.set_title(f"{title}, t = {t:g} s", fontsize=9)
            if c == 0:
                ax.set_ylabel("Height (m)")
            for ss, hh, ww in zip(S.ravel(), H.ravel(), W.ravel()):
                rows.append([title, f"{t:g}", f"{ss:.4g}", f"{hh:.4g}", "" if not np.isfinite(ww) else f"{ww:.5g}"])
    for ax in axes[-1]:
        ax.set_xlabel("Distance along the plane's u axis (m)")
    fig.colorbar(filled, ax=axes, orientation="horizontal", fraction=0.05, aspect=40,
                 label="Vertical velocity, up (m/s)")
    fig.suptitle(f"Vertical velocity on the vertical plane through the landing spot ({case_name}); "
                 "grey: the ship; black: the rotor disk's chord in the plane at the hub", fontsize=10)
    png = Path(out) / "vertical_velocity.png"
    study_plots._save(fig, png, dpi=64)
    study_plots._write_csv(png.with_suffix(".csv"),
                           ["panel", "coupled_time_s", "along_u_m", "height_m", "w_up_mps"], rows)
    return png

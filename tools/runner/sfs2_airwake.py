#!/usr/bin/python3
"""sfs2_airwake: the SFS2 frigate's rotor-free airwake over its flight deck
(cases/ship-sfs2), time-averaged from a rotorship-cfd run's plane slices, and
the two numbers published SFS2 results are read for:

* the mean reattachment length behind the hangar face on the deck
  centreline: scanning aft from the face along the centreline at the height
  of the horizontal slice above the deck (`--deck-slice`, the cases'
  `deck_level`, 1 m), the point where the time-averaged along-ship velocity
  (positive towards the stern) turns from reversed (towards the hangar) to
  forward, at the aft end of the reversed run nearest the face; linear
  interpolation between lattice points. The same on the vertical centre
  plane (`--centre-slice`) at several heights, and the reversed bubble's
  height over the deck there.
* the recirculation's footprint on that horizontal plane, for any wind over
  the deck (Green 45): the deck's lattice points whose mean horizontal
  velocity has a component against the free-stream flow; its area (and
  fraction of the deck), its extent aft of the face and across the deck, its
  centroid, and how much of it lies to port and to starboard.

    tools/runner/sfs2_airwake.py RUN_CFD_DIR CASE.yaml [--from 6] [--to 12] [--out DIR]
                                 [--centre-slice centre_plane] [--deck-slice deck_level] [--build-dir build]

RUN_CFD_DIR is rotorship-cfd's --out (slices/NAME_STEP.csv, probes.csv). The
case gives the ship's heading and wind over the deck, the wind speed and the
slices' planes (tools/runner/case_values.py); the ship's dimensions are
SFS2's (SFS2 below). Writes OUT/sfs2_airwake.json (every number printed),
sfs2_centreline.png/.csv (the deck-centreline flow), sfs2_deck.png/.csv
(the deck-level map) and sfs2_probes.png/.csv (the deck probes), atomically; prints one summary line per result.
Statistical steadiness: the same numbers from each half of the window
(`halves` in the JSON) and the deck probes' half-window means.
"""
import argparse
import json
import math
import re
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

import case_values
from atomic_file import write_atomic
import output_csv

FT = 0.3048
SLICE_COLUMNS = ["time_s", "x_m", "y_m", "z_m", "u_mps", "v_mps", "w_mps"]  # cfd/io/plane_slice.hpp


@dataclass(frozen=True)
class ShipFrame:
    """The ship in the CFD's Earth frame (x North, y East, z down, m): its
    heading, the wind over the deck (relative bearing, + from starboard) and
    the flight deck: the hangar face's foot on the centreline, the deck's
    length aft of it, half its beam, its height above the sea, and the hangar's
    height above the deck."""
    heading_rad: float
    wind_over_deck_rad: float
    hangar_face_xy: tuple
    deck_length_m: float
    half_beam_m: float
    deck_height_m: float
    hangar_height_m: float

    def aft(self):
        return -np.array([math.cos(self.heading_rad), math.sin(self.heading_rad)])

    def starboard(self):
        h = self.heading_rad + math.pi / 2
        return np.array([math.cos(h), math.sin(h)])

    def flow(self):
        """Unit vector (x, y) the free stream blows towards: the wind comes from
        bearing heading + wind over the deck (coupling/case/ship_keys.hpp)."""
        b = self.heading_rad + self.wind_over_deck_rad
        return -np.array([math.cos(b), math.sin(b)])

    def deck_coords(self, xy):
        """(distance aft of the hangar face, distance to starboard) of points (n, 2)."""
        d = np.asarray(xy, dtype=float) - np.asarray(self.hangar_face_xy)
        return d @ self.aft(), d @ self.starboard()


# SFS2 (../../cases/ship-sfs2/README.md; shared/reference/geometry.md section 3,
# the Gmsh script [G]): deck 90 ft long, 45 ft beam, 15 ft above the sea; the
# hangar face 20 ft high; the stern's waterline at the case's origin.
SFS2 = dict(deck_length_m=90 * FT, half_beam_m=22.5 * FT, deck_height_m=15 * FT, hangar_height_m=20 * FT)


def sfs2_frame(heading_rad, wind_over_deck_rad):
    """SFS2's frame for a heading: the hangar face one deck length forward of the stern (at the origin)."""
    fwd = np.array([math.cos(heading_rad), math.sin(heading_rad)])
    face = tuple(float(c) for c in SFS2["deck_length_m"] * fwd)
    return ShipFrame(heading_rad, wind_over_deck_rad, face, **SFS2)


class AnalysisError(ValueError):
    """A run or case this analysis cannot use; the message is one line."""


def read_slice(path):
    """(CFD time s, points (n, 3), velocities (n, 3)) of one slice CSV."""
    t = output_csv.read_table(path, SLICE_COLUMNS, "rotorship-cfd", min_rows=1)
    c = t.columns
    times = set(c["time_s"])
    if len(times) != 1:
        raise AnalysisError(f"{path}: column time_s holds {len(times)} times, one expected")
    pts = np.array([c["x_m"], c["y_m"], c["z_m"]]).T
    return times.pop(), pts, np.array([c["u_mps"], c["v_mps"], c["w_mps"]]).T


def load_slices(slice_dir, name, t_from, t_to):
    """The slice `name`'s files with t_from <= time <= t_to, read once:
    (points, [(time, velocities)] in time order)."""
    files = sorted(Path(slice_dir).glob(f"{name}_*.csv"))
    files = [f for f in files if re.fullmatch(rf"{re.escape(name)}_\d+\.csv", f.name)]
    if not files:
        raise AnalysisError(f"{slice_dir}: no slice files {name}_STEP.csv")
    pts, samples = None, []
    for f in files:
        t, p, v = read_slice(f)
        if not (t_from - 1e-9 <= t <= t_to + 1e-9):
            continue
        if pts is None:
            pts = p
        elif p.shape != pts.shape or np.max(np.abs(p - pts)) > 1e-6:
            raise AnalysisError(f"{f}: its points are not those of the slice's other files")
        samples.append((t, v))
    if not samples:
        raise AnalysisError(f"{slice_dir}: no {name} slice between {t_from:g} s and {t_to:g} s")
    return pts, sorted(samples, key=lambda tv: tv[0])


def mean_of(samples, t_from, t_to):
    """The mean velocity of the samples with t_from <= time <= t_to, and their times; NaN (inside the ship) stays."""
    sel = [(t, v) for t, v in samples if t_from - 1e-9 <= t <= t_to + 1e-9]
    if not sel:
        raise AnalysisError(f"no slice between {t_from:g} s and {t_to:g} s")
    return sum(v for _, v in sel) / len(sel), [t for t, _ in sel]


def reversed_runs(s, u):
    """Runs of consecutive finite points with u < 0 along increasing s, as
    (first, last) indices."""
    runs, start = [], None
    for i, val in enumerate(u):
        neg = np.isfinite(val) and val < 0
        if neg and start is None:
            start = i
        if start is not None and (not neg or i == len(u) - 1):
            runs.append((start, i if neg else i - 1))
            start = None
    return runs


def reattachment(s, u):
    """The mean reattachment point on a line aft of the hangar face: s sorted
    ascending (m aft of the face), u the mean along-ship velocity (+ aft).
    Returns (s_R or None, status): "reattaches" at the linear zero crossing
    after the reversed run nearest the face; "no reversed flow"; "beyond the
    line" when that run reaches the line's last point (s_R is then a lower
    bound: the last point's s)."""
    s, u = np.asarray(s, dtype=float), np.asarray(u, dtype=float)
    runs = reversed_runs(s, u)
    if not runs:
        return None, "no reversed flow"
    last = runs[0][1]
    if last == len(s) - 1 or not np.isfinite(u[last + 1]):
        return float(s[last]), "beyond the line"
    s0, s1, u0, u1 = s[last], s[last + 1], u[last], u[last + 1]
    return float(s0 + (s1 - s0) * (-u0) / (u1 - u0)), "reattaches"


def zero_crossings(s, u):
    """Every s where u changes sign between finite neighbours (linear), with the sense (+1: - to +)."""
    out = []
    for i in range(len(s) - 1):
        a, b = u[i], u[i + 1]
        if np.isfinite(a) and np.isfinite(b) and (a < 0) != (b < 0):
            out.append((float(s[i] + (s[i + 1] - s[i]) * (-a) / (b - a)), 1 if b >= 0 else -1))
    return out


def centreline_line(frame, pts, vel, tol):
    """The points of a horizontal slice within tol of the deck centreline and
    over the deck, sorted aft: (s, mean along-ship velocity)."""
    s, lat = frame.deck_coords(pts[:, :2])
    keep = (np.abs(lat) <= tol) & (s >= -1e-9) & (s <= frame.deck_length_m + 1e-9)
    order = np.argsort(s[keep])
    return s[keep][order], (vel[keep][:, :2] @ frame.aft())[order]


def vertical_line_at(frame, pts, vel, height_above_deck):
    """A vertical centre-plane slice's along-ship velocity at one height above
    the deck over the deck, interpolated linearly between its rows: (s, u)."""
    s, _ = frame.deck_coords(pts[:, :2])
    h = -pts[:, 2] - frame.deck_height_m
    u = vel[:, :2] @ frame.aft()
    over = (s >= -1e-9) & (s <= frame.deck_length_m + 1e-9)
    keys = np.round(s[over], 6)
    out_s, out_u = [], []
    for key in np.unique(keys):
        col = np.nonzero(over)[0][keys == key]
        col = col[np.argsort(h[col])]
        hc, uc = h[col], u[col]
        ok = np.isfinite(uc)
        if ok.sum() < 2 or not (hc[ok][0] <= height_above_deck <= hc[ok][-1]):
            continue
        out_s.append(float(key))
        out_u.append(float(np.interp(height_above_deck, hc[ok], uc[ok])))
    return np.array(out_s), np.array(out_u)


def bubble_height(frame, pts, vel):
    """The greatest height above the deck of reversed mean along-ship flow over the deck (m), or 0."""
    s, _ = frame.deck_coords(pts[:, :2])
    h = -pts[:, 2] - frame.deck_height_m
    u = vel[:, :2] @ frame.aft()
    rev = (s >= 0) & (s <= frame.deck_length_m) & (h > 0) & np.isfinite(u) & (u < 0)
    return float(h[rev].max()) if rev.any() else 0.0


def vorticity_thickness(frame, pts, vel, s_station, top):
    """The vorticity thickness (m) of the mean shear layer over the deck on a
    vertical centre-plane slice, at the lattice column nearest s_station aft of
    the face: (largest - smallest mean along-ship velocity between the deck and
    `top` m above it) / the largest |du/dh| between neighbouring rows. How fast
    it grows aft is the layer's mixing: numerical here, turbulent in the
    wind tunnel (README.md)."""
    s, _ = frame.deck_coords(pts[:, :2])
    h = -pts[:, 2] - frame.deck_height_m
    u = vel[:, :2] @ frame.aft()
    col = np.nonzero((np.abs(s - s_station) <= np.min(np.abs(s - s_station)) + 1e-6) & (h > 0) & (h <= top)
                     & np.isfinite(u))[0]
    col = col[np.argsort(h[col])]
    if col.size < 3:
        raise AnalysisError(f"the centre plane has fewer than 3 points over the deck {s_station:.3g} m aft of the face")
    slope = np.max(np.abs(np.diff(u[col]) / np.diff(h[col])))
    return float((u[col].max() - u[col].min()) / slope) if slope > 0 else math.inf


def lattice_cell_area(pts):
    """The area per point of a horizontal lattice slice (u fastest): |du| |dv|."""
    du = np.linalg.norm(pts[1] - pts[0])
    off = np.linalg.norm(pts - pts[0], axis=1)
    along = np.abs((pts - pts[0]) @ ((pts[1] - pts[0]) / du))
    row = np.nonzero(np.abs(off - along) > 1e-6 * max(du, 1.0))[0]
    if not row.size:
        raise AnalysisError("a horizontal slice of one row has no area per point")
    dv = np.linalg.norm(pts[row[0]] - pts[0] - ((pts[row[0]] - pts[0]) @ ((pts[1] - pts[0]) / du))
                        * (pts[1] - pts[0]) / du)
    return float(du * dv)


def footprint(frame, pts, vel):
    """The recirculation's footprint on a horizontal slice over the deck: the
    points with mean horizontal velocity against the free stream (v . flow < 0)."""
    s, lat = frame.deck_coords(pts[:, :2])
    against = vel[:, :2] @ frame.flow()
    on_deck = (s >= -1e-9) & (s <= frame.deck_length_m + 1e-9) & (np.abs(lat) <= frame.half_beam_m + 1e-9) \
        & np.isfinite(against)
    rev = on_deck & (against < 0)
    da = lattice_cell_area(pts)
    deck_area = on_deck.sum() * da
    out = {"deck_points": int(on_deck.sum()), "reversed_points": int(rev.sum()),
           "area_m2": float(rev.sum() * da), "deck_area_m2": float(deck_area),
           "fraction_of_deck": float(rev.sum() / on_deck.sum()) if on_deck.any() else 0.0}
    if rev.any():
        out.update({
            "aft_of_face_m": [float(s[rev].min()), float(s[rev].max())],
            "to_starboard_m": [float(lat[rev].min()), float(lat[rev].max())],
            "centroid_m": [float(s[rev].mean()), float(lat[rev].mean())],
            "area_starboard_m2": float((rev & (lat > 1e-9)).sum() * da),
            "area_port_m2": float((rev & (lat < -1e-9)).sum() * da)})
    return out


def probe_series(probes_csv, frame, names):
    """(time, {probe: along-ship velocity over time}) of the probes `names`."""
    need = ["time_s"] + [f"{n}_{c}_mps" for n in names for c in ("u", "v")]
    t = output_csv.read_table(probes_csv, need, "rotorship-cfd", min_rows=1)
    time = np.array(t.columns["time_s"])
    return time, {n: np.array([t.columns[f"{n}_u_mps"], t.columns[f"{n}_v_mps"]]).T @ frame.aft() for n in names}


def probe_halves(probes_csv, frame, names, t_from, t_to):
    """{probe: (mean along-ship velocity over the window's first half, second half, std over the window)}."""
    time, along = probe_series(probes_csv, frame, names)
    mid = 0.5 * (t_from + t_to)
    first, second = (time >= t_from) & (time < mid), (time >= mid) & (time <= t_to)
    if not first.any() or not second.any():
        raise AnalysisError(f"{probes_csv}: no probe rows in both halves of {t_from:g}-{t_to:g} s")
    return {n: [float(u[first].mean()), float(u[second].mean()), float(u[first | second].std())]
            for n, u in along.items()}


def lengths(m, frame):
    """A length in m, ft, hangar heights and deck lengths (None stays None)."""
    if m is None:
        return None
    return {"m": round(m, 4), "ft": round(m / FT, 3), "hangar_heights": round(m / frame.hangar_height_m, 4),
            "deck_lengths": round(m / frame.deck_length_m, 4)}


def centreline_of(frame, pts, vel):
    """The lattice row of a horizontal slice nearest the deck centreline, over the deck: (s, u)."""
    s, lat = frame.deck_coords(pts[:, :2])
    over = (s >= -1e-9) & (s <= frame.deck_length_m + 1e-9)
    if not over.any():
        raise AnalysisError("the horizontal slice does not reach over the deck")
    near = np.min(np.abs(lat[over]))
    if near > 0.5:
        raise AnalysisError(f"the horizontal slice has no points within 0.5 m of the centreline (nearest {near:.3g} m)")
    return centreline_line(frame, pts, vel, near + 1e-6)


def analyse_window(frame, deck, centre, t_from, t_to, heights):
    """Every number of one averaging window (JSON-ready) from the loaded slices
    deck and centre ((points, samples) of load_slices), and the mean fields."""
    dpts, (dvel, dtimes) = deck[0], mean_of(deck[1], t_from, t_to)
    cpts, (cvel, ctimes) = centre[0], mean_of(centre[1], t_from, t_to)
    deck_h = float(np.nanmean(-dpts[:, 2])) - frame.deck_height_m
    s, u = centreline_of(frame, dpts, dvel)
    s_r, status = reattachment(s, u)
    res = {"window_s": [t_from, t_to], "deck_slice_times": len(dtimes), "centre_slice_times": len(ctimes),
           "deck_slice_height_above_deck_m": round(deck_h, 4),
           "reattachment": {"status": status, "length": lengths(s_r, frame),
                            "crossings_m": zero_crossings(s, u)},
           "centre_plane": {"bubble_height": lengths(bubble_height(frame, cpts, cvel), frame), "at_heights": {}},
           "footprint": footprint(frame, dpts, dvel)}
    stations = [frac * frame.deck_length_m for frac in (0.25, 0.5, 0.75)]
    thick = [vorticity_thickness(frame, cpts, cvel, st, 3.0 * frame.hangar_height_m) for st in stations]
    res["centre_plane"]["vorticity_thickness_m"] = {f"{st:.3f}": round(d, 4) for st, d in zip(stations, thick)}
    res["centre_plane"]["vorticity_thickness_growth"] = round(float(np.polyfit(stations, thick, 1)[0]), 4)
    for h in heights:
        hs, hu = vertical_line_at(frame, cpts, cvel, h)
        r, st = reattachment(hs, hu) if hs.size else (None, "no points at this height")
        res["centre_plane"]["at_heights"][f"{h:g}"] = {"status": st, "length": lengths(r, frame)}
    return res, (dpts, dvel, cpts, cvel, s, u)


def analyse(frame, run_dir, centre="centre_plane", deck="deck_level", t_from=6.0, t_to=12.0,
            heights=(0.5, 1.0, 2.0), probes=()):
    """The window's results, each half's (statistical steadiness) and the deck probes' half means."""
    slices = Path(run_dir) / "slices"
    d, c = load_slices(slices, deck, t_from, t_to), load_slices(slices, centre, t_from, t_to)
    res, fields = analyse_window(frame, d, c, t_from, t_to, heights)
    mid = 0.5 * (t_from + t_to)
    res["halves"] = []
    for a, b in ((t_from, mid), (mid, t_to)):
        h, _ = analyse_window(frame, d, c, a, b, heights)
        res["halves"].append({"window_s": [a, b], "reattachment": h["reattachment"]["length"],
                              "status": h["reattachment"]["status"],
                              "footprint_fraction": h["footprint"]["fraction_of_deck"]})
    probes_csv = Path(run_dir) / "probes.csv"
    if probes and probes_csv.exists():
        res["probes_along_ship_mps"] = probe_halves(probes_csv, frame, probes, t_from, t_to)
    return res, fields


def summary_lines(res, name):
    """The printed results, one line each (also the JSON's)."""
    r = res["reattachment"]
    L = r["length"]
    reat = (f"{L['m']:.2f} m = {L['ft']:.1f} ft = {L['hangar_heights']:.2f} H = {L['deck_lengths']:.2f} deck lengths"
            if L else "none")
    halves = ", ".join(f"{h['window_s'][0]:g}-{h['window_s'][1]:g} s: "
                       + (f"{h['reattachment']['hangar_heights']:.2f} H" if h["reattachment"] else h["status"])
                       for h in res["halves"])
    fp = res["footprint"]
    lines = [f"sfs2 {name}: reattachment on the centreline {res['deck_slice_height_above_deck_m']:g} m above the deck "
             f"({r['status']}): {reat}; halves {halves}",
             f"sfs2 {name}: reversed-flow bubble on the centre plane up to "
             f"{res['centre_plane']['bubble_height']['m']:.2f} m above the deck; reattachment at heights "
             + ", ".join(f"{h} m: " + (f"{v['length']['hangar_heights']:.2f} H" if v["length"] else v["status"])
                         for h, v in res["centre_plane"]["at_heights"].items())
             + "; shear layer's vorticity thickness at 1/4, 1/2, 3/4 of the deck "
             + ", ".join(f"{d:.2f}" for d in res["centre_plane"]["vorticity_thickness_m"].values())
             + f" m (growth d(delta)/ds {res['centre_plane']['vorticity_thickness_growth']:.3f})"]
    fp_line = (f"sfs2 {name}: recirculation footprint (flow against the free stream) "
               f"{fp['area_m2']:.1f} m^2 = {100 * fp['fraction_of_deck']:.1f}% of the deck")
    if fp["reversed_points"]:
        fp_line += (f", {fp['aft_of_face_m'][0]:.1f}-{fp['aft_of_face_m'][1]:.1f} m aft of the face, "
                    f"{fp['to_starboard_m'][0]:.1f} to {fp['to_starboard_m'][1]:.1f} m to starboard, centroid "
                    f"({fp['centroid_m'][0]:.1f} m aft, {fp['centroid_m'][1]:.1f} m to starboard); "
                    f"port {fp['area_port_m2']:.1f} m^2, starboard {fp['area_starboard_m2']:.1f} m^2")
    lines.append(fp_line)
    return lines


def main(argv=None):
    ap = argparse.ArgumentParser(prog="sfs2_airwake.py", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_dir", type=Path, help="rotorship-cfd's output folder (slices/, probes.csv)")
    ap.add_argument("case", type=Path)
    ap.add_argument("--from", dest="t_from", type=float, default=6.0, help="averaging window start (CFD time, s)")
    ap.add_argument("--to", dest="t_to", type=float, default=None, help="window end (default coupling.duration)")
    ap.add_argument("--centre-slice", default="centre_plane")
    ap.add_argument("--deck-slice", default="deck_level")
    ap.add_argument("--out", type=Path, help="output folder (default RUN_DIR)")
    ap.add_argument("--build-dir", help="where rotorship-case-doc is (default $ROTORSHIP_BUILD_DIR or build/)")
    a = ap.parse_args(argv)
    try:
        case = case_values.load(a.case, a.build_dir)
    except case_values.CaseInvalid as e:
        print(e, file=sys.stderr)
        return e.returncode or 2
    try:
        if not case.value("ship", False):
            raise AnalysisError(f"{a.case}: no ship section (ship.heading, ship.wind_over_deck)")
        names = {s.value("name") for s in case.items("cfd.output.slices")}
        for n in (a.centre_slice, a.deck_slice):
            if n not in names:
                raise AnalysisError(f"{a.case}: cfd.output.slices has no slice '{n}' (it has {', '.join(sorted(names))})")
        frame = sfs2_frame(case.value("ship.heading"), case.value("ship.wind_over_deck"))
        t_to = a.t_to if a.t_to is not None else case.value("coupling.duration")
        probes = [p.value("name") for p in case.items("cfd.output.probes") if p.value("name").startswith("deck_")]
        res, (dpts, dvel, cpts, cvel, s, u) = analyse(frame, a.run_dir, a.centre_slice, a.deck_slice,
                                                      a.t_from, t_to, probes=probes)
    except (AnalysisError, output_csv.OutputFormatError) as e:
        print(f"sfs2_airwake: {e}", file=sys.stderr)
        return 1
    speed = case.value("wind.speed")
    name = case.value("case.name")
    res.update({"case": name, "wind_speed_mps": speed, "wind_over_deck_deg": math.degrees(frame.wind_over_deck_rad)})
    res["summary"] = summary_lines(res, name)
    out = a.out or a.run_dir
    out.mkdir(parents=True, exist_ok=True)
    import sfs2_airwake_plots as plots  # matplotlib only when drawing
    lines = {h: vertical_line_at(frame, cpts, cvel, h) for h in (0.5, 2.0)}
    plots.centreline_figure(frame, speed, cpts, cvel, s, u, lines, res, out, name)
    plots.deck_figure(frame, speed, dpts, dvel, res, out, name)
    if "probes_along_ship_mps" in res:
        time, along = probe_series(a.run_dir / "probes.csv", frame, probes)
        plots.probes_figure(frame, speed, time, along, (a.t_from, t_to), out, name)
    write_atomic(out / "sfs2_airwake.json", json.dumps(res, indent=1) + "\n")
    for line in res["summary"]:
        print(line)
    return 0


if __name__ == "__main__":
    sys.exit(main())

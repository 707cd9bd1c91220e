"""How well the pilot held its reference, from one history.csv (ft, deg, s).

history.csv carries the pilot's reference at each row (ref_north_ft,
ref_east_ft, ref_altitude_ft, ref_heading_deg: the hover point, or the
approach path as the pilot model flies it; flightsim/io/history_writer.hpp)
beside the CG's position and heading. Per row:
    horizontal error  e_h   = hypot(north - ref_north, east - ref_east)       (ft, >= 0)
    height error      e_z   = altitude - ref_altitude                          (ft, + above)
    heading error     e_psi = heading - ref_heading wrapped to [-180, 180)     (deg)
Over a set of rows: the largest e_h and its RMS; the signed e_z of largest
magnitude and the RMS of e_z; the signed e_psi of largest magnitude. The
study takes them over the whole run, over the metric window (window_start to
the end, metrics.window) and at the last row.

A history written before the reference columns existed has none: tracking()
returns None and the report says so for that mode.
"""
import numpy as np

import metrics

REF_COLUMNS = ["ref_north_ft", "ref_east_ft", "ref_altitude_ft", "ref_heading_deg"]


def has_reference(hist):
    return all(c in hist for c in REF_COLUMNS)


def errors(hist):
    """(e_h, e_z, e_psi) per row, numpy arrays (module's note)."""
    horiz = np.hypot(hist["north_ft"] - hist["ref_north_ft"], hist["east_ft"] - hist["ref_east_ft"])
    height = hist["altitude_ft"] - hist["ref_altitude_ft"]
    heading = metrics.wrap_deg(hist["heading_deg"] - hist["ref_heading_deg"])
    return horiz, height, heading


def _signed_largest(x):
    """The element of largest magnitude, with its sign."""
    return float(x[int(np.argmax(np.abs(x)))])


def summary(horiz, height, heading):
    """The errors over one set of rows (non-empty arrays)."""
    return {"horiz_max_ft": float(np.max(horiz)), "horiz_rms_ft": metrics.rms(horiz),
            "height_max_ft": _signed_largest(height), "height_rms_ft": metrics.rms(height),
            "heading_max_deg": _signed_largest(heading)}


def tracking(hist, window_start):
    """{"whole": summary, "window": summary from window_start to the end,
    "last": the last row's errors}, or None for a history without the
    reference columns. Raises metrics.MetricError for an empty window."""
    if not has_reference(hist):
        return None
    horiz, height, heading = errors(hist)
    t = hist["time_s"]
    m = metrics.window(t, window_start, t[-1])
    if not m.any():
        raise metrics.MetricError(f"no history rows after {window_start:g} s (the history ends at {t[-1]:g} s)")
    return {"whole": summary(horiz, height, heading),
            "window": summary(horiz[m], height[m], heading[m]),
            "last": {"horiz_ft": float(horiz[-1]), "height_ft": float(height[-1]),
                     "heading_deg": float(heading[-1])}}


def report_section(track, window_start):
    """report.md's "Holding the reference" section (lines); track: mode ->
    tracking() (None: the history has no reference columns)."""
    L = ["## Holding the reference", "",
         "The CG against the pilot's reference (history.csv's ref_* columns: the hover point or the path the "
         "pilot flies): horizontal distance (ft), height error (ft, + above; the largest with its sign), heading "
         f"error (deg, wrapped, the largest with its sign); over the whole run, over the window from "
         f"{window_start:g} s, and at the last row.", "",
         "| mode | span | max horiz (ft) | RMS horiz (ft) | max height (ft) | RMS height (ft) | max heading (deg) |",
         "|---|---|---|---|---|---|---|"]
    for mode, tr in track.items():
        if tr is None:
            L.append(f"| {mode} | - | no reference columns in its history.csv (written before they existed) "
                     "| | | | |")
            continue
        for span, label in (("whole", "whole run"), ("window", f"from {window_start:g} s")):
            s = tr[span]
            L.append(f"| {mode} | {label} | {s['horiz_max_ft']:.3f} | {s['horiz_rms_ft']:.3f} "
                     f"| {s['height_max_ft']:+.3f} | {s['height_rms_ft']:.3f} | {s['heading_max_deg']:+.3f} |")
        last = tr["last"]
        L.append(f"| {mode} | last row | {last['horiz_ft']:.3f} | - | {last['height_ft']:+.3f} | - "
                 f"| {last['heading_deg']:+.3f} |")
    L.append("")
    return L

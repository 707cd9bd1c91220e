"""The study's interaction metrics, from the flight simulation's histories
(history.csv, the paper's units: ft, deg, in; time s).

Definitions (the issue's, after Alpman et al. 2007 and Lee & Horn 2005):
- The window: the coupled run after its first `skip` seconds (2 s: the
  initial transient the paper mentions), to the end of the shorter history.
- D_q = RMS over the window of (q_two-way - q_one-way), for the four controls
  (in), altitude (ft), roll, pitch and heading (deg; heading differences
  wrapped to [-180, 180)).
- Control activity of one mode: the RMS of the control rate dc/dt (in/s,
  central differences, np.gradient) and its power in the pilot-workload band
  0.2-2 Hz (Lee & Horn 2005, the paper's ref. 5), defined below.
- index_in = the mean of the four control D_c (in).
- The split of D_q: with x = q_two-way - q_one-way over the window,
  D_q^2 = mean(x)^2 + std(x)^2 (population std). The mean is a steady
  offset between the two modes (a different trim: e.g. the CFD's inflow
  through the disk against Pitt-Peters'); the std is the part that changes in
  time, the dynamic interaction. index_fluct_in = the mean of the four
  control stds (in).

Time grids. Two histories on the same grid (the flight simulation writes
every output_interval from t = 0 in every mode) are compared sample by
sample. On unequal grids the second history is interpolated linearly onto the
first one's samples inside the common window; a grid coarser than 0.05 s
(a tenth of the band's shortest period, 0.5 s) is refused, since linear
interpolation would then alter the band being measured.

Band power (one-sided periodogram, no window). For samples r_0..r_{N-1} at
spacing dt, with the mean removed, X_k = sum_n r_n exp(-2 pi i k n / N),
f_k = k / (N dt), df = 1 / (N dt):
    P_k = 2 |X_k|^2 dt / N  for 0 < k < N/2,   P_{N/2} = |X_{N/2}|^2 dt / N,
a PSD in (in/s)^2/Hz, normalised so that sum_k P_k df = the variance of r
(Parseval). Band power = sum of P_k df over 0.2 <= f_k <= 2 Hz: the part of
the rate's variance in the band, in (in/s)^2. A tone A sin(2 pi f0 t) with a
whole number of periods in the window has band power exactly A^2 / 2 when
0.2 <= f0 <= 2 Hz and 0 otherwise.
"""
import math

import numpy as np

import output_csv

CONTROLS = [("lat", "lateral_cyclic_in"), ("lon", "longitudinal_cyclic_in"),
            ("coll", "collective_in"), ("ped", "pedals_in")]
STATES = [("alt", "altitude_ft"), ("roll", "roll_deg"), ("pitch", "pitch_deg"), ("heading", "heading_deg")]
BAND_HZ = (0.2, 2.0)
# The history.csv columns the metrics read (flightsim/io/history_writer.hpp).
HISTORY_COLUMNS = ["time_s"] + [c for _, c in CONTROLS + STATES]
MAX_INTERP_SPACING_S = 0.05  # s; see the module's note on time grids
GRID_TOL_S = 1e-6


class MetricError(ValueError):
    pass


def read_history(path, need=HISTORY_COLUMNS):
    """history.csv as a dict of column name -> numpy array (every column of
    the file). Raises output_csv.OutputFormatError (one line, naming the file)
    when a column of `need` is missing or a row is not numbers, MetricError
    when there are fewer than two rows."""
    table = output_csv.read_table(path, need, "rotorship-flightsim")
    n = len(table.columns[table.header[0]])
    if n < 2:
        raise MetricError(f"{path}: expected a header and at least two rows, got {n} rows")
    return {name: np.array(table.columns[name], dtype=float) for name in table.header}


def rms(x):
    x = np.asarray(x, dtype=float)
    if x.size == 0:
        raise MetricError("RMS of an empty window")
    return float(np.sqrt(np.mean(x * x)))


def wrap_deg(d):
    """Angle differences to [-180, 180) deg (a heading of 359 vs 1 deg is 2 deg apart)."""
    return (np.asarray(d) + 180.0) % 360.0 - 180.0


def window(t, t_start, t_end):
    return (t >= t_start - GRID_TOL_S) & (t <= t_end + GRID_TOL_S)


def paired(t1, y1, t2, y2, t_start):
    """(t, y1, y2) on t1's samples in [t_start, min(end1, end2)]; y2
    interpolated linearly when the grids differ (see the module's note)."""
    t1, y1, t2, y2 = (np.asarray(a, dtype=float) for a in (t1, y1, t2, y2))
    t_end = min(t1[-1], t2[-1])
    if t_end <= t_start:
        raise MetricError(f"no common window after {t_start:g} s (histories end at {t1[-1]:g} s and {t2[-1]:g} s)")
    m1 = window(t1, t_start, t_end)
    m2 = window(t2, t_start, t_end)
    if m1.sum() == m2.sum() and np.allclose(t1[m1], t2[m2], atol=GRID_TOL_S, rtol=0):
        return t1[m1], y1[m1], y2[m2]
    for t in (t1, t2):
        spacing = float(np.max(np.diff(t))) if t.size > 1 else math.inf
        if spacing > MAX_INTERP_SPACING_S + GRID_TOL_S:
            raise MetricError(f"unequal time grids and a spacing of {spacing:g} s: refusing to interpolate "
                              f"over more than {MAX_INTERP_SPACING_S:g} s")
    return t1[m1], y1[m1], np.interp(t1[m1], t2, y2)


def difference_rms(t1, y1, t2, y2, t_start, angle=False):
    """RMS over the window of (y1 - y2)."""
    _, a, b = paired(t1, y1, t2, y2, t_start)
    d = a - b
    return rms(wrap_deg(d) if angle else d)


def band_power(t, r, band=BAND_HZ):
    """The part of r's variance in band (Hz): the one-sided periodogram of the
    module's note summed over band. Needs evenly spaced samples."""
    t, r = np.asarray(t, dtype=float), np.asarray(r, dtype=float)
    n = r.size
    if n < 4:
        raise MetricError(f"band power of {n} samples")
    dt = (t[-1] - t[0]) / (n - 1)
    if np.max(np.abs(np.diff(t) - dt)) > 1e-6 * max(dt, 1e-12) + GRID_TOL_S:
        raise MetricError("band power needs evenly spaced samples")
    x = np.fft.rfft(r - r.mean())
    p = 2.0 * np.abs(x) ** 2 * dt / n
    p[0] = 0.0  # the mean, removed
    if n % 2 == 0:
        p[-1] /= 2.0  # the Nyquist bin has no mirror image
    f = np.fft.rfftfreq(n, dt)
    df = 1.0 / (n * dt)
    sel = (f >= band[0] - 1e-9) & (f <= band[1] + 1e-9)
    return float(np.sum(p[sel]) * df)


def control_activity(hist, t_start):
    """Per control: (RMS of dc/dt in in/s, band power of dc/dt in (in/s)^2),
    over [t_start, end]."""
    t = hist["time_s"]
    m = window(t, t_start, t[-1])
    out = {}
    for key, col in CONTROLS:
        rate = np.gradient(hist[col], t)
        out[key] = (rms(rate[m]), band_power(t[m], rate[m]))
    return out


def interaction(two_way, one_way, t_start):
    """D_q for the controls (in) and states (ft, deg), and index_in."""
    d = {}
    for key, col in CONTROLS + STATES:
        d[key] = difference_rms(two_way["time_s"], two_way[col], one_way["time_s"], one_way[col], t_start,
                                angle=(key == "heading"))
    d["index"] = sum(d[k] for k, _ in CONTROLS) / len(CONTROLS)
    return d


def interaction_split(two_way, one_way, t_start):
    """(mean, std) over the window of (q_two-way - q_one-way) for the controls
    and states of interaction(), and "index_fluct": the mean of the four
    control stds. mean^2 + std^2 = D_q^2."""
    s = {}
    for key, col in CONTROLS + STATES:
        _, a, b = paired(two_way["time_s"], two_way[col], one_way["time_s"], one_way[col], t_start)
        x = wrap_deg(a - b) if key == "heading" else a - b
        s[key] = (float(np.mean(x)), float(np.std(x)))
    s["index_fluct"] = sum(s[k][1] for k, _ in CONTROLS) / len(CONTROLS)
    return s


def summary_line(case_name, d):
    """The study's machine-readable last line."""
    return (f"study case={case_name} d_lat_in={d['lat']:.4f} d_lon_in={d['lon']:.4f} d_coll_in={d['coll']:.4f} "
            f"d_ped_in={d['ped']:.4f} d_alt_ft={d['alt']:.4f} index_in={d['index']:.4f}")

"""The study's metrics (tools/runner/metrics.py) on synthetic histories with
known answers. Run: python3 -m unittest discover -s tests/unit/study"""
import math
import os
import sys
import tempfile
import unittest

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "..", "tools", "runner"))
import metrics  # noqa: E402

COLUMNS = ["time_s", "north_ft", "east_ft", "altitude_ft", "roll_deg", "pitch_deg", "heading_deg",
           "lateral_cyclic_in", "longitudinal_cyclic_in", "collective_in", "pedals_in"]


def history(t, **cols):
    h = {c: np.zeros_like(t) for c in COLUMNS}
    h["time_s"] = t
    h["heading_deg"] = np.full_like(t, 270.0)
    for k, v in cols.items():
        h[k] = v
    return h


class Rms(unittest.TestCase):
    def test_sine_of_known_amplitude(self):
        # A whole number of periods: RMS = A / sqrt(2) to round-off.
        t = np.arange(0, 10.0, 0.01)
        self.assertAlmostEqual(metrics.rms(0.7 * np.sin(2 * math.pi * 1.3 * t)), 0.7 / math.sqrt(2), places=12)

    def test_difference_of_identical_histories_is_zero(self):
        t = np.arange(0, 8.0001, 0.05)
        y = 5.2 + 0.3 * np.sin(2 * math.pi * 0.4 * t)
        a = history(t, collective_in=y, lateral_cyclic_in=4 + y, altitude_ft=35 + y)
        d = metrics.interaction(a, history(t.copy(), collective_in=y.copy(), lateral_cyclic_in=4 + y,
                                           altitude_ft=35 + y), 2.0)
        for k in ("lat", "lon", "coll", "ped", "alt", "roll", "pitch", "heading", "index"):
            self.assertEqual(d[k], 0.0, k)

    def test_difference_of_an_offset_sine(self):
        # c2 - c1 = B sin(...): the window [2, 12] s holds 1001 samples, 5 whole
        # periods (1000 samples, sum of sin^2 = 500) plus its closing zero:
        # D = B sqrt(500 / 1001) (B / sqrt(2) for an open window).
        t = np.arange(0, 12.0001, 0.01)
        b = 0.4 * np.sin(2 * math.pi * 0.5 * t)
        d = metrics.interaction(history(t, pedals_in=2 + b), history(t, pedals_in=np.full_like(t, 2.0)), 2.0)
        self.assertAlmostEqual(d["ped"], 0.4 * math.sqrt(500 / 1001), places=10)
        self.assertAlmostEqual(d["index"], d["ped"] / 4, places=12)

    def test_split_into_offset_and_fluctuation(self):
        # c2 - c1 = -0.6 + B sin(...) over [2, 12] s (1001 samples, 5 whole periods and the closing
        # zero): mean = -0.6 + 0 exactly (the sines sum to zero), std^2 = B^2 500/1001 - 0 and
        # mean^2 + std^2 = D^2; index_fluct is the mean of the four controls' std.
        t = np.arange(0, 12.0001, 0.01)
        b = 0.3 * np.sin(2 * math.pi * 0.5 * t)
        two, one = history(t, collective_in=4.4 - 0.6 + b), history(t, collective_in=np.full_like(t, 4.4))
        s = metrics.interaction_split(two, one, 2.0)
        d = metrics.interaction(two, one, 2.0)
        self.assertAlmostEqual(s["coll"][0], -0.6, places=10)
        self.assertAlmostEqual(s["coll"][1], 0.3 * math.sqrt(500 / 1001), places=10)
        self.assertAlmostEqual(s["coll"][0] ** 2 + s["coll"][1] ** 2, d["coll"] ** 2, places=12)
        self.assertEqual(s["lat"], (0.0, 0.0))
        self.assertAlmostEqual(s["index_fluct"], s["coll"][1] / 4, places=12)
        # heading: wrapped before the mean (359 against 1 deg is -2 deg, not 358)
        h = metrics.interaction_split(history(t, heading_deg=np.full_like(t, 1.0)),
                                      history(t, heading_deg=np.full_like(t, 359.0)), 2.0)
        self.assertAlmostEqual(h["heading"][0], 2.0, places=9)
        self.assertAlmostEqual(h["heading"][1], 0.0, places=9)

    def test_heading_wraps(self):
        t = np.arange(0, 4.0001, 0.05)
        d = metrics.interaction(history(t, heading_deg=np.full_like(t, 359.0)),
                                history(t, heading_deg=np.full_like(t, 1.0)), 2.0)
        self.assertAlmostEqual(d["heading"], 2.0, places=9)

    def test_window_starts_after_skip(self):
        # A difference only before 2 s does not count.
        t = np.arange(0, 6.0001, 0.05)
        step = np.where(t < 1.5, 1.0, 0.0)
        d = metrics.interaction(history(t, collective_in=step), history(t), 2.0)
        self.assertEqual(d["coll"], 0.0)


class BandPower(unittest.TestCase):
    # Normalisation (metrics.py): sum of the one-sided periodogram over the band
    # = the part of the variance in it; a tone of amplitude A with whole periods
    # in the window has A^2 / 2 inside the band and 0 outside.
    def tone(self, f0, amp=0.9, seconds=20.0, dt=0.01):
        t = np.arange(0, seconds, dt)
        return t, amp * np.sin(2 * math.pi * f0 * t)

    def test_tone_inside_the_band(self):
        for f0 in (0.25, 1.0, 1.95):
            t, r = self.tone(f0)
            self.assertAlmostEqual(metrics.band_power(t, r), 0.9 ** 2 / 2, places=10, msg=f"f0 {f0}")

    def test_tone_outside_the_band(self):
        for f0 in (0.1, 3.0, 10.0):
            t, r = self.tone(f0)
            self.assertLess(metrics.band_power(t, r), 1e-20, msg=f"f0 {f0}")

    def test_parseval_whole_spectrum(self):
        rng = np.random.default_rng(3)
        t = np.arange(0, 10.0, 0.01)
        r = rng.normal(size=t.size)
        self.assertAlmostEqual(metrics.band_power(t, r, (0.0, 1e9)), float(np.var(r)), places=10)

    def test_two_tones_only_the_inside_one_counts(self):
        t, a = self.tone(0.5, amp=0.3)
        _, b = self.tone(5.0, amp=2.0)
        self.assertAlmostEqual(metrics.band_power(t, a + b), 0.3 ** 2 / 2, places=10)

    def test_control_activity_of_a_sine_control(self):
        # c = A sin(w t): rate A w cos(w t), RMS A w / sqrt(2), all of it in the band at 1 Hz.
        t = np.arange(0, 12.0001, 0.01)
        w = 2 * math.pi * 1.0
        a = metrics.control_activity(history(t, collective_in=0.2 * np.sin(w * t)), 2.0)
        self.assertAlmostEqual(a["coll"][0], 0.2 * w / math.sqrt(2), delta=2e-3 * 0.2 * w)
        self.assertAlmostEqual(a["coll"][1], (0.2 * w) ** 2 / 2, delta=5e-3 * (0.2 * w) ** 2)
        self.assertEqual(a["lat"], (0.0, 0.0))


class TimeGrids(unittest.TestCase):
    def test_unequal_grids_are_interpolated(self):
        # The same slow signal on 0.05 s and 0.02 s grids: the linear
        # interpolation error is at most h^2/8 max|y''| = 0.02^2/8 * 1 * (2 pi 0.3)^2.
        f = 0.3
        t1 = np.arange(0, 8.0001, 0.05)
        t2 = np.arange(0, 8.0001, 0.02)
        d = metrics.difference_rms(t1, np.sin(2 * math.pi * f * t1), t2, np.sin(2 * math.pi * f * t2), 2.0)
        self.assertLess(d, 0.02 ** 2 / 8 * (2 * math.pi * f) ** 2)
        d_shift = metrics.difference_rms(t1, np.sin(2 * math.pi * f * t1) + 0.1, t2, np.sin(2 * math.pi * f * t2), 2.0)
        self.assertAlmostEqual(d_shift, 0.1, delta=1e-4)

    def test_coarse_unequal_grids_are_refused(self):
        t1 = np.arange(0, 8.0001, 0.1)
        t2 = np.arange(0, 8.0001, 0.05)
        with self.assertRaises(metrics.MetricError):
            metrics.difference_rms(t1, np.sin(t1), t2, np.sin(t2), 2.0)

    def test_no_common_window_is_an_error(self):
        t = np.arange(0, 1.5, 0.05)
        with self.assertRaises(metrics.MetricError):
            metrics.difference_rms(t, t, t, t, 2.0)


class Files(unittest.TestCase):
    def test_read_history_and_summary_line(self):
        with tempfile.TemporaryDirectory() as d:
            p = os.path.join(d, "history.csv")
            with open(p, "w") as f:
                f.write(",".join(COLUMNS) + "\n")
                for i in range(3):
                    f.write(",".join(str(i * 0.05 if c == "time_s" else 1.5) for c in COLUMNS) + "\n")
            h = metrics.read_history(p)
            self.assertEqual(list(h["time_s"]), [0.0, 0.05, 0.1])
        d = {"lat": 0.1, "lon": 0.2, "coll": 0.3, "ped": 0.4, "alt": 1.25, "index": 0.25}
        self.assertEqual(metrics.summary_line("x", d),
                         "study case=x d_lat_in=0.1000 d_lon_in=0.2000 d_coll_in=0.3000 d_ped_in=0.4000 "
                         "d_alt_ft=1.2500 index_in=0.2500")


if __name__ == "__main__":
    unittest.main()

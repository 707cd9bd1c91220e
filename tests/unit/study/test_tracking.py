"""How well the pilot held its reference (tools/runner/tracking.py) on
synthetic histories with known answers, and the fallback for a history
without the reference columns. Run: python3 -m unittest discover -s tests/unit/study"""
import math
import os
import sys
import tempfile
import unittest

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "..", "tools", "runner"))
import metrics  # noqa: E402
import tracking  # noqa: E402

COLUMNS = ["time_s", "north_ft", "east_ft", "altitude_ft", "roll_deg", "pitch_deg", "heading_deg",
           "lateral_cyclic_in", "longitudinal_cyclic_in", "collective_in", "pedals_in"]
REF = (120.0, -35.0, 75.0, 270.0)  # a hover point (ft) and heading (deg)


def history(t, ref=REF, **cols):
    """The aircraft exactly on a fixed reference, then `cols` over it."""
    h = {c: np.zeros_like(t) for c in COLUMNS}
    h["time_s"] = t
    for (name, own), value in zip(zip(tracking.REF_COLUMNS, ("north_ft", "east_ft", "altitude_ft", "heading_deg")),
                                  ref):
        h[name] = np.full_like(t, value)
        h[own] = np.full_like(t, value)
    for k, v in cols.items():
        h[k] = v
    return h


class Errors(unittest.TestCase):
    def test_a_circle_of_known_radius_around_the_hover_point(self):
        # 4 whole turns, 400 samples (the end point left out: no sample twice)
        t = np.arange(400) * 0.05
        theta = 2 * math.pi * t / 5.0
        r = 3.4
        h = history(t, north_ft=REF[0] + r * np.cos(theta), east_ft=REF[1] + r * np.sin(theta))
        tr = tracking.tracking(h, 0.0)
        for span in ("whole", "window"):
            self.assertAlmostEqual(tr[span]["horiz_max_ft"], r, places=12)
            self.assertAlmostEqual(tr[span]["horiz_rms_ft"], r, places=12)
            self.assertAlmostEqual(tr[span]["height_max_ft"], 0.0, places=12)
            self.assertAlmostEqual(tr[span]["heading_max_deg"], 0.0, places=12)
        self.assertAlmostEqual(tr["last"]["horiz_ft"], r, places=12)

    def test_a_known_height_offset_its_signed_largest_and_its_rms(self):
        # e_z = c + A sin(2 pi t / T) over whole periods, 40 samples a period (one at 3T/4):
        # RMS = sqrt(c^2 + A^2 / 2), the largest |e_z| = |c - A| below the reference
        t = np.arange(160) * 0.025
        c, a = -2.0, 1.0
        h = history(t, altitude_ft=REF[2] + c + a * np.sin(2 * math.pi * t / 1.0))
        s = tracking.tracking(h, 0.0)["whole"]
        self.assertAlmostEqual(s["height_rms_ft"], math.sqrt(c * c + a * a / 2), places=12)
        self.assertAlmostEqual(s["height_max_ft"], c - a, places=12)
        self.assertAlmostEqual(s["horiz_max_ft"], 0.0, places=12)

    def test_heading_errors_wrap_through_north(self):
        # the reference at 1, 358 and 360 deg; the aircraft at 359, 2 and 0.5 deg: -2, +4 and +0.5 deg
        t = np.array([0.0, 0.05, 0.1])
        h = history(t, ref_heading_deg=np.array([1.0, 358.0, 360.0]), heading_deg=np.array([359.0, 2.0, 0.5]))
        _, _, e = tracking.errors(h)
        np.testing.assert_allclose(e, [-2.0, 4.0, 0.5], atol=1e-12)
        tr = tracking.tracking(h, 0.0)
        self.assertAlmostEqual(tr["whole"]["heading_max_deg"], 4.0, places=12)
        self.assertAlmostEqual(tr["last"]["heading_deg"], 0.5, places=12)
        # -90 deg (the Euler angle's range, written by the flight simulation) is 270 deg: on its reference
        h = history(t, heading_deg=np.full(3, -90.0))
        self.assertAlmostEqual(tracking.tracking(h, 0.0)["whole"]["heading_max_deg"], 0.0, places=12)

    def test_a_moving_reference_is_followed_at_each_row(self):
        # an approach-like path at 10 ft/s North-East, the aircraft a constant (3, 4) ft behind it: 5 ft
        t = np.arange(100) * 0.05
        n, e = 10.0 * t, 10.0 * t
        h = history(t, ref_north_ft=n, ref_east_ft=e, north_ft=n - 3.0, east_ft=e - 4.0,
                    ref_altitude_ft=110 - 2.0 * t, altitude_ft=110 - 2.0 * t + 0.5)
        tr = tracking.tracking(h, 0.0)
        self.assertAlmostEqual(tr["whole"]["horiz_max_ft"], 5.0, places=12)
        self.assertAlmostEqual(tr["whole"]["horiz_rms_ft"], 5.0, places=12)
        self.assertAlmostEqual(tr["whole"]["height_max_ft"], 0.5, places=12)
        self.assertAlmostEqual(tr["whole"]["height_rms_ft"], 0.5, places=12)

    def test_the_window_leaves_out_the_start_and_the_last_row_is_the_last(self):
        # 8 ft off North for t < 1 s, then 1 ft off East, the last row 2 ft off East
        t = np.arange(61) * 0.05
        east = np.where(t < 1.0 - 1e-9, REF[1], REF[1] + 1.0)
        east[-1] = REF[1] + 2.0
        north = np.where(t < 1.0 - 1e-9, REF[0] + 8.0, REF[0])
        tr = tracking.tracking(history(t, north_ft=north, east_ft=east), 1.0)
        self.assertAlmostEqual(tr["whole"]["horiz_max_ft"], 8.0, places=12)
        self.assertAlmostEqual(tr["window"]["horiz_max_ft"], 2.0, places=12)
        # the window: 41 rows, 40 at 1 ft and one at 2 ft
        self.assertAlmostEqual(tr["window"]["horiz_rms_ft"], math.sqrt((40 * 1.0 + 4.0) / 41), places=12)
        self.assertAlmostEqual(tr["last"]["horiz_ft"], 2.0, places=12)
        with self.assertRaises(metrics.MetricError):
            tracking.tracking(history(t), 5.0)


class NoReference(unittest.TestCase):
    def test_a_history_without_the_reference_columns_gives_none_and_the_report_says_so(self):
        with tempfile.TemporaryDirectory() as d:
            p = os.path.join(d, "history.csv")
            with open(p, "w") as f:  # the columns of a history written before the reference
                f.write(",".join(COLUMNS + ["hub_north_ft", "hub_east_ft", "hub_altitude_ft"]) + "\n")
                for i in range(3):
                    f.write(",".join(str(i * 0.05) if c == "time_s" else "1.5" for c in COLUMNS + ["hub"] * 3) + "\n")
            old = metrics.read_history(p)
        self.assertFalse(tracking.has_reference(old))
        self.assertIsNone(tracking.tracking(old, 0.05))
        t = np.arange(3) * 0.05
        new = tracking.tracking(history(t, north_ft=np.full(3, REF[0] + 1.25)), 0.05)
        lines = tracking.report_section({"one-way": None, "two-way": new}, 0.05)
        self.assertEqual(lines[0], "## Holding the reference")
        rows = [l for l in lines if l.startswith("| one-way")]
        self.assertEqual(len(rows), 1)
        self.assertIn("no reference columns", rows[0])
        two = [l.split("|")[1:-1] for l in lines if l.startswith("| two-way")]
        self.assertEqual([r[1].strip() for r in two], ["whole run", "from 0.05 s", "last row"])
        self.assertEqual([r[2].strip() for r in two], ["1.250", "1.250", "1.250"])


if __name__ == "__main__":
    unittest.main()

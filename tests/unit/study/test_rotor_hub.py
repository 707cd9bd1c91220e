"""Where the study's flow figures draw the rotor disk (tools/runner/study_plots.py
rotor_hub_m, used by the hangar figure and by ship_flow.hub_on_plane): at the
history's main-rotor hub columns, interpolated in time, and at the CG in a
history written before those columns existed. Run:
python3 -m unittest discover -s tests/unit/study"""
import os
import sys
import unittest

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "..", "tools", "runner"))
import study_plots  # noqa: E402

FT = 0.3048


def history(with_hub=True):
    t = np.array([0.0, 1.0, 2.0])
    h = {"time_s": t, "north_ft": 10.0 * t, "east_ft": -5.0 * t, "altitude_ft": 100.0 + 0.0 * t}
    if with_hub:
        h.update({"hub_north_ft": 10.0 * t + 1.4, "hub_east_ft": -5.0 * t - 0.2, "hub_altitude_ft": 105.6 - t})
    return h


class RotorHub(unittest.TestCase):
    def test_hub_columns_when_present(self):
        np.testing.assert_allclose(study_plots.rotor_hub_m(history(), 1.5),
                                   np.array([16.4, -7.7, 104.1]) * FT, rtol=0, atol=1e-12)

    def test_cg_columns_in_an_older_history(self):
        np.testing.assert_allclose(study_plots.rotor_hub_m(history(with_hub=False), 1.5),
                                   np.array([15.0, -7.5, 100.0]) * FT, rtol=0, atol=1e-12)


if __name__ == "__main__":
    unittest.main()

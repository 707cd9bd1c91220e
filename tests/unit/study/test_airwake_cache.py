"""The one-way database's cache key (tools/runner/airwake_cache.py): what the
rotor-free CFD run reads changes it, what only the flight simulation reads
does not. Run: python3 -m unittest discover -s tests/unit/study"""
import os
import sys
import tempfile
import unittest
from pathlib import Path

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "..", "tools", "runner"))
import airwake_cache  # noqa: E402


def ship_case(wind_over_deck_rad=0.5236):
    return {"cfd.cfl": 1.8, "cfd.geometry.file": "ship.geo", "wind.speed": 15.433, "atmosphere.density": 1.225,
            "ship": None, "ship.heading": 4.7124, "ship.wind_over_deck": wind_over_deck_rad,
            "coupling.duration": 24.0, "coupling.trim_time": 20.0, "coupling.mode": "two-way",
            "flightsim.gross_weight": 7257.5, "case.name": "approach"}


class AirwakeCacheKey(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = Path(self.tmp.name)
        (self.dir / "ship.geo").write_text("Box(1) = {0, 0, 0, 10, 10, 10};\n")

    def tearDown(self):
        self.tmp.cleanup()

    def key(self, values):
        return airwake_cache.cache_key(values, self.dir)

    def test_wind_over_deck_sign_gives_another_airwake(self):
        # Green 30 and Red 30 differ only in ship.wind_over_deck: two airwakes.
        self.assertNotEqual(self.key(ship_case(0.5236)), self.key(ship_case(-0.5236)))

    def test_geometry_content_changes_the_key(self):
        before = self.key(ship_case())
        (self.dir / "ship.geo").write_text("Box(1) = {0, 0, 0, 10, 10, 12};\n")
        self.assertNotEqual(before, self.key(ship_case()))

    def test_flight_keys_and_mode_share_the_airwake(self):
        other = ship_case() | {"flightsim.gross_weight": 8000.0, "coupling.mode": "one-way", "case.name": "b"}
        self.assertEqual(self.key(ship_case()), self.key(other))

    def test_cfd_wind_and_times_change_the_key(self):
        base = self.key(ship_case())
        for k, v in (("cfd.cfl", 0.9), ("wind.speed", 10.0), ("atmosphere.density", 1.0),
                     ("coupling.duration", 20.0), ("coupling.trim_time", 2.0)):
            self.assertNotEqual(base, self.key(ship_case() | {k: v}), k)

    def test_case_without_ship_or_geometry_keeps_its_key(self):
        # The hangar cases' keys are those of the sections alone (their cached airwakes stay valid).
        values = {"cfd.cfl": 0.9, "wind.speed": 8.2311, "coupling.duration": 5.0, "coupling.trim_time": 2.0}
        import hashlib
        import json
        expected = json.dumps({"cfd.cfl": 0.9, "wind.speed": 8.2311, "duration": 5.0, "trim_time": 2.0},
                              sort_keys=True)
        self.assertEqual(self.key(values), hashlib.sha256(expected.encode()).hexdigest()[:16])

    def test_missing_geometry_file_is_an_error_naming_it(self):
        values = ship_case() | {"cfd.geometry.file": "absent.step"}
        with self.assertRaises(FileNotFoundError) as e:
            self.key(values)
        self.assertIn("absent.step", str(e.exception))


if __name__ == "__main__":
    unittest.main()

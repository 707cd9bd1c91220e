"""The ship study's vertical-velocity figure (tools/runner/ship_flow.py) on
synthetic slices with a known field: the lattice and the along-track
coordinate are recovered from the points, the CSV behind the figure carries
the field drawn at the chosen times, points inside the ship stay empty, and
the rotor hub is projected onto the plane. Run:
python3 -m unittest discover -s tests/unit/study"""
import csv
import math
import os
import sys
import tempfile
import unittest
from pathlib import Path

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "..", "tools", "runner"))
import ship_flow  # noqa: E402

# A vertical plane along a 45 deg track (North-West to South-East), as the
# LHA cases' spot8_plane: origin, u_axis (141.4, -141.4, 0) m, v_axis (0, 0, -60) m.
ORIGIN = np.array([-115.2, 55.8, -0.5])
U_AXIS = np.array([141.4, -141.4, 0.0])
V_AXIS = np.array([0.0, 0.0, -60.0])
NU, NV = 21, 7


def lattice():
    pts = []
    for j in range(NV):
        for i in range(NU):
            pts.append(ORIGIN + U_AXIS * i / (NU - 1) + V_AXIS * j / (NV - 1))
    return np.array(pts)


def w_up(s, h, t):
    """The synthetic vertical velocity (up, m/s) at along-track s, height h, CFD time t."""
    return 0.01 * s - 0.05 * h + t


def write_slices(folder, times, name="spot8_plane", hole=None):
    folder.mkdir(parents=True, exist_ok=True)
    pts = lattice()
    length = np.linalg.norm(U_AXIS)
    for k, t in enumerate(times):
        with open(folder / f"{name}_{k:07d}.csv", "w") as f:
            f.write(f"# slice {name}, t = {t:g} s; Earth frame x North, y East, z down; SI\n")
            f.write("x_m,y_m,z_m,u_mps,v_mps,w_mps,p_Pa,rho_kgpm3,time_s\n")
            for n, p in enumerate(pts):
                s = (p - ORIGIN) @ U_AXIS / length
                w = -w_up(s, -p[2], t)
                vel = "nan,nan,nan" if hole is not None and n in hole else f"1,2,{w:.12g}"
                f.write(f"{p[0]:.12g},{p[1]:.12g},{p[2]:.12g},{vel},101325,1.225,{t:g}\n")


class Lattice(unittest.TestCase):
    def test_plane_axes_and_shape(self):
        origin, u, v, nu, nv = ship_flow.plane_lattice(lattice())
        np.testing.assert_allclose(origin, ORIGIN)
        np.testing.assert_allclose(u, U_AXIS / np.linalg.norm(U_AXIS), atol=1e-12)
        np.testing.assert_allclose(v, [0, 0, -1], atol=1e-12)
        self.assertEqual((nu, nv), (NU, NV))

    def test_not_a_lattice_is_refused(self):
        with self.assertRaises(ValueError):
            ship_flow.plane_lattice(lattice()[:-1])

    def test_hub_projection(self):
        # A hub 40 m along the track and 3 m off the plane, 20 m up.
        u = U_AXIS / np.linalg.norm(U_AXIS)
        n = np.cross(u, [0, 0, 1.0])
        hub = ORIGIN + 40.0 * u + 3.0 * n
        ft = 0.3048
        h = {"time_s": np.array([0.0, 10.0]), "north_ft": np.full(2, hub[0] / ft),
             "east_ft": np.full(2, hub[1] / ft), "altitude_ft": np.full(2, 20.0 / ft)}
        s, alt, off = ship_flow.hub_on_plane(h, 5.0, ORIGIN, u)
        self.assertAlmostEqual(s, 40.0, places=9)
        self.assertAlmostEqual(alt, 20.0, places=9)
        self.assertAlmostEqual(off, 3.0, places=9)

    def test_hub_columns_are_used_when_present(self):
        # The CG as above; the hub 1.7 m above it, 0.4 m further along the track and
        # 1 m further off the plane, moving along the track at 2 m/s.
        u = U_AXIS / np.linalg.norm(U_AXIS)
        n = np.cross(u, [0, 0, 1.0])
        ft = 0.3048
        t = np.array([0.0, 10.0])
        cg = ORIGIN + 40.0 * u + 3.0 * n
        hub = cg + 0.4 * u + 1.0 * n
        h = {"time_s": t, "north_ft": np.full(2, cg[0] / ft), "east_ft": np.full(2, cg[1] / ft),
             "altitude_ft": np.full(2, 20.0 / ft),
             "hub_north_ft": (hub[0] + 2.0 * t * u[0]) / ft, "hub_east_ft": (hub[1] + 2.0 * t * u[1]) / ft,
             "hub_altitude_ft": np.full(2, 21.7 / ft)}
        s, alt, off = ship_flow.hub_on_plane(h, 5.0, ORIGIN, u)
        self.assertAlmostEqual(s, 40.4 + 10.0, places=9)
        self.assertAlmostEqual(alt, 21.7, places=9)
        self.assertAlmostEqual(off, 4.0, places=9)
        # an older history (no hub columns, or only some of them): the CG's
        for drop in (("hub_north_ft", "hub_east_ft", "hub_altitude_ft"), ("hub_altitude_ft",)):
            old = {k: v for k, v in h.items() if k not in drop}
            s, alt, off = ship_flow.hub_on_plane(old, 5.0, ORIGIN, u)
            self.assertAlmostEqual(s, 40.0, places=9)
            self.assertAlmostEqual(alt, 20.0, places=9)
            self.assertAlmostEqual(off, 3.0, places=9)


class Figure(unittest.TestCase):
    def test_csv_carries_the_field_at_the_chosen_times(self):
        with tempfile.TemporaryDirectory() as d:
            d = Path(d)
            # Rotor-free slices every 1 s from CFD time 2 s (its coupled time 0),
            # two-way every 1 s from CFD time 1 s (its trim time); a second
            # slice in the same folder must not be mixed in.
            write_slices(d / "free", [2.0 + k for k in range(11)], hole={0, 1})
            write_slices(d / "free", [2.0 + k for k in range(11)], name="zz_plane")
            write_slices(d / "two", [1.0 + k for k in range(11)])
            png = ship_flow.vertical_velocity_figure(
                {"rotor-free": (d / "free", 2.0), "two-way": (d / "two", 1.0)}, 10.0, d, "synthetic",
                slice_name="spot8_plane")
            self.assertTrue(png.is_file() and png.stat().st_size > 0)
            with open(png.with_suffix(".csv")) as f:
                rows = list(csv.DictReader(f))
            times = sorted({float(r["coupled_time_s"]) for r in rows})
            self.assertEqual(times, [2.0, 4.0, 6.0, 8.0])  # the paper's 0.2-0.8 of the run
            self.assertEqual(len(rows), 2 * 4 * NU * NV)
            length = np.linalg.norm(U_AXIS)
            s_values = sorted({round(float(r["along_u_m"]), 2) for r in rows})
            self.assertAlmostEqual(s_values[0], 0.0)
            self.assertAlmostEqual(s_values[-1], round(length, 2), places=1)
            checked = 0
            for r in rows:
                t = float(r["coupled_time_s"])
                cfd_t = t + (2.0 if r["panel"] == "rotor-free" else 1.0)
                expect = w_up(float(r["along_u_m"]), float(r["height_m"]), cfd_t)
                if r["w_up_mps"] == "":
                    self.assertEqual(r["panel"], "rotor-free")
                    self.assertAlmostEqual(float(r["height_m"]), 0.5, places=3)  # the two hole points
                    continue
                self.assertTrue(math.isclose(float(r["w_up_mps"]), expect, rel_tol=2e-4, abs_tol=2e-4),
                                (r, expect))
                checked += 1
            self.assertEqual(checked, 2 * 4 * NU * NV - 4 * 2)

    def test_no_common_time_gives_no_figure(self):
        with tempfile.TemporaryDirectory() as d:
            d = Path(d)
            write_slices(d / "free", [2.0])
            write_slices(d / "two", [5.5])
            self.assertIsNone(ship_flow.vertical_velocity_figure(
                {"a": (d / "free", 2.0), "b": (d / "two", 1.0)}, 10.0, d, "x", slice_name="spot8_plane"))


if __name__ == "__main__":
    unittest.main()

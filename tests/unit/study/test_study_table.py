"""`tools/rotorship compare` (tools/runner/study_table.py): metrics.json
written and read back, the table's rows and columns, and the errors for a
folder that is not a study. Run: python3 -m unittest discover -s tests/unit/study"""
import json
import os
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "..", "tools", "runner"))
import study_table  # noqa: E402

RUNNER = Path(__file__).resolve().parents[3] / "tools" / "runner" / "rotorship.py"


def d_of(index):
    """Interaction differences whose four controls average to `index`."""
    return {"lat": index + 0.1, "lon": index - 0.1, "coll": index + 0.2, "ped": index - 0.2,
            "alt": 1.5, "roll": 2.5, "pitch": 0.5, "heading": 1.25, "index": index}


def write_study(folder, name, d, modes=("none", "one-way", "two-way"), failed=(), track=None, split=None):
    folder.mkdir(parents=True)
    results = {m: {"wall_s": 100.0 * (i + 1), "finished": "2026-12-17T09:00:00+00:00"} for i, m in enumerate(modes)}
    failures = {m: {"rc": 1, "log": str(folder / m / "run.log"), "error": "x"} for m in failed}
    activity = {m: {"lat": (0.5, 0.25)} for m in modes}
    text = study_table.metrics_json(name, folder / "case.yaml", "ab" * 32, 5.0, 2.0, results, failures, d,
                                    activity, track, split)
    (folder / study_table.METRICS_FILE).write_text(text)


class Table(unittest.TestCase):
    def test_one_row_per_study_in_the_order_given(self):
        with tempfile.TemporaryDirectory() as tmp:
            a, b = Path(tmp) / "a", Path(tmp) / "b"
            write_study(a, "hangar-100ft", d_of(0.2))
            write_study(b, "hangar-50ft", d_of(0.4))
            lines = study_table.table([b, a]).splitlines()
            self.assertEqual(lines[0].count("|"), 17)  # 16 columns
            rows = [l.split("|")[1:-1] for l in lines[2:4]]
            self.assertEqual([r[0].strip() for r in rows], ["hangar-50ft", "hangar-100ft"])
            self.assertEqual(rows[0][11].strip(), "0.4000")  # index_in
            self.assertEqual(rows[1][3].strip(), "0.3000")  # D_lat = 0.2 + 0.1
            self.assertEqual(rows[1][7].strip(), "1.5000")  # D_alt
            self.assertEqual(rows[0][12].strip(), "-")  # no interaction_split in these metrics
            self.assertEqual([r.strip() for r in rows[0][13:15]], ["200", "300"])  # one-way, two-way walls
            self.assertEqual(rows[0][15].strip(), "-")  # no tracking in these metrics

    def test_index_fluct_from_the_split_and_a_dash_for_older_files(self):
        with tempfile.TemporaryDirectory() as tmp:
            a, b = Path(tmp) / "a", Path(tmp) / "b"
            split = {k: (0.5, 0.25) for k in ("lat", "lon", "coll", "ped", "alt", "roll", "pitch", "heading")}
            split["index_fluct"] = 0.3125
            write_study(a, "ship", d_of(0.2), split=split)
            write_study(b, "older", d_of(0.2))
            self.assertEqual(study_table.read_study(a)["interaction_split"]["coll"], [0.5, 0.25])
            lines = study_table.table([a, b]).splitlines()
            self.assertEqual(lines[0].split("|")[13].strip(), "index_fluct (in)")
            self.assertEqual([l.split("|")[13].strip() for l in lines[2:4]], ["0.3125", "-"])

    def test_the_two_way_largest_horizontal_error_over_the_window_and_older_files_without_it(self):
        with tempfile.TemporaryDirectory() as tmp:
            a, b, c = Path(tmp) / "a", Path(tmp) / "b", Path(tmp) / "c"
            span = {"horiz_max_ft": 8.15, "horiz_rms_ft": 3.0, "height_max_ft": -1.0, "height_rms_ft": 0.5,
                    "heading_max_deg": 0.25}
            tr = {"whole": dict(span, horiz_max_ft=9.5), "window": span,
                  "last": {"horiz_ft": 1.0, "height_ft": 0.0, "heading_deg": 0.0}}
            write_study(a, "ship", d_of(0.2), track={"one-way": None, "two-way": tr})
            write_study(b, "older", d_of(0.2), track={"two-way": None})
            write_study(c, "oldest", d_of(0.2))
            doc = json.loads((c / study_table.METRICS_FILE).read_text())
            del doc["tracking"]  # a metrics.json written before the key existed
            (c / study_table.METRICS_FILE).write_text(json.dumps(doc))
            self.assertEqual(study_table.read_study(a)["tracking"]["two-way"]["last"]["horiz_ft"], 1.0)
            lines = study_table.table([a, b, c]).splitlines()
            self.assertTrue(lines[0].rstrip(" |").endswith("two-way max horiz err (ft)"))
            self.assertEqual([l.split("|")[-2].strip() for l in lines[2:5]], ["8.150", "-", "-"])

    def test_a_study_without_an_interaction_shows_dashes_and_its_failed_mode(self):
        with tempfile.TemporaryDirectory() as tmp:
            a = Path(tmp) / "a"
            write_study(a, "ship", None, modes=("none", "two-way"), failed=("one-way",))
            row = study_table.table([a]).splitlines()[2].split("|")[1:-1]
            self.assertEqual({c.strip() for c in row[3:12]}, {"-"})
            self.assertEqual(row[13].strip(), "failed")

    def test_a_folder_without_metrics_is_named_with_what_to_do(self):
        with tempfile.TemporaryDirectory() as tmp:
            with self.assertRaises(study_table.StudyTableError) as e:
                study_table.table([Path(tmp)])
            self.assertIn(f"{tmp}: no metrics.json", str(e.exception))
            self.assertIn("tools/rotorship study", str(e.exception))

    def test_a_broken_file_names_its_line(self):
        with tempfile.TemporaryDirectory() as tmp:
            p = Path(tmp) / study_table.METRICS_FILE
            p.write_text('{"format": "rotorship-study-metrics 1",\n "case": }\n')
            with self.assertRaises(study_table.StudyTableError) as e:
                study_table.read_study(tmp)
            self.assertIn("line 2", str(e.exception))
            p.write_text(json.dumps({"format": "something else"}))
            with self.assertRaises(study_table.StudyTableError) as e:
                study_table.read_study(tmp)
            self.assertIn("expected 'rotorship-study-metrics 1'", str(e.exception))

    def test_the_command_prints_the_table_and_writes_it_atomically(self):
        with tempfile.TemporaryDirectory() as tmp:
            a = Path(tmp) / "a"
            write_study(a, "hangar-100ft", d_of(0.2))
            out = Path(tmp) / "table.md"
            r = subprocess.run([sys.executable, str(RUNNER), "compare", str(a), "--out", str(out)],
                               capture_output=True, text=True)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertEqual(out.read_text(), r.stdout)
            self.assertIn("| hangar-100ft | 5 | 2 |", r.stdout)
            r = subprocess.run([sys.executable, str(RUNNER), "compare", str(Path(tmp) / "nothing")],
                               capture_output=True, text=True)
            self.assertEqual(r.returncode, 1)
            self.assertIn("rotorship: error:", r.stderr)
            self.assertIn("no metrics.json", r.stderr)


if __name__ == "__main__":
    unittest.main()

"""Several studies side by side: `tools/rotorship compare STUDY_DIR...`.

Each study folder holds metrics.json, written by `tools/rotorship study`
(study.py) beside report.md: the case, the coupled window, the two-way minus
one-way differences D (metrics.interaction) and the modes' wall times. The
table puts one study per row (its last column: the two-way run's largest
horizontal distance from the pilot's reference over the window, when
metrics.json has it), in the order given, so that the hangar's mesh
series, its two heights and the ship cases can be read against each other
(the paper's comparison, and issue 15's index_in table).
"""
import json
from pathlib import Path

METRICS_FILE = "metrics.json"
FORMAT = "rotorship-study-metrics 1"

# (key in metrics.interaction, column header): the four controls (in), then the states.
D_COLUMNS = [("lat", "D_lat (in)"), ("lon", "D_lon (in)"), ("coll", "D_coll (in)"), ("ped", "D_ped (in)"),
             ("alt", "D_alt (ft)"), ("roll", "D_roll (deg)"), ("pitch", "D_pitch (deg)"),
             ("heading", "D_heading (deg)"), ("index", "index_in (in)")]


class StudyTableError(Exception):
    """A study folder whose metrics cannot be read: the message names it and what is missing."""


def metrics_json(name, case_path, case_sha, duration, window_start, results, failures, d, activity, track=None,
                 split=None):
    """metrics.json's text. results: mode -> DONE marker (wall_s, finished);
    failures: mode -> {rc, log, error}; d: metrics.interaction or None;
    activity: mode -> metrics.control_activity (control -> (RMS rate, band power));
    track: mode -> tracking.tracking (None for a history without the reference
    columns; the key "tracking" is absent from older files); split:
    metrics.interaction_split or None (absent from older files)."""
    doc = {
        "format": FORMAT,
        "case": name,
        "case_file": str(case_path),
        "case_sha256": case_sha,
        "coupled_duration_s": duration,
        "window_start_s": window_start,
        "modes": {m: {"wall_s": r["wall_s"], "finished": r["finished"]} for m, r in results.items()},
        "failed": {m: {"rc": str(f["rc"]), "log": f["log"]} for m, f in failures.items()},
        "interaction": d,
        "activity": {m: {k: {"rate_rms_in_per_s": v[0], "band_power_in2_per_s2": v[1]} for k, v in a.items()}
                     for m, a in activity.items()},
        "tracking": track or {},
        "interaction_split": split,
    }
    return json.dumps(doc, indent=1, sort_keys=True) + "\n"


def read_study(folder):
    """The parsed metrics.json of one study folder."""
    path = Path(folder) / METRICS_FILE
    if not path.exists():
        raise StudyTableError(f"{folder}: no {METRICS_FILE} (not a study folder, or a study written before "
                              f"{METRICS_FILE} existed: run `tools/rotorship study CASE --out {folder}` again; "
                              "its finished modes are reused, only the report is made afresh)")
    try:
        doc = json.loads(path.read_text())
    except json.JSONDecodeError as e:
        raise StudyTableError(f"{path}: line {e.lineno}: not JSON ({e.msg})") from None
    if doc.get("format") != FORMAT:
        raise StudyTableError(f"{path}: format {doc.get('format')!r}, expected {FORMAT!r}")
    return doc


def _cell(x, digits=4):
    return "-" if x is None else f"{x:.{digits}f}"


def _wall(doc, mode):
    m = doc["modes"].get(mode)
    if m is not None:
        return f"{m['wall_s']:.0f}"
    return "failed" if mode in doc["failed"] else "-"


def _two_way_horiz(doc):
    """The two-way run's largest horizontal distance from the pilot's reference
    over the window (tracking.py), or '-' (a metrics.json from before it, or a
    history without the reference columns)."""
    tr = (doc.get("tracking") or {}).get("two-way")
    return _cell(tr["window"]["horiz_max_ft"], 3) if tr else "-"


def _index_fluct(doc):
    """index_fluct_in (metrics.interaction_split), or '-' (a metrics.json from before it)."""
    split = doc.get("interaction_split")
    return _cell(split["index_fluct"]) if split else "-"


def table(folders):
    """The markdown table of the studies in `folders`, one row each; a study
    without both coupled modes has '-' in its D columns."""
    docs = [(Path(f), read_study(f)) for f in folders]
    head = (["case", "coupled (s)", "window from (s)"] + [h for _, h in D_COLUMNS] + ["index_fluct (in)"] +
            ["one-way wall (s)", "two-way wall (s)", "two-way max horiz err (ft)"])
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for _, doc in docs:
        d = doc["interaction"] or {}
        row = ([doc["case"], f"{doc['coupled_duration_s']:g}", f"{doc['window_start_s']:g}"] +
               [_cell(d.get(k)) for k, _ in D_COLUMNS] + [_index_fluct(doc)] + [_wall(doc, "one-way"), _wall(doc, "two-way"), _two_way_horiz(doc)])
        lines.append("| " + " | ".join(row) + " |")
    lines.append("")
    lines += [f"- {doc['case']}: `{folder}` (case file `{doc['case_file']}`, SHA-256 {doc['case_sha256'][:16]})"
              for folder, doc in docs]
    return "\n".join(lines) + "\n"

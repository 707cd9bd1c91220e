"""tools/rotorship study: the paper's comparison as one command.

The coupling modes (none, one-way, two-way) of one case, each in its own
subfolder of one study folder, on the case's cached mesh (.cache/mesh, so
the rotor-free database run and the two-way run use the same tetrahedra),
then the overlay figures (study_plots.py), the interaction metrics
(metrics.py), how well each mode held the pilot's reference (tracking.py),
both also as metrics.json for `tools/rotorship compare`,
study_table.py) and report.md, whose last line is also the command's:
    study case=NAME d_lat_in=... d_lon_in=... d_coll_in=... d_ped_in=... d_alt_ft=... index_in=...

Each mode runs as `rotorship.py run CASE --mode M --out STUDY/M` in a child
process (its output tee'd to STUDY/M/run.log), so a failed mode cannot take
the others down. A mode that finished writes STUDY/M/DONE.json atomically
(case SHA-256, mode, duration, wall time); a re-run of the study reuses every
mode whose marker matches the case file's current hash, mode and duration,
and runs the rest afresh, so adding a mode costs only that mode. A two-way
mode that stopped (failed, killed, out of time) with checkpoints both programs
share is resumed from the latest (`run --restart`, restart.py) instead.
"""
import datetime
import hashlib
import json
import shutil
import subprocess
import sys
import time
from pathlib import Path

import child_signals
from atomic_file import write_atomic
import metrics
import restart
import ship_flow
import study_plots
import study_table
import tracking

MODES = ("none", "one-way", "two-way")
MARKER = "DONE.json"
SKIP_S = 2.0  # the initial transient the paper mentions: the metrics start after it


def skip_seconds(duration):
    """The metrics' window starts after SKIP_S; a run shorter than SKIP_S + 1 s
    (the tests' tiny case) skips its first half instead, so the window is
    never empty."""
    return SKIP_S if duration >= SKIP_S + 1.0 - 1e-9 else duration / 2.0


def case_sha256(case_path):
    return hashlib.sha256(Path(case_path).read_bytes()).hexdigest()


def marker_matches(mode_dir, sha, mode, duration):
    """The mode's DONE.json if it is of this case, mode and duration (else
    None: the mode is run again)."""
    try:
        m = json.loads((mode_dir / MARKER).read_text())
        ok = (m.get("case_sha256") == sha and m.get("mode") == mode and
              abs(float(m.get("duration_s", -1)) - duration) < 1e-9 and
              isinstance(m.get("wall_s"), (int, float)) and isinstance(m.get("finished"), str) and
              (mode_dir / "history.csv").exists())
    except (OSError, ValueError, TypeError, AttributeError):
        return None
    return m if ok else None


def parse_modes(text):
    modes = [m.strip() for m in text.split(",") if m.strip()]
    bad = [m for m in modes if m not in MODES]
    if bad or not modes:
        raise ValueError(f"--modes '{text}': expected a comma-separated list of {', '.join(MODES)}")
    return [m for m in MODES if m in modes]  # the paper's order


def run_mode(runner, case_path, mode, mode_dir, ranks):
    """The child run; returns (exit code, wall s). Its output goes to the
    terminal and to mode_dir/run.log."""
    point = None
    if mode == "two-way" and mode_dir.exists():
        try:
            point = restart.find_resume_point(case_path, mode_dir)
        except restart.RestartError as e:
            print(f"rotorship: study: {mode_dir} cannot be resumed ({e}); running it afresh", file=sys.stderr)
    if point:
        print(f"rotorship: study: resuming {mode_dir} from coupling step {point.step}", file=sys.stderr)
        cmd = [sys.executable, str(runner), "run", str(case_path), "--restart", str(mode_dir), "--ranks", str(ranks)]
    else:
        if mode_dir.exists():
            shutil.rmtree(mode_dir)  # a failed or stale attempt: start clean
        mode_dir.mkdir(parents=True)
        cmd = [sys.executable, str(runner), "run", str(case_path), "--mode", mode, "--out", str(mode_dir),
               "--ranks", str(ranks)]
    t0 = time.time()
    with open(mode_dir / "run.log", "a" if point else "w") as log:
        log.write("$ " + " ".join(cmd) + "\n")
        p = child_signals.track(subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                                                 bufsize=1))
        for line in p.stdout:
            sys.stderr.write(line)
            log.write(line)
            log.flush()
        rc = p.wait()
    return rc, time.time() - t0


def last_error(log_path):
    try:
        lines = [l for l in Path(log_path).read_text(errors="replace").splitlines() if "error" in l.lower()]
    except OSError:
        return ""
    return lines[-1].strip() if lines else ""


class FlowPlane:
    """What the flow figure draws: the case's first cfd.output.slices entry
    (slice_name, None when it has none), as the vertical-velocity contours of
    the paper's Fig. 22 for a ship case (one with a `ship` section), else as
    the velocity vectors of Figs 11 and 16."""

    def __init__(self, ship=False, slice_name=None):
        self.ship, self.slice_name = ship, slice_name

    @staticmethod
    def of_case(case):
        """From the parsed case (case_values.Case)."""
        slices = case.items("cfd.output.slices")
        return FlowPlane(ship=bool(case.section("ship")), slice_name=slices[0].value("name") if slices else None)


def flow_figure(plane, slices, duration, out, name, rotor):
    if plane.ship:
        return ship_flow.vertical_velocity_figure(slices, duration, out, name, rotor, plane.slice_name)
    return study_plots.flow_figure(slices, duration, out, name, rotor, slice_name=plane.slice_name)


def run_study(case_path, name, modes, out, ranks, runner, airwake_dir, coupling_duration, trim_time, db_start,
              plane=None):
    """name: case.name; airwake_dir: the rotor-free run's folder (its slices);
    trim_time: the two-way run's CFD time at coupled time 0; db_start: the
    rotor-free run's (coupling.trim_time with cfd.airwake_database.after_trim,
    else 0). Times in s, from the parsed case (case_values.py). plane: a
    FlowPlane (default: the vector figure of every slice file)."""
    plane = plane or FlowPlane()
    sha = case_sha256(case_path)
    out.mkdir(parents=True, exist_ok=True)
    shutil.copy(case_path, out / "case.yaml")
    results, failures = {}, {}
    for i, mode in enumerate(modes, 1):
        mode_dir = out / mode
        if child_signals.stop_requested():
            failures[mode] = {"rc": "not run", "log": "-",
                              "error": f"the study was stopped (signal {child_signals.stop_requested()})"}
            continue
        done = marker_matches(mode_dir, sha, mode, coupling_duration)
        if done:
            print(f"rotorship: study {name}: mode {mode} ({i}/{len(modes)}) reused from {mode_dir} "
                  f"(same case and duration, {done['wall_s']:.0f} s of wall time then)", file=sys.stderr)
            results[mode] = done
            continue
        print(f"rotorship: study {name}: mode {mode} ({i}/{len(modes)}) running in {mode_dir}", file=sys.stderr)
        rc, wall = run_mode(runner, case_path, mode, mode_dir, ranks)
        if rc != 0 or not (mode_dir / "history.csv").exists():
            failures[mode] = {"rc": rc, "log": str(mode_dir / "run.log"), "error": last_error(mode_dir / "run.log")}
            print(f"rotorship: study {name}: mode {mode} FAILED (exit {rc}); log: {mode_dir / 'run.log'}",
                  file=sys.stderr)
            continue
        marker = {"case_sha256": sha, "mode": mode, "duration_s": coupling_duration, "wall_s": wall,
                  "finished": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds")}
        write_atomic(mode_dir / MARKER, json.dumps(marker, indent=1) + "\n")
        results[mode] = marker

    columns = list(dict.fromkeys(metrics.HISTORY_COLUMNS + study_plots.HISTORY_COLUMNS))
    histories = {m: metrics.read_history(out / m / "history.csv", columns) for m in results}
    figures = study_plots.history_figures(histories, out, name)
    slices = {}
    if "one-way" in results and airwake_dir is not None and (airwake_dir / "slices").is_dir():
        slices["rotor-free airwake (one-way)"] = (airwake_dir / "slices", db_start)
    if "two-way" in results and (out / "two-way" / "cfd" / "slices").is_dir():
        slices["two-way"] = (out / "two-way" / "cfd" / "slices", trim_time)
    rotor = {"rotor-free airwake (one-way)": histories.get("one-way"), "two-way": histories.get("two-way")}
    flow = flow_figure(plane, slices, coupling_duration, out, name, rotor) if len(slices) == 2 else None
    if flow:
        figures.append(flow)

    d = split = None
    skip = skip_seconds(coupling_duration)
    try:
        track = {m: tracking.tracking(h, skip) for m, h in histories.items()}
    except metrics.MetricError:
        track = {}  # no row in the window: the activity below says so
    try:
        activity = {m: metrics.control_activity(h, skip) for m, h in histories.items()}
        if "one-way" in histories and "two-way" in histories:
            d = metrics.interaction(histories["two-way"], histories["one-way"], skip)
            split = metrics.interaction_split(histories["two-way"], histories["one-way"], skip)
    except metrics.MetricError as e:
        # A window too short for the metrics (or a history they cannot read):
        # the figures and the modes' results stay; the report says why.
        activity, d, split = {}, None, None
        metric_error = f"no metrics over the coupled window from {skip:g} s: {e}"
    else:
        metric_error = None
    report = report_text(name, case_path, out, modes, results, failures, d, activity, figures, flow,
                         coupling_duration, skip, metric_error, track, split)
    write_atomic(out / study_table.METRICS_FILE,
                 study_table.metrics_json(name, case_path, case_sha256(case_path), coupling_duration, skip,
                                          results, failures, d, activity, track, split))
    write_atomic(out / "report.md", report)
    print(f"rotorship: study report: {out / 'report.md'}", file=sys.stderr)
    for f in figures:
        print(f"  {f}", file=sys.stderr)
    for mode, f in failures.items():
        print(f"rotorship: error: study {name}: mode {mode} failed (exit {f['rc']}); log: {f['log']}"
              + (f"; {f['error']}" if f["error"] else ""), file=sys.stderr)
    if metric_error:
        print(f"rotorship: error: study {name}: {metric_error}", file=sys.stderr)
    if d is not None:
        print(metrics.summary_line(name, d))
    return 0 if not failures and not metric_error else 1


def split_section(split):
    """The D table split into a steady offset and a part that changes in time (metrics.interaction_split)."""
    keys = [k for k, _ in metrics.CONTROLS + metrics.STATES]
    return ["Each D split into the mean of the difference (a steady offset: another trim) and its standard "
            "deviation (the part that changes in time), D^2 = mean^2 + std^2; index_fluct_in is the mean of the "
            "four controls' std.", "",
            "| | " + " | ".join(keys) + " | index_fluct_in |", "|---" * (len(keys) + 2) + "|",
            "| mean | " + " | ".join(f"{split[k][0]:+.4f}" for k in keys) + " | |",
            "| std | " + " | ".join(f"{split[k][1]:.4f}" for k in keys) + f" | {split['index_fluct']:.4f} |", ""]


def report_text(name, case_path, out, modes, results, failures, d, activity, figures, flow, duration, skip,
                metric_error=None, track=None, split=None):
    L = [f"# Study: {name}", "",
         f"Case file `{case_path}` (SHA-256 {case_sha256(case_path)[:16]}), coupled duration {duration:g} s; "
         f"study folder `{out}`.", "",
         "| mode | status | wall time (s) |", "|---|---|---|"]
    for m in modes:
        if m in results:
            L.append(f"| {m} | done {results[m]['finished']} | {results[m]['wall_s']:.0f} |")
        else:
            f = failures.get(m, {})
            L.append(f"| {m} | FAILED (exit {f.get('rc')}), log `{f.get('log')}` | - |")
    L += ["", f"Metrics over the coupled window from {skip:g} s to the end (metrics.py states the definitions).", ""]
    if d is not None:
        L += ["## Two-way minus one-way (RMS over the window)", "",
              "| D_lat (in) | D_lon (in) | D_coll (in) | D_ped (in) | D_alt (ft) | D_roll (deg) | D_pitch (deg) "
              "| D_heading (deg) | index_in (in) |", "|---|---|---|---|---|---|---|---|---|",
              f"| {d['lat']:.4f} | {d['lon']:.4f} | {d['coll']:.4f} | {d['ped']:.4f} | {d['alt']:.4f} "
              f"| {d['roll']:.4f} | {d['pitch']:.4f} | {d['heading']:.4f} | {d['index']:.4f} |", ""]
        if split is not None:
            L += split_section(split)
    elif metric_error:
        L += [f"No interaction metric: {metric_error}.", ""]
    else:
        L += ["No interaction metric: it needs both the one-way and the two-way mode.", ""]
    if activity:
        L += ["## Control activity per mode", "",
              "RMS of the control rate (in/s) / its power in 0.2-2 Hz ((in/s)^2: the part of the rate's "
              "variance in Lee & Horn's pilot-workload band, one-sided periodogram normalised by Parseval).", "",
              "| mode | lateral | longitudinal | collective | pedals |", "|---|---|---|---|---|"]
        for m, a in activity.items():
            L.append(f"| {m} | " + " | ".join(f"{a[k][0]:.4f} / {a[k][1]:.5f}" for k, _ in metrics.CONTROLS) + " |")
        L.append("")
    if track:
        L += tracking.report_section(track, skip)
    L += ["## Figures (PNG; the data behind each beside it as CSV)", ""]
    for f in figures:
        L.append(f"- `{Path(f).name}` (`{Path(f).with_suffix('.csv').name}`)")
    if flow is None:
        L.append("- no flow figure: it needs the rotor-free run's and the two-way run's plane slices")
    for m, f in failures.items():
        L += ["", f"Mode {m} failed (exit {f['rc']}); log: `{f['log']}`" + (f": {f['error']}" if f["error"] else "")]
    if d is not None:
        L += ["", metrics.summary_line(name, d)]
    return "\n".join(L) + "\n"

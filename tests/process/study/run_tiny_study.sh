#!/usr/bin/env bash
# tools/rotorship study end to end on cases/hangar-coupled/tiny.yaml with the
# built programs (ROTORSHIP_NO_BUILD=1):
#  1. a mode that fails (one-way, on a copy naming a database that does not
#     exist) leaves the other mode's results and a message naming the mode and
#     its log; the command exits non-zero;
#  2. none + two-way, then all three: the second run reuses the two finished
#     modes (their DONE.json markers) and runs one-way only;
#  3. every figure and its CSV exist and parse, report.md and the command's
#     last line have the exact `study case=...` format, and agree.
#   run_tiny_study.sh SOURCE_DIR BUILD_DIR WORK_DIR
set -euo pipefail
top=$1 build=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
export ROTORSHIP_NO_BUILD=1 ROTORSHIP_BUILD_DIR=$build
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
case=$top/cases/hangar-coupled/tiny.yaml
study() { "$top/tools/rotorship" study "$@"; }

# 1. A failing mode.
sed 's|^  peer_timeout: 60 s|  peer_timeout: 60 s\n  airwake_database: no-such-database.rsaw|' "$case" > "$work/broken.yaml"
grep -q "no-such-database" "$work/broken.yaml"
rc=0
study "$work/broken.yaml" --modes none,one-way --out "$work/broken" --ranks 2 >"$work/broken.out" 2>"$work/broken.err" || rc=$?
[ "$rc" != 0 ] || { echo "FAIL: a study with a failed mode exited 0"; exit 1; }
grep -q "error: study hangar-tiny-study: mode one-way failed (exit 1); log: $work/broken/one-way/run.log" "$work/broken.err" \
  || { echo "FAIL: no message naming the failed mode and its log"; tail -20 "$work/broken.err"; exit 1; }
grep -q "no-such-database.rsaw" "$work/broken/one-way/run.log" || { echo "FAIL: the mode's log lacks its error"; exit 1; }
for f in none/DONE.json none/history.csv position.png position.csv report.md; do
  [ -s "$work/broken/$f" ] || { echo "FAIL: the failed study lost $f"; exit 1; }
done
[ ! -e "$work/broken/one-way/DONE.json" ] || { echo "FAIL: a failed mode has a DONE marker"; exit 1; }
grep -q "| one-way | FAILED (exit 1), log \`$work/broken/one-way/run.log\`" "$work/broken/report.md" \
  || { echo "FAIL: report.md does not list the failed mode"; cat "$work/broken/report.md"; exit 1; }
echo "ok: a failed mode is reported with its log, the other mode's results are kept"

# 2. Two modes, then the third added.
study "$case" --modes none,two-way --out "$work/study" --ranks 2 >"$work/a.out" 2>"$work/a.err" \
  || { tail -40 "$work/a.err"; echo "FAIL: study none,two-way"; exit 1; }
grep -Eq "rotorship: \[two-way\] +cfd (spin-up|coupled) .* sub-steps/s +ETA" "$work/a.err" || { echo "FAIL: no progress line of the two-way run"; exit 1; }
t0=$(date +%s)
study "$case" --out "$work/study" --ranks 2 >"$work/b.out" 2>"$work/b.err" \
  || { tail -40 "$work/b.err"; echo "FAIL: study (all modes)"; exit 1; }
for m in none two-way; do
  grep -q "mode $m ([0-9]/3) reused" "$work/b.err" || { echo "FAIL: mode $m was not reused"; exit 1; }
done
grep -q "mode one-way (2/3) running" "$work/b.err" || { echo "FAIL: mode one-way did not run"; exit 1; }
echo "ok: adding a mode reuses the finished ones ($(( $(date +%s) - t0 )) s for the added one-way mode)"

# 3. The products.
/usr/bin/python3 - "$work/study" "$work/b.out" <<'PY'
import csv, math, re, sys
from pathlib import Path
study, out = Path(sys.argv[1]), Path(sys.argv[2])
last = out.read_text().strip().splitlines()[-1]
pat = (r"study case=hangar-tiny-study d_lat_in=(\S+) d_lon_in=(\S+) d_coll_in=(\S+) d_ped_in=(\S+) "
       r"d_alt_ft=(\S+) index_in=(\S+)")
m = re.fullmatch(pat, last)
assert m, f"last line not in the study format: {last!r}"
v = [float(x) for x in m.groups()]
assert all(math.isfinite(x) and x >= 0 for x in v), v
assert abs(v[5] - sum(v[:4]) / 4) < 1e-3, f"index_in {v[5]} is not the mean of the four D_c {v[:4]}"
report = (study / "report.md").read_text().strip().splitlines()
assert report[-1] == last, f"report.md's last line {report[-1]!r} differs from the command's {last!r}"
figures = {"position": 3, "attitude": 3, "cyclic": 2, "collective_pedals": 2}
for stem, ncol in figures.items():
    assert (study / f"{stem}.png").stat().st_size > 1000, stem
    rows = list(csv.reader(open(study / f"{stem}.csv")))
    assert len(rows[0]) == 2 + ncol, (stem, rows[0])
    modes = {r[0] for r in rows[1:]}
    assert modes == {"none", "one-way", "two-way"}, (stem, modes)
    for r in rows[1:]:
        [float(x) for x in r[1:]]
assert (study / "flow.png").stat().st_size > 1000
rows = list(csv.reader(open(study / "flow.csv")))
assert rows[0] == ["panel", "coupled_time_s", "east_m", "height_m", "v_east_mps", "w_up_mps"], rows[0]
panels = {r[0] for r in rows[1:]}
times = sorted({float(r[1]) for r in rows[1:]})
assert len(panels) == 2 and len(times) == 4, (panels, times)
speeds = [math.hypot(float(r[4]), float(r[5])) for r in rows[1:] if r[4] != "nan"]
assert speeds and max(speeds) > 1.0, "the flow figure shows no wind"
print(f"ok: {last}")
print(f"ok: figures {', '.join(figures)} and flow ({len(times)} times: {times}), each with its CSV")
PY

# 4. metrics.json and `tools/rotorship compare` agree with the report's last line.
"$top/tools/rotorship" compare "$work/study" "$work/broken" --out "$work/table.md" >"$work/compare.out" \
  || { echo "FAIL: tools/rotorship compare"; exit 1; }
/usr/bin/python3 - "$work/table.md" "$work/b.out" <<'PY'
import re, sys
table, last = open(sys.argv[1]).read().splitlines(), open(sys.argv[2]).read().strip().splitlines()[-1]
index = re.search(r"index_in=(\S+)$", last).group(1)
head = [c.strip() for c in table[0].split("|")[1:-1]]
col = {name: head.index(name) for name in ("case", "index_in (in)", "index_fluct (in)", "one-way wall (s)")}
rows = [[c.strip() for c in l.split("|")[1:-1]] for l in table[2:4]]
assert rows[0][col["case"]] == "hangar-tiny-study" and rows[0][col["index_in (in)"]] == index, (rows[0], index)
assert rows[1][col["one-way wall (s)"]] == "failed" and rows[1][col["index_in (in)"]] == "-", rows[1]
print(f"ok: tools/rotorship compare: index_in {index} as the report's, the failed study's one-way shown failed")
import json, pathlib
split = json.loads((pathlib.Path(sys.argv[1]).parent / "study" / "metrics.json").read_text())["interaction_split"]
fluct = sum(split[k][1] for k in ("lat", "lon", "coll", "ped")) / 4
assert abs(split["index_fluct"] - fluct) < 1e-12 and rows[0][col["index_fluct (in)"]] == f"{fluct:.4f}", (rows[0], fluct)
print(f"ok: tools/rotorship compare: index_fluct {fluct:.4f} in as metrics.json's split")
PY

# 5. The pilot's reference: every mode's history.csv carries the case's hover point (flightsim.initial), and
#    report.md's "Holding the reference", metrics.json and compare's last column agree with the history.
/usr/bin/python3 - "$work/study" "$work/table.md" <<'PY'
import csv, json, math, sys
from pathlib import Path
study, table = Path(sys.argv[1]), open(sys.argv[2]).read().splitlines()
doc = json.loads((study / "metrics.json").read_text())
skip = doc["window_start_s"]
report = (study / "report.md").read_text()
assert "## Holding the reference" in report, "report.md lacks the reference table"
for mode in ("none", "one-way", "two-way"):
    rows = list(csv.DictReader(open(study / mode / "history.csv")))
    ref = {(float(r["ref_north_ft"]), float(r["ref_east_ft"]), float(r["ref_altitude_ft"]),
            float(r["ref_heading_deg"])) for r in rows}
    assert ref == {(0.0, 100.0, 35.0, 270.0)}, (mode, ref)  # tiny.yaml's flightsim.initial
    horiz = [math.hypot(float(r["north_ft"]), float(r["east_ft"]) - 100.0) for r in rows]
    win = [h for r, h in zip(rows, horiz) if float(r["time_s"]) >= skip - 1e-6]
    tr = doc["tracking"][mode]
    assert abs(tr["whole"]["horiz_max_ft"] - max(horiz)) < 1e-9, (mode, tr["whole"], max(horiz))
    assert abs(tr["window"]["horiz_max_ft"] - max(win)) < 1e-9, (mode, tr["window"], max(win))
    assert abs(tr["last"]["height_ft"] - (float(rows[-1]["altitude_ft"]) - 35.0)) < 1e-9, (mode, tr["last"])
    line = [l for l in report.splitlines() if l.startswith(f"| {mode} | whole run |")]
    assert len(line) == 1 and f"| {max(horiz):.3f} |" in line[0], (mode, line)
    print(f"ok: {mode}: the reference is the hover point; largest horizontal error {max(horiz):.4f} ft")
cell = table[2].split("|")[-2].strip()
assert cell == f"{doc['tracking']['two-way']['window']['horiz_max_ft']:.3f}", (cell, table[2])
print(f"ok: tools/rotorship compare: two-way max horiz err {cell} ft as metrics.json's")
PY

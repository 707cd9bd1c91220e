#!/usr/bin/env bash
# Checkpoints that must not be resumed from are refused, each with a message
# naming what does not match and a failure exit status (tests/expect_refused.sh).
# One uninterrupted run of the tiny two-way case (12 steps, checkpoints every 4:
# the flight simulation keeps steps 8 and 12, the CFD 4 and 8), then:
#   tools/rotorship run --restart with another case file (an edited copy),
#   with a step only one side has, with the two sides' checkpoints of
#   different runs; rotorship-flightsim resuming into a session of another
#   parent run; rotorship-cfd resuming with another case file, and from a
#   standalone checkpoint; a truncated flight-simulation checkpoint.
#   run_two_way_restart_refusals.sh SOURCE_DIR BUILD_DIR CASE CFD FLIGHTSIM SESSION
set -euo pipefail
top=$1 build=$2 tiny=$3 cfd=$4 fs=$5 session=$6
refused=$top/tests/expect_refused.sh
work=$(mktemp -d /tmp/rotorship-restart-refusals.XXXXXX)
trap 'rm -rf "$work"' EXIT
case_file=$work/restart.yaml
sed -e 's/^  duration: 0.05 s$/  duration: 0.12 s/' -e 's/^  peer_timeout: 20 s$/  peer_timeout: 20 s\n  checkpoint_interval: 4/' \
  "$tiny" >"$case_file"
sed 's/^case:$/case:  # edited/' "$case_file" >"$work/other.yaml"
export ROTORSHIP_NO_BUILD=1 BUILD_DIR=$build
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
rs() { "$top/tools/rotorship" "$@"; }
run=$work/run
rs run "$case_file" --ranks 1 --out "$run" >"$work/run.out" 2>&1 || { tail -n 30 "$work/run.out"; echo "FAIL: the run failed"; exit 1; }
ls "$run/checkpoints/flightsim" "$run/cfd/checkpoints"
id=$(sed -n 's/^run=//p' "$run/exchange/session")
fs8=$run/checkpoints/flightsim/step_000000008.ckpt
cfd8=$run/cfd/checkpoints/step_000000008
[ -f "$fs8" ] && [ -f "$cfd8/checkpoint.txt" ] || { echo "FAIL: no checkpoints of step 8 on both sides"; exit 1; }
hex='[0-9a-f]{16}'

echo "--- another case file"
"$refused" "cannot resume: .*was written for a case with hash $hex, $work/other.yaml has hash $hex \\(another case file, or it was edited" \
  "$top/tools/rotorship" run "$work/other.yaml" --restart "$run"

echo "--- a step only one side has"
cp -a "$run" "$work/one-side"
rm "$work/one-side/checkpoints/flightsim/step_000000008.ckpt"
rm -r "$work/one-side/cfd/checkpoints/step_000000004"
"$refused" "cannot resume: no step both sides have: the flight simulation has steps \\[12\\] .*, the CFD \\[8\\]" \
  "$top/tools/rotorship" run "$case_file" --restart "$work/one-side"

echo "--- the two sides' checkpoints of different runs"
cp -a "$run" "$work/two-runs"
sed -i 's/^run=.*/run=0123456789abcdef/' "$work/two-runs/cfd/checkpoints/step_000000008/checkpoint.txt"
rm -r "$work/two-runs/cfd/checkpoints/step_000000004"
"$refused" "cannot resume: step 8: the flight simulation's checkpoint .*step_000000008.ckpt is of run $id, the CFD's .*step_000000008 of run 0123456789abcdef: checkpoints of two different runs" \
  "$top/tools/rotorship" run "$case_file" --restart "$work/two-runs"

echo "--- rotorship-flightsim resuming into a session that continues another run"
"$session" create --dir "$work/ex1" --step 0.01 --case-file "$case_file" --parent fedcba9876543210 --restart-step 8 >/dev/null
"$refused" "session: continues run 'fedcba9876543210', but flightsim resumes from a checkpoint of run $id \\(create the session with --parent $id\\)" \
  "$fs" "$case_file" --mode two-way --exchange "$work/ex1" --out "$work/fs1" --no-plot --restart "$fs8"

echo "--- rotorship-cfd resuming with another case file"
"$session" create --dir "$work/ex2" --step 0.01 --case-file "$work/other.yaml" --parent "$id" --restart-step 8 >/dev/null
"$refused" "$cfd8 was written for a case with hash $hex, $work/other.yaml has hash $hex" \
  "$cfd" "$work/other.yaml" --exchange "$work/ex2" --out "$work/cfd2" --mesh-cache "$work/mesh" --restart "$cfd8"

echo "--- rotorship-cfd resuming a two-way run from a standalone checkpoint"
"$refused" "checkpoint.txt: missing: .*/cfd/checkpoint is not a complete checkpoint of a two-way run" \
  "$cfd" "$case_file" --exchange "$work/ex2" --out "$work/cfd3" --mesh-cache "$work/mesh" --restart "$run/cfd/checkpoint"

echo "--- a truncated flight-simulation checkpoint"
head -c 2000 "$fs8" >"$work/cut.ckpt"
"$refused" "cut.ckpt: truncated \\(no closing crc32 line\\)" \
  "$fs" "$case_file" --mode two-way --exchange "$work/ex3" --out "$work/fs3" --no-plot --restart "$work/cut.ckpt"
echo PASS

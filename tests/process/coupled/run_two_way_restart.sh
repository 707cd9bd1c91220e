#!/usr/bin/env bash
# Kill and resume a two-way run, with real processes through tools/rotorship:
# the tiny two-way case for 12 coupling steps, checkpoints every 4
# (coupling.checkpoint_interval). A reference run goes through uninterrupted
# on RANKS_REF CFD ranks (into REF_ROOT/RANKS_REF, once for every test that
# shares REF_ROOT: the ctest fixture runs `run_two_way_restart.sh reference`);
# a second run on RANKS_FIRST ranks has one side
# (KILL_SIDE: cfd or flightsim) sent SIGNAL (KILL, default, or TERM) once the
# exchange has passed step 5; `tools/rotorship run CASE --restart RUN_DIR
# --ranks RANKS_RESUME` resumes it. Checks: the stopped run fails and prints
# the one command that resumes; after SIGKILL the run resumes at step 4, the
# latest both sides had checkpointed; after SIGTERM both sides stop at the same
# later step, each with a checkpoint of it and the cause in its exit file, and
# the run resumes there; the resumed run completes; history.csv and
# cfd/probes.csv equal the reference's row for row (same times: no gap, no
# repeated row), and the final flight-simulation state and CFD flow equal it
# to TOLERANCE (relative; 0: bit for bit).
#   run_two_way_restart.sh SOURCE_DIR BUILD_DIR CASE REF_ROOT RANKS_REF RANKS_FIRST RANKS_RESUME KILL_SIDE TOLERANCE [SIGNAL]
#   run_two_way_restart.sh reference SOURCE_DIR BUILD_DIR CASE REF_ROOT RANKS...   (the reference runs alone)
set -euo pipefail
reference_only=0
if [ "$1" = reference ]; then reference_only=1; shift; fi
top=$1 build=$2 tiny=$3 ref_root=$4
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
work=$(mktemp -d /tmp/rotorship-restart.XXXXXX)
trap 'rm -rf "$work"' EXIT
case_file=$work/restart.yaml
sed -e 's/^  duration: 0.05 s$/  duration: 0.12 s/' -e 's/^  peer_timeout: 20 s$/  peer_timeout: 20 s\n  checkpoint_interval: 4/' \
  "$tiny" >"$case_file"
grep -q "checkpoint_interval: 4" "$case_file" && grep -q "duration: 0.12 s" "$case_file" \
  || { echo "FAIL: the tiny two-way case changed: cannot set its duration and checkpoint interval"; exit 1; }
export ROTORSHIP_NO_BUILD=1 BUILD_DIR=$build
rs() { "$top/tools/rotorship" "$@"; }

if [ "$reference_only" = 1 ]; then
  shift 4
  for n in "$@"; do
    echo "--- reference: uninterrupted, $n rank(s), into $ref_root/$n"
    rm -rf "${ref_root:?}/$n"
    mkdir -p "$ref_root"
    rs run "$case_file" --ranks "$n" --out "$ref_root/$n" >"$work/ref.out" 2>&1 \
      || { tail -n 30 "$work/ref.out"; echo "FAIL: the reference run failed"; exit 1; }
  done
  echo PASS
  exit 0
fi
ranks_ref=$5 ranks_first=$6 ranks_resume=$7 kill_side=$8 tol=$9 sig=${10:-KILL}
ref=$ref_root/$ranks_ref
[ -f "$ref/history.csv" ] && cmp -s "$ref/case.yaml" "$case_file" \
  || { echo "FAIL: no reference run of this case in $ref (the fixture: run_two_way_restart.sh reference ...)"; exit 1; }
echo "--- 1. reference: uninterrupted, $ranks_ref rank(s): $ref"

echo "--- 2. the same run, $ranks_first rank(s), $kill_side sent SIG$sig after step 5"
run_dir=$work/killed
rs run "$case_file" --ranks "$ranks_first" --out "$run_dir" >"$work/killed.out" 2>&1 &
runner=$!
killed=""
for _ in $(seq 1200); do
  flag=$run_dir/exchange/flightsim.flag
  if [ -f "$flag" ] && step=$(sed -n 's/.*step=\([0-9-]*\).*/\1/p' "$flag" 2>/dev/null) && [ -n "$step" ] && [ "$step" -ge 5 ]; then
    pid=$(sed -n 's/^pid=//p' "$run_dir/exchange/hello.$kill_side")
    kill -"$sig" "$pid" && killed="$pid at step $step"
    break
  fi
  kill -0 "$runner" 2>/dev/null || break
  sleep 0.05
done
rc=0
wait "$runner" || rc=$?
[ -n "$killed" ] || { tail -n 30 "$work/killed.out"; echo "FAIL: the run ended before step 5 could be reached and killed"; exit 1; }
echo "killed $kill_side pid $killed; tools/rotorship exit $rc"
grep -E "stopped|resume|cannot|exit" "$work/killed.out" | grep -v "^rotorship: \\$" | tail -n 6
[ "$rc" != 0 ] || { echo "FAIL: the killed run exited 0"; exit 1; }
hint=$(grep -A1 "resume it from coupling step" "$work/killed.out" | tail -n 1 | sed 's/^ *//')
[[ "$hint" == "tools/rotorship run $case_file --restart $run_dir"* ]] \
  || { tail -n 20 "$work/killed.out"; echo "FAIL: the runner did not print the command that resumes (got '$hint')"; exit 1; }
ls "$run_dir/checkpoints/flightsim" "$run_dir/cfd/checkpoints"
expect=4
if [ "$sig" = TERM ]; then
  # Both stopped at one step, each with its checkpoint, the cause in the exit files.
  for side in cfd flightsim; do echo "exit.$side: $(grep -E "^(status|step|reason)=" "$run_dir/exchange/exit.$side" | tr '\n' ' ')"; done
  grep -q "^status=signal" "$run_dir/exchange/exit.$kill_side" && grep -q "^reason=.*terminated by SIGTERM" "$run_dir/exchange/exit.$kill_side" \
    || { echo "FAIL: exit.$kill_side does not say it was stopped by SIGTERM"; exit 1; }
  expect=$(sed -n 's/^step=//p' "$run_dir/cfd/checkpoints"/step_*/checkpoint.txt | sort -n | tail -n 1)
  [ "$expect" -ge 5 ] && [ -f "$run_dir/checkpoints/flightsim/step_$(printf %09d "$expect").ckpt" ] \
    || { echo "FAIL: the two sides did not both checkpoint the step they stopped at (CFD's latest: $expect)"; exit 1; }
  grep -q "reason=stopped" "$run_dir/cfd/checkpoints/step_$(printf %09d "$expect")/checkpoint.txt" \
    || { echo "FAIL: the CFD's checkpoint of step $expect is not its stop checkpoint"; exit 1; }
  other=$([ "$kill_side" = cfd ] && echo flightsim || echo cfd)
  grep -q "^reason=.*stopped.*step $expect" "$run_dir/exchange/exit.$other" \
    || { echo "FAIL: exit.$other does not name the step $expect it stopped at"; exit 1; }
fi

echo "--- 3. resumed: tools/rotorship run CASE --restart RUN_DIR --ranks $ranks_resume"
rs run "$case_file" --restart "$run_dir" --ranks "$ranks_resume" >"$work/resumed.out" 2>&1 \
  || { tail -n 30 "$work/resumed.out"; echo "FAIL: the resumed run failed"; exit 1; }
grep "resuming run" "$work/resumed.out" | head -n 3
grep -q "resuming run [0-9a-f]* at coupling step $expect:" "$work/resumed.out" \
  || { echo "FAIL: the run did not resume at step $expect (the latest step both sides had)"; exit 1; }
grep -q "done: $((12 - expect)) coupling steps" "$run_dir/cfd.log" || { echo "FAIL: the resumed CFD did not do steps $expect-11"; exit 1; }
[ "$(grep -c "resumed run" "$run_dir/cfd.log")" = 1 ] || { echo "FAIL: cfd.log does not say once where it resumed"; exit 1; }
[ -d "$run_dir/exchange" ] && ls -d "$run_dir"/exchange.* >/dev/null \
  || { echo "FAIL: no fresh exchange with the old one kept"; exit 1; }
grep -q "^parent_run=[0-9a-f]\{16\}$" "$run_dir/exchange/session" && grep -q "^restart_step=$expect$" "$run_dir/exchange/session" \
  || { cat "$run_dir/exchange/session"; echo "FAIL: the new session does not name its parent run and step $expect"; exit 1; }

echo "--- 4. resumed against the reference (tolerance $tol)"
/usr/bin/python3 "$here/compare_runs.py" "$ref" "$run_dir" "$tol"
echo PASS

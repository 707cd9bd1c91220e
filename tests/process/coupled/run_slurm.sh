#!/usr/bin/env bash
# The tiny two-way case through `tools/rotorship run CASE --slurm` under a
# real single-node Slurm (local_slurm.sh: slurmctld, slurmd and munge as root
# in a temporary directory, stopped by their pids on exit). Checks: one job
# ran both programs and both exited 0 (the job's exit-status file and its
# log); the CFD completed every coupling step and the flight simulation took
# the last velocities; the history covers the run; the batch script and the
# scheduler's log are in the output folder, the exchange directory holds only
# protocol files. Exit 77 (ctest: skipped) where the daemons cannot run.
#   run_slurm.sh SOURCE_DIR BUILD_DIR CASE
set -euo pipefail
top=$1 build=$2 case_file=$3
work=$(mktemp -d /tmp/rotorship-slurm.XXXXXX)
. "$(dirname "${BASH_SOURCE[0]}")/local_slurm.sh"
trap 'local_slurm_stop; rm -rf "$work"' EXIT
rc=0
local_slurm_start "$work/slurm" || rc=$?
if [ "$rc" = 77 ]; then echo "SKIP: no local Slurm here (reason above)"; exit 77; fi
[ "$rc" = 0 ] || { echo "FAIL: the local Slurm did not start"; exit 1; }

out=$work/run
start=$(date +%s)
rc=0
ROTORSHIP_NO_BUILD=1 ROTORSHIP_BUILD_DIR=$build "$top/tools/rotorship" run "$case_file" --slurm --ranks 2 --out "$out" \
  --wait >"$work/submit.out" 2>"$work/submit.err" || rc=$?
echo "--- tools/rotorship run --slurm (exit $rc, $(( $(date +%s) - start )) s from the command's start to sbatch --wait's return):"
cat "$work/submit.err" "$work/submit.out"
job=$(tail -n 1 "$work/submit.out")
for f in "$out/slurm-$job.log" "$out/cfd.log" "$out/flightsim.log"; do
  echo "--- $f"; tail -n 15 "$f" 2>/dev/null || echo "(missing)"
done
fail() { echo "FAIL: $*"; tail -n 20 "$work/slurm/log/slurmctld.log" "$work/slurm/log/slurmd.log"; exit 1; }
[ "$rc" = 0 ] || fail "tools/rotorship run --slurm --wait exited $rc"
[[ "$job" =~ ^[0-9]+$ ]] || fail "no job id on the command's last line ('$job')"
grep -q "submitted job $job" "$work/submit.err" || fail "the command does not say which job it submitted"
grep -qF "squeue -j $job" "$work/submit.err" || fail "the command does not say how to follow the job"
grep -qF "tail -f $out/cfd.log" "$work/submit.err" || fail "the command does not say where the CFD's log is"
[ -f "$out/rotorship.sbatch" ] || fail "no batch script in the output folder"
[ -f "$out/slurm-$job.log" ] || fail "no scheduler log $out/slurm-$job.log"
[ "$(cat "$out/exit-status")" = "cfd=0 flightsim=0" ] || fail "exit statuses: $(cat "$out/exit-status")"
grep -q "exit status: cfd 0, flightsim 0" "$out/slurm-$job.log" || fail "the job's log does not report both exit statuses"
grep -q "($(( 2 + 1 )) tasks)" "$out/slurm-$job.log" || fail "the job is not one allocation of 2 + 1 tasks"
steps=$(/usr/bin/python3 -c "import yaml, sys
c = yaml.safe_load(open(sys.argv[1]))['coupling']
num = lambda s: float(s.split()[0])
print(round(num(c['duration']) / num(c['step'])))" "$case_file")
grep -q "done: $steps coupling steps" "$out/cfd.log" || fail "the CFD did not complete the case's $steps coupling steps"
grep -q "^0 " "$out/exchange/cfd.flag" || fail "the flight sim did not take the last velocities: $(cat "$out/exchange/cfd.flag")"
grep -q "status=ok" "$out/exchange/exit.cfd" || fail "exit.cfd: $(cat "$out/exchange/exit.cfd")"
grep -q "status=ok" "$out/exchange/exit.flightsim" || fail "exit.flightsim: $(cat "$out/exchange/exit.flightsim")"
rows=$(($(wc -l <"$out/history.csv") - 1))
[ "$rows" -ge $((steps + 1)) ] || fail "history.csv has $rows rows, expected >= $((steps + 1))"
others=$(ls "$out/exchange" | grep -E '\.(sbatch|log|out)$' || true)
[ -z "$others" ] || fail "the exchange directory holds files that are not the protocol's: $others"
# The job's wall time from its own log (started/ended stamps).
t0=$(grep -o 'started [0-9T:-]*Z' "$out/slurm-$job.log" | cut -d' ' -f2)
t1=$(grep -o 'ended [0-9T:-]*Z' "$out/slurm-$job.log" | cut -d' ' -f2)
echo "job $job: $steps coupling steps, history $rows rows, job wall $(( $(date -d "$t1" +%s) - $(date -d "$t0" +%s) )) s"
echo PASS

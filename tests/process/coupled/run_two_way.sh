#!/usr/bin/env bash
# Two real processes, one exchange directory: rotorship-cfd (2 MPI ranks) and
# rotorship-flightsim in two-way mode, launched as tools/rotorship does.
# Checks: both exit 0; every coupling step was exchanged; the flight
# simulation's history covers the run; the CFD saw the rotor (its thrust is
# the flight sim's, within the sweep's round-off); a second start on the
# same directory is refused.
#   run_two_way.sh CFD_EXE FLIGHTSIM_EXE SESSION_EXE CASE [THRUST_REL_TOL]
# THRUST_REL_TOL (default 0: round-off only) allows the first step's thrust to
# differ from the trim's mean by that fraction: in a strong wind the blade
# loads vary round the azimuth, and one step's sum is not the revolution's mean.
set -euo pipefail
cfd=$1 fs=$2 session=$3 case_file=$4 thrust_rel_tol=${5:-0}
work=$(mktemp -d /tmp/rotorship-two-way.XXXXXX)
trap 'rm -rf "$work"' EXIT
ex=$work/exchange
mkdir -p "$ex"
run=$("$session" create --dir "$ex" --step 0.01 --case-file "$case_file")
echo "run id: $run"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mpirun -np 2 --oversubscribe "$cfd" "$case_file" --exchange "$ex" --out "$work/cfd" \
  --mesh-cache "$work/mesh" >"$work/cfd.log" 2>&1 &
cfd_pid=$!
rc_fs=0
"$fs" "$case_file" --mode two-way --exchange "$ex" --out "$work/fs" --no-plot >"$work/fs.log" 2>&1 || rc_fs=$?
# A flight sim that never joined leaves the CFD waiting for its hello: stop it.
[ "$rc_fs" = 0 ] || { sleep 2; kill "$cfd_pid" 2>/dev/null || true; }
rc_cfd=0
wait "$cfd_pid" || rc_cfd=$?
echo "--- cfd.log"; tail -n 25 "$work/cfd.log"
echo "--- flightsim.log"; tail -n 25 "$work/fs.log"
[ "$rc_fs" = 0 ] || { echo "FAIL: flightsim exit $rc_fs"; exit 1; }
[ "$rc_cfd" = 0 ] || { echo "FAIL: cfd exit $rc_cfd"; exit 1; }
grep -q "done: 5 coupling steps" "$work/cfd.log" || { echo "FAIL: the CFD did not complete 5 coupling steps"; exit 1; }
grep -q "^0 " "$ex/cfd.flag" || { echo "FAIL: the flight sim did not take the last velocities (cfd.flag: $(cat "$ex/cfd.flag"))"; exit 1; }
grep -q "status=ok" "$ex/exit.cfd" || { echo "FAIL: exit.cfd: $(cat "$ex/exit.cfd")"; exit 1; }
rows=$(($(wc -l <"$work/fs/history.csv") - 1))
[ "$rows" -ge 6 ] || { echo "FAIL: history.csv has $rows rows, expected >= 6 (t = 0 ... 0.05 s)"; exit 1; }
# The thrust the CFD spreads at coupling step 0 equals the flight simulation's
# trim thrust: eq. 6 is renormalised so the cells return exactly the sent
# forces (the log rounds the flight sim's figure to 1 lbf).
/usr/bin/python3 - "$work/cfd.log" "$work/fs.log" "$thrust_rel_tol" <<'PY'
import re, sys
cfd = re.findall(r"rotor main t=\S+ s T=([0-9.eE+-]+) N", open(sys.argv[1]).read())
fs = re.findall(r"thrust ([0-9.]+) lbf", open(sys.argv[2]).read())
if not cfd or not fs:
    print("FAIL: no main-rotor thrust in the logs"); sys.exit(1)
t_cfd, t_fs = float(cfd[0]), float(fs[0]) * 4.4482216152605
print(f"main-rotor thrust at step 0: CFD {t_cfd:.1f} N, flight-sim trim {t_fs:.1f} N")
if abs(t_cfd - t_fs) > 0.5 * 4.4482216152605 + (1e-6 + float(sys.argv[3])) * t_fs:
    print("FAIL: the CFD's thrust is not the flight simulation's"); sys.exit(1)
PY
# A second CFD on the same (finished) directory is refused with a message.
if "$cfd" "$case_file" --exchange "$ex" --out "$work/cfd2" --mesh-cache "$work/mesh" >"$work/again.log" 2>&1; then
  echo "FAIL: a second run on a used exchange directory was accepted"; exit 1
fi
echo "--- second start:"; tail -n 3 "$work/again.log"
# A CFD started on another case file (a different hash than the session's)
# refuses to join and leaves exit.cfd: the waiting flight simulation stops
# within seconds naming the CFD's reason, not after its start-up timeout.
ex2=$work/exchange2
mkdir -p "$ex2"
"$session" create --dir "$ex2" --step 0.01 --case-file "$case_file" >/dev/null
sed 's/^case:$/case:  # another case/' "$case_file" >"$work/other.yaml"
# A geometry file the case names relative to itself goes with the copy.
for g in "$(dirname "$case_file")"/*.geo; do [ -e "$g" ] && cp "$g" "$work/"; done
start=$(date +%s)
"$fs" "$case_file" --mode two-way --exchange "$ex2" --out "$work/fs2" --no-plot >"$work/fs2.log" 2>&1 &
fs_pid=$!
rc_cfd2=0
mpirun -np 1 "$cfd" "$work/other.yaml" --exchange "$ex2" --out "$work/cfd3" --mesh-cache "$work/mesh" \
  >"$work/cfd3.log" 2>&1 || rc_cfd2=$?
rc_fs2=0
wait "$fs_pid" || rc_fs2=$?
elapsed=$(( $(date +%s) - start ))
echo "--- CFD on another case: cfd exit $rc_cfd2, flightsim exit $rc_fs2 after ${elapsed} s"
tail -n 2 "$work/fs2.log"
[ "$rc_cfd2" != 0 ] && [ "$rc_fs2" != 0 ] || { echo "FAIL: a mismatched case was accepted"; exit 1; }
[ "$elapsed" -lt 60 ] || { echo "FAIL: the flight sim waited ${elapsed} s for a CFD that had given up"; exit 1; }
grep -q "case hash" "$work/fs2.log" || { echo "FAIL: the flight sim does not name the CFD's reason"; exit 1; }
echo PASS

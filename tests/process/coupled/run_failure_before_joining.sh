#!/usr/bin/env bash
# A side that fails before it joins the exchange (here a case error, after
# the session exists) tells its peer at once through exit.<side>: the peer
# stops within seconds, naming that reason, instead of waiting its whole
# coupling.startup_timeout (600 s, the default, left in place here).
#   run_failure_before_joining.sh CFD_EXE FLIGHTSIM_EXE SESSION_EXE CASE
set -euo pipefail
cfd=$1 fs=$2 session=$3 case_file=$4
work=$(mktemp -d /tmp/rotorship-before-joining.XXXXXX)
trap 'rm -rf "$work"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
elapsed() { /usr/bin/python3 -c "import sys; print(f'{float(sys.argv[2]) - float(sys.argv[1]):.1f}')" "$1" "$(date +%s.%N)"; }
# Each side's own broken copy of the case: a key only that side reads.
sed 's/^  cfl: 0.9$/  cfl: -0.9/' "$case_file" >"$work/bad_cfd.yaml"
sed 's/^  gross_weight: 16000 lb$/  gross_weight: -16000 lb/' "$case_file" >"$work/bad_fs.yaml"
cmp -s "$case_file" "$work/bad_cfd.yaml" && { echo "FAIL: could not break cfd.cfl in the case"; exit 1; }
cmp -s "$case_file" "$work/bad_fs.yaml" && { echo "FAIL: could not break flightsim.gross_weight in the case"; exit 1; }

# The CFD fails on its case; the flight simulation (good case) waits for its hello.
"$session" create --dir "$work/ex1" --step 0.01 --case-file "$case_file" >/dev/null
start=$(date +%s.%N)
rc_cfd=0
mpirun -np 1 "$cfd" "$work/bad_cfd.yaml" --exchange "$work/ex1" --out "$work/cfd1" --mesh-cache "$work/mesh" \
  >"$work/cfd1.log" 2>&1 &
cfd_pid=$!
rc_fs=0
timeout 120 "$fs" "$case_file" --mode two-way --exchange "$work/ex1" --out "$work/fs1" --no-plot \
  >"$work/fs1.log" 2>&1 || rc_fs=$?
t_fs=$(elapsed "$start")
wait "$cfd_pid" || rc_cfd=$?
echo "cfd (bad case): exit $rc_cfd; flightsim: exit $rc_fs after $t_fs s"; tail -n 1 "$work/fs1.log"
[ "$rc_cfd" = 2 ] || { echo "FAIL: the CFD did not stop on its case error"; cat "$work/cfd1.log"; exit 1; }
[ -f "$work/ex1/exit.cfd" ] || { echo "FAIL: the CFD wrote no exit.cfd"; exit 1; }
[ "$rc_fs" != 0 ] && [ "$rc_fs" != 124 ] || { echo "FAIL: the flight simulation did not stop on its own"; exit 1; }
grep -q "peer cfd stopped (status error) before saying hello: case file errors: .*cfd.cfl" "$work/fs1.log" ||
  { echo "FAIL: the flight simulation does not name the CFD's reason"; cat "$work/fs1.log"; exit 1; }

# The other way: the flight simulation fails on its case; the CFD (good case) meshes, joins and waits.
"$session" create --dir "$work/ex2" --step 0.01 --case-file "$case_file" >/dev/null
rc_fs=0
"$fs" "$work/bad_fs.yaml" --mode two-way --exchange "$work/ex2" --out "$work/fs2" --no-plot \
  >"$work/fs2.log" 2>&1 || rc_fs=$?
[ "$rc_fs" = 2 ] || { echo "FAIL: the flight simulation did not stop on its case error"; cat "$work/fs2.log"; exit 1; }
[ -f "$work/ex2/exit.flightsim" ] || { echo "FAIL: the flight simulation wrote no exit.flightsim"; exit 1; }
start=$(date +%s.%N)
rc_cfd=0
timeout 120 mpirun -np 1 "$cfd" "$case_file" --exchange "$work/ex2" --out "$work/cfd2" --mesh-cache "$work/mesh" \
  >"$work/cfd2.log" 2>&1 || rc_cfd=$?
t_cfd=$(elapsed "$start")
echo "flightsim (bad case): exit $rc_fs; cfd: exit $rc_cfd after $t_cfd s"; grep -m 1 "before saying hello" "$work/cfd2.log" || true
[ "$rc_cfd" != 0 ] && [ "$rc_cfd" != 124 ] || { echo "FAIL: the CFD did not stop on its own"; exit 1; }
grep -q "peer flightsim stopped (status error) before saying hello: case file errors: .*flightsim.gross_weight" \
  "$work/cfd2.log" || { echo "FAIL: the CFD does not name the flight simulation's reason"; cat "$work/cfd2.log"; exit 1; }
/usr/bin/python3 - "$t_fs" "$t_cfd" <<'PY'
import sys
t_fs, t_cfd = map(float, sys.argv[1:])
# A few seconds (the CFD meshes the tiny box first), far below the 600 s startup_timeout.
if t_fs > 20 or t_cfd > 40:
    print(f"FAIL: the peer took {t_fs} s (flightsim) and {t_cfd} s (cfd) to stop"); sys.exit(1)
PY
echo PASS

#!/usr/bin/env bash
# End-to-end run of rotorship-cfd on 2 ranks: the tiny hangar case to 0.3 s,
# then a run stopped half way and restarted from its checkpoint, whose final
# checkpoint (clock and state of every cell) must equal the uninterrupted run's byte for byte. Usage: run_hangar_tiny.sh MPIEXEC... -- EXE CASE WORKDIR
set -euo pipefail
mpi=()
while [ "$1" != "--" ]; do mpi+=("$1"); shift; done
shift
exe=$1 case=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
"${mpi[@]}" -n 2 "$exe" "$case" --standalone --out "$work/run" > "$work/run.log" 2>&1 || { cat "$work/run.log"; exit 1; }
grep -q "^airwake database: 7 frames" "$work/run.log" || { echo "expected 7 airwake frames (0 to 0.3 s)"; cat "$work/run.log"; exit 1; }
grep -q "^step 10 " "$work/run.log" || { echo "no progress line"; cat "$work/run.log"; exit 1; }
for f in run/airwake.rsaw run/snapshots/flow.pvd run/probes.csv run/checkpoint/rank_0.bin run/checkpoint/rank_1.bin; do
  [ -s "$work/$f" ] || { echo "missing $f"; exit 1; }
done
ls "$work"/run/snapshots/*.pvtu > /dev/null
ls "$work"/run/slices/centre_plane_*.csv > /dev/null
# The final probe row of the uninterrupted run.
tail -1 "$work/run/probes.csv" > "$work/final_row.csv"
# Run a second time to half the steps (it checkpoints at its stop), restart from there.
steps=$(awk '/^done:/ {print $3}' "$work/run.log" | tr -d ,)
half=$((steps / 2))
"${mpi[@]}" -n 2 "$exe" "$case" --standalone --out "$work/a" --max-steps "$half" > "$work/a.log" 2>&1
"${mpi[@]}" -n 2 "$exe" "$case" --standalone --out "$work/b" --restart "$work/a/checkpoint" > "$work/b.log" 2>&1
tail -1 "$work/b/probes.csv" > "$work/restart_row.csv"
for r in 0 1; do
  cmp "$work/run/checkpoint/rank_$r.bin" "$work/b/checkpoint/rank_$r.bin" || { echo "restart differs on rank $r"; exit 1; }
done
cmp -s "$work/final_row.csv" "$work/restart_row.csv" || { echo "final probe rows differ"; exit 1; }
echo "hangar-tiny: $steps steps, restart at step $half reproduces the final state bit-for-bit"

#!/usr/bin/env bash
# Two-way coupling against a fake CFD peer that prescribes a momentum-theory
# inflow: the run must complete and, since that inflow is the hover trim's
# Pitt-Peters inflow, hold the trim thrust within 3 % and the hover within 1 ft.
# usage: run_two_way.sh FLIGHTSIM_EXE PEER_EXE CASE
set -euo pipefail
fsim="$1"; peer="$2"; case="$3"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
"$peer" "$case" "$work/exchange" 100 > "$work/peer.log" 2>&1 &
pid=$!
"$fsim" "$case" --mode two-way --out "$work" --no-plot > "$work/fsim.log" 2>&1 || { cat "$work/fsim.log"; kill $pid 2>/dev/null; exit 1; }
wait $pid || { echo "fake CFD peer failed:"; cat "$work/peer.log"; exit 1; }
cat "$work/fsim.log"
cat "$work/peer.log"
/usr/bin/env awk -F, 'NR == 2 { t0 = $12 } NR > 2 { dt = $12 / t0 - 1; if (dt > m) m = dt; if (-dt > m) m = -dt;
  d = sqrt($2 * $2 + $3 * $3 + ($4 - 500) * ($4 - 500)); if (d > dmax) dmax = d }
  END { printf "max thrust change %.4f, max drift %.4f ft over %d rows\n", m, dmax, NR - 1;
        exit !(NR > 20 && m < 0.03 && dmax < 1.0) }' "$work/history.csv"

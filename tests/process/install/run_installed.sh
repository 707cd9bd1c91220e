#!/usr/bin/env bash
# Installs the build into a temporary prefix, then runs the installed
# rotorship-flightsim on cases/flightsim-hover/hover.yaml from an unrelated
# directory: the program must find its UH-60A data and plot script from its
# own path (share/rotorship), not from the source or build tree.
#   run_installed.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
src=$1 build=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" >"$work/install.log"
for f in bin/rotorship-flightsim bin/rotorship-cfd share/rotorship/flightsim/data/uh60a/parameters.yaml \
         share/rotorship/flightsim/io/plot_history.py; do
  [ -e "$prefix/$f" ] || { echo "FAIL: $prefix/$f not installed"; exit 1; }
done
# data files, not links into the source tree
if find "$prefix" -type l | grep -q .; then echo "FAIL: the install holds links:"; find "$prefix" -type l; exit 1; fi
mkdir "$work/elsewhere"
cp "$src/cases/flightsim-hover/hover.yaml" "$work/elsewhere/"
cd "$work/elsewhere"
"$prefix/bin/rotorship-flightsim" hover.yaml --out out >"$work/run.log" 2>&1 || {
  cat "$work/run.log"; echo "FAIL: the installed rotorship-flightsim failed"; exit 1; }
grep -q "^trim (flightsim-hover" "$work/run.log" || { cat "$work/run.log"; echo "FAIL: no trim line"; exit 1; }
rows=$(($(wc -l <out/history.csv) - 1))
# 20 s at 0.05 s output interval: 401 rows (t = 0 to 20 s)
[ "$rows" -eq 401 ] || { echo "FAIL: history.csv has $rows rows, expected 401"; exit 1; }
echo "installed rotorship-flightsim ran hover.yaml from $PWD: $rows history rows"

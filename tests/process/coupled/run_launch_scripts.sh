#!/usr/bin/env bash
# The launch-script pair's Slurm path, dry (ROTORSHIP_DRY_RUN=1 prints the
# batch script instead of submitting it): each script must run its program on
# the case with the exchange directory, output and (CFD) ranks and mesh cache
# given; --help prints the usage; an unknown option is refused.
# usage: run_launch_scripts.sh SOURCE_DIR BUILD_DIR CASE
set -euo pipefail
top=$1 build=$2 case=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/ex"
export ROTORSHIP_DRY_RUN=1 ROTORSHIP_BUILD_DIR=$build
fail() { echo "launch scripts: $*"; exit 1; }

cfd=$("$top/tools/launch-cfd" "$case" --exchange "$work/ex" --out "$work/cfd" --ranks 3 --mesh-cache "$work/mesh" --slurm)
printf '%s\n' "$cfd"
grep -qx '#SBATCH --ntasks=3' <<<"$cfd" || fail "launch-cfd: no '--ntasks=3' line"
line=$(grep '^srun ' <<<"$cfd") || fail "launch-cfd: no srun line"
for want in "rotorship-cfd $(realpath "$case")" "--exchange $(realpath "$work/ex")" "--out $work/cfd" \
            "--mesh-cache $work/mesh"; do
  grep -qF -- "$want" <<<"$line" || fail "launch-cfd: the srun line lacks '$want'"
done

fs=$("$top/tools/launch-flightsim" "$case" --exchange "$work/ex" --out "$work/fs" --slurm)
printf '%s\n' "$fs"
grep -q 'rotorship-flightsim' <<<"$fs" || fail "launch-flightsim: the batch script does not run rotorship-flightsim"
grep -qF -- "--exchange $(realpath "$work/ex")" <<<"$fs" || fail "launch-flightsim: no --exchange"

for s in launch-cfd launch-flightsim; do
  rc=0; help=$("$top/tools/$s" --help 2>&1) || rc=$?
  [ "$rc" = 2 ] && grep -q "tools/$s CASE.yaml" <<<"$help" || fail "$s --help: status $rc, text: $help"
  rc=0; bad=$("$top/tools/$s" "$case" --exchange "$work/ex" --frobnicate 2>&1) || rc=$?
  [ "$rc" = 2 ] && grep -q "unknown option '--frobnicate'" <<<"$bad" || fail "$s refused nothing: status $rc"
done
echo "launch scripts: the Slurm batch scripts carry the case, exchange, output, ranks and mesh cache"

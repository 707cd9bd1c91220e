#!/usr/bin/env bash
# The Slurm paths, dry (ROTORSHIP_DRY_RUN=1 prints the batch script instead
# of submitting it):
# - tools/rotorship run CASE --slurm: one job of ranks + 1 tasks whose script
#   creates the session, starts the CFD with the MPI launch and the flight
#   simulation beside it, waits for both and reports both statuses; script
#   and scheduler log in the output folder.
# - the launch-script pair: each script runs its program on the case with the
#   exchange directory, output, (CFD) ranks, MPI launch and mesh cache given;
#   --create-session puts the session's creation in; the output folder exists
#   before submission and holds the script, the exchange directory does not.
# - --help prints the usage and exits 0; an unknown option or MPI launch is refused.
# usage: run_launch_scripts.sh SOURCE_DIR BUILD_DIR CASE
set -euo pipefail
top=$1 build=$2 case=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export ROTORSHIP_DRY_RUN=1 ROTORSHIP_BUILD_DIR=$build
fail() { echo "launch scripts: $*"; exit 1; }
has() { grep -qF -- "$2" <<<"$1" || fail "$3 lacks '$2'"; }
case_abs=$(realpath "$case")

# ---- the one command
run=$(ROTORSHIP_NO_BUILD=1 ROTORSHIP_BUILD_DIR=$build "$top/tools/rotorship" run "$case" --slurm --ranks 4 --nodes 2 \
      --out "$work/run" 2>/dev/null)
printf '%s\n' "$run"
[ -f "$work/run/rotorship.sbatch" ] || fail "rotorship --slurm: no batch script in the output folder"
grep -qx '#SBATCH --ntasks=5' <<<"$run" || fail "rotorship --slurm: not one allocation of 4 + 1 tasks"
grep -qx '#SBATCH --nodes=2' <<<"$run" || fail "rotorship --slurm: no --nodes=2"
grep -qx "#SBATCH --output=$work/run/slurm-%j.log" <<<"$run" || fail "rotorship --slurm: the log is not in the output folder"
line=$(grep 'rotorship-session create' <<<"$run") || fail "rotorship --slurm: the script does not create the session"
has "$line" "--dir $work/run/exchange --step 0.01 --case-file $case_abs" "the session line"
line=$(grep 'rotorship-cfd ' <<<"$run") || fail "rotorship --slurm: no CFD line"
has "$line" "srun --mpi=pmix --exact --ntasks=4 " "the CFD line"
for want in "rotorship-cfd $case_abs" "--exchange $work/run/exchange" "--out $work/run/cfd" "--mesh-cache $top/.cache/mesh" \
            "> cfd.log 2>&1 &"; do
  has "$line" "$want" "the CFD line"
done
line=$(grep 'rotorship-flightsim ' <<<"$run") || fail "rotorship --slurm: no flight-simulation line"
for want in "rotorship-flightsim $case_abs --mode two-way" "--exchange $work/run/exchange" "--out $work/run" "> flightsim.log"; do
  has "$line" "$want" "the flight-simulation line"
done
has "$run" 'wait $cfd_pid' "the script (waiting for the CFD)"
has "$run" 'wait $fs_pid' "the script (waiting for the flight simulation)"
has "$run" 'echo "cfd=$rc_cfd flightsim=$rc_fs" > exit-status' "the script"
run=$(ROTORSHIP_NO_BUILD=1 ROTORSHIP_BUILD_DIR=$build "$top/tools/rotorship" run "$case" --slurm --ranks 2 --mpi-launch mpirun \
      --out "$work/run2" 2>/dev/null)
has "$(grep 'rotorship-cfd ' <<<"$run")" "mpirun -np 2 " "the CFD line with --mpi-launch mpirun"
grep -q '#SBATCH --nodes' <<<"$run" && fail "rotorship --slurm: --nodes without being asked"
rc=0; bad=$(ROTORSHIP_NO_BUILD=1 ROTORSHIP_BUILD_DIR=$build "$top/tools/rotorship" run "$case" --slurm --mpi-launch "aprun" \
            --out "$work/run3" 2>&1) || rc=$?
[ "$rc" != 0 ] && grep -q "mpi-launch 'aprun'" <<<"$bad" || fail "rotorship --slurm took --mpi-launch aprun: $bad"
rc=0; bad=$(ROTORSHIP_NO_BUILD=1 ROTORSHIP_BUILD_DIR=$build "$top/tools/rotorship" run "$case" --slurm --ranks 2 --nodes 5 \
            --out "$work/run5" 2>&1) || rc=$?
[ "$rc" != 0 ] && grep -q "nodes <= ranks + 1" <<<"$bad" || fail "rotorship --slurm took 5 nodes for 3 tasks: $bad"
rc=0; bad=$(ROTORSHIP_NO_BUILD=1 ROTORSHIP_BUILD_DIR=$build "$top/tools/rotorship" run "$case" --slurm --mode none \
            --out "$work/run4" 2>&1) || rc=$?
[ "$rc" != 0 ] && grep -q "submits two-way runs" <<<"$bad" || fail "rotorship --slurm took mode none: $bad"

# ---- the pair
cfd=$("$top/tools/launch-cfd" "$case" --exchange "$work/ex" --out "$work/cfd" --ranks 3 --mesh-cache "$work/mesh" \
      --create-session --slurm)
printf '%s\n' "$cfd"
grep -qx '#SBATCH --ntasks=3' <<<"$cfd" || fail "launch-cfd: no '--ntasks=3' line"
grep -qx "#SBATCH --output=$work/cfd/cfd-%j.log" <<<"$cfd" || fail "launch-cfd: the log is not in --out"
[ -d "$work/cfd" ] || fail "launch-cfd: --out was not created before submission"
[ -f "$work/cfd/cfd.sbatch" ] || fail "launch-cfd: the batch script is not in --out"
line=$(grep 'rotorship-session create' <<<"$cfd") || fail "launch-cfd --create-session: no session line"
has "$line" "--dir $work/ex --step 0.01 --case-file $case_abs" "launch-cfd's session line"
line=$(grep 'rotorship-cfd ' <<<"$cfd") || fail "launch-cfd: no CFD line"
for want in "srun --mpi=pmix --ntasks=3 " "rotorship-cfd $case_abs" "--exchange $work/ex" "--out $work/cfd" \
            "--mesh-cache $work/mesh"; do
  has "$line" "$want" "launch-cfd's CFD line"
done
cfd=$("$top/tools/launch-cfd" "$case" --exchange "$work/ex" --out "$work/cfd" --ranks 3 --mpi-launch mpirun --slurm)
has "$(grep 'rotorship-cfd ' <<<"$cfd")" "mpirun -np 3 " "launch-cfd --mpi-launch mpirun"
grep -q 'rotorship-session' <<<"$cfd" && fail "launch-cfd: creates the session without --create-session"

fs=$("$top/tools/launch-flightsim" "$case" --exchange "$work/ex" --out "$work/fs" --slurm)
printf '%s\n' "$fs"
line=$(grep 'rotorship-flightsim ' <<<"$fs") || fail "launch-flightsim: the batch script does not run rotorship-flightsim"
for want in "rotorship-flightsim $case_abs --mode two-way" "--exchange $work/ex" "--out $work/fs"; do
  has "$line" "$want" "launch-flightsim's line"
done
grep -qx "#SBATCH --output=$work/fs/flightsim-%j.log" <<<"$fs" || fail "launch-flightsim: the log is not in --out"
[ -f "$work/fs/flightsim.sbatch" ] || fail "launch-flightsim: the batch script is not in --out"
fs=$("$top/tools/launch-flightsim" "$case" --exchange "$work/ex" --out "$work/fs" --create-session --slurm)
has "$(grep 'rotorship-session create' <<<"$fs")" "--dir $work/ex --step 0.01 --case-file $case_abs" \
    "launch-flightsim's session line"
[ -z "$(ls -A "$work/ex" 2>/dev/null)" ] || fail "the dry runs wrote into the exchange directory: $(ls -A "$work/ex")"

for s in launch-cfd launch-flightsim; do
  rc=0; help=$("$top/tools/$s" --help 2>&1) || rc=$?
  [ "$rc" = 0 ] && grep -q "tools/$s CASE.yaml" <<<"$help" || fail "$s --help: status $rc, text: $help"
  rc=0; bad=$("$top/tools/$s" "$case" --exchange "$work/ex" --frobnicate 2>&1) || rc=$?
  [ "$rc" = 2 ] && grep -q "unknown option '--frobnicate'" <<<"$bad" || fail "$s refused nothing: status $rc"
done
rc=0; bad=$("$top/tools/launch-cfd" "$case" --exchange "$work/ex" --mpi-launch aprun --slurm 2>&1) || rc=$?
[ "$rc" = 2 ] && grep -q "mpi-launch 'aprun'" <<<"$bad" || fail "launch-cfd took --mpi-launch aprun: status $rc"
echo "launch scripts: the Slurm batch scripts carry the case, exchange, output, ranks, MPI launch, mesh cache and session"

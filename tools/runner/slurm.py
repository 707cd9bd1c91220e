"""A two-way run submitted to Slurm as one unit (tools/rotorship run CASE --slurm).

One batch job, one allocation of ranks + 1 tasks: the scheduler starts the
CFD's ranks and the flight simulation together or not at all, so neither
waits in the queue for the other (two separate jobs can start hours apart,
and on a full node the second one stays pending while the first waits for
its hello). A heterogeneous job would do the same with two components, but
it needs `srun --het-group`, some sites disable heterogeneous jobs, and a
single allocation works on every Slurm.

The batch script, run on the allocation's first node:
  1. creates the exchange session (rotorship-session create),
  2. starts the CFD as one job step with the MPI launch (default
     `srun --mpi=pmix`: Debian's Open MPI aborts in MPI_Init under a plain
     `srun`, "OMPI was not built with SLURM's PMI support"; `mpirun` inside
     the allocation also works),
  3. runs the serial flight simulation beside it in the batch step itself
     (no second job step: a step of its own would compete with the CFD's step
     for the node's CPUs and memory, and mpirun's own srun step for its
     daemons takes all CPUs of its nodes),
  4. waits for both (if one fails, the other gets peer_grace_s to stop by
     itself before it is ended) and reports both exit statuses (in its log
     and in OUT/exit-status).
Everything lives in the run's output folder, created before submission: the
script (OUT/rotorship.sbatch), the scheduler's log (OUT/slurm-<job>.log), the
two programs' logs and outputs; OUT/exchange holds only the protocol's files.
"""
import shlex
import subprocess
import sys
from pathlib import Path

DEFAULT_MPI_LAUNCH = "srun --mpi=pmix"


def mpi_launch_words(launch, ranks):
    """The words that start `ranks` CFD ranks: srun gets --ntasks (and --exact,
    so the step takes only its ranks' CPUs), mpirun/mpiexec get -np; any other
    launcher names the count itself with {ranks}."""
    words = shlex.split(launch)
    if not words:
        raise ValueError("--mpi-launch is empty")
    name = Path(words[0]).name
    if any("{ranks}" in w for w in words):
        return [w.replace("{ranks}", str(ranks)) for w in words]
    if name == "srun":
        return words + ["--exact", f"--ntasks={ranks}"]
    if name in ("mpirun", "mpiexec"):
        return words + ["-np", str(ranks)]
    raise ValueError(f"--mpi-launch '{launch}': not srun, mpirun or mpiexec; "
                     "name the rank count with {ranks}, e.g. 'mylauncher -n {ranks}'")


def q(words):
    return " ".join(shlex.quote(str(w)) for w in words)


def batch_script(*, job_name, out, ranks, nodes, session_cmd, cfd_cmd, flightsim_cmd, mpi_launch,
                 peer_grace_s, append_logs=False, parent_run="-", restart_step=0):
    """The batch script's text. session_cmd, cfd_cmd and flightsim_cmd are
    argument lists (absolute paths); the CFD's line is the MPI launch + cfd_cmd."""
    out = Path(out)
    if ranks < 1 or (nodes is not None and not 1 <= nodes <= ranks + 1):
        raise ValueError(f"--ranks {ranks} --nodes {nodes}: expected ranks >= 1 and 1 <= nodes <= ranks + 1")
    launch = mpi_launch_words(mpi_launch, ranks)
    lines = [
        "#!/bin/bash",
        f"#SBATCH --job-name={job_name}",
        f"#SBATCH --ntasks={ranks + 1}",
    ]
    if nodes:
        lines.append(f"#SBATCH --nodes={nodes}")
    lines += [
        f"#SBATCH --output={out}/slurm-%j.log",
        # A requeued job would find the first attempt's session: one exchange per run.
        "#SBATCH --no-requeue",
        "# Written by tools/rotorship run ... --slurm: one allocation for the CFD's",
        f"# {ranks} ranks and the flight simulation's one task (tools/runner/slurm.py).",
        "set -u",
        f"cd {shlex.quote(str(out))}",
        # Open MPI refuses root unless told; harmless for other users.
        'if [ "$(id -u)" = 0 ]; then export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1; fi',
        'echo "rotorship: job $SLURM_JOB_ID on $SLURM_JOB_NODELIST ($SLURM_NTASKS tasks), started $(date -u +%FT%TZ)"',
        f"run=$({q(session_cmd)}) || {{ echo 'rotorship: could not create the exchange session'; "
        "echo 'cfd=not-started flightsim=not-started' > exit-status; exit 1; }",
        'echo "rotorship: exchange session $run"',
        # The folder's sessions, for tools/rotorship run --restart (restart.py: lineage).
        f'echo "$run {parent_run} {restart_step}" >> runs.txt',
        f"{q(launch + cfd_cmd)} {'>>' if append_logs else '>'} cfd.log 2>&1 &",
        "cfd_pid=$!",
        f"{q(flightsim_cmd)} {'>>' if append_logs else '>'} flightsim.log 2>&1 &",
        "fs_pid=$!",
        # Whichever ends first: a failure leaves exit.<side> (or nothing, if
        # the CFD died meshing), and its peer may wait up to its start-up or
        # peer timeout; give it peer_grace_s to stop by itself, then end it.
        "while kill -0 $cfd_pid 2>/dev/null && kill -0 $fs_pid 2>/dev/null; do sleep 1; done",
        "if kill -0 $cfd_pid 2>/dev/null; then wait $fs_pid; rc_fs=$?; first=$rc_fs; other=$cfd_pid",
        "else wait $cfd_pid; rc_cfd=$?; first=$rc_cfd; other=$fs_pid; fi",
        'if [ "$first" != 0 ]; then',
        f"  for i in $(seq {peer_grace_s}); do kill -0 $other 2>/dev/null || break; sleep 1; done",
        "  kill $other 2>/dev/null",
        "fi",
        'if [ "$other" = "$cfd_pid" ]; then wait $cfd_pid; rc_cfd=$?; else wait $fs_pid; rc_fs=$?; fi',
        'echo "cfd=$rc_cfd flightsim=$rc_fs" > exit-status',
        'echo "rotorship: exit status: cfd $rc_cfd, flightsim $rc_fs; ended $(date -u +%FT%TZ)"',
        'echo "rotorship: last lines of cfd.log:"; tail -n 4 cfd.log | sed "s/^/  /"',
        'echo "rotorship: last lines of flightsim.log:"; tail -n 4 flightsim.log | sed "s/^/  /"',
        '[ "$rc_cfd" = 0 ] && [ "$rc_fs" = 0 ]',
    ]
    return "\n".join(lines) + "\n"


def submit(script, sbatch_args, wait):
    """Starts sbatch on the script; returns (job id or None, the sbatch
    process, its first line). With wait, sbatch --wait prints the id at once
    and ends with the job, with the job's exit status."""
    cmd = ["sbatch", "--parsable"] + (["--wait"] if wait else []) + shlex.split(sbatch_args or "") + [str(script)]
    print("rotorship: $ " + q(cmd), file=sys.stderr)
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, text=True)
    first = p.stdout.readline().strip()
    job = first.split(";")[0]  # --parsable: "id" or "id;cluster"
    return (job if job.isdigit() else None), p, first


def run_two_way(case_path, out, args, *, session, cfd, flightsim, step_s, mesh_cache, job_name, dry_run,
                shared_group="", resume=None):
    """Writes OUT/rotorship.sbatch and submits it; prints the job id, the logs
    and how to follow the run. Returns the exit status for tools/rotorship.
    `resume` (restart.ResumePoint): the session continues that run at that
    step, both programs start from its checkpoints, the logs are appended to."""
    exchange = out / "exchange"
    try:
        script_text = batch_script(
            job_name=job_name, out=out, ranks=args.ranks, nodes=args.nodes,
            session_cmd=[session, "create", "--dir", exchange, "--step", repr(step_s), "--case-file", case_path] +
                        (["--shared-group", shared_group] if shared_group else []) +
                        (["--parent", resume.run, "--restart-step", str(resume.step)] if resume else []),
            cfd_cmd=[cfd, case_path, "--exchange", exchange, "--out", out / "cfd", "--mesh-cache", mesh_cache] +
                    (["--restart", resume.cfd] if resume else []),
            flightsim_cmd=[flightsim, case_path, "--mode", "two-way", "--exchange", exchange, "--out", out] +
                          (["--restart", resume.flightsim] if resume else []),
            mpi_launch=args.mpi_launch, peer_grace_s=30, append_logs=bool(resume),
            parent_run=resume.run if resume else "-", restart_step=resume.step if resume else 0)
    except ValueError as e:
        print(f"rotorship: error: {e}", file=sys.stderr)
        return 2
    script = out / "rotorship.sbatch"
    script.write_text(script_text)
    script.chmod(0o755)
    print(f"rotorship: wrote {script}", file=sys.stderr)
    if dry_run:
        sys.stdout.write(script_text)
        return 0
    try:
        job, p, first = submit(script, args.sbatch_args, args.wait)
    except FileNotFoundError:
        print("rotorship: error: sbatch not found (run this on a Slurm login node)", file=sys.stderr)
        return 1
    if not job:
        rc = p.wait()
        print(f"rotorship: error: sbatch did not submit the job (exit {rc}; its message is above)"
              + (f": {first}" if first else ""), file=sys.stderr)
        return rc or 1
    log = out / f"slurm-{job}.log"
    print(f"rotorship: submitted job {job}: {args.ranks} CFD ranks + the flight simulation in one allocation",
          file=sys.stderr)
    print(f"rotorship: logs: {log} (the batch script), {out / 'cfd.log'}, {out / 'flightsim.log'}",
          file=sys.stderr)
    print(f"rotorship: follow it: squeue -j {job}; tail -f {out / 'cfd.log'} {out / 'flightsim.log'}",
          file=sys.stderr)
    print(f"rotorship: both exit statuses go to {out / 'exit-status'}; cancel: scancel {job}", file=sys.stderr)
    print(job, flush=True)  # the id as soon as it is known, also with --wait
    if not args.wait:
        return 0
    rc = p.wait()
    status = (out / "exit-status").read_text().strip() if (out / "exit-status").exists() else "none written"
    print(f"rotorship: job {job} ended (sbatch --wait exit {rc}); exit statuses: {status}", file=sys.stderr)
    return rc

"""rotorship's case runner: validates a case, meshes (cached), launches the
programs the coupling mode needs, and collects time histories and plots.

Called by tools/rotorship after set-up and build; see `tools/rotorship --help`.
Modes (the paper's three):
  none     rotorship-flightsim alone, Pitt-Peters inflow, steady wind
  one-way  a rotor-free CFD run writes the airwake database (once, cached by
           the case's CFD inputs); the flight simulation flies through it
  two-way  both programs at once, exchanging loads and velocities each step;
           both checkpoint every coupling.checkpoint_interval steps, and
           `run CASE --restart RUN_DIR` resumes a stopped run (restart.py)
`study` runs several modes of one case side by side and compares them (study.py);
`compare` puts several studies' metrics in one table (study_table.py).
"""
import argparse
import datetime
import os
import shutil
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import airwake_cache
import case_values
import child_signals
import output_csv
import slurm
import progress
import restart

TOP = Path(__file__).resolve().parents[2]
BUILD = Path(os.environ.get("ROTORSHIP_BUILD_DIR", TOP / "build"))


def fail(msg):
    print(f"rotorship: error: {msg}", file=sys.stderr)
    sys.exit(1)


def find_program(name):
    for p in BUILD.rglob(name):
        if p.is_file() and os.access(p, os.X_OK):
            return p
    fail(f"{name} is not built in {BUILD} (run tools/rotorship without ROTORSHIP_NO_BUILD)")


def mpirun_prefix(ranks):
    env = os.environ
    env.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
    env.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
    args = ["mpirun", "-np", str(ranks)]
    if ranks > (os.cpu_count() or 1):
        args.append("--oversubscribe")
    return args


def read_case(case_path):
    """The case checked against both programs' schemas, all problems at once,
    its values in SI as the programs read them (case_values.py)."""
    try:
        return case_values.load(case_path, BUILD)
    except case_values.CaseInvalid as e:
        print(e, file=sys.stderr)
        sys.exit(e.returncode)


# s a program gets to report its peer's failure itself (it reads the peer's
# exit file, or sees its pid gone) before the runner stops it.
PEER_GRACE = 5.0


def stop_when_peer_fails(p, peer, name):
    """A thread that sends SIGTERM to `p` if `peer` (a Popen) exits non-zero
    while `p` runs and `p` has not stopped PEER_GRACE s later: a peer that dies
    without its exit file (MPI_Abort of a rank other than 0, SIGKILL) would
    otherwise leave `p` waiting its start-up or peer timeout."""
    def watch():
        rc = peer.wait()
        if rc == 0 or p.poll() is not None:
            return
        try:
            p.wait(timeout=PEER_GRACE)
        except subprocess.TimeoutExpired:
            print(f"rotorship: {name} exited with status {rc}; stopping the other program", file=sys.stderr)
            p.send_signal(signal.SIGTERM)
    t = threading.Thread(target=watch, daemon=True)
    t.start()
    return t


def run(cmd, log_path, cwd=None, monitor=None, append=False, peer=None, peer_name=""):
    """Runs cmd, its output to log_path (appended to with `append`) and the
    terminal; with a progress Monitor (progress.py) watching the log, the
    flight simulation's own progress lines go to the log only. With `peer` (a
    Popen of the other program), cmd is stopped if the peer fails first."""
    print("rotorship: $ " + " ".join(str(c) for c in cmd), file=sys.stderr)
    with open(log_path, "a" if append else "w") as log:
        p = child_signals.track(subprocess.Popen([str(c) for c in cmd], cwd=cwd, stdout=subprocess.PIPE,
                                                 stderr=subprocess.STDOUT, text=True, bufsize=1))
        if peer is not None:
            stop_when_peer_fails(p, peer, peer_name)
        for line in p.stdout:
            if monitor is None or not progress.is_flightsim_progress(line):
                sys.stderr.write(line)
            log.write(line)
            log.flush()
        return p.wait()


def coupled_times(case):
    """(coupling.duration, coupling.trim_time, the database run's spin-up) in s."""
    duration = case.value("coupling.duration")
    trim = case.value("coupling.trim_time")
    after_trim = case.has("cfd.airwake_database.after_trim") and case.value("cfd.airwake_database.after_trim")
    return duration, trim, trim if after_trim else 0.0


def run_none(case_path, case, out, args):
    fs = find_program("rotorship-flightsim")
    rc = run([fs, case_path, "--mode", "none", "--out", out], out / "flightsim.log")
    if rc != 0:
        fail(f"rotorship-flightsim failed (exit {rc}); log: {out / 'flightsim.log'}")


def mesh_cache():
    """One mesh cache for every run of this checkout (.cache/mesh), so that a
    case is meshed once for every mode and repeat. The mesh is a function of
    the case file (cfd/mesh/README.md), so the cache only saves time; an entry
    whose record does not match is meshed again by rotorship-cfd."""
    return TOP / ".cache" / "mesh"


def airwake_database_for(case):
    """The directory of the rotor-free run whose database this case uses,
    cached by what the CFD reads (airwake_cache.py), so the same airwake
    serves every trajectory flown through it."""
    return TOP / ".cache" / "airwake" / airwake_cache.cache_key(case.values(), case.path.parent)


def airwake_study_dir(case):
    """The rotor-free run's folder a study's one-way mode uses (None: the case
    names an existing database, whose run's slices are not known)."""
    return None if case.value("coupling.airwake_database") else airwake_database_for(case)


def writer_alive(tmp):
    """Whether the process named in a temporary .<name>.<host>.<pid>.<tid>.tmp runs here."""
    parts = tmp.name.split(".")
    try:
        pid, host = int(parts[-3]), parts[-4]
    except (IndexError, ValueError):
        return False
    if host != os.uname().nodename.split(".")[0] and host != os.uname().nodename:
        return False
    try:
        os.kill(pid, 0)
        return True
    except ProcessLookupError:
        return False
    except PermissionError:
        return True


def run_one_way(case_path, case, out, args):
    """A rotor-free CFD run writes the airwake database once (cached by the
    case's CFD inputs); the flight simulation then flies through it."""
    given = case.value("coupling.airwake_database")
    db_dir = airwake_database_for(case)
    db_name = case.value("cfd.airwake_database.file") if case.has("cfd.airwake_database.file") else "airwake.rsaw"
    db = db_dir / db_name
    if given:
        db = Path(given) if Path(given).is_absolute() else (Path(case_path).parent / given).resolve()
        if not db.exists():
            fail(f"{case_path}: coupling.airwake_database '{given}': no such file")
    elif db.exists():
        print(f"rotorship: airwake database (cached): {db}", file=sys.stderr)
    else:
        if not case.has("cfd.airwake_database"):
            fail(f"{case_path}: one-way mode needs cfd.airwake_database (the lattice to sample) "
                 "or coupling.airwake_database (an existing database)")
        # A database is written as a temporary and renamed into place when complete
        # (coupling/airwake/FORMAT.md): one that exists is whole; a killed run's
        # temporary is never used, only removed.
        for tmp in db_dir.glob(f".{db_name}.*.tmp"):
            if writer_alive(tmp):
                fail(f"{tmp}: another run is writing this database now (its process is alive)")
            print(f"rotorship: removing {tmp}, the unfinished database of a run that stopped; "
                  "the database is made afresh", file=sys.stderr)
            tmp.unlink(missing_ok=True)
        cfd = find_program("rotorship-cfd")
        duration, _, spin_up = coupled_times(case)
        with progress.Monitor("one-way: rotor-free airwake run", duration, cfd_log=out / "cfd.log",
                              spin_up=spin_up, window_name="database") as mon:
            rc = run(mpirun_prefix(args.ranks) + [cfd, case_path, "--standalone", "--out", db_dir,
                                                   "--mesh-cache", mesh_cache()],
                     out / "cfd.log", monitor=mon)
        if rc != 0 or not db.exists():
            fail(f"rotor-free CFD run failed (exit {rc}); no database was written (it is complete or absent); "
                 f"log: {out / 'cfd.log'}")
    fs = find_program("rotorship-flightsim")
    rc = run([fs, case_path, "--mode", "one-way", "--airwake-database", db, "--out", out],
             out / "flightsim.log")
    if rc != 0:
        fail(f"rotorship-flightsim failed (exit {rc}); log: {out / 'flightsim.log'}")


def run_two_way(case_path, case, out, args, resume=None):
    """Both programs at once through out/exchange, as the launch-script pair
    would run them on two nodes of a cluster. `resume` (restart.ResumePoint):
    a new session continuing that run at that step, the old exchange kept as
    exchange.<run>, the logs and outputs appended to."""
    exchange = out / "exchange"
    resume_session = []
    if resume:
        kept = restart.set_exchange_aside(out, exchange)
        restart.remove_stale_temporaries(out)
        resume_session = ["--parent", resume.run, "--restart-step", str(resume.step)]
        print(f"rotorship: resuming run {resume.run} at coupling step {resume.step}: {resume.flightsim}, "
              f"{resume.cfd}" + (f"; its exchange kept as {kept}" if kept else ""), file=sys.stderr)
        for why in resume.ignored:
            print(f"rotorship: not used: {why}", file=sys.stderr)
        for log in ("cfd.log", "flightsim.log"):
            with open(out / log, "a") as f:
                f.write(f"=== rotorship: resumed run {resume.run} at coupling step {resume.step} ===\n")
    if args.slurm:
        sys.exit(slurm.run_two_way(
            case_path, out, args, session=find_program("rotorship-session"), cfd=find_program("rotorship-cfd"),
            flightsim=find_program("rotorship-flightsim"), step_s=case.value("coupling.step"),
            mesh_cache=mesh_cache(), job_name=f"rotorship-{out.name}",
            dry_run=os.environ.get("ROTORSHIP_DRY_RUN") == "1",
            shared_group=case.value("coupling.shared_group"), resume=resume))
    # exchange: made by rotorship-session, 0700 whatever the umask
    session = find_program("rotorship-session")
    group = case.value("coupling.shared_group")
    r = subprocess.run([str(session), "create", "--dir", str(exchange), "--step",
                        repr(case.value("coupling.step")), "--case-file", str(case_path)] +
                       (["--shared-group", str(group)] if group else []) + resume_session,
                       capture_output=True, text=True)
    if r.returncode != 0:
        fail(f"could not create the exchange session: {r.stderr.strip()}")
    print(f"rotorship: exchange {exchange}, run {r.stdout.strip()}", file=sys.stderr)
    restart.record_session(out, r.stdout.strip(), resume.run if resume else "-", resume.step if resume else 0)
    env = dict(os.environ, ROTORSHIP_BUILD_DIR=str(BUILD))
    with open(out / "cfd.log", "a" if resume else "w") as cfd_log:
        cfd = child_signals.track(subprocess.Popen([str(TOP / "tools" / "launch-cfd"), str(case_path), "--exchange", str(exchange),
                                "--out", str(out / "cfd"), "--ranks", str(args.ranks),
                                "--mesh-cache", str(mesh_cache())] +
                               (["--restart", str(resume.cfd)] if resume else []),
                               stdout=cfd_log, stderr=subprocess.STDOUT, env=env))
        duration, trim, _ = coupled_times(case)
        with progress.Monitor("two-way", duration, cfd_log=out / "cfd.log", spin_up=trim,
                              flightsim_log=out / "flightsim.log") as mon:
            rc_fs = run([TOP / "tools" / "launch-flightsim", case_path, "--exchange", exchange, "--out", out] +
                        (["--restart", resume.flightsim] if resume else []),
                        out / "flightsim.log", monitor=mon, append=bool(resume), peer=cfd, peer_name="the CFD")
        if rc_fs != 0:
            # A flight sim that stopped early leaves the CFD waiting (it reports the
            # peer's exit itself within its peer timeout); do not wait that long.
            time.sleep(PEER_GRACE)
            if cfd.poll() is None:
                cfd.send_signal(signal.SIGTERM)
        rc_cfd = cfd.wait()
    tail = (out / "cfd.log").read_text(errors="replace").splitlines()
    print("rotorship: last lines of the CFD's log:\n  " + "\n  ".join(tail[-6:]), file=sys.stderr)
    if rc_fs != 0 or rc_cfd != 0:
        print(f"rotorship: two-way run failed: flightsim exit {rc_fs}, cfd exit {rc_cfd}; logs in {out}",
              file=sys.stderr)
        print_resume_hint(case_path, out, args)
        sys.exit(1)


def print_resume_hint(case_path, out, args):
    """The one command that resumes a failed two-way run, if both sides have a step."""
    try:
        point = restart.find_resume_point(case_path, out)
    except restart.RestartError as e:
        print(f"rotorship: it cannot be resumed yet: {e}", file=sys.stderr)
        return
    print(f"rotorship: resume it from coupling step {point.step} with:\n  "
          f"{restart.resume_command(case_path, out, args.ranks)}", file=sys.stderr)


def main():
    child_signals.install()
    ap = argparse.ArgumentParser(prog="tools/rotorship", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="command", required=True)
    r = sub.add_parser("run", help="run a case", formatter_class=argparse.RawDescriptionHelpFormatter,
                       epilog="""resuming a two-way run:
  Both programs checkpoint every coupling.checkpoint_interval coupling steps
  (default 100; RUN_DIR/checkpoints/flightsim/step_N.ckpt, RUN_DIR/cfd/checkpoints/step_N/),
  and when a run stops on an error or signal. After a failure, a kill, a node
  loss or the job's time limit:
    tools/rotorship run CASE.yaml --restart RUN_DIR [--ranks N] [--slurm ...]
  resumes in RUN_DIR from the latest step both sides have (any rank count),
  appending to history.csv, cfd/probes.csv and the logs: the result is the
  uninterrupted run's. A checkpoint of another case file, of another run or a
  step only one side has is refused, naming what does not match.""")
    r.add_argument("case", type=Path)
    r.add_argument("--mode", choices=["none", "one-way", "two-way"],
                   help="coupling mode (default: the case's coupling.mode)")
    r.add_argument("--out", type=Path, help="output directory (default runs/<name>-<mode>-<time>)")
    r.add_argument("--ranks", type=int, default=os.cpu_count() or 1, help="CFD MPI ranks")
    r.add_argument("--slurm", action="store_true",
                   help="two-way: submit the run to Slurm as one batch job (ranks + 1 tasks; tools/runner/slurm.py)")
    r.add_argument("--nodes", type=int, help="--slurm: nodes of the allocation (default: Slurm's choice)")
    r.add_argument("--sbatch-args", default="",
                   help="--slurm: more sbatch options, e.g. '--partition=x --time=2:00:00'")
    r.add_argument("--mpi-launch", default=slurm.DEFAULT_MPI_LAUNCH,
                   help="--slurm: how the batch script starts the CFD's ranks (default '%(default)s'; or 'mpirun')")
    r.add_argument("--wait", action="store_true", help="--slurm: return when the job ends, with its status")
    r.add_argument("--restart", type=Path, metavar="RUN_DIR",
                   help="two-way: resume the run in RUN_DIR from the latest coupling step both programs "
                        "checkpointed (see below)")
    c = sub.add_parser("check", help="validate a case file")
    c.add_argument("case", type=Path)
    sub.add_parser("case-doc", help="print the case-file reference")
    st = sub.add_parser("study", help="run several coupling modes of a case and compare them (figures, report.md)")
    st.add_argument("case", type=Path)
    st.add_argument("--modes", default="none,one-way,two-way", help="comma-separated (default: all three)")
    st.add_argument("--out", type=Path, help="study folder (default runs/study-<name>; re-runs reuse finished modes)")
    st.add_argument("--ranks", type=int, default=os.cpu_count() or 1, help="CFD MPI ranks")
    cm = sub.add_parser("compare", help="several studies side by side: one row of D_c, index_in and wall "
                                        "times per study folder (study_table.py)")
    cm.add_argument("studies", type=Path, nargs="+", help="study folders (tools/rotorship study --out)")
    cm.add_argument("--out", type=Path, help="also write the table to this file (markdown)")
    args = ap.parse_args()

    if args.command == "compare":
        import study_table
        try:
            text = study_table.table(args.studies)
        except study_table.StudyTableError as e:
            fail(str(e))
        if args.out:
            from atomic_file import write_atomic
            write_atomic(args.out, text)
        print(text, end="")
        return
    if args.command == "case-doc":
        sys.exit(subprocess.run([str(find_program("rotorship-case-doc"))]).returncode)
    case_path = args.case.resolve()
    if not case_path.exists():
        fail(f"{args.case}: no such case file")
    case = read_case(case_path)
    if args.command == "check":
        print(f"{case_path}: valid")
        print(f"rotorship: {args.case}: valid")
        return
    if args.command == "study":
        import study
        try:
            modes = study.parse_modes(args.modes)
        except ValueError as e:
            fail(str(e))
        name = case.value("case.name")
        duration, trim, spin_up = coupled_times(case)
        try:
            sys.exit(study.run_study(case_path, name, modes, (args.out or TOP / "runs" / f"study-{name}").resolve(),
                                     args.ranks, Path(__file__).resolve(), airwake_study_dir(case),
                                     duration, trim, spin_up, study.FlowPlane.of_case(case)))
        except (output_csv.OutputFormatError, study.metrics.MetricError) as e:
            fail(f"study {name}: {e}")
    mode = args.mode or case.value("coupling.mode")
    if args.slurm and mode != "two-way":
        fail(f"--slurm submits two-way runs; this run's mode is {mode}")
    name = case.value("case.name")
    resume = None
    if args.restart:
        if mode != "two-way":
            fail(f"--restart resumes two-way runs; this run's mode is {mode}")
        if args.out and args.out.resolve() != args.restart.resolve():
            fail("--restart RUN_DIR resumes in RUN_DIR: give no other --out")
        out = args.restart.resolve()
        try:
            resume = restart.find_resume_point(case_path, out)
        except restart.RestartError as e:
            fail(f"cannot resume: {e}")
    else:
        stamp = datetime.datetime.now().strftime("%Y%m%d-%H%M%S")
        out = (args.out or TOP / "runs" / f"{name}-{mode}-{stamp}").resolve()
        out.mkdir(parents=True, exist_ok=True, mode=0o750)  # not writable by others, whatever the umask
        shutil.copy(case_path, out / "case.yaml")
    print(f"rotorship: case {name}, mode {mode}, output {out}", file=sys.stderr)
    t0 = time.time()
    {"none": lambda: run_none(case_path, case, out, args),
     "one-way": lambda: run_one_way(case_path, case, out, args),
     "two-way": lambda: run_two_way(case_path, case, out, args, resume)}[mode]()
    print(f"rotorship: done in {time.time() - t0:.0f} s; results in {out}", file=sys.stderr)
    for f in sorted(out.glob("*.csv")) + sorted(out.glob("*.png")) + sorted(out.glob("cfd/*.csv")):
        print(f"  {f}")


if __name__ == "__main__":
    main()

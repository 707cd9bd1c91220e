#!/usr/bin/env python3
"""tools/runner/rotorship.py run(..., peer=...): a peer that exits non-zero
stops the running program after PEER_GRACE s (a CFD that dies without its
exit file must not leave the flight simulation waiting its startup_timeout);
a program that stops on its own in the grace period keeps its own status; a
peer that exits 0 changes nothing.
    run_runner_peer_stop.py PROJECT_SOURCE_DIR"""
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(sys.argv[1]) / "tools" / "runner"))
import rotorship  # noqa: E402

failures = []


def case(name, peer_cmd, cmd, want_rc, t_min, t_max):
    with tempfile.TemporaryDirectory() as d:
        peer = subprocess.Popen(peer_cmd)
        start = time.monotonic()
        rc = rotorship.run(cmd, Path(d) / "log", peer=peer, peer_name="the peer")
        t = time.monotonic() - start
        peer.wait()
    ok = rc == want_rc and t_min <= t <= t_max
    print(f"{'ok' if ok else 'FAIL'}: {name}: exit {rc} after {t:.1f} s (want {want_rc} in [{t_min}, {t_max}] s)")
    if not ok:
        failures.append(name)


g = rotorship.PEER_GRACE
case("a failing peer stops a waiting program", ["sh", "-c", "exit 3"], ["sleep", "60"], -15, g, g + 10)
case("a program that stops on its own keeps its status", ["sh", "-c", "exit 3"], ["sh", "-c", "sleep 1; exit 7"],
     7, 0.9, g)
case("a peer that exits 0 changes nothing", ["true"], ["sh", "-c", "sleep 1; exit 0"], 0, 0.9, g)
sys.exit(1 if failures else 0)

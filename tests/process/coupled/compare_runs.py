#!/usr/bin/env python3
"""Compares a resumed two-way run with the uninterrupted one, both sides:
  flight simulation: history.csv row by row (same times, no gap, no repeated
    row) and the final state (checkpoints/flightsim/step_<last>.ckpt, written
    at the end of the run: state vector and pilot integrators, bit for bit);
  CFD: cfd/probes.csv row by row, and the final flow (cfd/checkpoint/rank_*.bin,
    every cell's conserved state matched by global cell id, so runs on
    different rank counts compare).
Prints the largest differences; exits 1 if one exceeds the tolerance
(relative to each quantity's scale; 0 demands bit-for-bit).
  compare_runs.py REFERENCE_DIR RESUMED_DIR TOLERANCE
"""
import csv
import struct
import sys
from pathlib import Path


def read_csv(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    return rows[0], [[float(x) for x in r] for r in rows[1:]]


def rows_diff(name, a_path, b_path, time_col):
    ha, a = read_csv(a_path)
    hb, b = read_csv(b_path)
    if ha != hb:
        return f"{name}: headers differ", float("inf")
    times_a = [r[time_col] for r in a]
    times_b = [r[time_col] for r in b]
    if times_a != times_b:
        dup = len(times_b) - len(set(times_b))
        return (f"{name}: rows at other times ({len(a)} rows vs {len(b)}; {dup} repeated times in the resumed run)",
                float("inf"))
    worst = 0.0
    where = ""
    for ra, rb in zip(a, b):
        for j, (x, y) in enumerate(zip(ra, rb)):
            d = abs(x - y) / max(abs(x), abs(y), 1e-300) if x != y else 0.0
            if d > worst:
                worst, where = d, f" (column {ha[j]} at {ha[time_col]} {ra[time_col]})"
    return f"{name}: {len(a)} rows, same times; largest relative difference {worst:.3e}{where}", worst


def ckpt_lists(path):
    out = {}
    for line in Path(path).read_bytes().split(b"history_bytes=", 1)[0].decode().splitlines():
        if line.startswith(("state=", "pilot=")):
            k, v = line.split("=", 1)
            out[k] = [float.fromhex(x) for x in v.split()[1:]]
    return out


def final_flightsim(a_dir, b_dir):
    def last(d):
        files = sorted((Path(d) / "checkpoints" / "flightsim").glob("step_*.ckpt"))
        return files[-1]
    fa, fb = last(a_dir), last(b_dir)
    if fa.name != fb.name:
        return f"flight sim: final checkpoints at different steps ({fa.name}, {fb.name})", float("inf")
    la, lb = ckpt_lists(fa), ckpt_lists(fb)
    worst, bits = 0.0, 0
    for key in ("state", "pilot"):
        for x, y in zip(la[key], lb[key]):
            if x != y:
                bits += 1
                worst = max(worst, abs(x - y) / max(abs(x), abs(y), 1e-300))
    n = len(la["state"]) + len(la["pilot"])
    return (f"flight sim: final state ({fa.name}, {n} values): {bits} differ, largest relative difference "
            f"{worst:.3e}"), worst


def read_flow(d):
    cells = {}
    for p in sorted(Path(d).glob("rank_*.bin")):
        data = p.read_bytes()
        magic = data[:8]
        ranks, rank, n_owned, global_cells, step = struct.unpack_from("<5q", data, 8)
        off = 8 + 5 * 8 + 8
        if magic == b"RSCFDCK2":
            off += 16
        gids = struct.unpack_from(f"<{n_owned}q", data, off)
        off += 8 * n_owned
        vals = struct.unpack_from(f"<{5 * n_owned}d", data, off)
        for i, g in enumerate(gids):
            cells[g] = vals[5 * i:5 * i + 5]
    return cells


def final_flow(a_dir, b_dir):
    ca, cb = read_flow(Path(a_dir) / "cfd" / "checkpoint"), read_flow(Path(b_dir) / "cfd" / "checkpoint")
    if set(ca) != set(cb) or not ca:
        return f"cfd: final flows of other cells ({len(ca)} vs {len(cb)})", float("inf")
    # Scales: density, momentum (rho a), energy (rho E): relative to the field's largest magnitude.
    scale = [max(abs(v[q]) for v in ca.values()) for q in range(5)]
    worst, bits = 0.0, 0
    for g, va in ca.items():
        for q in range(5):
            if va[q] != cb[g][q]:
                bits += 1
                worst = max(worst, abs(va[q] - cb[g][q]) / scale[q])
    return (f"cfd: final flow ({len(ca)} cells x 5): {bits} values differ, largest difference {worst:.3e} "
            "of each variable's largest magnitude"), worst


def main():
    a, b, tol = sys.argv[1], sys.argv[2], float(sys.argv[3])
    status = 0
    for line, worst in (rows_diff("flight sim: history.csv", Path(a) / "history.csv", Path(b) / "history.csv", 0),
                        final_flightsim(a, b),
                        rows_diff("cfd: probes.csv", Path(a) / "cfd" / "probes.csv", Path(b) / "cfd" / "probes.csv", 1),
                        final_flow(a, b)):
        ok = worst <= tol
        print(("   " if ok else "FAIL ") + line)
        status |= 0 if ok else 1
    sys.exit(status)


if __name__ == "__main__":
    main()

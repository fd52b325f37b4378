#!/usr/bin/env python3
"""Stream-mode benchmark of the gimbal CLI: rows per second, csv in -> csv out, one process.

Generates N random rotations (uniform quaternions, numpy, fixed seed) written in full precision
as csv in each input representation, then times `gimbal convert --from A --to B < in > out`
(best of --repeat runs, wall clock, output to a file in a temporary directory) and prints
rows/s for each conversion. The issue's bar: matrix -> euler:ZYX >= 1,000,000 rows/s.

usage: stream_bench.py --gimbal build/apps/cli/gimbal [--rows 1000000] [--repeat 3]
"""
import argparse
import os
import subprocess
import sys
import tempfile
import time

import numpy as np

BAR = 1_000_000  # rows/s for matrix -> euler:ZYX (issue 4)

CASES = [  # (from, to); the first is the bar
    ("matrix", "euler:ZYX"),
    ("matrix", "quat"),
    ("quat", "matrix"),
    ("euler:ZYX", "matrix"),
    ("euler:zxz", "quat:xyzw"),
    ("quat", "rotvec"),
]


def rotations(n, seed):
    rng = np.random.default_rng(seed)
    q = rng.normal(size=(n, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    q[q[:, 0] < 0] *= -1
    w, x, y, z = q.T
    m = np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
                  2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
                  2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], axis=1)
    return q, m


def zyx_angles(m):
    # R = Rz(a1) Ry(a2) Rx(a3): r31 = -sin a2, r32/r33 and r21/r11 give a3 and a1.
    a2 = np.arctan2(-m[:, 6], np.hypot(m[:, 7], m[:, 8]))
    return np.stack([np.arctan2(m[:, 3], m[:, 0]), a2, np.arctan2(m[:, 7], m[:, 8])], axis=1)


def write_csv(path, a):
    with open(path, "w") as f:
        f.write("\n".join(",".join(map(repr, row)) for row in a.tolist()))
        f.write("\n")


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--gimbal", required=True)
    p.add_argument("--rows", type=int, default=1_000_000)
    p.add_argument("--repeat", type=int, default=3)
    args = p.parse_args()

    q, m = rotations(args.rows, 20261212)
    inputs = {"matrix": m, "quat": q, "euler:ZYX": zyx_angles(m),
              "euler:zxz": np.random.default_rng(7).uniform(-3, 3, size=(args.rows, 3))}
    with tempfile.TemporaryDirectory() as tmp:
        files = {}
        for rep, a in inputs.items():
            files[rep] = os.path.join(tmp, rep.replace(":", "_") + ".csv")
            write_csv(files[rep], a)
        out_path = os.path.join(tmp, "out.csv")
        print(f"gimbal stream benchmark: {args.rows} rows, csv -> csv, best of {args.repeat}, one process")
        print(f"{'conversion':28} {'rows/s':>12} {'MB/s in':>9} {'seconds':>8}")
        bar_ok = True
        for src, dst in CASES:
            best = float("inf")
            for _ in range(args.repeat):
                with open(files[src], "rb") as fin, open(out_path, "wb") as fout:
                    t0 = time.perf_counter()
                    r = subprocess.run([args.gimbal, "convert", "--from", src, "--to", dst,
                                        "--format", "csv"], stdin=fin, stdout=fout)
                    best = min(best, time.perf_counter() - t0)
                if r.returncode != 0:
                    sys.exit(f"gimbal failed on {src} -> {dst}: status {r.returncode}")
            with open(out_path, "rb") as f:
                n_out = sum(1 for _ in f)
            if n_out != args.rows:
                sys.exit(f"{src} -> {dst}: {n_out} output rows for {args.rows} input rows")
            rate = args.rows / best
            mb = os.path.getsize(files[src]) / best / 1e6
            print(f"{src + ' -> ' + dst:28} {rate:12,.0f} {mb:9.0f} {best:8.3f}")
            if (src, dst) == CASES[0]:
                bar_ok = rate >= BAR
        verdict = "met" if bar_ok else "NOT met"
        print(f"bar: matrix -> euler:ZYX >= {BAR:,} rows/s: {verdict}")


if __name__ == "__main__":
    main()

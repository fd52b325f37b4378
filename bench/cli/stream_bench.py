#!/usr/bin/env python3
"""Stream-mode benchmark of the gimbal CLI: rows per second, csv in -> csv out, one process.

Generates N random rotations (uniform quaternions, numpy, fixed seed) written in full precision
as csv in each input representation, then times `gimbal convert --from A --to B < in > out`
(best of --repeat runs, wall clock, output to a file in a temporary directory) and prints
rows/s for each conversion, by wall clock and by the process's own CPU time (user + sys: on a
machine shared with other work, the scheduler's share drops out of it; one process, one core). Targets: matrix -> euler:ZYX >= 1,000,000 rows/s, and the same for a
log with a header and a timestamp column (t,qx,qy,qz,qw) read with --columns and --keep-rest.

usage: stream_bench.py --gimbal build/apps/cli/gimbal [--rows 1000000] [--repeat 3]
"""
import argparse
import os
import resource
import subprocess
import sys
import tempfile
import time

import numpy as np

TARGET = 1_000_000  # rows/s required of matrix -> euler:ZYX

LOG_ARGS = ["--columns", "qx,qy,qz,qw", "--keep-rest"]
CASES = [  # (from, to, input file, extra arguments); those in TARGETED must reach TARGET rows/s
    ("matrix", "euler:ZYX", "matrix", []),
    ("matrix", "quat", "matrix", []),
    ("quat", "matrix", "quat", []),
    ("euler:ZYX", "matrix", "euler:ZYX", []),
    ("euler:zxz", "quat:xyzw", "euler:zxz", []),
    ("quat", "rotvec", "quat", []),
    ("quat:xyzw", "euler:ZYX", "log", LOG_ARGS),
    ("quat:xyzw", "euler:ZYX", "log", LOG_ARGS + ["--continuous"]),
]
TARGETED = {0, 6}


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


def write_csv(path, a, header=None):
    with open(path, "w") as f:
        if header:
            f.write(header + "\n")
        f.write("\n".join(",".join(map(repr, row)) for row in a.tolist()))
        f.write("\n")


def write_log(path, q):
    """A ROS-style log: header, timestamp (100 Hz, 6 decimals), quaternion x y z w."""
    t = np.arange(len(q)) * 0.01
    with open(path, "w") as f:
        f.write("t,qx,qy,qz,qw\n")
        f.write("\n".join(f"{ti:.6f}," + ",".join(map(repr, row))
                          for ti, row in zip(t.tolist(), q[:, [1, 2, 3, 0]].tolist())))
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
        files["log"] = os.path.join(tmp, "log.csv")
        write_log(files["log"], q)
        out_path = os.path.join(tmp, "out.csv")
        print(f"gimbal stream benchmark: {args.rows} rows, csv -> csv, best of {args.repeat}, one process")
        print(f"{'conversion':62} {'rows/s':>12} {'cpu rows/s':>12} {'MB/s in':>9} {'seconds':>8}")
        verdicts = []
        for i, (src, dst, file, extra) in enumerate(CASES):
            best = best_cpu = float("inf")
            for _ in range(args.repeat):
                with open(files[file], "rb") as fin, open(out_path, "wb") as fout:
                    c0 = resource.getrusage(resource.RUSAGE_CHILDREN)
                    t0 = time.perf_counter()
                    r = subprocess.run([args.gimbal, "convert", "--from", src, "--to", dst,
                                        "--format", "csv"] + extra, stdin=fin, stdout=fout)
                    best = min(best, time.perf_counter() - t0)
                    c1 = resource.getrusage(resource.RUSAGE_CHILDREN)
                    best_cpu = min(best_cpu, (c1.ru_utime - c0.ru_utime) + (c1.ru_stime - c0.ru_stime))
                if r.returncode != 0:
                    sys.exit(f"gimbal failed on {src} -> {dst}: status {r.returncode}")
            with open(out_path, "rb") as f:
                n_out = sum(1 for _ in f)
            want = args.rows + (1 if file == "log" else 0)  # the header row
            if n_out != want:
                sys.exit(f"{src} -> {dst}: {n_out} output rows for {want} expected")
            rate = args.rows / best
            mb = os.path.getsize(files[file]) / best / 1e6
            label = f"{src} -> {dst}" + (f" ({file}: {' '.join(extra)})" if file == "log" else "")
            cpu_rate = args.rows / best_cpu
            print(f"{label:62} {rate:12,.0f} {cpu_rate:12,.0f} {mb:9.0f} {best:8.3f}")
            if i in TARGETED:
                verdicts.append(f"{label} >= {TARGET:,} rows/s: wall {'met' if rate >= TARGET else 'NOT met'}, "
                                f"cpu {'met' if cpu_rate >= TARGET else 'NOT met'}")
        for v in verdicts:
            print("target: " + v)


if __name__ == "__main__":
    main()

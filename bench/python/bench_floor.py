#!/usr/bin/env python3
"""Every public gimbal rotation function that has a SciPy counterpart, against SciPy and
against the machine's streaming floor, in one run (issue 24's table).

    PYTHONPATH=build/python /usr/bin/python3 bench/python/bench_floor.py [--n 1000000]
    bash bench/python/run.sh bench_floor.py      # Debian's SciPy 1.10, then the PyPI pins

For each function, at N rotations (default 10^6, float64, one thread, gimbal's defaults:
input check on):

  SciPy     the whole user operation in scipy.spatial.transform (Rotation.from_matrix(R)
            .as_euler(seq) etc.), best of --scipy-repeats
  gimbal    the function returning a new array (its allocation and first-touch page faults
            included), best of --repeats
  out=      the same writing into a preallocated array (out=), best of --repeats
  floor     the function's streaming floor: (bytes read + bytes written) / B, where B is the
            bandwidth of a large np.copyto (64 MiB to 64 MiB, preallocated, counted as bytes
            read + bytes written), timed --repeats times among the row's own calls, best

and the ratios SciPy / gimbal, SciPy / out= and out= / floor. A row meets issue 24's bar when
SciPy / gimbal >= 10 or out= / floor <= 1.5 ("bar" column). Every figure is wall time; gimbal's
two calls and the copy of a row are interleaved round robin so that load from other processes
hits them alike; SciPy runs just before them, with more repeats on its fast rows (up to 15,
about 1 s).
"""

import argparse
import os
import platform
import sys
import time

# Python puts this script's folder first on sys.path; drop it so `import gimbal` finds the
# built or installed package.
_here = os.path.dirname(os.path.abspath(__file__))
sys.path = [p for p in sys.path if os.path.abspath(p or ".") != _here]

import numpy as np
import scipy
from scipy.spatial.transform import Rotation

import gimbal

clock = time.perf_counter


def cpu_model():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def copy_bandwidth(repeats=5, mib=64):
    """Bytes per second of np.copyto between two preallocated arrays of `mib` MiB, counting
    the bytes read and the bytes written."""
    n = (mib << 20) // 8
    src = np.ones(n)
    dst = np.empty(n)
    np.copyto(dst, src)
    best = float("inf")
    for _ in range(repeats):
        t0 = clock()
        np.copyto(dst, src)
        best = min(best, clock() - t0)
    return 2 * src.nbytes / best


def timed(fn):
    t0 = clock()
    fn()
    return clock() - t0


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--n", type=int, default=1_000_000)
    ap.add_argument("--repeats", type=int, default=15)
    ap.add_argument("--scipy-repeats", type=int, default=3)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--only", default="", help="comma-separated substrings of row names")
    ap.add_argument("--markdown", action="store_true", help="print the table as Markdown")
    args = ap.parse_args()
    n = args.n

    rng = np.random.default_rng(args.seed)

    def unit_quats(m):
        q = rng.standard_normal((m, 4))
        return q / np.linalg.norm(q, axis=1, keepdims=True)

    q = unit_quats(n)
    q2 = unit_quats(n)
    R = Rotation.from_quat(q).as_matrix()
    R2 = Rotation.from_quat(q2).as_matrix()
    ang = Rotation.from_quat(q).as_euler("ZYX")
    rv = Rotation.from_quat(q).as_rotvec()
    v = rng.standard_normal((n, 3))
    axis = rv / np.linalg.norm(rv, axis=1, keepdims=True)
    angle = np.linalg.norm(rv, axis=1)
    q1 = q[:1].copy()
    w = rng.uniform(0.5, 1.5, n)
    t = np.full(n, 0.3)
    sr, sr2 = Rotation.from_quat(q), Rotation.from_quat(q2)

    def s_slerp():
        a, b = Rotation.from_quat(q), Rotation.from_quat(q2)
        return (a * Rotation.from_rotvec((a.inv() * b).as_rotvec() * 0.3)).as_quat()

    # name, gimbal(out), SciPy, bytes read, bytes written, out shape (None: out= not offered)
    F = 8
    rows = [
        ("matrix -> euler ZYX", lambda out=None: gimbal.matrix_to_euler(R, "ZYX", out=out),
         lambda: Rotation.from_matrix(R).as_euler("ZYX"), 9 * F, 3 * F, (n, 3)),
        ("euler ZYX -> matrix", lambda out=None: gimbal.euler_to_matrix(ang, "ZYX", out=out),
         lambda: Rotation.from_euler("ZYX", ang).as_matrix(), 3 * F, 9 * F, (n, 3, 3)),
        ("matrix -> quat", lambda out=None: gimbal.matrix_to_quaternion(R, out=out),
         lambda: Rotation.from_matrix(R).as_quat(), 9 * F, 4 * F, (n, 4)),
        ("quat -> euler ZYX", lambda out=None: gimbal.quaternion_to_euler(q, "ZYX", out=out),
         lambda: Rotation.from_quat(q).as_euler("ZYX"), 4 * F, 3 * F, (n, 3)),
        ("euler ZYX -> quat", lambda out=None: gimbal.euler_to_quaternion(ang, "ZYX", out=out),
         lambda: Rotation.from_euler("ZYX", ang).as_quat(), 3 * F, 4 * F, (n, 4)),
        ("quat -> matrix", lambda out=None: gimbal.quaternion_to_matrix(q, out=out),
         lambda: Rotation.from_quat(q).as_matrix(), 4 * F, 9 * F, (n, 3, 3)),
        ("rotvec -> matrix", lambda out=None: gimbal.rotvec_to_matrix(rv, out=out),
         lambda: Rotation.from_rotvec(rv).as_matrix(), 3 * F, 9 * F, (n, 3, 3)),
        ("matrix -> rotvec", lambda out=None: gimbal.matrix_to_rotvec(R, out=out),
         lambda: Rotation.from_matrix(R).as_rotvec(), 9 * F, 3 * F, (n, 3)),
        ("rotvec -> quat", lambda out=None: gimbal.rotvec_to_quaternion(rv, out=out),
         lambda: Rotation.from_rotvec(rv).as_quat(), 3 * F, 4 * F, (n, 4)),
        ("quat -> rotvec", lambda out=None: gimbal.quaternion_to_rotvec(q, out=out),
         lambda: Rotation.from_quat(q).as_rotvec(), 4 * F, 3 * F, (n, 3)),
        ("axis-angle -> matrix", lambda out=None: gimbal.axis_angle_to_matrix(axis, angle, out=out),
         lambda: Rotation.from_rotvec(axis * angle[:, None]).as_matrix(), 4 * F, 9 * F, (n, 3, 3)),
        ("matrix -> axis-angle", lambda out=None: gimbal.matrix_to_axis_angle(R),
         lambda: Rotation.from_matrix(R).as_rotvec(), 9 * F, 4 * F, None),
        ("apply quat (N, N)", lambda out=None: gimbal.apply(q, v, out=out),
         lambda: Rotation.from_quat(q).apply(v), 7 * F, 3 * F, (n, 3)),
        ("apply quat (1, N)", lambda out=None: gimbal.apply(q1, v, out=out),
         lambda: Rotation.from_quat(q1[0]).apply(v), 3 * F, 3 * F, (n, 3)),
        ("apply matrix (N, N)", lambda out=None: gimbal.apply(R, v, out=out),
         lambda: Rotation.from_matrix(R).apply(v), 12 * F, 3 * F, (n, 3)),
        ("apply quat inverse", lambda out=None: gimbal.apply(q, v, inverse=True, out=out),
         lambda: Rotation.from_quat(q).apply(v, inverse=True), 7 * F, 3 * F, (n, 3)),
        ("inverse quat", lambda out=None: gimbal.inverse(q, out=out),
         lambda: Rotation.from_quat(q).inv().as_quat(), 4 * F, 4 * F, (n, 4)),
        ("inverse matrix", lambda out=None: gimbal.inverse(R, out=out),
         lambda: Rotation.from_matrix(R).inv().as_matrix(), 9 * F, 9 * F, (n, 3, 3)),
        ("compose quat", lambda out=None: gimbal.compose(q, q2, out=out),
         lambda: (Rotation.from_quat(q) * Rotation.from_quat(q2)).as_quat(), 8 * F, 4 * F, (n, 4)),
        ("compose matrix", lambda out=None: gimbal.compose(R, R2, out=out),
         lambda: (Rotation.from_matrix(R) * Rotation.from_matrix(R2)).as_matrix(), 18 * F, 9 * F,
         (n, 3, 3)),
        ("geodesic distance quat", lambda out=None: gimbal.geodesic_distance(q, q2, out=out),
         lambda: (Rotation.from_quat(q).inv() * Rotation.from_quat(q2)).magnitude(), 8 * F, F,
         (n,)),
        ("slerp quat t=0.3", lambda out=None: gimbal.slerp(q, q2, 0.3), s_slerp, 8 * F, 4 * F,
         None),
        ("mean quat", lambda out=None: gimbal.mean(q, out=out),
         lambda: Rotation.from_quat(q).mean().as_quat(), 4 * F, 0, (4,)),
        ("mean quat weighted", lambda out=None: gimbal.mean(q, w, out=out),
         lambda: Rotation.from_quat(q).mean(weights=w).as_quat(), 5 * F, 0, (4,)),
        ("mean matrix", lambda out=None: gimbal.mean(R, out=out),
         lambda: Rotation.from_matrix(R).mean().as_matrix(), 9 * F, 0, (3, 3)),
    ]
    if args.only:
        keys = [k.strip() for k in args.only.split(",") if k.strip()]
        rows = [r for r in rows if any(k in r[0] for k in keys)]

    print(f"gimbal {gimbal.__version__} (batch target {gimbal.batch_target()}), SciPy "
          f"{scipy.__version__}, NumPy {np.__version__}, Python {platform.python_version()}")
    print(f"CPU: {cpu_model()}, {os.cpu_count()} CPUs; load average before "
          f"{os.getloadavg()[0]:.2f}; N = {n}, float64, one thread, best of {args.repeats} "
          f"(SciPy: {args.scipy_repeats}), wall clock")
    bw_first = copy_bandwidth()
    print(f"np.copyto bandwidth (64 MiB, read + written): {bw_first / 1e9:.1f} GB/s before the "
          f"rows; each row's floor uses the best copy timed among its own calls\n")
    head = ["function", "SciPy ms", "gimbal ms", "out= ms", "floor ms", "SciPy/gimbal",
            "SciPy/out=", "out=/floor", "bar"]
    if args.markdown:
        print("| " + " | ".join(head) + " |")
        print("|" + "|".join(["---"] + ["---:"] * (len(head) - 2) + ["---"]) + "|")
    else:
        fmt = "{:<24}{:>10}{:>11}{:>9}{:>10}{:>14}{:>12}{:>12}  {}"
        print(fmt.format(*head))
        print("-" * 106)
    met = 0
    n_copy = (64 << 20) // 8
    csrc, cdst = np.ones(n_copy), np.empty(n_copy)
    np.copyto(cdst, csrc)

    def copy():
        np.copyto(cdst, csrc)

    for name, g, s, bin_, bout, oshape in rows:
        out = np.empty(oshape) if oshape is not None else None
        g()  # warm-up: code, the input's pages
        if out is not None:
            g(out)
        t_s = timed(s)
        # SciPy: --scipy-repeats, more for the fast rows (up to 15, about 1 s of SciPy calls).
        s_reps = max(args.scipy_repeats, min(15, int(1.0 / max(t_s, 1e-3))))
        for _ in range(s_reps - 1):
            t_s = min(t_s, timed(s))
        # gimbal round robin with the copy that sets the floor: load from other processes (and
        # their use of the memory bus) hits the three alike. SciPy runs apart, before: its
        # temporaries change the heap, after which a fresh 32 MB array came from new pages
        # (inverse quat: 3.8 ms alone, 10.6 ms with SciPy calls in between).
        t_g = t_o = t_c = float("inf")
        for _ in range(args.repeats):
            t_c = min(t_c, timed(copy))
            t_g = min(t_g, timed(g))
            if out is not None:
                t_o = min(t_o, timed(lambda: g(out)))
        bw = 2 * csrc.nbytes / t_c
        floor = (bin_ + bout) * n / bw
        r_g = t_s / t_g
        r_o = t_s / t_o if out is not None else float("nan")
        f_o = t_o / floor if out is not None else float("nan")
        ok = r_g >= 10 or (out is not None and f_o <= 1.5)
        met += ok
        cells = [name, f"{t_s * 1e3:.1f}", f"{t_g * 1e3:.2f}",
                 f"{t_o * 1e3:.2f}" if out is not None else "-", f"{floor * 1e3:.2f}",
                 f"{r_g:.1f}x", f"{r_o:.1f}x" if out is not None else "-",
                 f"{f_o:.2f}" if out is not None else "-", "yes" if ok else "NO"]
        if args.markdown:
            print("| " + " | ".join(cells) + " |")
        else:
            print(fmt.format(*cells))
    print(f"\n{met} of {len(rows)} rows meet the bar (SciPy/gimbal >= 10 or out=/floor <= 1.5); "
          f"load average after {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()

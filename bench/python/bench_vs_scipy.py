#!/usr/bin/env python3
"""gimbal vs scipy.spatial.transform.Rotation, one run, the same arrays, N rotations (default
10^6), and the Python wrapper's cost over the raw C++ batch call.

    PYTHONPATH=build/python /usr/bin/python3 bench/python/bench_vs_scipy.py [--n 1000000] [--repeats 5]
    bash bench/python/run.sh      # the same with Debian's SciPy and with the PyPI one, one after the other

Every gimbal call runs with its default input check on (matrices and quaternions tested
against the tolerance policy inside the batch engine), and "raw" times the C++ batch call with
the same check (_time_batch(checked=True)). The toolkit rows (apply, compose, ...) call the
batch engine's rotation operations but have no raw-call column here; bench_floor.py times
every function against SciPy and the streaming floor, with and without out=.

Each figure is the best of --repeats calls (SciPy: --scipy-repeats). SciPy times the whole user
operation (Rotation.from_matrix(R).as_euler(seq) etc.), as a SciPy user must write it.
"gimbal" is the public function returning a new array, "out=" the same writing into a
preallocated array. "raw" is gimbal._gimbal._time_batch: the C++ batch call alone, timed in C++
on the same input, writing into the same preallocated array as "out=" ("raw"), or into a new
NumPy array allocated and freed per call ("raw new": the allocation and first-touch page faults
any function returning a new array pays).
The wrapper's overhead (argument checks, the NaN/Inf scan, chunking, the Python call) is
  new array:  gimbal / (raw new) - 1        out=:  (out=) / raw - 1
and the target is < 10 %.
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
from gimbal import _gimbal


CLOCKS = {"wall": time.perf_counter, "cpu": time.thread_time}
clock = time.perf_counter


def best(fn, repeats):
    times = []
    for _ in range(repeats):
        t0 = clock()
        fn()
        times.append(clock() - t0)
    return min(times)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--n", type=int, default=1_000_000)
    ap.add_argument("--repeats", type=int, default=10)
    ap.add_argument("--scipy-repeats", type=int, default=2)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--dtype", choices=["float64", "float32"], default="float64",
                    help="gimbal's dtype (SciPy always computes in float64)")
    ap.add_argument("--clock", choices=["wall", "cpu"], default="wall",
                    help="wall time, or this thread's CPU time (steadier on a shared machine; "
                         "everything timed here runs on the calling thread)")
    args = ap.parse_args()
    global clock
    clock = CLOCKS[args.clock]
    n, rep = args.n, args.repeats

    rng = np.random.default_rng(args.seed)
    q_xyzw = rng.standard_normal((n, 4))
    q_xyzw /= np.linalg.norm(q_xyzw, axis=1, keepdims=True)
    R = Rotation.from_quat(q_xyzw).as_matrix()
    angles = Rotation.from_quat(q_xyzw).as_euler("ZYX")
    dt = np.dtype(args.dtype)
    Rg, qg, ag = R.astype(dt), q_xyzw.astype(dt), angles.astype(dt)

    v = rng.standard_normal((n, 3))
    q2 = rng.standard_normal((n, 4))
    q2 /= np.linalg.norm(q2, axis=1, keepdims=True)
    R2 = Rotation.from_quat(q2).as_matrix()
    rv = Rotation.from_quat(q_xyzw).as_rotvec()
    vg, q2g, R2g, rvg = v.astype(dt), q2.astype(dt), R2.astype(dt), rv.astype(dt)
    toolkit = [
        # name, gimbal call, scipy call (the whole user operation)
        ("euler ZYX -> quat", lambda: gimbal.euler_to_quaternion(ag, "ZYX"),
         lambda: Rotation.from_euler("ZYX", angles).as_quat()),
        ("quat -> matrix", lambda: gimbal.quaternion_to_matrix(qg),
         lambda: Rotation.from_quat(q_xyzw).as_matrix()),
        ("apply quat", lambda: gimbal.apply(qg, vg), lambda: Rotation.from_quat(q_xyzw).apply(v)),
        ("apply matrix", lambda: gimbal.apply(Rg, vg), lambda: Rotation.from_matrix(R).apply(v)),
        ("compose quat", lambda: gimbal.compose(qg, q2g),
         lambda: (Rotation.from_quat(q_xyzw) * Rotation.from_quat(q2)).as_quat()),
        ("compose matrix", lambda: gimbal.compose(Rg, R2g),
         lambda: (Rotation.from_matrix(R) * Rotation.from_matrix(R2)).as_matrix()),
        ("inverse quat", lambda: gimbal.inverse(qg), lambda: Rotation.from_quat(q_xyzw).inv().as_quat()),
        ("rotvec -> matrix", lambda: gimbal.rotvec_to_matrix(rvg),
         lambda: Rotation.from_rotvec(rv).as_matrix()),
        ("matrix -> rotvec", lambda: gimbal.matrix_to_rotvec(Rg),
         lambda: Rotation.from_matrix(R).as_rotvec()),
        ("quat -> rotvec", lambda: gimbal.quaternion_to_rotvec(qg),
         lambda: Rotation.from_quat(q_xyzw).as_rotvec()),
        ("geodesic distance", lambda: gimbal.geodesic_distance(qg, q2g),
         lambda: (Rotation.from_quat(q_xyzw).inv() * Rotation.from_quat(q2)).magnitude()),
        ("slerp t=0.3", lambda: gimbal.slerp(qg, q2g, 0.3), None),
        ("mean quat", lambda: gimbal.mean(qg), lambda: Rotation.from_quat(q_xyzw).mean().as_quat()),
        ("euler rates -> omega", lambda: gimbal.euler_rates_to_angular_velocity(ag, vg, "ZYX"), None),
    ]

    cases = [
        # name, kind, gimbal call, scipy call, input, output shape, _time_batch extra args
        ("matrix -> euler ZYX", "matrix_to_euler",
         lambda out=None: gimbal.matrix_to_euler(Rg, "ZYX", out=out),
         lambda: Rotation.from_matrix(R).as_euler("ZYX"), Rg, (n, 3), {}),
        ("euler ZYX -> matrix", "euler_to_matrix",
         lambda out=None: gimbal.euler_to_matrix(ag, "ZYX", out=out),
         lambda: Rotation.from_euler("ZYX", angles).as_matrix(), ag, (n, 3, 3), {}),
        ("matrix -> quat", "matrix_to_quaternion",
         lambda out=None: gimbal.matrix_to_quaternion(Rg, out=out),
         lambda: Rotation.from_matrix(R).as_quat(), Rg, (n, 4), {"scalar_first": False}),
        ("quat -> euler ZYX", "quaternion_to_euler",
         lambda out=None: gimbal.quaternion_to_euler(qg, "ZYX", out=out),
         lambda: Rotation.from_quat(q_xyzw).as_euler("ZYX"), qg, (n, 3), {"scalar_first": False}),
    ]

    print(f"gimbal {gimbal.__version__} (batch target: {gimbal.batch_target()}, {args.dtype}), "
          f"SciPy {scipy.__version__}, NumPy {np.__version__}, Python {platform.python_version()}, "
          f"{platform.machine()}")
    print(f"N = {n}, {args.clock} clock, best of {rep} interleaved (SciPy: best of {args.scipy_repeats}); "
          f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} CPUs\n")
    head = (f"{'conversion':<22}{'SciPy ms':>10}{'gimbal ms':>11}{'speedup':>9}"
            f"{'raw new ms':>12}{'overhead':>10}{'out= ms':>9}{'raw ms':>9}{'overhead':>10}")
    print(head)
    print("-" * len(head))
    for name, kind, g, s, arr, oshape, extra in cases:
        g()  # warm-up (page faults of the inputs, code in cache)
        out = np.empty(oshape, dtype=dt)
        g(out)
        # Each pair compared is timed round robin (load from other processes hits both alike),
        # best of each, and the two pairs in separate loops: a call that follows one freeing a
        # fresh 72 MB array runs ~0.35 ms slower (measured: unmapping's aftermath), so "out="
        # and "raw" must not follow the new-array calls, and within a pair each call follows
        # the other's kind.
        t_g = t_out = t_raw = t_new = float("inf")
        for _ in range(rep):
            t_g = min(t_g, best(g, 1))
            t_new = min(t_new, _gimbal._time_batch(kind, arr, 1, "ZYX", fresh_output=True, checked=True,
                                                        clock=args.clock, **extra)[0])
        for _ in range(rep):
            t_out = min(t_out, best(lambda: g(out), 1))
            t_raw = min(t_raw, _gimbal._time_batch(kind, arr, 1, "ZYX", checked=True, clock=args.clock,
                                                        out=out, **extra)[0])
        t_s = best(s, args.scipy_repeats)
        print(f"{name:<22}{t_s * 1e3:>10.1f}{t_g * 1e3:>11.2f}{t_s / t_g:>8.1f}x"
              f"{t_new * 1e3:>12.2f}{t_g / t_new - 1:>+10.1%}"
              f"{t_out * 1e3:>9.2f}{t_raw * 1e3:>9.2f}{t_out / t_raw - 1:>+10.1%}")
    print(f"\n{'toolkit':<22}{'SciPy ms':>10}{'gimbal ms':>11}{'speedup':>9}")
    print("-" * 52)
    for name, g, s in toolkit:
        g()
        t_g = best(g, rep)
        if s is None:  # no one-call SciPy equivalent (Slerp is per interval; no Euler rates)
            print(f"{name:<22}{'-':>10}{t_g * 1e3:>11.2f}{'-':>9}")
            continue
        t_s = best(s, args.scipy_repeats)
        print(f"{name:<22}{t_s * 1e3:>10.1f}{t_g * 1e3:>11.2f}{t_s / t_g:>8.1f}x")
    print("\nper rotation: divide ms by N/1000 (e.g. 2.4 s for 10^6 = 2.4 us each)")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""gimbal's orientation-series functions vs SciPy 1.10, one run, the same arrays, printed as
ratios (SciPy time / gimbal time; > 1: gimbal faster).

    PYTHONPATH=build/python /usr/bin/python3 bench/python/bench_series.py [--m 1000000] [--repeats 5] [--cold]

Each figure is the best of --repeats calls, in process CPU time (time.process_time: both sides
run single-threaded, and on a shared machine CPU time counts the work, not the wait for a
core; --clock wall for wall-clock time), the two sides timed in turns, each timed call after
an untimed one of the same function (--cold: after the other side's; see best_pair). The
cases and their targets:
  spline eval   RotationSpline through 1000 random rotations, evaluated at M sorted random
                times, orders 0, 1, 2 (SciPy: spline(t, order), .as_quat() for order 0;
                gimbal: the same call, quaternions out)                                   >= 20x
  slerp         Slerp / slerp_series through the same knots at the same M times
  angvel        angular velocity of M samples (body frame); SciPy has no such function, so its
                side is the same estimator written with Rotation (logs of the relative
                rotations, the three-point weights) from Rotation.from_quat of the same
                quaternions: what a SciPy user must write                                  >= 20x
  align         align_vectors on 1000 pairs with weights and sensitivity                   >= 5x
"""

import argparse
import os
import platform
import sys
import time

_here = os.path.dirname(os.path.abspath(__file__))
sys.path = [p for p in sys.path if os.path.abspath(p or ".") != _here]

import numpy as np
import scipy
from scipy.spatial.transform import Rotation, RotationSpline, Slerp

import gimbal


CLOCKS = {"cpu": time.process_time, "wall": time.perf_counter}
clock = time.process_time


COLD = False


def best_pair(scipy_fn, gimbal_fn, repeats):
    """Best times of the two sides, measured in turns (SciPy, gimbal, SciPy, ...) so that both
    see the same machine: on a shared machine the load changes within seconds, and timing
    all of one side first, then the other, made the ratio swing by 2x between runs. Each
    timed call follows an untimed call of the same function (warm: the steady state of
    repeated calls, as timeit measures it, with the memory of the previous call's arrays
    reused); with --cold, each timed call follows the other side's instead, so that its
    output arrays are new memory whose first touch (page faults, zeroing) it pays."""
    s = g = float("inf")
    for _ in range(repeats):
        if not COLD:
            scipy_fn()
        t0 = clock()
        scipy_fn()
        t1 = clock()
        if not COLD:
            gimbal_fn()
        t2 = clock()
        gimbal_fn()
        t3 = clock()
        s, g = min(s, t1 - t0), min(g, t3 - t2)
    return s, g


def cpu_model():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def scipy_angular_velocity(t, R):
    d = (R[:-1].inv() * R[1:]).as_rotvec()
    h = np.diff(t)
    w = np.empty((len(t), 3))
    w[0] = d[0] / h[0]
    w[-1] = d[-1] / h[-1]
    hm, hp = h[:-1, None], h[1:, None]
    w[1:-1] = (hm**2 * d[1:] + hp**2 * d[:-1]) / (hp * hm * (hp + hm))
    return w


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--m", type=int, default=10**6, help="query times / samples (default 10^6)")
    ap.add_argument("--knots", type=int, default=1000)
    ap.add_argument("--pairs", type=int, default=1000)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--clock", choices=sorted(CLOCKS), default="cpu")
    ap.add_argument("--cold", action="store_true",
                    help="time each call right after the other side's (new output memory)")
    args = ap.parse_args()
    global clock, COLD
    clock = CLOCKS[args.clock]
    COLD = args.cold
    rng = np.random.default_rng(20261215)
    print(f"python {platform.python_version()}, numpy {np.__version__}, scipy {scipy.__version__}, "
          f"gimbal {gimbal.__version__}; {cpu_model()}, load average {os.getloadavg()[0]:.2f}; "
          f"best of {args.repeats}, in turns, {'cold' if args.cold else 'warm'}, {args.clock} clock")

    t = np.cumsum(rng.uniform(0.5, 1.5, args.knots))
    R = Rotation.random(args.knots, random_state=2)
    q = R.as_quat()
    tq = np.sort(rng.uniform(t[0], t[-1], args.m))
    spline_ref = RotationSpline(t, R)
    spline = gimbal.RotationSpline(t, q)
    rows = []
    # Both sides produce the same arrays from the same arrays, as bench_vs_scipy.py: SciPy's
    # order 0 returns a Rotation, so its side includes .as_quat(); its inputs are built from
    # the quaternion array inside the timed call where a SciPy user has to (from_quat).
    s, g = best_pair(lambda: spline_ref(tq).as_quat(), lambda: spline(tq), args.repeats)
    rows.append((f"spline eval order 0, {args.m} times", s, g, 20))
    for order in (1, 2):
        s, g = best_pair(lambda: spline_ref(tq, order), lambda: spline(tq, order), args.repeats)
        rows.append((f"spline eval order {order}, {args.m} times", s, g, 20))
    s, g = best_pair(lambda: RotationSpline(t, Rotation.from_quat(q)),
                     lambda: gimbal.RotationSpline(t, q), args.repeats)
    rows.append((f"spline build, {args.knots} knots", s, g, None))
    slerp_ref = Slerp(t, R)
    s, g = best_pair(lambda: slerp_ref(tq).as_quat(), lambda: gimbal.slerp_series(t, q, tq),
                     args.repeats)
    rows.append((f"slerp, {args.m} times", s, g, None))

    # A smooth series (a 100 Hz log): a random start turned by a random-walk rotation vector.
    ts = np.cumsum(rng.uniform(0.005, 0.015, args.m))
    rv = np.cumsum(rng.uniform(-0.05, 0.05, (args.m, 3)), axis=0)
    Rs = Rotation.random(random_state=3) * Rotation.from_rotvec(rv)
    qs = Rs.as_quat()
    s, g = best_pair(lambda: scipy_angular_velocity(ts, Rotation.from_quat(qs)),
                     lambda: gimbal.angular_velocity(ts, qs), args.repeats)
    rows.append((f"angular_velocity, {args.m} samples", s, g, 20))

    Ra = Rotation.random(random_state=4)
    b = rng.normal(size=(args.pairs, 3))
    a = Ra.apply(b) + 0.1 * rng.normal(size=(args.pairs, 3))
    w = rng.uniform(0.5, 2, args.pairs)
    reps = max(args.repeats, 200)
    s, g = best_pair(lambda: Rotation.align_vectors(a, b, w, return_sensitivity=True),
                     lambda: gimbal.align_vectors(a, b, w, return_sensitivity=True), reps)
    rows.append((f"align_vectors, {args.pairs} pairs", s, g, 5))

    print(f"{'case':40s} {'scipy ms':>10s} {'gimbal ms':>10s} {'ratio':>8s}  target")
    ok = True
    for name, s, g, target in rows:
        ratio = s / g
        verdict = "" if target is None else (f">= {target}x met" if ratio >= target else f">= {target}x MISSED")
        ok &= target is None or ratio >= target
        print(f"{name:40s} {1e3 * s:10.3f} {1e3 * g:10.3f} {ratio:7.1f}x  {verdict}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())

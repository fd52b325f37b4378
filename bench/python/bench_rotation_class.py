#!/usr/bin/env python3
"""gimbal.Rotation / RigidTransform / Slerp / RotationSpline against SciPy's classes of the same names, one run,
the same arrays: N = 1 (object creation plus the call, as SciPy code writes it) and N = 10^6
(one call on a batch), printed as times and SciPy / gimbal ratios (> 1: gimbal faster).

    PYTHONPATH=build/python /usr/bin/python3 bench/python/bench_rotation_class.py
    .venv312/bin/python bench/python/bench_rotation_class.py --n 1000000 --repeats 5 --clock cpu

Each figure is the best of --repeats (N = 10^6) or the best of --repeats blocks of --inner
calls (N = 1). The same statement runs with `R` bound to gimbal's class, then SciPy's. Rows
that return a copy of stored data (as_quat, slicing, concatenate, as_matrix of a transform, ...)
are followed by a "floor" row: the same copy in NumPy, the memory traffic any implementation
pays, measured in the same run.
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

import numpy as np  # noqa: E402
import scipy  # noqa: E402
from scipy.spatial import transform as st  # noqa: E402

import gimbal  # noqa: E402

CLOCKS = {"wall": time.perf_counter, "cpu": time.thread_time}


def cpu_model() -> str:
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


# (name, setup statement, timed statement[, floor statement]): `R` is the class, `S` Slerp, `RS`
# RotationSpline, `T` RigidTransform; the arrays are made once in `data` and shared by both
# libraries. Every public method of Rotation and RigidTransform has a row (the properties
# `single` and `shape` and `len` are attribute reads). A floor statement is timed once at N =
# 10^6 (NumPy, the same for both): the memory traffic any implementation of that row pays (a
# copy of the data it returns), for the rows where SciPy is itself near it, and for inv (a
# copy with three signs flipped, which SciPy is not near).
ROTATION_CASES = [
    ("from_quat", "", "R.from_quat(q)", "np.copy(q)"),
    ("from_quat scalar_first", "", "R.from_quat(q, scalar_first=True)"),
    ("from_matrix", "", "R.from_matrix(m)"),
    ("from_matrix assume_valid", "", "R.from_matrix(m, assume_valid=True)"),
    ("from_euler ZYX", "", "R.from_euler('ZYX', e)"),
    ("from_euler xyz deg", "", "R.from_euler('xyz', e, degrees=True)"),
    ("from_rotvec", "", "R.from_rotvec(v)"),
    ("from_mrp", "", "R.from_mrp(v4)"),
    ("from_davenport", "", "R.from_davenport(dav_axes, 'extrinsic', e)"),
    ("identity", "", "R.identity(n_or_none)", "np.full((n_or_none, 4), 0.5)"),
    ("random", "", "R.random(n_or_none, rng=1)",
     "np.random.default_rng(1).normal(size=(n_or_none, 4))"),
    ("align_vectors (N pairs; 2 at N=1)", "", "R.align_vectors(aa, ab)"),
    ("concatenate([r, r2])", "r = R.from_quat(q2d); r2 = R.from_quat(q2d)",
     "R.concatenate([r, r2])", "np.concatenate([q2d, q2d])"),
    ("create_group('I') (60)", "", "R.create_group('I')"),
    ("as_quat", "r = R.from_quat(q)", "r.as_quat()", "np.copy(q)"),
    ("as_quat canonical", "r = R.from_quat(q)", "r.as_quat(canonical=True)"),
    ("as_quat scalar_first", "r = R.from_quat(q)", "r.as_quat(scalar_first=True)"),
    ("as_matrix", "r = R.from_quat(q)", "r.as_matrix()", "np.full((n_or_none, 3, 3), 0.5)"),
    ("as_euler ZYX", "r = R.from_quat(q)", "r.as_euler('ZYX')"),
    ("as_euler zxz deg", "r = R.from_quat(q)", "r.as_euler('zxz', degrees=True)"),
    ("as_rotvec", "r = R.from_quat(q)", "r.as_rotvec()"),
    ("as_mrp", "r = R.from_quat(q)", "r.as_mrp()", "np.copy(q)"),
    ("as_davenport", "r = R.from_quat(q)", "r.as_davenport(dav_axes, 'extrinsic')"),
    ("apply", "r = R.from_quat(q)", "r.apply(p)"),
    ("apply inverse", "r = R.from_quat(q)", "r.apply(p, inverse=True)"),
    ("r1 * r2", "r = R.from_quat(q); r2 = R.from_quat(q2)", "r * r2"),
    ("inv", "r = R.from_quat(q)", "r.inv()", "np.copy(q)"),
    ("r ** 0.5", "r = R.from_quat(q)", "r ** 0.5"),
    ("magnitude", "r = R.from_quat(q)", "r.magnitude()"),
    ("approx_equal", "r = R.from_quat(q); r2 = R.from_quat(q2)", "r.approx_equal(r2)"),
    ("mean", "r = R.from_quat(q)", "r.mean()", "q.sum()"),
    ("mean weights", "r = R.from_quat(q)", "r.mean(wts)"),
    ("reduce (group of 12)", "r = R.from_quat(q); g = R.create_group('T')", "r.reduce(g)"),
    ("r[::2]", "r = R.from_quat(q2d)", "r[::2]", "np.copy(q2d[::2])"),
    ("r[idx] (int array)", "r = R.from_quat(q2d)", "r[idx]", "np.take(q2d, idx, axis=0)"),
    ("r[::2] = r2[::2]", "r = R.from_quat(q2d); r2 = R.from_quat(q2d)[::2]", "r.__setitem__(np.s_[::2], r2)",
     "q2d.__setitem__(np.s_[::2], q2d[1::2])"),
    ("iteration, 10^4 (list(r))", "r = R.from_quat(q1e4)", "list(r)"),
]

TRANSFORM_CASES = [
    ("T.from_matrix", "", "T.from_matrix(tm)"),
    ("T.from_rotation", "r = R.from_quat(q)", "T.from_rotation(r)"),
    ("T.from_translation", "", "T.from_translation(p)", "np.full((n_or_none, 4, 4), 0.5)"),
    ("T.from_components", "r = R.from_quat(q)", "T.from_components(p, r)"),
    ("T.from_exp_coords", "", "T.from_exp_coords(xi)"),
    ("T.from_dual_quat", "", "T.from_dual_quat(dq)"),
    ("T.identity", "", "T.identity(n_or_none)", "np.full((n_or_none, 4, 4), 0.5)"),
    ("T.concatenate([t, t2])", "t = T.from_matrix(tm2d); t2 = T.from_matrix(tm2d)",
     "T.concatenate([t, t2])", "np.concatenate([tm2d, tm2d])"),
    ("t.as_matrix", "t = T.from_matrix(tm)", "t.as_matrix()", "np.copy(tm)"),
    ("t.as_components", "t = T.from_matrix(tm)", "t.as_components()"),
    ("t.as_exp_coords", "t = T.from_matrix(tm)", "t.as_exp_coords()"),
    ("t.as_dual_quat", "t = T.from_matrix(tm)", "t.as_dual_quat()"),
    ("t.rotation", "t = T.from_matrix(tm)", "t.rotation"),
    ("t.translation", "t = T.from_matrix(tm)", "t.translation", "np.copy(tm[..., :3, 3])"),
    ("t.apply", "t = T.from_matrix(tm)", "t.apply(p)"),
    ("t.apply inverse", "t = T.from_matrix(tm)", "t.apply(p, inverse=True)"),
    ("t1 * t2", "t = T.from_matrix(tm); t2 = T.from_matrix(tm2)", "t * t2"),
    ("t.inv", "t = T.from_matrix(tm)", "t.inv()"),
    ("t ** 0.5", "t = T.from_matrix(tm)", "t ** 0.5"),
    ("t.mean", "t = T.from_matrix(tm)", "t.mean()"),
    ("t[::2]", "t = T.from_matrix(tm2d)", "t[::2]", "np.copy(tm2d[::2])"),
    ("t[::2] = t2[::2]", "t = T.from_matrix(tm2d); t2 = T.from_matrix(tm2d)[::2]",
     "t.__setitem__(np.s_[::2], t2)", "tm2d.__setitem__(np.s_[::2], tm2d[1::2])"),
]

CHAIN_CASES = [
    ("from_euler(...).as_quat()", "", "R.from_euler('ZYX', e).as_quat()"),
    ("from_matrix(...).as_euler()", "", "R.from_matrix(m).as_euler('ZYX')"),
    ("from_quat(...).apply(v)", "", "R.from_quat(q).apply(p)"),
    ("Slerp (100 knots) call", "s = S(kt, R.from_quat(kq))", "s(tq)"),
    ("RotationSpline (100 knots) call", "s = RS(kt, R.from_quat(kq))", "s(tq)"),
]

CASES = ROTATION_CASES + TRANSFORM_CASES + CHAIN_CASES


def make_data(n: int, rng) -> dict:
    q = rng.normal(size=(n, 4))
    q /= np.linalg.norm(q, axis=-1, keepdims=True)
    q2 = rng.normal(size=(n, 4))
    q2 /= np.linalg.norm(q2, axis=-1, keepdims=True)
    m = st.Rotation.from_quat(q).as_matrix()
    tm = st.RigidTransform.from_components(rng.normal(size=(n, 3)), st.Rotation.from_quat(q))
    tm2 = st.RigidTransform.from_components(rng.normal(size=(n, 3)), st.Rotation.from_quat(q2))
    data = {
        "q": q, "q2": q2, "q2d": q, "q1e4": q[:10_000], "m": m,
        "e": rng.uniform(-np.pi / 2, np.pi / 2, size=(n, 3)),
        "v": rng.uniform(-1.5, 1.5, size=(n, 3)),
        "v4": rng.uniform(-0.4, 0.4, size=(n, 3)),
        "p": rng.normal(size=(n, 3)),
        "aa": rng.normal(size=(max(n, 2), 3)), "ab": rng.normal(size=(max(n, 2), 3)),
        "wts": rng.uniform(0.1, 1.0, size=n),
        "idx": rng.integers(0, n, size=n),
        "dav_axes": np.array([[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]),
        "n_or_none": n,
        "tm": tm.as_matrix(), "tm2": tm2.as_matrix(), "tm2d": tm.as_matrix(),
        "xi": tm.as_exp_coords(), "dq": tm.as_dual_quat(),
        "kt": np.linspace(0.0, 10.0, 100),
        "kq": st.Rotation.random(100, random_state=1).as_quat(),
        "tq": np.sort(rng.uniform(0.0, 10.0, size=n)),
    }
    if n == 1:  # one rotation: single objects, as SciPy code writes them
        for k in ("q", "q2", "m", "e", "v", "v4", "p", "tm", "tm2", "xi", "dq"):
            data[k] = data[k][0]
        data["wts"] = None
        data["n_or_none"] = None
        data["tq"] = 5.0
    return data


def time_case(setup, stmt, env, repeats, inner, clock):
    env = dict(env)
    exec(setup, env)  # noqa: S102 (the benchmark's own statements)
    code = compile(stmt, "<bench>", "eval")
    best = float("inf")
    for _ in range(repeats):
        t0 = clock()
        for _ in range(inner):
            eval(code, env)  # noqa: S307
        best = min(best, (clock() - t0) / inner)
    return best


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--n", type=int, default=1_000_000)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--inner", type=int, default=2000, help="calls per block at N = 1")
    ap.add_argument("--clock", choices=sorted(CLOCKS), default="cpu",
                    help="cpu: this thread's CPU time (for a machine shared with other jobs)")
    ap.add_argument("--only", nargs="*", help="only the rows whose name contains one of these")
    args = ap.parse_args()
    clock = CLOCKS[args.clock]
    print(f"gimbal {gimbal.__version__} (batch target {gimbal.batch_target()}), SciPy "
          f"{scipy.__version__}, NumPy {np.__version__}, Python {platform.python_version()}")
    print(f"CPU: {cpu_model()}, {os.cpu_count()} logical CPUs, load average "
          f"{' '.join(f'{x:.1f}' for x in os.getloadavg())}; clock: {args.clock}")
    rng = np.random.default_rng(0)
    sizes = [(1, args.inner, "us"), (args.n, 1, "ms")]
    data = {n: make_data(n, rng) for n, _, _ in sizes}
    libs = {
        "gimbal": {"R": gimbal.Rotation, "S": gimbal.Slerp, "RS": gimbal.RotationSpline,
                   "T": gimbal.RigidTransform, "np": np},
        "scipy": {"R": st.Rotation, "S": st.Slerp, "RS": st.RotationSpline,
                  "T": st.RigidTransform, "np": np},
    }
    header = f"{'method':34s}"
    for n, _, unit in sizes:
        header += f" | {'N=' + format(n, ','):>11s} SciPy {unit:2s} gimbal {unit:2s}  ratio"
    print(header)
    print("-" * len(header))
    scale = {"us": 1e6, "ms": 1e3}
    for name, setup, stmt, *floor_stmt in CASES:
        if args.only and not any(word in name for word in args.only):
            continue
        row = f"{name:34s}"
        for n, inner, unit in sizes:
            t = {}
            for lib, env in libs.items():
                t[lib] = time_case(setup, stmt, {**env, **data[n]}, args.repeats, inner, clock)
            row += (f" | {'':11s} {t['scipy'] * scale[unit]:8.2f} {t['gimbal'] * scale[unit]:9.2f}"
                    f" {t['scipy'] / t['gimbal']:6.1f}x")
        print(row, flush=True)
        if floor_stmt:
            floor = time_case("", floor_stmt[0], {"np": np, **data[args.n]}, args.repeats, 1, clock)
            print(f"{'  floor: ' + floor_stmt[0]:34s} | {'':40s} | {'':11s} {'':8s} "
                  f"{floor * 1e3:9.2f}  (gimbal / floor {t['gimbal'] / floor:.2f}, SciPy / floor "
                  f"{t['scipy'] / floor:.2f})", flush=True)

if __name__ == "__main__":
    main()

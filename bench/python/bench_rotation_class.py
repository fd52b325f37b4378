#!/usr/bin/env python3
"""gimbal.Rotation / Slerp / RotationSpline against SciPy's classes of the same names, one run,
the same arrays: N = 1 (object creation plus the call, as SciPy code writes it) and N = 10^6
(one call on a batch), printed as times and SciPy / gimbal ratios (> 1: gimbal faster).

    PYTHONPATH=build/python /usr/bin/python3 bench/python/bench_rotation_class.py
    .venv312/bin/python bench/python/bench_rotation_class.py --n 1000000 --repeats 5 --clock cpu

Each figure is the best of --repeats (N = 10^6) or the best of --repeats blocks of --inner
calls (N = 1). The same statement runs with `R` bound to gimbal's class, then SciPy's. For
as_quat, which is a copy of the stored quaternions in both libraries, the "floor" row is
np.copy of the same (N, 4) array: the memory floor any implementation pays.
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


# (name, setup statement, timed statement): `R` is the class, `S` Slerp, `RS` RotationSpline;
# the arrays are made once in `data` and shared by both libraries.
CASES = [
    ("from_quat", "", "R.from_quat(q)"),
    ("from_matrix", "", "R.from_matrix(m)"),
    ("from_euler ZYX", "", "R.from_euler('ZYX', e)"),
    ("from_rotvec", "", "R.from_rotvec(v)"),
    ("from_mrp", "", "R.from_mrp(v / 4)"),
    ("as_quat", "r = R.from_quat(q)", "r.as_quat()"),
    ("as_quat canonical", "r = R.from_quat(q)", "r.as_quat(canonical=True)"),
    ("as_matrix", "r = R.from_quat(q)", "r.as_matrix()"),
    ("as_euler ZYX", "r = R.from_quat(q)", "r.as_euler('ZYX')"),
    ("as_rotvec", "r = R.from_quat(q)", "r.as_rotvec()"),
    ("as_mrp", "r = R.from_quat(q)", "r.as_mrp()"),
    ("apply", "r = R.from_quat(q)", "r.apply(p)"),
    ("apply inverse", "r = R.from_quat(q)", "r.apply(p, inverse=True)"),
    ("r1 * r2", "r = R.from_quat(q); r2 = R.from_quat(q2)", "r * r2"),
    ("inv", "r = R.from_quat(q)", "r.inv()"),
    ("r ** 0.5", "r = R.from_quat(q)", "r ** 0.5"),
    ("magnitude", "r = R.from_quat(q)", "r.magnitude()"),
    ("approx_equal", "r = R.from_quat(q); r2 = R.from_quat(q2)", "r.approx_equal(r2)"),
    ("mean", "r = R.from_quat(q)", "r.mean()"),
    ("r[::2]", "r = R.from_quat(np.atleast_2d(q))", "r[::2]"),
    ("from_euler(...).as_quat()", "", "R.from_euler('ZYX', e).as_quat()"),
    ("from_matrix(...).as_euler()", "", "R.from_matrix(m).as_euler('ZYX')"),
    ("from_quat(...).apply(v)", "", "R.from_quat(q).apply(p)"),
    ("Slerp (100 knots) call", "s = S(kt, R.from_quat(kq))", "s(tq)"),
    ("RotationSpline (100 knots) call", "s = RS(kt, R.from_quat(kq))", "s(tq)"),
]


def make_data(n: int, rng) -> dict:
    q = rng.normal(size=(n, 4))
    q /= np.linalg.norm(q, axis=-1, keepdims=True)
    q2 = rng.normal(size=(n, 4))
    q2 /= np.linalg.norm(q2, axis=-1, keepdims=True)
    data = {
        "q": q, "q2": q2,
        "m": st.Rotation.from_quat(q).as_matrix(),
        "e": rng.uniform(-np.pi / 2, np.pi / 2, size=(n, 3)),
        "v": rng.uniform(-1.5, 1.5, size=(n, 3)),
        "p": rng.normal(size=(n, 3)),
        "kt": np.linspace(0.0, 10.0, 100),
        "kq": st.Rotation.random(100, random_state=1).as_quat(),
        "tq": np.sort(rng.uniform(0.0, 10.0, size=n)),
    }
    if n == 1:  # one rotation: single objects, as SciPy code writes them
        for k in ("q", "q2", "m", "e", "v", "p"):
            data[k] = data[k][0]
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
        "gimbal": {"R": gimbal.Rotation, "S": gimbal.Slerp, "RS": gimbal.RotationSpline, "np": np},
        "scipy": {"R": st.Rotation, "S": st.Slerp, "RS": st.RotationSpline, "np": np},
    }
    header = f"{'method':32s}"
    for n, _, unit in sizes:
        header += f" | {'N=' + format(n, ','):>11s} SciPy {unit:2s} gimbal {unit:2s}  ratio"
    print(header)
    print("-" * len(header))
    scale = {"us": 1e6, "ms": 1e3}
    for name, setup, stmt in CASES:
        row = f"{name:32s}"
        for n, inner, unit in sizes:
            t = {}
            for lib, env in libs.items():
                t[lib] = time_case(setup, stmt, {**env, **data[n]}, args.repeats, inner, clock)
            row += (f" | {'':11s} {t['scipy'] * scale[unit]:8.2f} {t['gimbal'] * scale[unit]:9.2f}"
                    f" {t['scipy'] / t['gimbal']:6.1f}x")
        print(row, flush=True)
        if name == "as_quat":
            floor = time_case("", "np.copy(q)", {"np": np, **data[args.n]}, args.repeats, 1, clock)
            print(f"{'  floor: np.copy of (N, 4)':32s} | {'':40s} | {'':11s} {'':8s} "
                  f"{floor * 1e3:9.2f}  (gimbal / floor {t['gimbal'] / floor:.2f})")


if __name__ == "__main__":
    main()

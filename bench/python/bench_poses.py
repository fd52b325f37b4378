"""Pose functions against SciPy's RigidTransform at N = 10^6 (and one pose applied to 10^7
points), side by side with two streaming floors measured in the same run: "floor" is the time
of np.copyto over the bytes a function must read and write, at the bandwidth of a large copy
into memory written before; "fresh floor" adds what writing the output into a fresh array
costs beyond that (its page faults: np.empty(...).fill(0) against the same fill of memory
written before), which every function that returns a new array pays, SciPy's as well. So
SciPy / fresh floor is the largest ratio any implementation can show on this machine.
Prints ratios (machines are noisy; same-run ratios are what to compare).

    python3 bench/python/bench_poses.py [--n 1000000] [--repeat 5] [--clock cpu|wall]

Needs SciPy >= 1.16 (RigidTransform) in the interpreter that runs it, and gimbal importable.
The table goes into docs/benchmarks.md, "Poses"."""

import argparse
import os
import platform
import time

import numpy as np

import gimbal

try:
    from scipy.spatial.transform import RigidTransform, Rotation
    import scipy
except ImportError as e:  # pragma: no cover
    raise SystemExit(f"bench_poses needs SciPy >= 1.16 (RigidTransform): {e}")


CLOCK = time.perf_counter


def best(f, repeat):
    f()  # untimed: warm caches, allocate
    times = []
    for _ in range(repeat):
        t0 = CLOCK()
        f()
        times.append(CLOCK() - t0)
    return min(times)


def floor_seconds(nbytes_in, nbytes_out, repeat):
    """Time to read nbytes_in and write nbytes_out once, from a copy's bandwidth."""
    big = np.ones(max(nbytes_in, nbytes_out, 1 << 20) // 8)
    dst = np.empty_like(big)
    t = best(lambda: np.copyto(dst, big), repeat)
    per_byte = t / (2 * big.nbytes)  # a copy reads and writes each byte
    return (nbytes_in + nbytes_out) * per_byte


def fresh_output_seconds(nbytes_out, repeat):
    """What writing nbytes_out into a new array costs beyond writing it into old memory."""
    k = max(nbytes_out, 1 << 20) // 8
    old = np.empty(k)
    old.fill(1.0)
    fresh = best(lambda: np.empty(k).fill(0.0), repeat)
    warm = best(lambda: old.fill(0.0), repeat)
    return max(fresh - warm, 0.0)


def cpu_model():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--n", type=int, default=1_000_000)
    ap.add_argument("--points", type=int, default=10_000_000)
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--clock", choices=("cpu", "wall"), default="cpu",
                    help="cpu: this thread's CPU time (steadier on a shared machine); wall")
    a = ap.parse_args()
    global CLOCK
    CLOCK = time.thread_time if a.clock == "cpu" else time.perf_counter
    rng = np.random.default_rng(1)
    n = a.n
    q = rng.normal(size=(n, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    t = rng.normal(size=(n, 3))
    T = gimbal.pose_from_components(t, q)
    T2 = gimbal.pose_inverse(T)
    tf, tf2 = RigidTransform.from_matrix(T), RigidTransform.from_matrix(T2)
    x = rng.normal(size=(n, 3))
    big = rng.normal(size=(a.points, 3))
    one_T = T[0]
    one_tf = RigidTransform.from_matrix(one_T)
    R = gimbal.quaternion_to_matrix(q)
    rot = Rotation.from_quat(q)

    o_big, o_x, o_T = np.empty_like(big), np.empty_like(x), np.empty_like(T)
    # gimbal's call writing into an array of the caller's (out=), where the function has it
    outs = {
        "apply one pose": lambda: gimbal.pose_apply(one_T, big, out=o_big),
        "apply N poses": lambda: gimbal.pose_apply(T, x, out=o_x),
        "compose N x N": lambda: gimbal.pose_compose(T, T2, out=o_T),
        "compose 1 x N": lambda: gimbal.pose_compose(one_T, T2, out=o_T),
        "inverse": lambda: gimbal.pose_inverse(T, out=o_T),
    }
    rows = [
        # name, gimbal, scipy, bytes in, bytes out
        (f"apply one pose to {a.points:.0e} points", lambda: gimbal.pose_apply(one_T, big),
         lambda: one_tf.apply(big), big.nbytes + 128, big.nbytes),
        ("apply N poses to N points", lambda: gimbal.pose_apply(T, x), lambda: tf.apply(x),
         T.nbytes + x.nbytes, x.nbytes),
        ("compose N x N", lambda: gimbal.pose_compose(T, T2), lambda: tf * tf2,
         2 * T.nbytes, T.nbytes),
        ("compose 1 x N", lambda: gimbal.pose_compose(one_T, T2), lambda: one_tf * tf2,
         T.nbytes, T.nbytes),
        ("inverse", lambda: gimbal.pose_inverse(T), lambda: tf.inv(), T.nbytes, T.nbytes),
        ("from_components (matrix) -> 4x4", lambda: gimbal.pose_from_components(t, R),
         lambda: RigidTransform.from_components(t, rot).as_matrix(), t.nbytes + R.nbytes,
         T.nbytes),
        ("4x4 -> components (quat)", lambda: gimbal.pose_to_components(T, rotation="quat"),
         lambda: RigidTransform.from_matrix(T).as_components(), T.nbytes, t.nbytes + q.nbytes),
        ("4x4 -> components (matrix)", lambda: gimbal.pose_to_components(T),
         lambda: (lambda r: (r.translation, r.rotation.as_matrix()))(RigidTransform.from_matrix(T)),
         T.nbytes, t.nbytes + R.nbytes),
        ("4x4 -> exp coords", lambda: gimbal.pose_to_exp_coords(T),
         lambda: RigidTransform.from_matrix(T).as_exp_coords(), T.nbytes, n * 48),
        ("4x4 -> dual quaternion", lambda: gimbal.pose_to_dual_quaternion(T),
         lambda: RigidTransform.from_matrix(T).as_dual_quat(), T.nbytes, n * 64),
    ]
    print(f"gimbal {gimbal.__version__} ({gimbal.batch_target()}), SciPy {scipy.__version__}, "
          f"NumPy {np.__version__}, Python {platform.python_version()}; N = {n}; "
          f"clock {a.clock}; CPU: {cpu_model()} x {os.cpu_count()}; "
          f"load {os.getloadavg()[0]:.1f}")
    print(f"{'function':40s} {'SciPy ms':>9s} {'gimbal ms':>9s} {'out= ms':>8s} {'floor':>7s} "
          f"{'fresh':>7s} {'SciPy/gimbal':>12s} {'SciPy/out=':>10s} {'gimbal/fresh':>12s} "
          f"{'out=/floor':>10s} {'SciPy/fresh':>11s}")
    for name, g, s, bin_, bout in rows:
        tg, ts = best(g, a.repeat), best(s, a.repeat)
        into = next((f for key, f in outs.items() if name.startswith(key)), None)
        to = best(into, a.repeat) if into else float("nan")
        fl = floor_seconds(bin_, bout, a.repeat)
        ff = fl + fresh_output_seconds(bout, a.repeat)
        print(f"{name:40s} {ts * 1e3:9.1f} {tg * 1e3:9.1f} {to * 1e3:8.1f} {fl * 1e3:7.1f} "
              f"{ff * 1e3:7.1f} {ts / tg:12.1f} {ts / to:10.1f} {tg / ff:12.2f} {to / fl:10.2f} "
              f"{ts / ff:11.1f}")
    print(f"load at the end {os.getloadavg()[0]:.1f}")
    # N = 1: object creation plus the call, as a user writes it.
    one = T[0]
    p = x[0]
    r1 = RigidTransform.from_matrix(one)
    tg = best(lambda: [gimbal.pose_apply(one, p) for _ in range(1000)], a.repeat) / 1000
    ts = best(lambda: [RigidTransform.from_matrix(one).apply(p) for _ in range(1000)],
              a.repeat) / 1000
    print(f"{'N = 1: apply (SciPy incl. from_matrix)':40s} {ts * 1e6:8.2f}u {tg * 1e6:8.2f}u "
          f"{'':9s} {ts / tg:12.1f}")
    tsr = best(lambda: [r1.apply(p) for _ in range(1000)], a.repeat) / 1000
    print(f"{'N = 1: apply (SciPy object reused)':40s} {tsr * 1e6:8.2f}u {tg * 1e6:8.2f}u "
          f"{'':9s} {tsr / tg:12.1f}")


if __name__ == "__main__":
    main()

"""gimbal on Dask arrays, past the memory of the workers (docs/python.md, "Millions of poses on a
cluster", whose example test_docs_example runs).

10^7 random rotations (GIMBAL_DASK_N), generated lazily by dask.array from a seed and chunked by
rows (GIMBAL_DASK_CHUNK, 250 000), go through gimbal's functions block by block on a
distributed LocalCluster of two single-threaded worker processes limited to 512 MiB each, less
in all than the 10^7 poses alone (1221 MiB): quaternion -> matrix, matrix -> Euler angles ->
matrix, and poses built from (translation, quaternion) rows applied to points. Each block is
compared with an independent reference computed on the same block (SciPy's Rotation, the closed
ZYX formula in NumPy), and the comparison is reduced inside Dask: only a handful of numbers come
back to this process, no array sits whole anywhere. Asserted: the graph is lazy (the scheduler
has seen no task before compute), the workers' memory limits add up to less than the poses, no
worker was restarted (one past its limit is killed) and each one's peak resident memory stayed
below its limit, the tasks ran on both, and the suite's bars (conftest.py): rotations to 1e-14,
angles to 1e-12 where the decomposition is unique.

Skipped where dask or distributed is not installed (Debian's python3, and the suite's own run in
each venv); scripts/test_python.sh installs python/requirements-dask.txt into the CPython 3.12
venv and runs this file there (GIMBAL_SKIP_DASK=1 skips that).
"""

import logging
import os
import re
import resource
import sys
import time

import numpy as np
import pytest

da = pytest.importorskip("dask.array")
distributed = pytest.importorskip("distributed")
Rotation = pytest.importorskip("scipy.spatial.transform").Rotation

import cloudpickle  # noqa: E402  (a dependency of distributed)
import dask  # noqa: E402

import gimbal  # noqa: E402

from conftest import ANGLE_TOL, ROTATION_TOL, SEED, UNIQUE_MIN_LOCK_DISTANCE  # noqa: E402

N = int(os.environ.get("GIMBAL_DASK_N", 10_000_000))
CHUNK = int(os.environ.get("GIMBAL_DASK_CHUNK", 250_000))
WORKERS = 2
# Per worker: the interpreter with NumPy, SciPy, gimbal and distributed loaded is about 95 MiB,
# and a block of 250 000 rows with all that is computed from it about 150 MiB; a worker holds two
# such blocks at a time at most (measured peaks 360-380 MiB). Both workers together have less memory
# than the 10^7 poses, (N, 4, 4) float64, 1221 MiB.
MEMORY_LIMIT = "512MiB"

# The reference functions and the helper below are this module's: pickled by value (with their
# code) rather than by name, since the workers cannot import the test module. gimbal's own
# functions go by name: the workers import gimbal.
cloudpickle.register_pickle_by_value(sys.modules[__name__])


def by_rows(func, tail, *arrays, **kwargs):
    """func(*blocks, **kwargs) on each block of rows of arrays chunked alike along their first
    axis only, a lazy Dask array of shape (n,) + tail (the same helper as docs/python.md's)."""
    letters = iter("abcdefghjklmnopqrstuvwxyz")
    args = []
    for a in arrays:
        args += [a, "i" + "".join(next(letters) for _ in range(a.ndim - 1))]
    out = "i" + "".join(next(letters) for _ in tail)
    return da.blockwise(func, out, *args, new_axes=dict(zip(out[1:], tail)), concatenate=True,
                        meta=np.empty((0,) + tuple(tail)), **kwargs)


def ref_quaternion_to_matrix(q):
    return Rotation.from_quat(q).as_matrix()


def ref_matrix_to_euler(R):
    """Intrinsic ZYX (yaw, pitch, roll) of R = Rz(yaw) Ry(pitch) Rx(roll), the closed formula
    (SciPy's from_matrix + as_euler would cost 20 times gimbal's whole pipeline here)."""
    return np.stack([np.arctan2(R[:, 1, 0], R[:, 0, 0]),
                     np.arctan2(-R[:, 2, 0], np.hypot(R[:, 2, 1], R[:, 2, 2])),
                     np.arctan2(R[:, 2, 1], R[:, 2, 2])], axis=1)


def ref_pose_apply(tq, p):
    return Rotation.from_quat(tq[:, 3:]).apply(p) + tq[:, :3]


def pose_from_rows(tq):
    return gimbal.pose_from_components(tq[:, :3], tq[:, 3:])


def angle_error(a, b):
    """|a - b| modulo 2 pi."""
    return abs((a - b + np.pi) % (2 * np.pi) - np.pi)


def pipeline():
    """The lazy graph: gimbal's results, the references and the reduced errors."""
    rng = da.random.default_rng(SEED)
    g = rng.standard_normal((N, 4), chunks=(CHUNK, 4))
    q = g / da.sqrt((g * g).sum(axis=1, keepdims=True))          # uniform unit quaternions
    t = rng.uniform(-10.0, 10.0, (N, 3), chunks=(CHUNK, 3))
    p = rng.uniform(-1.0, 1.0, (N, 3), chunks=(CHUNK, 3))
    tq = da.concatenate([t, q], axis=1)                          # pose rows: x y z qx qy qz qw

    R = by_rows(gimbal.quaternion_to_matrix, (3, 3), q)
    E = by_rows(gimbal.matrix_to_euler, (3,), R, seq="ZYX")
    R2 = by_rows(gimbal.euler_to_matrix, (3, 3), E, seq="ZYX")
    P = by_rows(pose_from_rows, (4, 4), tq)
    world = by_rows(gimbal.pose_apply, (3,), P, p)

    R_ref = by_rows(ref_quaternion_to_matrix, (3, 3), q)
    E_ref = by_rows(ref_matrix_to_euler, (3,), R_ref)
    world_ref = by_rows(ref_pose_apply, (3,), tq, p)
    # Angles are compared where the decomposition is unique (as in test_vs_scipy.py), the
    # rotations everywhere.
    unique = abs(da.cos(E_ref[:, 1])) >= UNIQUE_MIN_LOCK_DISTANCE
    errors = {
        "quaternion -> matrix": abs(R - R_ref).max(),
        "matrix -> euler": da.where(unique[:, None], angle_error(E, E_ref), 0.0).max(),
        "euler -> matrix (round trip)": abs(R2 - R).max(),
        "pose apply": abs(world - world_ref).max(),
        "unique rows": unique.sum(),
    }
    return {"q": q, "R": R, "E": E, "P": P}, errors


@pytest.fixture(scope="module")
def client():
    t0 = time.perf_counter()
    cluster = distributed.LocalCluster(n_workers=WORKERS, threads_per_worker=1,
                                       memory_limit=MEMORY_LIMIT, processes=True,
                                       dashboard_address=None, silence_logs=logging.ERROR)
    c = distributed.Client(cluster)
    c.wait_for_workers(WORKERS)
    print(f"\nLocalCluster: {WORKERS} workers x 1 thread, {MEMORY_LIMIT} each, "
          f"started in {time.perf_counter() - t0:.1f} s")
    yield c
    c.close()
    cluster.close()


def scheduler_task_count(c):
    return c.run_on_scheduler(lambda dask_scheduler: len(dask_scheduler.tasks))


def test_graph_is_lazy_until_compute(client):
    t0 = time.perf_counter()
    arrays, errors = pipeline()
    built = time.perf_counter() - t0
    # Nothing was computed: the graph exists only on this side, the scheduler has no task.
    assert scheduler_task_count(client) == 0
    R = arrays["R"]
    assert isinstance(R, da.Array) and R.shape == (N, 3, 3) and R.numblocks == (-(-N // CHUNK), 1, 1)
    tasks = set()
    for e in errors.values():
        tasks.update(dict(e.__dask_graph__()))
    assert len(tasks) > 10 * R.numblocks[0]
    assert built < 5.0, f"building the graph took {built:.1f} s: something was computed"
    # A block computes on request (here the last one, in this process) and only then.
    q_last = arrays["q"].blocks[-1].compute(scheduler="sync")
    np.testing.assert_allclose(R.blocks[-1].compute(scheduler="sync"),
                               ref_quaternion_to_matrix(q_last), rtol=0, atol=ROTATION_TOL)
    assert scheduler_task_count(client) == 0


def test_matches_numpy_beyond_worker_memory(client):
    arrays, errors = pipeline()
    R, P = arrays["R"], arrays["P"]
    workers = client.scheduler_info()["workers"]
    limits = [w["memory_limit"] for w in workers.values()]
    assert len(limits) == WORKERS and all(limits)
    # The poses alone are larger than all the workers' memory together.
    assert sum(limits) < P.nbytes, (sum(limits), P.nbytes)
    before = set(workers)

    t0 = time.perf_counter()
    with distributed.get_task_stream(client) as stream:
        values = dict(zip(errors, dask.compute(*errors.values())))
    took = time.perf_counter() - t0
    ran_on = {task["worker"] for task in stream.data}
    print(f"{N} rotations in {R.numblocks[0]} blocks of {CHUNK}: {len(stream.data)} tasks on "
          f"{len(ran_on)} workers in {took:.1f} s; poses {P.nbytes / 2**20:.0f} MiB, matrices "
          f"{R.nbytes / 2**20:.0f} MiB, worker memory {sum(limits) / 2**20:.0f} MiB in all")
    for name, v in values.items():
        print(f"   {name}: {v:.3g}")

    # No worker was restarted (one past its memory limit is killed and replaced), and each
    # stayed below its limit all along (its peak resident size).
    assert set(client.scheduler_info()["workers"]) == before
    peaks = client.run(lambda: resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024)
    print(f"   peak worker memory: {max(peaks.values()) / 2**20:.0f} MiB (limit "
          f"{min(limits) / 2**20:.0f} MiB)")
    assert max(peaks.values()) < min(limits)
    assert ran_on == before
    assert values["unique rows"] > 0.999 * N
    assert values["quaternion -> matrix"] <= ROTATION_TOL
    assert values["matrix -> euler"] <= ANGLE_TOL
    assert values["euler -> matrix (round trip)"] <= ROTATION_TOL
    assert values["pose apply"] <= 1e-13  # |t| <= 10 and |p| <= 1: a few ulp of 10


@pytest.mark.filterwarnings("ignore:Port .* is already in use")  # the fixture's cluster has 8787
def test_docs_example():
    """The runnable block of docs/python.md's "Millions of poses on a cluster", as printed there
    (its own small cluster)."""
    doc = os.path.join(os.path.dirname(__file__), "..", "..", "docs", "python.md")
    if not os.path.exists(doc):
        pytest.skip("docs/python.md is not beside this test (not run from the source tree)")
    text = open(doc, encoding="utf-8").read()
    section = text.split("## Millions of poses on a cluster", 1)[1].split("\n## ", 1)[0]
    block = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    namespace = {"__name__": "__main__"}
    exec(compile(block, doc + " (Millions of poses on a cluster)", "exec"), namespace)

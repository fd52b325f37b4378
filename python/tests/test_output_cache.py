"""gimbal.output_cache: large outputs reuse freed buffers (python/src/output_cache.hpp).

What could go wrong and is checked: a reused buffer still holding the last array's numbers
where a function writes only part of its output (with the private poison switch on, every
buffer given back to the cache is filled with NaN, so every function below, intermediate
arrays of the classes included, runs on poisoned buffers and must equal its result with the
cache off, bit for bit); two live arrays sharing memory; the cap not respected; the switch not
freeing."""

import numpy as np
import pytest

import gimbal

N = 200_000  # every output below is >= 4 MiB (the smallest, N x 3 doubles, is 4.8 MB)
MIN_BYTES = 4 << 20


@pytest.fixture(autouse=True)
def restore_cap():
    cap = gimbal.output_cache()["max_bytes"]
    gimbal.output_cache(256 << 20)
    gimbal._gimbal._output_cache_poison(True)  # every buffer given back is filled with NaN
    yield
    gimbal._gimbal._output_cache_poison(False)
    gimbal.output_cache(cap)


def _inputs():
    rng = np.random.default_rng(20261218)
    q = rng.normal(size=(N, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    R = gimbal.quaternion_to_matrix(q).copy()
    t = rng.normal(scale=1e3, size=(N, 3))
    T = gimbal.pose_from_components(t, q).copy()
    pts = rng.normal(size=(N, 3))
    angles = rng.uniform(-3, 3, size=(N, 3))
    return q, R, t, T, pts, angles


Q, R, TR, T, PTS, ANGLES = _inputs()

# Functions whose outputs are large; each returns one array or a tuple of them.
CALLS = {
    "quaternion_to_matrix": lambda: gimbal.quaternion_to_matrix(Q),
    "matrix_to_quaternion": lambda: gimbal.matrix_to_quaternion(R),
    "euler_to_matrix": lambda: gimbal.euler_to_matrix(ANGLES, "ZYX"),
    "matrix_to_euler": lambda: gimbal.matrix_to_euler(R, "xyz"),
    "quaternion_to_euler": lambda: gimbal.quaternion_to_euler(Q, "ZXZ"),
    "rotvec_to_matrix": lambda: gimbal.rotvec_to_matrix(ANGLES),
    "quaternion_to_rotvec": lambda: gimbal.quaternion_to_rotvec(Q),
    "pose_from_components": lambda: gimbal.pose_from_components(TR, R),
    "pose_to_components": lambda: gimbal.pose_to_components(T, rotation="quat"),
    "pose_apply": lambda: gimbal.pose_apply(T, PTS),
    "pose_apply_one": lambda: gimbal.pose_apply(T[7], PTS),
    "pose_inverse": lambda: gimbal.pose_inverse(T),
    "pose_compose": lambda: gimbal.pose_compose(T, T[::-1]),
    "pose_to_exp_coords": lambda: gimbal.pose_to_exp_coords(T),
    "pose_to_dual_quaternion": lambda: gimbal.pose_to_dual_quaternion(T),
    "Rotation.as_matrix": lambda: gimbal.Rotation.from_quat(Q).as_matrix(),
    # The classes' own compiled helpers (python/src/bind_rotation.cpp).
    "Rotation.from_quat": lambda: gimbal.Rotation.from_quat(Q * 2.0).as_quat(),
    "Rotation.inv": lambda: gimbal.Rotation.from_quat(Q).inv().as_quat(),
    "Rotation.as_quat canonical": lambda: gimbal.Rotation.from_quat(Q).as_quat(canonical=True),
    "Rotation.mul": lambda: (gimbal.Rotation.from_quat(Q) * gimbal.Rotation.from_quat(Q[::-1])).as_quat(),
    "Rotation.as_mrp": lambda: gimbal.Rotation.from_quat(Q).as_mrp(),
    "Rotation.from_mrp": lambda: gimbal.Rotation.from_mrp(ANGLES / 4).as_quat(),
    "Rotation.as_rotvec": lambda: gimbal.Rotation.from_quat(Q).as_rotvec(),
    "Rotation.as_davenport": lambda: gimbal.Rotation.from_quat(Q).as_davenport(np.eye(3), "extrinsic"),
    "RigidTransform.from_translation": lambda: gimbal.RigidTransform.from_translation(TR).as_matrix(),
    "RigidTransform.from_rotation": lambda: gimbal.RigidTransform.from_rotation(
        gimbal.Rotation.from_quat(Q)).as_matrix(),
    "RigidTransform.apply": lambda: gimbal.RigidTransform.from_matrix(T).apply(PTS),
}


def _arrays(result):
    return list(result) if isinstance(result, tuple) else [result]


@pytest.mark.parametrize("name", sorted(CALLS))
def test_reused_poisoned_buffer_gives_the_uncached_result(name):
    gimbal.output_cache(0)
    reference = [a.copy() for a in _arrays(CALLS[name]())]
    assert all(a.nbytes >= MIN_BYTES for a in reference)
    gimbal.output_cache(256 << 20)
    first = _arrays(CALLS[name]())
    for a in first:
        a.fill(np.nan)  # what a reused buffer holds must never show through
    del a
    del first
    reused = gimbal.output_cache()["reused"]
    again = _arrays(CALLS[name]())
    assert gimbal.output_cache()["reused"] >= reused + len(again)
    for got, want in zip(again, reference):
        np.testing.assert_array_equal(got, want)  # bit for bit (NaN positions too)


def test_freed_buffer_is_reused_and_live_arrays_never_share():
    a = gimbal.quaternion_to_matrix(Q)
    b = gimbal.quaternion_to_matrix(Q)
    assert not np.shares_memory(a, b)
    assert a.flags.writeable and a.flags.c_contiguous and a.base is not None
    address = b.ctypes.data
    before = gimbal.output_cache()
    del b
    assert gimbal.output_cache()["buffers"] == before["buffers"] + 1
    c = gimbal.quaternion_to_matrix(Q)
    assert c.ctypes.data == address
    assert gimbal.output_cache()["reused"] == before["reused"] + 1
    c[0, 0, 0] = 5.0  # the arrays are independent
    assert a[0, 0, 0] != 5.0


def test_small_outputs_and_out_do_not_use_the_cache():
    before = gimbal.output_cache()
    small = gimbal.quaternion_to_matrix(Q[:1000])  # 72 kB
    assert small.base is None and small.flags.owndata
    out = np.empty((N, 3, 3))
    assert gimbal.quaternion_to_matrix(Q, out=out) is out
    after = gimbal.output_cache()
    assert (after["reused"], after["allocated"]) == (before["reused"], before["allocated"])


def test_cap_evicts_the_oldest_and_zero_turns_it_off():
    n = 200_000  # 14.4 MB of matrices: a buffer of 7 x 2 MiB (sizes go in 2 MiB steps)
    size = 7 << 21
    gimbal.output_cache(2 * size + size // 2)
    a0, a1, a2 = (gimbal.quaternion_to_matrix(Q[:n]) for _ in range(3))
    kept = {a1.ctypes.data, a2.ctypes.data}
    del a0, a1, a2  # freed in this order: a0's buffer is evicted when a2's comes back
    state = gimbal.output_cache()
    assert state["buffers"] == 2 and state["cached_bytes"] == 2 * size
    b1, b2 = gimbal.quaternion_to_matrix(Q[:n]), gimbal.quaternion_to_matrix(Q[:n])
    assert {b1.ctypes.data, b2.ctypes.data} == kept  # both from the cache, a0's is gone
    del b1, b2
    assert gimbal.output_cache(0)["cached_bytes"] == 0
    fresh = gimbal.quaternion_to_matrix(Q)
    assert fresh.base is None and fresh.flags.owndata
    with pytest.raises(ValueError, match="max_bytes must be >= 0"):
        gimbal.output_cache(-1)


def test_a_buffer_larger_than_the_cap_is_freed():
    gimbal.output_cache(MIN_BYTES * 2)
    big = gimbal.quaternion_to_matrix(Q)  # 14.4 MB > cap
    del big
    assert gimbal.output_cache()["cached_bytes"] == 0

"""The Python rows of docs/guarantees.md (section 4) not covered by test_interface.py: huge finite
angles give a rotation, quaternions of any finite non-zero scale are normalised exactly, and the
ValueError for NaN names the index in the caller's array also for non-contiguous and float32
input."""

import math

import numpy as np
import pytest

import gimbal
from conftest import LD, frobenius, quat_wxyz_to_matrix, random_quaternions


def zyx_closed_form(a1, a2, a3):
    """Rz(a1) Ry(a2) Rx(a3) entry by entry, from math.sin/math.cos (glibc: exact argument
    reduction for every finite double), in long double."""
    c1, s1, c2, s2, c3, s3 = (LD(f(a)) for a in (a1, a2, a3) for f in (math.cos, math.sin))
    return np.array([
        [c1 * c2, c1 * s2 * s3 - s1 * c3, c1 * s2 * c3 + s1 * s3],
        [s1 * c2, s1 * s2 * s3 + c1 * c3, s1 * s2 * c3 - c1 * s3],
        [-s2, c2 * s3, c2 * c3],
    ])


HUGE = [(1e300, -1e300, 1e22), (1e22, 0.5, -1e200), (-1.7976931348623157e308, 1e300, 3.0)]


@pytest.mark.parametrize("dtype, huge, tol", [
    (np.float64, HUGE, 8 * np.finfo(np.float64).eps),
    (np.float32, [(1e38, -1e38, 3e37), (3.4e38, 1e20, -2.5)], 8 * np.finfo(np.float32).eps),
])
def test_huge_angles_give_a_rotation(dtype, huge, tol):
    a = np.array(huge, dtype=dtype)
    R = gimbal.euler_to_matrix(a, "ZYX")
    assert R.dtype == dtype
    eye = np.broadcast_to(np.eye(3), R.shape)
    R64 = R.astype(np.float64)
    assert np.abs(R64.transpose(0, 2, 1) @ R64 - eye).max() <= tol
    assert np.abs(np.linalg.det(R64) - 1).max() <= tol
    for k, (a1, a2, a3) in enumerate(a.tolist()):  # the float32 values, exactly, as doubles
        ref = zyx_closed_form(a1, a2, a3)
        assert np.abs(R64[k] - ref.astype(np.float64)).max() <= tol, k
    # The quaternion path gives the same rotation.
    q = gimbal.euler_to_quaternion(a, "ZYX", scalar_first=True)
    assert frobenius(quat_wxyz_to_matrix(q.astype(np.float64)), R64).max() <= 4 * tol
    # Back to angles: canonical ranges, reproducing the matrix.
    e = gimbal.matrix_to_euler(R, "ZYX").astype(np.float64)
    assert (e > -np.pi).all() and (e <= np.pi).all() and (np.abs(e[:, 1]) <= np.pi / 2).all()
    back = np.array([zyx_closed_form(*row).astype(np.float64) for row in e.tolist()])
    assert frobenius(back, R64).max() <= 4 * tol
    # In degrees: the largest finite value converts to a finite radian angle.
    Rd = gimbal.euler_to_matrix(np.array([np.finfo(dtype).max, -1e30, 7.0], dtype=dtype), "xyz", degrees=True)
    Rd = Rd.astype(np.float64)
    assert np.abs(Rd.T @ Rd - np.eye(3)).max() <= tol


@pytest.mark.parametrize("scale", [1e-300, 1e-310, 1e300, 1e-3, 1e3, -2.0])
def test_quaternions_of_any_finite_scale_are_normalised(scale, rng):
    """Far from unit norm a quaternion is refused by default (tolerance policy) and normalised
    with orthonormalize=True, at any finite scale."""
    q = random_quaternions(rng, 50) * scale
    with pytest.raises(ValueError, match=r"^q: not a unit quaternion at index \(0,\)"):
        gimbal.quaternion_to_matrix(q, scalar_first=True)
    # Reference: normalised in long double, whose exponent range holds the squares.
    ref = quat_wxyz_to_matrix(q)
    got = gimbal.quaternion_to_matrix(q, scalar_first=True, orthonormalize=True)
    assert np.isfinite(got).all()
    assert frobenius(got, ref).max() <= 1e-15
    # orthogonal within the C++ bound for quaternion -> matrix (16 eps, GuaranteesAccuracy)
    assert np.abs(got.transpose(0, 2, 1) @ got - np.eye(3)).max() <= 16 * np.finfo(np.float64).eps
    e = gimbal.quaternion_to_euler(q, "ZYX", scalar_first=True, orthonormalize=True)
    assert frobenius(gimbal.euler_to_matrix(e, "ZYX"), ref).max() <= 1e-14


def test_non_finite_index_in_non_contiguous_and_float32_input(rng):
    big = np.zeros((8, 3, 3))
    big[:] = np.eye(3)
    view = big[::2]  # (4, 3, 3), not contiguous
    view[3, 1, 2] = np.nan
    assert not view.flags.c_contiguous
    with pytest.raises(ValueError, match=r"^R: non-finite value nan at index \(3, 1, 2\)$"):
        gimbal.matrix_to_euler(view, "ZYX")
    f = np.asfortranarray(view.astype(np.float32))
    with pytest.raises(ValueError, match=r"^R: non-finite value nan at index \(3, 1, 2\)$"):
        gimbal.matrix_to_quaternion(f, scalar_first=True)
    q = np.tile(np.array([1, 0, 0, 0], dtype=np.float32), (6, 1))
    q[5, 0] = np.float32(np.inf)
    with pytest.raises(ValueError, match=r"^q: non-finite value inf at index \(5, 0\)$"):
        gimbal.quaternion_to_euler(q[:, :], "XYZ", scalar_first=True)
    q[5] = 0
    with pytest.raises(ValueError, match=r"^q: zero quaternion \(no rotation\) at index \(5,\)$"):
        gimbal.quaternion_to_matrix(q, scalar_first=True)
    a = np.zeros((3, 5), dtype=np.float32).T  # (5, 3), transposed view
    a[2, 1] = -np.inf
    with pytest.raises(ValueError, match=r"^angles: non-finite value -inf at index \(2, 1\)$"):
        gimbal.euler_to_quaternion(a, "zxz", scalar_first=True)
    # The input arrays are not modified by the failed calls.
    assert np.isnan(view[3, 1, 2]) and q[5].tolist() == [0, 0, 0, 0]


def test_float32_input_uses_the_float32_tolerance(rng):
    R = quat_wxyz_to_matrix(random_quaternions(rng, 10)).astype(np.float32)
    gimbal.matrix_to_euler(R, "ZYX")  # rounded rotations pass (1e-4)
    R[6] = -R[6]
    with pytest.raises(ValueError, match=r"^R: not a rotation matrix at index \(6,\): det = -1 <= 0"):
        gimbal.matrix_to_euler(R, "ZYX")


@pytest.mark.parametrize("func, euler, huge_value", [
    (lambda R: gimbal.matrix_to_euler(R, "ZYX"), True, 1e300),
    (lambda R: gimbal.matrix_to_euler(R, "zxz"), True, 1e300),
    (lambda R: gimbal.matrix_to_euler(R, "XYZ", out=np.empty(R.shape[:-1])), True, 1e300),
    (lambda R: gimbal.matrix_to_euler(R.astype(np.float32), "yxy"), True, 3e38),  # < float32 max
    (lambda R: gimbal.matrix_to_quaternion(R, scalar_first=True), False, 1e300),
    (lambda R: gimbal.matrix_to_quaternion(R, out=np.empty(R.shape[:-2] + (4,)), scalar_first=True), False, 1e300),
])
def test_non_finite_matrix_found_from_the_batch_count(func, euler, huge_value, rng):
    """Matrix inputs are validated by the count of non-finite outputs the batch call returns
    (an element with a NaN/Inf input comes back all NaN and is counted): the error must still
    name the exact input index and value, at every position of a batch of several chunks with
    a scalar tail (n = 70001), and finite entries far too large for a rotation (whose angles
    overflow) must raise too, never return NaN. (matrix_to_quaternion of such a matrix is a finite
    unit quaternion of some rotation, as for any non-rotation without check_rotation.)"""
    n = 70_001  # 19 of the wrapper's chunks, the last one ending in a scalar tail
    R = quat_wxyz_to_matrix(random_quaternions(rng, n)).astype(np.float64)
    for idx, (i, j) in [(0, (0, 1)), (n // 2, (2, 2)), (n - 2, (0, 0)), (n - 1, (1, 0))]:
        bad = R.copy()
        bad[idx, i, j] = np.inf
        with pytest.raises(ValueError, match=rf"R: non-finite value inf at index \({idx}, {i}, {j}\)"):
            func(bad)
    huge = R.copy()
    huge[123] = huge_value
    with pytest.raises(ValueError, match=r"R: not a rotation matrix at index \(123,\): its entries are far too large"):
        func(huge)


@pytest.mark.parametrize("func, width, name", [
    (lambda a: gimbal.euler_to_matrix(a, "ZYX"), 3, "angles"),
    (lambda a: gimbal.euler_to_matrix(a, "xzx", out=np.empty(a.shape + (3,), a.dtype)), 3, "angles"),
    (lambda a: gimbal.euler_to_quaternion(a.astype(np.float32), "YZX", scalar_first=True), 3, "angles"),
    (lambda q: gimbal.quaternion_to_euler(q, "ZYX", scalar_first=True), 4, "q"),
    (lambda q: gimbal.quaternion_to_euler(q.astype(np.float32), "zyz", scalar_first=False), 4, "q"),
])
def test_non_finite_angles_and_quaternions_found_from_the_batch_count(func, width, name, rng):
    """The same for angle and quaternion input: every position of a batch of several chunks
    with a scalar tail, NaN and -Inf, named by index and value."""
    n = 100_003
    x = rng.uniform(-3, 3, (n, 3)) if width == 3 else random_quaternions(rng, n)
    for idx, k, value, text in [(0, 0, np.nan, "nan"), (n // 3, width - 1, -np.inf, "-inf"),
                                (n - 1, 1, np.nan, "nan")]:
        bad = x.copy()
        bad[idx, k] = value
        with pytest.raises(ValueError, match=rf"^{name}: non-finite value {text} at index \({idx}, {k}\)$"):
            func(bad)
    assert np.isfinite(func(x)).all()


@pytest.mark.parametrize("dtype", [np.float64, np.float32])
def test_non_unit_quaternions_anywhere_in_a_large_batch_are_normalised(dtype, rng):
    """quaternion_to_matrix and quaternion_to_euler validate through the batch engine's count (non-unit
    quaternions come back NaN and counted); a chunk with any goes down the normalising path.
    Scaled quaternions at the start, middle and scalar tail of a many-chunk batch must give the
    matrix of their unit quaternion (long-double reference) and the same angles as the unit
    input, and their neighbours must be untouched."""
    n = 100_003
    q = random_quaternions(rng, n)
    scaled = q.copy()
    picks = [0, n // 2, n - 1]
    scaled[picks] *= np.array([[3.0], [0.25], [1 + 1e-10]])
    q_t, scaled_t = q.astype(dtype), scaled.astype(dtype)
    tol = 16 * np.finfo(dtype).eps  # the C++ bound for quaternion -> matrix (16 eps)
    ref = quat_wxyz_to_matrix(q_t.astype(np.float64))
    with pytest.raises(ValueError, match=r"^q: not a unit quaternion at index \(0,\)"):
        gimbal.quaternion_to_matrix(scaled_t, scalar_first=True)
    got = gimbal.quaternion_to_matrix(scaled_t, scalar_first=True, orthonormalize=True)
    assert got.dtype == dtype
    assert frobenius(got.astype(np.float64), ref).max() <= tol
    unit = gimbal.quaternion_to_matrix(q_t, scalar_first=True)
    mask = np.ones(n, bool)
    mask[picks] = False
    assert np.array_equal(got[mask], unit[mask])
    e_scaled = gimbal.quaternion_to_euler(scaled_t, "XZY", scalar_first=True, orthonormalize=True)
    e_unit = gimbal.quaternion_to_euler(q_t, "XZY", scalar_first=True)
    assert np.array_equal(e_scaled[mask], e_unit[mask])
    d = np.abs(np.angle(np.exp(1j * (e_scaled[picks].astype(np.float64) - e_unit[picks]))))
    assert d.max() <= (1e-14 if dtype == np.float64 else 2e-6)

"""The input tolerance policy on every function that takes a matrix or a quaternion: reflections,
zero, scaled, 1e-7-noisy and NaN input, float32 and float64, the index in the message, tol=,
orthonormalize=True and check=False; and where SciPy changed (det <= 0 refused since 1.15)."""

import re

import numpy as np
import pytest
import scipy
from scipy.spatial.transform import Rotation

import gimbal
from conftest import frobenius, random_quaternions, random_rotations

# Every public function with a matrix / quaternion argument, as f(x, **policy keywords).
MATRIX_FUNCS = {
    "matrix_to_euler": lambda R, **k: gimbal.matrix_to_euler(R, "ZYX", **k),
    "matrix_to_quaternion": lambda R, **k: gimbal.matrix_to_quaternion(R, **k),
    "matrix_to_rotvec": lambda R, **k: gimbal.matrix_to_rotvec(R, **k),
    "matrix_to_axis_angle": lambda R, **k: gimbal.matrix_to_axis_angle(R, **k)[0],
    "compose": lambda R, **k: gimbal.compose(R, np.eye(3), **k),
    "inverse": lambda R, **k: gimbal.inverse(R, **k),
    "apply": lambda R, **k: gimbal.apply(R, [1.0, 2.0, 3.0], **k),
    "slerp": lambda R, **k: gimbal.slerp(R, np.eye(3), 0.0, **k),
    "geodesic_distance": lambda R, **k: gimbal.geodesic_distance(R, np.eye(3), **k),
    "mean": lambda R, **k: gimbal.mean(R, **k),
}
QUAT_FUNCS = {
    "quaternion_to_euler": lambda q, **k: gimbal.quaternion_to_euler(q, "ZYX", **k),
    "quaternion_to_matrix": lambda q, **k: gimbal.quaternion_to_matrix(q, **k),
    "quaternion_to_rotvec": lambda q, **k: gimbal.quaternion_to_rotvec(q, **k),
    "quaternion_to_axis_angle": lambda q, **k: gimbal.quaternion_to_axis_angle(q, **k)[0],
    "compose": lambda q, **k: gimbal.compose(q, [0, 0, 0, 1.0], **k),
    "inverse": lambda q, **k: gimbal.inverse(q, **k),
    "apply": lambda q, **k: gimbal.apply(q, [1.0, 2.0, 3.0], **k),
    "slerp": lambda q, **k: gimbal.slerp(q, [0, 0, 0, 1.0], 0.0, **k),
    "geodesic_distance": lambda q, **k: gimbal.geodesic_distance(q, [0, 0, 0, 1.0], **k),
    "mean": lambda q, **k: gimbal.mean(q, **k),
}
DTYPES = [np.float64, np.float32]


def batch_of_rotations(rng, dtype, shape=(3, 4)):
    return random_rotations(rng, int(np.prod(shape))).reshape(shape + (3, 3)).astype(dtype)


@pytest.mark.parametrize("name", sorted(MATRIX_FUNCS))
@pytest.mark.parametrize("dtype", DTYPES)
def test_matrix_policy(name, dtype, rng):
    f = MATRIX_FUNCS[name]
    R = batch_of_rotations(rng, dtype)
    f(R)  # rotations rounded to the dtype pass the default tolerance
    tol = 1e-5 if dtype == np.float64 else 1e-4
    # within tol: accepted as it is
    noisy = R.copy()
    noisy[1, 2] += (1e-7 if dtype == np.float64 else 1e-5) * np.array([[1, -1, 0], [0, 1, 1], [1, 0, -1]], dtype)
    f(noisy)
    # a reflection, at index (2, 1): always refused, also with orthonormalize=True
    refl = R.copy()
    refl[2, 1] = -refl[2, 1]
    for kw in [{}, {"orthonormalize": True}, {"tol": 10.0}]:
        with pytest.raises(ValueError, match=r"^(R|a|r|r0): not a rotation matrix at index \(2, 1\): det = -1 <= 0") as e:
            f(refl, **kw)
        assert "orthonormalize=True does not apply" in str(e.value)
    # the zero matrix: det 0, refused
    zero = R.copy()
    zero[0, 3] = 0
    with pytest.raises(ValueError, match=r"^(R|a|r|r0): not a rotation matrix at index \(0, 3\): det = 0 <= 0"):
        f(zero, orthonormalize=True)
    # scaled by 1.01: beyond tol, with the measured deviation and the remedies in the message
    scaled = R.copy()
    scaled[1, 0] *= 1.01
    with pytest.raises(ValueError) as e:
        f(scaled)
    msg = str(e.value)
    assert re.match(r"^(R|a|r|r0): not a rotation matrix at index \(1, 0\): max \|R\^T R - I\| = 0.0201", msg), msg
    assert f"beyond tol = {tol:g}" in msg and "|det R - 1| = 0.0303" in msg
    for remedy in ("tol=", "orthonormalize=True", "check=False"):
        assert remedy in msg
    f(scaled, tol=0.05)  # tol widens it
    f(scaled, check=False)  # the caller vouches
    # orthonormalize=True: the result is that of the nearest rotation
    if name != "mean":
        want = f(gimbal.nearest_rotation(scaled)[1, 0])
        got = f(scaled, orthonormalize=True)
        np.testing.assert_allclose(np.asarray(got)[1, 0], want, atol=4e-6 if dtype == np.float32 else 1e-14)
    # NaN: always refused, named by its full index, even with check=False
    bad = R.copy()
    bad[2, 3, 1, 2] = np.nan
    for kw in [{}, {"check": False}]:
        with pytest.raises(ValueError, match=r"^(R|a|r|r0): " + re.escape("non-finite value nan at index (2, 3, 1, 2)")):
            f(bad, **kw)


@pytest.mark.parametrize("name", sorted(QUAT_FUNCS))
@pytest.mark.parametrize("dtype", DTYPES)
def test_quaternion_policy(name, dtype, rng):
    f = QUAT_FUNCS[name]
    q = random_quaternions(rng, 12).reshape(3, 4, 4).astype(dtype)
    f(q)
    tol = 1e-5 if dtype == np.float64 else 1e-4
    # within tol (1e-7 off unit norm): accepted and normalised -> the same result as the unit one
    noisy = q * dtype(1 + (1e-7 if dtype == np.float64 else 1e-5))
    np.testing.assert_allclose(f(noisy), f(q), atol=1e-14 if dtype == np.float64 else 1e-6)
    # scaled: refused with | |q| - 1 | and the remedies, normalised with orthonormalize=True
    scaled = q.copy()
    scaled[2, 1] *= 2
    with pytest.raises(ValueError) as e:
        f(scaled)
    msg = str(e.value)
    assert re.match(r"^(q|a|r|r0): not a unit quaternion at index \(2, 1\): \| \|q\| - 1 \| = 1,", msg), msg
    assert f"beyond tol = {tol:g}" in msg
    for remedy in ("tol=", "orthonormalize=True", "check=False"):
        assert remedy in msg
    np.testing.assert_allclose(f(scaled, orthonormalize=True), f(q), atol=1e-14 if dtype == np.float64 else 1e-6)
    np.testing.assert_allclose(f(scaled, tol=1.5), f(q), atol=1e-14 if dtype == np.float64 else 1e-6)
    # zero: always refused
    zero = q.copy()
    zero[1, 3] = 0
    for kw in [{}, {"orthonormalize": True}, {"check": False}]:
        with pytest.raises(ValueError, match=r"^(q|a|r|r0): " + re.escape("zero quaternion (no rotation) at index (1, 3)")):
            f(zero, **kw)
    bad = q.copy()
    bad[0, 2, 3] = np.inf
    with pytest.raises(ValueError, match=r"^(q|a|r|r0): " + re.escape("non-finite value inf at index (0, 2, 3)")):
        f(bad)


def test_policy_keywords_checked():
    with pytest.raises(ValueError, match=r"^tol: must be a finite number >= 0"):
        gimbal.matrix_to_euler(np.eye(3), "ZYX", tol=-1.0)
    with pytest.raises(ValueError, match=r"^orthonormalize: needs check=True"):
        gimbal.quaternion_to_matrix([0, 0, 0, 1.0], orthonormalize=True, check=False)


def test_printed_to_six_decimals_passes(rng):
    """The default tol lets a rotation printed to six decimals through (as the CLI's)."""
    R = np.round(random_rotations(rng, 1000), 6)
    angles = gimbal.matrix_to_euler(R, "ZYX")
    assert frobenius(gimbal.euler_to_matrix(angles, "ZYX"), R).max() <= 1e-5
    q = np.round(Rotation.from_matrix(R).as_quat(), 6)
    gimbal.quaternion_to_matrix(q)


def test_large_batch_check_finds_the_one_bad_matrix(rng):
    """The check runs over every chunk (the batch is cut in ~3600-matrix chunks): one drifted
    matrix anywhere is found, with its index."""
    R = random_rotations(rng, 20_000)
    for idx in [0, 3641, 19_999]:
        bad = R.copy()
        bad[idx] *= 1.001
        with pytest.raises(ValueError, match=rf"^R: not a rotation matrix at index \({idx},\): max"):
            gimbal.matrix_to_euler(bad, "ZYX")
        fixed = gimbal.matrix_to_quaternion(bad, orthonormalize=True)
        np.testing.assert_array_equal(np.delete(fixed, idx, 0), np.delete(gimbal.matrix_to_quaternion(R), idx, 0))


@pytest.mark.skipif(tuple(int(x) for x in scipy.__version__.split(".")[:2]) < (1, 15),
                    reason="SciPy refuses det <= 0 since 1.15; this checks today's SciPy")
def test_det_refusal_agrees_with_current_scipy():
    refl = np.diag([1.0, 1.0, -1.0])
    with pytest.raises(ValueError, match="determinant"):
        Rotation.from_matrix(refl)
    with pytest.raises(ValueError, match=r"det = -1 <= 0"):
        gimbal.matrix_to_euler(refl, "ZYX")
    # Where SciPy still accepts a non-orthogonal matrix (it projects silently), gimbal asks.
    scaled = 1.01 * np.eye(3)
    Rotation.from_matrix(scaled)
    with pytest.raises(ValueError, match=r"beyond tol"):
        gimbal.matrix_to_quaternion(scaled)
    np.testing.assert_allclose(gimbal.matrix_to_quaternion(scaled, orthonormalize=True),
                               Rotation.from_matrix(scaled).as_quat(), atol=1e-15)


def test_scalar_first_default_is_scipys(rng):
    """The default quaternion order is SciPy's (x, y, z, w): a SciPy quaternion goes in as is."""
    q = Rotation.random(50, random_state=7).as_quat()
    np.testing.assert_allclose(gimbal.quaternion_to_euler(q, "xyz"), Rotation.from_quat(q).as_euler("xyz"), atol=1e-12)
    R = Rotation.from_quat(q).as_matrix()
    out = gimbal.matrix_to_quaternion(R)
    assert np.abs(np.abs(np.einsum("ij,ij->i", out, q)) - 1).max() <= 1e-15
    assert (out[:, 3] >= 0).all()
    wxyz = gimbal.matrix_to_quaternion(R, scalar_first=True)
    np.testing.assert_array_equal(wxyz, out[:, [3, 0, 1, 2]])

"""is_rotation and nearest_rotation against NumPy (orthogonality, determinant, SVD)."""

import numpy as np
import pytest

import gimbal
from conftest import frobenius, random_rotations


def svd_nearest_rotation(M):
    """Frobenius-nearest rotation by SVD: U diag(1, 1, det(U V^T)) V^T (Kabsch/Umeyama)."""
    U, _, Vt = np.linalg.svd(M)
    d = np.sign(np.linalg.det(U @ Vt))
    D = np.zeros(M.shape[:-2] + (3, 3))
    D[..., 0, 0] = D[..., 1, 1] = 1
    D[..., 2, 2] = d
    return U @ D @ Vt


def test_is_rotation_against_numpy(rng):
    R = random_rotations(rng, 300)
    cases = np.concatenate([
        R,                                                  # rotations
        -R[:50],                                            # reflections (det -1)
        R[:50] * 1.001,                                     # scaled
        R[:50] + 1e-6 * rng.standard_normal((50, 3, 3)),    # visibly perturbed
        R[:50] + 1e-12 * rng.standard_normal((50, 3, 3)),   # rounding-level noise
        np.zeros((5, 3, 3)),
    ])
    ok = gimbal.is_rotation(cases)
    gram_err = np.abs(np.swapaxes(cases, -1, -2) @ cases - np.eye(3)).max(axis=(-2, -1))
    det_err = np.abs(np.linalg.det(cases) - 1)
    expect = (gram_err <= 1e-9) & (det_err <= 1e-9)
    np.testing.assert_array_equal(ok, expect)
    assert ok[:300].all() and not ok[300:450].any() and ok[450:500].all()
    # tol moves the line.
    loose = gimbal.is_rotation(cases, tol=1e-4)
    np.testing.assert_array_equal(loose, (gram_err <= 1e-4) & (det_err <= 1e-4))
    assert gimbal.is_rotation(np.eye(3)) is True
    assert gimbal.is_rotation(np.diag([1.0, 1.0, -1.0])) is False


def test_is_rotation_float32(rng):
    R32 = random_rotations(rng, 100).astype(np.float32)
    assert gimbal.is_rotation(R32).all()              # default float32 tolerance 1e-4
    assert not gimbal.is_rotation(R32, tol=1e-9).all()
    assert not gimbal.is_rotation(R32 * np.float32(1.01)).any()


@pytest.mark.parametrize("noise", [1e-12, 1e-6, 1e-2, 0.3])
def test_nearest_rotation_matches_svd(noise, rng):
    M = random_rotations(rng, 200) + noise * rng.standard_normal((200, 3, 3))
    ours = gimbal.nearest_rotation(M)
    ref = svd_nearest_rotation(M)
    assert frobenius(ours, ref).max() <= 1e-12
    assert gimbal.is_rotation(ours).all()


def test_nearest_rotation_of_reflections_and_rotations(rng):
    R = random_rotations(rng, 100)
    # For a reflection the answer is not the polar factor (which is the reflection itself).
    M = -R + 1e-3 * rng.standard_normal((100, 3, 3))
    ours = gimbal.nearest_rotation(M)
    assert frobenius(ours, svd_nearest_rotation(M)).max() <= 1e-10
    assert (np.linalg.det(ours) > 0).all()
    # A rotation is its own nearest rotation.
    assert frobenius(gimbal.nearest_rotation(R), R).max() <= 1e-14
    out32 = gimbal.nearest_rotation(R.astype(np.float32))
    assert out32.dtype == np.float32 and frobenius(out32, R).max() <= 1e-5

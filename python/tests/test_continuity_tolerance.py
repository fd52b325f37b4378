"""continuous=True on estimator output (issue 25): orthonormal matrices and normalised quaternions
whose noise is in the rotation itself, near gimbal lock. With tol= stated, every output reproduces
its input within tol and, within it, the split nearest to the neighbour's is kept; an array is one
series, so samples at lock at its start take the split of the first sample that determines one."""

import numpy as np
import pytest

import gimbal
from conftest import ALL_SEQS, LD, PI_LD, SEED, poles, quat_wxyz_to_matrix, reference_matrix

N = 2000
TOL = 1e-6


def series(seq, pole, n=N):
    """first 2.5 sin t + 1.5 t, middle pole + 1e-4 sin 3t, third 0.7 cos 2t, t in [0, 2 pi]:
    7 crossings of the pole, the first and last samples on it. Long double."""
    t = np.linspace(LD(0), 2 * PI_LD, n, dtype=LD)
    return np.stack([2.5 * np.sin(t) + 1.5 * t, pole + LD("1e-4") * np.sin(3 * t), 0.7 * np.cos(2 * t)],
                    axis=-1)


def project(M):
    """The nearest rotation (SVD, NumPy: independent of gimbal)."""
    U, _, Vt = np.linalg.svd(M)
    d = np.sign(np.linalg.det(U @ Vt))
    return U @ (np.eye(3) * np.stack([np.ones_like(d), np.ones_like(d), d], axis=-1)[..., None, :]) @ Vt


def rotation_angle(A, B):
    """Rotation angle between rotation matrices, from |A - B|_F = 2 sqrt(2) sin(theta / 2), in long
    double (accurate down to the smallest angles)."""
    f = np.sqrt(((np.asarray(A, LD) - np.asarray(B, LD)) ** 2).sum(axis=(-2, -1)))
    return (2 * np.arcsin(f / (2 * np.sqrt(LD(2))))).astype(np.float64)


def excess(angles, seq, R):
    """Rotation angle between R(angles) and R, less the round-trip rounding (1e-15 + eps sum |angle|,
    the unwrapped angles' own rounding)."""
    rounding = 1e-15 + np.finfo(np.float64).eps * np.abs(angles).sum(axis=-1)
    return rotation_angle(reference_matrix(angles, seq), R) - rounding


def worst_step(angles):
    return np.abs(np.diff(angles, axis=0)).max()


def generator_step():
    return worst_step(series("ZYX", PI_LD / 2).astype(np.float64)[:, [0, 2]])


def estimator_matrices(truth, seq, sigma, rng):
    R = reference_matrix(truth, seq)
    return project(R + sigma * rng.standard_normal(R.shape)) if sigma else R


def estimator_quaternions(truth, seq, sigma, rng):
    q = gimbal.matrix_to_quaternion(reference_matrix(truth, seq), scalar_first=True)
    q = q + sigma * rng.standard_normal(q.shape)
    return q / np.linalg.norm(q, axis=-1, keepdims=True)


@pytest.mark.parametrize("seq", ALL_SEQS)
def test_orthonormal_noise_near_the_pole_stays_within_tol_and_smooth(seq):
    """The bar: noise 1e-9 and 1e-7 in the rotation (projected matrices, normalised quaternions),
    both poles, tol=1e-6: every step of every angle within 10x the largest step of the noise-free
    series (same call), every output within tol of its input."""
    for pole in poles(seq):
        truth = series(seq, pole)
        for name, make, convert, as_matrix in [
            ("matrix", estimator_matrices,
             lambda x: gimbal.matrix_to_euler(x, seq, continuous=True, tol=TOL), lambda x: x),
            ("quat", estimator_quaternions,
             lambda x: gimbal.quaternion_to_euler(x, seq, scalar_first=True, continuous=True, tol=TOL),
             quat_wxyz_to_matrix),
        ]:
            clean_in = make(truth, seq, 0.0, np.random.default_rng(SEED))
            clean = convert(clean_in)
            assert excess(clean, seq, as_matrix(clean_in)).max() <= TOL, (seq, name)
            for sigma in (1e-9, 1e-7):
                noisy_in = make(truth, seq, sigma, np.random.default_rng(SEED + int(1e9 * sigma)))
                got = convert(noisy_in)
                where = (seq, float(pole), sigma, name)
                assert worst_step(got) <= 10 * worst_step(clean), where
                assert excess(got, seq, as_matrix(noisy_in)).max() <= TOL, where


def test_without_tol_orthonormal_noise_jumps():
    """The issue as reported: no defect, so no noise estimate: the split follows the noise."""
    R = estimator_matrices(series("ZYX", PI_LD / 2), "ZYX", 1e-9, np.random.default_rng(SEED))
    assert worst_step(gimbal.matrix_to_euler(R, "ZYX", continuous=True)) > 0.1
    held = gimbal.matrix_to_euler(R, "ZYX", continuous=True, tol=TOL)
    assert worst_step(held) <= 10 * generator_step()


@pytest.mark.parametrize("seq", ["ZYX", "xyz", "ZXZ", "yzy"])
def test_first_sample_at_the_pole_takes_the_first_determined_split(seq):
    """Noise-free, the first sample exactly at the pole (gimbal lock), tol= stated (1e-12: the hold
    itself negligible): the array is one series, so it carries the split of the next determined
    sample and the series starts without a jump; fed causally (the first sample alone, then the
    rest with previous=), and without tol= (the causal rule, as before), the lock split (third
    angle 0) jumps by the third angle's 0.7 rad at the second sample."""
    for pole in poles(seq):
        truth = series(seq, pole)
        R = reference_matrix(truth, seq)
        whole, (lock, *_) = gimbal.matrix_to_euler(R, seq, continuous=True, tol=1e-12, return_lock=True)
        assert lock[0]
        assert worst_step(whole) <= 1.01 * generator_step()
        assert excess(whole, seq, R).max() <= 1e-12
        q = gimbal.matrix_to_quaternion(R, scalar_first=True)
        whole_q = gimbal.quaternion_to_euler(q, seq, scalar_first=True, continuous=True, tol=1e-12)
        assert worst_step(whole_q) <= 1.01 * generator_step()
        head = gimbal.matrix_to_euler(R[:1], seq, continuous=True, tol=1e-12)
        rest = gimbal.matrix_to_euler(R[1:], seq, continuous=True, tol=1e-12, previous=head[-1])
        assert worst_step(np.concatenate([head, rest])) > 0.3
        assert worst_step(gimbal.matrix_to_euler(R, seq, continuous=True)) > 0.3


def test_noisy_start_follows_the_anchor():
    """The first sample at the pole within the noise (1e-7), tol=1e-6: the first samples follow
    the anchor backward and never jump."""
    truth = series("ZYX", -PI_LD / 2)
    R = estimator_matrices(truth, "ZYX", 1e-7, np.random.default_rng(SEED))
    got = gimbal.matrix_to_euler(R, "ZYX", continuous=True, tol=TOL)
    assert worst_step(got[:50]) <= 3 * generator_step()
    assert excess(got, "ZYX", R).max() <= TOL

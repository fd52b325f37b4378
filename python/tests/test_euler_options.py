"""matrix_to_euler / quaternion_to_euler options: the alternate solution, gimbal-lock flags and split,
lock tolerance, and the continuity mode."""

import numpy as np
import pytest

import gimbal
from conftest import (
    ALL_SEQS, LD, PI_LD, ROTATION_TOL, angle_diff, frobenius, is_proper, pole_offsets, poles,
    random_rotations, reference_matrix,
)


@pytest.mark.parametrize("seq", ALL_SEQS)
def test_alternate_solution_maps_back_and_is_the_other_branch(seq, rng):
    R = random_rotations(rng, 500)
    p = gimbal.matrix_to_euler(R, seq)
    a = gimbal.matrix_to_euler(R, seq, alternate=True)
    assert frobenius(reference_matrix(a, seq), R).max() <= ROTATION_TOL
    # The other branch, written out: Tait-Bryan (a1 + pi, pi - b, a3 + pi), proper
    # (a1 + pi, -b, a3 + pi), wrapped into (-pi, pi].
    mid = -p[:, 1] if is_proper(seq) else np.pi - p[:, 1]
    expect = np.stack([p[:, 0] + np.pi, mid, p[:, 2] + np.pi], axis=-1)
    assert angle_diff(a, expect).max() <= 1e-12
    assert (a > -np.pi).all() and (a <= np.pi).all()
    assert angle_diff(a, p).max(axis=-1).min() > 1e-3  # really a different triple
    q = gimbal.matrix_to_quaternion(R, scalar_first=True)
    np.testing.assert_allclose(gimbal.quaternion_to_euler(q, seq, alternate=True, scalar_first=True), a, atol=1e-13, rtol=0)


@pytest.mark.parametrize("seq", ["ZYX", "XYZ", "zxy", "ZXZ", "yzy"])
def test_lock_flags_and_split(seq, rng):
    rows, at_pole = [], []
    for pole in poles(seq):
        for off in pole_offsets():
            outer = rng.uniform(-3, 3, size=2)
            rows.append([outer[0], pole + off, outer[1]])
            at_pole.append(off == 0)
    angles = np.array(rows, dtype=LD)
    at_pole = np.array(at_pole)
    R = reference_matrix(angles, seq)
    e, (lock, *_) = gimbal.matrix_to_euler(R, seq, return_lock=True)
    assert lock.dtype == np.bool_
    # Locked exactly at the pole; 10^-15 away the matrix still determines all three angles.
    np.testing.assert_array_equal(lock, at_pole)
    assert (e[lock, 2] == 0).all()
    first = gimbal.matrix_to_euler(R, seq, lock_split="first")
    assert (first[lock, 0] == 0).all()
    np.testing.assert_array_equal(first[~lock], e[~lock])
    for sol in (e, first):
        assert frobenius(reference_matrix(sol, seq), R).max() <= ROTATION_TOL
    # A looser tolerance flags the near-pole matrices too: |cos b| = |sin b| = 10^-k.
    # (3e-6 sits between two offsets, so rounding cannot decide the outcome.)
    _, (lock6, *_) = gimbal.matrix_to_euler(R, seq, return_lock=True, lock_tolerance=3e-6)
    dist = np.array([abs(float(o)) for _ in poles(seq) for o in pole_offsets()])
    np.testing.assert_array_equal(lock6, dist < 3e-6)
    # Same decisions through quaternions, and single-rotation input gives a bool.
    _, (one, *_) = gimbal.matrix_to_euler(R[0], seq, return_lock=True)
    assert one is bool(at_pole[0])
    _, (lq, *_) = gimbal.quaternion_to_euler(gimbal.matrix_to_quaternion(R[~at_pole], scalar_first=True), seq, return_lock=True, scalar_first=True)
    assert not lq.any()


def trajectory(n, seq):
    """A smooth angle path: the first angle turns twice around, the third oscillates over
    +-pi, the middle goes past its pole (so the primary solution would jump branches)."""
    t = np.linspace(0, 1, n)
    pole = 0.0 if is_proper(seq) else np.pi / 2
    a1 = 4 * np.pi * t - 1.0
    a2 = pole + 0.9 * np.sin(2 * np.pi * t) + 0.05  # crosses the pole, never sits on it
    a3 = 3.5 * np.sin(3 * np.pi * t)
    return np.stack([a1, a2, a3], axis=-1)


@pytest.mark.parametrize("seq", ["ZYX", "xyz", "ZXZ", "yxy"])
def test_continuity_follows_a_smooth_path(seq):
    n = 10000  # several of the wrapper's chunks: continuity must carry across them
    path = trajectory(n, seq)
    R = reference_matrix(path, seq)
    plain = gimbal.matrix_to_euler(R, seq)
    assert np.abs(np.diff(plain, axis=0)).max() > 3  # the canonical ranges jump
    smooth = gimbal.matrix_to_euler(R, seq, continuous=True, previous=path[0])
    step = np.abs(np.diff(path, axis=0)).max()
    assert np.abs(np.diff(smooth, axis=0)).max() <= 1.01 * step
    np.testing.assert_allclose(smooth, path, atol=1e-9, rtol=0)
    assert frobenius(reference_matrix(smooth, seq), R).max() <= 4 * ROTATION_TOL  # |angles| ~ 12
    # Without `previous`, the series starts at the primary solution and stays smooth.
    free = gimbal.matrix_to_euler(R, seq, continuous=True)
    np.testing.assert_array_equal(free[0], plain[0])
    assert np.abs(np.diff(free, axis=0)).max() <= 1.01 * step
    # Splitting the series and continuing from the last angles gives the same result.
    half = gimbal.matrix_to_euler(R[: n // 3], seq, continuous=True, previous=path[0])
    rest = gimbal.matrix_to_euler(R[n // 3 :], seq, continuous=True, previous=half[-1])
    np.testing.assert_array_equal(np.concatenate([half, rest]), smooth)
    # Degrees, float32 and quaternions follow the same path.
    deg = gimbal.matrix_to_euler(R, seq, degrees=True, continuous=True, previous=np.rad2deg(path[0]))
    np.testing.assert_array_equal(deg, np.rad2deg(smooth))
    q = gimbal.matrix_to_quaternion(R, scalar_first=True)
    np.testing.assert_allclose(gimbal.quaternion_to_euler(q, seq, continuous=True, previous=path[0], scalar_first=True),
                               path, atol=1e-9, rtol=0)
    s32 = gimbal.matrix_to_euler(R.astype(np.float32), seq, continuous=True, previous=path[0])
    np.testing.assert_allclose(s32, path, atol=5e-4, rtol=0)


def test_continuity_through_gimbal_lock():
    """Through the pole exactly, the split moves first and third angle equally."""
    seq = "ZYX"
    t = np.linspace(-1, 1, 201)
    path = np.stack([0.3 + 0.2 * t, np.pi / 2 + 0.1 * t, -0.4 + 0.2 * t], axis=-1)
    path[100, 1] = PI_LD / 2  # t = 0: exactly at the pole
    R = reference_matrix(path.astype(LD), seq)
    smooth, (lock, *_) = gimbal.matrix_to_euler(R, seq, continuous=True, previous=path[0], return_lock=True)
    assert lock.sum() == 1 and lock[100]
    assert np.abs(np.diff(smooth, axis=0)).max() < 0.01
    assert frobenius(reference_matrix(smooth, seq), R).max() <= ROTATION_TOL


def test_lock_flags_across_chunks():
    """The wrapper works in chunks of ~3600 matrices: flags land at the right index in each."""
    R = np.tile(reference_matrix(np.array([0.1, 0.2, 0.3]), "ZYX"), (20000, 1, 1))
    locked = [0, 3641, 5000, 19999]
    R[locked] = reference_matrix(np.array([0.1, PI_LD / 2, 0], dtype=LD), "ZYX")
    _, (lock, *_) = gimbal.matrix_to_euler(R, "ZYX", return_lock=True)
    assert np.flatnonzero(lock).tolist() == locked
    _, (lockq, *_) = gimbal.quaternion_to_euler(gimbal.matrix_to_quaternion(R, scalar_first=True), "ZYX", return_lock=True, scalar_first=True)
    assert np.flatnonzero(lockq).tolist() == locked

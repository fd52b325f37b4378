"""gimbal against scipy.spatial.transform.Rotation (SciPy 1.10) for all 24 conventions:
random rotations, the near-singular set (middle angle at a pole +- 10^-k, k = 1..15, and exactly
at it) and the 180-degree set. Angles must agree to 1e-12 where the decomposition is unique;
elsewhere both must describe the same rotation (gimbal's to 1e-14). Quaternions up to sign."""

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

import gimbal
from conftest import (
    ALL_SEQS, ANGLE_TOL, LD, PI_LD, QUAT_TOL, ROTATION_TOL, UNIQUE_MIN_LOCK_DISTANCE, angle_diff,
    frobenius, is_proper, lock_distance_from_middle, pole_offsets, poles, quat_diff,
    random_quaternions, random_rotations, reference_matrix,
)

N_RANDOM = 2000


def scipy_euler(R, seq):
    return Rotation.from_matrix(R).as_euler(seq)


def check_against_scipy(R, seq, what):
    """Tolerances: angles to 1e-12 where unique, otherwise the same rotation to 1e-14.
    Returns the masks so callers can add checks."""
    ours = gimbal.matrix_to_euler(R, seq)
    theirs = scipy_euler(R, seq)
    h = lock_distance_from_middle(theirs[..., 1], seq)
    unique = h > UNIQUE_MIN_LOCK_DISTANCE
    d = angle_diff(ours, theirs).max(axis=-1)
    bad = unique & (d > ANGLE_TOL)
    assert not bad.any(), (
        f"{seq} {what}: angles differ from SciPy by {d[bad].max():.3g} at {np.flatnonzero(bad)[:5]}"
    )
    # Everywhere, gimbal's angles reproduce R: checked with SciPy's from_euler and with the
    # long-double reference formula (independent of both implementations).
    err_scipy = frobenius(Rotation.from_euler(seq, ours).as_matrix(), R)
    err_ref = frobenius(reference_matrix(ours, seq), R)
    assert err_scipy.max() <= ROTATION_TOL, f"{seq} {what}: {err_scipy.max():.3g} (SciPy from_euler)"
    assert err_ref.max() <= ROTATION_TOL, f"{seq} {what}: {err_ref.max():.3g} (reference)"
    # And SciPy's own angles are the same rotation, to its accuracy: within 1e-7 rad of the
    # pole it declares gimbal lock and zeroes the third angle, which costs it up to ~3e-7.
    err_theirs = frobenius(reference_matrix(theirs, seq), R)
    assert err_theirs.max() <= 1e-6, f"{seq} {what}: SciPy's angles {err_theirs.max():.3g} off"
    return ours, theirs, unique


@pytest.mark.parametrize("seq", ALL_SEQS)
def test_matrix_to_euler_random(seq, rng):
    R = random_rotations(rng, N_RANDOM)
    _, _, unique = check_against_scipy(R, seq, "random")
    assert unique.mean() > 0.99  # the angle comparison really ran on (almost) all of them


def near_singular_set(seq, rng, per_offset=8):
    """Middle angle = pole + offset (offset 0, +-10^-k), outer angles random, exact matrices."""
    angles = []
    for pole in poles(seq):
        for off in pole_offsets():
            outer = rng.uniform(-np.pi, np.pi, size=(per_offset, 2)).astype(LD)
            mid = np.full(per_offset, pole + off, dtype=LD)
            angles.append(np.stack([outer[:, 0], mid, outer[:, 1]], axis=-1))
    angles = np.concatenate(angles)
    return angles, reference_matrix(angles, seq)


@pytest.mark.parametrize("seq", ALL_SEQS)
def test_matrix_to_euler_near_singular(seq, rng):
    angles, R = near_singular_set(seq, rng)
    ours, theirs, unique = check_against_scipy(R, seq, "near-singular")
    # The set spans both regimes: 10^-1 .. 10^-3 compare angles, the rest rotations.
    assert unique.any() and (~unique).any()
    # The middle angle is well-conditioned even at the pole: it equals the one the matrix was
    # built from, folded into the primary range ([-pi/2, pi/2] Tait-Bryan, [0, pi] proper).
    mid = angles[:, 1]
    if is_proper(seq):
        folded = np.where(mid < 0, -mid, np.where(mid > PI_LD, 2 * PI_LD - mid, mid))
    else:
        folded = np.where(mid > PI_LD / 2, PI_LD - mid, np.where(mid < -PI_LD / 2, -PI_LD - mid, mid))
    mid_err = np.abs(ours[:, 1] - folded.astype(np.float64))
    assert mid_err.max() <= ANGLE_TOL, f"{seq}: middle angle off by {mid_err.max():.3g}"


@pytest.mark.parametrize("seq", ALL_SEQS)
def test_exact_gimbal_lock_splits_like_scipy(seq, rng):
    """At the pole exactly, both libraries set the third angle to 0 and put the determined
    combination in the first (SciPy 1.10 does that for intrinsic and extrinsic alike)."""
    outer = rng.uniform(-np.pi, np.pi, size=(16, 2))
    rows = []
    for pole in poles(seq):
        a = np.zeros((16, 3), dtype=LD)
        a[:, 0], a[:, 1], a[:, 2] = outer[:, 0], pole, outer[:, 1]
        rows.append(a)
    R = reference_matrix(np.concatenate(rows), seq)
    ours, (lock, *_) = gimbal.matrix_to_euler(R, seq, return_lock=True)
    theirs = scipy_euler(R, seq)
    assert lock.all()
    assert (ours[:, 2] == 0).all() and (theirs[:, 2] == 0).all()
    # SciPy's arccos middle angle costs it ~1e-8 at the pole; gimbal's is exact.
    assert angle_diff(ours[:, 0], theirs[:, 0]).max() <= 1e-6
    assert frobenius(reference_matrix(ours, seq), R).max() <= ROTATION_TOL


def half_turns(rng):
    """Rotations by pi about coordinate axes, face and body diagonals, and random axes."""
    axes = [np.eye(3)[i] for i in range(3)]
    for i in range(3):
        for j in range(i + 1, 3):
            for s in (1, -1):
                v = np.zeros(3)
                v[i], v[j] = 1, s
                axes.append(v)
    for signs in ([1, 1, 1], [1, 1, -1], [1, -1, 1], [-1, 1, 1]):
        axes.append(np.array(signs, float))
    axes += list(rng.standard_normal((40, 3)))
    n = np.array(axes, dtype=LD)
    n /= np.sqrt((n * n).sum(axis=-1, keepdims=True))
    R = 2 * n[:, :, None] * n[:, None, :] - np.eye(3, dtype=LD)  # rotation by pi about n
    return R.astype(np.float64)


@pytest.mark.parametrize("seq", ALL_SEQS)
def test_matrix_to_euler_half_turns(seq, rng):
    R = half_turns(rng)
    _, _, unique = check_against_scipy(R, seq, "180-degree")
    assert unique.sum() >= 40


@pytest.mark.parametrize("seq", ALL_SEQS)
def test_angles_at_plus_minus_pi(seq, rng):
    """Angle triples with entries exactly +-pi (and 0): forward conversion against SciPy."""
    vals = np.array([-np.pi, 0.0, np.pi, np.pi / 2, -np.pi / 2])
    grid = np.array(np.meshgrid(vals, vals, vals)).reshape(3, -1).T
    ref = Rotation.from_euler(seq, grid).as_matrix()
    ours = gimbal.euler_to_matrix(grid, seq)
    assert frobenius(ours, ref).max() <= ROTATION_TOL
    check_against_scipy(ours, seq, "+-pi grid")


@pytest.mark.parametrize("seq", ALL_SEQS)
def test_euler_to_matrix_and_quat_random(seq, rng):
    angles = np.stack([rng.uniform(-np.pi, np.pi, N_RANDOM),
                       rng.uniform(-np.pi, np.pi, N_RANDOM),
                       rng.uniform(-np.pi, np.pi, N_RANDOM)], axis=-1)
    rot = Rotation.from_euler(seq, angles)
    assert frobenius(gimbal.euler_to_matrix(angles, seq), rot.as_matrix()).max() <= ROTATION_TOL
    assert frobenius(gimbal.euler_to_matrix(angles, seq), reference_matrix(angles, seq)).max() <= ROTATION_TOL
    q = gimbal.euler_to_quaternion(angles, seq, scalar_first=False)
    assert quat_diff(q, rot.as_quat()).max() <= QUAT_TOL
    wxyz = gimbal.euler_to_quaternion(angles, seq, scalar_first=True)
    assert (wxyz[:, 0] >= 0).all()  # documented canonical sign
    np.testing.assert_array_equal(wxyz, q[:, [3, 0, 1, 2]])


@pytest.mark.parametrize("seq", ALL_SEQS)
def test_quat_to_euler_random(seq, rng):
    q_xyzw = random_quaternions(rng, N_RANDOM)[:, [1, 2, 3, 0]]
    ours = gimbal.quaternion_to_euler(q_xyzw, seq, scalar_first=False)
    theirs = Rotation.from_quat(q_xyzw).as_euler(seq)
    unique = lock_distance_from_middle(theirs[:, 1], seq) > UNIQUE_MIN_LOCK_DISTANCE
    assert angle_diff(ours, theirs)[unique].max() <= ANGLE_TOL
    R = Rotation.from_quat(q_xyzw).as_matrix()
    assert frobenius(reference_matrix(ours, seq), R).max() <= ROTATION_TOL


def test_matrix_quaternion_random_and_half_turns(rng):
    R = np.concatenate([random_rotations(rng, N_RANDOM), half_turns(rng), np.eye(3)[None]])
    theirs = Rotation.from_matrix(R).as_quat()  # xyzw
    ours = gimbal.matrix_to_quaternion(R, scalar_first=False)
    assert quat_diff(ours, theirs).max() <= QUAT_TOL
    wxyz = gimbal.matrix_to_quaternion(R, scalar_first=True)
    np.testing.assert_array_equal(wxyz, ours[:, [3, 0, 1, 2]])
    assert (wxyz[:, 0] >= 0).all()
    back = gimbal.quaternion_to_matrix(theirs, scalar_first=False)
    assert frobenius(back, Rotation.from_quat(theirs).as_matrix()).max() <= ROTATION_TOL
    assert frobenius(back, R).max() <= ROTATION_TOL


def test_degrees_against_scipy(rng):
    angles = rng.uniform(-180, 180, size=(500, 3))
    angles[:, 1] /= 2  # keep ZYX's middle angle inside its range, away from lock
    R = Rotation.from_euler("ZYX", angles, degrees=True).as_matrix()
    assert frobenius(gimbal.euler_to_matrix(angles, "ZYX", degrees=True), R).max() <= ROTATION_TOL
    back = gimbal.matrix_to_euler(R, "ZYX", degrees=True)
    theirs = Rotation.from_matrix(R).as_euler("ZYX", degrees=True)
    unique = np.abs(np.cos(np.deg2rad(theirs[:, 1]))) > UNIQUE_MIN_LOCK_DISTANCE
    assert np.abs(back - theirs)[unique].max() <= 1e-10  # degrees: 1e-12 rad * 57.3
    assert np.abs(back - angles)[unique].max() <= 1e-10

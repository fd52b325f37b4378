"""gimbal.Rotation, Slerp and RotationSpline against SciPy's classes: the hard cases (identity,
tiny angles, half turns, +-pi, gimbal lock) and the documented decisions where gimbal and SciPy
differ (docs/python.md, "Switching from SciPy"); random shapes, broadcasting and indexing are
in test_scipy_rotation_properties.py. N-d shapes need SciPy >= 1.17 (skipped, with the reason,
on Debian's SciPy 1.10).

Tolerances: 1e-14 on unit quaternions, matrices and vectors of unit scale (both libraries are
exact to a few ulps; 1e-14 is about 45 eps), 1e-12 on angles near lock and where SciPy's own
formula cancels (its as_euler takes the middle angle from atan2 of half-angle terms)."""

from __future__ import annotations

import copy
import pickle
import warnings

import numpy as np
import pytest

import gimbal
from gimbal import Rotation, RotationSpline, Slerp

scipy_transform = pytest.importorskip("scipy.spatial.transform")
import scipy  # noqa: E402

SR = scipy_transform.Rotation
SCIPY = tuple(int(x) for x in scipy.__version__.split(".")[:2])
ND = SCIPY >= (1, 17)
needs_nd = pytest.mark.skipif(not ND, reason=f"SciPy {scipy.__version__} has no N-d Rotation (1.17+)")

TOL = 1e-14
ANGLE_TOL = 1e-12


def unit_quats(rng, shape):
    q = rng.normal(size=tuple(shape) + (4,))
    return q / np.linalg.norm(q, axis=-1, keepdims=True)


def assert_same_rotation(q1, q2, tol=TOL):
    """Quaternions equal up to sign, element by element."""
    q1, q2 = np.asarray(q1), np.asarray(q2)
    d = np.minimum(np.abs(q1 - q2).max(axis=-1, initial=0), np.abs(q1 + q2).max(axis=-1, initial=0))
    assert np.all(d <= tol), d.max()


# ---------------------------------------------------------------------------------------------
# Hard cases


def test_identity_tiny_angles_half_turns_and_pi():
    for rotvec in ([0, 0, 0], [1e-8, 0, 0], [0, -3e-9, 1e-9], [np.pi, 0, 0], [0, 0, -np.pi],
                   np.array([1, 1, 1]) * np.pi / np.sqrt(3), [np.pi - 1e-9, 0, 0]):
        ours, ref = Rotation.from_rotvec(rotvec), SR.from_rotvec(rotvec)
        assert_same_rotation(ours.as_quat(), ref.as_quat())
        np.testing.assert_allclose(ours.as_matrix(), ref.as_matrix(), rtol=0, atol=TOL)
        np.testing.assert_allclose(ours.magnitude(), np.linalg.norm(rotvec), rtol=1e-15, atol=0)
        back = ours.as_rotvec()
        if np.linalg.norm(rotvec) < np.pi:  # at pi either of two opposite vectors is right
            np.testing.assert_allclose(back, rotvec, rtol=1e-15, atol=1e-24)
    # identity as constructor, as product with the inverse, and its repr
    r = Rotation.random(7, rng=4)
    np.testing.assert_allclose((r * r.inv()).magnitude(), 0, atol=1e-15)
    assert Rotation.identity().approx_equal(Rotation.from_quat([0, 0, 0, -1]))
    assert repr(Rotation.identity()).startswith("Rotation.from_matrix(array([[1., 0., 0.],")
    if SCIPY >= (1, 12):  # SciPy's repr since 1.12
        assert repr(Rotation.identity()) == repr(SR.identity())


@pytest.mark.parametrize("n", [1, 3, 200003])
def test_inv_is_the_conjugate_with_scipys_sign_and_as_quat_a_copy(n):
    # x, y, z negated and w kept, bit for bit (w < 0 stays negative, as in SciPy; gimbal.inverse
    # canonicalises instead). 200003 quaternions (6.4 MB) take the kernel's streaming path,
    # with a tail; a slice starts 32 bytes into the first array.
    rng = np.random.default_rng(26)
    q = unit_quats(rng, (n,))
    q[0] = [0.0, 0.0, -0.0, -1.0]  # identity with w = -1, signed zeros
    for r in (Rotation.from_quat(q), Rotation.from_quat(q)[1:] if n > 1 else Rotation.from_quat(q)):
        stored = r.as_quat()
        # as_quat's two paths (NumPy's copy below 4 MiB, the batch copy above) against its
        # reordering loop (scalar_first), and against SciPy's stored numbers
        assert stored.tobytes() == np.ascontiguousarray(
            r.as_quat(scalar_first=True)[:, [1, 2, 3, 0]]).tobytes()
        np.testing.assert_allclose(stored, SR.from_quat(stored).as_quat(), rtol=0, atol=1e-15)
        got = r.inv().as_quat()
        expected = np.concatenate([-stored[:, :3], stored[:, 3:]], axis=1)
        assert got.tobytes() == expected.tobytes()
        ref = SR.from_quat(stored).inv().as_quat()  # SciPy normalises again: an ulp
        if SCIPY < (1, 11):  # SciPy negated w before 1.11 (scipy/scipy#17334): -q, the same
            assert_same_rotation(got, ref, tol=1e-15)
            continue
        np.testing.assert_allclose(got, ref, rtol=0, atol=1e-15)
        assert np.array_equal(np.signbit(got[:, 3]), np.signbit(ref[:, 3]))


@pytest.mark.parametrize("seq", ["ZYX", "xyz", "XZY", "ZXZ", "yzy"])
def test_gimbal_lock_no_warning_exact_angles_and_lock_report(seq):
    proper = seq[0].lower() == seq[2].lower()
    middle = 0.0 if proper else np.pi / 2
    angles = np.array([[0.3, middle, 0.2], [0.3, middle + 1e-9, 0.2], [0.3, -middle + 1e-12, -0.4]])
    r = Rotation.from_euler(seq, angles)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # gimbal never warns
        got, lock = r.as_euler(seq, return_lock=True)
    # At the pole to rounding (the quaternion of a rounded pi/2 is at most a few eps from it;
    # gimbal declares lock only within eps, so it may or may not here) and 1e-9 away (not
    # locked; SciPy locks within 1e-7 rad and its angles are then off by up to ~1e-7).
    assert lock.distance[0] <= 4e-16 and not bool(lock.locked[1]) and lock.distance[1] >= 1e-10
    assert_same_rotation(Rotation.from_euler(seq, got).as_quat(), r.as_quat(), ANGLE_TOL)
    if bool(lock.locked[0]):
        assert got[0, 2] == 0.0  # the third angle is 0, the first carries the combination
    if SCIPY >= (1, 11) and bool(lock.locked[0]):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            ref = SR.from_euler(seq, angles[:1]).as_euler(seq)
        np.testing.assert_allclose(got[:1], ref, rtol=0, atol=ANGLE_TOL)


# ---------------------------------------------------------------------------------------------
# The documented decisions


def test_non_unit_quaternions_are_normalised_silently_as_scipy():
    q = np.array([[0.0, 0.0, 0.6, 0.96], [3.0, 4.0, 0.0, 0.0], [1e-200, 0, 0, 1e-200]])  # |q| = 1.2, 5, tiny
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        ours = Rotation.from_quat(q)
    unit = np.array([[0.0, 0.0, 0.6, 0.96], [3.0, 4.0, 0.0, 0.0], [1.0, 0, 0, 1.0]])
    unit /= np.linalg.norm(unit, axis=-1, keepdims=True)  # no underflow: the tiny one scaled up
    np.testing.assert_allclose(ours.as_quat(), unit, rtol=0, atol=2e-16)
    np.testing.assert_allclose(ours.as_quat()[:2], SR.from_quat(q[:2]).as_quat(), rtol=0, atol=TOL)
    # the functional API keeps gimbal's policy: beyond tol it refuses
    with pytest.raises(ValueError, match="not a unit quaternion"):
        gimbal.quaternion_to_matrix(q[0])


def test_zero_nan_and_inf_input_are_refused():
    with pytest.raises(ValueError, match="Found zero norm quaternions"):
        Rotation.from_quat([0.0, 0, 0, 0])
    for bad in (np.nan, np.inf):
        with pytest.raises(ValueError, match="non-finite"):
            Rotation.from_quat([bad, 0, 0, 1])
        with pytest.raises(ValueError, match="non-finite"):
            Rotation.from_matrix(np.diag([1.0, 1.0, bad]))
        with pytest.raises(ValueError, match="non-finite"):
            Rotation.from_euler("xyz", [bad, 0, 0])


def test_from_matrix_projects_like_scipy_and_refuses_reflections():
    rng = np.random.default_rng(7)
    R = SR.random(20, random_state=7).as_matrix()
    for M in (1.2 * R, R + 1e-3 * rng.normal(size=R.shape), R + 1e-9 * rng.normal(size=R.shape)):
        # the nearest rotation, U V^T of the SVD (SciPy >= 1.17 projects the same way; older
        # SciPy converted the matrix as it was)
        U, _, Vt = np.linalg.svd(M)
        np.testing.assert_allclose(Rotation.from_matrix(M).as_matrix(), U @ Vt, rtol=0, atol=1e-13)
        if ND:
            assert_same_rotation(Rotation.from_matrix(M).as_quat(), SR.from_matrix(M).as_quat(), 1e-13)
    with pytest.raises(ValueError, match="Non-positive determinant"):
        Rotation.from_matrix(np.diag([1.0, 1.0, -1.0]))


def test_quaternion_signs():
    """Products, inverses and Slerp keep SciPy's sign; constructors from matrices, angles and
    rotation vectors return w >= 0."""
    rng = np.random.default_rng(11)
    q = unit_quats(rng, (50,))
    q[:, 3] = -np.abs(q[:, 3])
    np.testing.assert_allclose(Rotation.from_quat(q).as_quat(), SR.from_quat(q).as_quat(), rtol=0, atol=TOL)
    angles = rng.uniform(-np.pi, np.pi, size=(50, 3))
    ours = Rotation.from_euler("ZYX", angles).as_quat()
    assert np.all(ours[:, 3] >= 0)
    assert_same_rotation(ours, SR.from_euler("ZYX", angles).as_quat())


def test_pickle_copy_bool_and_errors():
    r = Rotation.random(5, rng=2)
    for clone in (pickle.loads(pickle.dumps(r)), copy.copy(r), copy.deepcopy(r)):
        np.testing.assert_array_equal(clone.as_quat(), r.as_quat())
    assert bool(Rotation.identity(0)) and len(Rotation.identity(0)) == 0
    with pytest.raises(TypeError, match="Single rotation has no len"):
        len(Rotation.identity())
    with pytest.raises(TypeError, match="not subscriptable"):
        Rotation.identity()[0]
    with pytest.raises(ValueError, match="Expected `quat` to have shape"):
        Rotation.from_quat([1.0, 2, 3])


def test_slerp_and_spline_match_scipy():
    rng = np.random.default_rng(5)
    times = np.cumsum(rng.uniform(0.1, 1.0, size=8))
    q = unit_quats(rng, (8,))
    tq = np.concatenate([times, rng.uniform(times[0], times[-1], size=50)])
    s, sref = Slerp(times, Rotation.from_quat(q)), scipy_transform.Slerp(times, SR.from_quat(q))
    np.testing.assert_allclose(s(tq).as_quat(), sref(tq).as_quat(), rtol=0, atol=TOL)
    assert s(times[2]).single
    spline = RotationSpline(times, Rotation.from_quat(q))
    ref = scipy_transform.RotationSpline(times, SR.from_quat(q))
    assert isinstance(spline(tq), Rotation)
    assert_same_rotation(spline(tq).as_quat(), ref(tq).as_quat(), 1e-12)
    for order in (1, 2):
        np.testing.assert_allclose(spline(tq, order), ref(tq, order), rtol=0,
                                   atol=1e-12 * np.abs(ref(tq, order)).max())
    # gimbal's array form is unchanged: quaternions out, no extrapolation
    assert RotationSpline(times, q)(tq).shape == (len(tq), 4)
    with pytest.raises(ValueError, match="extrapolate"):
        RotationSpline(times, q)(times[-1] + 1)


def test_slerp_and_spline_at_and_beyond_the_ends_as_scipy():
    """At the knots both interpolate exactly; beyond them SciPy's Slerp raises ValueError and
    its RotationSpline extrapolates the end segments' cubics (PPoly's default), for rotations,
    rates and accelerations, in both frames: gimbal's classes do the same."""
    rng = np.random.default_rng(11)
    times = np.cumsum(rng.uniform(0.2, 1.0, size=6))
    q = unit_quats(rng, (6,))
    s, sref = Slerp(times, Rotation.from_quat(q)), scipy_transform.Slerp(times, SR.from_quat(q))
    for t in (times[0], times[-1]):
        assert_same_rotation(s(t).as_quat(), q[0 if t == times[0] else -1])
    for t in (times[0] - 1e-12, times[-1] + 1e-12, [times[0], times[-1] + 1.0]):
        with pytest.raises(ValueError):
            sref(t)
        with pytest.raises(ValueError, match="within the range"):
            s(t)
    spline = RotationSpline(times, Rotation.from_quat(q))
    ref = scipy_transform.RotationSpline(times, SR.from_quat(q))
    span = times[-1] - times[0]
    tq = np.concatenate([times[0] - span * np.array([1.0, 0.3, 1e-9]), times[[0, -1]],
                         times[-1] + span * np.array([1e-9, 0.3, 1.0]),
                         rng.uniform(times[0], times[-1], size=5)])
    assert_same_rotation(spline(tq).as_quat(), ref(tq).as_quat(), 1e-12)
    assert_same_rotation(spline(tq[0]).as_quat(), ref(tq[0]).as_quat(), 1e-12)
    assert spline(tq[0]).single and spline(tq[-6], 1).shape == (3,)
    for order in (1, 2):
        want = ref(tq, order)
        np.testing.assert_allclose(spline(tq, order), want, rtol=0, atol=1e-11 * np.abs(want).max())
        # the world frame: R omega_body (SciPy has only the body frame)
        np.testing.assert_allclose(spline(tq, order, frame="world"), ref(tq).apply(want), rtol=0,
                                   atol=1e-11 * np.abs(want).max())


def test_align_vectors_and_groups_match_scipy():
    rng = np.random.default_rng(3)
    b = rng.normal(size=(10, 3))
    R_true = SR.random(random_state=3)
    a = R_true.apply(b) + 1e-3 * rng.normal(size=b.shape)
    w = rng.uniform(0.5, 2, size=10)
    ours, rssd, sens = Rotation.align_vectors(a, b, w, return_sensitivity=True)
    ref, rssd_ref, sens_ref = SR.align_vectors(a, b, w, return_sensitivity=True)
    assert_same_rotation(ours.as_quat(), ref.as_quat(), 1e-13)
    # rssd: gimbal sums the squares; SciPy subtracts two sums and cancels (docs/series.md)
    miss = a - ours.apply(b)
    np.testing.assert_allclose(rssd, np.sqrt(np.sum(w * np.sum(miss**2, axis=1))), rtol=1e-13)
    np.testing.assert_allclose(rssd, rssd_ref, rtol=1e-8)
    np.testing.assert_allclose(sens, sens_ref, rtol=1e-10)
    for group in ("I", "O", "T", "C5", "D3"):
        for axis in "XYZ":
            ours = Rotation.create_group(group, axis)
            ref = SR.create_group(group, axis)
            assert len(ours) == len(ref)
            # the same set of rotations (order aside): each of ours is one of SciPy's
            dist = gimbal.geodesic_distance(ours.as_quat()[:, None], ref.as_quat()[None, :])
            assert np.all(dist.min(axis=1) < 1e-12)

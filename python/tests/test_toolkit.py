"""The toolkit functions against SciPy's Rotation and transforms3d: rotation vectors and
axis-angle, compose / inverse / apply (with broadcasting), slerp, geodesic distance, mean; random,
near-identity and 180-degree sets, float64 and float32."""

import numpy as np
import pytest
from scipy.spatial.transform import Rotation, Slerp
import transforms3d.axangles as t3a
import transforms3d.quaternions as t3q

import gimbal
from conftest import frobenius, quat_diff, random_quaternions

N = 500
EPS = np.finfo(np.float64).eps


def xyzw(q_wxyz):
    return q_wxyz[..., [1, 2, 3, 0]]


def hard_rotvecs(rng):
    """Random directions with angles: random in [0, pi], tiny, exactly pi, pi - 1e-9, 0."""
    axis = rng.standard_normal((N, 3))
    axis /= np.linalg.norm(axis, axis=-1, keepdims=True)
    angle = rng.uniform(0, np.pi, N)
    angle[:50] = 10.0 ** -rng.uniform(1, 15, 50)
    angle[50:60] = np.pi
    angle[60:70] = np.pi - 1e-9
    angle[70] = 0
    return axis * angle[:, None]


def rotvec_reference(r):
    """The rotation of r computed in long double (x87 extended, 64-bit mantissa, on x86-64) from
    the half-angle quaternion (sin(t/2)/t r, cos(t/2)), not rounded: the truth the double
    results are measured against."""
    r = np.asarray(r, np.longdouble)
    t = np.sqrt(np.sum(r * r, axis=-1))
    k = np.where(t > 0, np.sin(t / 2) / np.where(t > 0, t, 1), np.longdouble(0.5))
    x, y, z, w = k * r[:, 0], k * r[:, 1], k * r[:, 2], np.cos(t / 2)
    R = np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
                  2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
                  2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], axis=-1)
    return np.stack([x, y, z, w], axis=-1), R.reshape(-1, 3, 3)


def test_rotvec_to_matrix_and_quat_match_scipy(rng):
    """Against the long-double truth (the bars: a component of the quaternion within 1.5 eps;
    the matrix, whose entries are products of components, within 8 eps Frobenius: SciPy's own
    errors reach 5.6 eps on 2e5 random vectors, gimbal's 7.4) and against SciPy: quaternions to
    4 eps, matrices to 8 eps (two implementations that round differently: even the correctly
    rounded matrix is more than 4 eps from SciPy's for 0.15 % of random vectors)."""
    r = hard_rotvecs(rng)
    ref = Rotation.from_rotvec(r)
    q_true, R_true = rotvec_reference(r)
    err = lambda a, b: np.sqrt(np.sum((np.asarray(a, np.longdouble) - b) ** 2, axis=(-2, -1)))
    R = gimbal.rotvec_to_matrix(r)
    assert err(R, R_true).max() <= 8 * EPS
    assert frobenius(R, ref.as_matrix()).max() <= 8 * EPS
    q = gimbal.rotvec_to_quaternion(r)  # x y z w
    ql = np.asarray(q, np.longdouble)  # q and -q are the same rotation (at pi, both are near)
    assert np.minimum(np.abs(ql - q_true).max(-1), np.abs(ql + q_true).max(-1)).max() <= 1.5 * EPS
    assert quat_diff(q, ref.as_quat()).max() <= 4 * EPS
    assert (q[:, 3] >= 0).all()
    assert quat_diff(gimbal.rotvec_to_quaternion(r, scalar_first=True), ref.as_quat()[:, [3, 0, 1, 2]]).max() <= 4 * EPS
    deg = gimbal.rotvec_to_matrix(np.degrees(r), degrees=True)
    assert frobenius(deg, ref.as_matrix()).max() <= 8 * EPS


def test_matrix_and_quat_to_rotvec_match_scipy(rng):
    r = hard_rotvecs(rng)
    R = Rotation.from_rotvec(r).as_matrix()
    got = gimbal.matrix_to_rotvec(R)
    theirs = Rotation.from_matrix(R).as_rotvec()
    # Below 180 degrees the vector is unique; its condition grows toward pi (both libraries
    # round the axis there), so the tolerance is 1e-13 rather than a few eps.
    regular = np.linalg.norm(r, axis=-1) < np.pi - 1e-6
    assert np.abs(got[regular] - theirs[regular]).max() <= 1e-13
    # At (and next to) 180 degrees r and -r are the same rotation: compare rotations and norms.
    assert frobenius(Rotation.from_rotvec(got).as_matrix(), R).max() <= 1e-14
    assert (np.linalg.norm(got, axis=-1) <= np.pi + 4 * EPS).all()
    q = Rotation.from_matrix(R).as_quat()
    got_q = gimbal.quaternion_to_rotvec(q)
    assert frobenius(Rotation.from_rotvec(got_q).as_matrix(), R).max() <= 1e-14
    assert np.abs(got_q[regular] - theirs[regular]).max() <= 1e-13
    np.testing.assert_allclose(gimbal.matrix_to_rotvec(R, degrees=True), np.degrees(got), rtol=1e-15, atol=1e-13)


def test_tiny_rotvec_keeps_full_relative_accuracy():
    r = np.array([3e-12, -1e-12, 2e-12])
    q = gimbal.rotvec_to_quaternion(r)
    np.testing.assert_allclose(q[:3], r / 2, rtol=1e-15)
    np.testing.assert_allclose(gimbal.quaternion_to_rotvec(q), r, rtol=1e-14)


def test_axis_angle_matches_transforms3d(rng):
    axis = rng.standard_normal((N, 3)) * rng.uniform(0.1, 10, (N, 1))  # any non-zero length
    angle = rng.uniform(-2 * np.pi, 2 * np.pi, N)
    angle[:10] = np.pi
    R = gimbal.axis_angle_to_matrix(axis, angle)
    ref = np.array([t3a.axangle2mat(a, t) for a, t in zip(axis, angle)])
    assert frobenius(R, ref).max() <= 5e-14  # transforms3d: Rodrigues with its own rounding
    q = gimbal.axis_angle_to_quaternion(axis, angle, scalar_first=True)
    ref_q = np.array([t3q.axangle2quat(a, t) for a, t in zip(axis, angle)])
    assert quat_diff(q, ref_q).max() <= 1e-15
    # back: unit axis, angle in [0, pi], the same rotation
    ax, an = gimbal.matrix_to_axis_angle(R)
    assert np.abs(np.linalg.norm(ax, axis=-1) - 1).max() <= 4 * EPS
    assert ((an >= 0) & (an <= np.pi)).all()
    assert frobenius(np.array([t3a.axangle2mat(a, t) for a, t in zip(ax, an)]), R).max() <= 1e-14
    ax_q, an_q = gimbal.quaternion_to_axis_angle(q, scalar_first=True)
    t3 = [t3q.quat2axangle(x) for x in q]
    # transforms3d takes the angle from 2 acos(w), off by ~eps / sin(angle / 2): compare where
    # that is small; gimbal's 2 atan2(|v|, |w|) is checked near 0 in test_geodesic_distance_*.
    regular = (an_q > 0.1) & (an_q < np.pi - 0.1)
    assert np.abs(an_q - np.array([t for _, t in t3]))[regular].max() <= 1e-14
    # broadcasting: one axis, many angles
    many = gimbal.axis_angle_to_matrix([0, 0, 2], np.linspace(0, 1, 7))
    assert many.shape == (7, 3, 3)
    assert frobenius(many, Rotation.from_rotvec(np.outer(np.linspace(0, 1, 7), [0, 0, 1])).as_matrix()).max() <= 4 * EPS
    with pytest.raises(ValueError, match=r"^axis: zero"):
        gimbal.axis_angle_to_matrix([[1, 0, 0], [0, 0, 0]], 1.0)
    assert gimbal.matrix_to_axis_angle(np.eye(3))[1] == 0.0


@pytest.mark.parametrize("rep", ["matrix", "quat"])
def test_compose_inverse_apply_match_scipy(rep, rng):
    qa = xyzw(random_quaternions(rng, N))
    qb = xyzw(random_quaternions(rng, N))
    qb[:10] = -qa[:10]  # compose to the identity through the antipode
    A, B = Rotation.from_quat(qa), Rotation.from_quat(qb)
    a, b = (qa, qb) if rep == "quat" else (A.as_matrix(), B.as_matrix())
    to_m = (lambda x: Rotation.from_quat(x).as_matrix()) if rep == "quat" else (lambda x: x)
    ab = gimbal.compose(a, b)
    assert frobenius(to_m(ab), (A * B).as_matrix()).max() <= 1e-15 * 8
    assert frobenius(to_m(gimbal.inverse(a)), A.inv().as_matrix()).max() <= 8 * EPS
    v = rng.standard_normal((N, 3))
    assert np.abs(gimbal.apply(a, v) - A.apply(v)).max() <= 1e-14
    assert np.abs(gimbal.apply(a, v, inverse=True) - A.apply(v, inverse=True)).max() <= 1e-14
    # broadcasting: one rotation, many vectors; many against many in a grid
    assert np.abs(gimbal.apply(a[3], v) - A[3].apply(v)).max() <= 1e-14
    grid = gimbal.apply(a[:4, None], v[None, :5])
    assert grid.shape == (4, 5, 3)
    for i in range(4):
        assert np.abs(grid[i] - A[i].apply(v[:5])).max() <= 1e-14
    with pytest.raises(ValueError, match=r"do not broadcast"):
        gimbal.apply(a[:3], v)


def test_compose_refuses_mixed_forms_and_keeps_frames(rng):
    q = xyzw(random_quaternions(rng, 3))
    with pytest.raises(ValueError, match=r"one is a matrix and the other a quaternion"):
        gimbal.compose(q, Rotation.from_quat(q).as_matrix())
    # world_from_cam = world_from_body * body_from_cam: apply(world_from_cam, v) is the chain
    world_from_body, body_from_cam = q[0], q[1]
    v_cam = np.array([0.3, -1.0, 2.0])
    chained = gimbal.apply(world_from_body, gimbal.apply(body_from_cam, v_cam))
    assert np.abs(gimbal.apply(gimbal.compose(world_from_body, body_from_cam), v_cam) - chained).max() <= 1e-15 * 8


def test_float32_toolkit_is_computed_in_float32(rng):
    q = xyzw(random_quaternions(rng, 200)).astype(np.float32)
    v = rng.standard_normal((200, 3)).astype(np.float32)
    out = gimbal.apply(q, v)
    assert out.dtype == np.float32
    ref = Rotation.from_quat(q.astype(np.float64)).apply(v.astype(np.float64))
    assert np.abs(out - ref).max() <= 2e-5 * 4
    assert gimbal.apply(q, v.astype(np.float64)).dtype == np.float64  # mixed -> float64
    assert gimbal.compose(q, q).dtype == np.float32


def test_slerp_matches_scipy(rng):
    q0 = xyzw(random_quaternions(rng, 40))
    q1 = xyzw(random_quaternions(rng, 40))
    q1[:5] = Rotation.from_quat(q0[:5]) .__mul__(Rotation.from_rotvec(np.full((5, 3), 1e-9))).as_quat()  # nearly equal
    t = np.linspace(0, 1, 11)
    for i in range(40):
        ref = Slerp([0, 1], Rotation.from_quat([q0[i], q1[i]]))(t).as_matrix()
        got = gimbal.slerp(q0[i], q1[i], t)  # broadcast: one pair, many t
        assert frobenius(Rotation.from_quat(got).as_matrix(), ref).max() <= 1e-14
        R0, R1 = Rotation.from_quat([q0[i], q1[i]]).as_matrix()
        assert frobenius(gimbal.slerp(R0, R1, t), ref).max() <= 1e-14
    # elementwise: pairs against their own t; the end points are the inputs
    assert frobenius(gimbal.quaternion_to_matrix(gimbal.slerp(q0, q1, 0.0)), Rotation.from_quat(q0).as_matrix()).max() <= 1e-15
    assert frobenius(gimbal.quaternion_to_matrix(gimbal.slerp(q0, q1, 1.0)), Rotation.from_quat(q1).as_matrix()).max() <= 1e-14
    # constant angular speed: the distance from q0 grows linearly in t
    d = gimbal.geodesic_distance(q0[10], gimbal.slerp(q0[10], q1[10], t))
    np.testing.assert_allclose(d, t * gimbal.geodesic_distance(q0[10], q1[10]), rtol=1e-12, atol=1e-15)


def test_geodesic_distance_matches_scipy_and_is_accurate_near_0_and_pi(rng):
    qa = xyzw(random_quaternions(rng, N))
    qb = xyzw(random_quaternions(rng, N))
    A, B = Rotation.from_quat(qa), Rotation.from_quat(qb)
    ref = (A.inv() * B).magnitude()
    assert np.abs(gimbal.geodesic_distance(qa, qb) - ref).max() <= 1e-14
    assert np.abs(gimbal.geodesic_distance(A.as_matrix(), B.as_matrix()) - ref).max() <= 1e-14
    assert np.abs(gimbal.geodesic_distance(qa, -qb) - ref).max() <= 1e-14  # sign-independent
    # Known small and near-pi angles from the identity, quaternions written from the angle: full
    # relative accuracy near 0 (acos(w) would give 0 below 1e-8), a few eps absolute near pi.
    axis = np.array([0.6, 0.0, 0.8])
    for angle in [1e-150, 1e-12, 1e-8, 1e-4, 1.0, np.pi - 1e-7, np.pi]:
        b = np.append(axis * np.sin(angle / 2), np.cos(angle / 2))
        got = gimbal.geodesic_distance([0, 0, 0, 1.0], b)
        assert abs(got - angle) <= 4 * EPS * angle, angle
    np.testing.assert_allclose(gimbal.geodesic_distance(qa, qb, degrees=True), np.degrees(ref), rtol=1e-14)


@pytest.mark.parametrize("weighted", [False, True])
def test_mean_matches_scipy(weighted, rng):
    base = Rotation.from_quat(xyzw(random_quaternions(rng, 1)))
    spread = Rotation.from_rotvec(rng.standard_normal((300, 3)) * 0.4)
    rots = base * spread
    w = rng.uniform(0, 2, 300) if weighted else None
    ref = rots.mean(weights=w)
    got_q = gimbal.mean(rots.as_quat(), weights=w)
    got_m = gimbal.mean(rots.as_matrix(), weights=w)
    assert quat_diff(got_q, ref.as_quat()) <= 1e-13
    assert frobenius(got_m, ref.as_matrix()) <= 1e-13
    # leading axes: the mean over all of them
    assert quat_diff(gimbal.mean(rots.as_quat().reshape(30, 10, 4),
                                 weights=None if w is None else w.reshape(30, 10)), ref.as_quat()) <= 1e-13
    # independent formula: the nearest rotation to the weighted average of the matrices (SVD)
    M = np.average(rots.as_matrix(), axis=0, weights=w)
    U, _, Vt = np.linalg.svd(M)
    svd = U @ np.diag([1, 1, np.linalg.det(U @ Vt)]) @ Vt
    assert frobenius(got_m, svd) <= 1e-13


def test_mean_bad_weights():
    q = np.array([[0, 0, 0, 1.0], [0, 0, 1, 0]])
    with pytest.raises(ValueError, match=r"^weights: must be finite and >= 0"):
        gimbal.mean(q, weights=[1, -1])
    with pytest.raises(ValueError, match=r"^weights: expected shape \(2,\)"):
        gimbal.mean(q, weights=[1, 1, 1])
    with pytest.raises(ValueError, match=r"^r: the mean of no rotations"):
        gimbal.mean(np.zeros((0, 4)))

"""Poses (docs/poses.md) against independent implementations: pytransform3d (transform_from,
dual quaternions, exponential coordinates, screw parameters, ScLERP, adjoint), SciPy's
RigidTransform (SciPy >= 1.16), NumPy's own matrix algebra, and closed forms. Hard cases:
zero rotation, 180 degrees and 180 - 1e-9, angles 1e-8 and 1e-12, pure translations,
translations of 1e6 with rotations of 1e-9, float32; bad input names the index and entry."""

import numpy as np
import pytest

import gimbal
from conftest import SEED

try:  # pytransform3d is on the PyPI route (requirements-pypi.txt); Debian has none
    import pytransform3d.transformations as pt
except ImportError:  # pragma: no cover - depends on the environment
    pt = None
try:
    from scipy.spatial.transform import RigidTransform
except ImportError:  # SciPy < 1.16 (Debian's 1.10)
    RigidTransform = None

needs_pt = pytest.mark.skipif(pt is None, reason="pytransform3d not installed (PyPI route only)")
needs_rigid = pytest.mark.skipif(RigidTransform is None, reason="SciPy < 1.16 has no RigidTransform")


def rotation_about(axis, angle):
    """Rodrigues in NumPy, the independent construction of the regime rotations."""
    u = np.asarray(axis, float) / np.linalg.norm(axis)
    K = np.array([[0, -u[2], u[1]], [u[2], 0, -u[0]], [-u[1], u[0], 0]])
    return np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * K @ K


def make_pose(R, t):
    T = np.eye(4)
    T[:3, :3] = R
    T[:3, 3] = t
    return T


def quaternion_to_matrix_rounded(q):
    """R(q) computed in long double (x87 extended on x86-64) and rounded once: rotations whose
    entries are (nearly) correctly rounded, so a round trip measures gimbal alone."""
    q = np.asarray(q, np.longdouble)
    q = q / np.sqrt(np.sum(q * q, axis=-1, keepdims=True))
    x, y, z, w = q[..., 0], q[..., 1], q[..., 2], q[..., 3]
    R = np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
                  2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
                  2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], axis=-1)
    return R.reshape(q.shape[:-1] + (3, 3)).astype(np.float64)


def random_poses(rng, n, scale=1.0):
    R = quaternion_to_matrix_rounded(rng.normal(size=(n, 4)))
    t = scale * rng.normal(size=(n, 3))
    return np.array([make_pose(R[i], t[i]) for i in range(n)])


def regime_poses(rng):
    out = []
    for angle in [0.0, 1e-12, 1e-9, 1e-8, 0.7, 2.0, np.pi - 1e-9, np.pi]:
        for scale in [0.0, 1.0, 1e6]:
            u = rng.normal(size=3)
            u /= np.linalg.norm(u)
            half = np.longdouble(angle) / 2
            q = np.concatenate([np.sin(half) * u.astype(np.longdouble), [np.cos(half)]])
            R = quaternion_to_matrix_rounded(q)
            out.append(make_pose(R, scale * rng.normal(size=3)))
    return np.array(out)


@pytest.fixture
def poses(rng):
    return np.concatenate([random_poses(rng, 200), regime_poses(rng)])


# ----------------------------------------------------------------------------- algebra


def test_components_round_trip_and_layout(rng):
    q = gimbal.euler_to_quaternion(rng.uniform(-3, 3, size=(50, 3)), "ZYX")
    t = rng.normal(size=(50, 3))
    T = gimbal.pose_from_components(t, q)
    assert T.shape == (50, 4, 4)
    np.testing.assert_array_equal(T[:, 3], np.broadcast_to([0, 0, 0, 1], (50, 4)))
    np.testing.assert_allclose(T[:, :3, :3], gimbal.quaternion_to_matrix(q), atol=0)
    np.testing.assert_array_equal(T[:, :3, 3], t)
    t2, q2 = gimbal.pose_to_components(T, rotation="quat")
    np.testing.assert_array_equal(t2, t)
    assert np.max(np.abs(np.abs(np.sum(q2 * q, axis=1)) - 1)) < 1e-15
    t3, R3 = gimbal.pose_to_components(T)
    np.testing.assert_array_equal(R3, T[:, :3, :3])


def test_compose_inverse_apply_match_numpy(poses, rng):
    A, B = poses, poses[::-1].copy()
    np.testing.assert_allclose(gimbal.pose_compose(A, B), A @ B, rtol=0, atol=1e-9)
    inv = gimbal.pose_inverse(A)
    np.testing.assert_allclose(inv @ A, np.broadcast_to(np.eye(4), A.shape), atol=1e-9)
    np.testing.assert_allclose(inv, np.linalg.inv(A), rtol=1e-12, atol=1e-9)
    x = rng.normal(size=(len(A), 3))
    ref = np.einsum("nij,nj->ni", A[:, :3, :3], x) + A[:, :3, 3]
    np.testing.assert_allclose(gimbal.pose_apply(A, x), ref, rtol=1e-15, atol=1e-9)
    ref_d = np.einsum("nij,nj->ni", A[:, :3, :3], x)
    np.testing.assert_allclose(gimbal.pose_apply(A, x, direction=True), ref_d, atol=1e-15)
    back = gimbal.pose_apply(A, gimbal.pose_apply(A, x), inverse=True)
    scale = 1 + np.linalg.norm(A[:, :3, 3], axis=1, keepdims=True)
    assert np.all(np.abs(back - x) <= 4e-15 * scale * (1 + np.abs(x)))


def test_one_pose_many_points_broadcasts(rng):
    T = random_poses(rng, 1)[0]
    x = rng.normal(size=(7, 5, 3))
    got = gimbal.pose_apply(T, x)
    assert got.shape == (7, 5, 3)
    np.testing.assert_allclose(got, x @ T[:3, :3].T + T[:3, 3], rtol=1e-15, atol=1e-15)


@needs_rigid
def test_against_scipy_rigid_transform(poses, rng):
    tf = RigidTransform.from_matrix(poses)
    x = rng.normal(size=(len(poses), 3))
    scale = 1 + np.linalg.norm(poses[:, :3, 3], axis=1, keepdims=True)
    assert np.all(np.abs(gimbal.pose_apply(poses, x) - tf.apply(x)) <= 1e-14 * scale)
    np.testing.assert_allclose(gimbal.pose_inverse(poses), tf.inv().as_matrix(), atol=1e-9)
    ab = RigidTransform.from_matrix(poses) * RigidTransform.from_matrix(poses[::-1].copy())
    np.testing.assert_allclose(gimbal.pose_compose(poses, poses[::-1].copy()), ab.as_matrix(),
                               atol=1e-9)
    # exp coords: SciPy's order is (rotvec, translational part), gimbal's default.
    ours = gimbal.pose_to_exp_coords(poses)
    theirs = tf.as_exp_coords()
    angle = np.linalg.norm(ours[:, :3], axis=1)
    ok = angle < np.pi - 1e-6  # at 180 degrees both signs of the axis are logarithms
    np.testing.assert_allclose(ours[ok], theirs[ok], rtol=1e-10, atol=1e-9)
    # dual quaternions: SciPy's (x, y, z, w) real then dual; equal up to the sign of both.
    dq, dq_s = gimbal.pose_to_dual_quaternion(poses), tf.as_dual_quat()
    sign = np.sign(np.sum(dq[:, :4] * dq_s[:, :4], axis=1, keepdims=True))
    np.testing.assert_allclose(dq, sign * dq_s, atol=1e-9)


# ----------------------------------------------------------------------------- representations


def test_round_trips_to_rounding(poses):
    scale = 1 + np.linalg.norm(poses[:, :3, 3], axis=1)

    def same(T, what):
        rot = np.linalg.norm(T[:, :3, :3] - poses[:, :3, :3], axis=(1, 2))
        tr = np.linalg.norm(T[:, :3, 3] - poses[:, :3, 3], axis=1)
        assert np.max(rot) <= 1.5e-15, what
        assert np.all(tr <= 1.5e-15 * scale), (what, np.max(tr / scale))

    same(gimbal.dual_quaternion_to_pose(gimbal.pose_to_dual_quaternion(poses)), "dual")
    same(gimbal.dual_quaternion_to_pose(
        gimbal.pose_to_dual_quaternion(poses, scalar_first=True), scalar_first=True), "dual wxyz")
    same(gimbal.exp_coords_to_pose(gimbal.pose_to_exp_coords(poses)), "exp")
    same(gimbal.exp_coords_to_pose(gimbal.pose_to_exp_coords(poses, order="v_omega"),
                                   order="v_omega"), "exp v_omega")
    same(gimbal.screw_to_pose(*gimbal.pose_to_screw(poses)), "screw")
    t, q = gimbal.pose_to_components(poses, rotation="quat", scalar_first=True)
    same(gimbal.pose_from_components(t, q, scalar_first=True), "components")


def test_exp_coords_orders_are_halves_swapped(poses):
    a = gimbal.pose_to_exp_coords(poses)
    b = gimbal.pose_to_exp_coords(poses, order="v_omega")
    np.testing.assert_array_equal(a[:, :3], b[:, 3:])
    np.testing.assert_array_equal(a[:, 3:], b[:, :3])


@needs_pt
def test_against_pytransform3d(poses):
    for T in poses[:60]:
        R, p = T[:3, :3], T[:3, 3]
        np.testing.assert_array_equal(pt.transform_from(R, p), T)
        dq = gimbal.pose_to_dual_quaternion(T, scalar_first=True)
        ref = pt.dual_quaternion_from_transform(T)
        assert min(np.max(np.abs(dq - ref)), np.max(np.abs(dq + ref))) < 1e-12
        xi = gimbal.pose_to_exp_coords(T)
        ref_xi = pt.exponential_coordinates_from_transform(T)
        if np.linalg.norm(xi[:3]) < np.pi - 1e-6:
            np.testing.assert_allclose(xi, ref_xi, rtol=1e-9, atol=1e-9)
        np.testing.assert_allclose(gimbal.exp_coords_to_pose(ref_xi), T, atol=1e-9)
        np.testing.assert_allclose(gimbal.se3_adjoint(T), pt.adjoint_from_transform(T),
                                   atol=1e-12 * (1 + np.linalg.norm(p)))
        point, direction, pitch, angle = gimbal.pose_to_screw(T)
        if angle > 1e-6 and angle < np.pi - 1e-6:
            axis, theta = pt.screw_axis_from_exponential_coordinates(ref_xi)
            q, s, h = pt.screw_parameters_from_screw_axis(axis)
            np.testing.assert_allclose(direction, s, atol=1e-9)
            np.testing.assert_allclose(angle, theta, atol=1e-12)
            np.testing.assert_allclose(pitch, h, rtol=1e-9, atol=1e-9)
            # pytransform3d's q is any point of the axis; ours is the one nearest the origin.
            q_near = q - np.dot(q, s) * s
            np.testing.assert_allclose(point, q_near, rtol=1e-9, atol=1e-9)


@needs_pt
def test_sclerp_against_pytransform3d(rng):
    A, B = random_poses(rng, 30), random_poses(rng, 30)
    for s in [0.0, 0.25, 0.5, 0.9, 1.0]:
        got = gimbal.pose_interpolate(A, B, s)
        for k in range(len(A)):
            ref = pt.transform_sclerp(A[k], B[k], s)
            np.testing.assert_allclose(got[k], ref, atol=1e-12)
    np.testing.assert_array_equal(gimbal.pose_interpolate(A, B, 0.0), A)
    np.testing.assert_array_equal(gimbal.pose_interpolate(A, B, 1.0), B)


def test_decoupled_interpolation_closed_form():
    flip = make_pose(np.diag([1.0, -1.0, -1.0]), [2.0, 0.0, 0.0])
    mid = gimbal.pose_interpolate(np.eye(4), flip, 0.5, method="decoupled")
    np.testing.assert_array_equal(mid[:3, 3], [1.0, 0.0, 0.0])
    np.testing.assert_allclose(mid[:3, :3], rotation_about([1, 0, 0], np.pi / 2), atol=1e-15)


def test_screw_closed_form():
    # 90 degrees about the z-parallel line through (1, 0, 0) with pitch 0.5.
    Rz = rotation_about([0, 0, 1], np.pi / 2)
    p0 = np.array([1.0, 0.0, 0.0])
    T = make_pose(Rz, p0 - Rz @ p0 + [0, 0, 0.5 * np.pi / 2])
    point, direction, pitch, angle = gimbal.pose_to_screw(T)
    np.testing.assert_allclose(point, p0, atol=1e-15)
    np.testing.assert_allclose(direction, [0, 0, 1], atol=1e-15)
    assert abs(pitch - 0.5) < 1e-15 and abs(angle - np.pi / 2) < 1e-15
    pure = gimbal.pose_to_screw(make_pose(np.eye(3), [0, 3, 4]))
    assert np.isinf(pure[2]) and pure[3] == 5.0
    np.testing.assert_allclose(gimbal.screw_to_pose(*pure)[:3, 3], [0, 3, 4], atol=1e-15)


# ----------------------------------------------------------------------------- Lie maps


def central_difference(f, x, h=1e-6):
    cols = []
    for i in range(len(x)):
        e = np.zeros(len(x))
        e[i] = h
        cols.append((f(x + e) - f(x - e)) / (2 * h))
    return np.stack(cols, axis=-1)


def test_se3_jacobians_against_finite_differences(rng):
    for _ in range(20):
        xi = np.concatenate([rng.normal(size=3) * 0.8, rng.normal(size=3)])
        T = gimbal.exp_coords_to_pose(xi)
        Tinv = gimbal.pose_inverse(T)
        right = central_difference(
            lambda x: gimbal.pose_to_exp_coords(Tinv @ gimbal.exp_coords_to_pose(x)), xi)
        left = central_difference(
            lambda x: gimbal.pose_to_exp_coords(gimbal.exp_coords_to_pose(x) @ Tinv), xi)
        np.testing.assert_allclose(gimbal.se3_right_jacobian(xi), right, atol=2e-8)
        np.testing.assert_allclose(gimbal.se3_left_jacobian(xi), left, atol=2e-8)
        np.testing.assert_allclose(gimbal.se3_left_jacobian(xi) @ gimbal.se3_left_jacobian_inverse(xi),
                                   np.eye(6), atol=1e-13)
        np.testing.assert_allclose(
            gimbal.se3_right_jacobian(xi) @ gimbal.se3_right_jacobian_inverse(xi), np.eye(6),
            atol=1e-13)
        # (v, omega) order: the same map with the halves swapped.
        perm = [3, 4, 5, 0, 1, 2]
        Jv = gimbal.se3_left_jacobian(xi[perm], order="v_omega")
        np.testing.assert_allclose(Jv, gimbal.se3_left_jacobian(xi)[np.ix_(perm, perm)], atol=0)


def test_so3_jacobians_closed_form_and_tiny_angles(rng):
    w = rng.normal(size=(50, 3))
    th = np.linalg.norm(w, axis=1)[:, None, None]
    W = np.cross(np.eye(3)[None], w[:, None, :])  # W[n, i] = e_i x w
    W = -np.transpose(W, (0, 1, 2))
    K = np.zeros((50, 3, 3))
    K[:, 0, 1], K[:, 0, 2], K[:, 1, 2] = -w[:, 2], w[:, 1], -w[:, 0]
    K = K - np.transpose(K, (0, 2, 1))
    ref = np.eye(3) + (1 - np.cos(th)) / th**2 * K + (th - np.sin(th)) / th**3 * K @ K
    np.testing.assert_allclose(gimbal.so3_left_jacobian(w), ref, atol=1e-14)
    np.testing.assert_allclose(gimbal.so3_right_jacobian(w), np.transpose(ref, (0, 2, 1)),
                               atol=1e-14)
    for a in [1e-8, 1e-12, 0.0]:
        v = np.array([0.6, -0.8, 0.0]) * a
        Kv = np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])
        np.testing.assert_allclose(gimbal.so3_left_jacobian(v), np.eye(3) + Kv / 2 + Kv @ Kv / 6,
                                   atol=2e-16, rtol=0)
        np.testing.assert_allclose(gimbal.so3_left_jacobian_inverse(v),
                                   np.eye(3) - Kv / 2 + Kv @ Kv / 12, atol=2e-16, rtol=0)


def test_adjoint_conjugates_exp(rng):
    for T in random_poses(rng, 20):
        xi = np.concatenate([rng.normal(size=3) * 0.5, rng.normal(size=3)])
        lhs = gimbal.exp_coords_to_pose(gimbal.se3_adjoint(T) @ xi)
        rhs = T @ gimbal.exp_coords_to_pose(xi) @ np.linalg.inv(T)
        np.testing.assert_allclose(lhs, rhs, atol=1e-13)


# ----------------------------------------------------------------------------- bad input


def test_bad_poses_raise_with_index_and_entry():
    T = np.tile(np.eye(4), (3, 1, 1))
    T[2, 3, 1] = 0.25
    with pytest.raises(ValueError, match=r"pose: not a rigid transform at index \(2,\): bottom "
                       r"row entry \(3, 1\) is off by 0.25"):
        gimbal.pose_inverse(T)
    T[2, 3, 1] = 0
    T[1, 2, 2] = -1  # reflection block
    with pytest.raises(ValueError, match=r"pose: not a rotation matrix at index \(1,\): det = -1"):
        gimbal.pose_to_exp_coords(T)
    T[1, 2, 2] = 1
    T[0, 1, 3] = np.nan
    with pytest.raises(ValueError, match=r"non-finite value nan at index \(0, 1, 3\)"):
        gimbal.pose_apply(T, [1.0, 2.0, 3.0])
    with pytest.raises(ValueError, match=r"expected shape \(4, 4\) or \(\.\.\., 4, 4\), got \(3, 4\)"):
        gimbal.pose_inverse(np.eye(4)[:3])
    # within tolerance: accepted; a noisy block is projected on request.
    noisy = np.eye(4)
    noisy[0, 1] = 1e-3
    with pytest.raises(ValueError, match="not a rotation matrix"):
        gimbal.pose_inverse(noisy)
    fixed = gimbal.pose_inverse(noisy, orthonormalize=True)
    np.testing.assert_allclose(fixed[:3, :3] @ fixed[:3, :3].T, np.eye(3), atol=1e-15)
    with pytest.raises(ValueError, match="not a twist order"):
        gimbal.pose_to_exp_coords(np.eye(4), order="xyz")
    with pytest.raises(ValueError, match="not a unit dual quaternion"):
        gimbal.dual_quaternion_to_pose([0, 0, 0, 1, 0, 0, 0, 0.5])


def test_float32_and_large_translations():
    T = make_pose(rotation_about([1, 2, 3], 1e-9), [1e6, -2e6, 3e6])
    back = gimbal.exp_coords_to_pose(gimbal.pose_to_exp_coords(T))
    assert np.linalg.norm(back[:3, 3] - T[:3, 3]) <= 1e-15 * (1 + np.linalg.norm(T[:3, 3]))
    T32 = make_pose(rotation_about([1, 2, 3], 0.5), [1, 2, 3]).astype(np.float32)
    out = gimbal.pose_inverse(T32)
    assert out.dtype == np.float32
    np.testing.assert_allclose(out.astype(float) @ T32.astype(float), np.eye(4), atol=2e-6)


def test_batch_path_equals_checked_path(rng):
    """The compiled batch path (clean input) and the per-element path (taken with
    orthonormalize=True, which projects nothing here) compute the same numbers bit for bit."""
    T = random_poses(rng, 3000, scale=10.0)
    x = rng.normal(size=(3000, 3))
    for direction in [False, True]:
        np.testing.assert_array_equal(
            gimbal.pose_apply(T[0], x, direction=direction),
            gimbal.pose_apply(T[0], x, direction=direction, orthonormalize=True))
        np.testing.assert_array_equal(
            gimbal.pose_apply(T, x, direction=direction),
            gimbal.pose_apply(T, x, direction=direction, orthonormalize=True))
    np.testing.assert_array_equal(gimbal.pose_compose(T, T[::-1]),
                                  gimbal.pose_compose(T, T[::-1], orthonormalize=True))
    np.testing.assert_array_equal(gimbal.pose_compose(T[5], T),
                                  gimbal.pose_compose(T[5], T, orthonormalize=True))
    np.testing.assert_array_equal(gimbal.pose_inverse(T), gimbal.pose_inverse(T, orthonormalize=True))
    t, R = gimbal.pose_to_components(T)
    np.testing.assert_array_equal(gimbal.pose_from_components(t, R), T)
    # float32 through the batch path as well.
    T32, x32 = T.astype(np.float32), x.astype(np.float32)
    out = gimbal.pose_apply(T32[0], x32)
    assert out.dtype == np.float32
    ref = x.astype(np.float64) @ T32[0, :3, :3].astype(np.float64).T + T32[0, :3, 3]
    np.testing.assert_allclose(out, ref, rtol=0, atol=2e-5 * (1 + np.abs(ref)).max())


def test_batch_path_reports_bad_points_and_poses(rng):
    T = random_poses(rng, 10)
    x = rng.normal(size=(10, 3))
    x[7, 2] = np.inf
    with pytest.raises(ValueError, match=r"points: non-finite value inf at index \(7, 2\)"):
        gimbal.pose_apply(T[0], x)
    with pytest.raises(ValueError, match=r"points: non-finite value inf at index \(7, 2\)"):
        gimbal.pose_apply(T, x)
    T[4, 3, 0] = 1e-3
    with pytest.raises(ValueError, match=r"pose: not a rigid transform at index \(4,\)"):
        gimbal.pose_apply(T, np.zeros((10, 3)))
    with pytest.raises(ValueError, match=r"b: not a rigid transform at index \(4,\)"):
        gimbal.pose_compose(T[0], T)


@pytest.mark.parametrize("dtype", [np.float64, np.float32])
def test_fused_check_names_the_first_bad_pose(rng, dtype):
    """N poses go through the batch kernels with the check fused into their pass
    (docs/batch.md, "Poses"); a bad pose anywhere (in a SIMD block of four or in the tail) sends
    the call to the element loop, which names the first one; what is within tol is accepted."""
    n = 1003  # 250 blocks of four and a tail of three
    T = random_poses(rng, n, scale=1e3).astype(dtype)
    x = rng.normal(size=(n, 3)).astype(dtype)
    ref_inv = gimbal.pose_inverse(T)
    for i, j, value, message in [
            (513, (3, 2), 0.5, r"not a rigid transform at index \(513,\): bottom row entry \(3, 2\)"),
            (1001, (2, 3), np.nan, r"non-finite value nan at index \(1001, 2, 3\)"),
            (40, (0, 0), -1.0, r"not a rotation matrix at index \(40,\)"),
            (7, (1, 3), np.inf, r"non-finite value inf at index \(7, 1, 3\)")]:
        bad = T.copy()
        if value == -1.0:
            bad[i][:3, 0] *= -1  # a reflection: orthogonal, det -1
        else:
            bad[i][j] = value
        with pytest.raises(ValueError, match=r"pose: " + message):
            gimbal.pose_inverse(bad)
        with pytest.raises(ValueError, match=r"pose: " + message):
            gimbal.pose_apply(bad, x)
        with pytest.raises(ValueError, match=r"b: " + message):
            gimbal.pose_compose(T, bad)
        with pytest.raises(ValueError, match=r"a: " + message):
            gimbal.pose_compose(bad, T[0])
    # Off by less than tol: accepted, and the same numbers as the element loop.
    near = T.copy()
    near[500, 3, 1] = dtype(1e-7)
    np.testing.assert_array_equal(gimbal.pose_inverse(near), ref_inv)
    np.testing.assert_array_equal(gimbal.pose_inverse(near),
                                  gimbal.pose_inverse(near, orthonormalize=True))
    np.testing.assert_array_equal(gimbal.pose_apply(near, x),
                                  gimbal.pose_apply(near, x, orthonormalize=True))
    # check=False reads any finite block as it is; a non-finite entry is still refused.
    skew = T.copy()
    skew[3, 0, 1] += dtype(0.5)
    out = gimbal.pose_compose(skew, T, check=False)
    np.testing.assert_allclose(out[3].astype(float), skew[3].astype(float) @ T[3].astype(float),
                               rtol=1e-5 if dtype == np.float32 else 1e-14, atol=1e-3)
    skew[9, 3, 3] = np.nan
    with pytest.raises(ValueError, match=r"non-finite value nan at index \(9, 3, 3\)"):
        gimbal.pose_inverse(skew, check=False)


def test_pose_series_interpolation(rng):
    """pose_interpolate_series: the samples exactly at their times, pose_interpolate between
    the bracketing pair elsewhere (both methods), any shape of new times, bad input refused."""
    T = random_poses(rng, 6, scale=3.0)
    times = np.array([0.0, 0.5, 1.0, 2.5, 3.0, 4.0])
    np.testing.assert_array_equal(gimbal.pose_interpolate_series(times, T, times), T)
    q = rng.uniform(0, 4, size=(5, 7))
    for method in ["sclerp", "decoupled"]:
        got = gimbal.pose_interpolate_series(times, T, q, method=method)
        assert got.shape == (5, 7, 4, 4)
        j = np.clip(np.searchsorted(times, q.ravel()), 1, len(times) - 1)
        s = (q.ravel() - times[j - 1]) / (times[j] - times[j - 1])
        ref = gimbal.pose_interpolate(T[j - 1], T[j], s, method=method)
        np.testing.assert_allclose(got.reshape(-1, 4, 4), ref, atol=1e-15 * 10)
    with pytest.raises(ValueError, match="outside"):
        gimbal.pose_interpolate_series(times, T, [4.5])
    with pytest.raises(ValueError, match="strictly increasing"):
        gimbal.pose_interpolate_series(times[::-1].copy(), T, [1.0])
    bad = T.copy()
    bad[2, 3, 0] = 0.5
    with pytest.raises(ValueError, match=r"poses: not a rigid transform at index \(2,\)"):
        gimbal.pose_interpolate_series(times, bad, [1.0])


# ----------------------------------------------------------------------------- mean, out=, quats


def test_pose_mean_against_scipy_and_closed_forms(rng):
    """pose_mean: the rotation is the chordal L2 mean (against SciPy's Rotation.mean of the
    rotation blocks where SciPy has it, and against gimbal.mean of their quaternions), the
    translation np.average; symmetric pairs C exp(+d), C exp(-d) average to C; one pose is its
    own mean; bad poses and weights raise with the index."""
    centre = quaternion_to_matrix_rounded(rng.normal(size=4))
    d = 0.3 * rng.normal(size=(1001, 3))
    R = np.einsum("ij,njk->nik", centre, gimbal.rotvec_to_matrix(d))
    t = 1e3 * rng.normal(size=(1001, 3))
    T = np.array([make_pose(R[i], t[i]) for i in range(len(R))])
    w = rng.uniform(0, 2, len(R))
    for weights in [None, w]:
        got = gimbal.pose_mean(T, weights)
        assert got.shape == (4, 4)
        np.testing.assert_array_equal(got[3], [0, 0, 0, 1])
        np.testing.assert_allclose(got[:3, 3], np.average(t, axis=0, weights=weights),
                                   rtol=1e-13, atol=1e-12)
        q = gimbal.matrix_to_quaternion(R)
        Rq = gimbal.quaternion_to_matrix(gimbal.mean(q, weights))
        np.testing.assert_allclose(got[:3, :3], Rq, atol=1e-13)
        if RigidTransform is not None:
            ref = RigidTransform.from_matrix(T).mean(weights=weights).as_matrix()
            np.testing.assert_allclose(got, ref, atol=1e-12)
        # float32 in: the sums in double, the result float32 near the double one
        got32 = gimbal.pose_mean(T.astype(np.float32), None if weights is None else
                                 weights.astype(np.float32))
        assert got32.dtype == np.float32
        np.testing.assert_allclose(got32[:3, :3], got[:3, :3], atol=2e-6)
    # symmetric pairs about the centre, translations +-s about (1, 2, 3): the centre exactly
    sym_R = np.concatenate([np.einsum("ij,njk->nik", centre, gimbal.rotvec_to_matrix(s * d))
                            for s in (1, -1)])
    sym_t = np.concatenate([[1, 2, 3] + t, [1, 2, 3] - t])
    S = np.array([make_pose(sym_R[i], sym_t[i]) for i in range(len(sym_R))])
    got = gimbal.pose_mean(S)
    np.testing.assert_allclose(got[:3, :3], centre, atol=1e-14)
    np.testing.assert_allclose(got[:3, 3], [1, 2, 3], atol=1e-12)
    np.testing.assert_allclose(gimbal.pose_mean(T[7]), T[7], atol=1e-15)
    np.testing.assert_allclose(gimbal.pose_mean(T.reshape(7, 11, 13, 4, 4)), gimbal.pose_mean(T))
    bad = T.copy()
    bad[500, 1, 1] = np.nan
    with pytest.raises(ValueError, match=r"index \(500, 1, 1\)"):
        gimbal.pose_mean(bad)
    bad = T.copy()
    bad[998, :3, 0] *= -1  # a reflection, in the tail after the last full block of four
    with pytest.raises(ValueError, match=r"index \(998,\)"):
        gimbal.pose_mean(bad)
    ww = w.copy()
    ww[3] = -1
    with pytest.raises(ValueError, match=r"weights\[3\]"):
        gimbal.pose_mean(T, ww)
    with pytest.raises(ValueError, match="sum to 0"):
        gimbal.pose_mean(T, np.zeros(len(T)))
    with pytest.raises(ValueError, match="one per pose"):
        gimbal.pose_mean(T, w[:-1])
    with pytest.raises(ValueError, match="no poses"):
        gimbal.pose_mean(np.zeros((0, 4, 4)))


def test_pose_out_is_written_and_checked(rng):
    """out= on pose_apply / pose_inverse / pose_compose: the same bits as a fresh result, the
    array itself returned, on the batch path and the checked per-element path; wrong shape,
    dtype, layout or an overlap with an input raise and write nothing."""
    T = random_poses(rng, 1003, scale=10.0)
    x = rng.normal(size=(1003, 3))
    cases = [
        (gimbal.pose_apply, (T, x), {}, (1003, 3)),
        (gimbal.pose_apply, (T[0], x), {"direction": True}, (1003, 3)),
        (gimbal.pose_apply, (T, x), {"inverse": True}, (1003, 3)),
        (gimbal.pose_inverse, (T,), {}, (1003, 4, 4)),
        (gimbal.pose_compose, (T, T[::-1]), {}, (1003, 4, 4)),
        (gimbal.pose_compose, (T[3], T), {"check": False}, (1003, 4, 4)),
    ]
    for fn, args, kw, shape in cases:
        fresh = fn(*args, **kw)
        # the batch path; the per-element path (orthonormalize=True, which needs the check)
        for extra in [{}] if "check" in kw else [{}, {"orthonormalize": True}]:
            out = np.full(shape, np.nan)
            got = fn(*args, **kw, **extra, out=out)
            assert got is out
            np.testing.assert_array_equal(out, fresh)
        for bad_out, msg in [(np.empty(shape[:-1] + (shape[-1] + 1,)), "shape"),
                             (np.empty(shape, np.float32), "dtype"),
                             (np.empty(shape[::-1]).T, "C-contiguous")]:
            with pytest.raises(ValueError, match=msg):
                fn(*args, **kw, out=bad_out)
    xx = x.copy()
    with pytest.raises(ValueError, match="overlaps"):
        gimbal.pose_apply(T, xx, out=xx)
    # a bad pose raises with its index; out= is then partly written, the input untouched
    B = T.copy()
    B[9, 3, 3] = 2.0
    keep = B.copy()
    with pytest.raises(ValueError, match=r"index \(9,\)"):
        gimbal.pose_inverse(B, out=np.empty_like(B))
    np.testing.assert_array_equal(B, keep)


def test_check_false_batch_path_equals_per_element(rng):
    """check=False takes the batch kernels with the finiteness test fused (an infinite
    tolerance): finite poses that are not rigid give the numbers of the per-element path, a
    NaN or Inf anywhere (the bottom row included) still raises with its index."""
    T = random_poses(rng, 517, scale=3.0)
    T[:, 0, 1] += 0.25 * rng.normal(size=517)  # skewed blocks: not rotations
    T[200, :3, 2] *= -1  # a reflection (det < 0): the batch kernel refuses it, the loop takes it
    x = rng.normal(size=(517, 3))
    for fn, args in [(gimbal.pose_apply, (T, x)), (gimbal.pose_inverse, (T,)),
                     (gimbal.pose_compose, (T, T[::-1].copy()))]:
        got = fn(*args, check=False)
        ref = np.stack([fn(*(a[i] for a in args), check=False) for i in range(len(T))])
        np.testing.assert_array_equal(got, ref)
        for where in [(100, 0, 1), (301, 3, 3), (516, 3, 0)]:  # block, bottom row, tail
            B = T.copy()
            B[where] = np.nan
            pattern = r"non-finite value nan at index \(%d, %d, %d\)" % where
            with pytest.raises(ValueError, match=pattern):
                fn(B, *args[1:], check=False)


def test_from_components_quaternion_batch_path(rng):
    """Quaternion rotations take the compiled poses_from_quaternions pass: the same bits as
    the matrix route (quaternion_to_matrix then components), both component orders."""
    q = rng.normal(size=(2001, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    t = 1e6 * rng.normal(size=(2001, 3))
    for scalar_first in [True, False]:
        got = gimbal.pose_from_components(t, q, scalar_first=scalar_first)
        R = gimbal.quaternion_to_matrix(q, scalar_first=scalar_first)
        np.testing.assert_array_equal(got, gimbal.pose_from_components(t, R))
        np.testing.assert_array_equal(got[:, :3, 3], t)
    if RigidTransform is not None:  # got: x y z w, SciPy's order
        from scipy.spatial.transform import Rotation as SR
        ref = RigidTransform.from_components(t, SR.from_quat(q)).as_matrix()
        np.testing.assert_allclose(got[:, :3, :3], ref[:, :3, :3], atol=1e-15)

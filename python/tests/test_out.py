"""out= on the rotation functions (docs/python.md, "out="): the result is written into `out`,
which is returned; it is identical to the fresh-output call; a wrong shape or dtype, a
non-contiguous, read-only or overlapping array raise a ValueError naming expected vs got.
Also the batch-engine paths behind them: broadcasting (one rotation with N, N with one), the
checked path (NaN, non-unit, beyond tol) reached from the engine's count, float32, and sizes
large enough for the streamed stores."""

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

import gimbal


def unit_quats(rng, n):
    q = rng.standard_normal((n, 4))
    return q / np.linalg.norm(q, axis=1, keepdims=True)


@pytest.fixture
def data():
    rng = np.random.default_rng(24)
    n = 257
    q = unit_quats(rng, n)
    q2 = unit_quats(rng, n)
    R = Rotation.from_quat(q).as_matrix()
    R2 = Rotation.from_quat(q2).as_matrix()
    return dict(n=n, q=q, q2=q2, R=R, R2=R2, rv=Rotation.from_quat(q).as_rotvec(),
                v=rng.standard_normal((n, 3)), w=rng.uniform(0.1, 2, n),
                ang=Rotation.from_quat(q).as_euler("ZYX"))


def cases(d):
    """name, function of out=, output shape."""
    n, q, q2, R, R2, rv, v, w, ang = (d[k] for k in ("n", "q", "q2", "R", "R2", "rv", "v", "w", "ang"))
    return [
        ("euler_to_matrix", lambda out=None: gimbal.euler_to_matrix(ang, "ZYX", out=out), (n, 3, 3)),
        ("euler_to_quaternion", lambda out=None: gimbal.euler_to_quaternion(ang, "ZYX", out=out), (n, 4)),
        ("matrix_to_euler", lambda out=None: gimbal.matrix_to_euler(R, "ZYX", out=out), (n, 3)),
        ("quaternion_to_euler", lambda out=None: gimbal.quaternion_to_euler(q, "ZYX", out=out), (n, 3)),
        ("matrix_to_quaternion", lambda out=None: gimbal.matrix_to_quaternion(R, out=out), (n, 4)),
        ("quaternion_to_matrix", lambda out=None: gimbal.quaternion_to_matrix(q, out=out), (n, 3, 3)),
        ("rotvec_to_matrix", lambda out=None: gimbal.rotvec_to_matrix(rv, out=out), (n, 3, 3)),
        ("rotvec_to_matrix deg", lambda out=None: gimbal.rotvec_to_matrix(np.rad2deg(rv), True, out=out), (n, 3, 3)),
        ("rotvec_to_quaternion", lambda out=None: gimbal.rotvec_to_quaternion(rv, out=out), (n, 4)),
        ("rotvec_to_quaternion cont", lambda out=None: gimbal.rotvec_to_quaternion(rv, continuous=True, out=out), (n, 4)),
        ("matrix_to_rotvec", lambda out=None: gimbal.matrix_to_rotvec(R, out=out), (n, 3)),
        ("matrix_to_rotvec deg", lambda out=None: gimbal.matrix_to_rotvec(R, degrees=True, out=out), (n, 3)),
        ("quaternion_to_rotvec", lambda out=None: gimbal.quaternion_to_rotvec(q, out=out), (n, 3)),
        ("axis_angle_to_matrix", lambda out=None: gimbal.axis_angle_to_matrix(v, w, out=out), (n, 3, 3)),
        ("axis_angle_to_quaternion 1xN deg", lambda out=None: gimbal.axis_angle_to_quaternion(v[0], w, True, out=out), (n, 4)),
        ("axis_angle_to_quaternion Nx1", lambda out=None: gimbal.axis_angle_to_quaternion(v, 0.5, continuous=True, out=out), (n, 4)),
        ("apply quat", lambda out=None: gimbal.apply(q, v, out=out), (n, 3)),
        ("apply quat 1xN", lambda out=None: gimbal.apply(q[0], v, out=out), (n, 3)),
        ("apply quat Nx1 inverse", lambda out=None: gimbal.apply(q, v[0], inverse=True, out=out), (n, 3)),
        ("apply matrix", lambda out=None: gimbal.apply(R, v, out=out), (n, 3)),
        ("apply matrix 1xN inverse", lambda out=None: gimbal.apply(R[3], v, inverse=True, out=out), (n, 3)),
        ("inverse quat", lambda out=None: gimbal.inverse(q, out=out), (n, 4)),
        ("inverse matrix", lambda out=None: gimbal.inverse(R, out=out), (n, 3, 3)),
        ("compose quat", lambda out=None: gimbal.compose(q, q2, out=out), (n, 4)),
        ("compose quat 1xN cont", lambda out=None: gimbal.compose(q[5], q2, continuous=True, out=out), (n, 4)),
        ("compose matrix", lambda out=None: gimbal.compose(R, R2, out=out), (n, 3, 3)),
        ("compose matrix Nx1", lambda out=None: gimbal.compose(R, R2[0], out=out), (n, 3, 3)),
        ("geodesic quat", lambda out=None: gimbal.geodesic_distance(q, q2, out=out), (n,)),
        ("geodesic matrix 1xN deg", lambda out=None: gimbal.geodesic_distance(R[0], R2, degrees=True, out=out), (n,)),
        ("mean quat", lambda out=None: gimbal.mean(q, out=out), (4,)),
        ("mean quat weighted", lambda out=None: gimbal.mean(q, w, out=out), (4,)),
        ("mean matrix", lambda out=None: gimbal.mean(R, w, out=out), (3, 3)),
    ]


def test_out_is_returned_and_identical(data):
    for name, f, shape in cases(data):
        fresh = f()
        out = np.full(shape, np.nan)
        got = f(out)
        assert got is out, name
        np.testing.assert_array_equal(out, fresh, err_msg=name)
        assert fresh.shape == shape, name


def test_out_wrong_shape_dtype_layout_raise(data):
    for name, f, shape in cases(data):
        bad_shape = shape[:-1] + (shape[-1] + 1,)
        with pytest.raises(ValueError, match=r"out: expected shape .*, got "):
            f(np.empty(bad_shape))
        with pytest.raises(ValueError, match="out: dtype must be float64, got float32"):
            f(np.empty(shape, np.float32))
        with pytest.raises(ValueError, match="out: dtype must be float64, got int64"):
            f(np.empty(shape, np.int64))
        if len(shape) >= 2 or shape[0] > 1:
            big = np.empty(shape[:-1] + (2 * shape[-1],))
            with pytest.raises(ValueError, match="out: must be C-contiguous"):
                f(big[..., ::2])
        ro = np.empty(shape)
        ro.flags.writeable = False
        with pytest.raises(ValueError, match="out: is read-only"):
            f(ro)
        with pytest.raises(ValueError, match="out: must be a NumPy array"):
            f([0.0] * int(np.prod(shape)))


def test_out_overlapping_an_input_raises(data):
    q, v = data["q"].copy(), data["v"].copy()
    with pytest.raises(ValueError, match="out: overlaps the input"):
        gimbal.apply(q, v, out=v)
    with pytest.raises(ValueError, match="out: overlaps the input"):
        gimbal.inverse(q, out=q)
    with pytest.raises(ValueError, match="out: overlaps the input"):
        gimbal.compose(q, data["q2"], out=q)


def test_scalar_distance_with_out_returns_the_array(data):
    out = np.empty(())
    got = gimbal.geodesic_distance(data["q"][0], data["q2"][0], out=out)
    assert got is out
    assert float(out) == gimbal.geodesic_distance(data["q"][0], data["q2"][0])


def test_float32_out(data):
    q = data["q"].astype(np.float32)
    v = data["v"].astype(np.float32)
    out = np.empty((data["n"], 3), np.float32)
    assert gimbal.apply(q, v, out=out) is out
    np.testing.assert_array_equal(out, gimbal.apply(q, v))
    with pytest.raises(ValueError, match="out: dtype must be float32, got float64"):
        gimbal.apply(q, v, out=np.empty((data["n"], 3)))


def test_checked_path_still_names_the_problem(data):
    """The engine's count sends bad input down the checked path: the same messages as before,
    and the accepted-but-normalised input gives the same result as normalised input."""
    q, v, R = data["q"].copy(), data["v"].copy(), data["R"].copy()
    q[100, 2] = np.nan
    with pytest.raises(ValueError, match=r"q: non-finite|r: non-finite|a: non-finite"):
        gimbal.compose(q, data["q2"])
    with pytest.raises(ValueError, match="non-finite"):
        gimbal.apply(data["q"], np.where(np.arange(3) == 1, np.inf, v))
    q2 = data["q2"] * 1.001  # not unit beyond tol
    with pytest.raises(ValueError, match="not a unit quaternion"):
        gimbal.inverse(q2)
    qs = data["q2"] * (1 + 1e-7)  # within tol: normalised
    np.testing.assert_allclose(gimbal.inverse(qs), gimbal.inverse(data["q2"]), atol=1e-15)
    np.testing.assert_allclose(gimbal.apply(qs, v), gimbal.apply(data["q2"], v), atol=1e-13)
    R[7] *= 1.01
    with pytest.raises(ValueError, match=r"not a rotation matrix at index \(7,\)"):
        gimbal.apply(R, v)
    fixed = gimbal.apply(R, v, orthonormalize=True)
    np.testing.assert_allclose(fixed[7], gimbal.nearest_rotation(R[7]) @ v[7], atol=1e-12)
    with pytest.raises(ValueError, match="weights: must be finite and >= 0"):
        gimbal.mean(data["q"], -data["w"])
    with pytest.raises(ValueError, match="not a rotation matrix"):
        gimbal.matrix_to_rotvec(R)
    with pytest.raises(ValueError, match="not a rotation matrix"):
        gimbal.geodesic_distance(R, data["R2"])


def test_results_match_scipy_large(data):
    """Sizes whose outputs pass 4 MiB (the streamed stores), against SciPy."""
    rng = np.random.default_rng(5)
    n = 200_003
    q, q2 = unit_quats(rng, n), unit_quats(rng, n)
    v = rng.standard_normal((n, 3))
    a, b = Rotation.from_quat(q), Rotation.from_quat(q2)
    np.testing.assert_allclose(gimbal.apply(q, v), a.apply(v), atol=1e-13)
    np.testing.assert_allclose(gimbal.apply(q, v, inverse=True), a.apply(v, inverse=True), atol=1e-13)
    np.testing.assert_allclose(gimbal.quaternion_to_matrix(q), a.as_matrix(), atol=1e-15)
    M = gimbal.rotvec_to_matrix(a.as_rotvec())
    np.testing.assert_allclose(M, a.as_matrix(), atol=1e-14)
    np.testing.assert_allclose(gimbal.compose(a.as_matrix(), b.as_matrix()), (a * b).as_matrix(), atol=1e-14)
    c = gimbal.compose(q, q2)
    ref = (a * b).as_quat()
    assert np.max(np.minimum(np.abs(c - ref).max(axis=1), np.abs(c + ref).max(axis=1))) < 1e-15
    np.testing.assert_allclose(gimbal.geodesic_distance(q, q2), (a.inv() * b).magnitude(), atol=1e-13)
    m = gimbal.mean(q)
    ref = a.mean().as_quat()
    assert min(np.abs(m - ref).max(), np.abs(m + ref).max()) < 1e-10
    np.testing.assert_allclose(gimbal.mean(a.as_matrix()), a.mean().as_matrix(), atol=1e-10)


def test_axis_angle_from_rotations_match_scipy():
    rng = np.random.default_rng(9)
    n = 20_001
    q = unit_quats(rng, n)
    ref = Rotation.from_quat(q).as_rotvec()
    for axis, angle in (gimbal.quaternion_to_axis_angle(q), gimbal.matrix_to_axis_angle(Rotation.from_quat(q).as_matrix())):
        np.testing.assert_allclose(axis * angle[:, None], ref, atol=1e-12)
        np.testing.assert_allclose(np.linalg.norm(axis, axis=1), 1, atol=1e-15)
    axis, angle = gimbal.quaternion_to_axis_angle(q, degrees=True)
    np.testing.assert_allclose(np.deg2rad(angle), np.linalg.norm(ref, axis=1), atol=1e-12)
    axis, angle = gimbal.quaternion_to_axis_angle([0, 0, 0, 1])
    assert angle == 0 and list(axis) == [1, 0, 0]
    with pytest.raises(ValueError, match="not a unit quaternion"):
        gimbal.quaternion_to_axis_angle(q * 1.01)
    a2, g2 = gimbal.quaternion_to_axis_angle(q * (1 + 1e-7))  # within tol: normalised
    np.testing.assert_allclose(a2 * g2[:, None], ref, atol=1e-12)

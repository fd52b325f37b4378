"""Orientation series: gimbal.align_vectors, RotationSpline, slerp_series and angular_velocity
against SciPy 1.10 (Rotation.align_vectors, RotationSpline, Slerp) and against closed-form
motions; bad input raises ValueError naming the index."""

import numpy as np
import pytest
from scipy.optimize import minimize_scalar
from scipy.spatial.transform import Rotation, RotationSpline, Slerp

import gimbal
from conftest import SEED

# Tolerances: SciPy agreement 1e-12 (align_vectors, spline values and derivatives), 1e-14 (Slerp).
SCIPY_TOL = 1e-12
SLERP_TOL = 1e-14


def rng(offset=0):
    return np.random.default_rng(SEED + offset)


def quat_dist(p, q):
    """Max component difference up to sign, per row."""
    p, q = np.atleast_2d(p), np.atleast_2d(q)
    return np.minimum(np.abs(p - q).max(axis=1), np.abs(p + q).max(axis=1))


def knots(g, n, step=0.8):
    t = np.cumsum(g.uniform(0.3, 1.7, n))
    rv = g.uniform(-step, step, (n, 3))
    R = Rotation.random(random_state=int(g.integers(1 << 31)))
    rots = [R]
    for i in range(1, n):
        rots.append(rots[-1] * Rotation.from_rotvec(rv[i]))
    return t, Rotation.concatenate(rots)


def queries(g, t, m=2000):
    between = g.uniform(t[0], t[-1], m)
    return np.concatenate([t, between, [t[0], t[-1]]])


# ---------------------------------------------------------------------------------------------
# align_vectors


def scipy_align(a, b, w=None):
    R, rmsd, sens = Rotation.align_vectors(a, b, w, return_sensitivity=True)
    return R.as_matrix(), rmsd, sens


@pytest.mark.parametrize("weighted", [False, True])
@pytest.mark.parametrize("noise", [0.05, 0.3, 1.0])
def test_align_vectors_matches_scipy(weighted, noise):
    g = rng(1)
    for trial in range(50):
        n = int(g.integers(2, 60))
        R = Rotation.random(random_state=int(g.integers(1 << 31))).as_matrix()
        b = g.normal(size=(n, 3)) * g.uniform(0.1, 10)
        a = b @ R.T + noise * g.normal(size=(n, 3))
        w = g.uniform(0.1, 3, n) if weighted else None
        M, rmsd, sens = gimbal.align_vectors(a, b, w, return_sensitivity=True)
        M_ref, rmsd_ref, sens_ref = scipy_align(a, b, w)
        assert np.abs(M - M_ref).max() <= SCIPY_TOL
        # SciPy's rmsd is sqrt(sum w (|a|^2 + |b|^2) - 2 sum s): the same quantity, good to about
        # eps * sum w (|a|^2 + |b|^2) in rmsd^2; compare at 1e-12 relative to that scale too.
        scale = np.sum((w if weighted else 1.0) * np.sum(a**2 + b**2, axis=1))
        assert abs(rmsd - rmsd_ref) <= SCIPY_TOL * rmsd_ref + 1e-13 * scale / rmsd_ref
        assert np.abs(sens - sens_ref).max() <= SCIPY_TOL * np.abs(sens_ref).max()
        # the residual from its definition
        wv = np.ones(n) if w is None else w
        assert rmsd == pytest.approx(np.sqrt(np.sum(wv * np.sum((a - b @ M.T) ** 2, axis=1))), rel=1e-13)


def test_align_vectors_without_sensitivity_and_single_vectors():
    a = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])
    b = np.array([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
    M, rmsd = gimbal.align_vectors(a, b)
    M_ref, rmsd_ref, _ = scipy_align(a, b)
    assert np.abs(M - M_ref).max() <= 1e-15
    assert rmsd <= 1e-15


def test_align_vectors_exact_recovery_noise_free():
    """a = R b exactly in the reals, rounded to double: R comes back to 1e-15 (max entry)."""
    g = rng(2)
    worst = 0.0
    for trial in range(300):
        R = Rotation.random(random_state=int(g.integers(1 << 31))).as_matrix()
        b = g.normal(size=(10, 3))
        a = b @ R.T
        M, rmsd = gimbal.align_vectors(a, b)
        worst = max(worst, np.abs(M - R).max())
        assert rmsd <= 1e-14
    assert worst <= 1e-15, worst


@pytest.mark.parametrize("R", [np.eye(3), np.diag([1.0, -1, -1]), np.diag([-1.0, 1, -1]),
                               [[0.0, -1, 0], [1, 0, 0], [0, 0, 1]]])
def test_align_vectors_identity_and_half_turns(R):
    R = np.asarray(R)
    b = np.array([[1.0, 2, 3], [-2, 1, 0.5], [0, 0, 1], [4, -1, 2]])
    M, rmsd = gimbal.align_vectors(b @ R.T, b)
    assert np.abs(M - R).max() <= 1e-15
    assert rmsd <= 1e-14


def test_align_vectors_primary_pair():
    """An infinite weight: that pair is aligned exactly (direction), and the rotation about it
    is the best for the others (checked against a scalar minimiser over the angle)."""
    g = rng(3)
    for trial in range(30):
        n = 6
        R = Rotation.random(random_state=int(g.integers(1 << 31)))
        b = g.normal(size=(n, 3))
        a = R.apply(b) + 0.2 * g.normal(size=(n, 3))
        w = g.uniform(0.5, 2, n)
        p = trial % n
        w[p] = np.inf
        M, rmsd = gimbal.align_vectors(a, b, w)
        u = M @ b[p]
        k = a[p] / np.linalg.norm(a[p])
        angle = np.arctan2(np.linalg.norm(np.cross(u, k)), u @ k)
        assert angle <= 4e-15
        others = np.arange(n) != p

        def loss(theta):
            Rt = Rotation.from_rotvec(theta * k).as_matrix() @ M
            return np.sum(w[others] * np.sum((a[others] - b[others] @ Rt.T) ** 2, axis=1))

        best = minimize_scalar(loss, bounds=(-0.5, 0.5), method="bounded", options={"xatol": 1e-10})
        assert abs(best.x) <= 1e-7
        assert loss(0.0) <= best.fun + 1e-12
        assert rmsd == pytest.approx(np.sqrt(loss(0.0)), rel=1e-12)
    with pytest.raises(ValueError, match="primary"):
        gimbal.align_vectors(a, b, w, return_sensitivity=True)


def test_align_vectors_bad_input():
    a = np.array([[1.0, 0, 0], [0, 1, 0], [0, 0, 1]])
    with pytest.raises(ValueError, match="same number"):
        gimbal.align_vectors(a, a[:2])
    with pytest.raises(ValueError, match="one weight per pair"):
        gimbal.align_vectors(a, a, [1.0, 1.0])
    bad = a.copy()
    bad[2, 1] = np.nan
    with pytest.raises(ValueError, match=r"\[2\].*NaN"):
        gimbal.align_vectors(a, bad)
    bad = a.copy()
    bad[1] = 0
    with pytest.raises(ValueError, match=r"\[1\].*zero vector"):
        gimbal.align_vectors(bad, a)
    with pytest.raises(ValueError, match=r"weights\[2\].*negative"):
        gimbal.align_vectors(a, a, [1.0, 1.0, -1.0])
    with pytest.raises(ValueError, match="all zero"):
        gimbal.align_vectors(a, a, [0.0, 0.0, 0.0])
    collinear_a = np.array([[1.0, 0, 0], [-2, 0, 0], [3, 0, 0]])
    collinear_b = np.array([[0.0, 1, 0], [0, -1, 0], [0, 0.5, 0]])
    with pytest.raises(ValueError, match="parallel"):
        gimbal.align_vectors(collinear_a, collinear_b)
    with pytest.raises(ValueError, match="parallel"):
        gimbal.align_vectors(a[:1], a[1:2])


# ---------------------------------------------------------------------------------------------
# RotationSpline and slerp_series


@pytest.mark.parametrize("n", [2, 3, 5, 40])
@pytest.mark.parametrize("rep", ["xyzw", "wxyz", "matrix"])
def test_rotation_spline_matches_scipy(n, rep):
    g = rng(10 + n)
    t, R = knots(g, n)
    spline_ref = RotationSpline(t, R)
    if rep == "matrix":
        spline = gimbal.RotationSpline(t, R.as_matrix())
    elif rep == "wxyz":
        spline = gimbal.RotationSpline(t, np.roll(R.as_quat(), 1, axis=1), scalar_first=True)
    else:
        spline = gimbal.RotationSpline(t, R.as_quat())
    tq = queries(g, t)
    ref = spline_ref(tq)
    got = spline(tq)
    if rep == "matrix":
        assert np.abs(got - ref.as_matrix()).max() <= SCIPY_TOL
    else:
        q = np.roll(got, -1, axis=1) if rep == "wxyz" else got
        assert quat_dist(q, ref.as_quat()).max() <= SCIPY_TOL
    for order in (1, 2):
        d_ref = spline_ref(tq, order)
        d = spline(tq, order)
        assert np.abs(d - d_ref).max() <= SCIPY_TOL * max(1.0, np.abs(d_ref).max()), order
        # world frame = R(t) body
        d_world = spline(tq, order, frame="world")
        assert np.abs(d_world - ref.apply(d_ref)).max() <= SCIPY_TOL * max(1.0, np.abs(d_ref).max())


def test_rotation_spline_scalar_time_and_large_steps():
    g = rng(20)
    t, R = knots(g, 12, step=1.7)  # up to ~170 degrees between knots
    spline_ref = RotationSpline(t, R)
    spline = gimbal.RotationSpline(t, R.as_quat())
    assert spline(t[3]).shape == (4,)
    assert spline(t[3], 1).shape == (3,)
    tq = queries(g, t)
    assert quat_dist(spline(tq), spline_ref(tq).as_quat()).max() <= SCIPY_TOL
    for order in (1, 2):
        ref = spline_ref(tq, order)
        assert np.abs(spline(tq, order) - ref).max() <= SCIPY_TOL * np.abs(ref).max()
    np.testing.assert_array_equal(spline.times, t)


def constant_rate(t, omega, R0):
    return R0 * Rotation.from_rotvec(np.outer(t, omega))


def coning(t, W=2.0, beta=0.3):
    """R(t) = Rz(W t) Rx(beta) Rz(-W t): omega_body = R^T a + c, omega_world = a + R c with
    a = W z, c = -W z, alpha_body = (R^T a) x omega_body."""
    z = np.array([0.0, 0.0, W])
    R = Rotation.from_rotvec(np.outer(t, z)) * Rotation.from_rotvec([beta, 0, 0]) * Rotation.from_rotvec(np.outer(t, -z))
    rta = R.inv().apply(z)
    body = rta - z
    world = z + R.apply(-z)
    alpha = np.cross(rta, body)
    return R, body, world, alpha


def test_spline_closed_forms():
    g = rng(21)
    omega = np.array([0.3, -0.5, 0.9])
    R0 = Rotation.random(random_state=4)
    t = np.cumsum(g.uniform(0.2, 0.6, 15))
    spline = gimbal.RotationSpline(t, constant_rate(t, omega, R0).as_quat())
    tq = np.linspace(t[0], t[-1], 500)
    assert quat_dist(spline(tq), constant_rate(tq, omega, R0).as_quat()).max() <= 1e-14
    assert np.abs(spline(tq, 1) - omega).max() <= 1e-12
    assert np.abs(spline(tq, 2)).max() <= 1e-11
    # Coning: rate error falls ~h^3-h^4, acceleration ~h^2, away from the end conditions.
    errs = []
    for h in (0.05, 0.025):
        t = np.arange(0, 2 + 1e-12, h)
        R, *_ = coning(t)
        spline = gimbal.RotationSpline(t, R.as_matrix())
        tq = np.linspace(0.5, 1.5, 301)
        _, body, world, alpha = coning(tq)
        errs.append((np.abs(spline(tq, 1) - body).max(), np.abs(spline(tq, 1, frame="world") - world).max(),
                     np.abs(spline(tq, 2) - alpha).max()))
    assert errs[0][0] <= 1e-5 and errs[0][1] <= 1e-5 and errs[0][2] <= 2e-3
    assert errs[0][0] / errs[1][0] >= 3.5
    assert errs[0][2] / errs[1][2] >= 1.8


@pytest.mark.parametrize("rep", ["xyzw", "matrix"])
def test_slerp_series_matches_scipy(rep):
    g = rng(30)
    t, R = knots(g, 30, step=1.5)
    tq = queries(g, t)
    ref = Slerp(t, R)(tq)
    if rep == "matrix":
        got = gimbal.slerp_series(t, R.as_matrix(), tq)
        assert np.abs(got - ref.as_matrix()).max() <= SLERP_TOL
    else:
        got = gimbal.slerp_series(t, R.as_quat(), tq)
        assert quat_dist(got, ref.as_quat()).max() <= SLERP_TOL
    assert gimbal.slerp_series(t, R.as_quat(), t[4]).shape == (4,)


# ---------------------------------------------------------------------------------------------
# angular_velocity


def scipy_angular_velocity(t, R, frame):
    """The same estimator written with SciPy's Rotation: logs of the relative rotations,
    numpy.gradient's non-uniform three-point weights inside, one-sided at the ends."""
    d = (R[:-1].inv() * R[1:]).as_rotvec()
    h = np.diff(t)
    w = np.empty((len(t), 3))
    w[0] = d[0] / h[0]
    w[-1] = d[-1] / h[-1]
    hm, hp = h[:-1, None], h[1:, None]
    w[1:-1] = (hm**2 * d[1:] + hp**2 * d[:-1]) / (hp * hm * (hp + hm))
    return R.apply(w) if frame == "world" else w


@pytest.mark.parametrize("frame", ["body", "world"])
def test_angular_velocity_matches_scipy_formula(frame):
    g = rng(40)
    t, R = knots(g, 200, step=0.4)
    ref = scipy_angular_velocity(t, R, frame)
    got = gimbal.angular_velocity(t, R.as_quat(), frame)
    assert np.abs(got - ref).max() <= SCIPY_TOL * np.abs(ref).max()
    q = R.as_quat()
    q[::3] *= -1  # sign-robust
    assert np.abs(gimbal.angular_velocity(t, q, frame) - got).max() <= 1e-13
    assert np.abs(gimbal.angular_velocity(t, R.as_matrix(), frame) - got).max() <= 1e-13


@pytest.mark.parametrize("n", [257, 513, 1000])
@pytest.mark.parametrize("frame", ["body", "world"])
def test_angular_velocity_long_series_all_layouts(n, frame):
    # Longer than the blocks of 256 the rates are computed in, with steps of up to 80 degrees
    # (beyond the series log's 45); every layout gives SciPy's numbers.
    g = rng(42)
    t, R = knots(g, n, step=0.8)
    ref = scipy_angular_velocity(t, R, frame)
    scale = np.abs(ref).max()
    q = R.as_quat()
    q[::3] *= -1
    wxyz = np.ascontiguousarray(np.roll(q, 1, axis=1))
    for got in (gimbal.angular_velocity(t, q, frame),
                gimbal.angular_velocity(t, wxyz, frame, scalar_first=True),
                gimbal.angular_velocity(t, R.as_matrix(), frame),
                gimbal.angular_velocity(t, q * (1 + 1e-7), frame)):
        assert np.abs(got - ref).max() <= SCIPY_TOL * scale


def test_angular_velocity_bad_input_in_a_later_block_names_the_index():
    g = rng(43)
    t, R = knots(g, 600, step=0.3)
    q = R.as_quat()
    bad = t.copy()
    bad[300] = bad[299]
    with pytest.raises(ValueError, match=r"times\[300\].*strictly increasing"):
        gimbal.angular_velocity(bad, q)
    badq = q.copy()
    badq[555] *= 1.01
    with pytest.raises(ValueError, match=r"rotations\[555\].*unit quaternion"):
        gimbal.angular_velocity(t, badq)
    badq[555] = np.nan
    with pytest.raises(ValueError, match=r"rotations\[555\].*NaN"):
        gimbal.angular_velocity(t, badq)
    badq = q.copy()
    badq[400] *= 1.01
    bad[300] = t[300]
    bad[500] = np.nan
    with pytest.raises(ValueError, match=r"rotations\[400\]"):  # the first offender
        gimbal.angular_velocity(bad, badq)


def test_angular_velocity_closed_forms():
    g = rng(41)
    omega = np.array([0.7, -1.9, 2.3])
    R0 = Rotation.random(random_state=7)
    t = np.cumsum(g.uniform(0.01, 0.03, 100))
    R = constant_rate(t, omega, R0)
    assert np.abs(gimbal.angular_velocity(t, R.as_quat()) - omega).max() <= 1e-12
    assert np.abs(gimbal.angular_velocity(t, R.as_quat(), "world") - R.apply(omega)).max() <= 1e-12
    # Coning: second order inside, first order at the two ends.
    inner, ends = [], []
    for h in (0.01, 0.005):
        t = np.arange(0, 1, h)
        R, body, world, _ = coning(t)
        wb = gimbal.angular_velocity(t, R.as_quat(), "body")
        ww = gimbal.angular_velocity(t, R.as_quat(), "world")
        inner.append(max(np.abs(wb - body)[1:-1].max(), np.abs(ww - world)[1:-1].max()))
        ends.append(np.abs(wb - body)[[0, -1]].max())
    assert inner[0] <= 1e-4
    assert inner[0] / inner[1] == pytest.approx(4.0, rel=0.05)
    assert ends[0] / ends[1] == pytest.approx(2.0, rel=0.05)


# ---------------------------------------------------------------------------------------------
# bad input


def test_series_bad_input_names_the_index():
    t = np.array([0.0, 1.0, 2.0, 3.0])
    q = Rotation.random(4, random_state=1).as_quat()
    for fn in (gimbal.RotationSpline, gimbal.angular_velocity,
               lambda t, q: gimbal.slerp_series(t, q, [0.5])):
        with pytest.raises(ValueError, match="same length"):
            fn(t[:3], q)
        bad = t.copy()
        bad[2] = 1.0  # repeated
        with pytest.raises(ValueError, match=r"times\[2\].*strictly increasing"):
            fn(bad, q)
        bad[2] = 0.5  # decreasing
        with pytest.raises(ValueError, match=r"times\[2\]"):
            fn(bad, q)
        bad[2] = np.nan
        with pytest.raises(ValueError, match=r"times\[2\].*NaN"):
            fn(bad, q)
        badq = q.copy()
        badq[3, 0] = np.nan
        with pytest.raises(ValueError, match=r"rotations\[3\].*NaN"):
            fn(t, badq)
        badq = q.copy()
        badq[1] *= 1.01
        with pytest.raises(ValueError, match=r"rotations\[1\].*unit quaternion.*0.01"):
            fn(t, badq)
        M = Rotation.from_quat(q).as_matrix()
        M[2] *= -1  # a reflection
        with pytest.raises(ValueError, match=r"rotations\[2\].*reflection"):
            fn(t, M)
        with pytest.raises(ValueError, match="at least 2"):
            fn(t[:1], q[:1])
    spline = gimbal.RotationSpline(t, q)
    with pytest.raises(ValueError, match=r"times\[1\].*outside"):
        spline([0.5, 3.0000001])
    with pytest.raises(ValueError, match=r"times\[0\].*outside"):
        spline(-1.0, 1)
    with pytest.raises(ValueError, match=r"times\[1\].*NaN"):
        spline([0.5, np.nan], 2)
    with pytest.raises(ValueError, match="order"):
        spline(0.5, 3)
    with pytest.raises(ValueError, match="frame"):
        spline(0.5, 1, frame="inertial")
    with pytest.raises(ValueError, match=r"new_times\[2\].*outside"):
        gimbal.slerp_series(t, q, [0.0, 3.0, 3.5])
    with pytest.raises(ValueError, match="frame"):
        gimbal.angular_velocity(t, q, "gyro")
    # quaternions within tol are accepted (normalised); tol= tightens it
    near = q * (1 + 1e-7)
    gimbal.angular_velocity(t, near)
    with pytest.raises(ValueError, match="unit quaternion"):
        gimbal.angular_velocity(t, near, tol=1e-9)

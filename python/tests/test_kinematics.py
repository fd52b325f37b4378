"""Euler-rate kinematics, the rotation Jacobian and the small-angle matrices, in all 24
conventions, against finite differences of rotations built with SciPy (an independent
implementation of Euler angles), plus gimbal-lock details and sign continuity."""

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

import gimbal
from conftest import ALL_SEQS, PI_LD, LD, frobenius, is_proper, lock_distance_from_middle, reference_matrix

H = 1e-6  # central differences: truncation ~H^2 |R'''|, rounding ~eps / H; both below 1e-9


def vee(S):
    """The vector of a skew-symmetric matrix (its skew part)."""
    A = (S - np.swapaxes(S, -1, -2)) / 2
    return np.stack([A[..., 2, 1], A[..., 0, 2], A[..., 1, 0]], axis=-1)


def scipy_matrix(angles, seq):
    return Rotation.from_euler(seq, angles).as_matrix()


def random_angles(rng, n, seq):
    a = rng.uniform(-np.pi, np.pi, (n, 3))
    # keep away from gimbal lock, where the rates are not defined (tested separately)
    a[:, 1] = rng.uniform(0.2, np.pi - 0.2, n) if is_proper(seq) else rng.uniform(-1.3, 1.3, n)
    return a


@pytest.mark.parametrize("seq", ALL_SEQS)
def test_rates_to_angular_velocity_match_finite_differences(seq, rng):
    a = random_angles(rng, 40, seq)
    rates = rng.standard_normal((40, 3))
    R = scipy_matrix(a, seq)
    dR = (scipy_matrix(a + H * rates, seq) - scipy_matrix(a - H * rates, seq)) / (2 * H)
    omega_body = vee(np.swapaxes(R, -1, -2) @ dR)   # R^T dR/dt = [omega_body]x
    omega_world = vee(dR @ np.swapaxes(R, -1, -2))  # dR/dt R^T = [omega_world]x
    got_body = gimbal.euler_rates_to_angular_velocity(a, rates, seq)
    got_world = gimbal.euler_rates_to_angular_velocity(a, rates, seq, frame="world")
    assert np.abs(got_body - omega_body).max() <= 1e-8
    assert np.abs(got_world - omega_world).max() <= 1e-8
    np.testing.assert_array_equal(gimbal.euler_rates_to_angular_velocity(a, rates, seq, "fixed"), got_world)
    # the matrix form and the inverse: rates back from omega (exact inverse away from lock)
    W = gimbal.euler_rate_matrix(a, seq, "body")
    assert np.abs(W @ rates[..., None] - got_body[..., None]).max() <= 1e-14
    back = gimbal.angular_velocity_to_euler_rates(a, got_body, seq)
    assert np.abs(back - rates).max() <= 1e-12
    Winv = gimbal.euler_rate_matrix(a, seq, "world", inverse=True)
    assert np.abs(Winv @ gimbal.euler_rate_matrix(a, seq, "world") - np.eye(3)).max() <= 1e-12


@pytest.mark.parametrize("seq", ALL_SEQS)
def test_jacobian_matches_finite_differences(seq, rng):
    a = random_angles(rng, 20, seq)
    J = gimbal.euler_jacobian(a, seq)
    assert J.shape == (20, 3, 3, 3)
    for i in range(3):
        e = np.zeros(3)
        e[i] = H
        fd = (scipy_matrix(a + e, seq) - scipy_matrix(a - e, seq)) / (2 * H)
        assert np.abs(J[:, i] - fd).max() <= 1e-8


@pytest.mark.parametrize("seq", ["ZYX", "xyz", "ZXZ", "yxy"])
def test_rates_at_gimbal_lock_are_finite_and_flagged(seq):
    pole = 0.0 if is_proper(seq) else np.pi / 2
    a = np.array([[0.3, pole, -0.2], [0.3, pole + 1e-3, -0.2]])
    rates, singular = gimbal.angular_velocity_to_euler_rates(a, [[1.0, 2.0, 3.0]] * 2, seq, return_singular=True)
    assert np.isfinite(rates).all()
    assert singular.tolist() == [True, False]
    # the minimum-norm rates reproduce the part of omega the angles can produce
    W = gimbal.euler_rate_matrix(a[0], seq)
    omega = np.array([1.0, 2.0, 3.0])
    reachable = W @ np.linalg.pinv(W) @ omega
    assert np.abs(W @ rates[0] - reachable).max() <= 1e-12


@pytest.mark.parametrize("seq", ALL_SEQS)
@pytest.mark.parametrize("order", [1, 2])
def test_small_angle_matrix_error_within_its_bound(seq, order, rng):
    for scale in [1e-4, 1e-2, 0.3]:
        a = rng.uniform(-scale, scale, (50, 3))
        A = gimbal.small_angle_matrix(a, seq, order)
        exact = scipy_matrix(a, seq)
        err = frobenius(A, exact)
        np.testing.assert_allclose(gimbal.small_angle_error(a, seq, order), err, rtol=1e-6, atol=1e-15)
        bound = gimbal.small_angle_error_bound(a, seq, order)
        assert (err <= bound * (1 + 1e-12) + 1e-15).all()
        assert bound.max() <= 4 * (3 * scale) ** 2  # not vacuous: O(|angles|^2) too
        assert err.max() <= 2 * (3 * scale) ** 2  # O(|angles|^2)


def test_small_angle_first_order_is_the_skew_form():
    a = np.array([0.01, -0.02, 0.03])
    A = gimbal.small_angle_matrix(a, "ZYX", 1)
    w = np.array([a[2], a[1], a[0]])  # Z, Y, X angles -> x, y, z components
    np.testing.assert_allclose(A, np.eye(3) + np.array([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]]), atol=1e-18)
    np.testing.assert_allclose(gimbal.small_angle_matrix(np.degrees(a), "ZYX", 1, degrees=True), A, atol=1e-17)
    with pytest.raises(ValueError, match="^order: must be 1 or 2"):
        gimbal.small_angle_matrix(a, "ZYX", 3)


@pytest.mark.parametrize("seq", ALL_SEQS)
def test_return_lock_details(seq, rng):
    """LockInfo: the flag, the determined combination and its value at the poles, the lock
    distance |cos b| or |sin b| everywhere (independent formula on the middle angle)."""
    a = rng.uniform(-np.pi, np.pi, (30, 3))
    a[:, 1] = rng.uniform(0.1, np.pi - 0.1, 30) if is_proper(seq) else rng.uniform(-1.4, 1.4, 30)
    R = reference_matrix(a, seq)
    angles, info = gimbal.matrix_to_euler(R, seq, return_lock=True)
    assert not info.locked.any() and (info.combination == 0).all() and (info.value == 0).all()
    np.testing.assert_allclose(info.distance, lock_distance_from_middle(a[:, 1], seq), atol=1e-14)
    for pole in ([LD(0), PI_LD] if is_proper(seq) else [PI_LD / 2, -PI_LD / 2]):
        e = np.array([[0.4, 0, 0.1]], dtype=LD)
        e[0, 1] = pole
        Rl = reference_matrix(e, seq)
        ang, info = gimbal.matrix_to_euler(Rl, seq, return_lock=True)
        assert info.locked[0] and info.combination[0] in (1, -1)
        # the combination's value is first +- third of the input angles, wrapped
        want = float(e[0, 0]) + info.combination[0] * float(e[0, 2])
        assert abs(np.angle(np.exp(1j * (info.value[0] - want)))) <= 1e-15 * 8
        assert ang[0, 2] == 0 and abs(info.value[0] - ang[0, 0]) <= 1e-15  # third-zero split
        _, one = gimbal.matrix_to_euler(Rl[0], seq, return_lock=True, degrees=True)
        assert one.locked is True and isinstance(one.combination, int)
        assert abs(one.value - np.degrees(info.value[0])) <= 1e-12
        _, viaq = gimbal.quaternion_to_euler(gimbal.matrix_to_quaternion(Rl), seq, return_lock=True)
        assert viaq.locked[0] and viaq.combination[0] == info.combination[0]


@pytest.mark.parametrize("func", [
    lambda q: gimbal.quaternion_to_matrix(q),  # (the reference: the rotation must not change)
])
def test_quaternion_sign_continuity(func, rng):
    """continuous=True on every quaternion output: consecutive quaternions never point into
    opposite hemispheres, and each is still the rotation (up to sign of the w >= 0 one)."""
    t = np.linspace(0, 20, 2000)
    angles = np.stack([np.sin(t) * 3, 0.5 * np.cos(0.7 * t), t * 1.5], axis=-1)  # turns through +-pi
    R = gimbal.euler_to_matrix(angles, "ZYX")
    rotvec = gimbal.matrix_to_rotvec(R)
    axis, ang = gimbal.matrix_to_axis_angle(R)
    outputs = {
        "euler_to_quaternion": (gimbal.euler_to_quaternion(angles, "ZYX"), gimbal.euler_to_quaternion(angles, "ZYX", continuous=True)),
        "matrix_to_quaternion": (gimbal.matrix_to_quaternion(R), gimbal.matrix_to_quaternion(R, continuous=True)),
        "rotvec_to_quaternion": (gimbal.rotvec_to_quaternion(rotvec), gimbal.rotvec_to_quaternion(rotvec, continuous=True)),
        "axis_angle_to_quaternion": (gimbal.axis_angle_to_quaternion(axis, ang), gimbal.axis_angle_to_quaternion(axis, ang, continuous=True)),
    }
    q_all = outputs["matrix_to_quaternion"][0]
    outputs["compose"] = (gimbal.compose(q_all, q_all[::-1]), gimbal.compose(q_all, q_all[::-1], continuous=True))
    for name, (canonical, smooth) in outputs.items():
        assert (canonical[:, 3] >= 0).all(), name
        dots = np.einsum("ij,ij->i", smooth[1:], smooth[:-1])
        assert (dots > 0).all(), name
        assert (np.einsum("ij,ij->i", canonical[1:], canonical[:-1]) < 0).any(), name  # the test bites
        assert frobenius(func(smooth), func(canonical)).max() <= 1e-15, name
        np.testing.assert_array_equal(np.abs(smooth), np.abs(canonical))


def test_noisy_series_near_the_pole_stays_smooth(rng):
    """The continuity mode on sensor-like data near gimbal lock (the CLI's tolerance, same core code):
    pitch = pi/2 + 1e-4 sin 3t, 1e-9 Gaussian noise on the matrix entries; every step of every
    angle within 10x the largest step of the noise-free series, in both matrix and quaternion
    input, and every output reproducing its input within the input tolerance."""
    t = np.linspace(0, 2 * np.pi, 2001)
    truth = np.stack([0.3 * np.sin(t), np.pi / 2 + 1e-4 * np.sin(3 * t), 0.2 * np.cos(t)], axis=-1)
    for seq in ["ZYX", "xyz", "YZX"]:
        clean = reference_matrix(truth, seq)
        noisy = clean + 1e-9 * rng.standard_normal(clean.shape)
        ref_steps = np.abs(np.diff(gimbal.matrix_to_euler(clean, seq, continuous=True), axis=0)).max()
        for name, got in [
            ("matrix", gimbal.matrix_to_euler(noisy, seq, continuous=True)),
            ("quat", gimbal.quaternion_to_euler(gimbal.matrix_to_quaternion(noisy), seq, continuous=True)),
        ]:
            steps = np.abs(np.diff(got, axis=0)).max()
            assert steps <= 10 * ref_steps, (seq, name, steps, ref_steps)
            assert frobenius(gimbal.euler_to_matrix(got, seq), noisy).max() <= 1e-6, (seq, name)

"""Property tests (hypothesis, installed with the PyPI pins; skipped where it is missing, as with
Debian's python3): identities that hold for every rotation and every convention."""

import numpy as np
import pytest

hypothesis = pytest.importorskip("hypothesis")
from hypothesis import given, settings, strategies as st  # noqa: E402
from hypothesis.extra.numpy import arrays  # noqa: E402

import gimbal  # noqa: E402
from conftest import ALL_SEQS, frobenius  # noqa: E402

finite = st.floats(-1.0, 1.0, allow_nan=False, allow_infinity=False, width=64)
quats = arrays(np.float64, (4,), elements=finite).filter(lambda q: np.linalg.norm(q) > 0.1)
angles = arrays(np.float64, (3,), elements=st.floats(-10.0, 10.0, allow_nan=False, width=64))


def unit(q):
    return q / np.linalg.norm(q)


@settings(max_examples=200, deadline=None)
@given(quats, quats)
def test_compose_inverse_and_distance_identities(a, b):
    a, b = unit(a), unit(b)
    ident = gimbal.quaternion_to_matrix(gimbal.compose(a, gimbal.inverse(a)))
    assert frobenius(ident, np.eye(3)) <= 1e-15 * 8
    # geodesic distance: symmetric, zero to itself, the angle of a^-1 b
    d = gimbal.geodesic_distance(a, b)
    assert abs(d - gimbal.geodesic_distance(b, a)) <= 1e-15 * 8
    assert gimbal.geodesic_distance(a, a) <= 1e-7  # sqrt(eps): the distance of a rounded product
    rel = gimbal.compose(gimbal.inverse(a), b)
    assert abs(d - gimbal.quaternion_to_axis_angle(rel)[1]) <= 1e-14
    # apply agrees with the matrix product, both forms
    v = np.array([0.3, -1.2, 2.0])
    Ra, Rb = gimbal.quaternion_to_matrix(a), gimbal.quaternion_to_matrix(b)
    assert np.abs(gimbal.apply(gimbal.compose(a, b), v) - Ra @ (Rb @ v)).max() <= 1e-14


@settings(max_examples=200, deadline=None)
@given(angles, st.sampled_from(ALL_SEQS))
def test_round_trips_in_every_convention(a, seq):
    R = gimbal.euler_to_matrix(a, seq)
    assert frobenius(gimbal.euler_to_matrix(gimbal.matrix_to_euler(R, seq), seq), R) <= 1e-14
    q = gimbal.euler_to_quaternion(a, seq)
    assert frobenius(gimbal.quaternion_to_matrix(q), R) <= 1e-14
    r = gimbal.matrix_to_rotvec(R)
    assert frobenius(gimbal.rotvec_to_matrix(r), R) <= 1e-14
    # kinematics: rates -> omega -> rates is the identity away from lock
    W = gimbal.euler_rate_matrix(a, seq)
    if abs(np.linalg.det(W)) > 1e-3:
        rates = np.array([0.5, -1.0, 2.0])
        omega = gimbal.euler_rates_to_angular_velocity(a, rates, seq)
        assert np.abs(gimbal.angular_velocity_to_euler_rates(a, omega, seq) - rates).max() <= 1e-9

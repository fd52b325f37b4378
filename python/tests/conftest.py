"""Shared helpers for gimbal's pytest suite: independent reference formulas, generators with a
fixed seed (GIMBAL_TEST_SEED replays another), and tolerances with their reasons."""

import os
import warnings

import numpy as np
import pytest

SEED = int(os.environ.get("GIMBAL_TEST_SEED", "20240611"))

# float64 tolerances: angles equal to 1e-12 where the decomposition is unique (SciPy
# 1.10's as_euler takes the middle angle from arccos, good to ~eps/|sin| only, so "unique"
# below means far enough from gimbal lock for SciPy too), the same rotation to 1e-14.
ANGLE_TOL = 1e-12
ROTATION_TOL = 1e-14
# Quaternion components: both sides are a few ulp of a unit vector.
QUAT_TOL = 1e-14
# Where |cos(middle)| (Tait-Bryan) or |sin(middle)| (proper) is below this, SciPy's arccos
# middle angle is off by more than ~1e-13 and the outer angles are ill-conditioned: compare
# rotations instead of angles.
UNIQUE_MIN_LOCK_DISTANCE = 1e-3
# float32 against float64: a float32 computation is good to a few ulp of 1 (6e-8 each).
FLOAT32_TOL = 2e-5

TWO_PI = 2 * np.pi


def pytest_report_header(config):
    return f"gimbal test seed: {SEED} (set GIMBAL_TEST_SEED to replay another)"


@pytest.fixture
def rng():
    return np.random.default_rng(SEED)


@pytest.fixture(autouse=True)
def _quiet_scipy_gimbal_lock():
    # SciPy warns "Gimbal lock detected" for every locked input; the suite expects it.
    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", message=".*[Gg]imbal lock.*")
        yield


ALL_SEQS = [
    "XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ",
    "xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz",
]


def is_proper(seq):
    return seq[0].lower() == seq[2].lower()


# --- independent reference: elementary rotations written out entry by entry, long double ---

LD = np.longdouble
PI_LD = LD(4) * np.arctan(LD(1))  # pi to long double precision (x87: 64-bit mantissa)


def elementary(axis, t):
    """R_axis(t) for an array of angles t (any float dtype): shape (..., 3, 3)."""
    t = np.asarray(t)
    c, s = np.cos(t), np.sin(t)
    o, z = np.ones_like(t), np.zeros_like(t)
    rows = {
        "x": [[o, z, z], [z, c, -s], [z, s, c]],
        "y": [[c, z, s], [z, o, z], [-s, z, c]],
        "z": [[c, -s, z], [s, c, z], [z, z, o]],
    }[axis.lower()]
    return np.moveaxis(np.array(rows), (0, 1), (-2, -1))


def reference_matrix(angles, seq):
    """R for Euler angles (..., 3) in convention seq: intrinsic 'ABC' = R_A(a1) R_B(a2) R_C(a3),
    extrinsic 'abc' = R_c(a3) R_b(a2) R_a(a1). Computed in long double, rounded to float64."""
    a = np.asarray(angles, dtype=LD)
    r1, r2, r3 = (elementary(seq[i], a[..., i]) for i in range(3))
    m = r1 @ r2 @ r3 if seq.isupper() else r3 @ r2 @ r1
    return m.astype(np.float64)


def quat_wxyz_to_matrix(q):
    """Hamilton unit quaternion (w, x, y, z) -> matrix, long double, rounded to float64."""
    q = np.asarray(q, dtype=LD)
    q = q / np.sqrt((q * q).sum(axis=-1, keepdims=True))
    w, x, y, z = (q[..., i] for i in range(4))
    m = np.stack([
        1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
        2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
        2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y),
    ], axis=-1)
    return m.reshape(q.shape[:-1] + (3, 3)).astype(np.float64)


def random_quaternions(rng, n):
    """Uniform random unit quaternions (w, x, y, z), float64."""
    q = rng.standard_normal((n, 4))
    return q / np.linalg.norm(q, axis=-1, keepdims=True)


def random_rotations(rng, n):
    return quat_wxyz_to_matrix(random_quaternions(rng, n))


def angle_diff(a, b):
    """|a - b| with wrap-around at +-pi."""
    d = np.remainder(np.asarray(a, np.float64) - np.asarray(b, np.float64) + np.pi, TWO_PI) - np.pi
    return np.abs(d)


def frobenius(a, b):
    return np.sqrt(((np.asarray(a, np.float64) - np.asarray(b, np.float64)) ** 2).sum(axis=(-2, -1)))


def quat_diff(a, b):
    """Distance of quaternions up to sign."""
    a, b = np.asarray(a, np.float64), np.asarray(b, np.float64)
    return np.minimum(np.abs(a - b).max(axis=-1), np.abs(a + b).max(axis=-1))


def lock_distance_from_middle(middle, seq):
    """|cos b| (Tait-Bryan) or |sin b| (proper): how far angles are from gimbal lock."""
    return np.abs(np.sin(middle)) if is_proper(seq) else np.abs(np.cos(middle))


def poles(seq):
    """Middle angles at gimbal lock: +-pi/2 (Tait-Bryan) or 0, pi (proper), long double."""
    return [LD(0), PI_LD] if is_proper(seq) else [PI_LD / 2, -PI_LD / 2]


def pole_offsets():
    """0 and +-10^-k, k = 1..15, as in tests/support's pole_offsets()."""
    out = [LD(0)]
    for k in range(1, 16):
        out += [LD(10) ** -k, -(LD(10) ** -k)]
    return out

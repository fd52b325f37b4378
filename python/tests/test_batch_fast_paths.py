"""The batch engine's special paths behind the toolkit: the geodesic distance from a broadcast
identity (Rotation.magnitude), and large outputs placed a few bytes past their input modulo
4096 (stored in a staggered order against 4K aliasing). Both must give the bits of the general
path; the angles also match 2 atan2(|v|, |w|) computed independently."""

import numpy as np
import pytest

import gimbal

SEED = 20261218


def _hard_quats(n, dtype, rng):
    q = rng.standard_normal((n, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    tiny = 1e-25 if dtype == np.float32 else 1e-170
    half = lambda a, k: [np.sin(a / 2) if j == k else 0.0 for j in range(3)] + [np.cos(a / 2)]
    hard = [[0, 0, 0, 1], [0, 0, 0, -1], half(1e-8, 0), half(1e-12, 1), half(np.pi, 2),
            [0, 1, 0, 0], half(np.pi - 1e-9, 0), [tiny, 0, 0, 1], [0, 0, -tiny, -1]]
    for i, h in enumerate(hard):
        q[i * 7 % n] = h
    return q.astype(dtype)


@pytest.mark.parametrize("dtype", [np.float64, np.float32])
@pytest.mark.parametrize("n", [1, 5, 17, 1000, 70001])
@pytest.mark.parametrize("sign", [1, -1])
def test_geodesic_from_broadcast_identity(dtype, n, sign):
    rng = np.random.default_rng(SEED + n)
    q = _hard_quats(n, dtype, rng)
    ident = np.array([0, 0, 0, sign], dtype)
    got = gimbal.geodesic_distance(ident, q)
    general = gimbal.geodesic_distance(np.broadcast_to(ident, q.shape).copy(), q)
    swapped = gimbal.geodesic_distance(q, ident)
    assert got.dtype == dtype
    np.testing.assert_array_equal(got.view(np.uint8), general.view(np.uint8))
    np.testing.assert_array_equal(swapped.view(np.uint8), general.view(np.uint8))
    # scalar_first: the same identity written (w, x, y, z)
    sf = gimbal.geodesic_distance(np.array([sign, 0, 0, 0], dtype), q[:, [3, 0, 1, 2]],
                                  scalar_first=True)
    np.testing.assert_array_equal(sf.view(np.uint8), general.view(np.uint8))
    # independent formula in long double (|v| below sqrt(min) underflows in the reference: 0)
    ql = q.astype(np.longdouble)
    ref = 2 * np.arctan2(np.sqrt((ql[:, :3] ** 2).sum(axis=1)), np.abs(ql[:, 3]))
    eps = np.finfo(dtype).eps
    small = np.sqrt((ql[:, :3] ** 2).sum(axis=1)) < np.sqrt(np.finfo(dtype).tiny)
    err = np.abs(got.astype(np.longdouble) - ref)
    assert np.all(err[~small] <= 3 * eps * ref[~small] + np.finfo(dtype).tiny)
    assert np.all(got[small] <= 2 * np.sqrt(np.finfo(dtype).tiny))
    assert np.all((got >= 0) & (got <= np.float64(np.pi) * (1 + eps)))


@pytest.mark.parametrize("dtype", [np.float64, np.float32])
def test_geodesic_from_identity_refuses_bad_input(dtype):
    q = _hard_quats(40, dtype, np.random.default_rng(SEED))
    ident = np.array([0, 0, 0, 1], dtype)
    bad = q.copy()
    bad[13, 1] = np.nan
    with pytest.raises(ValueError):
        gimbal.geodesic_distance(ident, bad)
    bad = q.copy()
    bad[21] = [0, 0, 0, 2]
    with pytest.raises(ValueError):
        gimbal.geodesic_distance(ident, bad, tol=1e-6)


def _placed(n_values, ref, delta, dtype):
    """A 1-D array of n_values, 16-byte aligned, delta bytes past ref modulo 4096."""
    item = np.dtype(dtype).itemsize
    buf = np.zeros(n_values + (4096 + 64) // item, dtype)
    shift = (ref.ctypes.data + delta - buf.ctypes.data) % 4096
    assert shift % item == 0
    out = buf[shift // item:shift // item + n_values]
    assert (out.ctypes.data - ref.ctypes.data) % 4096 == delta
    return out


@pytest.mark.parametrize("dtype", [np.float64, np.float32])
def test_out_at_any_offset_from_the_input(dtype):
    rng = np.random.default_rng(SEED)
    n = (5 << 20) // (3 * np.dtype(dtype).itemsize) + 3  # above 4 MiB of output
    q = _hard_quats(n, dtype, rng)
    v = rng.standard_normal((n, 3)).astype(dtype)
    inv_ref = gimbal.inverse(q)
    app_ref = gimbal.apply(q[5], v)
    for delta in (0, 16, 64, 128, 192, 256, 512, 528, 2048):
        out = _placed(4 * n, q, delta, dtype).reshape(n, 4)
        gimbal.inverse(q, out=out)
        np.testing.assert_array_equal(out.view(np.uint8), inv_ref.view(np.uint8))
        out3 = _placed(3 * n, v, delta, dtype).reshape(n, 3)
        gimbal.apply(q[5], v, out=out3)
        np.testing.assert_array_equal(out3.view(np.uint8), app_ref.view(np.uint8))
    # the conjugate with the canonical sign (w >= 0), independently
    expect = q * np.array([-1, -1, -1, 1], dtype)
    flip = expect[:, 3] < 0
    expect[flip] = -expect[flip]
    ok = expect[:, 3] != 0  # half turns: the sign rule looks further (x, then y, z)
    np.testing.assert_array_equal(inv_ref[ok], expect[ok])

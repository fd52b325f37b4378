"""Random shapes, broadcasting and indexing of gimbal.Rotation against SciPy's Rotation
(hypothesis, derandomized: the same examples every run). N-d shapes need SciPy >= 1.17; with an
older SciPy the batches are one-dimensional. Tolerances as in test_scipy_rotation_api.py."""

from __future__ import annotations

import numpy as np
import pytest

hypothesis = pytest.importorskip("hypothesis")
from hypothesis import given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402
from hypothesis.extra import numpy as hnp  # noqa: E402

from gimbal import Rotation  # noqa: E402
from test_scipy_rotation_api import ND, SCIPY, SR, TOL, assert_same_rotation, needs_nd, unit_quats  # noqa: E402

SETTINGS = settings(derandomize=True, max_examples=60, deadline=None, database=None)

batch_shapes = hnp.array_shapes(min_dims=1, max_dims=3, min_side=0, max_side=4) if ND else \
    hnp.array_shapes(min_dims=1, max_dims=1, min_side=1, max_side=5)  # SciPy 1.10: no empty batch
seeds = st.integers(0, 2**32 - 1)


# ---------------------------------------------------------------------------------------------
# Shapes, conversions, broadcasting and indexing against SciPy (hypothesis)


@SETTINGS
@given(shape=st.one_of(st.just(()), batch_shapes), seed=seeds)
def test_conversions_match_scipy_for_random_shapes(shape, seed):
    q = unit_quats(np.random.default_rng(seed), shape)
    ours, ref = Rotation.from_quat(q), SR.from_quat(q)
    assert ours.single == ref.single
    if ND or ours.single:
        assert ours.shape == (() if ref.single else q.shape[:-1])
    np.testing.assert_allclose(ours.as_quat(), ref.as_quat(), rtol=0, atol=TOL)  # sign kept
    np.testing.assert_allclose(ours.as_matrix(), ref.as_matrix(), rtol=0, atol=TOL)
    np.testing.assert_allclose(ours.as_rotvec(), ref.as_rotvec(), rtol=0, atol=1e-13)
    np.testing.assert_allclose(ours.as_mrp(), ref.as_mrp(), rtol=0, atol=1e-13)
    np.testing.assert_allclose(ours.magnitude(), ref.magnitude(), rtol=0, atol=1e-13)
    if SCIPY >= (1, 11):
        np.testing.assert_allclose(ours.as_quat(canonical=True), ref.as_quat(canonical=True),
                                   rtol=0, atol=TOL)
    for seq in ("ZYX", "xyz", "ZXZ", "yxy"):
        # random rotations are far from lock (to about 1e-5 at worst in 60 draws)
        ang = ours.as_euler(seq)
        np.testing.assert_allclose(np.cos(ang), np.cos(ref.as_euler(seq)), rtol=0, atol=1e-9)
        assert_same_rotation(Rotation.from_euler(seq, ang).as_quat(), q)
    if not ours.single:
        assert len(ours) == len(ref)


@SETTINGS
@given(shapes=hnp.mutually_broadcastable_shapes(num_shapes=2, max_dims=3 if ND else 1,
                                               min_side=1, max_side=3), seed=seeds)
def test_products_and_apply_broadcast_as_scipy(shapes, seed):
    rng = np.random.default_rng(seed)
    sa, sb = shapes.input_shapes
    if not ND and (len(sa) > 1 or len(sb) > 1):
        return
    qa, qb = unit_quats(rng, sa), unit_quats(rng, sb)
    a, b = Rotation.from_quat(qa), Rotation.from_quat(qb)
    ra, rb = SR.from_quat(qa), SR.from_quat(qb)
    np.testing.assert_allclose((a * b).as_quat(), (ra * rb).as_quat(), rtol=0, atol=TOL)
    if ND:  # SciPy's inv keeps w and negates x, y, z since 1.11 (1.10 negated w)
        np.testing.assert_allclose(a.inv().as_quat(), ra.inv().as_quat(), rtol=0, atol=TOL)
    assert_same_rotation(a.inv().as_quat(), ra.inv().as_quat())
    v = rng.normal(size=tuple(sb) + (3,))
    for inverse in (False, True):
        np.testing.assert_allclose(a.apply(v, inverse=inverse), ra.apply(v, inverse=inverse),
                                   rtol=0, atol=1e-13 * np.abs(v).max())
    if hasattr(ra, "approx_equal"):  # SciPy >= 1.12
        np.testing.assert_array_equal(a.approx_equal(b), ra.approx_equal(rb))
    np.testing.assert_array_equal((a * b).approx_equal((a * b) * Rotation.from_rotvec([1e-10, 0, 0])),
                                  np.ones(np.broadcast_shapes(sa, sb), dtype=bool))


def _index_strategy(n):
    return st.one_of(
        st.integers(-n, n - 1) if n else st.nothing(),
        st.builds(slice, st.none() | st.integers(-n - 1, n + 1), st.none() | st.integers(-n - 1, n + 1),
                  st.none() | st.sampled_from([1, 2, -1])),
        st.lists(st.integers(-n, n - 1), max_size=4).map(np.array) if n else st.nothing(),
        st.lists(st.booleans(), min_size=n, max_size=n).map(np.array),
    )


@SETTINGS
@given(data=st.data(), n=st.integers(1, 5), seed=seeds)
def test_indexing_and_setitem_as_scipy(data, n, seed):
    rng = np.random.default_rng(seed)
    q = unit_quats(rng, (n,))
    ours, ref = Rotation.from_quat(q), SR.from_quat(q)
    index = data.draw(_index_strategy(n))
    if isinstance(index, np.ndarray) and index.dtype != bool:
        index = index.astype(np.intp)
    got, want = ours[index], ref[index]
    assert got.single == want.single
    np.testing.assert_array_equal(got.as_quat(), ours.as_quat()[index])
    np.testing.assert_allclose(got.as_quat(), want.as_quat(), rtol=0, atol=TOL)
    if not got.single and len(got):
        new = unit_quats(rng, (len(got),))
        ours[index], ref[index] = Rotation.from_quat(new), SR.from_quat(new)
        np.testing.assert_allclose(ours.as_quat(), ref.as_quat(), rtol=0, atol=TOL)
    np.testing.assert_allclose([r.as_quat() for r in ours], [r.as_quat() for r in ref], rtol=0, atol=TOL)


@needs_nd
@SETTINGS
@given(shape=hnp.array_shapes(min_dims=2, max_dims=3, min_side=1, max_side=3), seed=seeds)
def test_nd_indexing_mean_and_concatenate_as_scipy(shape, seed):
    rng = np.random.default_rng(seed)
    q = unit_quats(rng, shape)
    ours, ref = Rotation.from_quat(q), SR.from_quat(q)
    # SciPy indexes with quat[indexer, ...]: a tuple is one fancy index along the first axis
    # (r[0, 0] is r[[0, 0]]), and (..., 0) or (:, :1) raise IndexError; gimbal does the same.
    for index in (0, -1, slice(None, None, -1), (0, 0), np.array([0, -1]), (Ellipsis, 0), np.s_[:, :1]):
        try:
            want = ref[index]
        except IndexError:
            with pytest.raises(IndexError):
                ours[index]
            continue
        np.testing.assert_allclose(ours[index].as_quat(), want.as_quat(), rtol=0, atol=TOL)
        assert ours[index].shape == want.shape
    w = rng.uniform(0.1, 2.0, size=shape)
    for axis in (None, 0, -1, (0, 1)):
        assert_same_rotation(ours.mean(w, axis=axis).as_quat(), ref.mean(w, axis=axis).as_quat(), 1e-12)
    cat = Rotation.concatenate([ours, ours[:1]])
    np.testing.assert_allclose(cat.as_quat(), SR.concatenate([ref, ref[:1]]).as_quat(), rtol=0, atol=TOL)


@SETTINGS
@given(shape=st.one_of(st.just(()), batch_shapes), seed=seeds,
       n=st.sampled_from([-2, -1, 0, 1, 2, 0.5, -1.5, 3.25]))
def test_pow_inv_and_round_trips_as_scipy(shape, seed, n):
    rng = np.random.default_rng(seed)
    q = unit_quats(rng, shape)
    ours, ref = Rotation.from_quat(q), SR.from_quat(q)
    if hasattr(SR, "__pow__"):  # SciPy >= 1.11
        assert_same_rotation((ours ** n).as_quat(), (ref ** n).as_quat(), 1e-12)
        assert (ours ** n).single == (ref ** n).single
    # r ** n is the rotation about the same axis by n times the angle
    assert_same_rotation((ours ** n).as_quat(), Rotation.from_rotvec(n * ref.as_rotvec()).as_quat(), 1e-12)
    assert_same_rotation(ours.inv().inv().as_quat(), q)
    assert_same_rotation((ours * ours.inv()).as_quat(), np.broadcast_to([0, 0, 0, 1.0], q.shape), 1e-15)
    # every representation there and back, and SciPy's reading of gimbal's output
    assert_same_rotation(Rotation.from_matrix(ours.as_matrix()).as_quat(), q)
    assert_same_rotation(SR.from_matrix(ours.as_matrix()).as_quat(), q)
    assert_same_rotation(Rotation.from_rotvec(ours.as_rotvec()).as_quat(), q, 1e-13)
    assert_same_rotation(Rotation.from_rotvec(ours.as_rotvec(degrees=True), degrees=True).as_quat(), q, 1e-13)
    assert_same_rotation(Rotation.from_mrp(ours.as_mrp()).as_quat(), q, 1e-13)
    np.testing.assert_allclose(Rotation.from_mrp(ours.as_mrp()).as_quat(), SR.from_mrp(ref.as_mrp()).as_quat(),
                               rtol=0, atol=1e-13)
    for sf in (False, True):
        if SCIPY >= (1, 14):  # scalar_first came with SciPy 1.14
            np.testing.assert_allclose(ours.as_quat(scalar_first=sf), ref.as_quat(scalar_first=sf),
                                       rtol=0, atol=TOL)
        np.testing.assert_array_equal(ours.as_quat(scalar_first=sf),
                                      np.roll(ours.as_quat(), 1, axis=-1) if sf else ours.as_quat())
        assert_same_rotation(Rotation.from_quat(ours.as_quat(scalar_first=sf), scalar_first=sf).as_quat(), q)
    axes = np.array([[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
    if SCIPY >= (1, 14):  # Davenport angles came with SciPy 1.14
        for order in ("extrinsic", "intrinsic"):
            ang = ours.as_davenport(axes, order)
            np.testing.assert_allclose(np.cos(ang), np.cos(ref.as_davenport(axes, order)), rtol=0, atol=1e-9)
            assert_same_rotation(Rotation.from_davenport(axes, order, ang).as_quat(), q, 1e-13)


@SETTINGS
@given(data=st.data(), n=st.integers(1, 5), seed=seeds)
def test_slices_are_copies_in_effect_and_ellipsis_as_scipy(data, n, seed):
    """gimbal hands out a read-only view for a basic index (no copy); writing to either side
    afterwards must still behave as SciPy's copy does."""
    rng = np.random.default_rng(seed)
    q = unit_quats(rng, (n,))
    ours, ref = Rotation.from_quat(q), SR.from_quat(q)
    # r[...] raises IndexError in SciPy >= 1.17 (quat[..., ...]); SciPy 1.10 returned a copy
    index = data.draw(_index_strategy(n) | st.just(Ellipsis) if ND else _index_strategy(n))
    if isinstance(index, np.ndarray) and index.dtype != bool:
        index = index.astype(np.intp)
    try:
        want = ref[index]
    except (IndexError, TypeError, ValueError) as err:
        with pytest.raises(type(err)):
            ours[index]
        return
    got = ours[index]
    before = got.as_quat()
    new = unit_quats(rng, (n,))
    ours[:], ref[:] = Rotation.from_quat(new), SR.from_quat(new)   # the parent changes...
    np.testing.assert_array_equal(got.as_quat(), before)           # ...the slice does not
    np.testing.assert_allclose(got.as_quat(), want.as_quat(), rtol=0, atol=TOL)
    if not got.single and len(got):
        got[0], want[0] = Rotation.from_quat(new[0]), SR.from_quat(new[0])  # the slice changes...
        np.testing.assert_allclose(ours.as_quat(), new, rtol=0, atol=TOL)  # ...the parent does not
        np.testing.assert_allclose(got.as_quat(), want.as_quat(), rtol=0, atol=TOL)

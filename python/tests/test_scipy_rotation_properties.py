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

SETTINGS = settings(derandomize=True, max_examples=60, deadline=None)

batch_shapes = hnp.array_shapes(min_dims=1, max_dims=3, min_side=0, max_side=4) if ND else \
    hnp.array_shapes(min_dims=1, max_dims=1, min_side=0, max_side=5)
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
    np.testing.assert_allclose(a.inv().as_quat(), ra.inv().as_quat(), rtol=0, atol=TOL)
    v = rng.normal(size=tuple(sb) + (3,))
    for inverse in (False, True):
        np.testing.assert_allclose(a.apply(v, inverse=inverse), ra.apply(v, inverse=inverse),
                                   rtol=0, atol=1e-13 * np.abs(v).max())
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

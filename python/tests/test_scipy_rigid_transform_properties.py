"""Random shapes, broadcasting and indexing of gimbal.RigidTransform against SciPy's
RigidTransform (hypothesis, derandomized: the same examples every run).

SciPy has RigidTransform since 1.16 and N-d shapes since 1.17: with SciPy 1.16 the batches are
one-dimensional, with an older SciPy (Debian's 1.10) the module skips with the reason.

Tolerances: 1e-12 absolute on matrices, translations and vectors of unit scale (both libraries
are exact to a few ulps; the products of three transforms stay far below), 1e-11 on
exponential coordinates (the rotation angle's log loses digits next to a half turn in both).
"""

from __future__ import annotations

import numpy as np
import pytest

hypothesis = pytest.importorskip("hypothesis")
from hypothesis import given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402
from hypothesis.extra import numpy as hnp  # noqa: E402

scipy_transform = pytest.importorskip("scipy.spatial.transform")
import scipy  # noqa: E402

if not hasattr(scipy_transform, "RigidTransform"):
    pytest.skip(f"SciPy {scipy.__version__} has no RigidTransform (1.16+)", allow_module_level=True)

from gimbal import RigidTransform, Rotation  # noqa: E402

SR, ST = scipy_transform.Rotation, scipy_transform.RigidTransform
SCIPY = tuple(int(x) for x in scipy.__version__.split(".")[:2])
ND = SCIPY >= (1, 17)
needs_nd = pytest.mark.skipif(not ND, reason=f"SciPy {scipy.__version__} has no N-d RigidTransform (1.17+)")

TOL = 1e-12
SETTINGS = settings(derandomize=True, max_examples=40, deadline=None, database=None)

batch_shapes = hnp.array_shapes(min_dims=1, max_dims=3, min_side=0, max_side=4) if ND else \
    hnp.array_shapes(min_dims=1, max_dims=1, min_side=0, max_side=5)
seeds = st.integers(0, 2**32 - 1)


def random_pair(rng, shape):
    """The same random transforms (translations of scale 1-10, uniform rotations) in gimbal and
    in SciPy."""
    q = rng.normal(size=tuple(shape) + (4,))
    q /= np.linalg.norm(q, axis=-1, keepdims=True)
    t = rng.normal(scale=3.0, size=tuple(shape) + (3,))
    ours = RigidTransform.from_components(t, Rotation.from_quat(q))
    ref = ST.from_components(t, SR.from_quat(q))
    return ours, ref


def assert_close(a, b, tol=TOL):
    np.testing.assert_allclose(np.asarray(a), np.asarray(b), rtol=0, atol=tol)


def assert_same_dual_quat(d1, d2, tol=TOL):
    """Dual quaternions equal up to the common sign of both parts, element by element."""
    d1, d2 = np.asarray(d1), np.asarray(d2)
    d = np.minimum(np.abs(d1 - d2).max(axis=-1, initial=0), np.abs(d1 + d2).max(axis=-1, initial=0))
    assert np.all(d <= tol), d.max()


# ---------------------------------------------------------------------------------------------
# Shapes, conversions and round trips


@SETTINGS
@given(shape=st.one_of(st.just(()), batch_shapes), seed=seeds)
def test_conversions_and_round_trips_match_scipy_for_random_shapes(shape, seed):
    ours, ref = random_pair(np.random.default_rng(seed), shape)
    assert ours.single == ref.single
    assert ours.shape == ref.shape
    if not ours.single:
        assert len(ours) == len(ref)
    m = ref.as_matrix()
    assert_close(ours.as_matrix(), m)
    assert_close(ours.translation, ref.translation)
    assert_close(ours.rotation.as_matrix(), ref.rotation.as_matrix())
    t, r = ours.as_components()
    assert_close(t, ref.translation)
    assert_close(r.as_matrix(), ref.rotation.as_matrix())
    xi = ours.as_exp_coords()
    assert_close(xi, ref.as_exp_coords(), 1e-11)
    for scalar_first in (False, True):
        dq = ours.as_dual_quat(scalar_first=scalar_first)
        assert_same_dual_quat(dq, ref.as_dual_quat(scalar_first=scalar_first))
        back = RigidTransform.from_dual_quat(dq, scalar_first=scalar_first)
        assert_close(back.as_matrix(), m)
    # round trips through every representation, and the constructors against SciPy's
    assert_close(RigidTransform.from_matrix(m).as_matrix(), ST.from_matrix(m).as_matrix())
    assert_close(RigidTransform.from_exp_coords(xi).as_matrix(), m, 1e-11)
    assert_close(RigidTransform.from_exp_coords(xi).as_matrix(),
                 ST.from_exp_coords(xi).as_matrix(), 1e-11)
    assert_close(RigidTransform.from_translation(t).as_matrix(), ST.from_translation(t).as_matrix())
    assert_close(RigidTransform.from_rotation(r).as_matrix(),
                 ST.from_rotation(SR.from_quat(r.as_quat())).as_matrix())


# ---------------------------------------------------------------------------------------------
# Products, application, inverse and powers with broadcasting


@SETTINGS
@given(shape=st.one_of(st.just(()), batch_shapes))
def test_identity_of_every_shape_as_scipy(shape):
    # the compiled fill (_rt_identity) against SciPy's, for empty and N-d shapes too
    kwargs = {"shape": shape} if ND else {"num": None if shape == () else shape[0]}
    ours, ref = RigidTransform.identity(**kwargs), ST.identity(**kwargs)
    assert ours.single == ref.single and ours.shape == ref.shape
    m = ours.as_matrix()
    assert m.shape == ref.as_matrix().shape
    assert np.array_equal(m, ref.as_matrix())
    assert np.array_equal(m, np.broadcast_to(np.eye(4), m.shape))  # the definition


def test_as_matrix_and_translation_of_a_large_batch():
    # 300001 poses (38 MB): the batch copy's streamed path, also of a strided view (t[::2])
    ours, ref = random_pair(np.random.default_rng(27), (300001,))
    m = ref.as_matrix()
    for got, want in ((ours, m), (ours[::2], m[::2]), (ours[1:], m[1:])):
        out = got.as_matrix()
        assert out.flags.c_contiguous and out.flags.writeable
        assert_close(out, want)
        for k in (0, 77777, len(got) - 1000):  # against NumPy's copy (the path below 4 MiB)
            assert out[k:k + 1000].tobytes() == got[k:k + 1000].as_matrix().tobytes()
        out[0, 0, 3] += 1.0  # a copy: the transform keeps its translation
        assert_close(got.translation[0], want[0, :3, 3])
        # the translation's compiled gather (from 4 MiB of poses) against SciPy's stored numbers
        assert np.array_equal(got.translation, want[:, :3, 3])


def test_identity_refuses_a_negative_count():
    with pytest.raises(ValueError):
        RigidTransform.identity(-1)
    with pytest.raises(ValueError):
        ST.identity(-1)


@given(shapes=hnp.mutually_broadcastable_shapes(num_shapes=2, max_dims=3 if ND else 1,
                                               min_side=1, max_side=3), seed=seeds)
def test_products_apply_inv_and_pow_broadcast_as_scipy(shapes, seed):
    rng = np.random.default_rng(seed)
    sa, sb = shapes.input_shapes
    (a, ra), (b, rb) = random_pair(rng, sa), random_pair(rng, sb)
    assert_close((a * b).as_matrix(), (ra * rb).as_matrix())
    assert (a * b).shape == (ra * rb).shape
    assert_close(a.inv().as_matrix(), ra.inv().as_matrix())
    assert_close((a * a.inv()).as_matrix(), np.broadcast_to(np.eye(4), tuple(sa) + (4, 4)))
    # a Rotation on either side is the pure rotation transform
    q = rng.normal(size=tuple(sb) + (4,))
    rot, srot = Rotation.from_quat(q), SR.from_quat(q)
    as_transform = ST.from_rotation(srot)
    assert_close((a * rot).as_matrix(), (ra * as_transform).as_matrix())
    assert_close((rot * a).as_matrix(), (as_transform * ra).as_matrix())
    if SCIPY >= (1, 18):  # SciPy 1.17 has no RigidTransform * Rotation
        assert_close((a * rot).as_matrix(), (ra * srot).as_matrix())
        assert_close((rot * a).as_matrix(), (srot * ra).as_matrix())
    v = rng.normal(size=tuple(sb) + (3,))
    for inverse in (False, True):
        assert_close(a.apply(v, inverse=inverse), ra.apply(v, inverse=inverse), 1e-11)
    for n in (-2, -1, 0, 1, 2, 0.5, -1.5):
        assert_close((a ** n).as_matrix(), (ra ** n).as_matrix(), 1e-11)
        assert (a ** n).shape == (ra ** n).shape


def test_single_transform_apply_shapes_as_scipy():
    rng = np.random.default_rng(7)
    a, ra = random_pair(rng, ())
    for v in (rng.normal(size=3), rng.normal(size=(1, 3)), rng.normal(size=(5, 3))):
        got, want = a.apply(v), ra.apply(v)
        assert got.shape == want.shape
        assert_close(got, want)


# ---------------------------------------------------------------------------------------------
# Indexing, assignment, iteration, concatenation and mean


def _index_strategy(n):
    return st.one_of(
        st.integers(-n, n - 1) if n else st.nothing(),
        st.builds(slice, st.none() | st.integers(-n - 1, n + 1), st.none() | st.integers(-n - 1, n + 1),
                  st.none() | st.sampled_from([1, 2, -1])),
        st.lists(st.integers(-n, n - 1), max_size=4).map(lambda x: np.array(x, dtype=np.intp))
        if n else st.nothing(),
        st.lists(st.booleans(), min_size=n, max_size=n).map(np.array),
        st.just(Ellipsis),
    )


@SETTINGS
@given(data=st.data(), n=st.integers(1, 5), seed=seeds)
def test_indexing_setitem_and_iteration_as_scipy(data, n, seed):
    rng = np.random.default_rng(seed)
    ours, ref = random_pair(rng, (n,))
    index = data.draw(_index_strategy(n))
    try:
        want = ref[index]
    except (IndexError, TypeError, ValueError) as err:
        with pytest.raises(type(err)):
            ours[index]
        return
    got = ours[index]
    assert got.single == want.single
    assert got.shape == want.shape
    assert_close(got.as_matrix(), want.as_matrix())
    if not got.single and len(got):
        new, new_ref = random_pair(rng, (len(got),))
        ours[index], ref[index] = new, new_ref
        assert_close(ours.as_matrix(), ref.as_matrix())
        # what was indexed out before is not changed by the assignment (SciPy copies)
        assert_close(got.as_matrix(), want.as_matrix())
    assert_close([t.as_matrix() for t in ours], [t.as_matrix() for t in ref])


@SETTINGS
@given(shape=batch_shapes.filter(lambda s: s[0] > 0), seed=seeds)
def test_concatenate_and_mean_as_scipy(shape, seed):
    rng = np.random.default_rng(seed)
    (a, ra), (b, rb) = random_pair(rng, shape), random_pair(rng, shape[1:] and (1,) + shape[1:] or (1,))
    cat = RigidTransform.concatenate([a, b])
    assert_close(cat.as_matrix(), ST.concatenate([ra, rb]).as_matrix())
    if any(s == 0 for s in shape):
        return
    w = rng.uniform(0.1, 2.0, size=shape)
    axes = (None,) + ((0, -1, tuple(range(len(shape)))) if ND else ())
    for axis in axes:
        kwargs = {} if axis is None else {"axis": axis}
        assert_close(a.mean(**kwargs).as_matrix(), ra.mean(**kwargs).as_matrix())
        assert_close(a.mean(w, **kwargs).as_matrix(), ra.mean(w, **kwargs).as_matrix())


@needs_nd
@SETTINGS
@given(shape=hnp.array_shapes(min_dims=2, max_dims=3, min_side=1, max_side=3), seed=seeds)
def test_nd_indexing_as_scipy(shape, seed):
    ours, ref = random_pair(np.random.default_rng(seed), shape)
    # SciPy indexes the first axis (a tuple is a fancy index along it); gimbal does the same
    for index in (0, -1, slice(None, None, -1), (0, 0), np.array([0, -1]), np.s_[:1], Ellipsis):
        try:
            want = ref[index]
        except (IndexError, TypeError, ValueError) as err:
            with pytest.raises(type(err)):
                ours[index]
            continue
        assert ours[index].shape == want.shape
        assert_close(ours[index].as_matrix(), want.as_matrix())

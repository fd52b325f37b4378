"""align_vectors, mean and reduce of gimbal.Rotation: SciPy's argument handling and messages
around gimbal's compiled align_vectors, mean and the private sign-keeping product."""

from __future__ import annotations

import numpy as np

from . import _gimbal


def align_vectors(a, b, weights, return_sensitivity: bool):
    """(quat, rssd, sensitivity or None) for Rotation.align_vectors, SciPy's checks first."""
    a0 = np.asarray(a, dtype=np.float64)
    b0 = np.asarray(b, dtype=np.float64)
    a2, b2 = np.atleast_2d(a0), np.atleast_2d(b0)
    if a2.shape[-1] != 3:
        raise ValueError(f"Expected input `a` to have shape (3,) or (N, 3), got {a0.shape}")
    if b2.shape[-1] != 3:
        raise ValueError(f"Expected input `b` to have shape (3,) or (N, 3), got {b0.shape}")
    if a2.shape != b2.shape:
        raise ValueError(
            "Expected inputs `a` and `b` to have same shapes"
            f", got {a0.shape} and {b0.shape} respectively."
        )
    if a2.ndim > 2:
        raise ValueError(
            "Expected inputs `a` and `b` to have shape (3,) or (N, 3), got "
            f"{a0.shape} and {b0.shape} respectively."
        )
    n = a2.shape[0]
    if weights is None:
        w = np.ones(1) if n == 1 else None  # n > 1: the compiled call's own unit weights
    else:
        w = np.asarray(weights, dtype=np.float64)
        if w.ndim != 1:
            raise ValueError(f"Expected `weights` to be 1 dimensional, got shape {w.shape}.")
        if n > 1 and w.shape[0] != n:
            raise ValueError(
                "Expected `weights` to have number of values equal to number of input "
                f"vectors, got {w.shape[0]} values and {n} vectors."
            )
        if np.any(w < 0):
            raise ValueError("`weights` may not contain negative values")
    # no weights: all 1, no infinite one, and None tells the compiled call so (no array of ones)
    n_inf = 1 if n == 1 else (0 if weights is None else int(np.sum(w == np.inf)))
    w_arg = None if weights is None else w
    if n_inf > 1:
        raise ValueError("Only one infinite weight is allowed")
    if n_inf == 1 and return_sensitivity:
        raise ValueError(
            "Cannot return sensitivity matrix with an infinite weight or one vector pair"
        )
    if n == 1:
        # One pair: SciPy returns the shortest arc b -> a (the primary-pair rule with nothing
        # left to fix the angle about a).
        if not np.all(np.isfinite(a2)) or not np.all(np.isfinite(b2)):
            raise ValueError("align_vectors: a[0] or b[0] has a NaN or infinite component")
        if np.linalg.norm(a2) == 0 or np.linalg.norm(b2) == 0:
            raise ValueError("Cannot align zero length primary vectors")
        quat = _gimbal._rot_shortest_arc(a2[0], b2[0])
        if w[0] == np.inf:
            return quat, 0.0, None
        miss = a2[0] - _gimbal.apply(quat, b2[0], check=False)
        return quat, float(np.sqrt(w[0] * np.dot(miss, miss))), None
    if n_inf == 1:
        k = int(np.argmax(w == np.inf))
        if np.linalg.norm(a2[k]) == 0 or np.linalg.norm(b2[k]) == 0:
            raise ValueError("Cannot align zero length primary vectors")
        try:
            matrix, rssd = _gimbal.align_vectors(a2, b2, w)
        except ValueError as err:
            if "parallel" not in str(err):
                raise
            # The other pairs are all parallel to the primary one, so they leave the angle
            # about it free: SciPy then returns the shortest arc, as for a single pair.
            quat = _gimbal._rot_shortest_arc(a2[k], b2[k])
            others = np.arange(n) != k
            miss = a2[others] - _gimbal.apply(quat, b2[others], check=False)
            return quat, float(np.sqrt(np.sum(w[others] * np.sum(miss * miss, axis=-1)))), None
        return _gimbal.matrix_to_quaternion(matrix, check=False), float(rssd), None
    if return_sensitivity:
        matrix, rssd, sens = _gimbal.align_vectors(a2, b2, w_arg, return_sensitivity=True)
    else:
        matrix, rssd = _gimbal.align_vectors(a2, b2, w_arg)
        sens = None
    # gimbal.align_vectors returns the matrix of its quaternion; back to the quaternion exactly
    # to rounding.
    return _gimbal.matrix_to_quaternion(matrix, check=False), float(rssd), sens


def _normalize_axis(axis, ndim: int, shape: tuple) -> tuple:
    """SciPy's checks of Rotation.mean's `axis` over the ndim batch axes."""
    all_axes = tuple(range(ndim))
    if axis is None:
        return all_axes
    if isinstance(axis, (int, np.integer)):
        axis = (int(axis),)
    if not isinstance(axis, tuple):
        raise ValueError("`axis` must be None, int, or tuple of ints.")
    if axis != () and (min(axis) < -ndim or max(axis) > ndim - 1):
        raise ValueError(f"axis {axis} is out of bounds for rotation with shape {shape}.")
    return tuple(sorted(set(x % ndim for x in axis))) if ndim else ()


def rotation_mean(quat: np.ndarray, weights, axis) -> np.ndarray:
    """The chordal mean (gimbal.mean) over the batch axes in `axis` (all for None)."""
    if quat.ndim == 1:
        quat = quat[None, :]
    if quat.shape[0] == 0:
        raise ValueError("Mean of an empty rotation set is undefined.")
    shape = quat.shape[:-1]
    axes = _normalize_axis(axis, len(shape), shape)
    if weights is not None:
        weights = np.asarray(weights, dtype=np.float64)
        if np.any(weights < 0):
            raise ValueError("`weights` must be non-negative.")
        try:
            weights = np.broadcast_to(weights, shape)
        except ValueError:
            raise ValueError(
                "Expected `weights` to be broadcastable to rotation shape, got shape "
                f"{weights.shape} for {shape} rotations."
            ) from None
    if axes == tuple(range(len(shape))):
        return _gimbal.mean(quat, weights, check=False)
    keep = tuple(i for i in range(len(shape)) if i not in axes)
    moved = np.moveaxis(quat, keep + axes, tuple(range(len(shape))))
    kept_shape = tuple(shape[i] for i in keep)
    groups = moved.reshape(kept_shape + (-1, 4)).reshape(-1, moved.size // 4 // max(1, int(np.prod(kept_shape))), 4)
    if weights is not None:
        wm = np.moveaxis(weights, keep + axes, tuple(range(len(shape)))).reshape(groups.shape[:-1])
    out = np.empty((groups.shape[0], 4))
    for g in range(groups.shape[0]):
        out[g] = _gimbal.mean(groups[g], None if weights is None else wm[g], check=False)
    return out.reshape(kept_shape + (4,))


def reduce_rotation(quat: np.ndarray, left, right):
    """Rotation.reduce: for each p, the l * p * r of largest |w| (smallest angle) over the
    rotations l of left and r of right; (quat, left indices, right indices)."""
    from ._rotation import _compose

    if left is None and right is None:
        return quat.copy(), None, None
    single = quat.ndim == 1
    p = np.atleast_2d(quat).reshape(-1, 4)
    lq = np.array([[0.0, 0, 0, 1]]) if left is None else left.reshape(-1, 4)
    rq = np.array([[0.0, 0, 0, 1]]) if right is None else right.reshape(-1, 4)
    nl, nr = lq.shape[0], rq.shape[0]
    best_l = np.empty(p.shape[0], dtype=np.intp)
    best_r = np.empty(p.shape[0], dtype=np.intp)
    chunk = max(1, 2_000_000 // max(1, nl * nr))
    for s in range(0, p.shape[0], chunk):
        lp = _compose(lq[:, None, :], p[None, s:s + chunk, :])       # (L, P, 4)
        lpr = _compose(lp[:, :, None, :], rq[None, None, :, :])     # (L, P, R, 4)
        w = np.abs(lpr[..., 3]).transpose(1, 0, 2).reshape(lp.shape[1], -1)
        k = np.argmax(w, axis=1)
        best_l[s:s + chunk] = k // nr
        best_r[s:s + chunk] = k % nr
    reduced = _compose(lq[best_l], _compose(p, rq[best_r]))
    reduced = reduced.reshape(np.atleast_2d(quat).shape)
    if single:
        reduced = reduced[0]
    return reduced, (best_l if left is not None else None), (best_r if right is not None else None)

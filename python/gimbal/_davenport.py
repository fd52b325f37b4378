"""Davenport angles (rotations about three arbitrary axes) for gimbal.Rotation.

gimbal's compiled core covers the 24 Euler conventions (the coordinate axes), which
Rotation.as_euler uses; Davenport axes (any axes with the first and second, and the second and
third, orthogonal) are not in the core, so they are computed with the general
quaternion method of Bernardes and Viollet, "Quaternion to Euler angles conversion: A direct,
general and computationally efficient method", PLoS ONE 17(11), 2022 (the method SciPy uses;
the same steps as SciPy's _rotation_xp.py, BSD-3-Clause): one compiled pass in
python/src/bind_rotation.cpp for one set of axes, these NumPy steps for axes given per rotation.
The product with the lambda rotation is gimbal's (bind_rotation.cpp).
"""

from __future__ import annotations

import math

import numpy as np

from . import _gimbal


# SciPy's test of orthogonal consecutive axes: |a_i . a_{i+1}| <= 1e-7 after normalising.
_ORTHOGONAL_TOL = 1e-7


def davenport_order(order: str) -> bool:
    """True for extrinsic; SciPy's message for anything else."""
    if order in ("e", "extrinsic"):
        return True
    if order in ("i", "intrinsic"):
        return False
    raise ValueError(
        "order should be 'e'/'extrinsic' for extrinsic sequences or 'i'/"
        f"'intrinsic' for intrinsic sequences, got {order}"
    )


def check_davenport_axes(axes: np.ndarray) -> np.ndarray:
    """Unit axes (..., k, 3); consecutive ones must be orthogonal."""
    axes = axes / np.linalg.norm(axes, axis=-1, keepdims=True)
    for i in range(axes.shape[-2] - 1):
        dots = np.einsum("...i,...i->...", axes[..., i, :], axes[..., i + 1, :])
        if np.any(np.abs(dots) > _ORTHOGONAL_TOL):
            raise ValueError("Consecutive axes must be orthogonal.")
    return axes


def _unit_axes(axes: np.ndarray):
    """The rows of a (3, 3) array divided by their lengths, as Python floats (cheaper than
    NumPy's calls for three vectors); None if one is zero or not finite (the NumPy path then
    gives SciPy's behaviour)."""
    out = []
    for v in axes.tolist():
        n = math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])
        if not 0 < n < math.inf:
            return None
        out.append([v[0] / n, v[1] / n, v[2] / n])
    return out


def _dot(a, b) -> float:
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def _compose(p, q):
    from ._rotation import _compose

    return _compose(p, q)


def as_davenport(quat: np.ndarray, axes: np.ndarray, order: str, degrees: bool) -> np.ndarray:
    """Angles (..., 3) about `axes` (3, 3) (or (..., 3, 3)) of the unit quaternions quat."""
    extrinsic = davenport_order(order)
    if axes.ndim < 2 or axes.shape[-2] != 3:
        raise ValueError(f"Expected 3 axes, got {axes.shape}.")
    if axes.shape[-1] != 3:
        raise ValueError("Axes must be vectors of length 3.")
    try:
        np.broadcast_shapes(axes.shape[:-2], quat.shape[:-1])
    except ValueError:
        raise ValueError(
            f"Expected `axes` to match number of rotations, got {axes.shape} axes "
            f"and {quat.shape} rotations."
        ) from None
    if axes.shape == (3, 3):  # one set of axes for all: one compiled pass (bind_rotation.cpp)
        unit = _unit_axes(axes)
        if unit is not None:
            if _dot(unit[0], unit[1]) >= _ORTHOGONAL_TOL or _dot(unit[1], unit[2]) >= _ORTHOGONAL_TOL:
                raise ValueError("Consecutive axes must be orthogonal.")
            angles = _gimbal._rot_as_davenport(quat.reshape(-1, 4), np.array(unit), extrinsic,
                                               bool(degrees))
            return angles.reshape(quat.shape[:-1] + (3,))
    axes = axes / np.linalg.norm(axes, axis=-1, keepdims=True)
    d01 = np.einsum("...i,...i->...", axes[..., 0, :], axes[..., 1, :])
    d12 = np.einsum("...i,...i->...", axes[..., 1, :], axes[..., 2, :])
    if np.any(d01 >= _ORTHOGONAL_TOL) or np.any(d12 >= _ORTHOGONAL_TOL):
        raise ValueError("Consecutive axes must be orthogonal.")
    n1, n2, n3 = axes[..., 0, :], axes[..., 1, :], axes[..., 2, :]
    # The method is written for extrinsic sequences; an intrinsic one is the extrinsic one of
    # the reversed axes.
    if not extrinsic:
        n1, n3 = n3, n1
    n_cross = np.cross(n1, n2)
    lamb = np.arctan2(np.einsum("...i,...i->...", n3, n_cross), np.einsum("...i,...i->...", n3, n1))
    # The other solution set when lambda < 0, to match as_euler's ranges.
    flip = lamb < 0
    n2 = np.where(flip[..., None], -n2, n2)
    lamb = np.where(flip, -lamb, lamb)
    n_cross = np.where(flip[..., None], -n_cross, n_cross)
    quat_lamb = np.concatenate([np.sin(lamb / 2)[..., None] * n2, np.cos(lamb / 2)[..., None]], axis=-1)
    q_trans = _compose(quat_lamb, quat)
    a = q_trans[..., 3]
    b = np.einsum("...i,...i->...", q_trans[..., :3], n1)
    c = np.einsum("...i,...i->...", q_trans[..., :3], n2)
    d = np.einsum("...i,...i->...", q_trans[..., :3], n_cross)
    angles = _angles(extrinsic, lamb, a, b, c, d)
    angles[..., 1] = np.where(flip, -angles[..., 1], angles[..., 1])
    return np.rad2deg(angles) if degrees else angles


def _angles(extrinsic: bool, lamb, a, b, c, d) -> np.ndarray:
    """Bernardes and Viollet's step 2 to 4 (not symmetric: Davenport's general case). At a
    singular middle angle (within 1e-7 rad of 0 or pi, SciPy's threshold) the third angle is 0
    and the first carries the determined combination; no warning (gimbal's rule)."""
    eps = 1e-7
    half_sum = np.arctan2(b, a)
    half_diff = np.arctan2(d, c)
    angles = np.zeros(np.shape(a) + (3,))
    angles[..., 1] = 2 * np.arctan2(np.hypot(c, d), np.hypot(a, b))
    first, third = (0, 2) if extrinsic else (2, 0)
    case1 = np.abs(angles[..., 1]) <= eps
    case2 = np.abs(angles[..., 1] - np.pi) <= eps
    case0 = ~(case1 | case2)
    angles[..., 0] = np.where(case1, 2 * half_sum, 2 * half_diff * (-1 if extrinsic else 1))
    angles[..., first] = np.where(case0, half_sum - half_diff, angles[..., first])
    angles[..., third] = np.where(case0, half_sum + half_diff, angles[..., third])
    angles[..., 1] = angles[..., 1] - lamb
    return (angles + np.pi) % (2 * np.pi) - np.pi

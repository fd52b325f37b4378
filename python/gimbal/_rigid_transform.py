"""gimbal.RigidTransform: SciPy's ``scipy.spatial.transform.RigidTransform`` API on gimbal's
compiled pose functions (docs/poses.md).

``from gimbal import RigidTransform`` in place of SciPy's runs SciPy code unchanged. The object
stores 4x4 row-major matrices ``[R t; 0 0 0 1]`` of shape ``tf.shape + (4, 4)`` (``()`` for a
single transform), as SciPy does; composition, inversion, application, exponential coordinates
and dual quaternions are one call each of gimbal.pose_compose, pose_inverse, pose_apply,
pose_to_exp_coords / exp_coords_to_pose and pose_to_dual_quaternion / dual_quaternion_to_pose
(the same compiled code as the functions), the rotations gimbal.Rotation. Differences from
SciPy: docs/python.md, "Switching from SciPy".
"""

from __future__ import annotations

import math
from types import GenericAlias

import numpy as np

from . import _gimbal
from ._rotation import _STREAMED_COPY_BYTES, Rotation, _copy


_IDENTITY_QUAT = np.array([0.0, 0.0, 0.0, 1.0])


def _as_float(x) -> np.ndarray:
    return np.asarray(x, dtype=np.float64)


def _broadcastable(a: tuple, b: tuple) -> bool:
    try:
        np.broadcast_shapes(a, b)
    except ValueError:
        return False
    return True


def _make(translation: np.ndarray, rotation_matrix: np.ndarray) -> np.ndarray:
    """[R t; 0 0 0 1] for broadcast batch shapes of t (..., 3) and R (..., 3, 3)."""
    shape = np.broadcast_shapes(translation.shape[:-1], rotation_matrix.shape[:-2])
    m = np.zeros(shape + (4, 4))
    m[..., :3, :3] = rotation_matrix
    m[..., :3, 3] = translation
    m[..., 3, 3] = 1.0
    return m


class RigidTransform:
    """RigidTransform(matrix, normalize=True, copy=True)

    Rigid transforms (rotation and translation), SciPy's ``RigidTransform`` API (``help(scipy.
    spatial.transform.RigidTransform)`` describes every method): x_parent = R x_child + t.
    Construct with the ``from_*`` methods, ``identity`` or ``concatenate``.
    """

    __class_getitem__ = classmethod(GenericAlias)

    def __init__(self, matrix, normalize: bool = True, copy: bool = True):
        matrix = _as_float(matrix)
        if matrix.ndim < 2 or matrix.shape[-2:] != (4, 4):
            raise ValueError(f"Expected `matrix` to have shape (..., 4, 4), got {matrix.shape}.")
        if normalize or copy:
            matrix = matrix.copy()
        last_ok = np.all(matrix[..., 3, :] == np.array([0.0, 0.0, 0.0, 1.0]), axis=-1)
        if not np.all(last_ok):
            idx = () if last_ok.ndim == 0 else tuple(int(i[0]) for i in np.nonzero(~last_ok))
            raise ValueError(
                f"Expected last row of transformation matrix {idx} to be exactly [0, 0, 0, 1], "
                f"got {matrix[idx + (3, Ellipsis)]}"
            )
        if normalize:
            # SciPy orthonormalises the block (quaternion round trip); gimbal's Rotation does
            # the same with its nearest-rotation policy.
            matrix[..., :3, :3] = Rotation.from_matrix(matrix[..., :3, :3]).as_matrix()
        self._matrix = matrix

    @classmethod
    def _from_raw_matrix(cls, matrix: np.ndarray) -> "RigidTransform":
        """Wraps rigid transforms without a copy or a check (gimbal's outputs)."""
        tf = cls.__new__(cls)
        tf._matrix = matrix
        return tf

    def __repr__(self) -> str:
        m = f"{self.as_matrix()!r}".splitlines()
        m[1:] = [" " * 27 + line for line in m[1:]]
        return "RigidTransform.from_matrix(" + "\n".join(m) + ")"

    # ------------------------------------------------------------------------------------------
    # Constructors

    @staticmethod
    def from_matrix(matrix) -> "RigidTransform":
        """4x4 matrices (..., 4, 4): bottom row exactly 0 0 0 1, the block orthonormalised."""
        return RigidTransform(matrix, normalize=True, copy=True)

    @staticmethod
    def from_rotation(rotation: Rotation) -> "RigidTransform":
        if not isinstance(rotation, Rotation):
            raise TypeError(
                f"Expected `rotation` to be a `Rotation` instance, got {type(rotation)}."
            )
        quat = rotation._quat
        # one compiled pass writing [R(q) 0; 0 0 0 1] (bind_rotation.cpp)
        m = _gimbal._rt_from_quat(quat.reshape(-1, 4))
        return RigidTransform._from_raw_matrix(m.reshape(quat.shape[:-1] + (4, 4)))

    @staticmethod
    def from_translation(translation) -> "RigidTransform":
        t = _as_float(translation)
        if t.ndim == 0 or t.shape[-1] != 3:
            raise ValueError(
                f"Expected `translation` to have shape (..., 3), got {t.shape}."
            )
        # no rotation to convert: one compiled pass writes [I t; 0 0 0 1] (bind_rotation.cpp)
        m = _gimbal._rt_from_translation(t.reshape(-1, 3))
        return RigidTransform._from_raw_matrix(m.reshape(t.shape[:-1] + (4, 4)))

    @staticmethod
    def from_components(translation, rotation: Rotation) -> "RigidTransform":
        """[R t; 0 0 0 1] (SciPy's from_translation(t) * from_rotation(r), the same numbers),
        in one call of gimbal.pose_from_components."""
        t = _as_float(translation)
        if (isinstance(rotation, Rotation) and t.ndim and t.shape[-1] == 3
                and _broadcastable(t.shape[:-1], rotation._quat.shape[:-1])):
            return RigidTransform._from_raw_matrix(
                _gimbal.pose_from_components(t, rotation._quat, check=False))
        # SciPy's checks and messages
        return RigidTransform.from_translation(translation) * RigidTransform.from_rotation(rotation)

    @staticmethod
    def from_exp_coords(exp_coords) -> "RigidTransform":
        """Exponential coordinates (..., 6): rotation vector first (gimbal's (omega, v))."""
        x = _as_float(exp_coords)
        if x.ndim == 0 or x.shape[-1] != 6:
            raise ValueError(f"Expected `exp_coords` to have shape (..., 6), got {x.shape}.")
        return RigidTransform._from_raw_matrix(_gimbal.exp_coords_to_pose(x))

    @staticmethod
    def from_dual_quat(dual_quat, *, scalar_first: bool = False) -> "RigidTransform":
        """Dual quaternions (..., 8), real part then dual part, normalised as SciPy does."""
        d = _as_float(dual_quat)
        if d.ndim == 0 or d.shape[-1] != 8:
            raise ValueError(f"Expected `dual_quat` to have shape (..., 8), got {d.shape}.")
        # SciPy's normalisation: a zero real part is the identity rotation; otherwise both parts
        # are divided by |q_r| and the dual part projected orthogonal to the real part, which
        # dual_quaternion_to_pose(orthonormalize=True) does.
        real = d[..., :4]
        zero = np.all(real == 0, axis=-1)
        if np.any(zero):
            d = d.copy()
            d[zero, :4] = [1.0, 0.0, 0.0, 0.0] if scalar_first else [0.0, 0.0, 0.0, 1.0]
        m = _gimbal.dual_quaternion_to_pose(d, scalar_first=scalar_first, orthonormalize=True)
        return RigidTransform._from_raw_matrix(m)

    @staticmethod
    def identity(num: int | None = None, *, shape=None) -> "RigidTransform":
        if num is not None and shape is not None:
            raise ValueError("Only one of `num` and `shape` can be specified.")
        if num is None and shape is None:
            shape = ()
        elif num is not None:
            shape = (num,)
        elif isinstance(shape, (int, np.integer)):
            shape = (int(shape),)
        elif not isinstance(shape, tuple):
            raise ValueError("`shape` must be an int or a tuple of ints or None.")
        shape = tuple(shape)
        count = math.prod(shape)
        if count < 0 or any(k < 0 for k in shape):
            raise ValueError(f"negative dimensions are not allowed: shape {shape}")
        return RigidTransform._from_raw_matrix(_gimbal._rt_identity(count).reshape(shape + (4, 4)))

    @staticmethod
    def concatenate(transforms) -> "RigidTransform":
        if isinstance(transforms, RigidTransform):
            return RigidTransform._from_raw_matrix(transforms.as_matrix())
        if not all(isinstance(x, RigidTransform) for x in transforms):
            raise TypeError("input must contain RigidTransform objects only")
        m = np.concatenate([x._matrix[None] if x._matrix.ndim == 2 else x._matrix
                            for x in transforms])
        return RigidTransform._from_raw_matrix(m)

    # ------------------------------------------------------------------------------------------
    # Accessors

    def as_matrix(self) -> np.ndarray:
        return _copy(self._matrix)

    def as_components(self):
        return self.translation, self.rotation

    def as_exp_coords(self) -> np.ndarray:
        return _gimbal.pose_to_exp_coords(self._matrix, check=False)

    def as_dual_quat(self, *, scalar_first: bool = False) -> np.ndarray:
        return _gimbal.pose_to_dual_quaternion(self._matrix, scalar_first=scalar_first,
                                               check=False)

    @property
    def rotation(self) -> Rotation:
        return Rotation.from_matrix(self._matrix[..., :3, :3], assume_valid=True)

    @property
    def translation(self) -> np.ndarray:
        m = self._matrix
        if m.nbytes < _STREAMED_COPY_BYTES:
            return m[..., :3, 3].copy()
        # one compiled gather into the output buffer cache (no fresh pages to fault in)
        return _gimbal._rt_translation(m.reshape(-1, 4, 4)).reshape(m.shape[:-2] + (3,))

    @property
    def single(self) -> bool:
        return self._matrix.ndim == 2

    @property
    def shape(self) -> tuple:
        return self._matrix.shape[:-2]

    def __len__(self) -> int:
        if self.single:
            raise TypeError("Single transform has no len")
        return self._matrix.shape[0]

    def __bool__(self) -> bool:
        return True

    def __iter__(self):
        if self.single:
            raise TypeError("Single transform is not iterable.")
        for i in range(self._matrix.shape[0]):
            yield RigidTransform._from_raw_matrix(self._matrix[i, ...])

    def __getitem__(self, indexer) -> "RigidTransform":
        if self.single:
            raise TypeError("Single transform is not subscriptable.")
        if isinstance(indexer, np.ndarray) and indexer.dtype == bool:
            return RigidTransform._from_raw_matrix(self._matrix[indexer])
        if isinstance(indexer, np.ndarray) and np.issubdtype(indexer.dtype, np.integer):
            if self._matrix.shape[0] == 0:
                raise IndexError("cannot take from an empty array")
            return RigidTransform._from_raw_matrix(np.take(self._matrix, indexer, axis=0))
        m = self._matrix[indexer, ...]
        if m.base is None or not np.may_share_memory(m, self._matrix):  # a copy already
            return RigidTransform._from_raw_matrix(m)
        # A basic index: a read-only view instead of SciPy's copy, with copy on write on both
        # sides (as gimbal.Rotation): the same numbers and semantics at no cost.
        m.flags.writeable = False
        self._views_out = True
        return RigidTransform._from_raw_matrix(m)

    def __setitem__(self, indexer, value: "RigidTransform"):
        if self.single:
            raise TypeError("Single transform is not subscriptable.")
        if not isinstance(value, RigidTransform):
            raise TypeError("value must be a RigidTransform object")
        if not self._matrix.flags.writeable or getattr(self, "_views_out", False):
            self._matrix = self._matrix.copy()
            self._views_out = False
        if indexer is Ellipsis or (isinstance(indexer, np.ndarray) and indexer.dtype == bool):
            self._matrix[indexer] = value._matrix
        else:
            self._matrix[indexer, ...] = value._matrix

    def __reduce__(self):
        return (self.__class__.from_matrix, (self._matrix,))

    # ------------------------------------------------------------------------------------------
    # Operations

    def __mul__(self, other):
        """self * other: other applied first (a_from_c = a_from_b * b_from_c)."""
        if isinstance(other, Rotation):
            other = RigidTransform.from_rotation(other)
        elif not isinstance(other, RigidTransform):
            return NotImplemented
        a, b = self._matrix, other._matrix
        if not _broadcastable(a.shape, b.shape):
            raise ValueError(
                f"Cannot broadcast {a.shape[:-2]} transforms in first to {b.shape[:-2]} "
                "transforms in second object."
            )
        return RigidTransform._from_raw_matrix(_gimbal.pose_compose(a, b, check=False))

    def __rmul__(self, other):
        if isinstance(other, Rotation):
            return RigidTransform.from_rotation(other) * self
        return NotImplemented

    def __pow__(self, n) -> "RigidTransform":
        """The transform applied n times (real n: n times its exponential coordinates)."""
        if isinstance(n, np.ndarray):
            if n.shape == (1,):
                n = n[0]
            elif n.ndim != 0:
                raise ValueError("Array exponent must be a scalar")
        if n == 0:
            return RigidTransform.identity(shape=self.shape)
        if n == -1:
            return self.inv()
        if n == 1:
            return RigidTransform._from_raw_matrix(self._matrix.copy())
        return RigidTransform._from_raw_matrix(_gimbal.exp_coords_to_pose(self.as_exp_coords() * n))

    def change_frame(self, from_frame: str, to_frame: str) -> "RigidTransform":
        """gimbal's extra (not in SciPy): the same physical poses written for other named
        frames, R' = C_w R C_b^T, t' = C_w t (``gimbal.change_frame``; docs/frames.md)."""
        m = _gimbal.change_frame(self._matrix, from_frame, to_frame, rep="pose", check=False)
        return RigidTransform._from_raw_matrix(m)

    def inv(self) -> "RigidTransform":
        return RigidTransform._from_raw_matrix(_gimbal.pose_inverse(self._matrix, check=False))

    def apply(self, vector, inverse: bool = False) -> np.ndarray:
        """R v + t for vectors (..., 3) (the inverse transform with inverse=True)."""
        v = _as_float(vector)
        if v.ndim == 0 or v.shape[-1] != 3:
            raise ValueError(f"Expected vector to have shape (..., 3), got {v.shape}.")
        m = self._matrix
        if not _broadcastable(m.shape[:-2], v.shape[:-1]):
            raise ValueError("operands could not be broadcast together")
        out = _gimbal.pose_apply(m, v, inverse=inverse, check=False)
        if not (self.single and v.ndim == 1) and out.ndim == 1:
            out = out[None, :]
        return out

    def mean(self, weights=None, axis=None) -> "RigidTransform":
        """The mean rotation (gimbal.Rotation.mean, the chordal L2 mean) and the (weighted)
        mean translation, over `axis` (all axes by default)."""
        if self._matrix.ndim > 2 and self._matrix.shape[0] == 0:
            raise ValueError("Mean of an empty rotation set is undefined.")
        nb = self._matrix.ndim - 2
        if weights is not None:
            w = _as_float(weights)
            if np.any(w < 0):
                raise ValueError("`weights` must be non-negative.")
            if w.shape != self.shape:
                raise ValueError(f"Expected `weights` to match transform shape, got shape "
                                 f"{w.shape} for {self.shape} transformations.")
        if nb == 0:  # one transform: its own mean
            return RigidTransform._from_raw_matrix(self._matrix.copy())
        axes = tuple(range(nb)) if axis is None else ((axis,) if isinstance(axis, int) else axis)
        if not isinstance(axes, tuple):
            raise ValueError("`axis` must be None, int, or tuple of ints.")
        if axes and (min(axes) < -nb or max(axes) > nb - 1):
            raise ValueError(f"axis {axes} is out of bounds for transform with shape "
                             f"{self.shape}.")
        axes = tuple(sorted(set(a % nb for a in axes))) if nb else ()
        t = self._matrix[..., :3, 3]
        if axes == tuple(range(nb)):
            # over every axis: gimbal.pose_mean, one pass over the 4x4 matrices (the chordal
            # mean of the rotation blocks, Rotation.mean's, and the mean translation)
            return RigidTransform._from_raw_matrix(
                _gimbal.pose_mean(self._matrix, None if weights is None else w.reshape(-1),
                                  check=False))
        if weights is None:
            r_mean = self.rotation.mean(axis=axes)
            t_mean = np.mean(t, axis=axes) if axes else t
        else:
            r_mean = self.rotation.mean(weights=w, axis=axes)
            t_mean = np.sum(t * w[..., None], axis=axes) / np.sum(w[..., None], axis=axes)
        return RigidTransform._from_raw_matrix(_make(t_mean, r_mean.as_matrix()))

"""gimbal.Rotation: SciPy's ``scipy.spatial.transform.Rotation`` API on gimbal's compiled functions.

``from gimbal import Rotation`` in place of ``from scipy.spatial.transform import Rotation`` runs
SciPy code unchanged (SciPy 1.18's public API, N-d shapes and broadcasting as SciPy >= 1.17).
The object stores unit quaternions (x, y, z, w) as SciPy does; every conversion, product and
application is one call of the module's compiled functions (gimbal.euler_to_quaternion,
quaternion_to_euler, matrix_to_quaternion, quaternion_to_matrix, rotvec_to_quaternion,
quaternion_to_rotvec, apply, geodesic_distance, mean, align_vectors, and the private helpers
of python/src/bind_rotation.cpp that keep SciPy's quaternion sign). Where SciPy and gimbal
differ (gimbal lock, NaN input, quaternion signs of some constructors, ...) docs/python.md,
"Switching from SciPy", lists each difference.
"""

from __future__ import annotations

import math
import re
from types import GenericAlias

import numpy as np

from . import _gimbal

_IDENTITY = np.array([0.0, 0.0, 0.0, 1.0])
_FROM_SCALAR_FIRST = np.array([1, 2, 3, 0])
# SciPy's from_matrix treats a matrix within 1e-12 of orthogonal as a rotation and replaces any
# other (det > 0) by its nearest rotation (SVD); gimbal's policy with this tol and
# orthonormalize=True does the same (nearest_rotation is the Frobenius-nearest, SVD's answer).
_FROM_MATRIX_TOL = 1e-12
# From this size (the batch engine's kStreamingBytes) the stored arrays are copied through the
# batch copy (two prefetched streams, non-temporal stores, into the output buffer cache): 0.6x
# the time of NumPy's copy there; below it NumPy's copy, which costs less to call.
_STREAMED_COPY_BYTES = 4 << 20


def _copy(a: np.ndarray) -> np.ndarray:
    """A C-contiguous copy of a float64 array whose last axes hold a multiple of 4 numbers (the
    stored quaternions, (..., 4); the stored poses, (..., 4, 4)). A strided view (a slice's
    copy-on-write storage) goes through NumPy's copy, which gathers it in one pass."""
    if a.nbytes < _STREAMED_COPY_BYTES or not a.flags.c_contiguous:
        return a.copy()
    return _gimbal._copy_rows4(a.reshape(-1, 4)).reshape(a.shape)


def _as_float(x) -> np.ndarray:
    """SciPy's promotion for NumPy input: float64 always (ints, lists, float32 included)."""
    return np.asarray(x, dtype=np.float64)


def _rows(q: np.ndarray) -> np.ndarray:
    """q (..., 4) as C-contiguous float64 (N, 4) rows (a view when it already is)."""
    return np.ascontiguousarray(q, dtype=np.float64).reshape(-1, 4)


_VALID_SEQS: dict = {}  # (seq, max_axes, exact) -> intrinsic, for sequences already checked


def _check_seq(seq: str, max_axes: int, exact: bool) -> bool:
    """SciPy's validation of an Euler sequence and its messages; returns True for intrinsic."""
    known = _VALID_SEQS.get((seq, max_axes, exact)) if isinstance(seq, str) else None
    if known is not None:
        return known
    if not isinstance(seq, str):
        raise ValueError(f"Expected `seq` to be a string, got {type(seq).__name__}")
    num_axes = len(seq)
    if exact and num_axes != 3:
        raise ValueError(f"Expected 3 axes, got {seq}.")
    if num_axes < 1 or num_axes > max_axes:
        raise ValueError(
            "Expected axis specification to be a non-empty "
            f"string of up to 3 characters, got {seq}"
        )
    intrinsic = re.match(r"^[XYZ]{1,3}$", seq) is not None
    extrinsic = re.match(r"^[xyz]{1,3}$", seq) is not None
    if not (intrinsic or extrinsic):
        raise ValueError(
            "Expected axes from `seq` to be from ['x', 'y', "
            f"'z'] or ['X', 'Y', 'Z'], got {seq}"
        )
    if any(seq[i] == seq[i + 1] for i in range(num_axes - 1)):
        raise ValueError(f"Expected consecutive axes to be different, got {seq}")
    _VALID_SEQS[(seq, max_axes, exact)] = intrinsic
    return intrinsic


def _padded_seq(seq: str) -> str:
    """A 3-axis sequence that starts with `seq` (1 or 2 axes): the extra angles are 0, so the
    rotation is the same and gimbal's three-angle conversion applies."""
    out = seq
    letters = "XYZ" if seq.isupper() else "xyz"
    while len(out) < 3:
        out += next(c for c in letters if c != out[-1])
    return out


def _broadcast_rows(q: np.ndarray, shape: tuple) -> np.ndarray:
    """q (..., 4) as rows for a result of batch shape `shape`: its own rows when it has that
    shape, one row when it has one element, else a broadcast copy."""
    if q.shape[:-1] == shape or q.size == 4:
        return _rows(q)
    return _rows(np.broadcast_to(q, shape + (4,)))


def _compose(p: np.ndarray, q: np.ndarray) -> np.ndarray:
    """Normalised Hamilton products p * q (..., 4), batch shapes broadcast, SciPy's sign."""
    shape = np.broadcast_shapes(p.shape[:-1], q.shape[:-1])
    out = _gimbal._rot_compose(_broadcast_rows(p, shape), _broadcast_rows(q, shape))
    return out.reshape(shape + (4,))


def _check_shape_arg(num, shape):
    if num is not None and shape is not None:
        raise ValueError("Only one of `num` or `shape` can be specified.")
    if shape is None:
        return () if num is None else (int(num),)
    if isinstance(shape, (int, np.integer)):
        return (int(shape),)
    if isinstance(shape, tuple) and all(isinstance(s, (int, np.integer)) for s in shape):
        return tuple(int(s) for s in shape)
    raise ValueError("`shape` must be an int or a tuple of ints.")


class Rotation:
    """Rotation(quat, normalize=True, copy=True, scalar_first=False)

    Rotations in 3 dimensions, SciPy's ``Rotation`` API (``help(scipy.spatial.transform.
    Rotation)`` describes every method). Construct with the ``from_*`` methods, ``identity``,
    ``random``, ``align_vectors``, ``concatenate`` or ``create_group``; never through
    ``Rotation(quat)`` unless the quaternions are yours (they are normalised, as in SciPy).

    Stored as unit quaternions (x, y, z, w) of shape ``r.shape + (4,)``; ``r.shape == ()`` for
    a single rotation. Differences from SciPy: docs/python.md, "Switching from SciPy".
    """

    __class_getitem__ = classmethod(GenericAlias)

    def __init__(self, quat, normalize: bool = True, copy: bool = True, scalar_first: bool = False):
        quat = np.asarray(quat, dtype=np.float64)
        shape = quat.shape
        if not shape or shape[-1] != 4:
            raise ValueError(f"Expected `quat` to have shape (..., 4), got {shape}.")
        if normalize:
            # One compiled pass: (w first or last) in, unit x, y, z, w out, a new array.
            quat = _gimbal._rot_normalize(quat.reshape(-1, 4), scalar_first).reshape(shape)
        elif scalar_first:
            quat = quat[..., _FROM_SCALAR_FIRST]  # a copy
        elif copy:
            quat = quat.copy()
        self._quat = quat
        self._views_out = False

    @classmethod
    def _from_raw_quat(cls, quat: np.ndarray) -> "Rotation":
        """Wraps unit quaternions without a copy or a check (gimbal's outputs)."""
        rot = cls.__new__(cls)
        rot._quat = quat
        rot._views_out = False
        return rot

    # ------------------------------------------------------------------------------------------
    # Constructors

    @staticmethod
    def from_quat(quat, *, scalar_first: bool = False) -> "Rotation":
        """Quaternions (..., 4), x, y, z, w (w, x, y, z with scalar_first=True), normalised."""
        return Rotation(quat, normalize=True, scalar_first=scalar_first)

    @staticmethod
    def from_matrix(matrix, *, assume_valid: bool = False) -> "Rotation":
        """Rotation matrices (..., 3, 3); a matrix that is not orthogonal to 1e-12 is replaced
        by its nearest rotation (as SciPy); det <= 0 raises ValueError."""
        matrix = _as_float(matrix)
        if matrix.ndim < 2 or matrix.shape[-2:] != (3, 3):
            raise ValueError(
                f"Expected `matrix` to have shape (3, 3), or (..., 3, 3), got {matrix.shape}"
            )
        if assume_valid:
            return Rotation._from_raw_quat(_gimbal.matrix_to_quaternion(matrix, check=False))
        try:
            quat = _gimbal.matrix_to_quaternion(matrix, tol=_FROM_MATRIX_TOL, orthonormalize=True)
        except ValueError as err:
            if "det" in str(err):
                raise ValueError(
                    "Non-positive determinant (left-handed or null coordinate frame) in "
                    f"rotation matrix: {err}"
                ) from None
            raise
        return Rotation._from_raw_quat(quat)

    @staticmethod
    def from_rotvec(rotvec, degrees: bool = False) -> "Rotation":
        """Rotation vectors (..., 3), axis times angle (radians, or degrees)."""
        rotvec = _as_float(rotvec)
        if rotvec.ndim == 0 or rotvec.shape[-1] != 3:
            raise ValueError(
                f"Expected `rot_vec` to have shape (3,) or (..., 3), got {rotvec.shape}"
            )
        return Rotation._from_raw_quat(_gimbal.rotvec_to_quaternion(rotvec, degrees))

    @staticmethod
    def from_euler(seq: str, angles, degrees: bool = False) -> "Rotation":
        """Euler angles (..., len(seq)) in SciPy's spelling: upper case intrinsic, lower case
        extrinsic, 1 to 3 axes (a scalar angle for one axis gives a single rotation)."""
        _check_seq(seq, 3, exact=False)
        angles = _as_float(angles)
        num_axes = len(seq)
        if num_axes == 1 and angles.ndim == 0:
            angles = angles.reshape(1)
        if angles.ndim == 0 or angles.shape[-1] != num_axes:
            raise ValueError(
                "Expected last dimension of `angles` to match number of sequence axes "
                f"specified, got {angles.shape[-1] if angles.ndim else angles.shape}."
            )
        if num_axes < 3:
            pad = np.zeros(angles.shape[:-1] + (3 - num_axes,))
            angles = np.concatenate([angles, pad], axis=-1)
            seq = _padded_seq(seq)
        return Rotation._from_raw_quat(_gimbal.euler_to_quaternion(angles, seq, degrees))

    @staticmethod
    def from_davenport(axes, order: str, angles, degrees: bool = False) -> "Rotation":
        """Rotations about up to 3 given axes (consecutive ones orthogonal), in `order`
        'e'/'extrinsic' or 'i'/'intrinsic'; each step is gimbal's axis-angle quaternion."""
        from ._davenport import check_davenport_axes, davenport_order

        extrinsic = davenport_order(order)
        axes = _as_float(axes)
        angles = _as_float(angles)
        if axes.shape[-1] != 3:
            raise ValueError("Axes must be vectors of length 3.")
        axes = np.atleast_2d(axes)
        angles = np.atleast_1d(angles)
        num_axes = axes.shape[-2]
        if num_axes < 1 or num_axes > 3:
            raise ValueError(f"Expected up to 3 axes, got {num_axes}")
        axes = check_davenport_axes(axes)
        if angles.shape[-1] != num_axes:
            raise ValueError(
                f"Expected `angles` to match number of axes, got {angles.shape} angles "
                f"and {axes.shape} axes."
            )
        try:
            np.broadcast_shapes(axes.shape[:-1], angles.shape)
        except ValueError:
            raise ValueError(
                f"Expected `angles` to match number of axes, got {angles.shape} angles "
                f"and {axes.shape} axes."
            ) from None
        if axes.ndim == 2:  # one set of axes for all: one compiled pass
            quat = _gimbal._rot_from_davenport(axes, angles.reshape(-1, num_axes), extrinsic,
                                               bool(degrees))
            return Rotation._from_raw_quat(quat.reshape(angles.shape[:-1] + (4,)))
        quat = np.broadcast_to(_IDENTITY, angles.shape[:-1] + (4,))
        for i in range(num_axes):
            qi = _gimbal.axis_angle_to_quaternion(axes[..., i, :], angles[..., i], degrees)
            quat = _compose(qi, quat) if extrinsic else _compose(quat, qi)
        return Rotation._from_raw_quat(np.array(quat))

    @staticmethod
    def from_mrp(mrp) -> "Rotation":
        """Modified Rodrigues parameters (..., 3): the axis times tan(angle / 4)."""
        mrp = _as_float(mrp)
        if mrp.ndim == 0 or mrp.shape[-1] != 3:
            raise ValueError(f"Expected `mrp` to have shape (3,) or (..., 3), got {mrp.shape}")
        # q = (2 p, 1 - |p|^2) / (1 + |p|^2) (Shuster, "A survey of attitude representations",
        # eq. 253), one compiled pass (python/src/bind_rotation.cpp).
        quat = _gimbal._rot_from_mrp(mrp.reshape(-1, 3))
        return Rotation._from_raw_quat(quat.reshape(mrp.shape[:-1] + (4,)))

    @staticmethod
    def identity(num: int | None = None, *, shape=None) -> "Rotation":
        """The identity: one (num=None, shape=None), num of them, or an array of `shape`."""
        shape = _check_shape_arg(num, shape)
        # np.tile writes the rows in one pass (at the speed of np.full, measured)
        return Rotation._from_raw_quat(np.tile(_IDENTITY, shape + (1,)))

    @staticmethod
    def random(num: int | None = None, rng=None, *, shape=None, random_state=None) -> "Rotation":
        """Uniformly distributed rotations: normalised Gaussian 4-vectors drawn from `rng`
        (a seed or a numpy Generator; `random_state`, SciPy's older name, too), the same
        draws as SciPy for the same generator."""
        shape = _check_shape_arg(num, shape)
        if random_state is not None:
            if rng is not None:
                raise TypeError("random() got both `rng` and `random_state`; pass only `rng`")
            gen = random_state
            if gen is None or isinstance(gen, (int, np.integer)):
                gen = np.random.RandomState(gen)
        elif isinstance(rng, (np.random.Generator, np.random.RandomState)):
            gen = rng
        else:
            gen = np.random.default_rng(rng)
        sample = gen.normal(size=shape + (4,))
        return Rotation(sample, normalize=True, copy=False)

    @staticmethod
    def align_vectors(a, b, weights=None, return_sensitivity: bool = False):
        """The rotation that best maps vectors b onto a (Wahba's problem; gimbal.align_vectors,
        Davenport's q-method): (rotation, rssd) or (rotation, rssd, sensitivity)."""
        from ._align import align_vectors

        quat, rssd, sens = align_vectors(a, b, weights, return_sensitivity)
        rot = Rotation._from_raw_quat(quat)
        return (rot, rssd, sens) if return_sensitivity else (rot, rssd)

    @staticmethod
    def concatenate(rotations) -> "Rotation":
        """One Rotation of all rotations in `rotations` (along the first axis)."""
        if isinstance(rotations, Rotation):
            return Rotation(rotations.as_quat(), normalize=False, copy=True)
        rotations = list(rotations)
        if not all(isinstance(x, Rotation) for x in rotations):
            raise TypeError("input must contain Rotation objects only")
        quats = np.concatenate([np.atleast_2d(x._quat) for x in rotations])
        return Rotation._from_raw_quat(quats)

    @classmethod
    def create_group(cls, group: str, axis: str = "Z") -> "Rotation":
        """The rotation group `group`: 'I', 'O', 'T' (icosahedral, octahedral, tetrahedral),
        'Dn', 'Cn' (dihedral, cyclic of order n about `axis`)."""
        from ._rotation_groups import create_group

        return cls._from_raw_quat(create_group(group, axis))

    # ------------------------------------------------------------------------------------------
    # Accessors

    def as_quat(self, canonical: bool = False, *, scalar_first: bool = False) -> np.ndarray:
        """The quaternions (..., 4), x, y, z, w (w first with scalar_first=True); canonical=True
        chooses w >= 0 (at w == 0 the first non-zero component positive), as SciPy."""
        quat = self._quat
        if not (canonical or scalar_first):
            return _copy(quat)
        # the sign and the order in one compiled pass
        return _gimbal._rot_as_quat(quat.reshape(-1, 4), bool(canonical),
                                    bool(scalar_first)).reshape(quat.shape)

    def as_matrix(self) -> np.ndarray:
        """The rotation matrices (..., 3, 3), acting on column vectors."""
        return _gimbal.quaternion_to_matrix(self._quat, check=False)

    def as_rotvec(self, degrees: bool = False) -> np.ndarray:
        """Rotation vectors (..., 3), norm (the angle) in [0, pi]."""
        quat = self._quat
        return _gimbal._rot_as_rotvec(quat.reshape(-1, 4), bool(degrees)).reshape(
            quat.shape[:-1] + (3,))

    def as_euler(self, seq: str, degrees: bool = False, *, suppress_warnings: bool = False,
                 return_lock: bool = False):
        """Euler angles (..., 3), SciPy's ranges. At gimbal lock the third angle is 0 and the
        first carries the determined combination, without a warning (SciPy warns within 1e-7
        rad of the pole; gimbal locks only at the pole to rounding and stays exact next to it).
        return_lock=True (gimbal's extra) returns (angles, gimbal.LockInfo)."""
        del suppress_warnings  # gimbal never warns
        _check_seq(seq, 3, exact=True)
        return _gimbal.quaternion_to_euler(self._quat, seq, degrees, check=False,
                                           return_lock=return_lock)

    def as_davenport(self, axes, order: str, degrees: bool = False, *,
                     suppress_warnings: bool = False) -> np.ndarray:
        """Angles about 3 given axes (the first two and the last two orthogonal)."""
        from ._davenport import as_davenport

        del suppress_warnings  # gimbal never warns
        return as_davenport(self._quat, _as_float(axes), order, degrees)

    def as_mrp(self) -> np.ndarray:
        """Modified Rodrigues parameters (..., 3), norm <= 1 (the shorter rotation)."""
        # p = s v / (1 + s w) with s = sign(w) (the shorter of the two), one compiled pass
        quat = self._quat
        return _gimbal._rot_as_mrp(quat.reshape(-1, 4)).reshape(quat.shape[:-1] + (3,))

    # ------------------------------------------------------------------------------------------
    # Operations

    def apply(self, vectors, inverse: bool = False) -> np.ndarray:
        """R @ v for vectors (..., 3) (R^-1 @ v with inverse=True), shapes broadcast; one
        rotation and one (3,) vector give (3,)."""
        vectors = _as_float(vectors)
        if vectors.ndim == 0 or vectors.shape[-1] != 3:
            raise ValueError(f"Expected input of shape (..., 3), got {vectors.shape}.")
        quat = self._quat
        if not (self.single and vectors.ndim == 1):
            if vectors.ndim == 1:
                vectors = vectors[None, :]
            if quat.ndim == 1:
                quat = quat[None, :]
            try:
                np.broadcast_shapes(quat.shape[:-1], vectors.shape[:-1])
            except ValueError:
                raise ValueError(
                    f"Cannot broadcast {quat.shape[:-1]} rotations to {vectors.shape[:-1]} "
                    "vectors."
                ) from None
        return _gimbal.apply(quat, vectors, inverse=inverse, check=False)

    def _shape2(self) -> tuple:
        """SciPy's internal batch shape: a single rotation counts as (1,) in messages."""
        return self._quat.shape[:-1] if self._quat.ndim > 1 else (1,)

    def __mul__(self, other):
        """The composition self * other: other applied first, then self."""
        if not isinstance(other, Rotation):
            return NotImplemented
        try:
            np.broadcast_shapes(self._quat.shape[:-1], other._quat.shape[:-1])
        except ValueError:
            raise ValueError(
                f"Cannot broadcast {self._shape2()} rotations in first to "
                f"{other._shape2()} rotations in second object."
            ) from None
        p, q = self._quat, other._quat
        if p.ndim == 1 and q.ndim > 1:
            p = p[None, :]
        elif q.ndim == 1 and p.ndim > 1:
            q = q[None, :]
        return Rotation._from_raw_quat(_compose(p, q))

    def __pow__(self, n, modulus=None) -> "Rotation":
        """The rotation applied n times (n a real number: the same axis, n times the angle)."""
        if modulus is not None:
            raise NotImplementedError("modulus not supported")
        if isinstance(n, np.ndarray):
            if n.shape == (1,):
                n = n[0]
            elif n.ndim != 0:
                raise ValueError("Array exponent must be a scalar")
        if n == 0:
            return Rotation.identity(shape=self.shape)
        if n == -1:
            return self.inv()
        if n == 1:
            return Rotation._from_raw_quat(self._quat.copy())
        return Rotation.from_rotvec(n * self.as_rotvec())

    def change_frame(self, from_frame: str, to_frame: str) -> "Rotation":
        """gimbal's extra (not in SciPy): the same physical rotations written for other named
        frames, R' = C_w R C_b^T (``gimbal.change_frame``; docs/frames.md), e.g.
        ``r.change_frame("enu:flu", "ned:frd")`` or ``r.change_frame("ros", "unity")``. A change
        that mixes handedness between world and body raises ValueError."""
        quat = _gimbal.change_frame(self._quat, from_frame, to_frame, rep="quat", check=False)
        return Rotation._from_raw_quat(quat)

    def inv(self) -> "Rotation":
        """The inverse rotations (the conjugate quaternions)."""
        quat = self._quat
        return Rotation._from_raw_quat(_gimbal._rot_inverse(quat.reshape(-1, 4)).reshape(quat.shape))

    def magnitude(self):
        """The rotation angles in [0, pi] (a float for a single rotation)."""
        quat = self._quat
        if quat.ndim == 1:
            # one rotation: the same formula as the core's rotation_angle, 2 atan2(|v|, |w|),
            # in Python floats (a NumPy call costs more than the arithmetic)
            x, y, z, w = quat.tolist()
            return np.float64(2.0 * math.atan2(math.sqrt(x * x + y * y + z * z), abs(w)))
        # the angle of identity^-1 q: gimbal.geodesic_distance, the identity broadcast
        return _gimbal.geodesic_distance(_IDENTITY, quat, check=False)

    def approx_equal(self, other: "Rotation", atol: float | None = None, degrees: bool = False):
        """Whether the angle between the rotations is below atol (default 1e-8 rad)."""
        if atol is None:
            if degrees:
                import warnings

                warnings.warn("atol must be set to use the degrees flag, defaulting to 1e-8 radians.",
                              stacklevel=2)
            atol = 1e-8
        elif degrees:
            atol = np.deg2rad(atol)
        p, q = self._quat, other._quat
        try:
            np.broadcast_shapes(p.shape, q.shape)
        except ValueError:
            raise ValueError(
                f"Expected broadcastable shapes in both rotations, got {self._shape2()} "
                f"rotations in first and {other._shape2()} rotations in second object."
            ) from None
        if p.ndim == 1 and q.ndim > 1:
            p = p[None, :]
        elif q.ndim == 1 and p.ndim > 1:
            q = q[None, :]
        angle = _gimbal.geodesic_distance(p, q, check=False)
        result = np.asarray(angle) < atol
        return result[()] if (self.single and other.single) else result

    def mean(self, weights=None, axis=None) -> "Rotation":
        """The chordal L2 mean (gimbal.mean), over all axes or those in `axis`."""
        from ._align import rotation_mean

        return Rotation._from_raw_quat(rotation_mean(self._quat, weights, axis))

    def reduce(self, left: "Rotation | None" = None, right: "Rotation | None" = None,
               return_indices: bool = False):
        """The rotation l * self * r of smallest angle over l in left, r in right."""
        from ._align import reduce_rotation

        lq = None if left is None else np.atleast_2d(left._quat)
        rq = None if right is None else np.atleast_2d(right._quat)
        quat, li, ri = reduce_rotation(self._quat, lq, rq)
        rot = Rotation._from_raw_quat(quat)
        return (rot, li, ri) if return_indices else rot

    # ------------------------------------------------------------------------------------------
    # Container protocol

    @property
    def single(self) -> bool:
        """Whether this holds one rotation (shape ())."""
        return self._quat.ndim == 1

    @property
    def shape(self) -> tuple:
        """The batch shape: () for a single rotation."""
        return self._quat.shape[:-1]

    def __bool__(self) -> bool:
        return True

    def __len__(self) -> int:
        if self.single:
            raise TypeError("Single rotation has no len().")
        return self._quat.shape[0]

    def __iter__(self):
        if self.single:
            raise TypeError("Single rotation is not iterable.")
        for i in range(self._quat.shape[0]):
            yield Rotation._from_raw_quat(self._quat[i, ...])

    def __getitem__(self, indexer) -> "Rotation":
        if self.single:
            raise TypeError("Single rotation is not subscriptable.")
        if isinstance(indexer, np.ndarray):
            if indexer.dtype == bool:
                return Rotation._from_raw_quat(self._quat[indexer])
            if np.issubdtype(indexer.dtype, np.integer):
                if self._quat.shape[0] == 0:
                    raise IndexError("cannot do a non-empty take from an empty axes.")
                return Rotation._from_raw_quat(np.take(self._quat, indexer, axis=0))
        quat = self._quat[indexer, ...]
        if quat.base is None or not np.may_share_memory(quat, self._quat):  # a copy already
            return Rotation._from_raw_quat(quat)
        # A basic index (int, slice, Ellipsis): a read-only view instead of SciPy's copy, the
        # same numbers at no cost; copy on write keeps SciPy's semantics (the view's own
        # __setitem__ copies it first, this one's copies before writing while views are out).
        quat.flags.writeable = False
        self._views_out = True
        return Rotation._from_raw_quat(quat)

    def __setitem__(self, indexer, value: "Rotation"):
        if self.single:
            raise TypeError("Single rotation is not subscriptable.")
        if not isinstance(value, Rotation):
            raise TypeError("value must be a Rotation object")
        # In place, as SciPy's NumPy backend (a read-only array, e.g. a broadcast view, is copied
        # first); rotations iterated out of this one share its memory, as in SciPy.
        if not self._quat.flags.writeable or self._views_out:
            self._quat = self._quat.copy()
            self._views_out = False
        self._quat[indexer, ...] = value._quat

    def __getstate__(self):
        return (self._quat, self.single)

    def __setstate__(self, state):
        quat, _single = state
        self._quat = np.array(quat, dtype=np.float64)
        self._views_out = False

    def __repr__(self) -> str:
        m = f"{self.as_matrix()!r}".splitlines()
        m[1:] = [" " * 21 + m[i] for i in range(1, len(m))]
        return "Rotation.from_matrix(" + "\n".join(m) + ")"

"""Type stubs for gimbal (the compiled module gimbal._gimbal). docs/python.md has the details.

Quaternions are (x, y, z, w) unless scalar_first=True. Matrices and quaternions given as input
go through the tolerance policy (tol, orthonormalize, check)."""

from typing import Any, Iterator, Literal, NamedTuple, Optional, Sequence, Tuple, Union, overload

import numpy as np
import numpy.typing as npt

__version__: str

_Float = Union[np.float64, np.float32]
_FloatArray = npt.NDArray[_Float]
_ArrayIn = npt.ArrayLike
_LockSplit = Literal["third", "first"]
_Frame = Literal["body", "world", "fixed"]
_FloatOrArray = Union[float, _FloatArray]

class LockInfo(NamedTuple):
    """return_lock=True's second value: arrays of the batch shape (scalars for one rotation)."""

    locked: Union[bool, npt.NDArray[np.bool_]]
    combination: Union[int, npt.NDArray[np.int8]]  # +1 sum, -1 difference, 0 not locked
    value: _FloatOrArray
    distance: _FloatOrArray

def euler_to_matrix(
    angles: _ArrayIn, seq: str, degrees: bool = False, *, out: Optional[_FloatArray] = None
) -> _FloatArray: ...
def euler_to_quaternion(
    angles: _ArrayIn,
    seq: str,
    degrees: bool = False,
    scalar_first: bool = False,
    *,
    continuous: bool = False,
    out: Optional[_FloatArray] = None,
) -> _FloatArray: ...
@overload
def matrix_to_euler(
    R: _ArrayIn,
    seq: str,
    degrees: bool = False,
    *,
    alternate: bool = False,
    continuous: bool = False,
    previous: Optional[_ArrayIn] = None,
    lock_split: _LockSplit = "third",
    lock_tolerance: Optional[float] = None,
    return_lock: Literal[False] = False,
    tol: Optional[float] = None,
    orthonormalize: bool = False,
    check: bool = True,
    out: Optional[_FloatArray] = None,
) -> _FloatArray: ...
@overload
def matrix_to_euler(
    R: _ArrayIn,
    seq: str,
    degrees: bool = False,
    *,
    alternate: bool = False,
    continuous: bool = False,
    previous: Optional[_ArrayIn] = None,
    lock_split: _LockSplit = "third",
    lock_tolerance: Optional[float] = None,
    return_lock: Literal[True],
    tol: Optional[float] = None,
    orthonormalize: bool = False,
    check: bool = True,
    out: Optional[_FloatArray] = None,
) -> Tuple[_FloatArray, LockInfo]: ...
@overload
def quaternion_to_euler(
    q: _ArrayIn,
    seq: str,
    degrees: bool = False,
    scalar_first: bool = False,
    *,
    alternate: bool = False,
    continuous: bool = False,
    previous: Optional[_ArrayIn] = None,
    lock_split: _LockSplit = "third",
    lock_tolerance: Optional[float] = None,
    return_lock: Literal[False] = False,
    tol: Optional[float] = None,
    orthonormalize: bool = False,
    check: bool = True,
    out: Optional[_FloatArray] = None,
) -> _FloatArray: ...
@overload
def quaternion_to_euler(
    q: _ArrayIn,
    seq: str,
    degrees: bool = False,
    scalar_first: bool = False,
    *,
    alternate: bool = False,
    continuous: bool = False,
    previous: Optional[_ArrayIn] = None,
    lock_split: _LockSplit = "third",
    lock_tolerance: Optional[float] = None,
    return_lock: Literal[True],
    tol: Optional[float] = None,
    orthonormalize: bool = False,
    check: bool = True,
    out: Optional[_FloatArray] = None,
) -> Tuple[_FloatArray, LockInfo]: ...
def matrix_to_quaternion(
    R: _ArrayIn,
    scalar_first: bool = False,
    *,
    continuous: bool = False,
    tol: Optional[float] = None,
    orthonormalize: bool = False,
    check: bool = True,
    out: Optional[_FloatArray] = None,
) -> _FloatArray: ...
def quaternion_to_matrix(
    q: _ArrayIn,
    scalar_first: bool = False,
    *,
    tol: Optional[float] = None,
    orthonormalize: bool = False,
    check: bool = True,
    out: Optional[_FloatArray] = None,
) -> _FloatArray: ...
def rotvec_to_matrix(
    rotvec: _ArrayIn, degrees: bool = False, *, out: Optional[_FloatArray] = None
) -> _FloatArray: ...
def rotvec_to_quaternion(
    rotvec: _ArrayIn,
    degrees: bool = False,
    scalar_first: bool = False,
    *,
    continuous: bool = False,
    out: Optional[_FloatArray] = None,
) -> _FloatArray: ...
def matrix_to_rotvec(
    R: _ArrayIn,
    degrees: bool = False,
    *,
    tol: Optional[float] = None,
    orthonormalize: bool = False,
    check: bool = True,
    out: Optional[_FloatArray] = None,
) -> _FloatArray: ...
def quaternion_to_rotvec(
    q: _ArrayIn,
    degrees: bool = False,
    scalar_first: bool = False,
    *,
    tol: Optional[float] = None,
    orthonormalize: bool = False,
    check: bool = True,
    out: Optional[_FloatArray] = None,
) -> _FloatArray: ...
def axis_angle_to_matrix(
    axis: _ArrayIn, angle: _ArrayIn, degrees: bool = False, *, out: Optional[_FloatArray] = None
) -> _FloatArray: ...
def axis_angle_to_quaternion(
    axis: _ArrayIn,
    angle: _ArrayIn,
    degrees: bool = False,
    scalar_first: bool = False,
    *,
    continuous: bool = False,
    out: Optional[_FloatArray] = None,
) -> _FloatArray: ...
def matrix_to_axis_angle(
    R: _ArrayIn,
    degrees: bool = False,
    *,
    tol: Optional[float] = None,
    orthonormalize: bool = False,
    check: bool = True,
) -> Tuple[_FloatArray, _FloatOrArray]: ...
def quaternion_to_axis_angle(
    q: _ArrayIn,
    degrees: bool = False,
    scalar_first: bool = False,
    *,
    tol: Optional[float] = None,
    orthonormalize: bool = False,
    check: bool = True,
) -> Tuple[_FloatArray, _FloatOrArray]: ...
def compose(
    a: _ArrayIn,
    b: _ArrayIn,
    scalar_first: bool = False,
    *,
    continuous: bool = False,
    tol: Optional[float] = None,
    orthonormalize: bool = False,
    check: bool = True,
    out: Optional[_FloatArray] = None,
) -> _FloatArray: ...
def inverse(
    r: _ArrayIn,
    scalar_first: bool = False,
    *,
    tol: Optional[float] = None,
    orthonormalize: bool = False,
    check: bool = True,
    out: Optional[_FloatArray] = None,
) -> _FloatArray: ...
def apply(
    r: _ArrayIn,
    vectors: _ArrayIn,
    scalar_first: bool = False,
    *,
    inverse: bool = False,
    tol: Optional[float] = None,
    orthonormalize: bool = False,
    check: bool = True,
    out: Optional[_FloatArray] = None,
) -> _FloatArray: ...
def slerp(
    r0: _ArrayIn,
    r1: _ArrayIn,
    t: _ArrayIn,
    scalar_first: bool = False,
    *,
    continuous: bool = False,
    tol: Optional[float] = None,
    orthonormalize: bool = False,
    check: bool = True,
) -> _FloatArray: ...
def geodesic_distance(
    a: _ArrayIn,
    b: _ArrayIn,
    scalar_first: bool = False,
    degrees: bool = False,
    *,
    tol: Optional[float] = None,
    orthonormalize: bool = False,
    check: bool = True,
    out: Optional[_FloatArray] = None,
) -> _FloatOrArray: ...
def mean(
    r: _ArrayIn,
    weights: Optional[_ArrayIn] = None,
    scalar_first: bool = False,
    *,
    tol: Optional[float] = None,
    orthonormalize: bool = False,
    check: bool = True,
    out: Optional[_FloatArray] = None,
) -> _FloatArray: ...
def euler_rate_matrix(
    angles: _ArrayIn, seq: str, frame: _Frame = "body", *, inverse: bool = False
) -> _FloatArray: ...
def euler_rates_to_angular_velocity(
    angles: _ArrayIn, rates: _ArrayIn, seq: str, frame: _Frame = "body"
) -> _FloatArray: ...
@overload
def angular_velocity_to_euler_rates(
    angles: _ArrayIn,
    omega: _ArrayIn,
    seq: str,
    frame: _Frame = "body",
    *,
    return_singular: Literal[False] = False,
) -> _FloatArray: ...
@overload
def angular_velocity_to_euler_rates(
    angles: _ArrayIn,
    omega: _ArrayIn,
    seq: str,
    frame: _Frame = "body",
    *,
    return_singular: Literal[True],
) -> Tuple[_FloatArray, Union[bool, npt.NDArray[np.bool_]]]: ...
def euler_jacobian(angles: _ArrayIn, seq: str) -> _FloatArray: ...
def small_angle_matrix(
    angles: _ArrayIn, seq: str, order: Literal[1, 2] = 1, degrees: bool = False
) -> _FloatArray: ...
def small_angle_error_bound(
    angles: _ArrayIn, seq: str, order: Literal[1, 2] = 1, degrees: bool = False
) -> _FloatOrArray: ...
def small_angle_error(
    angles: _ArrayIn, seq: str, order: Literal[1, 2] = 1, degrees: bool = False
) -> _FloatOrArray: ...
def is_rotation(R: _ArrayIn, tol: Optional[float] = None) -> Union[bool, npt.NDArray[np.bool_]]: ...
def nearest_rotation(R: _ArrayIn) -> _FloatArray: ...
def conventions() -> list[str]: ...
def valid_convention_names() -> str: ...
def batch_target() -> str: ...
def output_cache(max_bytes: int | None = None) -> dict[str, int]: ...

# Which convention is this? (docs/identify.md)
class IdentifyHypothesis:
    convention: str
    frame: Literal["intrinsic", "extrinsic"]
    position: Tuple[int, int, int]
    printed_order: Tuple[int, int, int]
    letter_order: bool
    degrees: bool
    transposed: bool
    quaternion_order: Optional[Literal["wxyz", "xyzw"]]
    jpl: Optional[bool]

class IdentifyGroup:
    residual: float
    worst_ratio: float
    fits: bool
    residuals: list[float]
    members: list[IdentifyHypothesis]
    hypothesis: IdentifyHypothesis
    named_software: list[str]
    calls: dict[str, str]

class IdentifySampleReport:
    degenerate: list[str]
    fitting_alone: int
    rotation_angle: float
    tolerance: float

class IdentifyResult:
    groups: list[IdentifyGroup]
    nearest: list[IdentifyGroup]
    matched: bool
    best_residual: float
    kind: Literal["matrix", "quaternion"]
    samples: list[IdentifySampleReport]
    advice: list[str]
    def __len__(self) -> int: ...
    def __getitem__(self, i: int) -> IdentifyGroup: ...

def identify(
    rotations: _ArrayIn,
    angles: _ArrayIn,
    *,
    decimals: Union[None, int, Literal["auto"]] = None,
    rotation_decimals: Union[None, int, Literal["auto"]] = None,
    tolerance: Optional[float] = None,
    unit: Optional[Literal["rad", "deg"]] = None,
    frame: Optional[Literal["intrinsic", "extrinsic"]] = None,
    transposed: Optional[bool] = None,
    letter_order: Optional[bool] = None,
    quaternion_order: Optional[Literal["wxyz", "xyzw"]] = None,
    jpl: Optional[bool] = None,
    proper: Optional[bool] = None,
) -> IdentifyResult: ...

# Orientation series (docs/series.md)
@overload
def align_vectors(a: _ArrayIn, b: _ArrayIn, weights: Optional[_ArrayIn] = None, *,
                  return_sensitivity: Literal[False] = False) -> Tuple[_FloatArray, float]: ...
@overload
def align_vectors(a: _ArrayIn, b: _ArrayIn, weights: Optional[_ArrayIn] = None, *,
                  return_sensitivity: Literal[True]) -> Tuple[_FloatArray, float, _FloatArray]: ...

class RotationSpline:
    # rotations: a Rotation (SciPy's form: spline(t) returns a Rotation) or gimbal's arrays
    rotations: "Rotation"
    def __init__(self, times: _ArrayIn, rotations: Union[_ArrayIn, "Rotation"], *,
                 scalar_first: bool = False, tol: Optional[float] = None) -> None: ...
    def __call__(self, times: _ArrayIn, order: int = 0,
                 frame: Literal["body", "world"] = "body") -> Union[_FloatArray, "Rotation"]: ...
    @property
    def times(self) -> _FloatArray: ...

def slerp_series(times: _ArrayIn, rotations: _ArrayIn, new_times: _ArrayIn, *,
                 scalar_first: bool = False, tol: Optional[float] = None) -> _FloatArray: ...
def angular_velocity(times: _ArrayIn, rotations: _ArrayIn, frame: Literal["body", "world"] = "body", *,
                     scalar_first: bool = False, tol: Optional[float] = None) -> _FloatArray: ...

# Poses (docs/poses.md): (..., 4, 4) row-major rigid transforms.
def pose_from_components(translation: _ArrayIn, rotation: _ArrayIn, *, scalar_first: bool = False,
                         tol: Optional[float] = None, orthonormalize: bool = False,
                         check: bool = True) -> _FloatArray: ...
def pose_to_components(pose: _ArrayIn, *, rotation: Literal["matrix", "quat"] = "matrix",
                       scalar_first: bool = False, tol: Optional[float] = None,
                       orthonormalize: bool = False,
                       check: bool = True) -> Tuple[_FloatArray, _FloatArray]: ...
def pose_compose(a: _ArrayIn, b: _ArrayIn, *, tol: Optional[float] = None,
                 orthonormalize: bool = False, check: bool = True,
                 out: Optional[_FloatArray] = None) -> _FloatArray: ...
def pose_inverse(pose: _ArrayIn, *, tol: Optional[float] = None, orthonormalize: bool = False,
                 check: bool = True, out: Optional[_FloatArray] = None) -> _FloatArray: ...
def pose_apply(pose: _ArrayIn, points: _ArrayIn, *, direction: bool = False, inverse: bool = False,
               tol: Optional[float] = None, orthonormalize: bool = False,
               check: bool = True, out: Optional[_FloatArray] = None) -> _FloatArray: ...
def pose_mean(pose: _ArrayIn, weights: Optional[_ArrayIn] = None, *, tol: Optional[float] = None,
              orthonormalize: bool = False, check: bool = True) -> _FloatArray: ...
def pose_interpolate(a: _ArrayIn, b: _ArrayIn, s: _ArrayIn, *,
                     method: Literal["sclerp", "decoupled"] = "sclerp", tol: Optional[float] = None,
                     orthonormalize: bool = False, check: bool = True) -> _FloatArray: ...
def pose_interpolate_series(times: _ArrayIn, poses: _ArrayIn, new_times: _ArrayIn, *,
                            method: Literal["sclerp", "decoupled"] = "sclerp",
                            tol: Optional[float] = None, orthonormalize: bool = False,
                            check: bool = True) -> _FloatArray: ...
def pose_to_dual_quaternion(pose: _ArrayIn, *, scalar_first: bool = False,
                            tol: Optional[float] = None, orthonormalize: bool = False,
                            check: bool = True) -> _FloatArray: ...
def dual_quaternion_to_pose(dual_quaternion: _ArrayIn, *, scalar_first: bool = False,
                            tol: Optional[float] = None, orthonormalize: bool = False,
                            check: bool = True) -> _FloatArray: ...
def pose_to_exp_coords(pose: _ArrayIn, *, order: Literal["omega_v", "v_omega"] = "omega_v",
                       tol: Optional[float] = None, orthonormalize: bool = False,
                       check: bool = True) -> _FloatArray: ...
def exp_coords_to_pose(exp_coords: _ArrayIn, *,
                       order: Literal["omega_v", "v_omega"] = "omega_v") -> _FloatArray: ...
def pose_to_screw(pose: _ArrayIn, *, tol: Optional[float] = None, orthonormalize: bool = False,
                  check: bool = True) -> Tuple[_FloatArray, _FloatArray, _FloatArray, _FloatArray]: ...
def screw_to_pose(point: _ArrayIn, direction: _ArrayIn, pitch: _ArrayIn,
                  angle: _ArrayIn) -> _FloatArray: ...
def se3_adjoint(pose: _ArrayIn, *, order: Literal["omega_v", "v_omega"] = "omega_v",
                tol: Optional[float] = None, orthonormalize: bool = False,
                check: bool = True) -> _FloatArray: ...
def se3_left_jacobian(exp_coords: _ArrayIn, *,
                      order: Literal["omega_v", "v_omega"] = "omega_v") -> _FloatArray: ...
def se3_right_jacobian(exp_coords: _ArrayIn, *,
                       order: Literal["omega_v", "v_omega"] = "omega_v") -> _FloatArray: ...
def se3_left_jacobian_inverse(exp_coords: _ArrayIn, *,
                              order: Literal["omega_v", "v_omega"] = "omega_v") -> _FloatArray: ...
def se3_right_jacobian_inverse(exp_coords: _ArrayIn, *,
                               order: Literal["omega_v", "v_omega"] = "omega_v") -> _FloatArray: ...
def so3_left_jacobian(rotvec: _ArrayIn) -> _FloatArray: ...
def so3_right_jacobian(rotvec: _ArrayIn) -> _FloatArray: ...
def so3_left_jacobian_inverse(rotvec: _ArrayIn) -> _FloatArray: ...
def so3_right_jacobian_inverse(rotvec: _ArrayIn) -> _FloatArray: ...
# SciPy's classes (docs/python.md, "Switching from SciPy"); the signatures of SciPy 1.18.
_F64Array = npt.NDArray[np.float64]
_Axis = Union[None, int, Tuple[int, ...]]
_Shape = Union[int, Tuple[int, ...]]
_Rng = Union[None, int, np.random.Generator, np.random.RandomState]

class Rotation:
    def __init__(self, quat: _ArrayIn, normalize: bool = True, copy: bool = True,
                 scalar_first: bool = False) -> None: ...
    @staticmethod
    def from_quat(quat: _ArrayIn, *, scalar_first: bool = False) -> "Rotation": ...
    @staticmethod
    def from_matrix(matrix: _ArrayIn, *, assume_valid: bool = False) -> "Rotation": ...
    @staticmethod
    def from_rotvec(rotvec: _ArrayIn, degrees: bool = False) -> "Rotation": ...
    @staticmethod
    def from_euler(seq: str, angles: _ArrayIn, degrees: bool = False) -> "Rotation": ...
    @staticmethod
    def from_davenport(axes: _ArrayIn, order: str, angles: _ArrayIn,
                       degrees: bool = False) -> "Rotation": ...
    @staticmethod
    def from_mrp(mrp: _ArrayIn) -> "Rotation": ...
    @staticmethod
    def identity(num: Optional[int] = None, *, shape: Optional[_Shape] = None) -> "Rotation": ...
    @staticmethod
    def random(num: Optional[int] = None, rng: _Rng = None, *, shape: Optional[_Shape] = None,
               random_state: _Rng = None) -> "Rotation": ...
    @overload
    @staticmethod
    def align_vectors(a: _ArrayIn, b: _ArrayIn, weights: Optional[_ArrayIn] = None,
                      return_sensitivity: Literal[False] = False) -> Tuple["Rotation", float]: ...
    @overload
    @staticmethod
    def align_vectors(a: _ArrayIn, b: _ArrayIn, weights: Optional[_ArrayIn],
                      return_sensitivity: Literal[True]) -> Tuple["Rotation", float, _F64Array]: ...
    @staticmethod
    def concatenate(rotations: Union["Rotation", Sequence["Rotation"]]) -> "Rotation": ...
    @classmethod
    def create_group(cls, group: str, axis: str = "Z") -> "Rotation": ...
    def as_quat(self, canonical: bool = False, *, scalar_first: bool = False) -> _F64Array: ...
    def as_matrix(self) -> _F64Array: ...
    def as_rotvec(self, degrees: bool = False) -> _F64Array: ...
    @overload
    def as_euler(self, seq: str, degrees: bool = False, *, suppress_warnings: bool = False,
                 return_lock: Literal[False] = False) -> _F64Array: ...
    @overload
    def as_euler(self, seq: str, degrees: bool = False, *, suppress_warnings: bool = False,
                 return_lock: Literal[True]) -> Tuple[_F64Array, LockInfo]: ...
    def as_davenport(self, axes: _ArrayIn, order: str, degrees: bool = False, *,
                     suppress_warnings: bool = False) -> _F64Array: ...
    def as_mrp(self) -> _F64Array: ...
    def apply(self, vectors: _ArrayIn, inverse: bool = False) -> _F64Array: ...
    def __mul__(self, other: "Rotation") -> "Rotation": ...
    def __pow__(self, n: Union[float, _ArrayIn], modulus: None = None) -> "Rotation": ...
    def change_frame(self, from_frame: str, to_frame: str) -> "Rotation": ...
    def inv(self) -> "Rotation": ...
    def magnitude(self) -> Union[np.float64, _F64Array]: ...
    def approx_equal(self, other: "Rotation", atol: Optional[float] = None,
                     degrees: bool = False) -> Union[np.bool_, npt.NDArray[np.bool_]]: ...
    def mean(self, weights: Optional[_ArrayIn] = None, axis: _Axis = None) -> "Rotation": ...
    @overload
    def reduce(self, left: Optional["Rotation"] = None, right: Optional["Rotation"] = None,
               return_indices: Literal[False] = False) -> "Rotation": ...
    @overload
    def reduce(self, left: Optional["Rotation"], right: Optional["Rotation"],
               return_indices: Literal[True]) -> Tuple["Rotation", Optional[npt.NDArray[np.intp]],
                                                       Optional[npt.NDArray[np.intp]]]: ...
    @property
    def single(self) -> bool: ...
    @property
    def shape(self) -> Tuple[int, ...]: ...
    def __len__(self) -> int: ...
    def __bool__(self) -> bool: ...
    def __iter__(self) -> Iterator["Rotation"]: ...
    def __getitem__(self, indexer: Any) -> "Rotation": ...
    def __setitem__(self, indexer: Any, value: "Rotation") -> None: ...

class Slerp:
    times: _F64Array
    timedelta: _F64Array
    rotations: Rotation
    rotvecs: _F64Array
    def __init__(self, times: _ArrayIn, rotations: Rotation) -> None: ...
    def __call__(self, times: _ArrayIn) -> Rotation: ...

# Named coordinate frames (docs/frames.md): 'world:body' pairs, ecosystems, or one frame.
def frames() -> dict: ...
def ecosystems() -> dict: ...
def basis_change(from_frame: str, to_frame: str) -> _FloatArray: ...
def change_frame(x: _ArrayIn, from_frame: str, to_frame: str, *,
                 rep: Optional[Literal["matrix", "quat", "pose"]] = None,
                 scalar_first: bool = False, tol: Optional[float] = None,
                 orthonormalize: bool = False, check: bool = True) -> _FloatArray: ...
def change_frame_euler(angles: _ArrayIn, from_ecosystem: str, to_ecosystem: str) -> _FloatArray: ...

class RigidTransform:
    def __init__(self, matrix: _ArrayIn, normalize: bool = True, copy: bool = True) -> None: ...
    @staticmethod
    def from_matrix(matrix: _ArrayIn) -> "RigidTransform": ...
    @staticmethod
    def from_rotation(rotation: Rotation) -> "RigidTransform": ...
    @staticmethod
    def from_translation(translation: _ArrayIn) -> "RigidTransform": ...
    @staticmethod
    def from_components(translation: _ArrayIn, rotation: Rotation) -> "RigidTransform": ...
    @staticmethod
    def from_exp_coords(exp_coords: _ArrayIn) -> "RigidTransform": ...
    @staticmethod
    def from_dual_quat(dual_quat: _ArrayIn, *, scalar_first: bool = False) -> "RigidTransform": ...
    @staticmethod
    def identity(num: Optional[int] = None, *,
                 shape: Union[int, Tuple[int, ...], None] = None) -> "RigidTransform": ...
    @staticmethod
    def concatenate(transforms: Union["RigidTransform", Sequence["RigidTransform"]]) -> "RigidTransform": ...
    def as_matrix(self) -> _FloatArray: ...
    def as_components(self) -> Tuple[_FloatArray, Rotation]: ...
    def as_exp_coords(self) -> _FloatArray: ...
    def as_dual_quat(self, *, scalar_first: bool = False) -> _FloatArray: ...
    @property
    def rotation(self) -> Rotation: ...
    @property
    def translation(self) -> _FloatArray: ...
    @property
    def single(self) -> bool: ...
    @property
    def shape(self) -> Tuple[int, ...]: ...
    def mean(self, weights: Optional[_ArrayIn] = None,
             axis: Union[None, int, Tuple[int, ...]] = None) -> "RigidTransform": ...
    def apply(self, vector: _ArrayIn, inverse: bool = False) -> _FloatArray: ...
    def inv(self) -> "RigidTransform": ...
    def change_frame(self, from_frame: str, to_frame: str) -> "RigidTransform": ...
    def __mul__(self, other: Union["RigidTransform", Rotation]) -> "RigidTransform": ...
    def __rmul__(self, other: Rotation) -> "RigidTransform": ...
    def __pow__(self, n: float) -> "RigidTransform": ...
    def __len__(self) -> int: ...
    def __iter__(self) -> Iterator["RigidTransform"]: ...
    def __getitem__(self, indexer: Any) -> "RigidTransform": ...
    def __setitem__(self, indexer: Any, value: "RigidTransform") -> None: ...
    def __bool__(self) -> bool: ...

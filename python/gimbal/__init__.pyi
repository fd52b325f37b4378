"""Type stubs for gimbal (the compiled module gimbal._gimbal). docs/python.md has the details.

Quaternions are (x, y, z, w) unless scalar_first=True. Matrices and quaternions given as input
go through the tolerance policy (tol, orthonormalize, check)."""

from typing import Literal, NamedTuple, Optional, Tuple, Union, overload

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
def rotvec_to_matrix(rotvec: _ArrayIn, degrees: bool = False) -> _FloatArray: ...
def rotvec_to_quaternion(
    rotvec: _ArrayIn, degrees: bool = False, scalar_first: bool = False, *, continuous: bool = False
) -> _FloatArray: ...
def matrix_to_rotvec(
    R: _ArrayIn,
    degrees: bool = False,
    *,
    tol: Optional[float] = None,
    orthonormalize: bool = False,
    check: bool = True,
) -> _FloatArray: ...
def quaternion_to_rotvec(
    q: _ArrayIn,
    degrees: bool = False,
    scalar_first: bool = False,
    *,
    tol: Optional[float] = None,
    orthonormalize: bool = False,
    check: bool = True,
) -> _FloatArray: ...
def axis_angle_to_matrix(axis: _ArrayIn, angle: _ArrayIn, degrees: bool = False) -> _FloatArray: ...
def axis_angle_to_quaternion(
    axis: _ArrayIn,
    angle: _ArrayIn,
    degrees: bool = False,
    scalar_first: bool = False,
    *,
    continuous: bool = False,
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
) -> _FloatArray: ...
def inverse(
    r: _ArrayIn,
    scalar_first: bool = False,
    *,
    tol: Optional[float] = None,
    orthonormalize: bool = False,
    check: bool = True,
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
) -> _FloatOrArray: ...
def mean(
    r: _ArrayIn,
    weights: Optional[_ArrayIn] = None,
    scalar_first: bool = False,
    *,
    tol: Optional[float] = None,
    orthonormalize: bool = False,
    check: bool = True,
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
    def __init__(self, times: _ArrayIn, rotations: _ArrayIn, *, scalar_first: bool = False,
                 tol: Optional[float] = None) -> None: ...
    def __call__(self, times: _ArrayIn, order: int = 0,
                 frame: Literal["body", "world"] = "body") -> _FloatArray: ...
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
                 orthonormalize: bool = False, check: bool = True) -> _FloatArray: ...
def pose_inverse(pose: _ArrayIn, *, tol: Optional[float] = None, orthonormalize: bool = False,
                 check: bool = True) -> _FloatArray: ...
def pose_apply(pose: _ArrayIn, points: _ArrayIn, *, direction: bool = False, inverse: bool = False,
               tol: Optional[float] = None, orthonormalize: bool = False,
               check: bool = True) -> _FloatArray: ...
def pose_interpolate(a: _ArrayIn, b: _ArrayIn, s: _ArrayIn, *,
                     method: Literal["sclerp", "decoupled"] = "sclerp", tol: Optional[float] = None,
                     orthonormalize: bool = False, check: bool = True) -> _FloatArray: ...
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

# Named coordinate frames (docs/frames.md): 'world:body' pairs, ecosystems, or one frame.
def frames() -> dict: ...
def ecosystems() -> dict: ...
def basis_change(from_frame: str, to_frame: str) -> _FloatArray: ...
def change_frame(x: _ArrayIn, from_frame: str, to_frame: str, *,
                 rep: Optional[Literal["matrix", "quat", "pose"]] = None,
                 scalar_first: bool = False, tol: Optional[float] = None,
                 orthonormalize: bool = False, check: bool = True) -> _FloatArray: ...
def change_frame_euler(angles: _ArrayIn, from_ecosystem: str, to_ecosystem: str) -> _FloatArray: ...

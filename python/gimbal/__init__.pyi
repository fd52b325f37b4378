"""Type stubs for gimbal (the compiled module gimbal._gimbal). docs/python.md has the details."""

from typing import Literal, Optional, Tuple, Union, overload

import numpy as np
import numpy.typing as npt

__version__: str

_Float = Union[np.float64, np.float32]
_FloatArray = npt.NDArray[_Float]
_ArrayIn = npt.ArrayLike
_LockSplit = Literal["third", "first"]

def euler_to_matrix(
    angles: _ArrayIn, seq: str, degrees: bool = False, *, out: Optional[_FloatArray] = None
) -> _FloatArray: ...
def euler_to_quat(
    angles: _ArrayIn,
    seq: str,
    degrees: bool = False,
    scalar_first: bool = True,
    *,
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
    check_rotation: bool = False,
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
    check_rotation: bool = False,
    out: Optional[_FloatArray] = None,
) -> Tuple[_FloatArray, Union[bool, npt.NDArray[np.bool_]]]: ...
@overload
def quat_to_euler(
    q: _ArrayIn,
    seq: str,
    degrees: bool = False,
    scalar_first: bool = True,
    *,
    alternate: bool = False,
    continuous: bool = False,
    previous: Optional[_ArrayIn] = None,
    lock_split: _LockSplit = "third",
    lock_tolerance: Optional[float] = None,
    return_lock: Literal[False] = False,
    out: Optional[_FloatArray] = None,
) -> _FloatArray: ...
@overload
def quat_to_euler(
    q: _ArrayIn,
    seq: str,
    degrees: bool = False,
    scalar_first: bool = True,
    *,
    alternate: bool = False,
    continuous: bool = False,
    previous: Optional[_ArrayIn] = None,
    lock_split: _LockSplit = "third",
    lock_tolerance: Optional[float] = None,
    return_lock: Literal[True],
    out: Optional[_FloatArray] = None,
) -> Tuple[_FloatArray, Union[bool, npt.NDArray[np.bool_]]]: ...
def matrix_to_quat(
    R: _ArrayIn,
    scalar_first: bool = True,
    *,
    check_rotation: bool = False,
    out: Optional[_FloatArray] = None,
) -> _FloatArray: ...
def quat_to_matrix(
    q: _ArrayIn, scalar_first: bool = True, *, out: Optional[_FloatArray] = None
) -> _FloatArray: ...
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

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

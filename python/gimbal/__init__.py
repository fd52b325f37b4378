"""gimbal: Euler angles, rotation matrices and quaternions in all 24 conventions.

Exact to rounding, explicit about gimbal lock, fast on NumPy batches (the C++ batch engine
runs underneath, without the GIL). See help(gimbal.matrix_to_euler) and docs/python.md.

    >>> import gimbal
    >>> R = gimbal.euler_to_matrix([30, 20, 10], "ZYX", degrees=True)
    >>> gimbal.matrix_to_euler(R, "ZYX", degrees=True)
    array([30., 20., 10.])
"""

from ._gimbal import (
    __version__,
    RotationSpline,
    align_vectors,
    angular_velocity,
    slerp_series,
    batch_target,
    conventions,
    euler_to_matrix,
    euler_to_quat,
    is_rotation,
    matrix_to_euler,
    matrix_to_quat,
    nearest_rotation,
    quat_to_euler,
    quat_to_matrix,
    valid_convention_names,
)

__all__ = [
    "RotationSpline",
    "align_vectors",
    "angular_velocity",
    "slerp_series",
    "batch_target",
    "conventions",
    "euler_to_matrix",
    "euler_to_quat",
    "is_rotation",
    "matrix_to_euler",
    "matrix_to_quat",
    "nearest_rotation",
    "quat_to_euler",
    "quat_to_matrix",
    "valid_convention_names",
]

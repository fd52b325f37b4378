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

# Which convention is this? (docs/identify.md)
from ._gimbal import (  # noqa: E402
    IdentifyGroup,
    IdentifyHypothesis,
    IdentifyResult,
    IdentifySampleReport,
    identify,
)

# The result classes are importable from gimbal; __all__ lists the functions.
__all__ += ["identify"]

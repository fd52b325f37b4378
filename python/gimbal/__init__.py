"""gimbal: Euler angles, rotation matrices and quaternions in all 24 conventions.

Quaternions are (x, y, z, w) by default, as SciPy and ROS (scalar_first=True for w, x, y, z).
Matrices and quaternions given as input are checked: det <= 0 and NaN always raise ValueError,
a deviation from a rotation beyond tol (default 1e-5 for float64) too, with the remedies.
Exact to rounding, explicit about gimbal lock, fast on NumPy batches (the C++ batch engine
runs underneath, without the GIL). See help(gimbal.matrix_to_euler) and docs/python.md.

    >>> import gimbal
    >>> R = gimbal.euler_to_matrix([30, 20, 10], "ZYX", degrees=True)
    >>> gimbal.matrix_to_euler(R, "ZYX", degrees=True)
    array([30., 20., 10.])
"""

from ._gimbal import (
    LockInfo,
    __version__,
    align_vectors,
    angular_velocity,
    angular_velocity_to_euler_rates,
    apply,
    axis_angle_to_matrix,
    axis_angle_to_quaternion,
    batch_target,
    compose,
    conventions,
    euler_jacobian,
    euler_rate_matrix,
    euler_rates_to_angular_velocity,
    euler_to_matrix,
    euler_to_quaternion,
    geodesic_distance,
    inverse,
    is_rotation,
    matrix_to_axis_angle,
    matrix_to_euler,
    matrix_to_quaternion,
    matrix_to_rotvec,
    mean,
    nearest_rotation,
    output_cache,
    quaternion_to_axis_angle,
    quaternion_to_euler,
    quaternion_to_matrix,
    quaternion_to_rotvec,
    rotvec_to_matrix,
    rotvec_to_quaternion,
    slerp,
    slerp_series,
    small_angle_error,
    small_angle_error_bound,
    small_angle_matrix,
    valid_convention_names,
    pose_from_components,
    pose_to_components,
    pose_compose,
    pose_inverse,
    pose_apply,
    pose_mean,
    pose_interpolate,
    pose_interpolate_series,
    pose_to_dual_quaternion,
    dual_quaternion_to_pose,
    pose_to_exp_coords,
    exp_coords_to_pose,
    pose_to_screw,
    screw_to_pose,
    se3_adjoint,
    se3_left_jacobian,
    so3_left_jacobian,
    se3_left_jacobian_inverse,
    so3_left_jacobian_inverse,
    se3_right_jacobian,
    so3_right_jacobian,
    se3_right_jacobian_inverse,
    so3_right_jacobian_inverse,
)

__all__ = [
    "LockInfo",
    "RotationSpline",
    "align_vectors",
    "angular_velocity",
    "angular_velocity_to_euler_rates",
    "apply",
    "axis_angle_to_matrix",
    "axis_angle_to_quaternion",
    "batch_target",
    "compose",
    "conventions",
    "euler_jacobian",
    "euler_rate_matrix",
    "euler_rates_to_angular_velocity",
    "euler_to_matrix",
    "euler_to_quaternion",
    "geodesic_distance",
    "inverse",
    "is_rotation",
    "matrix_to_axis_angle",
    "matrix_to_euler",
    "matrix_to_quaternion",
    "matrix_to_rotvec",
    "mean",
    "nearest_rotation",
    "output_cache",
    "quaternion_to_axis_angle",
    "quaternion_to_euler",
    "quaternion_to_matrix",
    "quaternion_to_rotvec",
    "rotvec_to_matrix",
    "rotvec_to_quaternion",
    "slerp",
    "slerp_series",
    "small_angle_error",
    "small_angle_error_bound",
    "small_angle_matrix",
    "valid_convention_names",
    "pose_from_components",
    "pose_to_components",
    "pose_compose",
    "pose_inverse",
    "pose_apply",
    "pose_mean",
    "pose_interpolate",
    "pose_interpolate_series",
    "pose_to_dual_quaternion",
    "dual_quaternion_to_pose",
    "pose_to_exp_coords",
    "exp_coords_to_pose",
    "pose_to_screw",
    "screw_to_pose",
    "se3_adjoint",
    "se3_left_jacobian",
    "so3_left_jacobian",
    "se3_left_jacobian_inverse",
    "so3_left_jacobian_inverse",
    "se3_right_jacobian",
    "so3_right_jacobian",
    "se3_right_jacobian_inverse",
    "so3_right_jacobian_inverse",
]

# SciPy's classes: `from gimbal import Rotation, Slerp, RotationSpline` runs SciPy code
# (docs/python.md, "Switching from SciPy"). RotationSpline also takes gimbal's arrays.
from ._rotation import Rotation  # noqa: E402
from ._slerp import RotationSpline, Slerp  # noqa: E402
from ._rigid_transform import RigidTransform  # noqa: E402

__all__ += ["Rotation", "Slerp", "RigidTransform"]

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

# Named coordinate frames: ROS, PX4, OpenCV, OpenGL, Unity, Unreal, Blender (docs/frames.md)
from ._gimbal import (  # noqa: E402
    basis_change,
    change_frame,
    change_frame_euler,
    ecosystems,
    frames,
)

__all__ += ["basis_change", "change_frame", "change_frame_euler", "ecosystems", "frames"]

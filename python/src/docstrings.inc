// Docstrings of the gimbal Python module (included once, by gimbal_module.cpp).
// Kept together so help(gimbal.<function>) reads as one consistent manual; docs/python.md
// is the long form.

namespace gimbal::python {
namespace {

#define GIMBAL_SEQ_DOC                                                                        \
  "seq : str\n"                                                                               \
  "    The Euler convention, spelled as in SciPy: upper case is intrinsic (rotations about\n" \
  "    the moving axes), 'ZYX' is R = Rz(a1) @ Ry(a2) @ Rx(a3); lower case is extrinsic\n"    \
  "    (rotations about the fixed axes), 'xyz' is R = Rz(a3) @ Ry(a2) @ Rx(a1). The angles\n" \
  "    a1, a2, a3 always come in the order of the letters. All 24 sequences are accepted\n"   \
  "    (Tait-Bryan 'XYZ'... and proper Euler 'ZXZ'...), plus transforms3d's 'rzyx'\n"         \
  "    (r = rotating = intrinsic) / 'sxyz' (s = static = extrinsic) and the presets 'rpy'\n"  \
  "    (= 'xyz': roll, pitch, yaw) and 'ypr' (= 'ZYX').\n"                                    \
  "    Anything else raises ValueError listing the valid names.\n"

#define GIMBAL_ARRAY_DOC                                                                       \
  "Arrays: float64 and float32 are computed in their own precision and returned in it;\n"      \
  "integer arrays (and lists) are converted to float64; other dtypes raise ValueError. Any\n"  \
  "number of leading batch axes is allowed; a non-C-contiguous input is copied once. NaN or\n" \
  "Inf anywhere raises ValueError naming the argument and the index. Rotation matrices are\n"  \
  "row-major 3x3 acting on column vectors (v_to = R @ v_from). Angles are radians unless\n"    \
  "degrees=True.\n"

#define GIMBAL_QUAT_DOC                                                                \
  "scalar_first : bool\n"                                                              \
  "    False (default): quaternions are (x, y, z, w), as SciPy's as_quat() and ROS;\n" \
  "    True: (w, x, y, z). Hamilton product, v -> q v q*.\n"

#define GIMBAL_POLICY_DOC                                                                        \
  "tol, orthonormalize, check : the input tolerance policy (keyword-only)\n"                     \
  "    A matrix with det <= 0 or a NaN/Inf entry, and the zero quaternion, always raise\n"       \
  "    ValueError. A matrix with max |R^T R - I| or |det R - 1| above `tol`, or a quaternion\n"  \
  "    with | |q| - 1 | above `tol`, raises ValueError naming the index, the deviation and\n"    \
  "    the remedies; within `tol` it is accepted (a quaternion normalised). tol=None: 1e-5\n"    \
  "    for float64, 1e-4 for float32. orthonormalize=True replaces a matrix beyond tol by its\n" \
  "    nearest rotation (never a det <= 0 one) and normalises any quaternion. check=False\n"     \
  "    skips the test (NaN/Inf still raise) for input known to be rotations.\n"

#define GIMBAL_OUT_DOC                                                                         \
  "out : ndarray, optional\n"                                                                  \
  "    Write the result here instead of a new array: C-contiguous, writeable, the result's\n"  \
  "    shape and the computing dtype, not overlapping the input. Its content is unspecified\n" \
  "    if a ValueError is raised.\n"

#define GIMBAL_EULER_OUT_DOC                                                                      \
  "Angle ranges (primary solution): Tait-Bryan (three different axes) middle angle in\n"          \
  "[-pi/2, pi/2], proper Euler (first axis repeated) middle angle in [0, pi], outer angles in\n"  \
  "(-pi, pi]. Exact to rounding everywhere, including next to gimbal lock: the three angles\n"    \
  "reproduce the rotation within a few ulp.\n"                                                    \
  "\n"                                                                                            \
  "Gimbal lock (Tait-Bryan middle angle +-pi/2, proper Euler 0 or pi, detected when\n"            \
  "|cos(middle)| resp. |sin(middle)| read off the matrix is <= lock_tolerance): only the sum\n"   \
  "or the difference of the outer angles is defined; by default the third angle is set to 0\n"    \
  "and the first carries it (as SciPy, which also warns; gimbal does not warn, ask with\n"        \
  "return_lock=True).\n"                                                                          \
  "\n"                                                                                            \
  "Keyword-only options:\n"                                                                       \
  "alternate : bool\n"                                                                            \
  "    Return the other solution instead: Tait-Bryan middle angle pi - b, proper Euler -b,\n"     \
  "    each outer angle moved by pi, all wrapped into (-pi, pi]. Same as the primary at lock.\n"  \
  "continuous : bool\n"                                                                           \
  "    Continuity mode for time series: element i is, of all angle triples giving rotation\n"     \
  "    i, the one nearest to element i-1's angles (primary or alternate solution, each angle\n"   \
  "    moved by multiples of 2*pi, lock split evenly); angles are NOT wrapped, so a turning\n"    \
  "    series stays smooth across +-pi. The series runs along the flattened (C-order) batch\n"    \
  "    axes; element 0 is the one nearest to `previous`, or without it the primary solution\n"    \
  "    (alternate=True: the alternate one); with `tol` given the array is one series, and\n"      \
  "    elements at lock at its start take the split of the first that determines one.\n"          \
  "    With `tol` given, every output reproduces its input within tol (rotation angle) and,\n"    \
  "    near the pole, keeps within it the split nearest the previous element's: give it for\n"    \
  "    estimator output (orthonormal matrices, normalised quaternions), whose noise no\n"         \
  "    defect shows. Runs on one thread.\n"                                                       \
  "previous : array_like of shape (3,), optional\n"                                               \
  "    continuous=True only: angles (degrees if degrees=True) the series continues from.\n"       \
  "lock_split : 'third' or 'first'\n"                                                             \
  "    At gimbal lock, which outer angle (in the order of the letters) is set to 0.\n"            \
  "lock_tolerance : float, optional\n"                                                            \
  "    Lock threshold on |cos(middle)| / |sin(middle)|; default: machine epsilon of the dtype.\n" \
  "return_lock : bool\n"                                                                          \
  "    Also return the gimbal-lock details: (angles, lock), lock a gimbal.LockInfo named\n"       \
  "    tuple of arrays of shape (...) (Python scalars for a single rotation): locked (bool),\n"   \
  "    combination (int8: +1 where first + third is determined, -1 where first - third is,\n"     \
  "    0 away from lock), value (that combination's angle in (-pi, pi], degrees if\n"             \
  "    degrees=True; 0 away from lock), distance (|cos(middle)| or |sin(middle)| read off\n"      \
  "    the matrix: how far from lock).\n"

constexpr const char* kModuleDoc =
    "gimbal: Euler angles, rotation matrices and quaternions in all 24 conventions,\n"
    "exact to rounding, explicit about gimbal lock, fast on NumPy batches.\n"
    "\n"
    "    >>> import gimbal, numpy as np\n"
    "    >>> R = gimbal.euler_to_matrix([30, 20, 10], 'ZYX', degrees=True)\n"
    "    >>> gimbal.matrix_to_euler(R, 'ZYX', degrees=True)   # array([30., 20., 10.])\n"
    "\n"
    "Quaternions are (x, y, z, w) by default, as SciPy and ROS (scalar_first=True for\n"
    "w, x, y, z). Matrices and quaternions given as input are checked to tol=1e-5 (float64).\n"
    "\n"
    "Conversions: euler_to_matrix, matrix_to_euler, euler_to_quaternion, quaternion_to_euler,\n"
    "matrix_to_quaternion, quaternion_to_matrix, rotvec_to_matrix, matrix_to_rotvec, "
    "rotvec_to_quaternion,\n"
    "quaternion_to_rotvec, axis_angle_to_matrix, matrix_to_axis_angle, axis_angle_to_quaternion,\n"
    "quaternion_to_axis_angle. Toolkit: compose, inverse, apply, slerp, geodesic_distance, mean,\n"
    "euler_rate_matrix, euler_rates_to_angular_velocity, angular_velocity_to_euler_rates,\n"
    "euler_jacobian, small_angle_matrix, small_angle_error, small_angle_error_bound.\n"
    "Checks: is_rotation, nearest_rotation. Also conventions, valid_convention_names,\n"
    "batch_target. docs/python.md has the details.\n";

constexpr const char* kEulerToMatrixDoc =
    "euler_to_matrix(angles, seq, degrees=False, *, out=None) -> ndarray\n"
    "\n"
    "Rotation matrices from Euler angles.\n"
    "\n"
    "angles : array_like, shape (3,) or (..., 3)\n"
    "    (a1, a2, a3) in the order of the letters of `seq`; radians, or degrees if\n"
    "    degrees=True. Any finite values (no range restriction).\n" GIMBAL_SEQ_DOC
    "degrees : bool\n"
    "    Angles are in degrees (converted once, x * pi/180, as np.deg2rad).\n" GIMBAL_OUT_DOC
    "\n"
    "Returns: shape (3, 3) or (..., 3, 3), the dtype of `angles` (float64 for integers).\n"
    "\n" GIMBAL_ARRAY_DOC
    "\n"
    "Example: euler_to_matrix([yaw, pitch, roll], 'ZYX') == Rz(yaw) @ Ry(pitch) @ Rx(roll),\n"
    "the same as scipy Rotation.from_euler('ZYX', angles).as_matrix().\n";

constexpr const char* kEulerToQuaternionDoc =
    "euler_to_quaternion(angles, seq, degrees=False, scalar_first=False, *, continuous=False,\n"
    "              out=None) -> ndarray\n"
    "\n"
    "Unit quaternions from Euler angles, (x, y, z, w) unless scalar_first=True.\n"
    "\n"
    "angles : array_like, shape (3,) or (..., 3)\n"
    "    (a1, a2, a3) in the order of the letters of `seq`; radians unless "
    "degrees=True.\n" GIMBAL_SEQ_DOC GIMBAL_QUAT_DOC GIMBAL_OUT_DOC
    "\n"
    "continuous : bool\n"
    "    Sign continuity for time series: each quaternion after the first (flattened C\n"
    "    order) takes the sign nearest to its predecessor's instead of w >= 0.\n"
    "\n"
    "Returns: shape (4,) or (..., 4), canonical sign w >= 0 (SciPy 1.10's from_euler does\n"
    "not fix the sign: compare with it up to sign).\n"
    "\n" GIMBAL_ARRAY_DOC;

constexpr const char* kMatrixToEulerDoc =
    "matrix_to_euler(R, seq, degrees=False, *, alternate=False, continuous=False,\n"
    "                previous=None, lock_split='third', lock_tolerance=None,\n"
    "                return_lock=False, tol=None, orthonormalize=False, check=True,\n"
    "                out=None) -> ndarray | tuple\n"
    "\n"
    "Euler angles of rotation matrices, the inverse of euler_to_matrix.\n"
    "\n"
    "R : array_like, shape (3, 3) or (..., 3, 3)\n"
    "    Rotation matrices, checked under the tolerance policy below.\n" GIMBAL_SEQ_DOC
    "degrees : bool\n"
    "    Return degrees (x * 180/pi, as np.rad2deg).\n"
    "\n"
    "Returns: angles of shape (3,) or (..., 3) in the order of the letters of `seq`, the\n"
    "dtype of R; with return_lock=True the tuple (angles, lock).\n"
    "\n" GIMBAL_EULER_OUT_DOC GIMBAL_POLICY_DOC GIMBAL_OUT_DOC "\n" GIMBAL_ARRAY_DOC;

constexpr const char* kQuaternionToEulerDoc =
    "quaternion_to_euler(q, seq, degrees=False, scalar_first=False, *, alternate=False,\n"
    "              continuous=False, previous=None, lock_split='third', lock_tolerance=None,\n"
    "              return_lock=False, tol=None, orthonormalize=False, check=True,\n"
    "              out=None) -> ndarray | tuple\n"
    "\n"
    "Euler angles of quaternions (through the rotation matrix, so the same angles and lock\n"
    "decisions as matrix_to_euler(quaternion_to_matrix(q), ...)).\n"
    "\n"
    "q : array_like, shape (4,) or (..., 4)\n"
    "    Quaternions, (x, y, z, w) unless scalar_first=True; within tol of unit norm they\n"
    "    are normalised, beyond it refused (tolerance policy below).\n" GIMBAL_SEQ_DOC
        GIMBAL_QUAT_DOC
    "\n"
    "Returns: angles of shape (3,) or (..., 3), the dtype of q; with return_lock=True the\n"
    "tuple (angles, lock).\n"
    "\n" GIMBAL_EULER_OUT_DOC GIMBAL_POLICY_DOC GIMBAL_OUT_DOC "\n" GIMBAL_ARRAY_DOC;

constexpr const char* kMatrixToQuaternionDoc =
    "matrix_to_quaternion(R, scalar_first=False, *, continuous=False, tol=None,\n"
    "               orthonormalize=False, check=True, out=None) -> ndarray\n"
    "\n"
    "Unit quaternions of rotation matrices, (x, y, z, w) unless scalar_first=True\n"
    "(Shepperd's method, stable at 180 degrees).\n"
    "\n"
    "R : array_like, shape (3, 3) or (..., 3, 3)\n"
    "    Rotation matrices, checked under the tolerance policy.\n" GIMBAL_QUAT_DOC
    "continuous : bool\n"
    "    Sign continuity for time series (as euler_to_quaternion) instead of w >= "
    "0.\n" GIMBAL_POLICY_DOC GIMBAL_OUT_DOC
    "\n"
    "Returns: shape (4,) or (..., 4), normalised, canonical sign w >= 0 (SciPy 1.10's\n"
    "from_matrix does not fix the sign).\n"
    "\n" GIMBAL_ARRAY_DOC;

constexpr const char* kQuaternionToMatrixDoc =
    "quaternion_to_matrix(q, scalar_first=False, *, tol=None, orthonormalize=False, check=True,\n"
    "               out=None) -> ndarray\n"
    "\n"
    "Rotation matrices of quaternions, (x, y, z, w) unless scalar_first=True.\n"
    "\n"
    "q : array_like, shape (4,) or (..., 4)\n"
    "    Quaternions; within tol of unit norm normalised, beyond it refused.\n" GIMBAL_QUAT_DOC
        GIMBAL_POLICY_DOC GIMBAL_OUT_DOC
    "\n"
    "Returns: shape (3, 3) or (..., 3, 3).\n"
    "\n" GIMBAL_ARRAY_DOC;

constexpr const char* kIsRotationDoc =
    "is_rotation(R, tol=None) -> bool | ndarray\n"
    "\n"
    "Whether each R is a rotation: finite, max |R^T R - I| <= tol entry-wise and\n"
    "|det R - 1| <= tol.\n"
    "\n"
    "R : array_like, shape (3, 3) or (..., 3, 3)\n"
    "tol : float, optional\n"
    "    Default 1e-9 for float64 (and integer) input, 1e-4 for float32: far above rounding,\n"
    "    far below a visibly wrong matrix.\n"
    "\n"
    "Returns: a bool for one matrix, a bool array of shape (...) otherwise. NaN/Inf entries\n"
    "give False (no error: answering is this function's job). Shape and dtype errors raise\n"
    "ValueError as elsewhere.\n";

constexpr const char* kNearestRotationDoc =
    "nearest_rotation(R) -> ndarray\n"
    "\n"
    "The rotation nearest to each 3x3 matrix in Frobenius norm (Bar-Itzhack's quaternion\n"
    "method: exact, also for det R < 0, where it is not the polar factor). The same as the\n"
    "SVD answer U @ diag(1, 1, det(U V^T)) @ V^T.\n"
    "\n"
    "R : array_like, shape (3, 3) or (..., 3, 3), finite (NaN/Inf raise ValueError).\n"
    "\n"
    "Returns: shape (3, 3) or (..., 3, 3), the dtype of R.\n";

#undef GIMBAL_SEQ_DOC
#undef GIMBAL_ARRAY_DOC
#undef GIMBAL_QUAT_DOC
#undef GIMBAL_POLICY_DOC
#undef GIMBAL_OUT_DOC
#undef GIMBAL_EULER_OUT_DOC

}  // namespace
}  // namespace gimbal::python

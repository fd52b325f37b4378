// Docstrings of the toolkit functions (included by bind_rotvec.cpp, bind_toolkit.cpp and
// bind_kinematics.cpp; inline, so that each uses its own). docs/python.md, "Toolkit", is the long
// form.

namespace gimbal::python {

#define GIMBAL_TK_ROT                                                                          \
  "Rotation arguments are (..., 3, 3) matrices or (..., 4) quaternions, (x, y, z, w) unless\n" \
  "scalar_first=True; the result comes back in the same form. Batch axes broadcast as\n"       \
  "NumPy's. Input rotations go through the tolerance policy (keyword-only tol=None: 1e-5\n"    \
  "float64 / 1e-4 float32 on max |R^T R - I|, |det R - 1| or | |q| - 1 |; det <= 0, NaN and\n" \
  "the zero quaternion always raise ValueError; orthonormalize=True projects; check=False\n"   \
  "skips). float32 only when every argument is float32, else float64.\n"

#define GIMBAL_TK_OUT                                                                         \
  "out=None: an array of the result's exact shape and dtype, C-contiguous, not overlapping\n" \
  "an input, to write into; it is returned (docs/python.md, \"out=\").\n"

#define GIMBAL_TK_ANGLES                                                                       \
  "angles : (..., 3) Euler angles in the order of the letters of `seq` (radians), in any of\n" \
  "    the 24 conventions (see help(gimbal.euler_to_matrix) for `seq`).\n"

inline constexpr const char* kRotvecToMatrixDoc =
    "rotvec_to_matrix(rotvec, degrees=False, *, out=None) -> ndarray\n\n"
    "Rotation matrices (..., 3, 3) of rotation vectors (..., 3): axis times angle (radians, or\n"
    "degrees if degrees=True), as SciPy's Rotation.from_rotvec(...).as_matrix(). Exact near\n"
    "zero (series for sin(t/2)/t); the zero vector is the identity.\n" GIMBAL_TK_OUT;
inline constexpr const char* kRotvecToQuaternionDoc =
    "rotvec_to_quaternion(rotvec, degrees=False, scalar_first=False, *, continuous=False,\n"
    "                     out=None) -> ndarray\n\n"
    "Unit quaternions (..., 4), (x, y, z, w) unless scalar_first=True, of rotation vectors,\n"
    "canonical sign w >= 0, or with continuous=True each one nearest in sign to its\n"
    "predecessor (flattened C order).\n" GIMBAL_TK_OUT;
inline constexpr const char* kMatrixToRotvecDoc =
    "matrix_to_rotvec(R, degrees=False, *, tol=None, orthonormalize=False, check=True,\n"
    "                 out=None) -> ndarray\n\n"
    "Rotation vectors (..., 3), norm in [0, pi], of rotation matrices (..., 3, 3), as SciPy's\n"
    "as_rotvec(). At 180 degrees either of the two opposite vectors is correct.\n" GIMBAL_TK_ROT
        GIMBAL_TK_OUT;
inline constexpr const char* kQuaternionToRotvecDoc =
    "quaternion_to_rotvec(q, degrees=False, scalar_first=False, *, tol=None, "
    "orthonormalize=False,\n"
    "               check=True, out=None) -> ndarray\n\n"
    "Rotation vectors (..., 3), norm in [0, pi], of quaternions (..., 4).\n" GIMBAL_TK_ROT
        GIMBAL_TK_OUT;
inline constexpr const char* kAxisAngleToMatrixDoc =
    "axis_angle_to_matrix(axis, angle, degrees=False, *, out=None) -> ndarray\n\n"
    "Rotation matrices of the right-handed rotations by `angle` (...) about `axis` (..., 3),\n"
    "which need not be unit (a zero axis raises ValueError). axis and angle "
    "broadcast.\n" GIMBAL_TK_OUT;
inline constexpr const char* kAxisAngleToQuaternionDoc =
    "axis_angle_to_quaternion(axis, angle, degrees=False, scalar_first=False, *, "
    "continuous=False,\n"
    "                         out=None) -> ndarray\n\n"
    "Unit quaternions (..., 4) of axis-angle rotations (see axis_angle_to_matrix).\n" GIMBAL_TK_OUT;
inline constexpr const char* kMatrixToAxisAngleDoc =
    "matrix_to_axis_angle(R, degrees=False, *, tol=None, orthonormalize=False, check=True)\n"
    "    -> (axis, angle)\n\n"
    "Unit axes (..., 3) and angles (...) in [0, pi] of rotation matrices; the identity gives\n"
    "axis +x and angle 0. The angle is 2 atan2(|v|, |w|), accurate near 0 and near "
    "pi.\n" GIMBAL_TK_ROT;
inline constexpr const char* kQuaternionToAxisAngleDoc =
    "quaternion_to_axis_angle(q, degrees=False, scalar_first=False, *, tol=None, "
    "orthonormalize=False,\n"
    "                   check=True) -> (axis, angle)\n\n"
    "Unit axes (..., 3) and angles (...) in [0, pi] of quaternions.\n" GIMBAL_TK_ROT;
inline constexpr const char* kComposeDoc =
    "compose(a, b, scalar_first=False, *, continuous=False, tol=None, orthonormalize=False,\n"
    "        check=True, out=None) -> ndarray\n\n"
    "a_from_c = compose(a_from_b, b_from_c): b applied first, then a; the matrix product a @ b\n"
    "or the Hamilton product a * b. SciPy: (Rotation(a) * Rotation(b)). Quaternion results\n"
    "have w >= 0 (continuous=True: sign nearest to the predecessor's).\n" GIMBAL_TK_ROT
        GIMBAL_TK_OUT;
inline constexpr const char* kInverseDoc =
    "inverse(r, scalar_first=False, *, tol=None, orthonormalize=False, check=True, out=None)\n"
    "    -> ndarray\n\n"
    "The inverse rotations: the transpose of a matrix, the conjugate of a quaternion (w >= 0).\n"
    "SciPy: Rotation.inv().\n" GIMBAL_TK_ROT GIMBAL_TK_OUT;
inline constexpr const char* kApplyDoc =
    "apply(r, vectors, scalar_first=False, *, inverse=False, tol=None, orthonormalize=False,\n"
    "      check=True, out=None) -> ndarray\n\n"
    "The vectors (..., 3) rotated by r: v_to = R @ v_from (active; the same as the vector's\n"
    "coordinates in the frame R maps to). inverse=True applies r^-1. Rotations and vectors\n"
    "broadcast against each other: one rotation and many vectors, or many of each.\n"
    "SciPy: Rotation.apply(vectors, inverse=...).\n" GIMBAL_TK_ROT GIMBAL_TK_OUT;
inline constexpr const char* kSlerpDoc =
    "slerp(r0, r1, t, scalar_first=False, *, continuous=False, tol=None, orthonormalize=False,\n"
    "      check=True) -> ndarray\n\n"
    "Spherical linear interpolation from r0 (t = 0) to r1 (t = 1) along the shorter arc, at\n"
    "constant angular speed: r0 (r0^-1 r1)^t. r0, r1 and t (...) broadcast; t outside [0, 1]\n"
    "extrapolates. Accurate when r0 and r1 are nearly equal. SciPy: Slerp(times, "
    "rotations).\n" GIMBAL_TK_ROT;
inline constexpr const char* kGeodesicDistanceDoc =
    "geodesic_distance(a, b, scalar_first=False, degrees=False, *, tol=None,\n"
    "                  orthonormalize=False, check=True, out=None) -> ndarray | float\n\n"
    "The angle in [0, pi] of the rotation a^-1 b taking a to b (the geodesic distance on SO(3);\n"
    "Eigen's angularDistance, SciPy's (a.inv() * b).magnitude()). Sign-independent for\n"
    "quaternions; accurate near 0 and near pi (atan2, not acos).\n" GIMBAL_TK_ROT GIMBAL_TK_OUT;
inline constexpr const char* kMeanDoc =
    "mean(r, weights=None, scalar_first=False, *, tol=None, orthonormalize=False, check=True,\n"
    "     out=None) -> ndarray\n\n"
    "The chordal L2 mean of all rotations in r (over every batch axis): the rotation nearest\n"
    "in Frobenius norm to the weighted average of the matrices, which is what SciPy's\n"
    "Rotation.mean returns. weights: one non-negative number per rotation (shape of the batch\n"
    "axes). Returns one (3, 3) matrix or (4,) quaternion (w >= 0).\n" GIMBAL_TK_ROT GIMBAL_TK_OUT;
inline constexpr const char* kEulerRateMatrixDoc =
    "euler_rate_matrix(angles, seq, frame='body', *, inverse=False) -> ndarray\n\n"
    "The matrix W (..., 3, 3) with omega = W @ (d a1/dt, d a2/dt, d a3/dt), omega in the body\n"
    "frame (what a body-mounted gyro measures, R^T dR/dt = [omega]x) or the world frame\n"
    "(frame='world' or 'fixed': dR/dt R^T = [omega]x), R = euler_to_matrix(angles, seq).\n"
    "Column i is the unit axis of angle i written in that frame. inverse=True returns the\n"
    "rates-from-omega matrix (minimum-norm inverse at gimbal lock, never Inf).\n" GIMBAL_TK_ANGLES;
inline constexpr const char* kEulerRatesToAngularVelocityDoc =
    "euler_rates_to_angular_velocity(angles, rates, seq, frame='body') -> ndarray\n\n"
    "Angular velocity (..., 3) from Euler angles and their time derivatives (..., 3), in any\n"
    "convention, omega in the body or world frame (see euler_rate_matrix). Units: rates in\n"
    "rad per unit time give omega in rad per unit time.\n" GIMBAL_TK_ANGLES;
inline constexpr const char* kAngularVelocityToEulerRatesDoc =
    "angular_velocity_to_euler_rates(angles, omega, seq, frame='body', *,\n"
    "                                return_singular=False) -> ndarray | (ndarray, singular)\n\n"
    "Euler-angle rates (..., 3) from the angular velocity (..., 3). The map has determinant\n"
    "+-cos(a2) (Tait-Bryan) or +-sin(a2) (proper), so the rates grow as 1/|det| near gimbal\n"
    "lock; where |det| <= machine epsilon (`singular`, returned with return_singular=True)\n"
    "the minimum-norm rates are returned (the shared outer rate split equally).\n" GIMBAL_TK_ANGLES;
inline constexpr const char* kEulerJacobianDoc =
    "euler_jacobian(angles, seq) -> ndarray\n\n"
    "The derivatives of R = euler_to_matrix(angles, seq) with respect to the three angles:\n"
    "shape (..., 3, 3, 3), [..., i, :, :] = dR / d a_i = [c_i]x R with c_i the world-frame\n"
    "axis of angle i.\n" GIMBAL_TK_ANGLES;
inline constexpr const char* kSmallAngleMatrixDoc =
    "small_angle_matrix(angles, seq, order=1, degrees=False) -> ndarray\n\n"
    "Small-angle approximations (..., 3, 3) of euler_to_matrix(angles, seq) (the KITECH\n"
    "tutorial's section 4, corrected): order=1, I + [sum a_i e_i]x (the same for every\n"
    "convention pairing the same angle with the same axis); order=2, the product of the three\n"
    "(I + a_i [e_i]x) in the convention's order (cos ~ 1, sin ~ a, products kept). Both are\n"
    "off by O(|angles|^2); small_angle_error_bound bounds the error a priori.\n" GIMBAL_TK_ANGLES;
inline constexpr const char* kSmallAngleErrorBoundDoc =
    "small_angle_error_bound(angles, seq, order=1, degrees=False) -> ndarray | float\n\n"
    "An a-priori upper bound on the Frobenius distance between small_angle_matrix(angles, seq,\n"
    "order) and the exact matrix, valid for all angles (the smaller of a telescoping and a\n"
    "Taylor bound; docs/toolkit.md, \"Small angles\").\n" GIMBAL_TK_ANGLES;
inline constexpr const char* kSmallAngleErrorDoc =
    "small_angle_error(angles, seq, order=1, degrees=False) -> ndarray | float\n\n"
    "The Frobenius distance between small_angle_matrix(angles, seq, order) and the exact\n"
    "matrix, computed in the dtype.\n" GIMBAL_TK_ANGLES;

#undef GIMBAL_TK_ROT
#undef GIMBAL_TK_ANGLES
#undef GIMBAL_TK_OUT

}  // namespace gimbal::python

// Docstrings of the pose functions (included once, by bind_pose.cpp). docs/poses.md, "Python",
// is the long form.

namespace gimbal::python {
namespace {

#define GIMBAL_POSE_IN                                                                           \
  "Poses are (..., 4, 4) row-major rigid transforms [R t; 0 0 0 1] (x_parent = R x_child + t,\n" \
  "as SciPy's RigidTransform.as_matrix()); batch axes broadcast as NumPy's. Input poses are\n"   \
  "checked (keyword-only tol=None: 1e-5 float64 / 1e-4 float32): every entry finite, the\n"      \
  "bottom row 0 0 0 1 within tol, the rotation block under the rotation policy (det <= 0\n"      \
  "always raises; orthonormalize=True projects the block; check=False skips the bottom row\n"    \
  "and the block's tolerance). A bad pose raises ValueError with its index and the entry.\n"

constexpr const char* kPoseFromComponentsDoc =
    "pose_from_components(translation, rotation, *, scalar_first=False, tol=None,\n"
    "                     orthonormalize=False, check=True) -> ndarray\n\n"
    "(..., 4, 4) poses [R t; 0 0 0 1] from translations (..., 3) and rotations: (..., 3, 3)\n"
    "matrices or (..., 4) quaternions ((x, y, z, w) unless scalar_first=True), under the\n"
    "rotation tolerance policy. As SciPy's RigidTransform.from_components(t, r).as_matrix().\n";
constexpr const char* kPoseToComponentsDoc =
    "pose_to_components(pose, *, rotation='matrix', scalar_first=False, tol=None,\n"
    "                   orthonormalize=False, check=True) -> (translation, rotation)\n\n"
    "Translations (..., 3) and rotations of poses: (..., 3, 3) matrices, or with\n"
    "rotation='quat' (..., 4) quaternions in canonical sign (w >= 0). " GIMBAL_POSE_IN;
#define GIMBAL_POSE_OUT                                                                       \
  "out=None: an array of the result's exact shape and dtype, C-contiguous, not overlapping\n" \
  "an input, to write into; it is returned (docs/python.md, \"out=\").\n"

constexpr const char* kPoseComposeDoc =
    "pose_compose(a, b, *, tol=None, orthonormalize=False, check=True, out=None) -> ndarray\n\n"
    "a @ b: b first, then a (a_from_c = a_from_b @ b_from_c), [Ra Rb, Ra tb + "
    "ta].\n" GIMBAL_POSE_IN GIMBAL_POSE_OUT;
constexpr const char* kPoseInverseDoc =
    "pose_inverse(pose, *, tol=None, orthonormalize=False, check=True, out=None) -> ndarray\n\n"
    "child_from_parent of parent_from_child: [R^T, -R^T t].\n" GIMBAL_POSE_IN GIMBAL_POSE_OUT;
constexpr const char* kPoseApplyDoc =
    "pose_apply(pose, points, *, direction=False, inverse=False, tol=None,\n"
    "           orthonormalize=False, check=True, out=None) -> ndarray\n\n"
    "R x + t for points (..., 3); with direction=True R x (directions ignore the translation);\n"
    "with inverse=True the inverse pose is applied. One pose for many points is checked "
    "once.\n" GIMBAL_POSE_IN GIMBAL_POSE_OUT;
constexpr const char* kPoseMeanDoc =
    "pose_mean(pose, weights=None, *, tol=None, orthonormalize=False, check=True) -> ndarray\n\n"
    "The (weighted) mean of N poses (N, 4, 4) (the batch axes flattened): the rotation is the\n"
    "chordal L2 mean of the rotation blocks (the nearest rotation to sum w R / sum w, the same\n"
    "as gimbal.mean of their quaternions and SciPy's Rotation.mean), the translation\n"
    "sum w t / sum w; one (4, 4) pose, as SciPy's RigidTransform.mean(weights). weights: N\n"
    "numbers, finite and >= 0, not all 0. One pass over the poses.\n" GIMBAL_POSE_IN;
constexpr const char* kPoseInterpolateDoc =
    "pose_interpolate(a, b, s, *, method='sclerp', tol=None, orthonormalize=False, check=True)\n"
    "    -> ndarray\n\n"
    "Poses between a (s = 0) and b (s = 1), exact at both ends. method='sclerp': the screw\n"
    "motion a exp(s log(a^-1 b)) (dual-quaternion ScLERP, pytransform3d's transform_sclerp);\n"
    "'decoupled': slerp of the rotation, straight line of the translation.\n" GIMBAL_POSE_IN;
constexpr const char* kPoseInterpolateSeriesDoc =
    "pose_interpolate_series(times, poses, new_times, *, method='sclerp', tol=None,\n"
    "                        orthonormalize=False, check=True) -> ndarray\n\n"
    "Poses (..., 4, 4) at new_times (any shape) of the series (times (N,), strictly increasing;\n"
    "poses (N, 4, 4)), interpolated between the two samples that bracket each time (method as\n"
    "pose_interpolate); a sample's own time gives the sample exactly. Times outside\n"
    "[times[0], times[-1]] raise ValueError (no extrapolation). float64.\n";
constexpr const char* kPoseToDualQuaternionDoc =
    "pose_to_dual_quaternion(pose, *, scalar_first=False, tol=None, orthonormalize=False,\n"
    "                        check=True) -> ndarray\n\n"
    "Unit dual quaternions (..., 8): the real part q_r (the rotation, w >= 0) then the dual part\n"
    "q_d = (1/2) (0, t) q_r, each (x, y, z, w) as SciPy's as_dual_quat, or (w, x, y, z) with\n"
    "scalar_first=True as pytransform3d.\n" GIMBAL_POSE_IN;
constexpr const char* kDualQuaternionToPoseDoc =
    "dual_quaternion_to_pose(dual_quaternion, *, scalar_first=False, tol=None,\n"
    "                        orthonormalize=False, check=True) -> ndarray\n\n"
    "(..., 4, 4) poses of dual quaternions (..., 8) laid out as pose_to_dual_quaternion's. The\n"
    "real part is under the quaternion policy (| |q_r| - 1 | <= tol, then normalised); the\n"
    "parts must be orthogonal, |q_r . q_d| <= tol (1 + |q_d|), or orthonormalize=True projects\n"
    "the dual part.\n";
constexpr const char* kPoseToExpCoordsDoc =
    "pose_to_exp_coords(pose, *, order='omega_v', tol=None, orthonormalize=False, check=True)\n"
    "    -> ndarray\n\n"
    "Exponential coordinates (..., 6) of poses, log(T) = (omega, v) with omega the rotation\n"
    "vector (|omega| <= pi) and t = J_l(omega) v: SciPy's as_exp_coords order; order='v_omega'\n"
    "gives Sophus's and manif's (v, omega).\n" GIMBAL_POSE_IN;
constexpr const char* kExpCoordsToPoseDoc =
    "exp_coords_to_pose(exp_coords, *, order='omega_v') -> ndarray\n\n"
    "(..., 4, 4) poses exp(xi) of exponential coordinates (..., 6), (omega, v) unless\n"
    "order='v_omega': R = exp([omega]x), t = J_l(omega) v (any |omega|).\n";
constexpr const char* kPoseToScrewDoc =
    "pose_to_screw(pose, *, tol=None, orthonormalize=False, check=True)\n"
    "    -> (point, direction, pitch, angle)\n\n"
    "Screw parameters (pytransform3d's q, s, h, theta): the axis point nearest the origin\n"
    "(..., 3), its unit direction (..., 3), the pitch (...) and the angle in [0, pi] (...). A\n"
    "pure translation has pitch inf and angle |t|.\n" GIMBAL_POSE_IN;
constexpr const char* kScrewToPoseDoc =
    "screw_to_pose(point, direction, pitch, angle) -> ndarray\n\n"
    "(..., 4, 4) poses of screw parameters: rotate by angle about the line through point along\n"
    "direction (normalised here) and slide pitch * angle along it; pitch=inf: translate by\n"
    "angle * direction.\n";
constexpr const char* kSe3AdjointDoc =
    "se3_adjoint(pose, *, order='omega_v', tol=None, orthonormalize=False, check=True) -> "
    "ndarray\n\n"
    "(..., 6, 6) adjoints Ad_T with exp(Ad_T xi) = T exp(xi) T^-1: [[R, 0], [[t]x R, R]] in\n"
    "(omega, v) order, [[R, [t]x R], [0, R]] with order='v_omega'.\n" GIMBAL_POSE_IN;
constexpr const char* kSe3JacobianDoc =
    "se3_{left,right}_jacobian[_inverse](exp_coords, *, order='omega_v') -> ndarray\n\n"
    "(..., 6, 6) Jacobians of SE(3) at exponential coordinates (..., 6): right J_r with\n"
    "exp(xi + d) = exp(xi) exp(J_r d), left J_l with exp(xi + d) = exp(J_l d) exp(xi), to first\n"
    "order; rows and columns in `order`. docs/poses.md, \"Lie groups\".\n";
constexpr const char* kSo3JacobianDoc =
    "so3_{left,right}_jacobian[_inverse](rotvec) -> ndarray\n\n"
    "(..., 3, 3) Jacobians of SO(3) at rotation vectors (..., 3): J_l = I + (1 - cos t)/t^2 W +\n"
    "(t - sin t)/t^3 W^2, J_r = J_l^T, accurate to rounding at every angle (series near 0).\n";

#undef GIMBAL_POSE_IN

}  // namespace
}  // namespace gimbal::python

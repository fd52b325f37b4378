#pragma once
// Lie-group calculus of SE(3): exp/log of twists, adjoint, left and right Jacobians and their
// inverses, plus and minus on both sides. Twists are (omega, v) here (core/twist.hpp);
// docs/poses.md, "Lie groups", compares Sophus, manif and GTSAM.

#include <cmath>

#include "gimbal/core/mat3.hpp"
#include "gimbal/core/mat6.hpp"
#include "gimbal/core/pose.hpp"
#include "gimbal/core/rotation_vector.hpp"
#include "gimbal/core/twist.hpp"
#include "gimbal/ops/distance.hpp"
#include "gimbal/ops/skew.hpp"
#include "gimbal/ops/so3.hpp"

namespace gimbal {

/// exp(xi) for xi = (omega, v): R = exp([omega]x), t = J_l(omega) v ([11], eq. 7.83).
template <class T>
[[nodiscard]] inline Pose<T> se3_exp(const Twist<T>& xi) noexcept {
  const RotationVector<T> w(xi.omega());
  return Pose<T>(so3_exp(w), so3_left_jacobian(w) * xi.v());
}

/// log(T) = (omega, v): omega = log(R) (norm in [0, pi]), v = J_l(omega)^-1 t.
template <class T>
[[nodiscard]] inline Twist<T> se3_log(const Pose<T>& pose) noexcept {
  const RotationVector<T> w = so3_log(pose.rotation());
  return Twist<T>::from_omega_v(w.vector(), so3_left_jacobian_inverse(w) * pose.translation());
}

/// The adjoint Ad_T with exp(Ad_T xi) = T exp(xi) T^-1, in (omega, v) order:
/// [[R, 0], [[t]x R, R]] ([11], eq. 7.89, rows and columns in our order).
template <class T>
[[nodiscard]] inline Mat6<T> se3_adjoint(const Pose<T>& pose) noexcept {
  const Mat3<T>& R = pose.rotation();
  return Mat6<T>::from_blocks(R, Mat3<T>{}, skew(pose.translation()) * R, R);
}

namespace detail {

/// The block Q(omega, v) of the SE(3) left Jacobian ([11], eq. 7.86b, rho = v, phi = omega):
/// Q = V/2 + f_3 (W V + V W + W V W) + f_4 (W W V + V W W - 3 W V W)
///         + (f_4 - 3 f_5)/2 (W V W W + W W V W),  W = [omega]x, V = [v]x.
template <class T>
[[nodiscard]] inline Mat3<T> se3_jacobian_q(const Twist<T>& xi) noexcept {
  const T theta = RotationVector<T>(xi.omega()).angle();
  const Mat3<T> W = skew(xi.omega());
  const Mat3<T> V = skew(xi.v());
  const Mat3<T> WV = W * V;
  const Mat3<T> VW = V * W;
  const Mat3<T> WVW = WV * W;
  const Mat3<T> WW = W * W;
  const T f3 = lie_coefficient(3, theta);
  const T f4 = lie_coefficient(4, theta);
  const T f5 = lie_coefficient(5, theta);
  return T(0.5) * V + f3 * (WV + VW + WVW) + f4 * (WW * V + V * WW - T(3) * WVW) +
         (T(0.5) * (f4 - T(3) * f5)) * (WVW * W + W * WVW);
}

}  // namespace detail

/// The left Jacobian of SE(3) in (omega, v) order: [[J_l(omega), 0], [Q, J_l(omega)]]
/// ([11], eq. 7.85); exp(xi + d) = exp(J_l(xi) d) exp(xi) to first order in d.
template <class T>
[[nodiscard]] inline Mat6<T> se3_left_jacobian(const Twist<T>& xi) noexcept {
  const Mat3<T> J = so3_left_jacobian(RotationVector<T>(xi.omega()));
  return Mat6<T>::from_blocks(J, Mat3<T>{}, detail::se3_jacobian_q(xi), J);
}

/// The inverse: [[J^-1, 0], [-J^-1 Q J^-1, J^-1]] ([11], eq. 7.95); |omega| < 2 pi.
template <class T>
[[nodiscard]] inline Mat6<T> se3_left_jacobian_inverse(const Twist<T>& xi) noexcept {
  const Mat3<T> Ji = so3_left_jacobian_inverse(RotationVector<T>(xi.omega()));
  const Mat3<T> Q = detail::se3_jacobian_q(xi);
  return Mat6<T>::from_blocks(Ji, Mat3<T>{}, T(-1) * (Ji * Q * Ji), Ji);
}

/// The right Jacobian J_r(xi) = J_l(-xi) ([12], eq. 179): exp(xi + d) = exp(xi) exp(J_r d).
template <class T>
[[nodiscard]] inline Mat6<T> se3_right_jacobian(const Twist<T>& xi) noexcept {
  return se3_left_jacobian(-xi);
}

/// J_r(xi)^-1 = J_l(-xi)^-1.
template <class T>
[[nodiscard]] inline Mat6<T> se3_right_jacobian_inverse(const Twist<T>& xi) noexcept {
  return se3_left_jacobian_inverse(-xi);
}

/// T (+) d = T exp(d): a body-frame perturbation (Sophus's and GTSAM's retract with Expmap,
/// manif's rplus).
template <class T>
[[nodiscard]] inline Pose<T> se3_plus_right(const Pose<T>& pose, const Twist<T>& d) noexcept {
  return pose * se3_exp(d);
}
/// d (+) T = exp(d) T: a world-frame perturbation (manif's lplus).
template <class T>
[[nodiscard]] inline Pose<T> se3_plus_left(const Pose<T>& pose, const Twist<T>& d) noexcept {
  return se3_exp(d) * pose;
}
/// T1 (-) T0 = log(T0^-1 T1): the d with se3_plus_right(T0, d) = T1.
template <class T>
[[nodiscard]] inline Twist<T> se3_minus_right(const Pose<T>& T1, const Pose<T>& T0) noexcept {
  return se3_log(T0.inverse() * T1);
}
/// log(T1 T0^-1): the d with se3_plus_left(T0, d) = T1.
template <class T>
[[nodiscard]] inline Twist<T> se3_minus_left(const Pose<T>& T1, const Pose<T>& T0) noexcept {
  return se3_log(T1 * T0.inverse());
}

/// True when a's and b's rotations are at most `angle_tol` radians apart (geodesic distance)
/// and their translations at most `translation_tol` (Euclidean distance).
template <class T>
[[nodiscard]] inline bool approx_equal(const Pose<T>& a, const Pose<T>& b, T angle_tol,
                                       T translation_tol) noexcept {
  const Vec3<T> d = a.translation() - b.translation();
  return geodesic_distance(a.rotation(), b.rotation()) <= angle_tol && norm(d) <= translation_tol;
}

}  // namespace gimbal

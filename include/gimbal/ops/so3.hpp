#pragma once
// Lie-group calculus of SO(3): exp/log, adjoint, left and right Jacobians and their inverses,
// plus and minus on both sides. Conventions beside Sophus's, manif's and GTSAM's in
// docs/poses.md, "Lie groups".

#include <cmath>

#include "gimbal/convert/axis_angle.hpp"
#include "gimbal/core/mat3.hpp"
#include "gimbal/core/rotation_vector.hpp"
#include "gimbal/core/vec3.hpp"
#include "gimbal/ops/skew.hpp"

namespace gimbal {

namespace detail {

/// Below this angle the Lie coefficients are summed as their Taylor series, above it taken
/// from the closed forms. At 2 the closed forms cancel at most a factor 8 (f_5: 0.0076 from
/// terms of size 0.06); the series' 13 terms leave a tail below 4^13 / 28! = 2e-22 there.
template <class T>
inline constexpr T kLieSeriesCutoff = T(2);

/// f_m(theta) = sum_k (-1)^k theta^(2k) / (2k + m)!, the coefficient family of every SO(3) and
/// SE(3) formula here ([11], sec. 7.1): f_2 = (1 - cos t) / t^2, f_3 = (t - sin t) / t^3,
/// f_4 = (t^2/2 + cos t - 1) / t^4, f_5 = (sin t - t + t^3/6) / t^5. Accurate to rounding at
/// every angle: the series below kLieSeriesCutoff (the closed forms cancel there), the
/// closed forms, written without 1 - cos, above.
template <class T>
[[nodiscard]] inline T lie_coefficient(int m, T theta) noexcept {
  const T t2 = theta * theta;
  if (std::abs(theta) < kLieSeriesCutoff<T>) {
    // Horner from the 13th term down: term k is (-1)^k t^(2k) / (2k+m)!, so the ratio of term
    // k+1 to term k is -t^2 / ((2k+m+1)(2k+m+2)).
    T s = T(1);
    for (int k = 12; k >= 1; --k) s = T(1) - t2 * s / (T(2 * k + m - 1) * T(2 * k + m));
    T inv_factorial = T(1);
    for (int j = 2; j <= m; ++j) inv_factorial /= T(j);
    return s * inv_factorial;
  }
  const T half_sin = std::sin(theta / T(2));
  const T one_minus_cos = T(2) * half_sin * half_sin;  // 1 - cos t without cancellation
  switch (m) {
    case 2:
      return one_minus_cos / t2;
    case 3:
      return (theta - std::sin(theta)) / (t2 * theta);
    case 4:
      return (t2 / T(2) - one_minus_cos) / (t2 * t2);
    default:  // 5
      return (std::sin(theta) - theta + t2 * theta / T(6)) / (t2 * t2 * theta);
  }
}

/// g(theta) = (1 - (theta/2) cot(theta/2)) / theta^2, the coefficient of [w]x^2 in J_l^-1
/// ([11], eq. 7.45): with x = theta/2, g = h(x) / (4 sinc x), h(x) = (sin x - x cos x) / x^3
/// = sum_{k>=1} (-1)^(k+1) 2k x^(2k-2) / (2k+1)!, summed below x = 1 (tail < 22 / 23! = 9e-22)
/// and closed above (cancelling at most a factor 3 at x = 1). 1/12 at 0; singular at 2 pi.
template <class T>
[[nodiscard]] inline T inverse_jacobian_coefficient(T theta) noexcept {
  const T x = theta / T(2);
  T h;
  if (std::abs(x) < T(1)) {
    const T x2 = x * x;
    h = T(0);
    T factorial = T(1);  // (2k+1)!
    T power = T(1);      // x^(2k-2)
    T sign = T(1);
    for (int k = 1; k <= 10; ++k) {
      factorial *= T(2 * k) * T(2 * k + 1);
      h += sign * T(2 * k) * power / factorial;
      power *= x2;
      sign = -sign;
    }
  } else {
    h = (std::sin(x) - x * std::cos(x)) / (x * x * x);
  }
  const T sinc = x == T(0) ? T(1) : std::sin(x) / x;
  return h / (T(4) * sinc);
}

}  // namespace detail

/// exp([w]x): the rotation by |w| radians about w (Rodrigues), as to_matrix(RotationVector).
template <class T>
[[nodiscard]] inline Mat3<T> so3_exp(const RotationVector<T>& w) noexcept {
  return to_matrix(w);
}

/// log(R): the rotation vector of R, of norm in [0, pi] (through the stable matrix ->
/// quaternion, accurate near 0 and near pi). At exactly pi the two opposite vectors are both
/// logarithms; the one of the canonical quaternion is returned.
template <class T>
[[nodiscard]] inline RotationVector<T> so3_log(const Mat3<T>& R) noexcept {
  return to_rotation_vector(R);
}

/// The adjoint of SO(3) on rotation vectors: Ad_R w = R w, since R exp([w]x) R^T = exp([R w]x).
template <class T>
[[nodiscard]] constexpr Mat3<T> so3_adjoint(const Mat3<T>& R) noexcept {
  return R;
}

/// The left Jacobian J_l(w) = I + f_2 [w]x + f_3 [w]x^2 ([11], eq. 7.37):
/// exp([w + d]x) = exp([J_l(w) d]x) exp([w]x) to first order in d. Also the V of the SE(3)
/// exponential (t = J_l(omega) v).
template <class T>
[[nodiscard]] inline Mat3<T> so3_left_jacobian(const RotationVector<T>& w) noexcept {
  const T theta = w.angle();
  const Mat3<T> W = skew(w.vector());
  return Mat3<T>::identity() + detail::lie_coefficient(2, theta) * W +
         detail::lie_coefficient(3, theta) * (W * W);
}

/// The right Jacobian J_r(w) = J_l(-w) = J_l(w)^T ([12], eq. 143):
/// exp([w + d]x) = exp([w]x) exp([J_r(w) d]x) to first order in d.
template <class T>
[[nodiscard]] inline Mat3<T> so3_right_jacobian(const RotationVector<T>& w) noexcept {
  return so3_left_jacobian(RotationVector<T>(-w.vector()));
}

/// J_l(w)^-1 = I - [w]x / 2 + g [w]x^2 ([11], eq. 7.45); defined for |w| < 2 pi.
template <class T>
[[nodiscard]] inline Mat3<T> so3_left_jacobian_inverse(const RotationVector<T>& w) noexcept {
  const Mat3<T> W = skew(w.vector());
  return Mat3<T>::identity() - T(0.5) * W +
         detail::inverse_jacobian_coefficient(w.angle()) * (W * W);
}

/// J_r(w)^-1 = J_l(-w)^-1.
template <class T>
[[nodiscard]] inline Mat3<T> so3_right_jacobian_inverse(const RotationVector<T>& w) noexcept {
  return so3_left_jacobian_inverse(RotationVector<T>(-w.vector()));
}

/// R (+) d = R exp([d]x): a perturbation in the body (local) frame, as Sophus's and GTSAM's
/// retract and manif's rplus ([12], eq. 25).
template <class T>
[[nodiscard]] inline Mat3<T> so3_plus_right(const Mat3<T>& R, const RotationVector<T>& d) noexcept {
  return R * so3_exp(d);
}
/// d (+) R = exp([d]x) R: a perturbation in the world (global) frame, manif's lplus.
template <class T>
[[nodiscard]] inline Mat3<T> so3_plus_left(const Mat3<T>& R, const RotationVector<T>& d) noexcept {
  return so3_exp(d) * R;
}
/// R1 (-) R0 = log(R0^T R1): the body-frame d with so3_plus_right(R0, d) = R1.
template <class T>
[[nodiscard]] inline RotationVector<T> so3_minus_right(const Mat3<T>& R1,
                                                       const Mat3<T>& R0) noexcept {
  return so3_log(R0.transpose() * R1);
}
/// log(R1 R0^T): the world-frame d with so3_plus_left(R0, d) = R1.
template <class T>
[[nodiscard]] inline RotationVector<T> so3_minus_left(const Mat3<T>& R1,
                                                      const Mat3<T>& R0) noexcept {
  return so3_log(R1 * R0.transpose());
}

}  // namespace gimbal

#pragma once
// Unit quaternion <-> rotation matrix.

#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>

#include "gimbal/core/assert.hpp"
#include "gimbal/core/mat3.hpp"
#include "gimbal/core/quaternion.hpp"

namespace gimbal {

namespace detail {

/// to_matrix(q) without its precondition check: the formula for any q, for callers whose
/// contract admits non-unit input (the batch engine).
template <class T>
[[nodiscard]] constexpr Mat3<T> unchecked_to_matrix(const Quaternion<T>& q) noexcept {
  const T w = q.w(), x = q.x(), y = q.y(), z = q.z();
  const T xx = x * x, yy = y * y, zz = z * z;
  const T xy = x * y, xz = x * z, yz = y * z, wx = w * x, wy = w * y, wz = w * z;
  return Mat3<T>::from_rows(T(1) - T(2) * (yy + zz), T(2) * (xy - wz), T(2) * (xz + wy),
                            T(2) * (xy + wz), T(1) - T(2) * (xx + zz), T(2) * (yz - wx),
                            T(2) * (xz - wy), T(2) * (yz + wx), T(1) - T(2) * (xx + yy));
}

}  // namespace detail

/// The rotation matrix of the unit quaternion q (Hamilton; v -> q v q*).
/// Precondition: |q| = 1 to rounding (GIMBAL_ASSERT). A non-unit q = s u gives
/// (1 - s^2) I + s^2 R(u), not a rotation; the zero quaternion gives exactly the identity
/// (docs/guarantees.md).
template <class T>
[[nodiscard]] constexpr Mat3<T> to_matrix(const Quaternion<T>& q) noexcept {
  GIMBAL_ASSERT(detail::unit_or_non_finite(q), "to_matrix: a unit quaternion");
  return detail::unchecked_to_matrix(q);
}

namespace detail {

/// The type to_quaternion(R) computes in: double for float; for double, long double where
/// it is wider (x87 extended, 64-bit mantissa: x86 Linux/BSD/macOS-Intel), else double.
/// Shepperd in the input precision rounds the quaternion to about 2 ulp, which through
/// to_matrix puts R -> q -> R at up to 1.4e-15 (measured, 10^6 random rotations); computed
/// 11 bits wider and rounded once, q is correctly rounded in all but rare ties and the round
/// trip stays at the floor set by to_matrix's own rounding (7.5e-16). A binary128 long double
/// (aarch64 Linux) would be exact too but is emulated in software, so it is not used.
template <class T>
struct ShepperdPrecision {
  using type = T;
};
template <>
struct ShepperdPrecision<float> {
  using type = double;
};
template <>
struct ShepperdPrecision<double> {
  using type =
      std::conditional_t<std::numeric_limits<long double>::digits == 64, long double, double>;
};

}  // namespace detail

/// The unit quaternion of the rotation matrix R, canonical sign (w >= 0; see
/// Quaternion::canonical). Shepperd's method [2]: the largest
/// of 1 + trace, 1 + 2 r_ii - trace fixes one component from a sum far from cancellation, and
/// the other three come from off-diagonal sums and differences divided by it, so it is stable
/// for every rotation, 180 degrees included. Computed in a wider type where one is cheap
/// (detail::ShepperdPrecision) and normalised there, so the result is a unit quaternion
/// within rounding even for a matrix a few ulp off orthogonal, and R -> q -> R is within
/// 1e-15 (double) in Frobenius norm. Precondition: R is a rotation to rounding; for other
/// matrices use nearest_rotation first (rotation_check.hpp). A NaN or infinite entry gives
/// four NaNs.
template <class T>
[[nodiscard]] inline Quaternion<T> to_quaternion(const Mat3<T>& Rin) noexcept {
  T poison = T(0);  // NaN when an entry is NaN or +-Inf: then every component is NaN
  for (T v : Rin.m) poison += T(0) * v;
  if (poison != T(0)) return Quaternion<T>::from_wxyz(poison, poison, poison, poison);
  using W = typename detail::ShepperdPrecision<T>::type;
  Mat3<W> R;
  for (std::size_t k = 0; k < 9; ++k) R.m[k] = static_cast<W>(Rin.m[k]);
  const W t = R(0, 0) + R(1, 1) + R(2, 2);
  W w, x, y, z;
  if (t >= R(0, 0) && t >= R(1, 1) && t >= R(2, 2)) {
    const W s = W(2) * std::sqrt(W(1) + t);  // 4 w
    w = s / W(4);
    x = (R(2, 1) - R(1, 2)) / s;
    y = (R(0, 2) - R(2, 0)) / s;
    z = (R(1, 0) - R(0, 1)) / s;
  } else if (R(0, 0) >= R(1, 1) && R(0, 0) >= R(2, 2)) {
    const W s = W(2) * std::sqrt(W(1) + R(0, 0) - R(1, 1) - R(2, 2));  // 4 x
    w = (R(2, 1) - R(1, 2)) / s;
    x = s / W(4);
    y = (R(0, 1) + R(1, 0)) / s;
    z = (R(0, 2) + R(2, 0)) / s;
  } else if (R(1, 1) >= R(2, 2)) {
    const W s = W(2) * std::sqrt(W(1) + R(1, 1) - R(0, 0) - R(2, 2));  // 4 y
    w = (R(0, 2) - R(2, 0)) / s;
    x = (R(0, 1) + R(1, 0)) / s;
    y = s / W(4);
    z = (R(1, 2) + R(2, 1)) / s;
  } else {
    const W s = W(2) * std::sqrt(W(1) + R(2, 2) - R(0, 0) - R(1, 1));  // 4 z
    w = (R(1, 0) - R(0, 1)) / s;
    x = (R(0, 2) + R(2, 0)) / s;
    y = (R(1, 2) + R(2, 1)) / s;
    z = s / W(4);
  }
  // In W the divisions and the normalisation round at 2^-64 (x87), far below T's ulp.
  const Quaternion<W> q = Quaternion<W>::from_wxyz(w, x, y, z).normalized();
  return Quaternion<T>::from_wxyz(static_cast<T>(q.w()), static_cast<T>(q.x()),
                                  static_cast<T>(q.y()), static_cast<T>(q.z()))
      .canonical();
}

}  // namespace gimbal

#pragma once
// Euler angles <-> unit quaternion, for all 24 conventions.

#include <cmath>

#include "gimbal/convert/matrix_to_euler.hpp"
#include "gimbal/convert/quaternion_matrix.hpp"
#include "gimbal/core/assert.hpp"
#include "gimbal/core/euler_angles.hpp"

namespace gimbal {

/// The unit quaternion of a rotation by `radians` about `axis`: (cos t/2, sin t/2 * e_axis).
template <class T>
[[nodiscard]] inline Quaternion<T> quaternion_about(Axis axis, T radians) noexcept {
  const T c = std::cos(radians / T(2)), s = std::sin(radians / T(2));
  switch (axis) {
    case Axis::x:
      return Quaternion<T>::from_wxyz(c, s, T(0), T(0));
    case Axis::y:
      return Quaternion<T>::from_wxyz(c, T(0), s, T(0));
    default:
      return Quaternion<T>::from_wxyz(c, T(0), T(0), s);
  }
}

/// The unit quaternion that applies `e`'s rotations in convention order (the product of
/// the three elementary quaternions, in the same order as to_matrix(e)), canonical sign.
template <class T>
[[nodiscard]] inline Quaternion<T> to_quaternion(const EulerAngles<T>& e) noexcept {
  GIMBAL_ASSERT(e.convention.is_valid(),
                "to_quaternion: a valid convention (Convention::is_valid)");
  const auto& a = e.convention.axes;
  const Quaternion<T> q1 = quaternion_about(a[0], e.first);
  const Quaternion<T> q2 = quaternion_about(a[1], e.second);
  const Quaternion<T> q3 = quaternion_about(a[2], e.third);
  return (e.convention.is_intrinsic() ? q1 * (q2 * q3) : q3 * (q2 * q1)).canonical();
}

/// Quaternion -> Euler angles through the rotation matrix, which keeps every guarantee of
/// the matrix path (exact round trip, both solutions, gimbal-lock report).
/// Precondition: |q| = 1 to rounding (GIMBAL_ASSERT).
template <class T>
[[nodiscard]] inline EulerSolution<T> to_euler(const Quaternion<T>& q, const Convention& conv,
                                               const EulerOptions<T>& options = {}) noexcept {
  GIMBAL_ASSERT(detail::unit_or_non_finite(q), "to_euler: a unit quaternion");
  return to_euler(detail::unchecked_to_matrix(q), conv, options);
}

}  // namespace gimbal

#pragma once
// Spherical linear interpolation between two rotations (shortest path, constant angular speed).

#include <cmath>

#include "gimbal/convert/quaternion_matrix.hpp"
#include "gimbal/core/assert.hpp"
#include "gimbal/core/mat3.hpp"
#include "gimbal/core/quaternion.hpp"

namespace gimbal {

/// Slerp from q0 (t = 0) to q1 (t = 1) along the shorter great arc, at constant angular
/// speed: q0 (q0^-1 q1)^t, with q0^-1 q1 taken with w >= 0 so the path never exceeds pi.
/// t outside [0, 1] extrapolates along the same geodesic. The relative rotation's half
/// angle is atan2(|v|, w) and the weight sin(t half) / |v|, which tends to t without
/// cancellation when q0 and q1 are nearly equal (no 1/sin(angle) blow-up, no lerp
/// fallback needed). The result is normalised and continuous in t; it lies in q0's
/// hemisphere near t = 0 and is not put into canonical sign. For q1 = -q0 (the same
/// rotation) the path is constant; for rotations exactly 180 degrees apart both arcs are
/// shortest and the one given by the sign of q0^-1 q1 (its first non-zero of w, x, y, z
/// positive) is taken. Precondition: |q0| = |q1| = 1 to rounding (GIMBAL_ASSERT).
template <class T>
[[nodiscard]] inline Quaternion<T> slerp(const Quaternion<T>& q0, const Quaternion<T>& q1,
                                         T t) noexcept {
  GIMBAL_ASSERT(detail::unit_or_non_finite(q0) && detail::unit_or_non_finite(q1),
                "slerp: unit quaternions");
  const Quaternion<T> r = (q0.conjugate() * q1).canonical();
  const Vec3<T> v = r.vec();
  const T n = norm(v);
  if (n == T(0)) return q0.normalized();
  const T half = std::atan2(n, r.w());  // in [0, pi/2]
  const T k = std::sin(t * half) / n;
  const Quaternion<T> step =
      Quaternion<T>::from_wxyz(std::cos(t * half), k * v[0], k * v[1], k * v[2]);
  return (q0 * step).normalized();
}

/// Slerp between two rotation matrices, through their quaternions (same path and accuracy).
template <class T>
[[nodiscard]] inline Mat3<T> slerp(const Mat3<T>& R0, const Mat3<T>& R1, T t) noexcept {
  return to_matrix(slerp(to_quaternion(R0), to_quaternion(R1), t));
}

}  // namespace gimbal

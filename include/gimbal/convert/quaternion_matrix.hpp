#pragma once
// Unit quaternion <-> rotation matrix.

#include <cmath>

#include "gimbal/core/mat3.hpp"
#include "gimbal/core/quaternion.hpp"

namespace gimbal {

/// The rotation matrix of the unit quaternion q (Hamilton; v -> q v q*).
/// Precondition: |q| = 1 to rounding; a non-unit q gives a scaled, non-orthogonal matrix.
template <class T>
[[nodiscard]] constexpr Mat3<T> to_matrix(const Quaternion<T>& q) noexcept {
  const T w = q.w(), x = q.x(), y = q.y(), z = q.z();
  const T xx = x * x, yy = y * y, zz = z * z;
  const T xy = x * y, xz = x * z, yz = y * z, wx = w * x, wy = w * y, wz = w * z;
  return Mat3<T>::from_rows(T(1) - T(2) * (yy + zz), T(2) * (xy - wz), T(2) * (xz + wy),
                            T(2) * (xy + wz), T(1) - T(2) * (xx + zz), T(2) * (yz - wx),
                            T(2) * (xz - wy), T(2) * (yz + wx), T(1) - T(2) * (xx + yy));
}

/// The unit quaternion of the rotation matrix R, canonical sign (w >= 0; see
/// Quaternion::canonical). Shepperd's method (J. Guidance & Control 1(3), 1978): the largest
/// of 1 + trace, 1 + 2 r_ii - trace fixes one component from a sum far from cancellation, and
/// the other three come from off-diagonal sums and differences divided by it, so it is stable
/// for every rotation, 180 degrees included. The result is normalised, so a matrix a few ulp
/// off orthogonal still gives a unit quaternion.
template <class T>
[[nodiscard]] inline Quaternion<T> to_quaternion(const Mat3<T>& R) noexcept {
  const T t = R(0, 0) + R(1, 1) + R(2, 2);
  T w, x, y, z;
  if (t >= R(0, 0) && t >= R(1, 1) && t >= R(2, 2)) {
    const T s = T(2) * std::sqrt(T(1) + t);  // 4 w
    w = s / T(4);
    x = (R(2, 1) - R(1, 2)) / s;
    y = (R(0, 2) - R(2, 0)) / s;
    z = (R(1, 0) - R(0, 1)) / s;
  } else if (R(0, 0) >= R(1, 1) && R(0, 0) >= R(2, 2)) {
    const T s = T(2) * std::sqrt(T(1) + R(0, 0) - R(1, 1) - R(2, 2));  // 4 x
    w = (R(2, 1) - R(1, 2)) / s;
    x = s / T(4);
    y = (R(0, 1) + R(1, 0)) / s;
    z = (R(0, 2) + R(2, 0)) / s;
  } else if (R(1, 1) >= R(2, 2)) {
    const T s = T(2) * std::sqrt(T(1) + R(1, 1) - R(0, 0) - R(2, 2));  // 4 y
    w = (R(0, 2) - R(2, 0)) / s;
    x = (R(0, 1) + R(1, 0)) / s;
    y = s / T(4);
    z = (R(1, 2) + R(2, 1)) / s;
  } else {
    const T s = T(2) * std::sqrt(T(1) + R(2, 2) - R(0, 0) - R(1, 1));  // 4 z
    w = (R(1, 0) - R(0, 1)) / s;
    x = (R(0, 2) + R(2, 0)) / s;
    y = (R(1, 2) + R(2, 1)) / s;
    z = s / T(4);
  }
  return Quaternion<T>::from_wxyz(w, x, y, z).normalized().canonical();
}

}  // namespace gimbal

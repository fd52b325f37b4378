#pragma once
// Euler angles -> rotation matrix, for all 24 conventions.

#include "gimbal/convert/elementary.hpp"
#include "gimbal/core/assert.hpp"
#include "gimbal/core/euler_angles.hpp"

namespace gimbal {

/// Returns the matrix that applies `e`'s three rotations in convention order.
/// Intrinsic a1 a2 a3: R = R_a1(first) R_a2(second) R_a3(third).
/// Extrinsic a1 a2 a3: R = R_a3(third) R_a2(second) R_a1(first).
/// Angles are radians, any finite value; see docs/conventions.md, "Euler angles".
/// Each entry is within a few ulp of the exact product (two 3x3 products of rounded sin/cos).
template <class T>
[[nodiscard]] inline Mat3<T> to_matrix(const EulerAngles<T>& e) noexcept {
  GIMBAL_ASSERT(e.convention.is_valid(), "to_matrix: a valid convention (Convention::is_valid)");
  const auto& a = e.convention.axes;
  const Mat3<T> r1 = rotation_about(a[0], e.first);
  const Mat3<T> r2 = rotation_about(a[1], e.second);
  const Mat3<T> r3 = rotation_about(a[2], e.third);
  return e.convention.is_intrinsic() ? r1 * (r2 * r3) : r3 * (r2 * r1);
}

}  // namespace gimbal

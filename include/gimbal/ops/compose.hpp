#pragma once
// Inverse, composition and application of rotations, for matrices and unit quaternions.
// Names follow docs/STYLE "to_from": world_from_cam = compose(world_from_body, body_from_cam).

#include "gimbal/core/mat3.hpp"
#include "gimbal/core/quaternion.hpp"
#include "gimbal/core/vec3.hpp"

namespace gimbal {

/// The inverse of the rotation R: its transpose ([1], sec. 1: R^T R = I). Exact (no
/// rounding). Precondition: R is a rotation; for any other matrix this is just R^T.
template <class T>
[[nodiscard]] constexpr Mat3<T> inverse(const Mat3<T>& R) noexcept {
  return R.transpose();
}

/// The inverse of the unit quaternion q: its conjugate. Exact. Precondition |q| = 1.
template <class T>
[[nodiscard]] constexpr Quaternion<T> inverse(const Quaternion<T>& q) noexcept {
  return q.conjugate();
}

/// a_from_c = compose(a_from_b, b_from_c): apply b_from_c first, then a_from_b (the matrix
/// product a_from_b * b_from_c).
template <class T>
[[nodiscard]] constexpr Mat3<T> compose(const Mat3<T>& a_from_b, const Mat3<T>& b_from_c) noexcept {
  return a_from_b * b_from_c;
}

/// Quaternion composition, same order as for matrices (Hamilton product a_from_b * b_from_c).
/// The product of unit quaternions drifts from unit norm by about an ulp per product;
/// renormalise long chains with .normalized().
template <class T>
[[nodiscard]] constexpr Quaternion<T> compose(const Quaternion<T>& a_from_b,
                                              const Quaternion<T>& b_from_c) noexcept {
  return a_from_b * b_from_c;
}

/// The point p rotated by R about the point `center`: center + R (p - center).
template <class T>
[[nodiscard]] constexpr Vec3<T> rotate_about(const Mat3<T>& R, const Vec3<T>& center,
                                             const Vec3<T>& p) noexcept {
  return center + R * (p - center);
}

/// The point p rotated by the unit quaternion q about the point `center`.
template <class T>
[[nodiscard]] constexpr Vec3<T> rotate_about(const Quaternion<T>& q, const Vec3<T>& center,
                                             const Vec3<T>& p) noexcept {
  return center + rotate(q, p - center);
}

}  // namespace gimbal

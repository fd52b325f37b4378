#pragma once
// Axis-angle and rotation vector <-> quaternion and matrix (the types are in core/).

#include <cmath>
#include <limits>

#include "gimbal/convert/quaternion_matrix.hpp"
#include "gimbal/core/axis_angle.hpp"
#include "gimbal/core/quaternion.hpp"
#include "gimbal/core/rotation_vector.hpp"
#include "gimbal/core/scalar.hpp"
#include "gimbal/core/vec3.hpp"

namespace gimbal {

namespace detail {

// sin(t/2)/t ~ 1/2 - t^2/48 + t^4/3840; truncation error <= t^6/645120, which is below
// eps/2 of the leading 1/2 for |t| < kHalfSincCutoff (2e-3 double: 1e-22; float 0.1: 1.6e-12).
template <class T>
inline constexpr T kHalfSincCutoff = sizeof(T) >= 8 ? T(2e-3) : T(0.1);

template <class T>
[[nodiscard]] inline T half_sinc(T t) noexcept {
  if (std::abs(t) < kHalfSincCutoff<T>) {
    const T t2 = t * t;
    return T(0.5) - t2 / T(48) + t2 * t2 / T(3840);
  }
  return std::sin(t / T(2)) / t;
}

/// |v| without spurious underflow or overflow (core/scalar.hpp).
template <class T>
[[nodiscard]] inline T scaled_norm(const Vec3<T>& v) noexcept {
  return scaled_norm(v.v);
}

}  // namespace detail

/// The unit quaternion of `aa`, canonical sign. The axis, of any non-zero finite length, is
/// normalised here; a zero axis is a precondition violation and gives NaN x, y, z (never a
/// silent identity).
template <class T>
[[nodiscard]] inline Quaternion<T> to_quaternion(const AxisAngle<T>& aa) noexcept {
  const T n = detail::scaled_norm(aa.axis);
  const Vec3<T> u{{aa.axis[0] / n, aa.axis[1] / n, aa.axis[2] / n}};
  const T s = std::sin(aa.angle / T(2));
  return Quaternion<T>::from_wxyz(std::cos(aa.angle / T(2)), s * u[0], s * u[1], s * u[2])
      .canonical();
}

/// The axis-angle of the unit quaternion q: angle in [0, pi], axis a unit vector. For the
/// identity (and angles below rounding) the axis is +x and the angle 0.
/// The angle is 2 atan2(|v|, |w|), accurate near 0 and near pi alike (acos(w) is not).
template <class T>
[[nodiscard]] inline AxisAngle<T> to_axis_angle(const Quaternion<T>& q) noexcept {
  const Quaternion<T> c = q.canonical();
  const Vec3<T> v = c.vec();
  const T n = detail::scaled_norm(v);
  if (n == T(0)) return {};
  return {(T(1) / n) * v, T(2) * std::atan2(n, c.w())};
}

/// The rotation matrix of `aa` (through the quaternion; same preconditions).
template <class T>
[[nodiscard]] inline Mat3<T> to_matrix(const AxisAngle<T>& aa) noexcept {
  return to_matrix(to_quaternion(aa));
}

/// The axis-angle of the rotation matrix R (through the stable matrix -> quaternion).
template <class T>
[[nodiscard]] inline AxisAngle<T> to_axis_angle(const Mat3<T>& R) noexcept {
  return to_axis_angle(to_quaternion(R));
}

/// The unit quaternion of the rotation vector r, canonical sign. Exact near zero through a
/// series for sin(t/2)/t; the zero vector is the identity.
template <class T>
[[nodiscard]] inline Quaternion<T> to_quaternion(const RotationVector<T>& r) noexcept {
  const Vec3<T>& v = r.vector();
  const T t = detail::scaled_norm(v);
  const T k = detail::half_sinc(t);
  return Quaternion<T>::from_wxyz(std::cos(t / T(2)), k * v[0], k * v[1], k * v[2]).canonical();
}

/// The rotation vector of the unit quaternion q, of norm (angle) in [0, pi]. Scale-invariant in q.
template <class T>
[[nodiscard]] inline RotationVector<T> to_rotation_vector(const Quaternion<T>& q) noexcept {
  const Quaternion<T> c = q.canonical();
  const Vec3<T> v = c.vec();
  const T n = detail::scaled_norm(v);
  if (n == T(0)) return {};
  const T angle = T(2) * std::atan2(n, c.w());
  return RotationVector<T>((angle / n) * v);
}

/// The rotation matrix of the rotation vector r (through the quaternion).
template <class T>
[[nodiscard]] inline Mat3<T> to_matrix(const RotationVector<T>& r) noexcept {
  return to_matrix(to_quaternion(r));
}

/// The rotation vector of the rotation matrix R (through the stable matrix -> quaternion).
template <class T>
[[nodiscard]] inline RotationVector<T> to_rotation_vector(const Mat3<T>& R) noexcept {
  return to_rotation_vector(to_quaternion(R));
}

}  // namespace gimbal

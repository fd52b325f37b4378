#pragma once
// Optional interop with Eigen (>= 3.4): conversions between gimbal's value types and
// Eigen::Matrix3, Eigen::Vector3, Eigen::Quaternion and Eigen::AngleAxis, float and double.
// Include it only when Eigen is available (find_package(Eigen3 3.4 NO_MODULE), link
// Eigen3::Eigen); the rest of gimbal never includes it.
//
// Conventions match: both libraries use right-handed, active rotations of column vectors and
// Hamilton quaternions, so a gimbal Mat3 R and Eigen's R act the same on a vector, and
// to_matrix(q) equals Eigen's q.toRotationMatrix(). The quaternion order trap is avoided by
// construction: Eigen's four-number constructor Quaternion(w, x, y, z) is w first, while its
// coeffs() storage is x, y, z, w; these functions go through named w(), x(), y(), z() only.
// Conversions copy values exactly (no rounding, no normalisation).

#include <Eigen/Geometry>

#include "gimbal/convert/axis_angle.hpp"
#include "gimbal/core/mat3.hpp"
#include "gimbal/core/quaternion.hpp"
#include "gimbal/core/vec3.hpp"

namespace gimbal {

/// gimbal Mat3 -> Eigen 3x3 matrix, entry (i, j) to (i, j).
template <class T>
[[nodiscard]] inline Eigen::Matrix<T, 3, 3> to_eigen(const Mat3<T>& m) {
  Eigen::Matrix<T, 3, 3> out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out(i, j) = m(i, j);
  return out;
}

/// Eigen 3x3 matrix (any storage order or expression evaluated to one) -> gimbal Mat3.
template <class T, int Options>
[[nodiscard]] inline Mat3<T> from_eigen(const Eigen::Matrix<T, 3, 3, Options>& m) {
  Mat3<T> out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out(i, j) = m(i, j);
  return out;
}

template <class T>
[[nodiscard]] inline Eigen::Matrix<T, 3, 1> to_eigen(const Vec3<T>& v) {
  return Eigen::Matrix<T, 3, 1>(v[0], v[1], v[2]);
}

template <class T, int Options>
[[nodiscard]] inline Vec3<T> from_eigen(const Eigen::Matrix<T, 3, 1, Options>& v) {
  return {{v(0), v(1), v(2)}};
}

/// gimbal Quaternion -> Eigen::Quaternion, component by component (sign kept).
template <class T>
[[nodiscard]] inline Eigen::Quaternion<T> to_eigen(const Quaternion<T>& q) {
  Eigen::Quaternion<T> out;
  out.w() = q.w();
  out.x() = q.x();
  out.y() = q.y();
  out.z() = q.z();
  return out;
}

/// Eigen::Quaternion -> gimbal Quaternion, component by component (sign kept; call
/// .canonical() for gimbal's w >= 0 sign).
template <class T, int Options>
[[nodiscard]] inline Quaternion<T> from_eigen(const Eigen::Quaternion<T, Options>& q) {
  return Quaternion<T>::from_wxyz(q.w(), q.x(), q.y(), q.z());
}

/// gimbal AxisAngle -> Eigen::AngleAxis (axis and angle copied; Eigen expects a unit axis,
/// as gimbal does).
template <class T>
[[nodiscard]] inline Eigen::AngleAxis<T> to_eigen(const AxisAngle<T>& aa) {
  return Eigen::AngleAxis<T>(aa.angle, to_eigen(aa.axis));
}

/// Eigen::AngleAxis -> gimbal AxisAngle (copied as is: Eigen allows negative angles and
/// angles above pi, which gimbal's conversions accept too).
template <class T>
[[nodiscard]] inline AxisAngle<T> from_eigen(const Eigen::AngleAxis<T>& aa) {
  return {from_eigen(Eigen::Matrix<T, 3, 1>(aa.axis())), aa.angle()};
}

}  // namespace gimbal

#pragma once
// The angle of a rotation and the geodesic distance (angle) between two rotations.

#include <cmath>

#include "gimbal/convert/quaternion_matrix.hpp"
#include "gimbal/core/mat3.hpp"
#include "gimbal/core/quaternion.hpp"

namespace gimbal {

/// The rotation angle of the quaternion q, in [0, pi] radians: 2 atan2(|v|, |w|).
/// Unlike 2 acos(|w|) (or acos((trace - 1) / 2) on a matrix), atan2 keeps full relative
/// accuracy near 0 and full absolute accuracy near pi. Scale-invariant: q need not be
/// exactly unit. The zero quaternion gives 0.
template <class T>
[[nodiscard]] inline T rotation_angle(const Quaternion<T>& q) noexcept {
  return T(2) * std::atan2(norm(q.vec()), std::abs(q.w()));
}

/// The rotation angle of the rotation matrix R, in [0, pi], through the stable Shepperd
/// matrix -> quaternion. Absolute accuracy a few eps (the entries of R carry no more).
template <class T>
[[nodiscard]] inline T rotation_angle(const Mat3<T>& R) noexcept {
  return rotation_angle(to_quaternion(R));
}

/// The geodesic distance on SO(3) between a and b: the angle, in [0, pi], of the rotation
/// a^-1 b that takes one to the other (the same as Eigen's angularDistance and SciPy's
/// (a.inv() * b).magnitude()). Symmetric; independent of the sign of either quaternion.
template <class T>
[[nodiscard]] inline T geodesic_distance(const Quaternion<T>& a, const Quaternion<T>& b) noexcept {
  return rotation_angle(a.conjugate() * b);
}

/// The geodesic distance between two rotation matrices: the angle of a^T b, in [0, pi].
template <class T>
[[nodiscard]] inline T geodesic_distance(const Mat3<T>& a, const Mat3<T>& b) noexcept {
  return rotation_angle(a.transpose() * b);
}

}  // namespace gimbal

#pragma once
// A pose from a translation and any rotation representation (the inverse direction is
// to_quaternion / to_euler / ... of pose.rotation()).

#include "gimbal/convert/axis_angle.hpp"
#include "gimbal/convert/euler_to_matrix.hpp"
#include "gimbal/convert/quaternion_matrix.hpp"
#include "gimbal/core/axis_angle.hpp"
#include "gimbal/core/euler_angles.hpp"
#include "gimbal/core/pose.hpp"
#include "gimbal/core/quaternion.hpp"
#include "gimbal/core/rotation_vector.hpp"

namespace gimbal {

/// [R(q) t]: q a unit quaternion (to_matrix's precondition).
template <class T>
[[nodiscard]] inline Pose<T> make_pose(const Quaternion<T>& q, const Vec3<T>& t) noexcept {
  return Pose<T>(to_matrix(q), t);
}
/// [R(r) t] for a rotation vector r.
template <class T>
[[nodiscard]] inline Pose<T> make_pose(const RotationVector<T>& r, const Vec3<T>& t) noexcept {
  return Pose<T>(to_matrix(r), t);
}
/// [R(aa) t] for an axis-angle (non-zero axis).
template <class T>
[[nodiscard]] inline Pose<T> make_pose(const AxisAngle<T>& aa, const Vec3<T>& t) noexcept {
  return Pose<T>(to_matrix(aa), t);
}
/// [R(e) t] for Euler angles in any of the 24 conventions.
template <class T>
[[nodiscard]] inline Pose<T> make_pose(const EulerAngles<T>& e, const Vec3<T>& t) noexcept {
  return Pose<T>(to_matrix(e), t);
}

}  // namespace gimbal

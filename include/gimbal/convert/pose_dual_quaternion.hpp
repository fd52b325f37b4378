#pragma once
// Pose <-> unit dual quaternion q_r + eps q_d, q_d = (1/2) (0, t) q_r ([14], sec. 2).

#include <cmath>

#include "gimbal/convert/quaternion_matrix.hpp"
#include "gimbal/core/dual_quaternion.hpp"
#include "gimbal/core/pose.hpp"
#include "gimbal/core/quaternion.hpp"
#include "gimbal/core/vec3.hpp"

namespace gimbal {

/// The unit dual quaternion of `pose`: q_r the rotation's quaternion in canonical sign
/// (w >= 0), q_d = (1/2) (0, t) q_r.
template <class T>
[[nodiscard]] inline DualQuaternion<T> to_dual_quaternion(const Pose<T>& pose) noexcept {
  const Quaternion<T> r = to_quaternion(pose.rotation());
  const Vec3<T>& t = pose.translation();
  const Quaternion<T> pure = Quaternion<T>::from_wxyz(T(0), t[0] / T(2), t[1] / T(2), t[2] / T(2));
  return {r, pure * r};
}

/// The pose of the unit dual quaternion d: R of q_r, t = 2 q_d q_r* (its vector part).
/// Both parts are divided by |q_r| first, so a scaled dual quaternion gives the same pose.
/// Preconditions (checked by the front ends): |q_r| > 0 and q_r . q_d = 0 to rounding.
template <class T>
[[nodiscard]] inline Pose<T> to_pose(const DualQuaternion<T>& d) noexcept {
  const T n = d.real.norm();
  const Quaternion<T> r =
      Quaternion<T>::from_wxyz(d.real.w() / n, d.real.x() / n, d.real.y() / n, d.real.z() / n);
  const Quaternion<T> q =
      Quaternion<T>::from_wxyz(d.dual.w() / n, d.dual.x() / n, d.dual.y() / n, d.dual.z() / n);
  const Quaternion<T> t = q * r.conjugate();
  return Pose<T>(to_matrix(r), T(2) * t.vec());
}

/// q_r . q_d, which is 0 for a unit dual quaternion (the dual part of |d|^2): the front ends'
/// measure of how far eight numbers are from a pose, beside | |q_r| - 1 |.
template <class T>
[[nodiscard]] constexpr T dual_orthogonality_error(const DualQuaternion<T>& d) noexcept {
  return d.real.w() * d.dual.w() + d.real.x() * d.dual.x() + d.real.y() * d.dual.y() +
         d.real.z() * d.dual.z();
}

}  // namespace gimbal

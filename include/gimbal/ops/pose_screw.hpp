#pragma once
// Pose <-> screw parameters (a point on the axis, its unit direction, pitch, angle), through
// the twist: xi = angle (s, point x s + pitch s) ([13], sec. 3.3.2).

#include <cmath>
#include <limits>

#include "gimbal/convert/axis_angle.hpp"
#include "gimbal/core/axis_angle.hpp"
#include "gimbal/core/mat3.hpp"
#include "gimbal/core/pose.hpp"
#include "gimbal/core/rotation_vector.hpp"
#include "gimbal/core/screw.hpp"
#include "gimbal/core/twist.hpp"
#include "gimbal/ops/se3.hpp"

namespace gimbal {

/// The screw parameters of `pose` (core/screw.hpp): from xi = log(pose) = (omega, v),
/// angle = |omega|, direction s = omega / angle, pitch = s . v / angle, point = s x v / angle
/// (the axis point nearest the origin). A pure rotation has pitch 0; a pure translation
/// pitch +inf, angle |t|, direction t / |t|; the identity angle 0, pitch 0, direction +x.
template <class T>
[[nodiscard]] inline ScrewParameters<T> to_screw(const Pose<T>& pose) noexcept {
  // Axis and angle from the quaternion (to_axis_angle), not omega / |omega|: one rounding
  // less, so that screw -> pose repeats the pose to 1e-15.
  const AxisAngle<T> aa = to_axis_angle(pose.rotation());
  const T angle = aa.angle;
  ScrewParameters<T> out;
  if (angle == T(0)) {
    const T d = norm(pose.translation());
    if (d == T(0)) return out;
    out.direction = (T(1) / d) * pose.translation();
    out.pitch = std::numeric_limits<T>::infinity();
    out.angle = d;
    return out;
  }
  const Vec3<T> omega = angle * aa.axis;
  const Vec3<T> xi_v = so3_left_jacobian_inverse(RotationVector<T>(omega)) * pose.translation();
  out.direction = aa.axis;
  const Vec3<T> v = (T(1) / angle) * xi_v;
  out.pitch = dot(out.direction, v);
  out.point = cross(out.direction, v);
  out.angle = angle;
  return out;
}

/// The pose of screw parameters: exp(angle (s, point x s + pitch s)); for pitch = +inf the
/// translation angle * s. `direction` must be a unit vector.
template <class T>
[[nodiscard]] inline Pose<T> to_pose(const ScrewParameters<T>& s) noexcept {
  if (s.is_pure_translation()) return Pose<T>::from_translation(s.angle * s.direction);
  // R from the axis and angle directly (not exp of angle * direction, which rounds the
  // product first: 1.4e-15 instead of 1e-15 at 179 degrees); t = J_l(omega) v as in se3_exp.
  const Vec3<T> v = cross(s.point, s.direction) + s.pitch * s.direction;
  const RotationVector<T> w(s.angle * s.direction);
  return Pose<T>(to_matrix(AxisAngle<T>{s.direction, s.angle}),
                 so3_left_jacobian(w) * (s.angle * v));
}

}  // namespace gimbal

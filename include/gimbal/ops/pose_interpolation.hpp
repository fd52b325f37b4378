#pragma once
// Interpolation between two poses: screw-linear (ScLERP) and decoupled (slerp + lerp).

#include "gimbal/core/pose.hpp"
#include "gimbal/ops/se3.hpp"
#include "gimbal/ops/slerp.hpp"

namespace gimbal {

/// Screw-linear interpolation: T0 exp(s log(T0^-1 T1)), the constant-velocity screw motion
/// from T0 (s = 0) to T1 (s = 1) ([14], sec. 3; the same path as dual-quaternion ScLERP and
/// pytransform3d's transform_sclerp). Returns T0 and T1 exactly at s = 0 and 1; s outside
/// [0, 1] extrapolates. When the relative rotation is exactly 180 degrees both screw senses
/// are shortest and the one of so3_log (canonical quaternion) is taken.
template <class T>
[[nodiscard]] inline Pose<T> sclerp(const Pose<T>& T0, const Pose<T>& T1, T s) noexcept {
  if (s == T(0)) return T0;
  if (s == T(1)) return T1;
  return T0 * se3_exp(s * se3_log(T0.inverse() * T1));
}

/// Decoupled interpolation: the rotation by slerp (ops/slerp.hpp), the translation on the
/// straight line (1 - s) t0 + s t1. The origin moves on a line, unlike sclerp's helix
/// (SciPy's RigidTransform has no interpolator; this is what most robotics code does).
/// Returns T0 and T1 exactly at s = 0 and 1.
template <class T>
[[nodiscard]] inline Pose<T> interpolate_decoupled(const Pose<T>& T0, const Pose<T>& T1,
                                                   T s) noexcept {
  if (s == T(0)) return T0;
  if (s == T(1)) return T1;
  return Pose<T>(slerp(T0.rotation(), T1.rotation(), s),
                 (T(1) - s) * T0.translation() + s * T1.translation());
}

}  // namespace gimbal

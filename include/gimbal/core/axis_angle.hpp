#pragma once
// A rotation as an axis and an angle about it.

#include "gimbal/core/vec3.hpp"

namespace gimbal {

/// A rotation by `angle` radians about the unit vector `axis` (right-handed). Conversions in
/// convert/axis_angle.hpp; docs/conventions.md, "Axis-angle and rotation vectors".
template <class T>
struct AxisAngle {
  Vec3<T> axis{{T(1), T(0), T(0)}};
  T angle = 0;
};

using AxisAnglef = AxisAngle<float>;
using AxisAngled = AxisAngle<double>;

}  // namespace gimbal

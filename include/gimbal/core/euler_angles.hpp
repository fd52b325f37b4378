#pragma once
// Three Euler angles that travel with their convention.

#include <array>

#include "gimbal/core/convention.hpp"

namespace gimbal {

/// Three angles in radians, in the order of `convention.axes`:
/// EulerAnglesd{Convention::zyx_intrinsic(), yaw, pitch, roll}.
template <class T>
struct EulerAngles {
  Convention convention;
  T first = 0;   ///< about convention.axes[0]
  T second = 0;  ///< about convention.axes[1] (the middle angle)
  T third = 0;   ///< about convention.axes[2]

  [[nodiscard]] constexpr std::array<T, 3> angles() const noexcept { return {first, second, third}; }
};

using EulerAnglesf = EulerAngles<float>;
using EulerAnglesd = EulerAngles<double>;

}  // namespace gimbal

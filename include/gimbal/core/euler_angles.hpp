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

  [[nodiscard]] constexpr std::array<T, 3> angles() const noexcept {
    return {first, second, third};
  }
  /// Reads three angles p[0..3) (radians, in the order of `conv.axes`; any alignment).
  [[nodiscard]] static constexpr EulerAngles from(const Convention& conv, const T* p) noexcept {
    return EulerAngles{conv, p[0], p[1], p[2]};
  }
  /// Writes first, second, third to p[0..3) (any alignment).
  constexpr void store(T* p) const noexcept {
    p[0] = first;
    p[1] = second;
    p[2] = third;
  }
};

using EulerAnglesf = EulerAngles<float>;
using EulerAnglesd = EulerAngles<double>;

}  // namespace gimbal

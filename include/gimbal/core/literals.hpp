#pragma once
// Degree and radian literals: the one place degrees enter C++ code.

#include "gimbal/core/scalar.hpp"

namespace gimbal::literals {

/// 30.0_deg is pi/6 radians, as a double.
[[nodiscard]] constexpr double operator""_deg(long double degrees) noexcept {
  return deg_to_rad(static_cast<double>(degrees));
}
[[nodiscard]] constexpr double operator""_deg(unsigned long long degrees) noexcept {
  return deg_to_rad(static_cast<double>(degrees));
}
/// 0.5_rad is 0.5 radians: spelled out for symmetry with _deg.
[[nodiscard]] constexpr double operator""_rad(long double radians) noexcept {
  return static_cast<double>(radians);
}

}  // namespace gimbal::literals

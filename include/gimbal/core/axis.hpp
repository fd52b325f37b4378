#pragma once
// The three coordinate axes and their unit vectors.

#include <cstdint>

#include "gimbal/core/vec3.hpp"

namespace gimbal {

/// A coordinate axis; the value is the 0-based row/column index it stands for.
enum class Axis : std::uint8_t { x = 0, y = 1, z = 2 };

[[nodiscard]] constexpr int index(Axis a) noexcept { return static_cast<int>(a); }

[[nodiscard]] constexpr char lower_letter(Axis a) noexcept { return "xyz"[index(a)]; }
[[nodiscard]] constexpr char upper_letter(Axis a) noexcept { return "XYZ"[index(a)]; }

/// The unit vector along `a`.
template <class T>
[[nodiscard]] constexpr Vec3<T> unit_vector(Axis a) noexcept {
  Vec3<T> e{};
  e[index(a)] = T(1);
  return e;
}

}  // namespace gimbal

#pragma once
// Elementary rotations Rx, Ry, Rz: right-handed, active, acting on column vectors ([1], sec. 2).

#include <cmath>

#include "gimbal/core/axis.hpp"
#include "gimbal/core/mat3.hpp"

namespace gimbal {

/// Rotation by `radians` about x: [[1,0,0],[0,c,-s],[0,s,c]].
template <class T>
[[nodiscard]] inline Mat3<T> Rx(T radians) noexcept {
  const T c = std::cos(radians), s = std::sin(radians);
  return Mat3<T>::from_rows(T(1), T(0), T(0), T(0), c, -s, T(0), s, c);
}

/// Rotation by `radians` about y: [[c,0,s],[0,1,0],[-s,0,c]].
template <class T>
[[nodiscard]] inline Mat3<T> Ry(T radians) noexcept {
  const T c = std::cos(radians), s = std::sin(radians);
  return Mat3<T>::from_rows(c, T(0), s, T(0), T(1), T(0), -s, T(0), c);
}

/// Rotation by `radians` about z: [[c,-s,0],[s,c,0],[0,0,1]].
template <class T>
[[nodiscard]] inline Mat3<T> Rz(T radians) noexcept {
  const T c = std::cos(radians), s = std::sin(radians);
  return Mat3<T>::from_rows(c, -s, T(0), s, c, T(0), T(0), T(0), T(1));
}

/// Rotation by `radians` about `axis`.
template <class T>
[[nodiscard]] inline Mat3<T> rotation_about(Axis axis, T radians) noexcept {
  switch (axis) {
    case Axis::x:
      return Rx(radians);
    case Axis::y:
      return Ry(radians);
    default:
      return Rz(radians);
  }
}

}  // namespace gimbal

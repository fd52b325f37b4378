#pragma once
// Frame-convention test support: each axis letter as a vector in east-north-up coordinates
// (forward = north, left = west, as core/frame.hpp says): a construction independent of
// FrameConvention::to_reference(), which both frame test files check against.

#include "gimbal/core/vec3.hpp"

namespace gimbal::test {

inline Vec3d enu_vector(char c) {
  switch (c) {
    case 'E':
    case 'R':
      return {{1, 0, 0}};
    case 'W':
    case 'L':
      return {{-1, 0, 0}};
    case 'N':
    case 'F':
      return {{0, 1, 0}};
    case 'S':
    case 'B':
      return {{0, -1, 0}};
    case 'U':
      return {{0, 0, 1}};
    default:
      return {{0, 0, -1}};
  }
}

}  // namespace gimbal::test

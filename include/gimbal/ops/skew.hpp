#pragma once
// The hat and vee maps between 3-vectors and skew-symmetric matrices.

#include "gimbal/core/axis.hpp"
#include "gimbal/core/mat3.hpp"
#include "gimbal/core/vec3.hpp"

namespace gimbal {

/// The skew-symmetric matrix [w]x with [w]x v = w x v:
/// [[0, -w_z, w_y], [w_z, 0, -w_x], [-w_y, w_x, 0]].
template <class T>
[[nodiscard]] constexpr Mat3<T> skew(const Vec3<T>& w) noexcept {
  return Mat3<T>::from_rows(T(0), -w[2], w[1], w[2], T(0), -w[0], -w[1], w[0], T(0));
}

/// The vector of the skew-symmetric part of M: vee((M - M^T) / 2). For M = [w]x this is w
/// exactly; for any M it is the least-squares w.
template <class T>
[[nodiscard]] constexpr Vec3<T> vee(const Mat3<T>& M) noexcept {
  return {{(M(2, 1) - M(1, 2)) / T(2), (M(0, 2) - M(2, 0)) / T(2), (M(1, 0) - M(0, 1)) / T(2)}};
}

}  // namespace gimbal

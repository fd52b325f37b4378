#pragma once
// Fixed-size 6x6 matrix, row-major: adjoints and Jacobians of SE(3) acting on twists.

#include <array>
#include <cstddef>

#include "gimbal/core/mat3.hpp"
#include "gimbal/core/twist.hpp"

namespace gimbal {

/// A 6x6 matrix stored row-major (m[6*i + j]) that acts on twists whose six numbers are in
/// TwistOrder::omega_v: rows and columns 0-2 are omega, 3-5 are v. reordered() gives the
/// same map for (v, omega) vectors (Sophus, manif).
template <class T>
struct Mat6 {
  std::array<T, 36> m{};

  [[nodiscard]] static constexpr Mat6 identity() noexcept {
    Mat6 r;
    for (int i = 0; i < 6; ++i) r(i, i) = T(1);
    return r;
  }
  /// [[a, b], [c, d]] from four 3x3 blocks (top-left, top-right, bottom-left, bottom-right).
  [[nodiscard]] static constexpr Mat6 from_blocks(const Mat3<T>& a, const Mat3<T>& b,
                                                  const Mat3<T>& c, const Mat3<T>& d) noexcept {
    Mat6 r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        r(i, j) = a(i, j);
        r(i, j + 3) = b(i, j);
        r(i + 3, j) = c(i, j);
        r(i + 3, j + 3) = d(i, j);
      }
    return r;
  }
  /// The 3x3 block at block row bi, block column bj (each 0 or 1).
  [[nodiscard]] constexpr Mat3<T> block(int bi, int bj) const noexcept {
    Mat3<T> r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r(i, j) = (*this)(3 * bi + i, 3 * bj + j);
    return r;
  }
  /// The same linear map for six numbers in `order`: for v_omega the two halves of the rows
  /// and of the columns swap places.
  [[nodiscard]] constexpr Mat6 reordered(TwistOrder order) const noexcept {
    if (order == TwistOrder::omega_v) return *this;
    return from_blocks(block(1, 1), block(1, 0), block(0, 1), block(0, 0));
  }

  [[nodiscard]] constexpr T& operator()(int i, int j) noexcept {
    return m[static_cast<std::size_t>(6 * i + j)];
  }
  [[nodiscard]] constexpr const T& operator()(int i, int j) const noexcept {
    return m[static_cast<std::size_t>(6 * i + j)];
  }

  [[nodiscard]] friend constexpr Mat6 operator*(const Mat6& a, const Mat6& b) noexcept {
    Mat6 c;
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) {
        T s = 0;
        for (int k = 0; k < 6; ++k) s += a(i, k) * b(k, j);
        c(i, j) = s;
      }
    return c;
  }
  /// The map applied to a twist (its numbers taken in omega_v order).
  [[nodiscard]] friend constexpr Twist<T> operator*(const Mat6& a, const Twist<T>& x) noexcept {
    const std::array<T, 6> in = x.to(TwistOrder::omega_v);
    T out[6] = {};
    for (int i = 0; i < 6; ++i)
      for (int k = 0; k < 6; ++k) out[i] += a(i, k) * in[static_cast<std::size_t>(k)];
    return Twist<T>::from(TwistOrder::omega_v, out);
  }
};

using Mat6f = Mat6<float>;
using Mat6d = Mat6<double>;

}  // namespace gimbal

#pragma once
// Fixed-size 3x3 matrix, row-major, used for rotation (direction cosine) matrices.

#include <array>
#include <cmath>
#include <cstddef>

#include "gimbal/core/vec3.hpp"

namespace gimbal {

/// A 3x3 matrix stored row-major: m[3*i + j] is row i, column j (both 0-based), so the
/// r13 of [1] is r(0, 2). As a rotation it acts on column vectors: v_to = R * v_from, and
/// its columns are the rotated frame's axes written in the reference frame ([1], sec. 1).
template <class T>
struct Mat3 {
  std::array<T, 9> m{};

  [[nodiscard]] static constexpr Mat3 identity() noexcept {
    return {{T(1), T(0), T(0), T(0), T(1), T(0), T(0), T(0), T(1)}};
  }
  /// Builds a matrix from nine numbers in row-major order r11 r12 r13 r21 ... r33.
  [[nodiscard]] static constexpr Mat3 from_rows(T r11, T r12, T r13, T r21, T r22, T r23, T r31,
                                                T r32, T r33) noexcept {
    return {{r11, r12, r13, r21, r22, r23, r31, r32, r33}};
  }
  /// Reads nine numbers in row-major order from p[0..9) (any alignment).
  [[nodiscard]] static constexpr Mat3 from_row_major(const T* p) noexcept {
    Mat3 r;
    for (std::size_t k = 0; k < 9; ++k) r.m[k] = p[k];
    return r;
  }
  /// Writes the nine entries in row-major order to p[0..9) (any alignment).
  constexpr void to_row_major(T* p) const noexcept {
    for (std::size_t k = 0; k < 9; ++k) p[k] = m[k];
  }

  [[nodiscard]] constexpr T& operator()(int i, int j) noexcept {
    return m[static_cast<std::size_t>(3 * i + j)];
  }
  [[nodiscard]] constexpr const T& operator()(int i, int j) const noexcept {
    return m[static_cast<std::size_t>(3 * i + j)];
  }
  [[nodiscard]] constexpr Vec3<T> row(int i) const noexcept {
    return {{(*this)(i, 0), (*this)(i, 1), (*this)(i, 2)}};
  }
  [[nodiscard]] constexpr Vec3<T> col(int j) const noexcept {
    return {{(*this)(0, j), (*this)(1, j), (*this)(2, j)}};
  }
  /// R^T; for a rotation this is its inverse ([1], sec. 1: R^T R = I).
  [[nodiscard]] constexpr Mat3 transpose() const noexcept {
    return {{m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]}};
  }

  [[nodiscard]] friend constexpr Mat3 operator*(const Mat3& a, const Mat3& b) noexcept {
    Mat3 c;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        c(i, j) = a(i, 0) * b(0, j) + a(i, 1) * b(1, j) + a(i, 2) * b(2, j);
    return c;
  }
  [[nodiscard]] friend constexpr Vec3<T> operator*(const Mat3& a, const Vec3<T>& v) noexcept {
    return {{a(0, 0) * v[0] + a(0, 1) * v[1] + a(0, 2) * v[2],
             a(1, 0) * v[0] + a(1, 1) * v[1] + a(1, 2) * v[2],
             a(2, 0) * v[0] + a(2, 1) * v[1] + a(2, 2) * v[2]}};
  }
  [[nodiscard]] friend constexpr Mat3 operator+(const Mat3& a, const Mat3& b) noexcept {
    Mat3 c;
    for (std::size_t k = 0; k < 9; ++k) c.m[k] = a.m[k] + b.m[k];
    return c;
  }
  [[nodiscard]] friend constexpr Mat3 operator-(const Mat3& a, const Mat3& b) noexcept {
    Mat3 c;
    for (std::size_t k = 0; k < 9; ++k) c.m[k] = a.m[k] - b.m[k];
    return c;
  }
  [[nodiscard]] friend constexpr Mat3 operator*(T s, const Mat3& a) noexcept {
    Mat3 c;
    for (std::size_t k = 0; k < 9; ++k) c.m[k] = s * a.m[k];
    return c;
  }
  [[nodiscard]] friend bool operator==(const Mat3& a, const Mat3& b) noexcept { return a.m == b.m; }
};

using Mat3f = Mat3<float>;
using Mat3d = Mat3<double>;

/// Determinant by cofactor expansion along the first row.
template <class T>
[[nodiscard]] constexpr T determinant(const Mat3<T>& a) noexcept {
  return a(0, 0) * (a(1, 1) * a(2, 2) - a(1, 2) * a(2, 1)) -
         a(0, 1) * (a(1, 0) * a(2, 2) - a(1, 2) * a(2, 0)) +
         a(0, 2) * (a(1, 0) * a(2, 1) - a(1, 1) * a(2, 0));
}

/// Frobenius norm of a - b: the distance every round-trip tolerance in docs/guarantees.md uses.
template <class T>
[[nodiscard]] inline T frobenius_distance(const Mat3<T>& a, const Mat3<T>& b) noexcept {
  T s = 0;
  for (std::size_t k = 0; k < 9; ++k) s += (a.m[k] - b.m[k]) * (a.m[k] - b.m[k]);
  return std::sqrt(s);
}

/// v_to = R v_from: the vector v rotated by R (active), or equivalently v's coordinates in
/// the frame R maps to. For a quaternion, gimbal::rotate(q, v) in core/quaternion.hpp.
template <class T>
[[nodiscard]] constexpr Vec3<T> rotate(const Mat3<T>& R, const Vec3<T>& v) noexcept {
  return R * v;
}

}  // namespace gimbal

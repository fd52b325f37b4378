#pragma once
// Quaternions, Hamilton convention, with the component order explicit at every boundary.

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "gimbal/core/scalar.hpp"
#include "gimbal/core/vec3.hpp"

namespace gimbal {

/// Where w goes in four numbers stored side by side.
enum class QuaternionOrder : std::uint8_t {
  wxyz,  ///< scalar first: Eigen's constructor, transforms3d, the CLI's `quat`
  xyzw,  ///< scalar last: SciPy's as_quat, ROS, three.js, Eigen's coeffs()
};

/// A quaternion w + x i + y j + z k with Hamilton's product (i j = k), as in Eigen, SciPy and
/// ROS. A unit quaternion q represents the rotation v -> q v q*. There is no four-number
/// constructor: build with from_wxyz or from_xyzw so the component order is always spelled out.
template <class T>
class Quaternion {
 public:
  constexpr Quaternion() noexcept = default;  // identity

  [[nodiscard]] static constexpr Quaternion from_wxyz(T w, T x, T y, T z) noexcept {
    return Quaternion(w, x, y, z);
  }
  [[nodiscard]] static constexpr Quaternion from_xyzw(T x, T y, T z, T w) noexcept {
    return Quaternion(w, x, y, z);
  }
  /// Reads four numbers p[0..4) in `order` (any alignment).
  [[nodiscard]] static constexpr Quaternion from(QuaternionOrder order, const T* p) noexcept {
    return order == QuaternionOrder::wxyz ? Quaternion(p[0], p[1], p[2], p[3])
                                          : Quaternion(p[3], p[0], p[1], p[2]);
  }
  [[nodiscard]] static constexpr Quaternion identity() noexcept { return {}; }

  [[nodiscard]] constexpr T w() const noexcept { return w_; }
  [[nodiscard]] constexpr T x() const noexcept { return x_; }
  [[nodiscard]] constexpr T y() const noexcept { return y_; }
  [[nodiscard]] constexpr T z() const noexcept { return z_; }
  [[nodiscard]] constexpr Vec3<T> vec() const noexcept { return {{x_, y_, z_}}; }

  [[nodiscard]] constexpr std::array<T, 4> to_wxyz() const noexcept { return {w_, x_, y_, z_}; }
  [[nodiscard]] constexpr std::array<T, 4> to_xyzw() const noexcept { return {x_, y_, z_, w_}; }
  /// The four components in `order`.
  [[nodiscard]] constexpr std::array<T, 4> to(QuaternionOrder order) const noexcept {
    return order == QuaternionOrder::wxyz ? to_wxyz() : to_xyzw();
  }
  /// Writes the four components in `order` to p[0..4) (any alignment).
  constexpr void store(QuaternionOrder order, T* p) const noexcept {
    const std::array<T, 4> a = to(order);
    for (std::size_t k = 0; k < 4; ++k) p[k] = a[k];
  }

  [[nodiscard]] constexpr Quaternion conjugate() const noexcept {
    return Quaternion(w_, -x_, -y_, -z_);
  }
  [[nodiscard]] constexpr T squared_norm() const noexcept {
    return w_ * w_ + x_ * x_ + y_ * y_ + z_ * z_;
  }
  /// |q|, without spurious underflow or overflow for tiny or huge components.
  [[nodiscard]] T norm() const noexcept { return detail::scaled_norm(to_wxyz()); }
  /// q / |q|, for any non-zero finite q. A zero quaternion gives NaN components.
  [[nodiscard]] Quaternion normalized() const noexcept {
    const T n = norm();
    return Quaternion(w_ / n, x_ / n, y_ / n, z_ / n);
  }
  /// The same rotation with w >= 0; when w == 0, the first non-zero of x, y, z is positive.
  /// This is the sign every gimbal conversion returns (docs/conventions.md, "Quaternions").
  [[nodiscard]] constexpr Quaternion canonical() const noexcept {
    const bool flip =
        w_ < 0 || (w_ == 0 && (x_ < 0 || (x_ == 0 && (y_ < 0 || (y_ == 0 && z_ < 0)))));
    return flip ? Quaternion(-w_, -x_, -y_, -z_) : *this;
  }

  /// Hamilton product a * b: the rotation b first, then a.
  [[nodiscard]] friend constexpr Quaternion operator*(const Quaternion& a,
                                                      const Quaternion& b) noexcept {
    return Quaternion(a.w_ * b.w_ - a.x_ * b.x_ - a.y_ * b.y_ - a.z_ * b.z_,
                      a.w_ * b.x_ + a.x_ * b.w_ + a.y_ * b.z_ - a.z_ * b.y_,
                      a.w_ * b.y_ - a.x_ * b.z_ + a.y_ * b.w_ + a.z_ * b.x_,
                      a.w_ * b.z_ + a.x_ * b.y_ - a.y_ * b.x_ + a.z_ * b.w_);
  }
  [[nodiscard]] friend constexpr bool operator==(const Quaternion& a,
                                                 const Quaternion& b) noexcept {
    return a.w_ == b.w_ && a.x_ == b.x_ && a.y_ == b.y_ && a.z_ == b.z_;
  }

 private:
  constexpr Quaternion(T w, T x, T y, T z) noexcept : w_(w), x_(x), y_(y), z_(z) {}
  T w_ = 1, x_ = 0, y_ = 0, z_ = 0;
};

using Quatf = Quaternion<float>;
using Quatd = Quaternion<double>;

namespace detail {

/// How far | |q|^2 - 1 | may stray before GIMBAL_ASSERT calls a quaternion non-unit: far
/// beyond rounding (and the drift of long products), within what a front end would accept as
/// input (kInputTolerance).
template <class T>
inline constexpr T kUnitAssertTolerance = sizeof(T) >= 8 ? T(1e-5) : T(1e-4);

/// The unit-quaternion precondition as GIMBAL_ASSERT tests it: false only for a finite q
/// whose | |q|^2 - 1 | exceeds kUnitAssertTolerance. NaN and Inf pass: the functions document
/// NaN output for them, so they are input to report, not a misuse.
template <class T>
[[nodiscard]] constexpr bool unit_or_non_finite(const Quaternion<T>& q) noexcept {
  const T d = q.squared_norm() - T(1);
  return (d <= kUnitAssertTolerance<T> && d >= -kUnitAssertTolerance<T>) || !(d - d == T(0));
}

}  // namespace detail

/// Rotates v by the unit quaternion q: q v q*, via v + 2w (u x v) + 2 u x (u x v), u = q.vec().
template <class T>
[[nodiscard]] constexpr Vec3<T> rotate(const Quaternion<T>& q, const Vec3<T>& v) noexcept {
  const Vec3<T> u = q.vec();
  const Vec3<T> t = T(2) * cross(u, v);
  return v + q.w() * t + cross(u, t);
}

}  // namespace gimbal

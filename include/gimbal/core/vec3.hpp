#pragma once
// Fixed-size 3-vector of float or double.

#include <array>
#include <cmath>

namespace gimbal {

/// A column 3-vector. Plain aggregate: Vec3d{1.0, 2.0, 3.0}.
template <class T>
struct Vec3 {
  std::array<T, 3> v{};

  [[nodiscard]] constexpr T& operator[](int i) noexcept { return v[static_cast<std::size_t>(i)]; }
  [[nodiscard]] constexpr const T& operator[](int i) const noexcept {
    return v[static_cast<std::size_t>(i)];
  }
  [[nodiscard]] constexpr T x() const noexcept { return v[0]; }
  [[nodiscard]] constexpr T y() const noexcept { return v[1]; }
  [[nodiscard]] constexpr T z() const noexcept { return v[2]; }

  [[nodiscard]] friend constexpr Vec3 operator+(const Vec3& a, const Vec3& b) noexcept {
    return {{a.v[0] + b.v[0], a.v[1] + b.v[1], a.v[2] + b.v[2]}};
  }
  [[nodiscard]] friend constexpr Vec3 operator-(const Vec3& a, const Vec3& b) noexcept {
    return {{a.v[0] - b.v[0], a.v[1] - b.v[1], a.v[2] - b.v[2]}};
  }
  [[nodiscard]] friend constexpr Vec3 operator-(const Vec3& a) noexcept {
    return {{-a.v[0], -a.v[1], -a.v[2]}};
  }
  [[nodiscard]] friend constexpr Vec3 operator*(T s, const Vec3& a) noexcept {
    return {{s * a.v[0], s * a.v[1], s * a.v[2]}};
  }
  [[nodiscard]] friend constexpr Vec3 operator*(const Vec3& a, T s) noexcept { return s * a; }
  [[nodiscard]] friend bool operator==(const Vec3& a, const Vec3& b) noexcept { return a.v == b.v; }
};

using Vec3f = Vec3<float>;
using Vec3d = Vec3<double>;

template <class T>
[[nodiscard]] constexpr T dot(const Vec3<T>& a, const Vec3<T>& b) noexcept {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

template <class T>
[[nodiscard]] constexpr Vec3<T> cross(const Vec3<T>& a, const Vec3<T>& b) noexcept {
  return {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
}

template <class T>
[[nodiscard]] inline T norm(const Vec3<T>& a) noexcept {
  return std::sqrt(dot(a, a));
}

}  // namespace gimbal

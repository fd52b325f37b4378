#pragma once
// Exponential coordinates of a pose (a twist of se(3)): six numbers, order spelled out.

#include <array>
#include <cstddef>

#include "gimbal/core/vec3.hpp"

namespace gimbal {

/// Where the rotational part omega goes in six numbers stored side by side.
enum class TwistOrder : unsigned char {
  omega_v,  ///< (omega, v): SciPy's as_exp_coords, GTSAM's Pose3::Logmap, pytransform3d
  v_omega,  ///< (v, omega): Sophus's SE3::log, manif's SE3Tangent, Barfoot's xi = (rho, phi)
};

/// A twist xi = (omega, v) in se(3): exp(xi) is the pose reached by rotating at omega and
/// translating at v (both in the moving frame) for unit time: R = exp([omega]x),
/// t = J_l(omega) v (ops/se3.hpp; docs/poses.md, "Exponential coordinates"). omega is in
/// radians (a rotation vector), v in the translation's unit. There is no six-number
/// constructor: build with from_omega_v / from_v_omega so the order is always spelled out.
template <class T>
class Twist {
 public:
  constexpr Twist() noexcept = default;  // zero: the identity pose

  [[nodiscard]] static constexpr Twist from_omega_v(const Vec3<T>& omega,
                                                    const Vec3<T>& v) noexcept {
    return Twist(omega, v);
  }
  [[nodiscard]] static constexpr Twist from_v_omega(const Vec3<T>& v,
                                                    const Vec3<T>& omega) noexcept {
    return Twist(omega, v);
  }
  /// Reads six numbers p[0..6) in `order` (any alignment).
  [[nodiscard]] static constexpr Twist from(TwistOrder order, const T* p) noexcept {
    const Vec3<T> a{{p[0], p[1], p[2]}};
    const Vec3<T> b{{p[3], p[4], p[5]}};
    return order == TwistOrder::omega_v ? Twist(a, b) : Twist(b, a);
  }

  /// The rotational part: a rotation vector, radians.
  [[nodiscard]] constexpr const Vec3<T>& omega() const noexcept { return omega_; }
  /// The translational part (not the pose's translation: t = J_l(omega) v).
  [[nodiscard]] constexpr const Vec3<T>& v() const noexcept { return v_; }

  /// The six numbers in `order`.
  [[nodiscard]] constexpr std::array<T, 6> to(TwistOrder order) const noexcept {
    const Vec3<T>& a = order == TwistOrder::omega_v ? omega_ : v_;
    const Vec3<T>& b = order == TwistOrder::omega_v ? v_ : omega_;
    return {a[0], a[1], a[2], b[0], b[1], b[2]};
  }
  /// Writes the six numbers in `order` to p[0..6) (any alignment).
  constexpr void store(TwistOrder order, T* p) const noexcept {
    const std::array<T, 6> a = to(order);
    for (std::size_t k = 0; k < 6; ++k) p[k] = a[k];
  }

  [[nodiscard]] friend constexpr Twist operator*(T s, const Twist& x) noexcept {
    return Twist(s * x.omega_, s * x.v_);
  }
  [[nodiscard]] friend constexpr Twist operator+(const Twist& a, const Twist& b) noexcept {
    return Twist(a.omega_ + b.omega_, a.v_ + b.v_);
  }
  [[nodiscard]] friend constexpr Twist operator-(const Twist& a) noexcept {
    return Twist(-a.omega_, -a.v_);
  }
  [[nodiscard]] friend bool operator==(const Twist& a, const Twist& b) noexcept {
    return a.omega_ == b.omega_ && a.v_ == b.v_;
  }

 private:
  constexpr Twist(const Vec3<T>& omega, const Vec3<T>& v) noexcept : omega_(omega), v_(v) {}
  Vec3<T> omega_{};
  Vec3<T> v_{};
};

using Twistf = Twist<float>;
using Twistd = Twist<double>;

}  // namespace gimbal

#pragma once
// A rotation as one 3-vector: axis times angle (the exponential coordinates of SO(3)).

#include "gimbal/core/scalar.hpp"
#include "gimbal/core/vec3.hpp"

namespace gimbal {

/// The rotation by |r| radians about r / |r| (right-handed); the zero vector is the identity.
/// SciPy calls it a rotvec, Sophus the tangent of SO(3): R = exp([r]x). Conversions in
/// convert/axis_angle.hpp; docs/conventions.md, "Axis-angle and rotation vectors".
/// Build from a vector, so a Vec3 never passes as one by accident:
/// RotationVector(Vec3d{{0.0, 0.0, kPi<double> / 2}}).
template <class T>
class RotationVector {
 public:
  constexpr RotationVector() noexcept = default;
  constexpr explicit RotationVector(const Vec3<T>& axis_times_angle) noexcept
      : r_(axis_times_angle) {}

  /// axis * angle, radians.
  [[nodiscard]] constexpr Vec3<T> vector() const noexcept { return r_; }
  /// The rotation angle |r| in radians (without spurious underflow or overflow).
  [[nodiscard]] T angle() const noexcept { return detail::scaled_norm(r_.v); }

  [[nodiscard]] friend bool operator==(const RotationVector& a, const RotationVector& b) noexcept {
    return a.r_ == b.r_;
  }
  [[nodiscard]] friend bool operator!=(const RotationVector& a, const RotationVector& b) noexcept {
    return !(a == b);
  }

 private:
  Vec3<T> r_{};
};

template <class T>
RotationVector(const Vec3<T>&) -> RotationVector<T>;

using RotationVectorf = RotationVector<float>;
using RotationVectord = RotationVector<double>;

}  // namespace gimbal

#pragma once
// Unit dual quaternions: a pose as q_r + eps q_d, with the component order spelled out.

#include <array>
#include <cstddef>

#include "gimbal/core/quaternion.hpp"

namespace gimbal {

/// A dual quaternion q_r + eps q_d (eps^2 = 0). As a pose (convert/pose_dual_quaternion.hpp):
/// q_r is the rotation's unit quaternion and q_d = (1/2) t q_r, t = (0, t) a pure quaternion
/// ([14], sec. 2; docs/poses.md, "Dual quaternions"); q and -q are the same pose. The eight numbers
/// are stored real part first, each part in a QuaternionOrder: SciPy's as_dual_quat is
/// (xyzw, xyzw), pytransform3d's dual quaternion (wxyz, wxyz).
template <class T>
struct DualQuaternion {
  Quaternion<T> real;
  Quaternion<T> dual = Quaternion<T>::from_wxyz(T(0), T(0), T(0), T(0));

  /// Reads eight numbers p[0..8): real part then dual part, each in `order` (any alignment).
  [[nodiscard]] static constexpr DualQuaternion from(QuaternionOrder order, const T* p) noexcept {
    return {Quaternion<T>::from(order, p), Quaternion<T>::from(order, p + 4)};
  }
  /// The eight numbers: real part then dual part, each in `order`.
  [[nodiscard]] constexpr std::array<T, 8> to(QuaternionOrder order) const noexcept {
    const std::array<T, 4> r = real.to(order);
    const std::array<T, 4> d = dual.to(order);
    return {r[0], r[1], r[2], r[3], d[0], d[1], d[2], d[3]};
  }
  constexpr void store(QuaternionOrder order, T* p) const noexcept {
    const std::array<T, 8> a = to(order);
    for (std::size_t k = 0; k < 8; ++k) p[k] = a[k];
  }

  /// (a_r + eps a_d)(b_r + eps b_d) = a_r b_r + eps (a_r b_d + a_d b_r): the pose b first.
  [[nodiscard]] friend constexpr DualQuaternion operator*(const DualQuaternion& a,
                                                          const DualQuaternion& b) noexcept {
    const Quaternion<T> x = a.real * b.dual;
    const Quaternion<T> y = a.dual * b.real;
    return {a.real * b.real,
            Quaternion<T>::from_wxyz(x.w() + y.w(), x.x() + y.x(), x.y() + y.y(), x.z() + y.z())};
  }
};

using DualQuatf = DualQuaternion<float>;
using DualQuatd = DualQuaternion<double>;

}  // namespace gimbal

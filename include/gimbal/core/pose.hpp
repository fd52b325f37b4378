#pragma once
// A rigid transform (pose): a rotation and a translation, x_parent = R x_child + t.

#include "gimbal/core/mat3.hpp"
#include "gimbal/core/vec3.hpp"

namespace gimbal {

/// The pose of a child frame in a parent frame: its rotation R (the child's axes written in the
/// parent, the tutorial's n o a columns) and its origin t (the tutorial's p), so that a point
/// with child coordinates x has parent coordinates R x + t; as a 4x4 matrix [R t; 0 0 0 1]
/// (docs/poses.md). Name a pose after its frames, as a rotation: `world_from_body`.
/// The rotation is a precondition (a proper rotation to rounding); input is checked by the
/// front ends (convert/pose_matrix4.hpp's check_matrix4), never here.
template <class T>
class Pose {
 public:
  constexpr Pose() noexcept = default;  // identity
  constexpr Pose(const Mat3<T>& rotation, const Vec3<T>& translation) noexcept
      : R_(rotation), t_(translation) {}

  [[nodiscard]] static constexpr Pose identity() noexcept { return {}; }
  /// A pure translation (R = I).
  [[nodiscard]] static constexpr Pose from_translation(const Vec3<T>& t) noexcept {
    return Pose(Mat3<T>::identity(), t);
  }
  /// A pure rotation (t = 0).
  [[nodiscard]] static constexpr Pose from_rotation(const Mat3<T>& R) noexcept {
    return Pose(R, Vec3<T>{});
  }

  [[nodiscard]] constexpr const Mat3<T>& rotation() const noexcept { return R_; }
  [[nodiscard]] constexpr const Vec3<T>& translation() const noexcept { return t_; }

  /// x_parent = R x_child + t: a point moves with the translation.
  [[nodiscard]] constexpr Vec3<T> apply_point(const Vec3<T>& x) const noexcept {
    return R_ * x + t_;
  }
  /// d_parent = R d_child: a direction (a difference of points, a velocity) does not.
  [[nodiscard]] constexpr Vec3<T> apply_direction(const Vec3<T>& d) const noexcept {
    return R_ * d;
  }
  /// child_from_parent = [R^T, -R^T t].
  [[nodiscard]] constexpr Pose inverse() const noexcept {
    const Mat3<T> Rt = R_.transpose();
    return Pose(Rt, -(Rt * t_));
  }

  /// a_from_c = a_from_b * b_from_c = [Ra Rb, Ra tb + ta]: b_from_c first, then a_from_b.
  [[nodiscard]] friend constexpr Pose operator*(const Pose& a_from_b,
                                                const Pose& b_from_c) noexcept {
    return Pose(a_from_b.R_ * b_from_c.R_, a_from_b.R_ * b_from_c.t_ + a_from_b.t_);
  }
  [[nodiscard]] friend bool operator==(const Pose& a, const Pose& b) noexcept {
    return a.R_ == b.R_ && a.t_ == b.t_;
  }
  [[nodiscard]] friend bool operator!=(const Pose& a, const Pose& b) noexcept { return !(a == b); }

 private:
  Mat3<T> R_ = Mat3<T>::identity();
  Vec3<T> t_{};
};

using Posef = Pose<float>;
using Posed = Pose<double>;

}  // namespace gimbal

#pragma once
// Screw parameters of a pose (Chasles): rotate about a line and slide along it.

#include <limits>

#include "gimbal/core/vec3.hpp"

namespace gimbal {

/// Every pose is a rotation by `angle` about the line through `point` with unit `direction`
/// followed by a slide of pitch * angle along it (Chasles' theorem; [13], sec. 3.3, the form of
/// pytransform3d's screw_parameters). `point` is the point of the line nearest the origin,
/// angle in [0, pi]. A pure translation has pitch = +inf, angle = its length, direction along
/// it and point 0; the identity has angle 0, pitch 0, direction +x (docs/poses.md).
template <class T>
struct ScrewParameters {
  Vec3<T> point{};
  Vec3<T> direction{{T(1), T(0), T(0)}};
  T pitch = 0;
  T angle = 0;

  [[nodiscard]] constexpr bool is_pure_translation() const noexcept {
    return pitch == std::numeric_limits<T>::infinity();
  }
};

}  // namespace gimbal

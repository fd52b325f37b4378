#pragma once
// Closed forms written out entry by entry, independent of gimbal's own product formulas.

#include <array>
#include <cmath>

namespace gimbal::test {

/// The tutorial's ZYX (roll-pitch-yaw) matrix Rz(psi) Ry(theta) Rx(phi), row-major, from the
/// KITECH tutorial *Euler Angles and Rotation Matrix* (docs/references.md), in T's arithmetic.
template <class T>
std::array<T, 9> tutorial_zyx_matrix(T psi, T theta, T phi) {
  using std::cos;
  using std::sin;
  const T cps = cos(psi), sps = sin(psi), ct = cos(theta), st = sin(theta), cph = cos(phi),
          sph = sin(phi);
  return {cps * ct,
          cps * st * sph - sps * cph,
          cps * st * cph + sps * sph,
          sps * ct,
          sps * st * sph + cps * cph,
          sps * st * cph - cps * sph,
          -st,
          ct * sph,
          ct * cph};
}

}  // namespace gimbal::test

#pragma once
// Closed-form motions shared by the series tests.

#include <cmath>

#include "gimbal/convert/axis_angle.hpp"
#include "gimbal/core/quaternion.hpp"
#include "gimbal/core/vec3.hpp"

namespace gimbal::test {

/// R(t) = exp(t [a]x) R0 exp(t [c]x): constant rate a in world axes composed with constant
/// rate c in body axes. dR/dt = [a]x R + R [c]x, so
///   omega_body = R^T a + c,   omega_world = a + R c,
///   alpha_body = d/dt (R^T a) = (R^T a) x omega_body  (alpha_body()).
/// a = W z, c = -W z, R0 = exp(beta x) is the classic coning motion; a = 0 a constant-rate
/// rotation about a fixed body axis.
struct Motion {
  Vec3d a, c;
  Quatd r0;

  [[nodiscard]] Quatd at(double t) const {
    return to_quaternion(RotationVector(t * a)) * r0 * to_quaternion(RotationVector(t * c));
  }
  [[nodiscard]] Vec3d omega_body(double t) const { return rotate(at(t).conjugate(), a) + c; }
  [[nodiscard]] Vec3d omega_world(double t) const { return a + rotate(at(t), c); }
  /// d omega_body/dt = d(R^T a)/dt = -[omega_body]x R^T a = (R^T a) x omega_body
  /// (R^T' = -[omega_body]x R^T), and d omega_world/dt = R alpha_body.
  [[nodiscard]] Vec3d alpha_body(double t) const {
    const Vec3d rta = rotate(at(t).conjugate(), a);
    return cross(rta, omega_body(t));
  }
};

inline double quat_distance(const Quatd& p, const Quatd& q) {
  const double d1 = std::hypot(std::hypot(p.w() - q.w(), p.x() - q.x()),
                               std::hypot(p.y() - q.y(), p.z() - q.z()));
  const double d2 = std::hypot(std::hypot(p.w() + q.w(), p.x() + q.x()),
                               std::hypot(p.y() + q.y(), p.z() + q.z()));
  return std::fmin(d1, d2);
}

inline double vec_distance(const Vec3d& u, const Vec3d& v) { return norm(u - v); }

}  // namespace gimbal::test

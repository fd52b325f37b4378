#pragma once
// Euler-angle kinematics for all 24 conventions: the matrix that maps the three angle rates
// to the angular velocity (body or fixed frame), its inverse with the singularity reported,
// and the Jacobian of the rotation matrix with respect to the three angles.
//
// Derivation (docs/toolkit.md, "Kinematics"). Write R = to_matrix(e) as three factors, left
// to right, R = F1 F2 F3 with F_k = exp(s_k [b_k]x) (intrinsic: s = (first, second, third);
// extrinsic: s = (third, second, first); see euler_to_matrix.hpp). Then
//   dR/ds_k = F1..F_{k-1} [b_k]x F_k..F3 = [c_k]x R = R [d_k]x,
//   c_k = F1..F_{k-1} b_k            (the k-th axis in the fixed frame),
//   d_k = (F_{k+1}..F3)^T b_k        (the k-th axis in the body frame),
// so with omega_fixed^ = dR/dt R^T and omega_body^ = R^T dR/dt (R maps body to fixed),
//   omega_fixed = sum_k c_k ds_k/dt,   omega_body = sum_k d_k ds_k/dt = R^T omega_fixed.
// The columns of the rate matrices are the c_k (or d_k), placed in the user's angle order.
// The middle column is orthogonal to the other two; the outer two columns make the angle
// whose sine is |cos(middle)| (Tait-Bryan) or |sin(middle)| (proper Euler), so
// |det| = |cos(second)| or |sin(second)|: zero exactly at gimbal lock.

#include <array>
#include <cmath>

#include "gimbal/convert/elementary.hpp"
#include "gimbal/convert/euler_to_matrix.hpp"
#include "gimbal/convert/matrix_to_euler.hpp"
#include "gimbal/core/euler_angles.hpp"
#include "gimbal/core/mat3.hpp"
#include "gimbal/core/scalar.hpp"
#include "gimbal/ops/skew.hpp"

namespace gimbal {

/// The frame an angular velocity is written in. R = to_matrix(e) maps body coordinates to
/// fixed (reference, world) coordinates: omega_fixed = R omega_body.
enum class VelocityFrame : std::uint8_t {
  body,   ///< omega_body: R^T dR/dt = [omega_body]x (what a body-mounted gyro measures)
  fixed,  ///< omega_fixed: dR/dt R^T = [omega_fixed]x
};

/// The inverse map, angular velocity -> Euler-angle rates, and how close it is to singular.
template <class T>
struct EulerRateInverse {
  /// rates = matrix * omega. Away from the singularity, the exact inverse of
  /// euler_rates_to_angular_velocity. At the singularity (`singular`), the minimum-norm
  /// (Moore-Penrose) inverse of the matrix at the pole: the rate about the shared outer axis
  /// is split equally between first and third angle, and the part of omega along the one
  /// direction no rate can produce (first column x middle column) is dropped. Always finite.
  Mat3<T> matrix = Mat3<T>::identity();
  /// True when |determinant| <= the tolerance passed in: the Euler rates are not determined
  /// by omega (gimbal lock; only the sum or difference of the outer rates is).
  bool singular = false;
  /// Determinant of the rate -> omega matrix: +-cos(second) (Tait-Bryan) or +-sin(second)
  /// (proper Euler) to rounding; the rates amplify omega by up to 1/|determinant|.
  T determinant = 1;
};

namespace detail {

/// c_k (fixed) or d_k (body) of the header comment, in the user's angle order.
template <class T>
[[nodiscard]] inline std::array<Vec3<T>, 3> rate_axes(const EulerAngles<T>& e,
                                                      VelocityFrame frame) noexcept {
  const auto& a = e.convention.axes;
  const bool intrinsic = e.convention.is_intrinsic();
  // Factor k (left to right) is user angle u[k].
  const int u[3] = {intrinsic ? 0 : 2, 1, intrinsic ? 2 : 0};
  const T s[3] = {e.first, e.second, e.third};
  Axis b[3];
  Mat3<T> F[3];
  for (int k = 0; k < 3; ++k) {
    b[k] = a[static_cast<std::size_t>(u[k])];
    F[k] = rotation_about(b[k], s[u[k]]);
  }
  std::array<Vec3<T>, 3> out{};
  if (frame == VelocityFrame::fixed) {
    out[static_cast<std::size_t>(u[0])] = unit_vector<T>(b[0]);
    out[static_cast<std::size_t>(u[1])] = F[0] * unit_vector<T>(b[1]);
    out[static_cast<std::size_t>(u[2])] = F[0] * (F[1] * unit_vector<T>(b[2]));
  } else {
    out[static_cast<std::size_t>(u[2])] = unit_vector<T>(b[2]);
    out[static_cast<std::size_t>(u[1])] = F[2].transpose() * unit_vector<T>(b[1]);
    out[static_cast<std::size_t>(u[0])] =
        F[2].transpose() * (F[1].transpose() * unit_vector<T>(b[0]));
  }
  return out;
}

template <class T>
[[nodiscard]] constexpr Mat3<T> from_columns(const Vec3<T>& c0, const Vec3<T>& c1,
                                             const Vec3<T>& c2) noexcept {
  return Mat3<T>::from_rows(c0[0], c1[0], c2[0], c0[1], c1[1], c2[1], c0[2], c1[2], c2[2]);
}

template <class T>
[[nodiscard]] constexpr Mat3<T> from_rows(const Vec3<T>& r0, const Vec3<T>& r1,
                                          const Vec3<T>& r2) noexcept {
  return Mat3<T>::from_rows(r0[0], r0[1], r0[2], r1[0], r1[1], r1[2], r2[0], r2[1], r2[2]);
}

}  // namespace detail

/// The matrix W with omega = W (d first/dt, d second/dt, d third/dt), omega in `frame`, for
/// the Euler angles e of any convention (angles in radians, rates in rad per unit time).
/// Column i is the unit axis of angle i written in `frame` (header comment). Total: defined
/// for all angles, including gimbal lock, where it has rank 2.
template <class T>
[[nodiscard]] inline Mat3<T> euler_rates_to_angular_velocity(const EulerAngles<T>& e,
                                                             VelocityFrame frame) noexcept {
  const auto c = detail::rate_axes(e, frame);
  return detail::from_columns(c[0], c[1], c[2]);
}

/// The inverse map, omega in `frame` -> (d first/dt, d second/dt, d third/dt), for any
/// convention. `singular` is set when |det W| = |cos(second)| (Tait-Bryan) or |sin(second)|
/// (proper) is at most `tolerance` (default: kLockTolerance, the same eps as to_euler's
/// gimbal-lock test), and `matrix` is then the minimum-norm inverse at the pole; never Inf or
/// NaN for finite angles. Away from it the inverse is the cofactor formula (rows c2 x c3,
/// c3 x c1, c1 x c2 over det), exact to rounding times the condition 1/|det|.
template <class T>
[[nodiscard]] inline EulerRateInverse<T> angular_velocity_to_euler_rates(
    const EulerAngles<T>& e, VelocityFrame frame, T tolerance = kLockTolerance<T>) noexcept {
  const auto c = detail::rate_axes(e, frame);
  EulerRateInverse<T> out;
  const Vec3<T> r0 = cross(c[1], c[2]), r1 = cross(c[2], c[0]), r2 = cross(c[0], c[1]);
  out.determinant = dot(c[0], r0);
  if (!(std::abs(out.determinant) <= tolerance)) {
    const T inv = T(1) / out.determinant;
    out.matrix = detail::from_rows(inv * r0, inv * r1, inv * r2);
    return out;
  }
  out.singular = true;
  // At the pole c[2] = sign c[0]; omega = (rate0 + sign rate2) c[0] + rate1 c[1] + (rest
  // along c[0] x c[1]). Minimum norm: rate0 = sign rate2 = (u . omega) / 2, rate1 = c[1] . omega.
  const T sign = dot(c[0], c[2]) >= 0 ? T(1) : T(-1);
  Vec3<T> u = c[0] + sign * c[2];
  u = (T(1) / norm(u)) * u;
  out.matrix = detail::from_rows(T(0.5) * u, c[1], (sign * T(0.5)) * u);
  return out;
}

/// The Jacobian of to_matrix(e) with respect to the angles: {dR/d first, dR/d second,
/// dR/d third}, each dR/d angle_i = [c_i]x R with c_i the i-th column of
/// euler_rates_to_angular_velocity(e, fixed). Any convention, any angles (radians).
template <class T>
[[nodiscard]] inline std::array<Mat3<T>, 3> rotation_jacobian(const EulerAngles<T>& e) noexcept {
  const auto c = detail::rate_axes(e, VelocityFrame::fixed);
  const Mat3<T> R = to_matrix(e);
  return {skew(c[0]) * R, skew(c[1]) * R, skew(c[2]) * R};
}

}  // namespace gimbal

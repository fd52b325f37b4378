#pragma once
// Angular velocity from a timed series of orientations (what MATLAB's angvel estimates), by
// finite differences on SO(3). docs/series.md, "Angular velocity from a series".
//
// Write R(t_i + s) = R_i exp([phi(s)]x) (R maps body to world). Then phi(0) = 0,
// phi'(0) = omega_body(t_i) and phi''(0) = d omega_body / dt (the correction term
// [phi]x phi' / 2 of the inverse right Jacobian vanishes at s = 0 to that order), so the
// tangent-space samples
//   phi_+ = log(R_i^T R_{i+1}) = phi(h_+),   phi_- = log(R_i^T R_{i-1}) = phi(-h_-)
// give the three-point central difference of a function with phi(0) = 0 (the non-uniform
// formula numpy.gradient uses):
//   omega_body,i = (h_-^2 phi_+ - h_+^2 phi_-) / (h_+ h_- (h_+ + h_-)),   error O(h^2),
// and one-sided differences at the ends, omega_0 = phi_+ / h_+, omega_{n-1} = -phi_- / h_-,
// error O(h). omega_world = R_i omega_body. Both are exact (to rounding) for a rotation at
// constant rate about a fixed axis. log(R_i^T R_{i-1}) = -log(R_{i-1}^T R_i), so each
// interval's log is taken once. The log is to_rotvec of the relative quaternion in canonical
// sign, so q and -q give the same rate (sign-robust); it returns the rotation of angle <= pi,
// so the samples must be dense enough that the body turns less than pi between two of them.

#include <cstddef>
#include <vector>

#include "gimbal/convert/axis_angle.hpp"
#include "gimbal/convert/quaternion_matrix.hpp"
#include "gimbal/core/mat3.hpp"
#include "gimbal/core/quaternion.hpp"
#include "gimbal/core/vec3.hpp"
#include "gimbal/ops/kinematics.hpp"
#include "gimbal/ops/series_status.hpp"

namespace gimbal {

namespace detail {

/// Relative rotations up to kLogSeriesRange take a series instead of atan2: with z = tan(beta/2)
/// = n / (|q| + w) for the half angle beta = atan2(n, w), log q = 4 atan(z) / n v =
/// 4 P(z^2) / (|q| + w) v, P(s) = atan(sqrt s)/sqrt s = sum_k (-1)^k s^k / (2k + 1). For
/// z^2 <= 0.04 (a rotation of up to 45 degrees between samples) the first omitted term of the
/// 13 written is below 0.04^13 / 27 = 2.5e-20: exact to rounding, scale-invariant in q (as
/// to_rotvec), and no division by n, so the identity needs no special case.
template <class T>
inline constexpr T kLogSeriesRange = T(0.04);

template <class T>
[[nodiscard]] GIMBAL_SERIES_INLINE Vec3<T> log_relative(const Quaternion<T>& q) noexcept {
  const T sign = q.w() < T(0) ? T(-1) : T(1);
  const T w = sign * q.w();
  const Vec3<T> v = sign * q.vec();
  const T n2 = dot(v, v);
  const T d = std::sqrt(n2 + w * w) + w;
  const T z2 = n2 / (d * d);
  if (!(z2 <= kLogSeriesRange<T>)) return to_rotation_vector(q).vector();
  // P(z2) = sum_{k<13} c_k (-z2)^k, c_k = 1/(2k + 1), by Estrin's scheme (short dependency chain).
  const T x = -z2, x2 = x * x, x4 = x2 * x2, x8 = x4 * x4;
  const T e0 = T(1) + x / T(3), e1 = T(1) / T(5) + x / T(7), e2 = T(1) / T(9) + x / T(11);
  const T e3 = T(1) / T(13) + x / T(15), e4 = T(1) / T(17) + x / T(19),
          e5 = T(1) / T(21) + x / T(23);
  const T p = (e0 + e1 * x2) + (e2 + e3 * x2) * x4 + ((e4 + e5 * x2) + x4 / T(25)) * x8;
  return (T(4) * p / d) * v;
}

}  // namespace detail

/// Angular velocity at every sample of the series (times[i], R_i), i < n, in `frame`
/// (VelocityFrame::body: what a body-mounted gyro measures; fixed: in world axes), in radians
/// per unit of `times`, handed to sink(i, omega) in order of i. The rotations come from
/// world_from_body(i), called once per i in increasing order (so a front end can read and
/// check its own layout in the same pass). Needs n >= 2, finite strictly increasing times and
/// finite quaternions; otherwise returns the status (index of the first offender), having
/// handed over the samples before it (the checks run in the same single pass over the data
/// as the estimate). Precondition: unit quaternions (either sign).
template <class T, class Source, class Sink>
[[nodiscard]] inline SeriesStatus angular_velocity_from(const T* times, std::size_t n,
                                                        VelocityFrame frame,
                                                        Source&& world_from_body,
                                                        Sink&& sink) noexcept {
  if (n < 2) return {SeriesError::too_few, n, 0};
  if (!std::isfinite(times[0])) return {SeriesError::non_finite_time, 0, 0};
  Quaternion<T> q_prev = world_from_body(std::size_t{0});
  if (!detail::finite_quaternion(q_prev)) return {SeriesError::non_finite_value, 0, 0};
  Quaternion<T> q_emit = q_prev;  // R_i of the sample whose rate is emitted next
  const auto emit = [&](std::size_t i, const Quaternion<T>& q, const Vec3<T>& body) {
    sink(i, frame == VelocityFrame::fixed ? rotate(q, body) : body);
  };
  // d = log(R_i^T R_{i+1}) of the interval after sample i, carried to the next sample.
  Vec3<T> d_prev{};
  T h_prev = 0;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const T t1 = times[i + 1];
    if (!std::isfinite(t1)) return {SeriesError::non_finite_time, i + 1, 0};
    if (!(t1 > times[i])) return {SeriesError::non_increasing_time, i + 1, 0};
    const Quaternion<T> q = world_from_body(i + 1);
    if (!detail::finite_quaternion(q)) return {SeriesError::non_finite_value, i + 1, 0};
    const Vec3<T> d = detail::log_relative(q_prev.conjugate() * q);
    const T h = t1 - times[i];
    if (i == 0) {
      emit(0, q_emit, (T(1) / h) * d);
    } else {
      // phi_+ = d, phi_- = -d_prev: (h_-^2 d + h_+^2 d_prev) / (h_+ h_- (h_+ + h_-)).
      const T scale = T(1) / (h * h_prev * (h + h_prev));
      emit(i, q_emit, (scale * h_prev * h_prev) * d + (scale * h * h) * d_prev);
    }
    q_emit = q;
    q_prev = q;
    d_prev = d;
    h_prev = h;
  }
  emit(n - 1, q_emit, (T(1) / h_prev) * d_prev);
  return {};
}

/// The same from an array of quaternions, handing each rate to sink(i, omega).
template <class T, class Sink>
[[nodiscard]] inline SeriesStatus angular_velocity_each(const T* times,
                                                        const Quaternion<T>* world_from_body,
                                                        std::size_t n, VelocityFrame frame,
                                                        Sink&& sink) noexcept {
  return angular_velocity_from(
      times, n, frame, [world_from_body](std::size_t i) { return world_from_body[i]; }, sink);
}

/// angular_velocity_each writing omega[0..n) (on failure, the entries before the offender).
template <class T>
[[nodiscard]] inline SeriesStatus angular_velocity(const T* times,
                                                   const Quaternion<T>* world_from_body,
                                                   std::size_t n, VelocityFrame frame,
                                                   Vec3<T>* omega) noexcept {
  return angular_velocity_each(times, world_from_body, n, frame,
                               [omega](std::size_t i, const Vec3<T>& w) { omega[i] = w; });
}

/// The same from rotation matrices (through the stable matrix -> quaternion; the matrices are
/// expected to be rotations, checked by the caller).
template <class T>
[[nodiscard]] inline SeriesStatus angular_velocity(const T* times, const Mat3<T>* world_from_body,
                                                   std::size_t n, VelocityFrame frame,
                                                   Vec3<T>* omega) {
  if (const SeriesStatus st = check_series_times(times, n, 2); !st) return st;
  std::vector<Quaternion<T>> q(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (T v : world_from_body[i].m)
      if (!std::isfinite(v)) return {SeriesError::non_finite_value, i, 0};
    q[i] = to_quaternion(world_from_body[i]);
  }
  return angular_velocity(times, q.data(), n, frame, omega);
}

}  // namespace gimbal

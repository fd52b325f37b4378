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
// interval's log is taken once. The log is to_rotation_vector of the relative quaternion in
// canonical sign, so q and -q give the same rate (sign-robust); it returns the rotation of angle <=
// pi, so the samples must be dense enough that the body turns less than pi between two of them.
//
// Two passes over the data implement it: angular_velocity_from, one sample at a time from any
// source, which names the first bad input; and angular_velocity_blocks, blocks of 256 samples
// as branch-free loops over structure-of-arrays that the compiler vectorises (with
// -fno-math-errno, so that sqrt vectorises too), which only says whether the input was
// valid. The array overloads run the second and fall back on the first for the diagnosis.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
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
/// to_rotation_vector), and no division by n, so the identity needs no special case.
template <class T>
inline constexpr T kLogSeriesRange = T(0.04);

/// The factor f of log q = f v for q = (w, v) with w >= 0 and n2 = |v|^2, by the series above;
/// z2 = tan^2(beta/2) says whether it applies (z2 <= kLogSeriesRange; NaN and beyond: not).
/// Branch-free, so that a loop over many relative rotations vectorises.
template <class T>
[[nodiscard]] GIMBAL_SERIES_INLINE T log_series_factor(T n2, T w, T& z2) noexcept {
  const T d = std::sqrt(n2 + w * w) + w;
  z2 = n2 / (d * d);
  // P(z2) = sum_{k<13} c_k (-z2)^k, c_k = 1/(2k + 1) (rounded once, at compile time: a
  // division in the loop would cost more than the rest of the series), by Estrin's scheme
  // (short dependency chain).
  constexpr T kC1 = T(1) / T(3), kC2 = T(1) / T(5), kC3 = T(1) / T(7), kC4 = T(1) / T(9),
              kC5 = T(1) / T(11), kC6 = T(1) / T(13), kC7 = T(1) / T(15), kC8 = T(1) / T(17),
              kC9 = T(1) / T(19), kC10 = T(1) / T(21), kC11 = T(1) / T(23), kC12 = T(1) / T(25);
  const T x = -z2, x2 = x * x, x4 = x2 * x2, x8 = x4 * x4;
  const T e0 = T(1) + kC1 * x, e1 = kC2 + kC3 * x, e2 = kC4 + kC5 * x;
  const T e3 = kC6 + kC7 * x, e4 = kC8 + kC9 * x, e5 = kC10 + kC11 * x;
  const T p = (e0 + e1 * x2) + (e2 + e3 * x2) * x4 + ((e4 + e5 * x2) + kC12 * x4) * x8;
  return T(4) * p / d;
}

template <class T>
[[nodiscard]] GIMBAL_SERIES_INLINE Vec3<T> log_relative(const Quaternion<T>& q) noexcept {
  const T sign = q.w() < T(0) ? T(-1) : T(1);
  const T w = sign * q.w();
  const Vec3<T> v = sign * q.vec();
  T z2;
  const T f = log_series_factor(dot(v, v), w, z2);
  if (!(z2 <= kLogSeriesRange<T>)) return to_rotation_vector(q).vector();
  return f * v;
}

/// Samples per block of angular_velocity_blocks (its arrays live on the stack: 13 of them).
inline constexpr std::size_t kRateBlock = 256;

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
[[nodiscard]] GIMBAL_SERIES_INLINE SeriesStatus angular_velocity_from(const T* times, std::size_t n,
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

/// The same estimate, block by block, written so the compiler vectorises it: the rotations
/// come in blocks of up to detail::kRateBlock as four arrays (structure of arrays), from
/// load(first, count, w, x, y, z), which fills w[j] .. z[j] with unit quaternion first + j
/// (either sign) for j < count and returns false when one of them is not acceptable to the
/// caller (NaN, not unit); the rates go out the same way, sink(first, count, wx, wy, wz).
/// Each interval's relative rotation and its series log are one branch-free loop over the
/// block; the rare intervals beyond the series' range (turns of more than 45 degrees between
/// two samples) are redone with to_rotation_vector in a second pass over that block only.
/// Returns true when every time and every load was valid, and then every rate was handed
/// over, equal to angular_velocity_from's to rounding. Returns false otherwise, having handed
/// over an unspecified part: the caller then runs angular_velocity_from for the diagnosis (the
/// offender's index and the rates before it).
template <class T, class Loader, class Sink>
[[nodiscard]] GIMBAL_SERIES_INLINE bool angular_velocity_blocks(const T* times, std::size_t n,
                                                                VelocityFrame frame, Loader&& load,
                                                                Sink&& sink) noexcept {
  constexpr std::size_t kBlock = detail::kRateBlock;
  if (n < 2 || !(times[0] - times[0] == T(0)) || !(times[n - 1] - times[n - 1] == T(0)))
    return false;
  // Slot j of a block starting at sample i0: quaternion of sample i0 + j (slots 0..c), the
  // log d and the step h of the interval from sample i0 + j - 1 to i0 + j (slots 0..c; slot 0
  // is carried over from the previous block).
  alignas(64) T qw[kBlock + 1], qx[kBlock + 1], qy[kBlock + 1], qz[kBlock + 1];
  alignas(64) T dx[kBlock + 1], dy[kBlock + 1], dz[kBlock + 1], hs[kBlock + 1];
  alignas(64) T ox[kBlock], oy[kBlock], oz[kBlock];
  if (!load(std::size_t{0}, std::size_t{1}, qw, qx, qy, qz)) return false;
  dx[0] = dy[0] = dz[0] = hs[0] = T(0);
  for (std::size_t i0 = 0; i0 < n; i0 += kBlock) {
    const std::size_t c = std::min(kBlock, n - i0);  // samples in this block
    const std::size_t ci = std::min(c, n - 1 - i0);  // intervals starting in it
    if (!load(i0 + 1, ci, qw + 1, qx + 1, qy + 1, qz + 1)) return false;
    // d = log(R_a^T R_b) for a = slot j, b = slot j + 1 (as log_relative), h = t_b - t_a.
    // The two flags are 64-bit (the width of the doubles beside them): an int flag stops
    // GCC from vectorising the loop with 16-byte vectors.
    std::uint64_t bad_time = 0, wide = 0;
    for (std::size_t j = 0; j < ci; ++j) {
      const T aw = qw[j], ax = qx[j], ay = qy[j], az = qz[j];
      const T bw = qw[j + 1], bx = qx[j + 1], by = qy[j + 1], bz = qz[j + 1];
      // conj(a) b = (aw bw + a.b, aw b - bw a - a x b).
      const T rw = aw * bw + ax * bx + ay * by + az * bz;
      const T rx = aw * bx - bw * ax - (ay * bz - az * by);
      const T ry = aw * by - bw * ay - (az * bx - ax * bz);
      const T rz = aw * bz - bw * az - (ax * by - ay * bx);
      const T sign = rw < T(0) ? T(-1) : T(1);
      const T vx = sign * rx, vy = sign * ry, vz = sign * rz;
      T z2;
      const T f = detail::log_series_factor(vx * vx + vy * vy + vz * vz, sign * rw, z2);
      wide |= z2 <= detail::kLogSeriesRange<T> ? std::uint64_t{0} : std::uint64_t{1};
      dx[j + 1] = f * vx;
      dy[j + 1] = f * vy;
      dz[j + 1] = f * vz;
      const T h = times[i0 + j + 1] - times[i0 + j];
      bad_time |= h > T(0) ? std::uint64_t{0} : std::uint64_t{1};
      hs[j + 1] = h;
    }
    if (bad_time) return false;
    if (wide) {
      for (std::size_t j = 0; j < ci; ++j) {
        const Quaternion<T> a = Quaternion<T>::from_wxyz(qw[j], qx[j], qy[j], qz[j]);
        const Quaternion<T> b =
            Quaternion<T>::from_wxyz(qw[j + 1], qx[j + 1], qy[j + 1], qz[j + 1]);
        const Vec3<T> d = detail::log_relative(a.conjugate() * b);
        dx[j + 1] = d[0];
        dy[j + 1] = d[1];
        dz[j + 1] = d[2];
      }
    }
    // Rates of samples i0 + j: (h_-^2 d_+ + h_+^2 d_-) / (h_+ h_- (h_+ + h_-)) inside,
    // one-sided at sample 0 and n - 1.
    const std::size_t lo = i0 == 0 ? 1 : 0, hi = i0 + c == n ? c - 1 : c;
    for (std::size_t j = lo; j < hi; ++j) {
      const T hm = hs[j], hp = hs[j + 1];
      const T scale = T(1) / (hp * hm * (hp + hm));
      const T kp = scale * hm * hm, km = scale * hp * hp;
      ox[j] = kp * dx[j + 1] + km * dx[j];
      oy[j] = kp * dy[j + 1] + km * dy[j];
      oz[j] = kp * dz[j + 1] + km * dz[j];
    }
    if (i0 == 0) {
      const T k = T(1) / hs[1];
      ox[0] = k * dx[1];
      oy[0] = k * dy[1];
      oz[0] = k * dz[1];
    }
    if (i0 + c == n) {
      const T k = T(1) / hs[c - 1];
      ox[c - 1] = k * dx[c - 1];
      oy[c - 1] = k * dy[c - 1];
      oz[c - 1] = k * dz[c - 1];
    }
    if (frame == VelocityFrame::fixed) {
      // omega_world = q omega q*: t = 2 u x v, v + w t + u x t (u = q.vec(), as rotate()).
      for (std::size_t j = 0; j < c; ++j) {
        const T w = qw[j], ux = qx[j], uy = qy[j], uz = qz[j];
        const T vx = ox[j], vy = oy[j], vz = oz[j];
        const T tx = T(2) * (uy * vz - uz * vy), ty = T(2) * (uz * vx - ux * vz),
                tz = T(2) * (ux * vy - uy * vx);
        ox[j] = vx + w * tx + (uy * tz - uz * ty);
        oy[j] = vy + w * ty + (uz * tx - ux * tz);
        oz[j] = vz + w * tz + (ux * ty - uy * tx);
      }
    }
    sink(i0, c, static_cast<const T*>(ox), static_cast<const T*>(oy), static_cast<const T*>(oz));
    if (i0 + c == n) break;
    qw[0] = qw[c];
    qx[0] = qx[c];
    qy[0] = qy[c];
    qz[0] = qz[c];
    dx[0] = dx[c];
    dy[0] = dy[c];
    dz[0] = dz[c];
    hs[0] = hs[c];
  }
  return true;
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

/// angular_velocity_each writing omega[0..n) (on failure, the entries before the offender),
/// by angular_velocity_blocks (and, only for invalid input, angular_velocity_each for the
/// diagnosis).
template <class T>
[[nodiscard]] inline SeriesStatus angular_velocity(const T* times,
                                                   const Quaternion<T>* world_from_body,
                                                   std::size_t n, VelocityFrame frame,
                                                   Vec3<T>* omega) noexcept {
  const auto load = [world_from_body](std::size_t first, std::size_t count, T* w, T* x, T* y,
                                      T* z) {
    int bad = 0;
    for (std::size_t j = 0; j < count; ++j) {
      const Quaternion<T>& q = world_from_body[first + j];
      w[j] = q.w();
      x[j] = q.x();
      y[j] = q.y();
      z[j] = q.z();
      bad |= !(q.w() - q.w() + q.x() - q.x() + q.y() - q.y() + q.z() - q.z() == T(0));
    }
    return bad == 0;
  };
  const auto store = [omega](std::size_t first, std::size_t count, const T* x, const T* y,
                             const T* z) {
    for (std::size_t j = 0; j < count; ++j) omega[first + j] = Vec3<T>{{x[j], y[j], z[j]}};
  };
  if (angular_velocity_blocks(times, n, frame, load, store)) return {};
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

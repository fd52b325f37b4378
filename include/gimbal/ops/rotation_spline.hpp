#pragma once
// Interpolating a timed series of rotations: the cubic rotation spline with continuous angular
// velocity and acceleration (the construction of SciPy's RotationSpline) and piecewise slerp
// (SciPy's Slerp). docs/series.md, "Rotation splines".
//
// Spline (N. Kulikov / SciPy, "Smooth attitude interpolation", the note cited by SciPy's
// RotationSpline). On segment k, R(t) = R_k exp([r(t)]x) with r a cubic in s = t - t_k,
// r(0) = 0, r(dt_k) = r_k = log(R_k^T R_{k+1}). With the body rate omega = J(r) r', where
//   J(r) = I - (1 - cos t)/t^2 [r]x + (t - sin t)/t^3 [r]x^2         (t = |r|; right Jacobian)
//   J(r)^-1 = I + [r]x / 2 + (1 - (t/2) cot(t/2))/t^2 [r]x^2,
// r'(0) = omega_k and r'(dt_k) = J(r_k)^-1 omega_{k+1} fix the cubic (Hermite form), and
// continuity of the angular acceleration at the interior knots gives, for the unknown knot
// rates, a block-tridiagonal system with a term non-linear in the rates (the derivative of J):
//   alpha = J(r) r'' + (r . r') (k1 (r x r') + k2 r x (r x r')) + k3 r' x (r x r'),
//   k1 = (2 (1 - cos t) - t sin t)/t^4, k2 = (3 sin t - t cos t - 2 t)/t^5, k3 = (t - sin t)/t^3.
// SciPy solves it by fixed-point iteration from omega_k = r_k / dt_k, with the end rates
// fixed at r_0 / dt_0 and r_{n-1} / dt_{n-1}, at most 10 iterations, stopping when every
// component moved by less than 1e-9 (1 + |new value|). This header does the same iteration
// with the same start, ends and stop rule (so both give the same spline to rounding), solving
// each linear system by block Gaussian elimination (block Thomas; the diagonal blocks
// 4 (1/dt_{k-1} + 1/dt_k) I dominate the off-diagonal ones for rotations of up to about pi
// per segment).
//
// Slerp: R(t) = R_k exp([alpha r_k]x), alpha = (t - t_k) / dt_k, with segment k the one with
// t_k < t <= t_{k+1} (t_0 itself in segment 0), as SciPy's Slerp.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "gimbal/convert/axis_angle.hpp"
#include "gimbal/core/mat3.hpp"
#include "gimbal/core/quaternion.hpp"
#include "gimbal/core/vec3.hpp"
#include "gimbal/ops/kinematics.hpp"
#include "gimbal/ops/series_status.hpp"
#include "gimbal/ops/skew.hpp"

namespace gimbal {

namespace detail {

// The coefficient functions of J, its derivative and exp are even functions of t = |r|:
// Taylor series in v = t^2 evaluated by Horner, for v <= kSplineSeriesRange (t <= 3.46 rad,
// which covers every rotation between neighbouring knots up to 198 degrees); beyond it the
// closed forms, which no longer cancel there. The series have no cancellation at any t (the
// closed forms lose eps / t^2 .. eps / t^5 near 0, which is why SciPy switches to two-term
// series below 1e-4 and its acceleration loses up to about eps / 1e-4 = 2e-12 |r'|^2 just
// above). With 15 terms the first omitted term is below 12^15 / 30! = 6e-17 of the leading
// one for every series here (its factorials grow faster), so each is exact to rounding; and
// no trigonometric call is made on the common path.
template <class T>
inline constexpr T kSplineSeriesRange = T(12);
inline constexpr int kSplineSeriesTerms = 15;

using SplineSeries = std::array<long double, kSplineSeriesTerms>;

/// Coefficient k of a series sum_k sign_k num_k / d_k! v^k, built in long double.
template <class F>
[[nodiscard]] constexpr SplineSeries make_series(F coefficient) {
  SplineSeries c{};
  for (int k = 0; k < kSplineSeriesTerms; ++k) c[static_cast<std::size_t>(k)] = coefficient(k);
  return c;
}

[[nodiscard]] constexpr long double inverse_factorial(int n) {
  long double f = 1;
  for (int i = 2; i <= n; ++i) f /= static_cast<long double>(i);
  return f;
}

[[nodiscard]] constexpr long double alternating(int k) { return k % 2 ? -1.0L : 1.0L; }

// exp: cos(x) and sin(x)/x with x = t/2, in u = x^2 (u <= 3 on the series range).
inline constexpr SplineSeries kCosSeries =
    make_series([](int k) { return alternating(k) * inverse_factorial(2 * k); });
inline constexpr SplineSeries kSincSeries =
    make_series([](int k) { return alternating(k) * inverse_factorial(2 * k + 1); });
// J: (1 - cos t)/t^2 and (t - sin t)/t^3 (also k3 of the acceleration).
inline constexpr SplineSeries kC1Series =
    make_series([](int k) { return alternating(k) * inverse_factorial(2 * k + 2); });
inline constexpr SplineSeries kC2Series =
    make_series([](int k) { return alternating(k) * inverse_factorial(2 * k + 3); });
// k1 = (2 (1 - cos t) - t sin t)/t^4 = sum_{m>=2} (-1)^(m+1) (2 - 2m)/(2m)! v^(m-2),
// k2 = (3 sin t - t cos t - 2t)/t^5 = sum_{m>=2} (-1)^m (2 - 2m)/(2m + 1)! v^(m-2).
inline constexpr SplineSeries kK1Series = make_series([](int k) {
  const int m = k + 2;
  return -alternating(m) * static_cast<long double>(2 - 2 * m) * inverse_factorial(2 * m);
});
inline constexpr SplineSeries kK2Series = make_series([](int k) {
  const int m = k + 2;
  return alternating(m) * static_cast<long double>(2 - 2 * m) * inverse_factorial(2 * m + 1);
});

/// The coefficients rounded to T once, at compile time (so loops see plain constants).
template <class T>
struct SeriesT {
  std::array<T, kSplineSeriesTerms> c;
};

template <class T>
[[nodiscard]] constexpr SeriesT<T> to_type(const SplineSeries& s) {
  SeriesT<T> out{};
  for (std::size_t k = 0; k < s.size(); ++k) out.c[k] = static_cast<T>(s[k]);
  return out;
}

/// sum_k c[k] v^k by Estrin's scheme (pairs, then pairs of pairs in v^2, v^4, v^8): the same
/// terms as Horner's rule with a dependency chain of 4 multiply-adds instead of 14; the
/// coefficients fall so fast that both round alike (a few eps on the leading term).
template <class T>
[[nodiscard]] GIMBAL_SERIES_INLINE T estrin(const SeriesT<T>& s, T v) noexcept {
  static_assert(kSplineSeriesTerms == 15, "Estrin's tree below is written for 15 terms");
  const auto& k = s.c;
  const T v2 = v * v, v4 = v2 * v2, v8 = v4 * v4;
  const T e0 = k[0] + k[1] * v, e1 = k[2] + k[3] * v, e2 = k[4] + k[5] * v, e3 = k[6] + k[7] * v;
  const T e4 = k[8] + k[9] * v, e5 = k[10] + k[11] * v, e6 = k[12] + k[13] * v, e7 = k[14];
  const T f0 = e0 + e1 * v2, f1 = e2 + e3 * v2, f2 = e4 + e5 * v2, f3 = e6 + e7 * v2;
  return (f0 + f1 * v4) + (f2 + f3 * v4) * v8;
}

template <class T>
inline constexpr SeriesT<T> kCosT = to_type<T>(kCosSeries);
template <class T>
inline constexpr SeriesT<T> kSincT = to_type<T>(kSincSeries);
template <class T>
inline constexpr SeriesT<T> kC1T = to_type<T>(kC1Series);
template <class T>
inline constexpr SeriesT<T> kC2T = to_type<T>(kC2Series);
template <class T>
inline constexpr SeriesT<T> kK1T = to_type<T>(kK1Series);
template <class T>
inline constexpr SeriesT<T> kK2T = to_type<T>(kK2Series);

/// q.canonical() without the unpredictable branch on the sign of w (a random series has
/// w < 0 half the time): a multiply by +-1; w = 0 takes canonical()'s full rule.
template <class T>
[[nodiscard]] GIMBAL_SERIES_INLINE Quaternion<T> canonical_fast(const Quaternion<T>& q) noexcept {
  if (q.w() == T(0)) return q.canonical();
  const T s = q.w() < T(0) ? T(-1) : T(1);
  return Quaternion<T>::from_wxyz(s * q.w(), s * q.x(), s * q.y(), s * q.z());
}

/// exp([r]x) as a unit quaternion (not put in canonical sign): (cos(t/2), sin(t/2)/t r).
template <class T>
[[nodiscard]] GIMBAL_SERIES_INLINE Quaternion<T> exp_quaternion(const Vec3<T>& r) noexcept {
  const T v = dot(r, r);
  if (v <= kSplineSeriesRange<T>) {
    const T u = T(0.25) * v;
    const T k = T(0.5) * estrin(kSincT<T>, u);
    return Quaternion<T>::from_wxyz(estrin(kCosT<T>, u), k * r[0], k * r[1], k * r[2]);
  }
  const T t = std::sqrt(v), k = std::sin(T(0.5) * t) / t;
  return Quaternion<T>::from_wxyz(std::cos(T(0.5) * t), k * r[0], k * r[1], k * r[2]);
}

// Only the fit (once per knot) uses J^-1, whose series in t has radius 2 pi: its Taylor form
// below kInverseSeriesCutoff (error below t^8 / 10^6 < 1e-19 there), the closed form above.
template <class T>
inline constexpr T kInverseSeriesCutoff = sizeof(T) >= 8 ? T(0.02) : T(0.2);

/// J(r) v with J's coefficients c1 = (1 - cos t)/t^2, c2 = (t - sin t)/t^3 given.
template <class T>
[[nodiscard]] GIMBAL_SERIES_INLINE Vec3<T> rate_from_rotvec_dot(T c1, T c2, const Vec3<T>& r,
                                                                const Vec3<T>& v) noexcept {
  const Vec3<T> rv = cross(r, v);
  return v - c1 * rv + c2 * cross(r, rv);
}

/// J(r) v: rotation-vector derivative -> body angular rate (header comment).
template <class T>
[[nodiscard]] GIMBAL_SERIES_INLINE Vec3<T> rate_from_rotvec_dot(const Vec3<T>& r,
                                                                const Vec3<T>& v) noexcept {
  const T t2 = dot(r, r);
  T c1, c2;
  if (t2 <= kSplineSeriesRange<T>) {
    c1 = estrin(kC1T<T>, t2);
    c2 = estrin(kC2T<T>, t2);
  } else {
    const T t = std::sqrt(t2), h = std::sin(t / T(2)) / t;
    c1 = T(2) * h * h;
    c2 = (t - std::sin(t)) / (t2 * t);
  }
  return rate_from_rotvec_dot(c1, c2, r, v);
}

/// J(r)^-1 w: body angular rate -> rotation-vector derivative.
template <class T>
[[nodiscard]] inline Vec3<T> rotvec_dot_from_rate(const Vec3<T>& r, const Vec3<T>& w) noexcept {
  const T t2 = dot(r, r), t = std::sqrt(t2);
  T k;
  if (t < kInverseSeriesCutoff<T>)  // (1 - (t/2) cot(t/2))/t^2
    k = T(1) / T(12) + t2 / T(720) + t2 * t2 / T(30240) + t2 * t2 * t2 / T(1209600);
  else
    k = (T(1) - T(0.5) * t / std::tan(T(0.5) * t)) / t2;
  const Vec3<T> rw = cross(r, w);
  return w + T(0.5) * rw + k * cross(r, rw);
}

/// The matrices of the two maps above (for the linear system).
template <class T>
[[nodiscard]] inline Mat3<T> map_matrix(const Vec3<T>& r, bool inverse) noexcept {
  Mat3<T> m{};
  for (int c = 0; c < 3; ++c) {
    Vec3<T> e{};
    e[c] = T(1);
    const Vec3<T> col = inverse ? rotvec_dot_from_rate(r, e) : rate_from_rotvec_dot(r, e);
    for (int i = 0; i < 3; ++i) m(i, c) = col[i];
  }
  return m;
}

/// The same with its coefficients k1, k2, k3 given.
template <class T>
[[nodiscard]] GIMBAL_SERIES_INLINE Vec3<T> acceleration_nonlinear(T k1, T k2, T k3,
                                                                  const Vec3<T>& r,
                                                                  const Vec3<T>& rd) noexcept {
  const Vec3<T> cp = cross(r, rd);
  const T dp = dot(r, rd);
  return dp * (k1 * cp + k2 * cross(r, cp)) + k3 * cross(rd, cp);
}

/// The part of the angular acceleration non-linear in r' (header comment).
template <class T>
[[nodiscard]] GIMBAL_SERIES_INLINE Vec3<T> acceleration_nonlinear(const Vec3<T>& r,
                                                                  const Vec3<T>& rd) noexcept {
  const T t2 = dot(r, r);
  T k1, k2, k3;
  if (t2 <= kSplineSeriesRange<T>) {
    k1 = estrin(kK1T<T>, t2);
    k2 = estrin(kK2T<T>, t2);
    k3 = estrin(kC2T<T>, t2);
  } else {
    const T t = std::sqrt(t2), s = std::sin(t), c = std::cos(t);
    const T h = std::sin(t / T(2));
    k1 = (T(4) * h * h - t * s) / (t2 * t2);
    k2 = (T(3) * s - t * c - T(2) * t) / (t2 * t2 * t);
    k3 = (t - s) / (t2 * t);
  }
  return acceleration_nonlinear(k1, k2, k3, r, rd);
}

/// Segment of t for knots[0..n): the k with knots[k] <= t < knots[k+1], clipped to [0, n-2]
/// (so t = knots[n-1] is in the last segment). `hint` is tried first (sorted queries walk).
template <class T>
[[nodiscard]] GIMBAL_SERIES_INLINE std::size_t segment_right(const std::vector<T>& knots, T t,
                                                             std::size_t hint) noexcept {
  const std::size_t last = knots.size() - 2;
  if (hint <= last && knots[hint] <= t && (t < knots[hint + 1] || hint == last)) return hint;
  if (hint < last && knots[hint + 1] <= t && (hint + 1 == last || t < knots[hint + 2]))
    return hint + 1;
  const auto it = std::upper_bound(knots.begin(), knots.end(), t);
  const std::size_t k = it == knots.begin() ? 0 : static_cast<std::size_t>(it - knots.begin()) - 1;
  return std::min(k, last);
}

/// Checks the n query times against [knots.front(), knots.back()].
template <class T>
[[nodiscard]] inline SeriesStatus check_query_times(const std::vector<T>& knots, const T* t,
                                                    std::size_t m) noexcept {
  for (std::size_t i = 0; i < m; ++i)
    if (!(t[i] >= knots.front() && t[i] <= knots.back()))
      return {std::isfinite(t[i]) ? SeriesError::out_of_range : SeriesError::non_finite_time, i, 0};
  return {};
}

}  // namespace detail

/// A cubic rotation spline through timed rotations (header comment). Build with fit(); a
/// default-constructed or failed spline is empty (`size() == 0`) and must not be evaluated.
template <class T>
class RotationSpline {
 public:
  /// SciPy's fixed-point iteration limits (RotationSpline.MAX_ITER and TOL).
  static constexpr int kMaxIterations = 10;
  static constexpr T kIterationTolerance = T(1e-9);

  /// Fits the spline through (times[i], world_from_body[i]), i < n. Needs n >= 2, finite
  /// strictly increasing times, finite quaternions (either sign; unit is a precondition).
  /// Returns the status of the first offender; on failure the spline is left empty.
  [[nodiscard]] SeriesStatus fit(const T* times, const Quaternion<T>* world_from_body,
                                 std::size_t n) {
    *this = RotationSpline{};
    if (const SeriesStatus st = check_series_times(times, n, 2); !st) return st;
    for (std::size_t i = 0; i < n; ++i)
      if (!detail::finite_quaternion(world_from_body[i]))
        return {SeriesError::non_finite_value, i, 0};
    const std::size_t segs = n - 1;
    std::vector<T> dt(segs);
    std::vector<Vec3<T>> rv(segs), rates(segs), rvdot(segs);
    for (std::size_t k = 0; k < segs; ++k) {
      dt[k] = times[k + 1] - times[k];
      rv[k] = to_rotation_vector(world_from_body[k].conjugate() * world_from_body[k + 1]).vector();
      rates[k] = (T(1) / dt[k]) * rv[k];
    }
    const Vec3<T> rate_first = rates[0];
    if (segs == 1) {
      rvdot[0] = rates[0];
    } else {
      solve_rates(dt, rv, rates, rvdot);  // rates[k] <- omega_{k+1}, k < segs - 1
    }
    knots_.assign(times, times + n);
    rotations_.assign(world_from_body, world_from_body + n);
    c3_.resize(3 * segs);
    c2_.resize(3 * segs);
    c1_.resize(3 * segs);
    for (std::size_t k = 0; k < segs; ++k) {
      const Vec3<T> w0 = k == 0 ? rate_first : rates[k - 1];
      const T h = dt[k];
      const Vec3<T> c3 = (T(1) / (h * h * h)) * (T(-2) * rv[k] + h * w0 + h * rvdot[k]);
      const Vec3<T> c2 = (T(1) / (h * h)) * (T(3) * rv[k] - T(2) * h * w0 - h * rvdot[k]);
      for (int i = 0; i < 3; ++i) {
        c3_[3 * k + static_cast<std::size_t>(i)] = c3[i];
        c2_[3 * k + static_cast<std::size_t>(i)] = c2[i];
        c1_[3 * k + static_cast<std::size_t>(i)] = w0[i];
      }
    }
    return {};
  }

  [[nodiscard]] std::size_t size() const noexcept { return knots_.size(); }
  [[nodiscard]] const std::vector<T>& times() const noexcept { return knots_; }
  [[nodiscard]] T start() const noexcept { return knots_.front(); }
  [[nodiscard]] T end() const noexcept { return knots_.back(); }

  /// The rotation at t, start() <= t <= end() (precondition; the batch calls check it).
  [[nodiscard]] Quaternion<T> at(T t) const noexcept {
    std::size_t hint = 0;
    return rotation_at(t, hint);
  }

  /// Rotations at t[0..m) into out; out-of-range or NaN times return out_of_range /
  /// non_finite_time with the index and write nothing.
  [[nodiscard]] SeriesStatus evaluate(const T* t, std::size_t m,
                                      Quaternion<T>* out) const noexcept {
    return evaluate_each(t, m, [out](std::size_t i, const Quaternion<T>& q) { out[i] = q; });
  }

  /// The same, handing each rotation to sink(i, q) (to write it in any layout).
  template <class Sink>
  [[nodiscard]] GIMBAL_SERIES_INLINE SeriesStatus evaluate_each(const T* t, std::size_t m,
                                                                Sink&& sink) const noexcept {
    if (const SeriesStatus st = detail::check_query_times(knots_, t, m); !st) return st;
    // In chunks, so that exp's two series run as one loop over plain arrays, which the
    // compiler vectorises; segment search and the product with R_k stay scalar.
    constexpr std::size_t kChunk = 256;
    std::size_t seg[kChunk];
    T rx[kChunk], ry[kChunk], rz[kChunk], cw[kChunk], ck[kChunk];
    std::size_t hint = 0;
    for (std::size_t base = 0; base < m; base += kChunk) {
      const std::size_t n = std::min(kChunk, m - base);
      for (std::size_t j = 0; j < n; ++j) {
        const std::size_t k = hint = detail::segment_right(knots_, t[base + j], hint);
        const T s = t[base + j] - knots_[k];
        const Vec3<T> r = s * (s * (s * c3(k) + c2(k)) + c1(k));
        seg[j] = k;
        rx[j] = r[0];
        ry[j] = r[1];
        rz[j] = r[2];
      }
      for (std::size_t j = 0; j < n; ++j) {
        const T u = T(0.25) * (rx[j] * rx[j] + ry[j] * ry[j] + rz[j] * rz[j]);
        cw[j] = detail::estrin(detail::kCosT<T>, u);
        ck[j] = T(0.5) * detail::estrin(detail::kSincT<T>, u);
      }
      for (std::size_t j = 0; j < n; ++j) {
        const Vec3<T> r{{rx[j], ry[j], rz[j]}};
        const Quaternion<T> e =
            dot(r, r) <= detail::kSplineSeriesRange<T>
                ? Quaternion<T>::from_wxyz(cw[j], ck[j] * r[0], ck[j] * r[1], ck[j] * r[2])
                : detail::exp_quaternion(r);
        sink(base + j, detail::canonical_fast(rotations_[seg[j]] * e));
      }
    }
    return {};
  }

  /// Angular velocity (order 1) or acceleration (order 2) at t[0..m) in `frame`, in radians
  /// per unit time (squared). Body frame is what SciPy's RotationSpline returns.
  [[nodiscard]] SeriesStatus derivative(const T* t, std::size_t m, int order, VelocityFrame frame,
                                        Vec3<T>* out) const noexcept {
    return derivative_each(t, m, order, frame,
                           [out](std::size_t i, const Vec3<T>& v) { out[i] = v; });
  }

  /// The same, handing each vector to sink(i, v).
  template <class Sink>
  [[nodiscard]] GIMBAL_SERIES_INLINE SeriesStatus derivative_each(const T* t, std::size_t m,
                                                                  int order, VelocityFrame frame,
                                                                  Sink&& sink) const noexcept {
    if (const SeriesStatus st = detail::check_query_times(knots_, t, m); !st) return st;
    // In chunks, as evaluate_each: the segment search scalar, then the cubic's value and
    // derivatives, J's (and the acceleration's) coefficient series and the products as
    // branch-free loops over plain arrays, which the compiler vectorises; the rare points
    // with |r|^2 beyond the series' range are redone with the closed forms in a second pass.
    constexpr std::size_t kChunk = 256;
    std::size_t seg[kChunk];
    T rx[kChunk], ry[kChunk], rz[kChunk], ax[kChunk], ay[kChunk], az[kChunk];
    T bx[kChunk], by[kChunk], bz[kChunk];  // r' (a) and r'' (b); the result goes into b
    std::size_t hint = 0;
    for (std::size_t base = 0; base < m; base += kChunk) {
      const std::size_t n = std::min(kChunk, m - base);
      for (std::size_t j = 0; j < n; ++j) {
        const std::size_t k = hint = detail::segment_right(knots_, t[base + j], hint);
        seg[j] = k;
        ax[j] = t[base + j] - knots_[k];  // s, until r' takes its place below
      }
      // The cubic and its derivatives (the coefficients gathered by segment), vectorised.
      std::uint64_t wide = 0;
      for (std::size_t j = 0; j < n; ++j) {
        const std::size_t k = seg[j];
        const T s = ax[j];
        const Vec3<T> c3 = this->c3(k), c2 = this->c2(k), c1 = this->c1(k);
        const Vec3<T> r = s * (s * (s * c3 + c2) + c1);
        const Vec3<T> rd = s * (T(3) * s * c3 + T(2) * c2) + c1;
        const Vec3<T> rdd = T(6) * s * c3 + T(2) * c2;
        rx[j] = r[0], ry[j] = r[1], rz[j] = r[2];
        ax[j] = rd[0], ay[j] = rd[1], az[j] = rd[2];
        bx[j] = rdd[0], by[j] = rdd[1], bz[j] = rdd[2];
        wide |= dot(r, r) <= detail::kSplineSeriesRange<T> ? std::uint64_t{0} : std::uint64_t{1};
      }
      if (order == 1) {
        for (std::size_t j = 0; j < n; ++j) {
          const Vec3<T> r{{rx[j], ry[j], rz[j]}}, rd{{ax[j], ay[j], az[j]}};
          const T t2 = dot(r, r);
          const Vec3<T> v = detail::rate_from_rotvec_dot(
              detail::estrin(detail::kC1T<T>, t2), detail::estrin(detail::kC2T<T>, t2), r, rd);
          bx[j] = v[0], by[j] = v[1], bz[j] = v[2];
        }
      } else {
        for (std::size_t j = 0; j < n; ++j) {
          const Vec3<T> r{{rx[j], ry[j], rz[j]}}, rd{{ax[j], ay[j], az[j]}};
          const Vec3<T> rdd{{bx[j], by[j], bz[j]}};
          const T t2 = dot(r, r);
          const T c2 = detail::estrin(detail::kC2T<T>, t2);  // also k3
          const Vec3<T> v =
              detail::rate_from_rotvec_dot(detail::estrin(detail::kC1T<T>, t2), c2, r, rdd) +
              detail::acceleration_nonlinear(detail::estrin(detail::kK1T<T>, t2),
                                             detail::estrin(detail::kK2T<T>, t2), c2, r, rd);
          bx[j] = v[0], by[j] = v[1], bz[j] = v[2];
        }
      }
      if (wide) {
        for (std::size_t j = 0; j < n; ++j) {
          const Vec3<T> r{{rx[j], ry[j], rz[j]}};
          if (dot(r, r) <= detail::kSplineSeriesRange<T>) continue;
          const std::size_t k = seg[j];
          const T s = t[base + j] - knots_[k];
          const Vec3<T> rd{{ax[j], ay[j], az[j]}};
          const Vec3<T> rdd = T(6) * s * c3(k) + T(2) * c2(k);
          const Vec3<T> v = order == 1 ? detail::rate_from_rotvec_dot(r, rd)
                                       : detail::rate_from_rotvec_dot(r, rdd) +
                                             detail::acceleration_nonlinear(r, rd);
          bx[j] = v[0], by[j] = v[1], bz[j] = v[2];
        }
      }
      for (std::size_t j = 0; j < n; ++j) {
        const Vec3<T> v{{bx[j], by[j], bz[j]}};
        // omega_world = R omega_body, and d/dt (R omega_body) = R alpha_body (omega x omega = 0).
        if (frame == VelocityFrame::body) {
          sink(base + j, v);
        } else {
          const Vec3<T> r{{rx[j], ry[j], rz[j]}};
          sink(base + j, rotate(rotations_[seg[j]] * detail::exp_quaternion(r), v));
        }
      }
    }
    return {};
  }

 private:
  [[nodiscard]] GIMBAL_SERIES_INLINE Quaternion<T> rotation_at(T t,
                                                               std::size_t& hint) const noexcept {
    const std::size_t k = hint = detail::segment_right(knots_, t, hint);
    const T s = t - knots_[k];
    const Vec3<T> r = s * (s * (s * c3(k) + c2(k)) + c1(k));
    return detail::canonical_fast(rotations_[k] * detail::exp_quaternion(r));
  }

  /// SciPy's _solve_for_angular_rates (header comment). In: rates = r_k / dt_k. Out: rates[k]
  /// = omega_{k+1} for k < segs - 1 (rates[segs - 1] keeps the end rate), and rvdot[k] =
  /// J(r_k)^-1 rates[k], the rotation-vector derivative at each segment's end.
  static void solve_rates(const std::vector<T>& dt, const std::vector<Vec3<T>>& rv,
                          std::vector<Vec3<T>>& rates, std::vector<Vec3<T>>& rvdot) {
    const std::size_t segs = dt.size(), m = segs - 1;  // m unknown knot rates
    std::vector<Mat3<T>> A(segs), Ainv(segs);
    for (std::size_t k = 0; k < segs; ++k) {
      A[k] = detail::map_matrix(rv[k], true);      // omega -> r'
      Ainv[k] = detail::map_matrix(rv[k], false);  // r' -> omega
    }
    std::vector<Vec3<T>> b0(m), b(m), x(m), g(m);
    for (std::size_t k = 0; k < m; ++k)
      b0[k] =
          T(6) * ((T(1) / (dt[k] * dt[k])) * rv[k] + (T(1) / (dt[k + 1] * dt[k + 1])) * rv[k + 1]);
    b0[0] = b0[0] - (T(2) / dt[0]) * (Ainv[0] * rates[0]);
    b0[m - 1] = b0[m - 1] - (T(2) / dt[segs - 1]) * (A[segs - 1] * rates[segs - 1]);
    // Block Thomas factorisation of the (constant) matrix: row k has sub-block
    // 2 Ainv[k] / dt[k] (k >= 1), diagonal 4 (1/dt[k] + 1/dt[k+1]) I, super-block
    // 2 A[k+1] / dt[k+1] (k <= m - 2).
    std::vector<Mat3<T>> Cp(m), Minv(m), sub(m);
    for (std::size_t k = 0; k < m; ++k) {
      Mat3<T> diag = (T(4) * (T(1) / dt[k] + T(1) / dt[k + 1])) * Mat3<T>::identity();
      if (k > 0) {
        sub[k] = (T(2) / dt[k]) * Ainv[k];
        diag = diag - sub[k] * Cp[k - 1];
      }
      Minv[k] = detail::inverse3(diag);
      if (k + 1 < m) Cp[k] = Minv[k] * ((T(2) / dt[k + 1]) * A[k + 1]);
    }
    for (int iteration = 0; iteration < kMaxIterations; ++iteration) {
      for (std::size_t k = 0; k < m; ++k) {
        const Vec3<T> rd = A[k] * rates[k];
        b[k] = b0[k] - detail::acceleration_nonlinear(rv[k], rd);
      }
      for (std::size_t k = 0; k < m; ++k)
        g[k] = Minv[k] * (k > 0 ? b[k] - sub[k] * g[k - 1] : b[k]);
      x[m - 1] = g[m - 1];
      for (std::size_t k = m - 1; k-- > 0;) x[k] = g[k] - Cp[k] * x[k + 1];
      bool converged = true;
      for (std::size_t k = 0; k < m; ++k) {
        for (int c = 0; c < 3; ++c)
          if (!(std::abs(x[k][c] - rates[k][c]) < kIterationTolerance * (T(1) + std::abs(x[k][c]))))
            converged = false;
        rates[k] = x[k];
      }
      if (converged) break;
    }
    for (std::size_t k = 0; k < segs; ++k) rvdot[k] = A[k] * rates[k];
  }

  std::vector<T> knots_;
  std::vector<Quaternion<T>> rotations_;
  // r(s) = ((c3 s + c2) s + c1) s on segment k, the three components of each at 3k .. 3k + 2
  // (flat arrays: a loop over queries gathers them by index, which the compiler vectorises).
  std::vector<T> c3_, c2_, c1_;
  [[nodiscard]] GIMBAL_SERIES_INLINE Vec3<T> c3(std::size_t k) const noexcept {
    return {{c3_[3 * k], c3_[3 * k + 1], c3_[3 * k + 2]}};
  }
  [[nodiscard]] GIMBAL_SERIES_INLINE Vec3<T> c2(std::size_t k) const noexcept {
    return {{c2_[3 * k], c2_[3 * k + 1], c2_[3 * k + 2]}};
  }
  [[nodiscard]] GIMBAL_SERIES_INLINE Vec3<T> c1(std::size_t k) const noexcept {
    return {{c1_[3 * k], c1_[3 * k + 1], c1_[3 * k + 2]}};
  }
};

/// Piecewise slerp through (times[i], world_from_body[i]), i < n, evaluated at query[0..m)
/// into out (canonical sign). Needs n >= 2, finite strictly increasing times, finite
/// quaternions, and every query time in [times[0], times[n-1]]; otherwise the status of the
/// first offender (query offenders: out_of_range / non_finite_time with the query index).
template <class T, class Sink>
[[nodiscard]] GIMBAL_SERIES_INLINE SeriesStatus
slerp_series_each(const T* times, const Quaternion<T>* world_from_body, std::size_t n,
                  const T* query, std::size_t m, Sink&& sink) {
  if (const SeriesStatus st = check_series_times(times, n, 2); !st) return st;
  for (std::size_t i = 0; i < n; ++i)
    if (!detail::finite_quaternion(world_from_body[i]))
      return {SeriesError::non_finite_value, i, 0};
  const std::vector<T> knots(times, times + n);
  if (const SeriesStatus st = detail::check_query_times(knots, query, m); !st) return st;
  std::vector<Vec3<T>> rv(n - 1);
  for (std::size_t k = 0; k + 1 < n; ++k)
    rv[k] = to_rotation_vector(world_from_body[k].conjugate() * world_from_body[k + 1]).vector();
  std::size_t k = 0;
  for (std::size_t i = 0; i < m; ++i) {
    const T t = query[i];
    // SciPy's rule: t_k < t <= t_{k+1}, t_0 in segment 0.
    if (!(k < n - 1 && t > knots[k] && t <= knots[k + 1])) {
      const auto it = std::lower_bound(knots.begin(), knots.end(), t);
      const std::size_t j = static_cast<std::size_t>(it - knots.begin());
      k = j == 0 ? 0 : j - 1;
    }
    const T alpha = (t - knots[k]) / (knots[k + 1] - knots[k]);
    sink(i, detail::canonical_fast(world_from_body[k] * detail::exp_quaternion(alpha * rv[k])));
  }
  return {};
}

/// Piecewise slerp through (times[i], world_from_body[i]), i < n, evaluated at query[0..m)
/// into out (canonical sign). Needs n >= 2, finite strictly increasing times, finite
/// quaternions, and every query time in [times[0], times[n-1]]; otherwise the status of the
/// first offender (query offenders: out_of_range / non_finite_time with the query index).
/// slerp_series_each hands each rotation to sink(i, q) instead.
template <class T>
[[nodiscard]] inline SeriesStatus slerp_series(const T* times, const Quaternion<T>* world_from_body,
                                               std::size_t n, const T* query, std::size_t m,
                                               Quaternion<T>* out) {
  return slerp_series_each(times, world_from_body, n, query, m,
                           [out](std::size_t i, const Quaternion<T>& q) { out[i] = q; });
}

}  // namespace gimbal

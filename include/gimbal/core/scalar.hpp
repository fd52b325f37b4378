#pragma once
// Scalar vocabulary: pi, degree <-> radian conversion, angle wrapping, named tolerances.

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>

namespace gimbal {

template <class T>
inline constexpr T kPi = T(3.141592653589793238462643383279502884L);

template <class T>
inline constexpr T kHalfPi = T(1.570796326794896619231321691639751442L);

template <class T>
inline constexpr T kTwoPi = T(6.283185307179586476925286766559005768L);

/// Converts degrees to radians (one rounding: x * (pi/180)).
template <class T>
[[nodiscard]] constexpr T deg_to_rad(T degrees) noexcept {
  return degrees * (kPi<T> / T(180));
}

/// Converts radians to degrees (one rounding: x * (180/pi)).
template <class T>
[[nodiscard]] constexpr T rad_to_deg(T radians) noexcept {
  return radians * (T(180) / kPi<T>);
}

/// Wraps an angle in radians into (-pi, pi]. Exact for inputs already in [-pi, pi]
/// (only -pi moves, to +pi). Up to 4 pi, std::remainder by the rounded 2 pi (exact, so the
/// error is how 2 pi rounds: at most 2 * 2.4e-16 double); beyond, atan2(sin x, cos x), whose
/// sin and cos reduce the argument exactly (a remainder by the rounded 2 pi would be off by
/// |x| / (2 pi) * 2.4e-16: order 1 at 1e16). The same angle as std::sin/std::cos see, to a
/// few ulp, for every finite x; NaN for NaN and +-Inf.
template <class T>
[[nodiscard]] inline T wrap_angle(T radians) noexcept {
  if (radians > kPi<T> || radians < -kPi<T>)
    radians = std::abs(radians) <= T(4) * kPi<T> ? std::remainder(radians, kTwoPi<T>)
                                                 : std::atan2(std::sin(radians), std::cos(radians));
  return radians == -kPi<T> ? kPi<T> : radians;
}

/// Returns `angle + 2*pi*k` for the integer k that brings it nearest to `reference`.
template <class T>
[[nodiscard]] inline T unwrap_near(T angle, T reference) noexcept {
  const T k = std::nearbyint((reference - angle) / kTwoPi<T>);
  return angle + k * kTwoPi<T>;
}

/// Tolerance under which a matrix counts as exactly at gimbal lock, on the quantity
/// |cos(middle)| (Tait-Bryan) or |sin(middle)| (proper Euler) read off the matrix.
///
/// At lock the outer angles are split by policy (third = 0 by default). Forcing that split
/// on a matrix whose distance from the pole is c moves it by at most 2*sqrt(2)*c in
/// Frobenius norm (measured: the worst ratio over all 24 conventions, both splits, is
/// 2.8284), so a tolerance of one machine epsilon keeps the forced split within 6.3e-16
/// (double) and 3.4e-7 (float): inside the 1e-15 / 1e-6 round-trip tolerances. Matrices further
/// from the pole are decomposed exactly, however ill-conditioned, so no larger tolerance is
/// needed; EulerSolution::lock_distance lets callers warn earlier.
template <class T>
inline constexpr T kLockTolerance = std::numeric_limits<T>::epsilon();

namespace detail {

/// Euclidean norm of N values without spurious underflow or overflow. The plain sqrt of the
/// sum of squares loses values shorter than sqrt(min) (1.5e-154 double) and overflows above
/// sqrt(max) (1.3e154); only then is it recomputed scaled by the largest magnitude, so in the
/// normal range the result is bit for bit the plain one. NaN in, NaN out. (Not std::hypot:
/// libstdc++ 12's three-argument hypot returns 0 for hypot(0, NaN, 0).)
template <class T, std::size_t N>
[[nodiscard]] inline T scaled_norm(const std::array<T, N>& v) noexcept {
  T ss = 0;
  for (T x : v) ss += x * x;
  const T n = std::sqrt(ss);
  // n >= 2 sqrt(min): underflow cost the squares less than eps/2 of n^2; n finite: no overflow.
  if (!(n < T(2) * std::sqrt(std::numeric_limits<T>::min()) || n > std::numeric_limits<T>::max()))
    return n;
  T s = 0;
  for (T x : v) s = std::fmax(s, std::abs(x));
  if (s == T(0) || s > std::numeric_limits<T>::max()) return s;  // zero, or an infinite value
  T scaled = 0;
  for (T x : v) scaled += (x / s) * (x / s);
  return s * std::sqrt(scaled);
}

}  // namespace detail

}  // namespace gimbal

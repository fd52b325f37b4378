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
/// |x| / (2 pi) * 2.4e-16: order 1 at 1e16). The same angle as std::sin and std::cos see, to a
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

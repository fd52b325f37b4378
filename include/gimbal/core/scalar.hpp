#pragma once
// Scalar vocabulary: pi, degree <-> radian conversion, angle wrapping, named tolerances.

#include <cmath>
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
/// (double) and 3.4e-7 (float): inside the 1e-15 / 1e-6 round-trip bars. Matrices further
/// from the pole are decomposed exactly, however ill-conditioned, so no larger tolerance is
/// needed; EulerSolution::lock_distance lets callers warn earlier.
template <class T>
inline constexpr T kLockTolerance = std::numeric_limits<T>::epsilon();

}  // namespace gimbal

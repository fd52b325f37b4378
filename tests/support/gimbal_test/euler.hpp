#pragma once
// Test support for the Euler-angle suites (tests/convert/test_euler*.cpp): an independent
// reference construction of every convention with Eigen, range checks, round-trip measurement.

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <string>

#include "gimbal/convert/euler_to_matrix.hpp"
#include "gimbal/convert/matrix_to_euler.hpp"
#include "gimbal_test/support.hpp"

namespace gimbal::test {

inline Eigen::Vector3d unit_axis(Axis a) { return Eigen::Vector3d::Unit(index(a)); }

/// The rotation of `e` built from its definition, not from gimbal's product formula:
/// - extrinsic: rotate about the fixed axes a1, a2, a3 in turn, each new rotation applied on
///   the left (R <- AngleAxis(t_k, e_{a_k}) R);
/// - intrinsic: rotate about the *moving* axes, i.e. the k-th axis is the current frame's
///   axis R e_{a_k}, again applied on the left (R <- AngleAxis(t_k, R e_{a_k}) R).
/// That the intrinsic result equals the product R_a1 R_a2 R_a3 is then a checked fact, not an
/// assumption shared with the code under test. Computed in double with Eigen.
inline Eigen::Matrix3d reference_matrix(const EulerAngles<double>& e) {
  const double t[3] = {e.first, e.second, e.third};
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d fixed = unit_axis(e.convention.axes[static_cast<std::size_t>(k)]);
    const Eigen::Vector3d axis = e.convention.is_intrinsic() ? Eigen::Vector3d(R * fixed) : fixed;
    R = Eigen::AngleAxisd(t[k], axis).toRotationMatrix() * R;
  }
  return R;
}

inline Mat3d from_eigen(const Eigen::Matrix3d& a) {
  Mat3d r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = a(i, j);
  return r;
}

/// Exact (long double) matrix of angles given in T.
template <class T>
Mat3<LD> matrix_ld(const EulerAngles<T>& e) {
  return to_matrix(EulerAngles<LD>{e.convention, static_cast<LD>(e.first),
                                   static_cast<LD>(e.second), static_cast<LD>(e.third)});
}

/// Round trip matrix -> angles -> matrix, Frobenius, measured in long double.
template <class T>
double roundtrip_error(const Mat3<T>& R, const EulerAngles<T>& e) {
  return frobenius_ld(to_matrix(e), R);
}

/// True when `e` lies in the documented primary ranges: middle in [-pi/2, pi/2] (Tait-Bryan)
/// or [0, pi] (proper), outer angles in (-pi, pi].
template <class T>
bool in_primary_ranges(const EulerAngles<T>& e) {
  const bool mid = e.convention.is_proper() ? (e.second >= T(0) && e.second <= kPi<T>)
                                            : (e.second >= -kHalfPi<T> && e.second <= kHalfPi<T>);
  auto outer = [](T a) { return a > -kPi<T> && a <= kPi<T>; };
  return mid && outer(e.first) && outer(e.third);
}

/// Angles (and the alternate) in (-pi, pi], middle included.
template <class T>
bool in_outer_ranges(const EulerAngles<T>& e) {
  auto r = [](T a) { return a > -kPi<T> && a <= kPi<T>; };
  return r(e.first) && r(e.second) && r(e.third);
}

/// Largest angle difference (mod 2 pi) between two triples of the same convention.
template <class T>
T max_angle_distance(const EulerAngles<T>& a, const EulerAngles<T>& b) {
  return std::max({angle_distance(a.first, b.first), angle_distance(a.second, b.second),
                   angle_distance(a.third, b.third)});
}

/// The intrinsic/extrinsic sequence name for messages, e.g. "ZYX" or "zyx".
inline std::string label(const Convention& c) { return c.name(); }

/// Round-trip tolerance for the *alternate* solution on uniform rotations. Its outer angles are the
/// primary's +- pi, so they mostly lie in [2, pi] where one ulp is 4.4e-16 (twice that at
/// [1, 2)); a one-ulp atan2 error in each of them adds up to ~2.5e-16 over the primary's tolerance.
/// That margin is enough: since the de-rotation uses h (cos a, sin a) undivided, the shared
/// 10^6 set of test_euler_slow peaks at 9.09e-16 for both solutions (9.3e-16 to 9.45e-16 with
/// GIMBAL_TEST_SEED = 1, 2, 3), so the alternate is held to the primary's tolerance. (With a
/// division by h, one alternate in 24 x 10^6 of another stream reached 1.038e-15.)
template <class T>
inline constexpr T kAlternateRoundTrip = tol<T>::roundtrip;

/// Worst round trips over n random rotations for one convention.
struct RoundTripStats {
  double primary = 0;           ///< worst Frobenius error of the primary solution
  double alternate = 0;         ///< worst Frobenius error of the alternate solution
  long out_of_range = 0;        ///< primary solutions outside the documented ranges
  long alternate_over_bar = 0;  ///< alternate solutions over tol<T>::roundtrip
  long non_finite = 0;
};

template <class T, class Rng>
RoundTripStats random_roundtrips(const Convention& conv, long n, Rng& rng) {
  RoundTripStats s;
  for (long k = 0; k < n; ++k) {
    const Mat3<T> R = random_rotation<T>(rng);
    const EulerSolution<T> sol = to_euler(R, conv);
    const double ep = roundtrip_error(R, sol.angles);
    const double ea = roundtrip_error(R, sol.alternate);
    if (!(ep == ep) || !(ea == ea)) ++s.non_finite;
    s.primary = std::max(s.primary, ep);
    s.alternate = std::max(s.alternate, ea);
    s.alternate_over_bar += ea > static_cast<double>(tol<T>::roundtrip);
    if (!in_primary_ranges(sol.angles) || !in_outer_ranges(sol.alternate)) ++s.out_of_range;
  }
  return s;
}

}  // namespace gimbal::test

#pragma once
// Shared test support: seeds, generators of rotations by regime, named tolerances, matchers.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "gimbal/convert/euler_to_matrix.hpp"
#include "gimbal/convert/quaternion_matrix.hpp"
#include "gimbal/core/euler_angles.hpp"
#include "gimbal/core/mat3.hpp"
#include "gimbal/core/quaternion.hpp"
#include "gimbal/core/scalar.hpp"

namespace gimbal::test {

using LD = long double;

/// The seed for random tests: GIMBAL_TEST_SEED if set (to replay a failure), else a fixed one.
/// Printed once so a failing run can be replayed.
inline std::uint64_t test_seed() {
  static const std::uint64_t seed = [] {
    const char* env = std::getenv("GIMBAL_TEST_SEED");
    const std::uint64_t s = env ? std::strtoull(env, nullptr, 10) : 20261212ULL;
    std::printf("[gimbal] GIMBAL_TEST_SEED=%llu\n", static_cast<unsigned long long>(s));
    return s;
  }();
  return seed;
}

/// Named tolerances, per scalar type; each says where it comes from.
template <class T>
struct tol;
template <>
struct tol<double> {
  /// Frobenius round trip matrix -> angles -> matrix: the documented bound (about 4 ulp of 1).
  static constexpr double roundtrip = 1e-15;
  /// Angles compared where the solution is unique and well conditioned: a few ulp of pi.
  static constexpr double angle = 4e-15;
};
template <>
struct tol<float> {
  static constexpr float roundtrip = 1e-6f;
  static constexpr float angle = 4e-6f;
};

template <class To, class From>
Mat3<To> cast_matrix(const Mat3<From>& a) {
  Mat3<To> r;
  for (std::size_t k = 0; k < 9; ++k) r.m[k] = static_cast<To>(a.m[k]);
  return r;
}

/// Frobenius distance computed in long double, so the measurement adds no rounding of its own.
template <class A, class B>
double frobenius_ld(const Mat3<A>& a, const Mat3<B>& b) {
  LD s = 0;
  for (std::size_t k = 0; k < 9; ++k) {
    const LD d = static_cast<LD>(a.m[k]) - static_cast<LD>(b.m[k]);
    s += d * d;
  }
  return static_cast<double>(std::sqrt(s));
}

/// A rotation uniform on SO(3): a normalised 4D Gaussian quaternion (Shoemake), made in long
/// double and rounded entry by entry, so the entries are (nearly) correctly rounded.
/// The four components of a 4D Gaussian, drawn one statement at a time: the order in which a
/// call's arguments are evaluated is unspecified (GCC goes right to left, clang left to right),
/// and written as from_wxyz(n(rng), n(rng), ...) the two compilers tested different inputs.
/// z first, then y, x, w: the order GCC 12 took, so the inputs stay those the tests' figures
/// were measured on.
template <class Rng>
Quaternion<LD> gaussian_quaternion(Rng& rng) {
  std::normal_distribution<double> n;
  const LD z = n(rng), y = n(rng), x = n(rng), w = n(rng);
  return Quaternion<LD>::from_wxyz(w, x, y, z);
}

template <class T, class Rng>
Mat3<T> random_rotation(Rng& rng) {
  const auto q = gaussian_quaternion(rng).normalized();
  return cast_matrix<T>(to_matrix(q));
}

template <class T, class Rng>
Quaternion<T> random_quaternion(Rng& rng) {
  const auto q = gaussian_quaternion(rng).normalized().canonical();
  return Quaternion<T>::from_wxyz(static_cast<T>(q.w()), static_cast<T>(q.x()),
                                  static_cast<T>(q.y()), static_cast<T>(q.z()));
}

/// Angles in long double -> matrix in long double -> rounded to T ("exact formula, correctly
/// rounded" build of the near-singular set).
template <class T>
Mat3<T> exact_matrix(const EulerAngles<LD>& e) {
  return cast_matrix<T>(to_matrix(e));
}

/// The middle-angle poles of a convention: +-pi/2 (Tait-Bryan), 0 and pi (proper).
inline std::vector<LD> poles(const Convention& c) {
  if (c.is_proper()) return {0.0L, 3.141592653589793238462643383279502884L};
  return {1.570796326794896619231321691639751442L, -1.570796326794896619231321691639751442L};
}

/// Offsets from a pole: 0 and +-10^-k, k = 1..15.
inline std::vector<LD> pole_offsets() {
  std::vector<LD> out{0.0L};
  for (int k = 1; k <= 15; ++k) {
    const LD d = std::pow(10.0L, static_cast<LD>(-k));
    out.push_back(d);
    out.push_back(-d);
  }
  return out;
}

/// Difference of two angles modulo 2 pi, in [0, pi].
template <class T>
T angle_distance(T a, T b) {
  return std::abs(wrap_angle(a - b));
}

/// Distance between unit quaternions up to sign: min(|p - q|, |p + q|) (max norm).
template <class T>
T quat_distance(const Quaternion<T>& p, const Quaternion<T>& q) {
  const auto a = p.to_wxyz(), b = q.to_wxyz();
  for (int i = 0; i < 4; ++i)  // std::fmax drops NaN: a NaN quaternion must never match
    if (std::isnan(a[i]) || std::isnan(b[i])) return std::numeric_limits<T>::quiet_NaN();
  T dm = 0, dp = 0;
  for (int i = 0; i < 4; ++i) {
    dm = std::fmax(dm, std::abs(a[i] - b[i]));
    dp = std::fmax(dp, std::abs(a[i] + b[i]));
  }
  return std::fmin(dm, dp);
}

/// Distance in ulp between two finite values of the same type (0 when equal).
template <class T>
std::int64_t ulp_distance(T a, T b) {
  if (a == b) return 0;
  using I = std::conditional_t<sizeof(T) == 8, std::int64_t, std::int32_t>;
  I ia, ib;
  std::memcpy(&ia, &a, sizeof(T));
  std::memcpy(&ib, &b, sizeof(T));
  if (ia < 0) ia = std::numeric_limits<I>::min() - ia;
  if (ib < 0) ib = std::numeric_limits<I>::min() - ib;
  const std::int64_t d = static_cast<std::int64_t>(ia) - static_cast<std::int64_t>(ib);
  return d < 0 ? -d : d;
}

}  // namespace gimbal::test

/// Two matrices are the same rotation within a Frobenius tolerance.
#define EXPECT_SAME_MATRIX(a, b, tolerance) \
  EXPECT_LE(::gimbal::test::frobenius_ld((a), (b)), (tolerance))

/// Two unit quaternions are the same rotation (up to sign) within a max-norm tolerance.
#define EXPECT_SAME_ROTATION(q, q_ref, tolerance) \
  EXPECT_LE(::gimbal::test::quat_distance((q), (q_ref)), (tolerance))

#pragma once
// Shared by the vector-function tests (test_batch_math): seeds and sizes, the targets to test, the
// distance between two values in ulps, and random finite values over the whole range of a type.

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <type_traits>
#include <vector>

#include "hwy/highway.h"

namespace gimbal_test::math {

inline std::uint64_t seed() {
  const char* s = std::getenv("GIMBAL_TEST_SEED");
  return s ? std::strtoull(s, nullptr, 10) : 20261215u;
}

inline std::size_t samples() {
  const char* s = std::getenv("GIMBAL_MATH_SAMPLES");
  return s ? std::strtoull(s, nullptr, 10) : 200000u;
}

/// The batch engine's SIMD targets (docs/batch.md) that this CPU runs, best first.
inline std::vector<std::int64_t> targets() {
  static const std::vector<std::int64_t> t = [] {
    std::vector<std::int64_t> out;
    const std::int64_t supported = hwy::SupportedTargets();
    for (std::int64_t bit :
         {std::int64_t(HWY_AVX3), std::int64_t(HWY_AVX2), std::int64_t(HWY_SSE4)})
      if ((HWY_TARGETS & bit) && (supported & bit)) out.push_back(bit);
    return out;
  }();
  return t;
}

/// Position of v on the line of representable values (+0 and -0 share 0).
template <class T>
std::int64_t ordinal(T v) {
  if constexpr (std::is_same_v<T, double>) {
    std::int64_t i;
    std::memcpy(&i, &v, 8);
    return i < 0 ? std::numeric_limits<std::int64_t>::min() - i : i;
  } else {
    std::int32_t i;
    std::memcpy(&i, &v, 4);
    return i < 0 ? std::int64_t(std::numeric_limits<std::int32_t>::min()) - i : i;
  }
}

/// |got - exact| in ulps of the correctly rounded value cr (the exact value to 64 bits: the
/// figure is good to 2^-11 ulp in double).
template <class T>
double error_ulps(T got, long double exact, T cr) {
  if (!std::isfinite(got) || !std::isfinite(cr)) return 0;
  const T next = std::nextafter(std::fabs(cr), std::numeric_limits<T>::infinity());
  const long double ulp = static_cast<long double>(next) - std::fabs(cr);
  return static_cast<double>(std::fabs(static_cast<long double>(got) - exact) / ulp);
}

template <class T>
using Bits = std::conditional_t<std::is_same_v<T, double>, std::uint64_t, std::uint32_t>;

/// A finite value with uniformly random sign, biased exponent (0 = subnormal) and mantissa.
template <class T>
T random_finite(std::mt19937_64& rng) {
  constexpr int kMant = std::numeric_limits<T>::digits - 1;
  constexpr int kExpBits = sizeof(T) * 8 - 1 - kMant;
  const Bits<T> exp = static_cast<Bits<T>>(rng() % ((Bits<T>(1) << kExpBits) - 1));
  const Bits<T> mant = static_cast<Bits<T>>(rng()) & ((Bits<T>(1) << kMant) - 1);
  const Bits<T> sign = static_cast<Bits<T>>(rng() & 1) << (sizeof(T) * 8 - 1);
  const Bits<T> bits = sign | (exp << kMant) | mant;
  T v;
  std::memcpy(&v, &bits, sizeof(T));
  return v;
}

}  // namespace gimbal_test::math

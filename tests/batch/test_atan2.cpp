// The batch engine's vector atan2 (src/batch/atan2-inl.hpp) against MPFR's correctly rounded
// atan2, double and float, on every Highway target this CPU runs: within 1 ulp everywhere,
// over the whole input range (random bit patterns: every exponent, subnormals, huge and tiny
// ratios), around the places where the algorithm switches (|y| = |x|, ratios at powers of
// two), on the unit-circle inputs the kernels give it, and exactly right on the special values
// (+-0, +-Inf, NaN, subnormals against each other). GIMBAL_TEST_SEED replays a seed,
// GIMBAL_MATH_SAMPLES sets the random set size (default 200000 per set).

// foreach_target.h comes first (Highway's per-target re-inclusion of this file).
// clang-format off
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "test_atan2.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
// clang-format on

#include <cstddef>
#include <cstdint>

#include "atan2-inl.hpp"
#include "hwy/highway.h"

HWY_BEFORE_NAMESPACE();
namespace gimbal_test::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

template <class T>
void Atan2Array(const T* y, const T* x, std::size_t n, T* out) {
  const hn::ScalableTag<T> d;
  const std::size_t N = hn::Lanes(d);
  std::size_t i = 0;
  for (; i + N <= n; i += N)
    hn::StoreU(gimbal::batch::HWY_NAMESPACE::Atan2(d, hn::LoadU(d, y + i), hn::LoadU(d, x + i)), d,
               out + i);
  if (i < n) {  // tail: pad with (1, 1)
    HWY_ALIGN T by[64], bx[64], bo[64];
    for (std::size_t k = 0; k < N; ++k) {
      by[k] = i + k < n ? y[i + k] : T(1);
      bx[k] = i + k < n ? x[i + k] : T(1);
    }
    hn::Store(gimbal::batch::HWY_NAMESPACE::Atan2(d, hn::Load(d, by), hn::Load(d, bx)), d, bo);
    for (std::size_t k = 0; i + k < n; ++k) out[i + k] = bo[k];
  }
}
void Atan2D(const double* y, const double* x, std::size_t n, double* out) {
  Atan2Array(y, x, n, out);
}
void Atan2F(const float* y, const float* x, std::size_t n, float* out) { Atan2Array(y, x, n, out); }
std::int64_t CompiledTarget() { return HWY_TARGET; }

}  // namespace gimbal_test::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <limits>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#include <mpfr.h>

#include "math_test_support.hpp"

namespace gimbal_test {
using namespace gimbal_test::math;
HWY_EXPORT(Atan2D);
HWY_EXPORT(Atan2F);
HWY_EXPORT(CompiledTarget);

namespace {

template <class T>
void run_atan2(const std::vector<T>& y, const std::vector<T>& x, std::vector<T>& out) {
  out.resize(y.size());
  if constexpr (std::is_same_v<T, double>)
    HWY_DYNAMIC_DISPATCH(Atan2D)(y.data(), x.data(), y.size(), out.data());
  else
    HWY_DYNAMIC_DISPATCH(Atan2F)(y.data(), x.data(), y.size(), out.data());
}

/// MPFR at 256 bits, rounded once to T (mpfr_get_d / mpfr_get_flt round correctly, also into
/// the subnormal range): the correctly rounded atan2, and the exact value for the error.
template <class T>
struct Reference {
  mpfr_t ry, rx, rz;
  Reference() { mpfr_inits2(256, ry, rx, rz, static_cast<mpfr_ptr>(nullptr)); }
  ~Reference() { mpfr_clears(ry, rx, rz, static_cast<mpfr_ptr>(nullptr)); }
  T operator()(T y, T x) {
    set(ry, y);
    set(rx, x);
    mpfr_atan2(rz, ry, rx, MPFR_RNDN);
    if constexpr (std::is_same_v<T, double>)
      return mpfr_get_d(rz, MPFR_RNDN);
    else
      return mpfr_get_flt(rz, MPFR_RNDN);
  }
  /// The exact value of the last operator() call, to 64 bits.
  long double exact() const { return mpfr_get_ld(rz, MPFR_RNDN); }
  static void set(mpfr_t r, T v) {
    if constexpr (std::is_same_v<T, double>)
      mpfr_set_d(r, v, MPFR_RNDN);
    else
      mpfr_set_flt(r, v, MPFR_RNDN);
  }
};

template <class T>
struct Accuracy {
  std::int64_t max_ulps = 0;  ///< largest distance to the correctly rounded value
  double max_error = 0;       ///< largest |result - exact| in ulps
  std::size_t count = 0, not_rounded = 0;
};

/// Checks every element of (y, x) on every target: at most 1 ulp from the correctly rounded
/// atan2, NaN exactly where MPFR gives NaN. Returns the worst figures over all targets.
template <class T>
Accuracy<T> check_set(const std::string& name, const std::vector<T>& y, const std::vector<T>& x) {
  Reference<T> ref;
  std::vector<T> cr(y.size());
  std::vector<long double> exact(y.size());
  for (std::size_t i = 0; i < y.size(); ++i) {
    cr[i] = ref(y[i], x[i]);
    exact[i] = ref.exact();
  }
  Accuracy<T> worst;
  std::vector<T> got;
  for (const std::int64_t target : targets()) {
    hwy::SetSupportedTargetsForTest(target);
    EXPECT_EQ(HWY_DYNAMIC_DISPATCH(CompiledTarget)(), target) << hwy::TargetName(target);
    run_atan2(y, x, got);
    Accuracy<T> acc;
    int reported = 0;
    for (std::size_t i = 0; i < y.size(); ++i) {
      ++acc.count;
      if (std::isnan(cr[i]) || std::isnan(got[i])) {
        EXPECT_TRUE(std::isnan(cr[i]) && std::isnan(got[i]))
            << name << " " << hwy::TargetName(target) << ": atan2(" << y[i] << ", " << x[i]
            << ") = " << got[i] << ", correctly rounded " << cr[i];
        continue;
      }
      const std::int64_t ulps = std::abs(ordinal(got[i]) - ordinal(cr[i]));
      acc.max_ulps = std::max(acc.max_ulps, ulps);
      acc.not_rounded += ulps != 0;
      acc.max_error = std::max(acc.max_error, error_ulps(got[i], exact[i], cr[i]));
      // The sign of a zero result is part of the answer (atan2(-0, x) = -0).
      const bool sign_ok = std::signbit(got[i]) == std::signbit(cr[i]);
      if ((ulps > 1 || !sign_ok) && reported++ < 10)
        ADD_FAILURE() << name << " " << hwy::TargetName(target) << ": atan2(" << std::hexfloat
                      << y[i] << ", " << x[i] << ") = " << got[i] << ", correctly rounded " << cr[i]
                      << std::defaultfloat << " (" << ulps << " ulp apart)";
    }
    std::cout << "  " << name << " " << (sizeof(T) == 8 ? "double" : "float") << " "
              << hwy::TargetName(target) << ": " << acc.count << " inputs, max " << acc.max_ulps
              << " ulp from correctly rounded, max error " << acc.max_error << " ulp, "
              << acc.not_rounded << " not correctly rounded\n";
    worst.max_ulps = std::max(worst.max_ulps, acc.max_ulps);
    worst.max_error = std::max(worst.max_error, acc.max_error);
    worst.count += acc.count;
    worst.not_rounded += acc.not_rounded;
  }
  hwy::SetSupportedTargetsForTest(0);
  return worst;
}

template <class T>
void expect_within_one_ulp(const char* name, const std::vector<T>& y, const std::vector<T>& x) {
  const Accuracy<T> a = check_set(name, y, x);
  EXPECT_LE(a.max_ulps, 1) << name;
  // Below 1.5 ulp from the exact value is what guarantees 1 ulp from the correctly rounded one
  // (itself within 0.5); the design's budget is about 1 (docs/batch.md).
  EXPECT_LT(a.max_error, 1.5) << name;
}

template <class T>
class VectorAtan2 : public ::testing::Test {};
using Types = ::testing::Types<double, float>;
TYPED_TEST_SUITE(VectorAtan2, Types);

TYPED_TEST(VectorAtan2, WholeRangeOfRandomBitPatterns) {
  using T = TypeParam;
  std::mt19937_64 rng(seed());
  const std::size_t n = samples();
  std::vector<T> y(n), x(n);
  for (std::size_t i = 0; i < n; ++i) {
    y[i] = random_finite<T>(rng);
    x[i] = random_finite<T>(rng);
  }
  expect_within_one_ulp("whole range", y, x);
}

TYPED_TEST(VectorAtan2, RatiosOfModerateNumbersInEveryQuadrant) {
  // |y / x| log-uniform in [2^-30, 2^30]: where the polynomial and the quadrant sums matter.
  using T = TypeParam;
  std::mt19937_64 rng(seed() + 1);
  std::uniform_real_distribution<double> e(-30, 30), m(0.5, 2);
  const std::size_t n = samples();
  std::vector<T> y(n), x(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double xv = m(rng) * ((rng() & 1) ? 1 : -1);
    x[i] = static_cast<T>(xv);
    y[i] = static_cast<T>(xv * std::exp2(e(rng)) * ((rng() & 1) ? 1 : -1));
  }
  expect_within_one_ulp("moderate ratios", y, x);
}

TYPED_TEST(VectorAtan2, UnitCircleTimesSmallRadiusAsTheKernelsCallIt) {
  // (h sin a, h cos a), h log-uniform in [2^-60, 1]: matrix -> Euler near and far from lock.
  using T = TypeParam;
  std::mt19937_64 rng(seed() + 2);
  std::uniform_real_distribution<double> a(-M_PI, M_PI), lh(-60, 0);
  const std::size_t n = samples();
  std::vector<T> y(n), x(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double h = std::exp2(lh(rng)), t = a(rng);
    y[i] = static_cast<T>(h * std::sin(t));
    x[i] = static_cast<T>(h * std::cos(t));
  }
  expect_within_one_ulp("unit circle", y, x);
}

TYPED_TEST(VectorAtan2, NearTheSwitchPoints) {
  // |y| = |x| (1 + k eps): the swap between atan(|y/x|) and pi/2 - atan(|x/y|); and ratios
  // 2^j (1 + k eps): t at the edges of its binades, where t_lo matters most.
  using T = TypeParam;
  const T eps = std::numeric_limits<T>::epsilon();
  std::vector<T> y, x;
  for (int k = -2000; k <= 2000; ++k)
    for (T sx : {T(1), T(-1)})
      for (T sy : {T(1), T(-1)}) {
        x.push_back(sx * T(0.75));
        y.push_back(sy * T(0.75) * (T(1) + T(k) * eps));
      }
  for (int j = -40; j <= 40; ++j)
    for (int k = -40; k <= 40; ++k)
      for (T sx : {T(1), T(-1)}) {
        x.push_back(sx * T(1.25));
        y.push_back(std::ldexp(T(1.25) * (T(1) + T(k) * eps), j));
      }
  expect_within_one_ulp("switch points", y, x);
}

TYPED_TEST(VectorAtan2, SpecialValuesInEveryCombination) {
  using T = TypeParam;
  using L = std::numeric_limits<T>;
  const std::vector<T> base = {T(0),
                               L::denorm_min(),
                               T(3) * L::denorm_min(),
                               L::min() / 3,
                               L::min(),
                               T(1e-30),
                               T(0.5),
                               T(1),
                               T(3),
                               T(1e30),
                               L::max() / 2,
                               L::max(),
                               L::infinity(),
                               L::quiet_NaN()};
  std::vector<T> values;
  for (T v : base) {
    values.push_back(v);
    values.push_back(-v);
  }
  std::vector<T> y, x;
  for (T a : values)
    for (T b : values) {
      y.push_back(a);
      x.push_back(b);
    }
  const Accuracy<T> acc = check_set("special values", y, x);
  EXPECT_LE(acc.max_ulps, 1);
  // Where a zero or an infinity fixes the angle, it comes out correctly rounded: zeros with
  // their sign, +-pi/2, +-pi (the constants' hi + lo). Two infinities give atan(1) = pi/4 (or
  // 3pi/4) through the polynomial, within the 1 ulp checked above.
  Reference<T> ref;
  std::vector<T> got;
  for (const std::int64_t target : targets()) {
    hwy::SetSupportedTargetsForTest(target);
    run_atan2(y, x, got);
    for (std::size_t i = 0; i < y.size(); ++i) {
      const bool exact_case = (y[i] == 0 || std::isinf(y[i]) || x[i] == 0 || std::isinf(x[i])) &&
                              !(std::isinf(y[i]) && std::isinf(x[i]));
      if (!exact_case || std::isnan(y[i]) || std::isnan(x[i])) continue;
      const T cr = ref(y[i], x[i]);
      EXPECT_EQ(ordinal(got[i]), ordinal(cr))
          << hwy::TargetName(target) << ": atan2(" << y[i] << ", " << x[i] << ") = " << got[i]
          << ", expected " << cr;
      EXPECT_EQ(std::signbit(got[i]), std::signbit(cr))
          << hwy::TargetName(target) << ": atan2(" << y[i] << ", " << x[i] << ")";
    }
  }
  hwy::SetSupportedTargetsForTest(0);
}

TYPED_TEST(VectorAtan2, EveryTargetIsTested) {
  // The CPUs this runs on have at least SSE4 (the project's baseline for SIMD kernels).
  EXPECT_FALSE(targets().empty());
  for (const std::int64_t t : targets()) std::cout << "  target " << hwy::TargetName(t) << "\n";
}

}  // namespace
}  // namespace gimbal_test
#endif  // HWY_ONCE

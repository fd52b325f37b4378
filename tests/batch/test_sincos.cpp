// The batch engine's vector sin and cos (SinCos in src/batch/simd-inl.hpp: sincos-inl.hpp
// within its reduction range on FMA targets, SLEEF's 1-ulp sincos beyond it and on SSE4)
// against MPFR's correctly rounded sin and cos, double and float, on every target this CPU
// runs: within 1 ulp over the angles the kernels see (|x| <= 10), the whole reduced range,
// arguments next to multiples of pi/2 (the reduction's hardest cases), huge arguments (the
// SLEEF path), a vector mixing both, and the special values (+-0, subnormals, Inf, NaN).
// GIMBAL_TEST_SEED replays a seed, GIMBAL_MATH_SAMPLES sets the random set size.

// foreach_target.h comes first (Highway's per-target re-inclusion of this file).
// clang-format off
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "test_sincos.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
// clang-format on

#include <cstddef>
#include <cstdint>

#include "hwy/highway.h"
#include "simd-inl.hpp"

HWY_BEFORE_NAMESPACE();
namespace gimbal_test::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

template <class T>
void SinCosArray(const T* x, std::size_t n, T* s, T* c) {
#if GIMBAL_BATCH_SIMD
  const hn::ScalableTag<T> d;
  using V = hn::Vec<decltype(d)>;
  const std::size_t N = hn::Lanes(d);
  HWY_ALIGN T bx[64], bs[64], bc[64];
  for (std::size_t i = 0; i < n; i += N) {
    for (std::size_t k = 0; k < N; ++k) bx[k] = i + k < n ? x[i + k] : T(0.5);
    V vs, vc;
    gimbal::batch::HWY_NAMESPACE::SinCos(hn::Load(d, bx), vs, vc);
    hn::Store(vs, d, bs);
    hn::Store(vc, d, bc);
    for (std::size_t k = 0; k < N && i + k < n; ++k) {
      s[i + k] = bs[k];
      c[i + k] = bc[k];
    }
  }
#else
  (void)x, (void)n, (void)s, (void)c;
#endif
}
void SinCosD(const double* x, std::size_t n, double* s, double* c) { SinCosArray(x, n, s, c); }
void SinCosF(const float* x, std::size_t n, float* s, float* c) { SinCosArray(x, n, s, c); }

}  // namespace gimbal_test::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <string>

#include <mpfr.h>

#include "math_test_support.hpp"

namespace gimbal_test {
using namespace gimbal_test::math;
HWY_EXPORT(SinCosD);
HWY_EXPORT(SinCosF);

namespace {

/// MPFR at 256 bits, rounded once: correctly rounded sin and cos, and the exact values.
template <class T>
struct SinCosReference {
  mpfr_t rx, rs, rc;
  SinCosReference() { mpfr_inits2(256, rx, rs, rc, static_cast<mpfr_ptr>(nullptr)); }
  ~SinCosReference() { mpfr_clears(rx, rs, rc, static_cast<mpfr_ptr>(nullptr)); }
  void operator()(T x, T& s, T& c, long double& es, long double& ec) {
    if constexpr (std::is_same_v<T, double>)
      mpfr_set_d(rx, x, MPFR_RNDN);
    else
      mpfr_set_flt(rx, x, MPFR_RNDN);
    mpfr_sin_cos(rs, rc, rx, MPFR_RNDN);
    if constexpr (std::is_same_v<T, double>) {
      s = mpfr_get_d(rs, MPFR_RNDN);
      c = mpfr_get_d(rc, MPFR_RNDN);
    } else {
      s = mpfr_get_flt(rs, MPFR_RNDN);
      c = mpfr_get_flt(rc, MPFR_RNDN);
    }
    es = mpfr_get_ld(rs, MPFR_RNDN);
    ec = mpfr_get_ld(rc, MPFR_RNDN);
  }
};

template <class T>
void run(const std::vector<T>& x, std::vector<T>& s, std::vector<T>& c) {
  s.resize(x.size());
  c.resize(x.size());
  if constexpr (std::is_same_v<T, double>)
    HWY_DYNAMIC_DISPATCH(SinCosD)(x.data(), x.size(), s.data(), c.data());
  else
    HWY_DYNAMIC_DISPATCH(SinCosF)(x.data(), x.size(), s.data(), c.data());
}

/// Every element on every target: sin and cos each within 1 ulp of the correctly rounded
/// value (and below 1.5 ulp from the exact one, which implies it), NaN exactly where MPFR
/// gives NaN, and the sign of a zero sine kept.
template <class T>
void expect_within_one_ulp(const std::string& name, const std::vector<T>& x) {
  SinCosReference<T> ref;
  const std::size_t n = x.size();
  std::vector<T> cs(n), cc(n);
  std::vector<long double> es(n), ec(n);
  for (std::size_t i = 0; i < n; ++i) ref(x[i], cs[i], cc[i], es[i], ec[i]);
  std::vector<T> s, c;
  for (const std::int64_t target : targets()) {
    hwy::SetSupportedTargetsForTest(target);
    run(x, s, c);
    std::int64_t max_ulps = 0;
    double max_error = 0;
    int reported = 0;
    for (std::size_t i = 0; i < n; ++i) {
      for (int which = 0; which < 2; ++which) {
        const T got = which ? c[i] : s[i], cr = which ? cc[i] : cs[i];
        const long double exact = which ? ec[i] : es[i];
        if (std::isnan(cr) || std::isnan(got)) {
          EXPECT_TRUE(std::isnan(cr) && std::isnan(got))
              << name << " " << hwy::TargetName(target) << (which ? " cos(" : " sin(") << x[i]
              << ") = " << got << ", correctly rounded " << cr;
          continue;
        }
        const std::int64_t ulps = std::abs(ordinal(got) - ordinal(cr));
        max_ulps = std::max(max_ulps, ulps);
        max_error = std::max(max_error, error_ulps(got, exact, cr));
        const bool sign_ok = cr != 0 || std::signbit(got) == std::signbit(cr);
        if ((ulps > 1 || !sign_ok) && reported++ < 10)
          ADD_FAILURE() << name << " " << hwy::TargetName(target) << (which ? " cos(" : " sin(")
                        << std::hexfloat << x[i] << ") = " << got << ", correctly rounded " << cr
                        << std::defaultfloat << " (" << ulps << " ulp apart)";
      }
    }
    EXPECT_LE(max_ulps, 1) << name << " " << hwy::TargetName(target);
    EXPECT_LT(max_error, 1.5) << name << " " << hwy::TargetName(target);
    std::cout << "  " << name << " " << (sizeof(T) == 8 ? "double" : "float") << " "
              << hwy::TargetName(target) << ": " << n << " arguments, max " << max_ulps
              << " ulp from correctly rounded, max error " << max_error << " ulp\n";
  }
  hwy::SetSupportedTargetsForTest(0);
}

template <class T>
class VectorSinCos : public ::testing::Test {};
using Types = ::testing::Types<double, float>;
TYPED_TEST_SUITE(VectorSinCos, Types);

template <class T>
std::vector<T> uniform(std::uint64_t s, double lo, double hi) {
  std::mt19937_64 rng(s);
  std::uniform_real_distribution<double> u(lo, hi);
  std::vector<T> x(samples());
  for (auto& v : x) v = static_cast<T>(u(rng));
  return x;
}

TYPED_TEST(VectorSinCos, AnglesAsTheKernelsSeeThem) {
  expect_within_one_ulp("|x| <= 10", uniform<TypeParam>(seed(), -10, 10));
}

TYPED_TEST(VectorSinCos, WholeReducedRange) {
  using T = TypeParam;
  const double top = std::is_same_v<T, double> ? 65536.0 : 4096.0;
  expect_within_one_ulp("reduced range", uniform<T>(seed() + 1, -top, top));
}

TYPED_TEST(VectorSinCos, NextToMultiplesOfHalfPi) {
  // k pi/2 rounded, and its neighbours a few ulps away: r = x - k pi/2 is tiny and must keep
  // its relative accuracy (the reduction's hard case), for every k up to the range's end.
  using T = TypeParam;
  const long long kmax = std::is_same_v<T, double> ? 41000 : 2600;
  std::vector<T> x;
  for (long long k = -kmax; k <= kmax; k += (k > -40 && k < 40) ? 1 : 37) {
    T v = static_cast<T>(static_cast<long double>(k) * 1.57079632679489661923132169163975144L);
    for (int j = 0; j < 3; ++j) v = std::nextafter(v, -std::numeric_limits<T>::infinity());
    for (int j = 0; j < 7; ++j, v = std::nextafter(v, std::numeric_limits<T>::infinity()))
      x.push_back(v);
  }
  expect_within_one_ulp("multiples of pi/2", x);
}

TYPED_TEST(VectorSinCos, HugeArgumentsAndMixedVectors) {
  // Beyond the reduced range (SLEEF's path), alone and interleaved with ordinary angles so
  // that one vector holds both: each lane keeps its own path's accuracy.
  using T = TypeParam;
  std::mt19937_64 rng(seed() + 2);
  std::vector<T> x;
  for (std::size_t i = 0; i < samples() / 4; ++i) {
    T v = random_finite<T>(rng);
    x.push_back(v);
    x.push_back(static_cast<T>(std::ldexp(1.0, static_cast<int>(rng() % 40)) * 0.7));
    x.push_back(static_cast<T>(0.3 * static_cast<double>(i % 11) - 1.5));
  }
  expect_within_one_ulp("huge and mixed", x);
}

TYPED_TEST(VectorSinCos, SpecialValues) {
  using T = TypeParam;
  using L = std::numeric_limits<T>;
  std::vector<T> x;
  for (T v : {T(0), L::denorm_min(), L::min(), T(1e-30), T(1e-9), T(1e-4), T(0.5), T(1),
              static_cast<T>(M_PI / 4), static_cast<T>(M_PI / 2), static_cast<T>(M_PI), T(1e6),
              L::max(), L::infinity(), L::quiet_NaN()}) {
    x.push_back(v);
    x.push_back(-v);
  }
  expect_within_one_ulp("special values", x);
  // sin(+-0) = +-0 exactly, cos(+-0) = 1.
  std::vector<T> s, c;
  const std::vector<T> zeros = {T(0), T(-0.0), T(0), T(-0.0), T(0), T(-0.0), T(0), T(-0.0),
                                T(0), T(-0.0), T(0), T(-0.0), T(0), T(-0.0), T(0), T(-0.0)};
  for (const std::int64_t target : targets()) {
    hwy::SetSupportedTargetsForTest(target);
    run(zeros, s, c);
    for (std::size_t i = 0; i < zeros.size(); ++i) {
      EXPECT_EQ(s[i], T(0));
      EXPECT_EQ(std::signbit(s[i]), std::signbit(zeros[i])) << hwy::TargetName(target);
      EXPECT_EQ(c[i], T(1));
    }
  }
  hwy::SetSupportedTargetsForTest(0);
}

}  // namespace
}  // namespace gimbal_test
#endif  // HWY_ONCE

// The streaming and compute floors of floors.hpp, per Highway target (SSE4, AVX2, AVX3 as in
// the engine), chosen at run time like the engine's kernels.

// foreach_target.h comes first (Highway's per-target re-inclusion of this file).
// clang-format off
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "floors.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
// clang-format on

#include <cstddef>
#include <cstdint>

#include <immintrin.h>

#include "atan2-inl.hpp"  // the engine's own atan2 (src/batch)
#include "hwy/highway.h"

#ifndef GIMBAL_BENCH_SLEEF_U35_DECLARED
#define GIMBAL_BENCH_SLEEF_U35_DECLARED
// SLEEF 3.5.1's u35 variants (declared here for the reason src/batch/sleef_x86.hpp gives).
extern "C" {
struct GimbalBenchM128d2 {
  __m128d x, y;
};
struct GimbalBenchM128f2 {
  __m128 x, y;
};
struct GimbalBenchM256d2 {
  __m256d x, y;
};
struct GimbalBenchM256f2 {
  __m256 x, y;
};
struct GimbalBenchM512d2 {
  __m512d x, y;
};
struct GimbalBenchM512f2 {
  __m512 x, y;
};
__m128d Sleef_atan2d2_u35sse4(__m128d, __m128d);
__m128 Sleef_atan2f4_u35sse4(__m128, __m128);
GimbalBenchM128d2 Sleef_sincosd2_u35sse4(__m128d);
GimbalBenchM128f2 Sleef_sincosf4_u35sse4(__m128);
__m256d Sleef_atan2d4_u35avx2(__m256d, __m256d);
__m256 Sleef_atan2f8_u35avx2(__m256, __m256);
GimbalBenchM256d2 Sleef_sincosd4_u35avx2(__m256d);
GimbalBenchM256f2 Sleef_sincosf8_u35avx2(__m256);
__m512d Sleef_atan2d8_u35avx512f(__m512d, __m512d);
__m512 Sleef_atan2f16_u35avx512f(__m512, __m512);
GimbalBenchM512d2 Sleef_sincosd8_u35avx512f(__m512d);
GimbalBenchM512f2 Sleef_sincosf16_u35avx512f(__m512);
__m128d Sleef_atan2d2_u10sse4(__m128d, __m128d);
__m128 Sleef_atan2f4_u10sse4(__m128, __m128);
__m256d Sleef_atan2d4_u10avx2(__m256d, __m256d);
__m256 Sleef_atan2f8_u10avx2(__m256, __m256);
__m512d Sleef_atan2d8_u10avx512f(__m512d, __m512d);
__m512 Sleef_atan2f16_u10avx512f(__m512, __m512);
}
#endif

HWY_BEFORE_NAMESPACE();
namespace gimbal_bench::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

#undef GIMBAL_BENCH_HAVE_U35
#if HWY_TARGET == HWY_AVX3 || HWY_TARGET == HWY_AVX2 || HWY_TARGET == HWY_SSE4
#if HWY_TARGET == HWY_AVX3
#define GIMBAL_U35_D(name) Sleef_##name##d8_u35avx512f
#define GIMBAL_U35_F(name) Sleef_##name##f16_u35avx512f
#elif HWY_TARGET == HWY_AVX2
#define GIMBAL_U35_D(name) Sleef_##name##d4_u35avx2
#define GIMBAL_U35_F(name) Sleef_##name##f8_u35avx2
#else
#define GIMBAL_U35_D(name) Sleef_##name##d2_u35sse4
#define GIMBAL_U35_F(name) Sleef_##name##f4_u35sse4
#endif
using VD = hn::Vec<hn::ScalableTag<double>>;
using VF = hn::Vec<hn::ScalableTag<float>>;
HWY_INLINE VD U35Atan2(VD y, VD x) { return VD{GIMBAL_U35_D(atan2)(y.raw, x.raw)}; }
#if HWY_TARGET == HWY_AVX3
HWY_INLINE VD U10Atan2(VD y, VD x) { return VD{Sleef_atan2d8_u10avx512f(y.raw, x.raw)}; }
HWY_INLINE VF U10Atan2(VF y, VF x) { return VF{Sleef_atan2f16_u10avx512f(y.raw, x.raw)}; }
#elif HWY_TARGET == HWY_AVX2
HWY_INLINE VD U10Atan2(VD y, VD x) { return VD{Sleef_atan2d4_u10avx2(y.raw, x.raw)}; }
HWY_INLINE VF U10Atan2(VF y, VF x) { return VF{Sleef_atan2f8_u10avx2(y.raw, x.raw)}; }
#else
HWY_INLINE VD U10Atan2(VD y, VD x) { return VD{Sleef_atan2d2_u10sse4(y.raw, x.raw)}; }
HWY_INLINE VF U10Atan2(VF y, VF x) { return VF{Sleef_atan2f4_u10sse4(y.raw, x.raw)}; }
#endif
HWY_INLINE VF U35Atan2(VF y, VF x) { return VF{GIMBAL_U35_F(atan2)(y.raw, x.raw)}; }
HWY_INLINE VD U35SinCosSum(VD a) {
  const auto r = GIMBAL_U35_D(sincos)(a.raw);
  return hn::Add(VD{r.x}, VD{r.y});
}
HWY_INLINE VF U35SinCosSum(VF a) {
  const auto r = GIMBAL_U35_F(sincos)(a.raw);
  return hn::Add(VF{r.x}, VF{r.y});
}
#undef GIMBAL_U35_D
#undef GIMBAL_U35_F
#define GIMBAL_BENCH_HAVE_U35 1
#else
#define GIMBAL_BENCH_HAVE_U35 0
#endif

/// n elements of kIn values in, kOut values out, as whole vectors of contiguous values.
template <class T, std::size_t kIn, std::size_t kOut>
void StreamBlock(const T* in, T* out, std::size_t n) {
  const hn::ScalableTag<T> d;
  using V = hn::Vec<decltype(d)>;
  const std::size_t N = hn::Lanes(d);
  std::size_t i = 0;
  for (; i + N <= n; i += N) {
    V v[kIn];
    for (std::size_t k = 0; k < kIn; ++k) v[k] = hn::LoadU(d, in + kIn * i + k * N);
    for (std::size_t j = 0; j < kOut; ++j) {
      V acc = v[j % kIn];
      for (std::size_t k = j + kOut; k < kIn; k += kOut) acc = hn::Add(acc, v[k]);
      hn::StoreU(acc, d, out + kOut * i + j * N);
    }
  }
  for (; i < n; ++i)
    for (std::size_t j = 0; j < kOut; ++j) out[kOut * i + j] = in[kIn * i + j % kIn];
}

template <class T>
void Stream(const T* in, std::size_t in_per, T* out, std::size_t out_per, std::size_t n) {
  const unsigned key = static_cast<unsigned>(10 * in_per + out_per);
  switch (key) {
    case 93:
      StreamBlock<T, 9, 3>(in, out, n);
      break;
    case 39:
      StreamBlock<T, 3, 9>(in, out, n);
      break;
    case 94:
      StreamBlock<T, 9, 4>(in, out, n);
      break;
    case 49:
      StreamBlock<T, 4, 9>(in, out, n);
      break;
    case 34:
      StreamBlock<T, 3, 4>(in, out, n);
      break;
    case 43:
      StreamBlock<T, 4, 3>(in, out, n);
      break;
    case 44:
      StreamBlock<T, 4, 4>(in, out, n);
      break;
    default:
      break;
  }
}
void StreamD(const double* in, std::size_t a, double* out, std::size_t b, std::size_t n) {
  Stream(in, a, out, b, n);
}
void StreamF(const float* in, std::size_t a, float* out, std::size_t b, std::size_t n) {
  Stream(in, a, out, b, n);
}

#if GIMBAL_BENCH_HAVE_U35
inline constexpr std::size_t kL1Elements = 2048;

/// `calls` element-wise atan2 over an L1-resident array (y, x): one vector call per Lanes.
/// which: 0 = SLEEF u35, 1 = SLEEF u10, 2 = the engine's own (atan2-inl.hpp).
template <class T>
T Atan2Floor(std::size_t calls, int which = 0) {
  const hn::ScalableTag<T> d;
  using V = hn::Vec<decltype(d)>;
  const std::size_t N = hn::Lanes(d);
  HWY_ALIGN static T y[kL1Elements], x[kL1Elements];
  for (std::size_t i = 0; i < kL1Elements; ++i) {
    y[i] = static_cast<T>(0.001 * static_cast<double>(i) - 1.0);
    x[i] = static_cast<T>(0.5 + 0.0003 * static_cast<double>(i));
  }
  V acc = hn::Zero(d);
  for (std::size_t done = 0; done < calls;)
    for (std::size_t i = 0; i < kL1Elements && done < calls; i += N, done += N)
      acc = hn::Add(acc, which == 0   ? U35Atan2(hn::Load(d, y + i), hn::Load(d, x + i))
                         : which == 1 ? U10Atan2(hn::Load(d, y + i), hn::Load(d, x + i))
                                      : gimbal::batch::HWY_NAMESPACE::Atan2(d, hn::Load(d, y + i),
                                                                            hn::Load(d, x + i)));
  return hn::GetLane(hn::SumOfLanes(d, acc));
}

template <class T>
T SinCosFloor(std::size_t calls) {
  const hn::ScalableTag<T> d;
  using V = hn::Vec<decltype(d)>;
  const std::size_t N = hn::Lanes(d);
  HWY_ALIGN static T a[kL1Elements];
  for (std::size_t i = 0; i < kL1Elements; ++i)
    a[i] = static_cast<T>(0.0015 * static_cast<double>(i) - 1.5);
  V acc = hn::Zero(d);
  for (std::size_t done = 0; done < calls;)
    for (std::size_t i = 0; i < kL1Elements && done < calls; i += N, done += N)
      acc = hn::Add(acc, U35SinCosSum(hn::Load(d, a + i)));
  return hn::GetLane(hn::SumOfLanes(d, acc));
}
#else
template <class T>
T Atan2Floor(std::size_t, int = 0) {
  return T(0);  // no kernels on this target
}
template <class T>
T SinCosFloor(std::size_t) {
  return T(0);
}
#endif
double Atan2FloorD(std::size_t c) { return Atan2Floor<double>(c); }
float Atan2FloorF(std::size_t c) { return Atan2Floor<float>(c); }
double Atan2AloneD(std::size_t c, int which) { return Atan2Floor<double>(c, which); }
float Atan2AloneF(std::size_t c, int which) { return Atan2Floor<float>(c, which); }
double SinCosFloorD(std::size_t c) { return SinCosFloor<double>(c); }
float SinCosFloorF(std::size_t c) { return SinCosFloor<float>(c); }
std::int64_t Target() { return HWY_TARGET; }

}  // namespace gimbal_bench::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include <thread>
#include <vector>

#include "floors.hpp"

namespace gimbal_bench {
HWY_EXPORT(StreamD);
HWY_EXPORT(StreamF);
HWY_EXPORT(Atan2FloorD);
HWY_EXPORT(Atan2FloorF);
HWY_EXPORT(SinCosFloorD);
HWY_EXPORT(SinCosFloorF);
HWY_EXPORT(Target);
HWY_EXPORT(Atan2AloneD);
HWY_EXPORT(Atan2AloneF);

namespace {
template <class T, class F>
void split(const T* in, std::size_t a, T* out, std::size_t b, std::size_t n, unsigned threads,
           F f) {
  if (threads <= 1) return f(in, a, out, b, n);
  std::vector<std::thread> pool;
  const std::size_t chunk = (n / threads + 63) / 64 * 64;
  for (unsigned t = 0; t < threads; ++t) {
    const std::size_t begin = std::min(n, t * chunk), end = std::min(n, begin + chunk);
    pool.emplace_back([=] { f(in + a * begin, a, out + b * begin, b, end - begin); });
  }
  for (auto& th : pool) th.join();
}
}  // namespace

void stream_floor(const double* in, std::size_t a, double* out, std::size_t b, std::size_t n,
                  unsigned threads) {
  split(in, a, out, b, n, threads, HWY_DYNAMIC_DISPATCH(StreamD));
}
void stream_floor(const float* in, std::size_t a, float* out, std::size_t b, std::size_t n,
                  unsigned threads) {
  split(in, a, out, b, n, threads, HWY_DYNAMIC_DISPATCH(StreamF));
}
double atan2_floor(std::size_t calls, double) { return HWY_DYNAMIC_DISPATCH(Atan2FloorD)(calls); }
float atan2_floor(std::size_t calls, float) { return HWY_DYNAMIC_DISPATCH(Atan2FloorF)(calls); }
double sincos_floor(std::size_t calls, double) { return HWY_DYNAMIC_DISPATCH(SinCosFloorD)(calls); }
float sincos_floor(std::size_t calls, float) { return HWY_DYNAMIC_DISPATCH(SinCosFloorF)(calls); }
double atan2_alone(std::size_t calls, int which, double) {
  return HWY_DYNAMIC_DISPATCH(Atan2AloneD)(calls, which);
}
float atan2_alone(std::size_t calls, int which, float) {
  return HWY_DYNAMIC_DISPATCH(Atan2AloneF)(calls, which);
}
const char* floor_target() { return hwy::TargetName(HWY_DYNAMIC_DISPATCH(Target)()); }

}  // namespace gimbal_bench
#endif  // HWY_ONCE

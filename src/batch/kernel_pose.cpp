// SIMD kernel: one pose applied to many points. Each lane is one point: the x, y, z of N
// points come in with one interleaved load (LoadInterleaved3), R p + t is computed as in
// core/pose.hpp's apply_point (the same products and sums in the same order, compiled with
// -ffp-contract=off: equal to the scalar bit for bit), and the results go out with one
// interleaved store. Memory-bound: docs/benchmarks.md, "Poses".

// foreach_target.h comes first (Highway's per-target re-inclusion of this file).
// clang-format off
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "kernel_pose.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
// clang-format on

#include <cstdint>

#include "hwy/cache_control.h"
#include "hwy/highway.h"
#include "simd-inl.hpp"

HWY_BEFORE_NAMESPACE();
namespace gimbal::batch::HWY_NAMESPACE {

#if GIMBAL_BATCH_SIMD

/// Above this many points (3 MB of doubles, beyond L2) the output is written with
/// non-temporal stores: it will not be read again soon, and a plain store first reads each
/// output line into the cache (read for ownership), a third stream of memory traffic beside the
/// input and the output. The streaming floor (memcpy, which streams too) has two.
constexpr std::size_t kStreamingPoints = std::size_t{1} << 17;

/// R p + t for the points of one vector (any lane count): ((r0 x + r1 y) + r2 z) + t, as the
/// scalar's left-to-right sums; stores the three rows interleaved at `out` and returns how many
/// points have a non-finite output (x * 0 is NaN exactly for NaN and Inf).
template <class D, class T = hn::TFromD<D>>
HWY_INLINE std::size_t TransformPoints(D d, const T* m, bool direction, const T* in, T* out) {
  using V = hn::Vec<D>;
  V x, y, z;
  hn::LoadInterleaved3(d, in, x, y, z);
  V rows[3];
  for (int k = 0; k < 3; ++k) {
    const T* r = m + 4 * k;
    rows[k] = hn::Add(hn::Add(hn::Add(hn::Mul(hn::Set(d, r[0]), x), hn::Mul(hn::Set(d, r[1]), y)),
                              hn::Mul(hn::Set(d, r[2]), z)),
                      hn::Set(d, direction ? T(0) : r[3]));
  }
  hn::StoreInterleaved3(rows[0], rows[1], rows[2], d, out);
  const V zero = hn::Zero(d);
  const V s =
      hn::Add(hn::Add(hn::Mul(rows[0], zero), hn::Mul(rows[1], zero)), hn::Mul(rows[2], zero));
  return hn::CountTrue(d, hn::IsNaN(s));
}

template <class T>
detail::KernelCount ApplyPoseKernel(const T* m, const T* p, std::size_t n, bool direction, T* o) {
  const hn::ScalableTag<T> d;
  const std::size_t N = hn::Lanes(d);
  std::size_t i = 0, nonfinite = 0;
  // Streaming needs o + 3 i aligned to a vector: 3 N numbers are 3 whole vectors, so once the
  // first is aligned they all are. A point is 3 sizeof(T) bytes, so some i < N aligns any o
  // that is aligned to sizeof(T); the points before it go through one-lane vectors.
  const std::size_t vbytes = N * sizeof(T);
  if (n >= kStreamingPoints && reinterpret_cast<std::uintptr_t>(o) % sizeof(T) == 0) {
    const hn::CappedTag<T, 1> d1;
    for (; reinterpret_cast<std::uintptr_t>(o + 3 * i) % vbytes != 0; ++i)
      nonfinite += TransformPoints(d1, m, direction, p + 3 * i, o + 3 * i);
    HWY_ALIGN T buf[3 * hn::MaxLanes(d)];
    for (; i + N <= n; i += N) {
      nonfinite += TransformPoints(d, m, direction, p + 3 * i, buf);  // interleaved in L1,
      for (std::size_t k = 0; k < 3; ++k)                             // then streamed out
        hn::Stream(hn::Load(d, buf + k * N), d, o + 3 * i + k * N);
    }
    hwy::FlushStream();
    return {i, nonfinite};
  }
  for (; i + N <= n; i += N) nonfinite += TransformPoints(d, m, direction, p + 3 * i, o + 3 * i);
  return {i, nonfinite};
}

void FillPose(detail::KernelTable& t) {
  t.d.apply_pose = &ApplyPoseKernel<double>;
  t.f.apply_pose = &ApplyPoseKernel<float>;
}

#else
void FillPose(detail::KernelTable&) {}
#endif  // GIMBAL_BATCH_SIMD

}  // namespace gimbal::batch::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include "fill_table.hpp"
GIMBAL_BATCH_DEFINE_FILL(fill_pose_kernels, FillPose)
#endif

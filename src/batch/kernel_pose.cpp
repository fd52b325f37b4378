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

template <class T>
detail::KernelCount ApplyPoseKernel(const T* m, const T* p, std::size_t n, bool direction, T* o) {
  const hn::ScalableTag<T> d;
  using V = hn::Vec<decltype(d)>;
  const std::size_t N = hn::Lanes(d);
  // Streaming needs o + 3 i aligned to a vector: 3 N numbers are 3 whole vectors, so once the
  // first is aligned they all are. A point is 3 sizeof(T) bytes, so some i < N aligns any o
  // that is aligned to sizeof(T); the kernel starts there and the caller's scalar loop does the
  // points before it one lane at a time, with the same arithmetic.
  const std::size_t vbytes = N * sizeof(T);
  const bool stream = n >= kStreamingPoints && reinterpret_cast<std::uintptr_t>(o) % sizeof(T) == 0;
  const V r00 = hn::Set(d, m[0]), r01 = hn::Set(d, m[1]), r02 = hn::Set(d, m[2]);
  const V r10 = hn::Set(d, m[4]), r11 = hn::Set(d, m[5]), r12 = hn::Set(d, m[6]);
  const V r20 = hn::Set(d, m[8]), r21 = hn::Set(d, m[9]), r22 = hn::Set(d, m[10]);
  const V t0 = hn::Set(d, direction ? T(0) : m[3]), t1 = hn::Set(d, direction ? T(0) : m[7]),
          t2 = hn::Set(d, direction ? T(0) : m[11]);
  const V zero = hn::Zero(d);
  std::size_t i = 0, nonfinite = 0;
  if (stream) {
    const hn::CappedTag<T, 1> d1;
    for (; reinterpret_cast<std::uintptr_t>(o + 3 * i) % vbytes != 0; ++i) {
      // One point in a one-lane vector: the loop body below for lane count 1.
      hn::Vec<decltype(d1)> x, y, z;
      hn::LoadInterleaved3(d1, p + 3 * i, x, y, z);
      const auto a =
          hn::Add(hn::Add(hn::Add(hn::Mul(hn::Set(d1, m[0]), x), hn::Mul(hn::Set(d1, m[1]), y)),
                          hn::Mul(hn::Set(d1, m[2]), z)),
                  hn::Set(d1, direction ? T(0) : m[3]));
      const auto b =
          hn::Add(hn::Add(hn::Add(hn::Mul(hn::Set(d1, m[4]), x), hn::Mul(hn::Set(d1, m[5]), y)),
                          hn::Mul(hn::Set(d1, m[6]), z)),
                  hn::Set(d1, direction ? T(0) : m[7]));
      const auto c =
          hn::Add(hn::Add(hn::Add(hn::Mul(hn::Set(d1, m[8]), x), hn::Mul(hn::Set(d1, m[9]), y)),
                          hn::Mul(hn::Set(d1, m[10]), z)),
                  hn::Set(d1, direction ? T(0) : m[11]));
      hn::StoreInterleaved3(a, b, c, d1, o + 3 * i);
      const T s = hn::GetLane(a) * T(0) + hn::GetLane(b) * T(0) + hn::GetLane(c) * T(0);
      nonfinite += s != s ? 1 : 0;
    }
    HWY_ALIGN T buf[3 * hn::MaxLanes(d)];
    for (; i + N <= n; i += N) {
      V x, y, z;
      hn::LoadInterleaved3(d, p + 3 * i, x, y, z);
      const V a = hn::Add(hn::Add(hn::Add(hn::Mul(r00, x), hn::Mul(r01, y)), hn::Mul(r02, z)), t0);
      const V b = hn::Add(hn::Add(hn::Add(hn::Mul(r10, x), hn::Mul(r11, y)), hn::Mul(r12, z)), t1);
      const V c = hn::Add(hn::Add(hn::Add(hn::Mul(r20, x), hn::Mul(r21, y)), hn::Mul(r22, z)), t2);
      hn::StoreInterleaved3(a, b, c, d, buf);  // interleaved in L1, then streamed out whole
      hn::Stream(hn::Load(d, buf), d, o + 3 * i);
      hn::Stream(hn::Load(d, buf + N), d, o + 3 * i + N);
      hn::Stream(hn::Load(d, buf + 2 * N), d, o + 3 * i + 2 * N);
      const V s = hn::Add(hn::Add(hn::Mul(a, zero), hn::Mul(b, zero)), hn::Mul(c, zero));
      nonfinite += hn::CountTrue(d, hn::IsNaN(s));
    }
    hwy::FlushStream();
    return {i, nonfinite};
  }
  for (; i + N <= n; i += N) {
    V x, y, z;
    hn::LoadInterleaved3(d, p + 3 * i, x, y, z);
    // ((r0 x + r1 y) + r2 z) + t, as the scalar's left-to-right sums.
    const V a = hn::Add(hn::Add(hn::Add(hn::Mul(r00, x), hn::Mul(r01, y)), hn::Mul(r02, z)), t0);
    const V b = hn::Add(hn::Add(hn::Add(hn::Mul(r10, x), hn::Mul(r11, y)), hn::Mul(r12, z)), t1);
    const V c = hn::Add(hn::Add(hn::Add(hn::Mul(r20, x), hn::Mul(r21, y)), hn::Mul(r22, z)), t2);
    hn::StoreInterleaved3(a, b, c, d, o + 3 * i);
    // x * 0 is NaN exactly for NaN and Inf: one test for the three outputs.
    const V s = hn::Add(hn::Add(hn::Mul(a, zero), hn::Mul(b, zero)), hn::Mul(c, zero));
    nonfinite += hn::CountTrue(d, hn::IsNaN(s));
  }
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

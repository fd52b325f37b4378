// SIMD kernels of gimbal/batch/pose.hpp. One pose applied to many points: each lane is one point:
// the x, y, z of N points come in with one interleaved load (LoadInterleaved3), R p + t is computed
// as in core/pose.hpp's apply_point (the same products and sums in the same order, compiled with
// -ffp-contract=off: equal to the scalar bit for bit), and the results go out with one
// interleaved store. N poses (applied to N points, inverted, composed, with the input check
// fused): below, "n poses". Memory-bound: docs/benchmarks.md, "Poses".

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

// ---- n poses: apply to n points, inverse, compose --------------------------------------
//
// A pose is 16 numbers in a row, so the lanes of one vector are 16 numbers apart: each block of
// kPoseBlock poses is transposed into one small array per entry (e[k][i] = entry k of pose i,
// in L1), computed on whole vectors with the scalar loops' products and sums in their order
// (pose.cpp: bit for bit), and transposed back. The optional input check (rotation_tolerance)
// is fused into the same pass: the rotation block as NotRotation (simd-inl.hpp) decides it for
// matrices, the translation finite, the bottom row 0 0 0 1 within the tolerance; a pose that
// fails gives NaN outputs (counted), so one read of the poses checks and computes.

/// Poses per block: a multiple of every lane count (double 2-8, float 4-16) that divides
/// kBlock, so the kernel / scalar-tail split is the same on every thread count.
constexpr std::size_t kPoseBlock = 16;

template <class T>
using PoseEntries = T[16][kPoseBlock];

/// e[k][i] = p[stride i + k] for k < entries: stride 16 reads kPoseBlock poses, stride 0 one
/// pose for every lane.
template <class T>
HWY_INLINE void GatherPoses(const T* HWY_RESTRICT p, std::size_t stride, std::size_t entries,
                            PoseEntries<T>& e) {
  for (std::size_t i = 0; i < kPoseBlock; ++i)
    for (std::size_t k = 0; k < entries; ++k) e[k][i] = p[stride * i + k];
}

/// out[16 i + k] = r[k][i] for k < 12 and the bottom row 0 0 0 1.
template <class T>
HWY_INLINE void ScatterPoses(const PoseEntries<T>& r, T* HWY_RESTRICT out) {
  for (std::size_t i = 0; i < kPoseBlock; ++i) {
    T* o = out + 16 * i;
    for (std::size_t k = 0; k < 12; ++k) o[k] = r[k][i];
    o[12] = o[13] = o[14] = T(0);
    o[15] = T(1);
  }
}

/// Lanes j.. of a gathered block that are rigid transforms within `tol`: the rotation block a
/// rotation (NotRotation), the translation finite, |bottom row - (0 0 0 1)| <= tol entry-wise
/// (needs entries 12..15 gathered).
template <class D, class T = hn::TFromD<D>>
HWY_INLINE hn::Mask<D> RigidMask(D d, const PoseEntries<T>& e, std::size_t j, T tol) {
  using V = hn::Vec<D>;
  V r[9];
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) r[3 * a + b] = hn::Load(d, e[4 * a + b] + j);
  const V vt = hn::Set(d, tol), zero = hn::Zero(d);
  const auto within = [&](V v) { return hn::Le(hn::Abs(v), vt); };  // false for NaN
  auto ok = hn::Not(NotRotation(d, r, tol));
  for (int k = 0; k < 3; ++k)  // t_k * 0 is NaN for a non-finite t_k
    ok = hn::And(ok, within(hn::Add(hn::Mul(hn::Load(d, e[4 * k + 3] + j), zero),
                                    hn::Load(d, e[12 + k] + j))));
  return hn::And(ok, within(hn::Sub(hn::Load(d, e[15] + j), hn::Set(d, T(1)))));
}

/// 1 per lane where a NaN or Inf is among the `count` vectors (v * 0 is NaN exactly then).
template <class D, class V = hn::Vec<D>>
HWY_INLINE std::size_t CountNonFinite(D d, const V* v, std::size_t count) {
  const V zero = hn::Zero(d);
  V s = hn::Mul(v[0], zero);
  for (std::size_t k = 1; k < count; ++k) s = hn::Add(s, hn::Mul(v[k], zero));
  return hn::CountTrue(d, hn::IsNaN(s));
}

template <class T>
detail::KernelCount ApplyPosesKernel(const T* poses, const T* p, std::size_t n, bool direction,
                                     const detail::InputChecks<T>& c, T* o) {
  const hn::ScalableTag<T> d;
  using V = hn::Vec<decltype(d)>;
  const std::size_t N = hn::Lanes(d);
  HWY_ALIGN PoseEntries<T> e;
  const V k = hn::Set(d, direction ? T(0) : T(1)), nan = hn::NaN(d);
  std::size_t i = 0, bad = 0;
  for (; i + kPoseBlock <= n; i += kPoseBlock) {
    GatherPoses(poses + 16 * i, 16, c.rotation ? 16 : 12, e);
    for (std::size_t j = 0; j < kPoseBlock; j += N) {
      V x, y, z;
      hn::LoadInterleaved3(d, p + 3 * (i + j), x, y, z);
      V r[3];
      for (int row = 0; row < 3; ++row) {  // ((r0 x + r1 y) + r2 z) + k t, as apply_many
        const auto L = [&](int col) { return hn::Load(d, e[4 * row + col] + j); };
        r[row] = hn::Add(hn::Add(hn::Add(hn::Mul(L(0), x), hn::Mul(L(1), y)), hn::Mul(L(2), z)),
                         hn::Mul(k, L(3)));
      }
      if (c.rotation) {
        const auto ok = RigidMask(d, e, j, c.rotation_tolerance);
        for (V& v : r) v = hn::IfThenElse(ok, v, nan);
      }
      hn::StoreInterleaved3(r[0], r[1], r[2], d, o + 3 * (i + j));
      bad += CountNonFinite(d, r, 3);
    }
  }
  return {i, bad};
}

template <class T>
detail::KernelCount InversePosesKernel(const T* poses, std::size_t n,
                                       const detail::InputChecks<T>& c, T* o) {
  const hn::ScalableTag<T> d;
  using V = hn::Vec<decltype(d)>;
  const std::size_t N = hn::Lanes(d);
  HWY_ALIGN PoseEntries<T> e;
  HWY_ALIGN PoseEntries<T> r;
  const V nan = hn::NaN(d);
  std::size_t i = 0, bad = 0;
  for (; i + kPoseBlock <= n; i += kPoseBlock) {
    GatherPoses(poses + 16 * i, 16, c.rotation ? 16 : 12, e);
    for (std::size_t j = 0; j < kPoseBlock; j += N) {
      const auto L = [&](int k) { return hn::Load(d, e[k] + j); };
      V out[12];
      for (int a = 0; a < 3; ++a) {  // [R^T, -R^T t], as inverse_one
        for (int b = 0; b < 3; ++b) out[4 * a + b] = L(4 * b + a);
        out[4 * a + 3] = hn::Neg(hn::Add(hn::Add(hn::Mul(L(a), L(3)), hn::Mul(L(4 + a), L(7))),
                                         hn::Mul(L(8 + a), L(11))));
      }
      if (c.rotation) {
        const auto ok = RigidMask(d, e, j, c.rotation_tolerance);
        for (V& v : out) v = hn::IfThenElse(ok, v, nan);
      }
      for (int k = 0; k < 12; ++k) hn::Store(out[k], d, r[k] + j);
      bad += CountNonFinite(d, out, 12);
    }
    ScatterPoses(r, o + 16 * i);
  }
  return {i, bad};
}

template <class T>
detail::KernelCount ComposePosesKernel(const T* a, bool a_one, const T* b, bool b_one,
                                       std::size_t n, const detail::InputChecks<T>& c, T* o) {
  const hn::ScalableTag<T> d;
  using V = hn::Vec<decltype(d)>;
  const std::size_t N = hn::Lanes(d);
  const std::size_t entries = c.rotation ? 16 : 12;
  HWY_ALIGN PoseEntries<T> ea;
  HWY_ALIGN PoseEntries<T> eb;
  HWY_ALIGN PoseEntries<T> r;
  if (a_one) GatherPoses(a, 0, entries, ea);  // one pose for every lane, gathered once
  if (b_one) GatherPoses(b, 0, entries, eb);
  const V nan = hn::NaN(d);
  std::size_t i = 0, bad = 0;
  for (; i + kPoseBlock <= n; i += kPoseBlock) {
    if (!a_one) GatherPoses(a + 16 * i, 16, entries, ea);
    if (!b_one) GatherPoses(b + 16 * i, 16, entries, eb);
    for (std::size_t j = 0; j < kPoseBlock; j += N) {
      const auto A = [&](int k) { return hn::Load(d, ea[k] + j); };
      const auto B = [&](int k) { return hn::Load(d, eb[k] + j); };
      V out[12];
      for (int row = 0; row < 3; ++row) {  // [Ra Rb, Ra tb + ta], as compose_one
        for (int col = 0; col < 4; ++col)
          out[4 * row + col] =
              hn::Add(hn::Add(hn::Mul(A(4 * row), B(col)), hn::Mul(A(4 * row + 1), B(4 + col))),
                      hn::Mul(A(4 * row + 2), B(8 + col)));
        out[4 * row + 3] = hn::Add(out[4 * row + 3], A(4 * row + 3));
      }
      if (c.rotation) {
        const auto ok = hn::And(RigidMask(d, ea, j, c.rotation_tolerance),
                                RigidMask(d, eb, j, c.rotation_tolerance));
        for (V& v : out) v = hn::IfThenElse(ok, v, nan);
      }
      for (int k = 0; k < 12; ++k) hn::Store(out[k], d, r[k] + j);
      bad += CountNonFinite(d, out, 12);
    }
    ScatterPoses(r, o + 16 * i);
  }
  return {i, bad};
}

void FillPose(detail::KernelTable& t) {
  t.d.apply_pose = &ApplyPoseKernel<double>;
  t.f.apply_pose = &ApplyPoseKernel<float>;
  t.d.apply_poses = &ApplyPosesKernel<double>;
  t.f.apply_poses = &ApplyPosesKernel<float>;
  t.d.inverse_poses = &InversePosesKernel<double>;
  t.f.inverse_poses = &InversePosesKernel<float>;
  t.d.compose_poses = &ComposePosesKernel<double>;
  t.f.compose_poses = &ComposePosesKernel<float>;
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

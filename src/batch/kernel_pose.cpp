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

/// How far ahead of its round each stream of the streaming loop prefetches its input (6 KB of
/// doubles). Without it, or with one stream, the loads wait on memory: the kernel's work per
/// cache line leaves fewer misses in flight than a copy loop has, and the hardware prefetcher
/// alone does not make up for it (one pose to 10^7 points: 1.25-1.4x memcpy with either alone,
/// 1.0-1.1x with both, measured on AVX2 over output offsets 0-4000 bytes; docs/benchmarks.md).
constexpr std::size_t kPrefetchPoints = 256;
/// The same for ApplyPosesKernel, in poses (2 KB of double poses). The n-pose kernels were
/// measured each way (10^6 poses, AVX2; docs/benchmarks.md, "Poses"): apply N poses to N points
/// is 1.9x faster with two streams and the prefetch, inverse 1.4x with two streams (the
/// prefetch adds nothing there); compose, with two input arrays, is slower with either and
/// keeps one stream.
constexpr std::size_t kPosesPrefetch = 16;

/// The pose's twelve numbers as vectors, set once per call (the translation zero for a
/// direction: R p + 0, as the scalar adds).
template <class D, class T = hn::TFromD<D>>
struct PoseVectors {
  hn::Vec<D> r[12];
  PoseVectors(D d, const T* m, bool direction) {
    for (int k = 0; k < 12; ++k) r[k] = hn::Set(d, (k % 4 == 3 && direction) ? T(0) : m[k]);
  }
};

/// R p + t for the points of one vector (any lane count): ((r0 x + r1 y) + r2 z) + t, as the
/// scalar's left-to-right sums; stores the three rows interleaved at `out`. `flag` gathers the
/// check of the outputs: ((a + b) + c) * 0 is NaN when a, b or c is NaN or Inf (and for finite
/// rows whose sum overflows: ApplyPoseKernel counts exactly only when a flag is raised).
template <class D, class T = hn::TFromD<D>>
HWY_INLINE void TransformPoints(D d, const PoseVectors<D>& m, const T* in, T* out,
                                hn::Vec<D>& flag) {
  using V = hn::Vec<D>;
  V x, y, z;
  hn::LoadInterleaved3(d, in, x, y, z);
  V rows[3];
  for (int k = 0; k < 3; ++k)
    rows[k] = hn::Add(hn::Add(hn::Add(hn::Mul(m.r[4 * k], x), hn::Mul(m.r[4 * k + 1], y)),
                              hn::Mul(m.r[4 * k + 2], z)),
                      m.r[4 * k + 3]);
  hn::StoreInterleaved3(rows[0], rows[1], rows[2], d, out);
  flag = hn::Add(flag, hn::Mul(hn::Add(hn::Add(rows[0], rows[1]), rows[2]), hn::Zero(d)));
}

/// Points [0, done) of `o` with a NaN or Inf among their three outputs (the exact count, read
/// back only when the kernel's flag says there may be one).
template <class T>
std::size_t CountNonFinitePoints(const T* o, std::size_t done) {
  std::size_t bad = 0;
  for (std::size_t i = 0; i < done; ++i) {
    const T s = o[3 * i] * T(0) + o[3 * i + 1] * T(0) + o[3 * i + 2] * T(0);
    bad += s != s ? 1 : 0;
  }
  return bad;
}

template <class T>
detail::KernelCount ApplyPoseKernel(const T* m, const T* p, std::size_t n, bool direction, T* o) {
  using D = hn::ScalableTag<T>;
  const D d;
  const std::size_t N = hn::Lanes(d);
  const PoseVectors<D> pose(d, m, direction);
  auto flag = hn::Zero(d);
  std::size_t i = 0;
  // Streaming needs o + 3 i aligned to a vector: 3 N numbers are 3 whole vectors, so once the
  // first is aligned they all are. A point is 3 sizeof(T) bytes, so some i < N aligns any o
  // that is aligned to sizeof(T); the points before it go through one-lane vectors.
  const std::size_t vbytes = N * sizeof(T);
  if (n >= kStreamingPoints && reinterpret_cast<std::uintptr_t>(o) % sizeof(T) == 0) {
    using D1 = hn::CappedTag<T, 1>;
    const D1 d1;
    const PoseVectors<D1> pose1(d1, m, direction);
    auto flag1 = hn::Zero(d1);
    for (; reinterpret_cast<std::uintptr_t>(o + 3 * i) % vbytes != 0; ++i)
      TransformPoints(d1, pose1, p + 3 * i, o + 3 * i, flag1);
    if (!hn::AllFalse(d1, hn::IsNaN(flag1))) flag = hn::Set(d, hn::GetLane(flag1));
    // 4 N points a round: interleaved in L1, then 12 whole vectors (whole cache lines for
    // AVX2 and AVX-512) streamed out.
    HWY_ALIGN T buf[12 * hn::MaxLanes(d)];
    constexpr std::size_t kRoundBytes = 12 * hn::MaxLanes(d) * sizeof(T);
    const auto round = [&](std::size_t at) GIMBAL_BATCH_LAMBDA_INLINE {
      PrefetchAt(p + 3 * at, 3 * sizeof(T) * kPrefetchPoints, kRoundBytes);  // simd-inl.hpp
      for (std::size_t q = 0; q < 4; ++q)
        TransformPoints(d, pose, p + 3 * (at + q * N), buf + 3 * q * N, flag);
      for (std::size_t k = 0; k < 12; ++k)
        hn::Stream(hn::Load(d, buf + k * N), d, o + 3 * at + k * N);
    };
    // On two streams: every point gets the same value; only the order of the stores differs.
    const std::size_t start = i;
    i = start + InTwoStreams(n - start, 4 * N,
                             [&](std::size_t j) GIMBAL_BATCH_LAMBDA_INLINE { round(start + j); });
    for (; i + N <= n; i += N) {
      TransformPoints(d, pose, p + 3 * i, buf, flag);
      for (std::size_t k = 0; k < 3; ++k)
        hn::Stream(hn::Load(d, buf + k * N), d, o + 3 * i + k * N);
    }
    hwy::FlushStream();
  } else {
    for (; i + N <= n; i += N) TransformPoints(d, pose, p + 3 * i, o + 3 * i, flag);
  }
  const bool maybe = !hn::AllFalse(d, hn::IsNaN(flag));
  return {i, maybe ? CountNonFinitePoints(o, i) : 0};
}

// ---- n poses: apply to n points, inverse, compose --------------------------------------
//
// Four poses at a time in 4-lane vectors (a full AVX2 vector of doubles, a 128-bit one of
// floats): the rows of the four poses are loaded whole and transposed in registers (4x4
// transposes), so that vector k holds entry k of the four poses; the arithmetic runs on those
// with the scalar loops' products and sums in their order (pose.cpp: bit for bit), and the
// outputs are transposed back into rows. (Transposing through memory, scalar stores then
// vector loads, stalls on store forwarding, and hardware gathers are slower still: 2-2.5x the
// time of this, measured.) The optional input check (rotation_tolerance) is fused into the
// same pass: the rotation block as NotRotation (simd-inl.hpp) decides it for matrices, the
// translation finite, the bottom row 0 0 0 1 within the tolerance; a pose that fails gives NaN
// outputs (counted), so one read of the poses checks and computes. Targets whose vectors hold
// fewer than 4 lanes of T (SSE4 for double) have no kernel: the scalar loop runs there.

#if HWY_MAX_BYTES >= 32
#define GIMBAL_POSE4_DOUBLE 1
#else
#define GIMBAL_POSE4_DOUBLE 0
#endif

/// e[k] = entry k of the four poses at p (stride 16), k < 4 rows; one pose for every lane when
/// `one` (stride 0).
template <class D, class V = hn::Vec<D>, class T = hn::TFromD<D>>
HWY_INLINE void LoadPoses4(D d, const T* HWY_RESTRICT p, bool one, int rows, V (&e)[16]) {
  for (int r = 0; r < rows; ++r) {
    if (one) {
      for (int c = 0; c < 4; ++c) e[4 * r + c] = hn::Set(d, p[4 * r + c]);
      continue;
    }
    Transpose4(d, hn::LoadU(d, p + 4 * r), hn::LoadU(d, p + 16 + 4 * r),
               hn::LoadU(d, p + 32 + 4 * r), hn::LoadU(d, p + 48 + 4 * r), e + 4 * r);
  }
}

/// The four poses of out[0..12) (entry k of each lane) as rows at o, with 0 0 0 1 below.
template <class D, class V = hn::Vec<D>, class T = hn::TFromD<D>>
HWY_INLINE void StorePoses4(D d, const V (&out)[12], T* HWY_RESTRICT o) {
  const T unit[4] = {T(0), T(0), T(0), T(1)};
  const V bottom = hn::LoadU(d, unit);
  for (int r = 0; r < 3; ++r) {
    V rows[4];
    Transpose4(d, out[4 * r], out[4 * r + 1], out[4 * r + 2], out[4 * r + 3], rows);
    for (int q = 0; q < 4; ++q) hn::StoreU(rows[q], d, o + 16 * q + 4 * r);
  }
  for (int q = 0; q < 4; ++q) hn::StoreU(bottom, d, o + 16 * q + 12);
}

/// Lanes that are rigid transforms within `tol`: the rotation block a rotation (NotRotation),
/// the translation finite, |bottom row - (0 0 0 1)| <= tol entry-wise (all 16 entries loaded).
template <class D, class V = hn::Vec<D>, class T = hn::TFromD<D>>
HWY_INLINE hn::Mask<D> RigidMask(D d, const V (&e)[16], T tol) {
  const V r[9] = {e[0], e[1], e[2], e[4], e[5], e[6], e[8], e[9], e[10]};
  const V vt = hn::Set(d, tol), zero = hn::Zero(d);
  const auto within = [&](V v) { return hn::Le(hn::Abs(v), vt); };  // false for NaN
  auto ok = hn::Not(NotRotation(d, r, tol));
  for (int k = 0; k < 3; ++k)  // t_k * 0 is NaN for a non-finite t_k
    ok = hn::And(ok, within(hn::Add(hn::Mul(e[4 * k + 3], zero), e[12 + k])));
  return hn::And(ok, within(hn::Sub(e[15], hn::Set(d, T(1)))));
}

/// With the check: NaN in every output of the lanes that fail. Returns how many lanes have a
/// NaN or Inf among the `count` outputs (v * 0 is NaN exactly then).
template <class D, class V = hn::Vec<D>>
HWY_INLINE std::size_t Finish(D d, const hn::Mask<D>* ok, V* out, std::size_t count) {
  if (ok)
    for (std::size_t k = 0; k < count; ++k) out[k] = hn::IfThenElse(*ok, out[k], hn::NaN(d));
  const V zero = hn::Zero(d);
  V s = hn::Mul(out[0], zero);
  for (std::size_t k = 1; k < count; ++k) s = hn::Add(s, hn::Mul(out[k], zero));
  return hn::CountTrue(d, hn::IsNaN(s));
}

/// The checks' rows to load: the bottom row only when checking.
template <class T>
int rows_to_load(const detail::InputChecks<T>& c) {
  return c.rotation ? 4 : 3;
}

template <class T>
detail::KernelCount ApplyPosesKernel(const T* poses, const T* p, std::size_t n, bool direction,
                                     const detail::InputChecks<T>& c, T* o) {
  const hn::FixedTag<T, 4> d;
  using V = hn::Vec<decltype(d)>;
  const V k = hn::Set(d, direction ? T(0) : T(1));
  std::size_t bad = 0;
  const std::size_t end = InTwoStreams(n, 4, [&](std::size_t i) GIMBAL_BATCH_LAMBDA_INLINE {
    PrefetchAt(poses + 16 * i, 16 * sizeof(T) * kPosesPrefetch, 64 * sizeof(T));
    PrefetchAt(p + 3 * i, 3 * sizeof(T) * kPosesPrefetch, 12 * sizeof(T));
    V e[16];
    LoadPoses4(d, poses + 16 * i, false, rows_to_load(c), e);
    V x, y, z;
    hn::LoadInterleaved3(d, p + 3 * i, x, y, z);
    V r[3];
    for (int row = 0; row < 3; ++row)  // ((r0 x + r1 y) + r2 z) + k t, as apply_point
      r[row] = hn::Add(hn::Add(hn::Add(hn::Mul(e[4 * row], x), hn::Mul(e[4 * row + 1], y)),
                               hn::Mul(e[4 * row + 2], z)),
                       hn::Mul(k, e[4 * row + 3]));
    const auto ok = RigidMask(d, e, c.rotation_tolerance);  // (unused when not checking)
    bad += Finish(d, c.rotation ? &ok : nullptr, r, 3);
    hn::StoreInterleaved3(r[0], r[1], r[2], d, o + 3 * i);
  });
  return {end, bad};
}

template <class T>
detail::KernelCount InversePosesKernel(const T* poses, std::size_t n,
                                       const detail::InputChecks<T>& c, T* o) {
  const hn::FixedTag<T, 4> d;
  using V = hn::Vec<decltype(d)>;
  std::size_t bad = 0;
  const std::size_t end = InTwoStreams(n, 4, [&](std::size_t i) GIMBAL_BATCH_LAMBDA_INLINE {
    V e[16];
    LoadPoses4(d, poses + 16 * i, false, rows_to_load(c), e);
    V out[12];
    for (int a = 0; a < 3; ++a) {  // [R^T, -R^T t], as inverse_one
      for (int b = 0; b < 3; ++b) out[4 * a + b] = e[4 * b + a];
      out[4 * a + 3] = hn::Neg(
          hn::Add(hn::Add(hn::Mul(e[a], e[3]), hn::Mul(e[4 + a], e[7])), hn::Mul(e[8 + a], e[11])));
    }
    const auto ok = RigidMask(d, e, c.rotation_tolerance);
    bad += Finish(d, c.rotation ? &ok : nullptr, out, 12);
    StorePoses4(d, out, o + 16 * i);
  });
  return {end, bad};
}

template <class T>
detail::KernelCount ComposePosesKernel(const T* a, bool a_one, const T* b, bool b_one,
                                       std::size_t n, const detail::InputChecks<T>& c, T* o) {
  const hn::FixedTag<T, 4> d;
  using V = hn::Vec<decltype(d)>;
  const int rows = rows_to_load(c);
  V ea[16], eb[16];
  if (a_one) LoadPoses4(d, a, true, rows, ea);  // one pose for every lane, loaded once
  if (b_one) LoadPoses4(d, b, true, rows, eb);
  std::size_t i = 0, bad = 0;
  for (; i + 4 <= n; i += 4) {
    if (!a_one) LoadPoses4(d, a + 16 * i, false, rows, ea);
    if (!b_one) LoadPoses4(d, b + 16 * i, false, rows, eb);
    V out[12];
    for (int row = 0; row < 3; ++row) {  // [Ra Rb, Ra tb + ta], as compose_one
      for (int col = 0; col < 4; ++col)
        out[4 * row + col] =
            hn::Add(hn::Add(hn::Mul(ea[4 * row], eb[col]), hn::Mul(ea[4 * row + 1], eb[4 + col])),
                    hn::Mul(ea[4 * row + 2], eb[8 + col]));
      out[4 * row + 3] = hn::Add(out[4 * row + 3], ea[4 * row + 3]);
    }
    const auto ok =
        hn::And(RigidMask(d, ea, c.rotation_tolerance), RigidMask(d, eb, c.rotation_tolerance));
    bad += Finish(d, c.rotation ? &ok : nullptr, out, 12);
    StorePoses4(d, out, o + 16 * i);
  }
  return {i, bad};
}

template <class T>
detail::KernelCount PosesFromQuaternionsKernel(const T* t, const T* q, std::size_t n, bool xyzw,
                                               const detail::InputChecks<T>& c, T* o) {
  const hn::FixedTag<T, 4> d;
  using V = hn::Vec<decltype(d)>;
  const V zero = hn::Zero(d);
  std::size_t i = 0, bad = 0;
  for (; i + 4 <= n; i += 4) {
    V w, x, y, z, r[9];
    LoadQuats(d, q + 4 * i, xyzw, w, x, y, z);
    QuaternionToMatrix(d, w, x, y, z, r);
    V tx = zero, ty = zero, tz = zero;
    if (t) hn::LoadInterleaved3(d, t + 3 * i, tx, ty, tz);
    V out[12] = {r[0], r[1], r[2], tx, r[3], r[4], r[5], ty, r[6], r[7], r[8], tz};
    const auto ok = hn::Not(NotUnit(d, w, x, y, z, c.unit_tolerance));  // (unused unless c.unit)
    bad += Finish(d, c.unit ? &ok : nullptr, out, 12);
    StorePoses4(d, out, o + 16 * i);
  }
  return {i, bad};
}

#if GIMBAL_POSE4_DOUBLE
/// sums[k] += w_i e_k over four poses a step, k < 12 (the rotation block and the translation),
/// sums[12] += w_i, in lane accumulators folded at the end; a pose with a non-finite entry or
/// weight, a negative weight or (c.rotation) a failed RigidMask adds nothing and is counted.
detail::KernelCount PoseSumsKernel(const double* poses, const double* w, std::size_t n,
                                   const detail::InputChecks<double>& c, double* sums) {
  const hn::FixedTag<double, 4> d;
  using V = hn::Vec<decltype(d)>;
  const V zero = hn::Zero(d), one = hn::Set(d, 1.0);
  V acc[13];
  for (V& a : acc) a = zero;
  std::size_t i = 0, bad = 0;
  for (; i + 4 <= n; i += 4) {
    V e[16];
    LoadPoses4(d, poses + 16 * i, false, rows_to_load(c), e);
    const V wk = w ? hn::LoadU(d, w + i) : one;
    V s = hn::Mul(wk, zero);  // NaN exactly where an entry or the weight is not finite
    for (int k = 0; k < 12; ++k) s = hn::Add(s, hn::Mul(e[k], zero));
    auto ok = hn::And(hn::Not(hn::IsNaN(s)), hn::Ge(wk, zero));
    if (c.rotation) ok = hn::And(ok, RigidMask(d, e, c.rotation_tolerance));
    const V wm = hn::IfThenElseZero(ok, wk);
    for (int k = 0; k < 12; ++k) acc[k] = hn::MulAdd(wm, hn::IfThenElseZero(ok, e[k]), acc[k]);
    acc[12] = hn::Add(acc[12], wm);
    bad += 4 - hn::CountTrue(d, ok);
  }
  for (int k = 0; k < 13; ++k) sums[k] += hn::GetLane(hn::SumOfLanes(d, acc[k]));
  return {i, bad};
}
#endif  // GIMBAL_POSE4_DOUBLE

void FillPose(detail::KernelTable& t) {
  t.d.apply_pose = &ApplyPoseKernel<double>;
  t.f.apply_pose = &ApplyPoseKernel<float>;
#if GIMBAL_POSE4_DOUBLE
  t.d.apply_poses = &ApplyPosesKernel<double>;
  t.d.inverse_poses = &InversePosesKernel<double>;
  t.d.compose_poses = &ComposePosesKernel<double>;
  t.d.poses_from_quaternions = &PosesFromQuaternionsKernel<double>;
  t.d.pose_sums = &PoseSumsKernel;
#endif
  t.f.poses_from_quaternions = &PosesFromQuaternionsKernel<float>;
  t.f.apply_poses = &ApplyPosesKernel<float>;
  t.f.inverse_poses = &InversePosesKernel<float>;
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

// Per-target SIMD helpers shared by the kernel files: atan2 (atan2-inl.hpp) and sincos
// (sincos-inl.hpp, SLEEF's 1.0-ulp sincos beyond its range) for the target's full vectors,
// strided loads and stores of the batch layouts, and the small pieces
// of the scalar reference (no_minus_pi, canonical quaternion sign) written lane-wise.
// Included once per Highway target (foreach_target.h), hence the toggle guard.

#if defined(GIMBAL_BATCH_SIMD_INL_HPP_) == defined(HWY_TARGET_TOGGLE)
#ifdef GIMBAL_BATCH_SIMD_INL_HPP_
#undef GIMBAL_BATCH_SIMD_INL_HPP_
#else
#define GIMBAL_BATCH_SIMD_INL_HPP_
#endif

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "atan2-inl.hpp"
#include "gimbal/core/scalar.hpp"
#include "hwy/cache_control.h"
#include "hwy/highway.h"
#include "kernel_params.hpp"
#include "sincos-inl.hpp"
#include "sleef_calls.hpp"
#include "sleef_x86.hpp"

// GIMBAL_BATCH_SIMD is 1 for the targets that have SLEEF code (SSE4, AVX2, AVX3) and 0 for the
// others (the EMU128 baseline Highway always compiles): those get no kernels, and the batch
// functions run the scalar reference for them.
#undef GIMBAL_BATCH_SIMD
#if HWY_TARGET == HWY_AVX3 || HWY_TARGET == HWY_AVX2 || HWY_TARGET == HWY_SSE4
#define GIMBAL_BATCH_SIMD 1
#else
#define GIMBAL_BATCH_SIMD 0
#endif

// Lambdas that StreamBlocks calls per block are inlined into its loop: as calls, the kernel's
// constants were reloaded and its registers spilled on every block (rotvec -> quaternion ran
// 25 % slower).
#ifndef GIMBAL_BATCH_LAMBDA_INLINE
#define GIMBAL_BATCH_LAMBDA_INLINE __attribute__((always_inline))
#endif

HWY_BEFORE_NAMESPACE();
namespace gimbal::batch::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

#if GIMBAL_BATCH_SIMD

using VD = hn::Vec<hn::ScalableTag<double>>;
using VF = hn::Vec<hn::ScalableTag<float>>;

// The widest vector of any target (AVX-512), for the stack buffers below.
inline constexpr std::size_t kMaxVectorBytes = 64;

/// atan2(y, x) per lane, within 1 ulp of the correctly rounded value (atan2-inl.hpp).
HWY_INLINE VD Atan2(VD y, VD x) { return Atan2(hn::ScalableTag<double>(), y, x); }
HWY_INLINE VF Atan2(VF y, VF x) { return Atan2(hn::ScalableTag<float>(), y, x); }

/// sin and cos per lane, SLEEF 1.0 ulp, any argument. AVX2 and AVX3 call SLEEF through
/// memory (sleef_calls.hpp: clang would pass the vector in the wrong place); SSE4 directly.
template <class V>
HWY_INLINE void SleefSinCos(V a, V& s, V& c) {
#if HWY_TARGET == HWY_AVX3 || HWY_TARGET == HWY_AVX2
  const hn::DFromV<V> d;
  using T = hn::TFromV<V>;
  HWY_ALIGN T a_buf[kMaxVectorBytes / sizeof(T)], s_buf[kMaxVectorBytes / sizeof(T)],
      c_buf[kMaxVectorBytes / sizeof(T)];
  hn::Store(a, d, a_buf);
#if HWY_TARGET == HWY_AVX3
  detail::SleefSinCosAvx512(a_buf, s_buf, c_buf);
#else
  detail::SleefSinCosAvx2(a_buf, s_buf, c_buf);
#endif
  s = hn::Load(d, s_buf);
  c = hn::Load(d, c_buf);
#else
  if constexpr (sizeof(hn::TFromV<V>) == 8) {
    const auto r = Sleef_sincosd2_u10sse4(a.raw);
    s = V{r.x};
    c = V{r.y};
  } else {
    const auto r = Sleef_sincosf4_u10sse4(a.raw);
    s = V{r.x};
    c = V{r.y};
  }
#endif
}

/// sin and cos per lane within 1 ulp of the correctly rounded values, any argument: the
/// engine's own (sincos-inl.hpp) for lanes within its range on targets with FMA, SLEEF's
/// 1-ulp sincos for the other lanes and targets. Chosen lane by lane, so a lane's result does
/// not depend on its neighbours.
template <class V>
HWY_INLINE void SinCos(V a, V& s, V& c) {
#if GIMBAL_BATCH_HAVE_FMA
  const hn::DFromV<V> d;
  const auto in_range = SinCosInRange(d, a);
  SinCosReduced(d, a, s, c);
  if (HWY_LIKELY(hn::AllTrue(d, in_range))) return;
  V s2, c2;
  SleefSinCos(a, s2, c2);
  s = hn::IfThenElse(in_range, s, s2);
  c = hn::IfThenElse(in_range, c, c2);
#else
  SleefSinCos(a, s, c);
#endif
}

/// SinCos of the three angles of a block at once: one range test for all three (the common
/// case), then the three reductions and polynomials side by side.
template <class V>
HWY_INLINE void SinCos3(const V (&a)[3], V (&s)[3], V (&c)[3]) {
#if GIMBAL_BATCH_HAVE_FMA
  const hn::DFromV<V> d;
  const V m = hn::Max(hn::Max(hn::Abs(a[0]), hn::Abs(a[1])), hn::Abs(a[2]));
  if (HWY_LIKELY(hn::AllTrue(d, SinCosInRange(d, m)))) {  // NaN anywhere fails the test
    for (int k = 0; k < 3; ++k) SinCosReduced(d, a[k], s[k], c[k]);
    return;
  }
#endif
  for (int k = 0; k < 3; ++k) SinCos(a[k], s[k], c[k]);
}

/// SinCos of K vectors at once: one range test for all of them (the common case), then the
/// K reductions and polynomials side by side, so that their dependency chains interleave.
/// Lane by lane the same values as SinCos.
template <std::size_t K, class V>
HWY_INLINE void SinCosK(const V (&a)[K], V (&s)[K], V (&c)[K]) {
#if GIMBAL_BATCH_HAVE_FMA
  const hn::DFromV<V> d;
  V m = hn::Abs(a[0]);
  for (std::size_t k = 1; k < K; ++k) m = hn::Max(m, hn::Abs(a[k]));
  if (HWY_LIKELY(hn::AllTrue(d, SinCosInRange(d, m)))) {  // NaN anywhere fails the test
    for (std::size_t k = 0; k < K; ++k) SinCosReduced(d, a[k], s[k], c[k]);
    return;
  }
#endif
  for (std::size_t k = 0; k < K; ++k) SinCos(a[k], s[k], c[k]);
}

/// detail::no_minus_pi lane-wise: -pi becomes +pi, everything else (NaN included) stays.
template <class D, class V>
HWY_INLINE V NoMinusPi(D d, V a) {
  using T = hn::TFromD<D>;
  return hn::IfThenElse(hn::Eq(a, hn::Set(d, -kPi<T>)), hn::Set(d, kPi<T>), a);
}

/// Lanes where any of the vectors `v...` holds a NaN or Inf: the sum of the v / 16 is finite
/// exactly for the others (at most 16 finite values of magnitude at most DBL_MAX / 16 cannot
/// overflow; an Inf stays Inf or meets -Inf and gives NaN, a NaN stays NaN), one FMA per
/// vector. The kernels' bad-input masks, and the count they return where finite input can
/// overflow (batch.hpp).
template <class D, class V, class... Vs>
HWY_INLINE hn::Mask<D> NonFinite(D d, V v, Vs... vs) {
  static_assert(sizeof...(Vs) < 16, "more than 16 vectors could overflow the sum");
  using T = hn::TFromD<D>;
  const V sixteenth = hn::Set(d, T(0.0625));
  V acc = hn::Mul(v, sixteenth);
  ((acc = hn::MulAdd(vs, sixteenth, acc)), ...);
  return hn::Not(hn::IsFinite(acc));
}

/// The same over an array of K vectors (matrix entries, angle triples).
template <class D, class V, std::size_t K>
HWY_INLINE hn::Mask<D> NonFinite(D d, const V (&v)[K]) {
  static_assert(K <= 16, "more than 16 vectors could overflow the sum");
  using T = hn::TFromD<D>;
  const V sixteenth = hn::Set(d, T(0.0625));
  V acc = hn::Mul(v[0], sixteenth);
  for (std::size_t k = 1; k < K; ++k) acc = hn::MulAdd(v[k], sixteenth, acc);
  return hn::Not(hn::IsFinite(acc));
}

/// Lanes where | |q|^2 - 1 | > tolerance (or |q|^2 is NaN), |q|^2 summed left to right as
/// Quaternion::squared_norm: the `unit_tolerance` test of batch.hpp.
template <class D, class V>
HWY_INLINE hn::Mask<D> NotUnit(D d, V w, V x, V y, V z, hn::TFromD<D> tolerance) {
  using T = hn::TFromD<D>;
  const V ss =
      hn::Add(hn::Add(hn::Add(hn::Mul(w, w), hn::Mul(x, x)), hn::Mul(y, y)), hn::Mul(z, z));
  return hn::Not(hn::Le(hn::Abs(hn::Sub(ss, hn::Set(d, T(1)))), hn::Set(d, tolerance)));
}

/// Lanes that fail the rotation_tolerance test of batch.hpp: is_rotation(M, tolerance) false
/// or det M <= 0. The same operations in the same order as is_rotation (M^T M as Mat3's
/// product of M.transpose() and M, the determinant by cofactors along the first row), so
/// every lane takes the scalar's decision bit for bit. Overflow makes a diagonal entry of
/// M^T M infinite, which fails too.
template <class D, class V>
HWY_INLINE hn::Mask<D> NotRotation(D d, const V (&r)[9], hn::TFromD<D> tolerance) {
  using T = hn::TFromD<D>;
  const V one = hn::Set(d, T(1)), tol = hn::Set(d, tolerance);
  // g(i, j) = r(0, i) r(0, j) + r(1, i) r(1, j) + r(2, i) r(2, j), upper triangle (symmetric).
  const auto g = [&](int i, int j) {
    return hn::Add(hn::Add(hn::Mul(r[i], r[j]), hn::Mul(r[3 + i], r[3 + j])),
                   hn::Mul(r[6 + i], r[6 + j]));
  };
  const auto within = [&](V v) { return hn::Le(hn::Abs(v), tol); };  // false for NaN
  auto ok = hn::And(within(hn::Sub(g(0, 0), one)), within(hn::Sub(g(1, 1), one)));
  ok = hn::And(ok, within(hn::Sub(g(2, 2), one)));
  ok = hn::And(ok, hn::And(within(g(0, 1)), within(g(0, 2))));
  ok = hn::And(ok, within(g(1, 2)));
  const V det = hn::Add(hn::Sub(hn::Mul(r[0], hn::Sub(hn::Mul(r[4], r[8]), hn::Mul(r[5], r[7]))),
                                hn::Mul(r[1], hn::Sub(hn::Mul(r[3], r[8]), hn::Mul(r[5], r[6])))),
                        hn::Mul(r[2], hn::Sub(hn::Mul(r[3], r[7]), hn::Mul(r[4], r[6]))));
  ok = hn::And(ok, hn::And(within(hn::Sub(det, one)), hn::Gt(det, hn::Zero(d))));
  return hn::Not(ok);
}

/// Writes one 0/1 byte per lane of `m` to flags[0 .. Lanes(d)).
template <class D, class M>
HWY_INLINE void StoreFlags(D d, M m, std::uint8_t* flags) {
  std::uint8_t bits[8] = {};
  hn::StoreMaskBits(d, m, bits);
  const std::size_t lanes = hn::Lanes(d);
  for (std::size_t i = 0; i < lanes; ++i)
    flags[i] = static_cast<std::uint8_t>((bits[i / 8] >> (i % 8)) & 1u);
}

/// Quaternion::canonical() lane-wise: flips the sign where w < 0, or w == 0 and the first
/// non-zero of x, y, z is negative.
/// Without a lane at w == 0 (a half-turn: rare) the rule is w < 0 alone, tested first.
template <class D, class V>
HWY_INLINE void Canonicalize(D d, V& w, V& x, V& y, V& z) {
  const V zero = hn::Zero(d);
  const auto w0 = hn::Eq(w, zero);
  auto flip = hn::Lt(w, zero);
  if (HWY_UNLIKELY(!hn::AllFalse(d, w0))) {
    const auto x0 = hn::Eq(x, zero), y0 = hn::Eq(y, zero);
    const auto inner_y = hn::Or(hn::Lt(y, zero), hn::And(y0, hn::Lt(z, zero)));
    const auto inner_x = hn::Or(hn::Lt(x, zero), hn::And(x0, inner_y));
    flip = hn::Or(flip, hn::And(w0, inner_x));
  }
  w = hn::IfThenElse(flip, hn::Neg(w), w);
  x = hn::IfThenElse(flip, hn::Neg(x), x);
  y = hn::IfThenElse(flip, hn::Neg(y), y);
  z = hn::IfThenElse(flip, hn::Neg(z), z);
}

// Software prefetch of the input this far ahead of the block being loaded: the hardware
// prefetcher alone left the matrix -> Euler kernel at about compute time + streaming time
// (18.5 ns/rot against 11 on L1-resident data and 8.3 for streaming alone, Xeon VM);
// 2 KiB ahead (3-4 AVX-512 blocks of matrices) measured 13-14 ns/rot, 1 KiB and 4 KiB
// slower. Once the kernels' arithmetic got shorter, 3 KiB beat 2 KiB by 5-10 % in matrix ->
// Euler and matrix -> quaternion (same session, best of 5; 1 KiB was 10 % slower, 4 KiB
// level with 2 KiB). Prefetching past the end of the array is harmless (a hint, never a fault).
inline constexpr std::size_t kPrefetchBytes = 3072;

/// Prefetches the `bytes` bytes that start `offset` bytes after p, one hint per cache line (the
/// address computed as an integer, since it may lie past the end of the array).
template <class T>
HWY_INLINE void PrefetchAt(const T* p, std::size_t offset, std::size_t bytes) {
  const auto q = reinterpret_cast<const char*>(reinterpret_cast<std::uintptr_t>(p) + offset);
  for (std::size_t k = 0; k < bytes; k += 64) hwy::Prefetch(q + k);
}

/// Prefetches the `bytes` bytes that start kPrefetchBytes after p.
template <class T>
HWY_INLINE void PrefetchAhead(const T* p, std::size_t bytes) {
  PrefetchAt(p, kPrefetchBytes, bytes);
}

/// Runs body(i) for i = 0, step, ... while i + step <= n, the first and second half of them in
/// turns; returns the first i not run. For a streaming kernel whose loads wait on memory: its
/// work per cache line leaves fewer misses in flight than a copy loop has, and two input
/// streams (with a software prefetch in each) bring it to a copy's time (kernel_pose.cpp's and
/// kernel_rotation_ops.cpp's measurements). Every i gets the same value; only the order of the
/// stores differs.
template <class F>
HWY_INLINE std::size_t InTwoStreams(std::size_t n, std::size_t step, const F& body) {
  const std::size_t half = n / (2 * step) * step;
  for (std::size_t j = 0; j < half; j += step) {
    body(j);
    body(half + j);
  }
  std::size_t i = 2 * half;
  for (; i + step <= n; i += step) body(i);
  return i;
}

/// Loads a block of Lanes(d) quaternions (n x 4) as w, x, y, z.
template <class D, class V>
HWY_INLINE void LoadQuats(D d, const hn::TFromD<D>* p, bool xyzw, V& w, V& x, V& y, V& z) {
  PrefetchAhead(p, 4 * hn::Lanes(d) * sizeof(hn::TFromD<D>));
  V a, b, c, e;
  hn::LoadInterleaved4(d, p, a, b, c, e);
  if (xyzw) {
    x = a;
    y = b;
    z = c;
    w = e;
  } else {
    w = a;
    x = b;
    y = c;
    z = e;
  }
}

template <class D, class V>
HWY_INLINE void StoreQuats(D d, V w, V x, V y, V z, bool xyzw, hn::TFromD<D>* p) {
  if (xyzw)
    hn::StoreInterleaved4(x, y, z, w, d, p);
  else
    hn::StoreInterleaved4(w, x, y, z, d, p);
}

/// gimbal::to_matrix(Quaternion) lane-wise, same operations in the same order.
template <class D, class V>
HWY_INLINE void QuaternionToMatrix(D d, V w, V x, V y, V z, V (&r)[9]) {
  const V one = hn::Set(d, 1), two = hn::Set(d, 2);
  const V xx = hn::Mul(x, x), yy = hn::Mul(y, y), zz = hn::Mul(z, z);
  const V xy = hn::Mul(x, y), xz = hn::Mul(x, z), yz = hn::Mul(y, z);
  const V wx = hn::Mul(w, x), wy = hn::Mul(w, y), wz = hn::Mul(w, z);
  r[0] = hn::Sub(one, hn::Mul(two, hn::Add(yy, zz)));
  r[1] = hn::Mul(two, hn::Sub(xy, wz));
  r[2] = hn::Mul(two, hn::Add(xz, wy));
  r[3] = hn::Mul(two, hn::Add(xy, wz));
  r[4] = hn::Sub(one, hn::Mul(two, hn::Add(xx, zz)));
  r[5] = hn::Mul(two, hn::Sub(yz, wx));
  r[6] = hn::Mul(two, hn::Sub(xz, wy));
  r[7] = hn::Mul(two, hn::Add(yz, wx));
  r[8] = hn::Sub(one, hn::Mul(two, hn::Add(xx, yy)));
}

/// The columns of the 4x4 matrix whose rows are a, b, c, e (4-lane vectors).
template <class D, class V = hn::Vec<D>>
HWY_INLINE void Transpose4(D d, V a, V b, V c, V e, V* col) {
  const V t0 = hn::InterleaveLower(a, b), t1 = hn::InterleaveUpper(d, a, b);
  const V t2 = hn::InterleaveLower(c, e), t3 = hn::InterleaveUpper(d, c, e);
  if constexpr (sizeof(hn::TFromD<D>) == 8) {  // two 128-bit blocks: t0 = [a0 b0 | a2 b2]
    col[0] = hn::ConcatLowerLower(d, t2, t0);
    col[1] = hn::ConcatLowerLower(d, t3, t1);
    col[2] = hn::ConcatUpperUpper(d, t2, t0);
    col[3] = hn::ConcatUpperUpper(d, t3, t1);
  } else {  // one block: t0 = [a0 b0 a1 b1]
    col[0] = hn::ConcatLowerLower(d, t2, t0);
    col[1] = hn::ConcatUpperUpper(d, t2, t0);
    col[2] = hn::ConcatLowerLower(d, t3, t1);
    col[3] = hn::ConcatUpperUpper(d, t3, t1);
  }
}

// Matrices (n x 9) <-> 9 entry vectors, without gathers (which starve the memory pipeline on
// Zen 4: 60% of the matrix -> Euler time went into them). Matrix m's entry (r, c) sits at
// 9 m + 3 r + c = 3 t + c with t = 3 m + r: LoadInterleaved3 over the L-matrix block (three
// calls, 3 L triples) gives, per column c, entry c of every triple t; those 3 L values,
// stored in order, deinterleave once more by 3 into rows r = 0, 1, 2. Two stride-3 steps
// make the stride 9; the stores are the same steps backwards.
/// Loads Lanes(d) row-major matrices (n x 9) as 9 entry vectors r[3 row + col].
template <class D, class V>
HWY_INLINE void LoadMatrices(D d, const hn::TFromD<D>* p, V (&r)[9]) {
  using T = hn::TFromD<D>;
  const std::size_t N = hn::Lanes(d);
  PrefetchAhead(p, 9 * N * sizeof(T));
#if HWY_TARGET == HWY_AVX2
  if constexpr (sizeof(T) == 8 && hn::MaxLanes(D()) == 4) {
    // 4 doubles: StoreMatrices backwards. Entries 0-3 and 4-7 of the four matrices by two 4x4
    // transposes of unaligned loads (16 in-lane shuffles), entry 8 as the last row of a third
    // transpose of entries 5-8 (3 shuffles; those loads hit the lines just read), where the
    // two stride-3 passes below take about 50 shuffles and a round trip through memory.
    V lo[4], hi[4], tail[4];
    for (std::size_t j = 0; j < 4; ++j) {
      lo[j] = hn::LoadU(d, p + 9 * j);
      hi[j] = hn::LoadU(d, p + 9 * j + 4);
      tail[j] = hn::LoadU(d, p + 9 * j + 5);  // entries 5-8: entry 8 in the last lane
    }
    Transpose4(d, lo[0], lo[1], lo[2], lo[3], r);
    Transpose4(d, hi[0], hi[1], hi[2], hi[3], r + 4);
    const V u1 = hn::InterleaveUpper(d, tail[0], tail[1]);
    const V u3 = hn::InterleaveUpper(d, tail[2], tail[3]);
    r[8] = hn::ConcatUpperUpper(d, u3, u1);
    return;
  }
#endif
  V x[3][3];  // x[block][c]
  for (std::size_t b = 0; b < 3; ++b)
    hn::LoadInterleaved3(d, p + 3 * N * b, x[b][0], x[b][1], x[b][2]);
  HWY_ALIGN T buf[3 * kMaxVectorBytes / sizeof(T)];
  for (int c = 0; c < 3; ++c) {
    for (std::size_t b = 0; b < 3; ++b) hn::Store(x[b][c], d, buf + N * b);
    hn::LoadInterleaved3(d, buf, r[c], r[3 + c], r[6 + c]);
  }
}

/// Stores 9 entry vectors r[3 row + col] as Lanes(d) row-major matrices (n x 9).
template <class D, class V>
HWY_INLINE void StoreMatrices(D d, const V (&r)[9], hn::TFromD<D>* p) {
  using T = hn::TFromD<D>;
#if HWY_TARGET == HWY_AVX2
  if constexpr (sizeof(T) == 8) {
    // 4 doubles: two 4x4 transposes (entries 0-3 and 4-7 of the four matrices, 16 in-lane
    // shuffles) and eight unaligned stores, the ninth entries one by one; the two stride-3
    // passes below take about three times the shuffles, the bottleneck of quaternion ->
    // matrix on Zen.
    V lo[4], hi[4];
    Transpose4(d, r[0], r[1], r[2], r[3], lo);
    Transpose4(d, r[4], r[5], r[6], r[7], hi);
    HWY_ALIGN T last[4];
    hn::Store(r[8], d, last);
    for (std::size_t j = 0; j < 4; ++j) {
      hn::StoreU(lo[j], d, p + 9 * j);
      hn::StoreU(hi[j], d, p + 9 * j + 4);
      p[9 * j + 8] = last[j];
    }
    return;
  }
#endif
  const std::size_t N = hn::Lanes(d);
  HWY_ALIGN T buf[3][3 * kMaxVectorBytes / sizeof(T)];
  for (int c = 0; c < 3; ++c) hn::StoreInterleaved3(r[c], r[3 + c], r[6 + c], d, buf[c]);
  for (std::size_t b = 0; b < 3; ++b)
    hn::StoreInterleaved3(hn::Load(d, buf[0] + N * b), hn::Load(d, buf[1] + N * b),
                          hn::Load(d, buf[2] + N * b), d, p + 3 * N * b);
}

/// Lanes whose norm the plain sqrt of the sum of squares gives as scaled_norm does: zero, or
/// at least 2 sqrt(min) and finite (core/scalar.hpp).
template <class D, class V>
HWY_INLINE hn::Mask<D> PlainNorm(D d, V ss, V n) {
  using T = hn::TFromD<D>;
  const V lo = hn::Set(d, T(2) * std::sqrt(std::numeric_limits<T>::min()));
  const V hi = hn::Set(d, std::numeric_limits<T>::max());
  return hn::Or(hn::Eq(ss, hn::Zero(d)), hn::And(hn::Ge(n, lo), hn::Le(n, hi)));
}

/// PlainNorm where the norm itself is the result (quaternion -> rotation vector, rotation
/// angles): a zero sum of squares counts only when x, y and z are all zero, since components
/// below sqrt(min) square to 0 and the scalar's scaled_norm still finds their norm. (Where the
/// norm only feeds a series that is exact at 0, as in rotvec -> quaternion, PlainNorm will do.)
template <class D, class V>
HWY_INLINE hn::Mask<D> PlainNorm3(D d, V x, V y, V z, V ss, V n) {
  using T = hn::TFromD<D>;
  const V zero = hn::Zero(d);
  const V lo = hn::Set(d, T(2) * std::sqrt(std::numeric_limits<T>::min()));
  const V hi = hn::Set(d, std::numeric_limits<T>::max());
  const auto null = hn::And(hn::And(hn::Eq(x, zero), hn::Eq(y, zero)), hn::Eq(z, zero));
  return hn::Or(null, hn::And(hn::Ge(n, lo), hn::Le(n, hi)));
}

/// n / s from 1/s: n (1/s) plus the exact remainder (FMA) times 1/s. Without FMA (SSE4) the
/// remainder would not be exact: a plain division there.
template <class V>
HWY_INLINE V QuotientByReciprocal(V n, V s, V inv_s) {
#if GIMBAL_BATCH_HAVE_FMA
  const V x = hn::Mul(n, inv_s);
  return hn::MulAdd(hn::NegMulAdd(x, s, n), inv_s, x);
#else
  (void)inv_s;
  return hn::Div(n, s);
#endif
}

/// gimbal::to_quaternion(Mat3) lane-wise in the working type (Shepperd's method, the four
/// cases chosen by the scalar's comparisons, then normalized() and canonical()), for K vectors
/// of matrices side by side: the chain of one vector (two square roots, a division, the
/// quotients) is longer than the out-of-order window hides, and K independent chains
/// interleave (kMatrixToQuaternionStep in kernel_quaternion.cpp). Each lane's value is that of
/// the one-vector function: every branch below only decides whether a lane-wise select is
/// computed.
template <int K, class D, class V>
HWY_INLINE void MatrixToQuaternionLanesK(D d, const V (&R)[K][9], V (&w)[K], V (&x)[K], V (&y)[K],
                                         V (&z)[K]) {
  using T = hn::TFromD<D>;
  const V zero = hn::Zero(d), one = hn::Set(d, T(1)), two = hn::Set(d, T(2));
  const V quarter = hn::Set(d, T(0.25));  // s / 4 == s * 0.25 exactly
  V s[K], inv_s[K];
  hn::Mask<D> c0[K], c1[K], c2[K], c3[K];
  for (int k = 0; k < K; ++k) {
    const V r00 = R[k][0], r11 = R[k][4], r22 = R[k][8];
    const V t = hn::Add(hn::Add(r00, r11), r22);
    // Shepperd's case: the scalar's if / else if chain as disjoint masks.
    c0[k] = hn::And(hn::And(hn::Ge(t, r00), hn::Ge(t, r11)), hn::Ge(t, r22));
    c1[k] = hn::AndNot(c0[k], hn::And(hn::Ge(r00, r11), hn::Ge(r00, r22)));
    c2[k] = hn::AndNot(hn::Or(c0[k], c1[k]), hn::Ge(r11, r22));
    c3[k] = hn::Not(hn::Or(hn::Or(c0[k], c1[k]), c2[k]));
    // Radicand per case: 1 + t, 1 + r00 - r11 - r22, 1 + r11 - r00 - r22, 1 + r22 - r00 - r11.
    V rad = hn::Add(one, t);
    rad = hn::IfThenElse(c1[k], hn::Sub(hn::Sub(hn::Add(one, r00), r11), r22), rad);
    rad = hn::IfThenElse(c2[k], hn::Sub(hn::Sub(hn::Add(one, r11), r00), r22), rad);
    rad = hn::IfThenElse(c3[k], hn::Sub(hn::Sub(hn::Add(one, r22), r00), r11), rad);
    s[k] = hn::Mul(two, hn::Sqrt(rad));
  }
  // numerator / s for the four components with one division: x = n (1/s), corrected by
  // the exact remainder n - x s (FMA), is the quotient to about 2^-104 relative, i.e. the
  // correctly rounded one but for the rarest near-halfway cases (the AVX-512 divider takes
  // 16 cycles per vector; the eight divisions of this kernel held it to twice its streaming
  // time).
  for (int k = 0; k < K; ++k) inv_s[k] = hn::Div(one, s[k]);
  for (int k = 0; k < K; ++k) {
    const V(&M)[9] = R[k];
    const V d21 = hn::Sub(M[7], M[5]), d02 = hn::Sub(M[2], M[6]), d10 = hn::Sub(M[3], M[1]);
    const V s01 = hn::Add(M[1], M[3]), s02 = hn::Add(M[2], M[6]), s12 = hn::Add(M[5], M[7]);
    // Numerators per component and case (case k puts s / 4 in its own component).
    const auto &a0 = c0[k], &a1 = c1[k], &a2 = c2[k];
    const V wn = hn::IfThenElse(a0, zero, hn::IfThenElse(a1, d21, hn::IfThenElse(a2, d02, d10)));
    const V xn = hn::IfThenElse(a0, d21, hn::IfThenElse(a1, zero, hn::IfThenElse(a2, s01, s02)));
    const V yn = hn::IfThenElse(a0, d02, hn::IfThenElse(a1, s01, hn::IfThenElse(a2, zero, s12)));
    const V zn = hn::IfThenElse(a0, d10, hn::IfThenElse(a1, s02, hn::IfThenElse(a2, s12, zero)));
    const V s4 = hn::Mul(s[k], quarter);
    w[k] = hn::IfThenElse(a0, s4, QuotientByReciprocal(wn, s[k], inv_s[k]));
    x[k] = hn::IfThenElse(a1, s4, QuotientByReciprocal(xn, s[k], inv_s[k]));
    y[k] = hn::IfThenElse(a2, s4, QuotientByReciprocal(yn, s[k], inv_s[k]));
    z[k] = hn::IfThenElse(c3[k], s4, QuotientByReciprocal(zn, s[k], inv_s[k]));
  }
  // normalized(): each component / n, n = sqrt(ss), ss = w w + x x + y y + z z, through a
  // reciprocal as above. For a rotation to rounding ss = 1 + e with |e| a few ulp: in a lane
  // with |e| <= 2^-20 the reciprocal is the Taylor polynomial of 1 / sqrt(1 + e),
  // 1 - e/2 + 3 e^2/8 (remainder below (5/16) |e|^3 < 3e-19 relative; within an ulp of
  // 1 / n, n rounded), two FMAs instead of a division: the remainder step of
  // QuotientByReciprocal makes the quotient the same correctly rounded w / n either way (the
  // divider, shared by the square roots and divisions, bounds this kernel on AVX2). Other
  // lanes (a matrix far from orthonormal, read unchecked; NaN) divide; a vector computes the
  // division only when it has such a lane, and each lane's result depends on that lane alone.
  for (int k = 0; k < K; ++k) {
    const V ss =
        hn::Add(hn::Add(hn::Add(hn::Mul(w[k], w[k]), hn::Mul(x[k], x[k])), hn::Mul(y[k], y[k])),
                hn::Mul(z[k], z[k]));
    const V nrm = hn::Sqrt(ss);
    const V e = hn::Sub(ss, one);
    const auto near_one = hn::Le(hn::Abs(e), hn::Set(d, T(0x1p-20)));
    V inv_n = hn::MulAdd(e, hn::MulAdd(e, hn::Set(d, T(0.375)), hn::Set(d, T(-0.5))), one);
    if (HWY_UNLIKELY(!hn::AllTrue(d, near_one)))
      inv_n = hn::IfThenElse(near_one, inv_n, hn::Div(one, nrm));
    w[k] = QuotientByReciprocal(w[k], nrm, inv_n);
    x[k] = QuotientByReciprocal(x[k], nrm, inv_n);
    y[k] = QuotientByReciprocal(y[k], nrm, inv_n);
    z[k] = QuotientByReciprocal(z[k], nrm, inv_n);
    Canonicalize(d, w[k], x[k], y[k], z[k]);
  }
}

/// MatrixToQuaternionLanesK for one vector of matrices.
template <class D, class V>
HWY_INLINE void MatrixToQuaternionLanes(D d, const V (&R)[9], V& w, V& x, V& y, V& z) {
  V Rs[1][9];
  for (int k = 0; k < 9; ++k) Rs[0][k] = R[k];
  V ws[1], xs[1], ys[1], zs[1];
  MatrixToQuaternionLanesK<1>(d, Rs, ws, xs, ys, zs);
  w = ws[0];
  x = xs[0];
  y = ys[0];
  z = zs[0];
}

// ---- Broadcast operands and streamed output (the rotation-operation kernels) ----

/// The quaternions of the lanes of element block i: Lanes(d) of them from p + 4 i, or, for a
/// broadcast operand (`one`), the single quaternion at p in every lane.
template <class D, class V>
HWY_INLINE void LoadQuatsAt(D d, const hn::TFromD<D>* p, bool one, std::size_t i, bool xyzw, V& w,
                            V& x, V& y, V& z) {
  if (one) {
    w = hn::Set(d, p[xyzw ? 3 : 0]);
    x = hn::Set(d, p[xyzw ? 0 : 1]);
    y = hn::Set(d, p[xyzw ? 1 : 2]);
    z = hn::Set(d, p[xyzw ? 2 : 3]);
  } else {
    LoadQuats(d, p + 4 * i, xyzw, w, x, y, z);
  }
}

/// The 3-vectors of the lanes of block i (n x 3), or the single one at p (`one`).
template <class D, class V>
HWY_INLINE void LoadVectorsAt(D d, const hn::TFromD<D>* p, bool one, std::size_t i, V& x, V& y,
                              V& z) {
  if (one) {
    x = hn::Set(d, p[0]);
    y = hn::Set(d, p[1]);
    z = hn::Set(d, p[2]);
  } else {
    PrefetchAhead(p + 3 * i, 3 * hn::Lanes(d) * sizeof(hn::TFromD<D>));
    hn::LoadInterleaved3(d, p + 3 * i, x, y, z);
  }
}

/// The matrices of the lanes of block i (n x 9), or the single one at p (`one`).
template <class D, class V>
HWY_INLINE void LoadMatricesAt(D d, const hn::TFromD<D>* p, bool one, std::size_t i, V (&r)[9]) {
  if (one) {
    for (int k = 0; k < 9; ++k) r[k] = hn::Set(d, p[k]);
  } else {
    LoadMatrices(d, p + 9 * i, r);
  }
}

/// Output of at least this many bytes is written with non-temporal stores (hn::Stream): it is
/// not read again soon, and a plain store first reads each output line into the cache (read for
/// ownership), a third stream of memory traffic beside the input and the output; np.copyto's
/// memcpy, which the streaming floor measures, streams too. 4 MiB: beyond the L2 of one core.
inline constexpr std::size_t kStreamingBytes = std::size_t{4} << 20;

/// Runs `block(i, dst)` for the element blocks of [0, done), done the largest multiple of
/// Lanes(d) not above n: `block` computes elements i .. i + Lanes(d), writes them interleaved,
/// W numbers each, at dst and returns how many got a non-finite output. With U > 1, steps of
/// U vectors go to `wide(i, dst)` first (elements i .. i + U Lanes(d)), the rest to `block`;
/// `wide` must give every lane the value `block` would. Small outputs are written in place.
/// One of kStreamingBytes or more, 16-byte aligned (NumPy's and malloc's arrays are), goes
/// through an aligned L1 buffer and 128-bit non-temporal stores: a block of Lanes(d) elements
/// is a whole number of 16-byte units, so every block starts aligned (also in every thread's
/// chunk, which starts on a multiple of 64 elements). The blocks and their lanes are the same
/// either way: only the kind of store differs.
template <std::size_t W, std::size_t U, class D, class F, class G>
HWY_INLINE detail::KernelCount StreamBlocks(D d, std::size_t n, hn::TFromD<D>* out, const F& block,
                                            const G& wide) {
  using T = hn::TFromD<D>;
  const std::size_t N = hn::Lanes(d);
  std::size_t i = 0, nonfinite = 0;
  if (n * W * sizeof(T) >= kStreamingBytes && reinterpret_cast<std::uintptr_t>(out) % 16 == 0) {
    const hn::Full128<T> d16;
    const std::size_t N16 = hn::Lanes(d16);
    HWY_ALIGN T buf[W * U * hn::MaxLanes(d)];
    const auto stream = [&](std::size_t at, std::size_t count) {
      T* o = out + W * at;
      for (std::size_t k = 0; k < W * count; k += N16)
        hn::Stream(hn::Load(d16, buf + k), d16, o + k);
    };
    if constexpr (U > 1) {
      for (; i + U * N <= n; i += U * N) {
        nonfinite += wide(i, buf);
        stream(i, U * N);
      }
    }
    for (; i + N <= n; i += N) {
      nonfinite += block(i, buf);
      stream(i, N);
    }
    hwy::FlushStream();
    return {i, nonfinite};
  }
  if constexpr (U > 1)
    for (; i + U * N <= n; i += U * N) nonfinite += wide(i, out + W * i);
  for (; i + N <= n; i += N) nonfinite += block(i, out + W * i);
  return {i, nonfinite};
}

/// StreamBlocks one vector at a time.
template <std::size_t W, class D, class F>
HWY_INLINE detail::KernelCount StreamBlocks(D d, std::size_t n, hn::TFromD<D>* out,
                                            const F& block) {
  return StreamBlocks<W, 1>(d, n, out, block, block);
}

#endif  // GIMBAL_BATCH_SIMD

}  // namespace gimbal::batch::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // toggle guard

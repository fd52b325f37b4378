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

#include <cstddef>
#include <cstdint>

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

/// Prefetches the `bytes` bytes that start kPrefetchBytes after p, one hint per cache line.
template <class T>
HWY_INLINE void PrefetchAhead(const T* p, std::size_t bytes) {
  const char* q = reinterpret_cast<const char*>(p) + kPrefetchBytes;
  for (std::size_t k = 0; k < bytes; k += 64) hwy::Prefetch(q + k);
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
  const std::size_t N = hn::Lanes(d);
  HWY_ALIGN T buf[3][3 * kMaxVectorBytes / sizeof(T)];
  for (int c = 0; c < 3; ++c) hn::StoreInterleaved3(r[c], r[3 + c], r[6 + c], d, buf[c]);
  for (std::size_t b = 0; b < 3; ++b)
    hn::StoreInterleaved3(hn::Load(d, buf[0] + N * b), hn::Load(d, buf[1] + N * b),
                          hn::Load(d, buf[2] + N * b), d, p + 3 * N * b);
}

#endif  // GIMBAL_BATCH_SIMD

}  // namespace gimbal::batch::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // toggle guard

// SIMD kernels: the rotation operations. Each lane repeats the scalar reference operation by
// operation (compiled with -ffp-contract=off), so apply, inverse and compose equal the scalar
// bit for bit:
//   apply (quaternion)  rotate(q, v) = v + w t + u x t, t = 2 u x v (core/quaternion.hpp),
//                       u negated for the inverse (the conjugate);
//   apply (matrix)      R v or R^T v, ((r0 x + r1 y) + r2 z) per row (core/mat3.hpp);
//   inverse             the conjugate, canonical sign or w's sign kept; the transpose;
//   compose             the Hamilton product (core/quaternion.hpp), canonical sign; the
//                       matrix product (core/mat3.hpp);
//   geodesic distance   2 atan2(|v|, |w|) of a^* b (ops/distance.hpp), with the engine's
//                       1-ulp atan2: within kBatchUlpBudget; a block with a lane whose norm the
//                       scalar rescales (or a non-finite one) goes lane by lane through the
//                       scalar reference;
//   mean accumulation   lane sums of w q q^T (10 entries) or of w R (9), double (fused
//                       multiply-adds: the mean is not bit-compared with a scalar sum).
// An operand flagged `one` is a single element broadcast to every lane. Non-finite input and
// failed input checks give NaN in all outputs of the element and count (batch.hpp).

// foreach_target.h comes first (Highway's per-target re-inclusion of this file).
// clang-format off
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "kernel_rotation_ops.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
// clang-format on

#include <cstddef>
#include <cstdint>
#include <limits>

#include "hwy/highway.h"
#include "rotation_ops_scalar.hpp"
#include "simd-inl.hpp"

HWY_BEFORE_NAMESPACE();
namespace gimbal::batch::HWY_NAMESPACE {

#if GIMBAL_BATCH_SIMD

/// How far (in output bytes, at most: a whole number of blocks) StreamStaggered's stores trail
/// the blocks being computed.
inline constexpr std::size_t kStaggerBytes = 2048;
/// The offsets (out - in modulo 4096) that StreamStaggered staggers: inverse quat measured
/// 1.9-2.2x slower than elsewhere from 32 to 256 bytes, 1.1x at 288 (AVX2, EPYC VM).
inline constexpr std::size_t kAliasWindow = 512;

/// StreamBlocks for a kernel with an input stream `in` that advances as fast as its output
/// (W numbers per element each; nullptr for none), robust to 4K aliasing. Where out lies
/// delta = 1 .. kAliasWindow bytes past `in` modulo 4096, the loads of the next blocks share
/// their address bits 0-11 with the stores just issued, and the core takes them for a possible
/// store-to-load forwarding and stalls them (Intel 64 and IA-32 Architectures Optimization
/// Reference Manual, "4-KByte aliasing"): inverse quat ran at twice its time there. There each
/// block is computed into a ring of L1 buffers and streamed out L blocks later (L about
/// kStaggerBytes of output, at least kAliasWindow + 1 KiB): the stores then lie L - delta bytes
/// behind the loads, 1 KiB or more from every multiple of 4096. Every lane gets the value
/// StreamBlocks gives it; only the order of the stores differs.
template <std::size_t W, class D, class F>
HWY_INLINE detail::KernelCount StreamStaggered(D d, const hn::TFromD<D>* in, std::size_t n,
                                               hn::TFromD<D>* out, const F& block) {
  using T = hn::TFromD<D>;
  const std::size_t N = hn::Lanes(d);
  constexpr std::size_t kMaxN = hn::MaxLanes(D());
  constexpr std::size_t kLag = kStaggerBytes / (W * sizeof(T) * kMaxN);  // blocks
  static_assert(kLag >= 1, "a block is larger than the lag");
  const std::size_t lag_bytes = kLag * N * W * sizeof(T);
  const auto o = reinterpret_cast<std::uintptr_t>(out);
  const std::size_t delta = (o - reinterpret_cast<std::uintptr_t>(in)) % 4096;
  if (in == nullptr || delta == 0 || delta > kAliasWindow || lag_bytes < delta + 1024 ||
      n * W * sizeof(T) < kStreamingBytes || o % 16 != 0)
    return StreamBlocks<W>(d, n, out, block);
  const hn::Full128<T> d16;
  const std::size_t N16 = hn::Lanes(d16);
  constexpr std::size_t kSlots = kLag + 1, kSlot = W * kMaxN;
  HWY_ALIGN T ring[kSlots * kSlot];
  const auto stream = [&](const T* src, std::size_t at) {
    T* dst = out + W * at;
    for (std::size_t k = 0; k < W * N; k += N16) hn::Stream(hn::Load(d16, src + k), d16, dst + k);
  };
  std::size_t i = 0, nonfinite = 0, slot = 0;  // block i goes into ring slot `slot`
  for (; i + N <= n; i += N) {
    nonfinite += block(i, ring + kSlot * slot);
    slot = slot + 1 == kSlots ? 0 : slot + 1;  // now the slot of block i - kLag N
    if (i >= kLag * N) stream(ring + kSlot * slot, i - kLag * N);
  }
  // The last kLag blocks (or all of them, fewer) still in the ring.
  const std::size_t blocks = i / N, left = blocks < kLag ? blocks : kLag;
  for (std::size_t k = left; k > 0; --k) {
    const std::size_t b = blocks - k;
    stream(ring + kSlot * (b % kSlots), b * N);
  }
  hwy::FlushStream();
  return {i, nonfinite};
}

/// Lanes that fail the quaternion input checks (non-finite, or unit_tolerance).
template <class D, class V, class T = hn::TFromD<D>>
HWY_INLINE hn::Mask<D> BadQuat(D d, V w, V x, V y, V z, const detail::InputChecks<T>& c) {
  auto bad = NonFinite(d, w, x, y, z);
  if (c.unit) bad = hn::Or(bad, NotUnit(d, w, x, y, z, c.unit_tolerance));
  return bad;
}

/// Lanes that fail the matrix input checks (non-finite, or rotation_tolerance).
template <class D, class V, class T = hn::TFromD<D>>
HWY_INLINE hn::Mask<D> BadMatrix(D d, const V (&R)[9], const detail::InputChecks<T>& c) {
  auto bad = NonFinite(d, R);
  if (c.rotation) bad = hn::Or(bad, NotRotation(d, R, c.rotation_tolerance));
  return bad;
}

/// The Hamilton product a * b lane-wise, the scalar's sums left to right.
template <class V>
HWY_INLINE void HamiltonProduct(V aw, V ax, V ay, V az, V bw, V bx, V by, V bz, V& w, V& x, V& y,
                                V& z) {
  w = hn::Sub(hn::Sub(hn::Sub(hn::Mul(aw, bw), hn::Mul(ax, bx)), hn::Mul(ay, by)), hn::Mul(az, bz));
  x = hn::Sub(hn::Add(hn::Add(hn::Mul(aw, bx), hn::Mul(ax, bw)), hn::Mul(ay, bz)), hn::Mul(az, by));
  y = hn::Add(hn::Add(hn::Sub(hn::Mul(aw, by), hn::Mul(ax, bz)), hn::Mul(ay, bw)), hn::Mul(az, bx));
  z = hn::Add(hn::Sub(hn::Add(hn::Mul(aw, bz), hn::Mul(ax, by)), hn::Mul(ay, bx)), hn::Mul(az, bw));
}

/// ApplyQuaternion with the broadcast flags known at compile time: a broadcast operand's vectors
/// and its input check are then loop-invariant, hoisted out of the loop.
template <class T, bool kOne1, bool kOne2>
detail::KernelCount ApplyQuaternionT(const T* q, const T* v, std::size_t n, bool xyzw, bool inverse,
                                     const detail::InputChecks<T>& c, T* out) {
  const hn::ScalableTag<T> d;
  using V = hn::Vec<decltype(d)>;
  const V two = hn::Set(d, T(2)), nan = hn::Set(d, std::numeric_limits<T>::quiet_NaN());
  // The vectors advance as fast as the output; the quaternions 4/3 as fast (their offset
  // from the output drifts, past any aliasing within a few blocks).
  const T* same_rate = kOne2 ? nullptr : v;
  return StreamStaggered<3>(
      d, same_rate, n, out, [&](std::size_t i, T* dst) GIMBAL_BATCH_LAMBDA_INLINE {
        V w, x, y, z, a, b, e;
        LoadQuatsAt(d, q, kOne1, i, xyzw, w, x, y, z);
        LoadVectorsAt(d, v, kOne2, i, a, b, e);
        const auto bad = hn::Or(BadQuat(d, w, x, y, z, c), NonFinite(d, a, b, e));
        if (inverse) {  // the conjugate: exact
          x = hn::Neg(x);
          y = hn::Neg(y);
          z = hn::Neg(z);
        }
        // t = 2 (u x v); out = (v + w t) + u x t.
        const V t0 = hn::Mul(two, hn::Sub(hn::Mul(y, e), hn::Mul(z, b)));
        const V t1 = hn::Mul(two, hn::Sub(hn::Mul(z, a), hn::Mul(x, e)));
        const V t2 = hn::Mul(two, hn::Sub(hn::Mul(x, b), hn::Mul(y, a)));
        V o0 = hn::Add(hn::Add(a, hn::Mul(w, t0)), hn::Sub(hn::Mul(y, t2), hn::Mul(z, t1)));
        V o1 = hn::Add(hn::Add(b, hn::Mul(w, t1)), hn::Sub(hn::Mul(z, t0), hn::Mul(x, t2)));
        V o2 = hn::Add(hn::Add(e, hn::Mul(w, t2)), hn::Sub(hn::Mul(x, t1), hn::Mul(y, t0)));
        o0 = hn::IfThenElse(bad, nan, o0);
        o1 = hn::IfThenElse(bad, nan, o1);
        o2 = hn::IfThenElse(bad, nan, o2);
        hn::StoreInterleaved3(o0, o1, o2, d, dst);
        return static_cast<std::size_t>(hn::CountTrue(d, NonFinite(d, o0, o1, o2)));
      });
}

template <class T>
detail::KernelCount ApplyQuaternion(const T* q, bool q_one, const T* v, bool v_one, std::size_t n,
                                    bool xyzw, bool inverse, const detail::InputChecks<T>& c,
                                    T* out) {
  if (q_one)
    return v_one ? ApplyQuaternionT<T, true, true>(q, v, n, xyzw, inverse, c, out)
                 : ApplyQuaternionT<T, true, false>(q, v, n, xyzw, inverse, c, out);
  return v_one ? ApplyQuaternionT<T, false, true>(q, v, n, xyzw, inverse, c, out)
               : ApplyQuaternionT<T, false, false>(q, v, n, xyzw, inverse, c, out);
}

/// ApplyMatrix with the broadcast flags known at compile time: a broadcast operand's vectors and
/// its input check are then loop-invariant, hoisted out of the loop.
template <class T, bool kOne1, bool kOne2>
detail::KernelCount ApplyMatrixT(const T* m, const T* v, std::size_t n, bool inverse,
                                 const detail::InputChecks<T>& c, T* out) {
  const hn::ScalableTag<T> d;
  using V = hn::Vec<decltype(d)>;
  const V nan = hn::Set(d, std::numeric_limits<T>::quiet_NaN());
  const T* same_rate = kOne2 ? nullptr : v;  // the matrices advance 3 times as fast
  return StreamStaggered<3>(
      d, same_rate, n, out, [&](std::size_t i, T* dst) GIMBAL_BATCH_LAMBDA_INLINE {
        V R[9], a, b, e;
        LoadMatricesAt(d, m, kOne1, i, R);
        LoadVectorsAt(d, v, kOne2, i, a, b, e);
        const auto bad = hn::Or(BadMatrix(d, R, c), NonFinite(d, a, b, e));
        V o[3];
        for (int r = 0; r < 3; ++r) {
          // Row r of R, or of R^T (column r of R).
          const V m0 = inverse ? R[r] : R[3 * r], m1 = inverse ? R[3 + r] : R[3 * r + 1],
                  m2 = inverse ? R[6 + r] : R[3 * r + 2];
          o[r] = hn::IfThenElse(bad, nan,
                                hn::Add(hn::Add(hn::Mul(m0, a), hn::Mul(m1, b)), hn::Mul(m2, e)));
        }
        hn::StoreInterleaved3(o[0], o[1], o[2], d, dst);
        return static_cast<std::size_t>(hn::CountTrue(d, NonFinite(d, o[0], o[1], o[2])));
      });
}

template <class T>
detail::KernelCount ApplyMatrix(const T* m, bool m_one, const T* v, bool v_one, std::size_t n,
                                bool inverse, const detail::InputChecks<T>& c, T* out) {
  if (m_one)
    return v_one ? ApplyMatrixT<T, true, true>(m, v, n, inverse, c, out)
                 : ApplyMatrixT<T, true, false>(m, v, n, inverse, c, out);
  return v_one ? ApplyMatrixT<T, false, true>(m, v, n, inverse, c, out)
               : ApplyMatrixT<T, false, false>(m, v, n, inverse, c, out);
}

/// How far ahead of its round each of ConjugateRounds' two streams prefetches its input.
/// Measured with 10^6 double quaternions, AVX2 (EPYC VM), over in/out offsets 0-4080 bytes:
/// 2.2-2.8 ms with two streams and this prefetch, 2.7-3.0 with two streams alone, 3.3-3.6 for
/// the one-stream staggered loop, 3.3-4.0 for memcpy (docs/batch.md, "The conjugate on two
/// streams").
inline constexpr std::size_t kConjugatePrefetchBytes = 3072;

/// The conjugates (w's sign kept) of n quaternions, or with `conjugate` false their copies,
/// without an input check but the finite one: the sign bits of x, y, z flipped where they lie
/// in the interleaved layout (no shuffle), N quaternions (4 vectors of D) a round, the rounds on
/// two streams with a prefetch each (InTwoStreams). kStream: non-temporal stores, which need
/// `out` aligned to a vector of D. A round with a non-finite number goes quaternion by
/// quaternion through the scalar reference (NaN out, counted) before anything of it is stored,
/// so in place works too.
template <bool kStream, class D, class T = hn::TFromD<D>>
HWY_INLINE detail::KernelCount ConjugateRounds(D d, const T* q, std::size_t n, bool xyzw,
                                               bool conjugate, const detail::InputChecks<T>& c,
                                               T* out) {
  using V = hn::Vec<D>;
  const std::size_t N = hn::Lanes(d);
  // Lane j of vector k of a round holds number kN + j of its quaternions: component
  // (kN + j) mod 4, negated unless it is w (index 3 in x, y, z, w, else 0).
  const std::size_t w_at = xyzw ? 3 : 0;
  HWY_ALIGN T signs[4 * hn::MaxLanes(D())];
  for (std::size_t k = 0; k < 4 * N; ++k) signs[k] = conjugate && k % 4 != w_at ? -T(0) : T(0);
  const V s0 = hn::Load(d, signs), s1 = hn::Load(d, signs + N), s2 = hn::Load(d, signs + 2 * N),
          s3 = hn::Load(d, signs + 3 * N);
  std::size_t nonfinite = 0;
  const std::size_t end = InTwoStreams(n, N, [&](std::size_t i) GIMBAL_BATCH_LAMBDA_INLINE {
    const T* p = q + 4 * i;
    T* o = out + 4 * i;
    PrefetchAt(p, kConjugatePrefetchBytes, 4 * N * sizeof(T));
    const V a = hn::LoadU(d, p), b = hn::LoadU(d, p + N), e = hn::LoadU(d, p + 2 * N),
            f = hn::LoadU(d, p + 3 * N);
    // v - v is NaN exactly where v is NaN or infinite.
    const V z =
        hn::Add(hn::Add(hn::Sub(a, a), hn::Sub(b, b)), hn::Add(hn::Sub(e, e), hn::Sub(f, f)));
    if (HWY_UNLIKELY(!hn::AllFalse(d, hn::IsNaN(z)))) {
      for (std::size_t k = 0; k < N; ++k)
        nonfinite += conjugate ? detail::conjugate_quaternion_one(p + 4 * k, xyzw, c, o + 4 * k)
                               : detail::copy_quaternion_one(p + 4 * k, c, o + 4 * k);
      return;
    }
    if constexpr (kStream) {
      hn::Stream(hn::Xor(a, s0), d, o);
      hn::Stream(hn::Xor(b, s1), d, o + N);
      hn::Stream(hn::Xor(e, s2), d, o + 2 * N);
      hn::Stream(hn::Xor(f, s3), d, o + 3 * N);
    } else {
      hn::StoreU(hn::Xor(a, s0), d, o);
      hn::StoreU(hn::Xor(b, s1), d, o + N);
      hn::StoreU(hn::Xor(e, s2), d, o + 2 * N);
      hn::StoreU(hn::Xor(f, s3), d, o + 3 * N);
    }
  });
  if constexpr (kStream) hwy::FlushStream();
  return {end, nonfinite};
}

/// The conjugates with w's sign kept and only the finite check: ConjugateRounds with
/// non-temporal stores from kStreamingBytes of output (it will not be read again soon; a plain
/// store first reads each line, a third stream), in full vectors where `out` is aligned to one,
/// else in 16-byte vectors (a quaternion is 16 or 32 bytes: every one of a 16-byte aligned
/// array is aligned to them; NumPy's large arrays start 16 bytes into a page).
template <class T>
detail::KernelCount ConjugateQuaternions(const T* q, std::size_t n, bool xyzw, bool conjugate,
                                         const detail::InputChecks<T>& c, T* out) {
  const hn::ScalableTag<T> d;
  const auto o = reinterpret_cast<std::uintptr_t>(out);
  if (n * 4 * sizeof(T) < kStreamingBytes || o % 16 != 0)
    return ConjugateRounds<false>(d, q, n, xyzw, conjugate, c, out);
  if (o % (hn::Lanes(d) * sizeof(T)) == 0)
    return ConjugateRounds<true>(d, q, n, xyzw, conjugate, c, out);
  return ConjugateRounds<true>(hn::Full128<T>(), q, n, xyzw, conjugate, c, out);
}

/// Copies of n quaternions (the finite check only; unit_tolerance is not read), at the speed
/// of ConjugateQuaternions.
template <class T>
detail::KernelCount CopyQuaternion(const T* q, std::size_t n, const detail::InputChecks<T>& c,
                                   T* out) {
  return ConjugateQuaternions(q, n, true, false, c, out);
}

template <class T>
detail::KernelCount InverseQuaternion(const T* q, std::size_t n, bool xyzw, bool canonical,
                                      const detail::InputChecks<T>& c, T* out) {
  if (!canonical && !c.unit) return ConjugateQuaternions(q, n, xyzw, true, c, out);
  const hn::ScalableTag<T> d;
  using V = hn::Vec<decltype(d)>;
  const V nan = hn::Set(d, std::numeric_limits<T>::quiet_NaN());
  return StreamStaggered<4>(d, q, n, out, [&](std::size_t i, T* dst) GIMBAL_BATCH_LAMBDA_INLINE {
    V w, x, y, z;
    LoadQuats(d, q + 4 * i, xyzw, w, x, y, z);
    const auto bad = BadQuat(d, w, x, y, z, c);
    x = hn::Neg(x);
    y = hn::Neg(y);
    z = hn::Neg(z);
    if (canonical) Canonicalize(d, w, x, y, z);
    w = hn::IfThenElse(bad, nan, w);
    x = hn::IfThenElse(bad, nan, x);
    y = hn::IfThenElse(bad, nan, y);
    z = hn::IfThenElse(bad, nan, z);
    StoreQuats(d, w, x, y, z, xyzw, dst);
    return static_cast<std::size_t>(hn::CountTrue(d, bad));  // finite in, finite out
  });
}

template <class T>
detail::KernelCount InverseMatrix(const T* m, std::size_t n, const detail::InputChecks<T>& c,
                                  T* out) {
  const hn::ScalableTag<T> d;
  using V = hn::Vec<decltype(d)>;
  const V nan = hn::Set(d, std::numeric_limits<T>::quiet_NaN());
  return StreamStaggered<9>(d, m, n, out, [&](std::size_t i, T* dst) GIMBAL_BATCH_LAMBDA_INLINE {
    V R[9];
    LoadMatrices(d, m + 9 * i, R);
    const auto bad = BadMatrix(d, R, c);
    V t[9];
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) t[3 * r + k] = hn::IfThenElse(bad, nan, R[3 * k + r]);
    StoreMatrices(d, t, dst);
    return static_cast<std::size_t>(hn::CountTrue(d, bad));
  });
}

/// ComposeQuaternion with the broadcast flags known at compile time: a broadcast operand's vectors
/// and its input check are then loop-invariant, hoisted out of the loop.
template <class T, bool kOne1, bool kOne2>
detail::KernelCount ComposeQuaternionT(const T* a, const T* b, std::size_t n, bool xyzw,
                                       const detail::InputChecks<T>& c, T* out) {
  const hn::ScalableTag<T> d;
  using V = hn::Vec<decltype(d)>;
  const V nan = hn::Set(d, std::numeric_limits<T>::quiet_NaN());
  // With one operand broadcast, the other advances as fast as the output. (With both streams,
  // staggering for one of them does nothing for the other.)
  const T* same_rate = kOne1 == kOne2 ? nullptr : (kOne1 ? b : a);
  return StreamStaggered<4>(
      d, same_rate, n, out, [&](std::size_t i, T* dst) GIMBAL_BATCH_LAMBDA_INLINE {
        V aw, ax, ay, az, bw, bx, by, bz;
        LoadQuatsAt(d, a, kOne1, i, xyzw, aw, ax, ay, az);
        LoadQuatsAt(d, b, kOne2, i, xyzw, bw, bx, by, bz);
        const auto bad = hn::Or(BadQuat(d, aw, ax, ay, az, c), BadQuat(d, bw, bx, by, bz, c));
        V w, x, y, z;
        HamiltonProduct(aw, ax, ay, az, bw, bx, by, bz, w, x, y, z);
        Canonicalize(d, w, x, y, z);
        w = hn::IfThenElse(bad, nan, w);
        x = hn::IfThenElse(bad, nan, x);
        y = hn::IfThenElse(bad, nan, y);
        z = hn::IfThenElse(bad, nan, z);
        StoreQuats(d, w, x, y, z, xyzw, dst);
        return static_cast<std::size_t>(hn::CountTrue(d, NonFinite(d, w, x, y, z)));
      });
}

template <class T>
detail::KernelCount ComposeQuaternion(const T* a, bool a_one, const T* b, bool b_one, std::size_t n,
                                      bool xyzw, const detail::InputChecks<T>& c, T* out) {
  if (a_one)
    return b_one ? ComposeQuaternionT<T, true, true>(a, b, n, xyzw, c, out)
                 : ComposeQuaternionT<T, true, false>(a, b, n, xyzw, c, out);
  return b_one ? ComposeQuaternionT<T, false, true>(a, b, n, xyzw, c, out)
               : ComposeQuaternionT<T, false, false>(a, b, n, xyzw, c, out);
}

/// ComposeMatrix with the broadcast flags known at compile time: a broadcast operand's vectors and
/// its input check are then loop-invariant, hoisted out of the loop.
template <class T, bool kOne1, bool kOne2>
detail::KernelCount ComposeMatrixT(const T* a, const T* b, std::size_t n,
                                   const detail::InputChecks<T>& c, T* out) {
  const hn::ScalableTag<T> d;
  using V = hn::Vec<decltype(d)>;
  const V nan = hn::Set(d, std::numeric_limits<T>::quiet_NaN());
  const T* same_rate = kOne1 == kOne2 ? nullptr : (kOne1 ? b : a);  // as ComposeQuaternionT
  return StreamStaggered<9>(
      d, same_rate, n, out, [&](std::size_t i, T* dst) GIMBAL_BATCH_LAMBDA_INLINE {
        V A[9], B[9];
        LoadMatricesAt(d, a, kOne1, i, A);
        LoadMatricesAt(d, b, kOne2, i, B);
        const auto bad = hn::Or(BadMatrix(d, A, c), BadMatrix(d, B, c));
        V C[9];
        for (int r = 0; r < 3; ++r)
          for (int k = 0; k < 3; ++k)
            C[3 * r + k] = hn::IfThenElse(
                bad, nan,
                hn::Add(hn::Add(hn::Mul(A[3 * r], B[k]), hn::Mul(A[3 * r + 1], B[3 + k])),
                        hn::Mul(A[3 * r + 2], B[6 + k])));
        StoreMatrices(d, C, dst);
        return static_cast<std::size_t>(hn::CountTrue(d, NonFinite(d, C)));
      });
}

template <class T>
detail::KernelCount ComposeMatrix(const T* a, bool a_one, const T* b, bool b_one, std::size_t n,
                                  const detail::InputChecks<T>& c, T* out) {
  if (a_one)
    return b_one ? ComposeMatrixT<T, true, true>(a, b, n, c, out)
                 : ComposeMatrixT<T, true, false>(a, b, n, c, out);
  return b_one ? ComposeMatrixT<T, false, true>(a, b, n, c, out)
               : ComposeMatrixT<T, false, false>(a, b, n, c, out);
}

/// Which operand of the geodesic distance is a broadcast identity (w = +-1, x = y = z = 0
/// exactly): none, a or b.
enum class GeodesicIdentity { kNone, kA, kB };

/// GeodesicQuaternion with the broadcast flags known at compile time: a broadcast operand's vectors
/// and its input check are then loop-invariant, hoisted out of the loop. With kId, the operand it
/// names is the broadcast identity (+-1): a^* b is then +-b (or +-a^*) exactly, since every other
/// term of the Hamilton product is a product with 0 and the remaining one a product with +-1, so
/// the product is skipped and the lanes get the values of the general path bit for bit (up to the
/// sign of zero components, which the squares and |w| below ignore).
template <class T, bool kOne1, bool kOne2, GeodesicIdentity kId>
detail::KernelCount GeodesicQuaternionT(const T* a, const T* b, std::size_t n, bool xyzw,
                                        const detail::InputChecks<T>& c, T* out) {
  const hn::ScalableTag<T> d;
  using D = decltype(d);
  using V = hn::Vec<D>;
  using M = hn::Mask<D>;
  const std::size_t N = hn::Lanes(d);
  const V two = hn::Set(d, T(2)), nan = hn::Set(d, std::numeric_limits<T>::quiet_NaN());
  // Block i's atan2 arguments (|v|, |w|) of a^* b and its refused lanes; false when a lane's
  // norm needs the scalar's rescaling (PlainNorm3), which then takes the block lane by lane.
  const auto prepare = [&](std::size_t i, V& nrm, V& aw, M& bad) GIMBAL_BATCH_LAMBDA_INLINE {
    V w, x, y, z;
    if constexpr (kId != GeodesicIdentity::kNone) {
      // a^* b = +-b (kA) or +-a^* (kB): the conjugate's signs, like the overall sign, do not
      // reach |v| or |w|. The identity itself passes every input check.
      if constexpr (kId == GeodesicIdentity::kA)
        LoadQuatsAt(d, b, kOne2, i, xyzw, w, x, y, z);
      else
        LoadQuatsAt(d, a, kOne1, i, xyzw, w, x, y, z);
      bad = BadQuat(d, w, x, y, z, c);
      if (HWY_UNLIKELY(!hn::AllFalse(d, bad))) {  // identities there; NaN out below
        w = hn::IfThenElse(bad, hn::Set(d, T(1)), w);
        x = hn::IfThenZeroElse(bad, x);
        y = hn::IfThenZeroElse(bad, y);
        z = hn::IfThenZeroElse(bad, z);
      }
    } else {
      V bw, bx, by, bz;
      LoadQuatsAt(d, a, kOne1, i, xyzw, aw, x, y, z);
      LoadQuatsAt(d, b, kOne2, i, xyzw, bw, bx, by, bz);
      bad = hn::Or(BadQuat(d, aw, x, y, z, c), BadQuat(d, bw, bx, by, bz, c));
      if (HWY_UNLIKELY(!hn::AllFalse(d, bad))) {  // identities there; NaN out below
        const V zero = hn::Zero(d), one = hn::Set(d, T(1));
        aw = hn::IfThenElse(bad, one, aw);
        bw = hn::IfThenElse(bad, one, bw);
        x = hn::IfThenElse(bad, zero, x);
        y = hn::IfThenElse(bad, zero, y);
        z = hn::IfThenElse(bad, zero, z);
        bx = hn::IfThenElse(bad, zero, bx);
        by = hn::IfThenElse(bad, zero, by);
        bz = hn::IfThenElse(bad, zero, bz);
      }
      // a.conjugate() * b.
      const V ax = x, ay = y, az = z;
      HamiltonProduct(aw, hn::Neg(ax), hn::Neg(ay), hn::Neg(az), bw, bx, by, bz, w, x, y, z);
    }
    // scaled_norm's ((0 + x x) + y y) + z z = (x x + y y) + z z.
    const V ss = hn::Add(hn::Add(hn::Mul(x, x), hn::Mul(y, y)), hn::Mul(z, z));
    nrm = hn::Sqrt(ss);
    aw = hn::Abs(w);
    return hn::AllTrue(d, PlainNorm3(d, x, y, z, ss, nrm));
  };
  const auto lane_by_lane = [&](std::size_t i, T* dst) {
    std::size_t count = 0;
    for (std::size_t j = 0; j < N; ++j)
      count += detail::geodesic_quaternion_one(a + (kOne1 ? 0 : 4 * (i + j)),
                                               b + (kOne2 ? 0 : 4 * (i + j)), xyzw, c, dst + j);
    return count;
  };
  const auto block = [&](std::size_t i, T* dst) GIMBAL_BATCH_LAMBDA_INLINE {
    V nrm, aw;
    M bad;
    if (HWY_UNLIKELY(!prepare(i, nrm, aw, bad))) return lane_by_lane(i, dst);
    hn::StoreU(hn::IfThenElse(bad, nan, hn::Mul(two, Atan2(d, nrm, aw))), d, dst);
    return static_cast<std::size_t>(hn::CountTrue(d, bad));
  };
  // kU blocks per step, their atan2 side by side: one atan2's dependency chain (division,
  // Horner's rule) alone leaves the FMA units idle most of the time. Every lane gets the value
  // `block` gives it (Atan2's path never changes a lane's result).
  constexpr std::size_t kU = 4;
  const auto wide = [&](std::size_t i, T* dst) GIMBAL_BATCH_LAMBDA_INLINE {
    V nrm[kU], aw[kU], res[kU];
    M bad[kU];
    bool plain = true;
    for (std::size_t u = 0; u < kU; ++u) plain &= prepare(i + u * N, nrm[u], aw[u], bad[u]);
    if (HWY_UNLIKELY(!plain)) {
      std::size_t count = 0;
      for (std::size_t u = 0; u < kU; ++u) count += block(i + u * N, dst + u * N);
      return count;
    }
    Atan2(d, nrm, aw, res);
    std::size_t count = 0;
    for (std::size_t u = 0; u < kU; ++u) {
      hn::StoreU(hn::IfThenElse(bad[u], nan, hn::Mul(two, res[u])), d, dst + u * N);
      count += static_cast<std::size_t>(hn::CountTrue(d, bad[u]));
    }
    return count;
  };
  return StreamBlocks<1, kU>(d, n, out, block, wide);
}

/// Whether the quaternion at p is +-1 (w = +-1, x = y = z = 0, exactly).
template <class T>
bool IsIdentityQuat(const T* p, bool xyzw) {
  const T w = p[xyzw ? 3 : 0];
  return (w == T(1) || w == T(-1)) && p[xyzw ? 0 : 1] == T(0) && p[xyzw ? 1 : 2] == T(0) &&
         p[xyzw ? 2 : 3] == T(0);
}

template <class T>
detail::KernelCount GeodesicQuaternion(const T* a, bool a_one, const T* b, bool b_one,
                                       std::size_t n, bool xyzw, const detail::InputChecks<T>& c,
                                       T* out) {
  using G = GeodesicIdentity;
  // A broadcast identity (Rotation.magnitude: the angle of 1^* q) skips the product.
  if (a_one && IsIdentityQuat(a, xyzw))
    return b_one ? GeodesicQuaternionT<T, true, true, G::kA>(a, b, n, xyzw, c, out)
                 : GeodesicQuaternionT<T, true, false, G::kA>(a, b, n, xyzw, c, out);
  if (b_one && IsIdentityQuat(b, xyzw))
    return a_one ? GeodesicQuaternionT<T, true, true, G::kB>(a, b, n, xyzw, c, out)
                 : GeodesicQuaternionT<T, false, true, G::kB>(a, b, n, xyzw, c, out);
  if (a_one)
    return b_one ? GeodesicQuaternionT<T, true, true, G::kNone>(a, b, n, xyzw, c, out)
                 : GeodesicQuaternionT<T, true, false, G::kNone>(a, b, n, xyzw, c, out);
  return b_one ? GeodesicQuaternionT<T, false, true, G::kNone>(a, b, n, xyzw, c, out)
               : GeodesicQuaternionT<T, false, false, G::kNone>(a, b, n, xyzw, c, out);
}

/// Adds the lane sums of `acc` (K vectors) to sums[0 .. K).
template <class D, class V, std::size_t K>
HWY_INLINE void AddLaneSums(D d, const V (&acc)[K], double* sums) {
  HWY_ALIGN double lanes[kMaxVectorBytes / sizeof(double)];
  for (std::size_t k = 0; k < K; ++k) {
    hn::Store(acc[k], d, lanes);
    double s = 0;
    for (std::size_t j = 0; j < hn::Lanes(d); ++j) s += lanes[j];
    sums[k] += s;
  }
}

/// One block of the quaternion mean: acc[0 .. 10) += lane sums of w q_a q_b (ww wx wy wz xx xy
/// xz yy yz zz), acc[10] += lane sums of w. Refused lanes add 0 and count.
detail::KernelCount QuaternionMoments(const double* q, const double* wt, std::size_t n, bool xyzw,
                                      const detail::InputChecks<double>& c, double* sums) {
  const hn::ScalableTag<double> d;
  using V = hn::Vec<decltype(d)>;
  const std::size_t N = hn::Lanes(d);
  const V zero = hn::Zero(d), one = hn::Set(d, 1.0);
  V acc[11];
  for (V& a : acc) a = zero;
  std::size_t i = 0, refused = 0;
  for (; i + N <= n; i += N) {
    V w, x, y, z;
    LoadQuats(d, q + 4 * i, xyzw, w, x, y, z);
    V k = wt ? hn::LoadU(d, wt + i) : one;
    auto bad = BadQuat(d, w, x, y, z, c);
    if (wt) bad = hn::Or(bad, hn::Not(hn::And(hn::IsFinite(k), hn::Ge(k, zero))));
    if (HWY_UNLIKELY(!hn::AllFalse(d, bad))) {
      // Refused lanes count and add nothing: their inputs become zeros (no NaN products).
      refused += hn::CountTrue(d, bad);
      w = hn::IfThenZeroElse(bad, w);
      x = hn::IfThenZeroElse(bad, x);
      y = hn::IfThenZeroElse(bad, y);
      z = hn::IfThenZeroElse(bad, z);
      k = hn::IfThenZeroElse(bad, k);
    }
    const V kw = wt ? hn::Mul(k, w) : w, kx = wt ? hn::Mul(k, x) : x;
    const V ky = wt ? hn::Mul(k, y) : y, kz = wt ? hn::Mul(k, z) : z;
    acc[0] = hn::MulAdd(kw, w, acc[0]);
    acc[1] = hn::MulAdd(kw, x, acc[1]);
    acc[2] = hn::MulAdd(kw, y, acc[2]);
    acc[3] = hn::MulAdd(kw, z, acc[3]);
    acc[4] = hn::MulAdd(kx, x, acc[4]);
    acc[5] = hn::MulAdd(kx, y, acc[5]);
    acc[6] = hn::MulAdd(kx, z, acc[6]);
    acc[7] = hn::MulAdd(ky, y, acc[7]);
    acc[8] = hn::MulAdd(ky, z, acc[8]);
    acc[9] = hn::MulAdd(kz, z, acc[9]);
    acc[10] = hn::Add(acc[10], k);
  }
  AddLaneSums(d, acc, sums);
  return {i, refused};
}

/// One block of the matrix mean: acc[0 .. 9) += lane sums of w R, acc[9] += lane sums of w.
detail::KernelCount MatrixSums(const double* m, const double* wt, std::size_t n,
                               const detail::InputChecks<double>& c, double* sums) {
  const hn::ScalableTag<double> d;
  using V = hn::Vec<decltype(d)>;
  const std::size_t N = hn::Lanes(d);
  const V zero = hn::Zero(d), one = hn::Set(d, 1.0);
  V acc[10];
  for (V& a : acc) a = zero;
  std::size_t i = 0, refused = 0;
  for (; i + N <= n; i += N) {
    V R[9];
    LoadMatrices(d, m + 9 * i, R);
    V k = wt ? hn::LoadU(d, wt + i) : one;
    auto bad = BadMatrix(d, R, c);
    if (wt) bad = hn::Or(bad, hn::Not(hn::And(hn::IsFinite(k), hn::Ge(k, zero))));
    if (HWY_UNLIKELY(!hn::AllFalse(d, bad))) {  // refused lanes: zeros, counted
      refused += hn::CountTrue(d, bad);
      for (V& e : R) e = hn::IfThenZeroElse(bad, e);
      k = hn::IfThenZeroElse(bad, k);
    }
    for (int e = 0; e < 9; ++e) acc[e] = wt ? hn::MulAdd(k, R[e], acc[e]) : hn::Add(acc[e], R[e]);
    acc[9] = hn::Add(acc[9], k);
  }
  AddLaneSums(d, acc, sums);
  return {i, refused};
}

void FillRotationOps(detail::KernelTable& t) {
  t.d.apply_quaternion = &ApplyQuaternion<double>;
  t.f.apply_quaternion = &ApplyQuaternion<float>;
  t.d.apply_matrix = &ApplyMatrix<double>;
  t.f.apply_matrix = &ApplyMatrix<float>;
  t.d.inverse_quaternion = &InverseQuaternion<double>;
  t.f.inverse_quaternion = &InverseQuaternion<float>;
  t.d.copy_quaternion = &CopyQuaternion<double>;
  t.f.copy_quaternion = &CopyQuaternion<float>;
  t.d.inverse_matrix = &InverseMatrix<double>;
  t.f.inverse_matrix = &InverseMatrix<float>;
  t.d.compose_quaternion = &ComposeQuaternion<double>;
  t.f.compose_quaternion = &ComposeQuaternion<float>;
  t.d.compose_matrix = &ComposeMatrix<double>;
  t.f.compose_matrix = &ComposeMatrix<float>;
  t.d.geodesic_quaternion = &GeodesicQuaternion<double>;
  t.f.geodesic_quaternion = &GeodesicQuaternion<float>;
  t.quaternion_moments = &QuaternionMoments;
  t.matrix_sums = &MatrixSums;
}

#else
void FillRotationOps(detail::KernelTable&) {}
#endif  // GIMBAL_BATCH_SIMD

}  // namespace gimbal::batch::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include "fill_table.hpp"
GIMBAL_BATCH_DEFINE_FILL(fill_rotation_ops_kernels, FillRotationOps)
#endif

// Vector atan2(y, x) for the batch kernels, within 1 ulp of the correctly rounded result over
// the whole input range (tests/batch/test_atan2.cpp checks it against MPFR on every
// target), at 1.5x (double) to 2x (float) the speed of SLEEF's 1-ulp atan2, which evaluates
// its polynomial in double-double arithmetic (docs/benchmarks.md). Here only the places where
// the working type loses the last bit carry a second word:
//
//   1. The ratio. t = n * (1/d) with n = min(|x|, |y|), d = max(|x|, |y|); its exact remainder
//      r = n - t d (one FMA) gives t_lo = r / d ~ r * (1/d), so that t + t_lo is n / d to about
//      twice the working precision. atan(t + t_lo) = atan(t) + t_lo / (1 + t^2) + O(t_lo^2),
//      and 1 / (1 + t^2) is needed only to a few bits there (a cubic, 1.3e-3).
//   2. The quadrant. atan2 = +-(C + s atan(t)) with C in {0, pi/2, pi} and s = +-1; C + s t is
//      summed error-free (Fast2Sum: |C| >= |t| whenever C != 0), C's low word and the small
//      part of atan(t) go into the correction, and the result is rounded once.
//
// atan(t) = t + t u P(u), u = t^2, t in [0, 1]: P is the minimax polynomial (Sollya 8.0,
// fpminimax with working-type coefficients, absolute error of u P(u) against
// atan(sqrt(u))/sqrt(u) - 1 on [0, 1]: 4.1e-18 double with 20 terms, 2.3e-9 float with 9). The
// error budget, in ulps of the result: the final rounding 0.5, the polynomial 0.05, the
// roundings inside t u P(u) about 0.2-0.4 (it is at most 0.22 t; t^3 itself is made
// error-free), the t_lo term under 0.01. Measured against MPFR: at most 0.94 ulp from the exact
// value with FMA, 1.06 on SSE4 (Horner without fusing); below 1.5 is what guarantees 1 ulp from
// the correctly rounded value (which is within 0.5 of the exact one).
// The reference for the quadrant rules and the special values is IEEE 754-2019 9.2.1 / C11
// F.10.1.4 (what glibc's atan2 does): atan2(+-0, +0) = +-0, atan2(+-0, -0) = +-pi,
// atan2(+-inf, +-inf) = +-pi/4 or +-3pi/4, NaN in -> NaN out.
//
// Included once per Highway target (foreach_target.h), hence the toggle guard.

#if defined(GIMBAL_BATCH_ATAN2_INL_HPP_) == defined(HWY_TARGET_TOGGLE)
#ifdef GIMBAL_BATCH_ATAN2_INL_HPP_
#undef GIMBAL_BATCH_ATAN2_INL_HPP_
#else
#define GIMBAL_BATCH_ATAN2_INL_HPP_
#endif

#include <cstddef>
#include <limits>

#include "hwy/highway.h"

HWY_BEFORE_NAMESPACE();
namespace gimbal::batch::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

#undef GIMBAL_BATCH_HAVE_FMA
#if HWY_TARGET == HWY_SSE4 || HWY_TARGET == HWY_SSSE3 || HWY_TARGET == HWY_EMU128 || \
    HWY_TARGET == HWY_SCALAR
#define GIMBAL_BATCH_HAVE_FMA 0
#else
#define GIMBAL_BATCH_HAVE_FMA 1
#endif

/// Horner's rule for c[Off] + c[Off+1] x + ... + c[Off+K-1] x^(K-1), unrolled at compile time
/// (as a loop, GCC kept it rolled, one FMA per iteration). Estrin's scheme measured no faster
/// inside the kernels (which have three independent atan2 to overlap) and rounds worse.
template <std::size_t K, std::size_t Off, class D, class V, class T>
HWY_INLINE V Horner(D d, V x, const T* c) {
  if constexpr (K == 1) {
    return hn::Set(d, c[Off]);
  } else {
    return hn::MulAdd(Horner<K - 1, Off + 1>(d, x, c), x, hn::Set(d, c[Off]));
  }
}

/// The same Horner steps on M polynomials side by side: p[k] = p[k] x[k] + c[J], then
/// c[J-1], ..., c[0], unrolled at compile time (as nested loops GCC kept the outer one rolled,
/// a broadcast and a loop branch per step, and the polynomials' FMA chains, 4 cycles per
/// step, set the pace of the matrix -> Euler kernel).
template <int J, std::size_t M, class D, class V, class T>
HWY_INLINE void HornerSteps(D d, const V (&x)[M], const T* c, V (&p)[M]) {
  if constexpr (J >= 0) {
    const V cj = hn::Set(d, c[J]);
    for (std::size_t k = 0; k < M; ++k) p[k] = hn::MulAdd(p[k], x[k], cj);
    HornerSteps<J - 1>(d, x, c, p);
  }
}

template <class T>
struct Atan2Constants;

template <>
struct Atan2Constants<double> {
  // P(u), lowest degree first: atan(t) ~ t + t u P(t^2) on [0, 1] (Sollya fpminimax, D).
  static constexpr int kTerms = 20;
  static constexpr double kP[kTerms] = {
      -0.33333333333333092785011331216082908213138580322265625,
      0.1999999999995546173803262490764609538018703460693359375,
      -0.1428571428280347166417385551540064625442028045654296875,
      0.11111111013682160864046721826525754295289516448974609375,
      -9.090907119739623232224090543240890838205814361572265625e-2,
      7.6922811917622124777693670694134198129177093505859375e-2,
      -6.666415034168339526221558344332152046263217926025390625e-2,
      5.8805927533907280391201055635974626056849956512451171875e-2,
      -5.2538063715145126575389866729892673902213573455810546875e-2,
      4.7232959543220258413764867100326227955520153045654296875e-2,
      -4.2217241886543958873101445306019741110503673553466796875e-2,
      3.6693648553263714939820516747204237617552280426025390625e-2,
      -2.998574978133868029761543994027306325733661651611328125e-2,
      2.20853574065366375922536690268316306173801422119140625e-2,
      -1.399517221351714683919009729606841574423015117645263671875e-2,
      7.263484960514563458511272386886048479937016963958740234375e-3,
      -2.91940644342419432233359799511163146235048770904541015625e-3,
      8.43507288383732976855267082783029763959348201751708984375e-4,
      -1.5480197797038930634765108163009017516742460429668426513671875e-4,
      1.3489776008543469257229714675094811582312104292213916778564453125e-5};
  // 1 / (1 + u) on [0, 1], cubic, absolute error 1.3e-3 (Sollya fpminimax).
  static constexpr double kRcp[4] = {0.99873734152958359988616621194523759186267852783203125,
                                     -0.95079348884117498297285919761634431779384613037109375,
                                     0.6862915010329444509551422015647403895854949951171875,
                                     -0.235498012191769412471131772690569050610065460205078125};
  // pi/2 and pi as hi + lo (hi = pi rounded to double, lo = the rest rounded).
  static constexpr double kHalfPiHi = 0x1.921fb54442d18p0, kHalfPiLo = 0x1.1a62633145c07p-54;
  static constexpr double kPiHi = 0x1.921fb54442d18p1, kPiLo = 0x1.1a62633145c07p-53;
  // n < kTiny: the remainder n - t d (about 2^-53 n) would be subnormal and inexact, and 1/d
  // may overflow (d < 2^-1024): (n, d) are scaled by 2^600 first, exactly (n is below 2^-900,
  // so n 2^600 < 2^-300). d = 0 (both inputs zero) becomes kTiny, so that t = 0. d 2^600 is
  // clamped to kClamp (the largest finite number; 2^990 for Dekker's split): the clamp acts
  // only where n / d < 2^-1300, and then n 2^600 / kClamp < 2^-1300 too: both round to 0.
  static constexpr double kTiny = 0x1p-900, kScaleUp = 0x1p600;
  static constexpr double kClamp = GIMBAL_BATCH_HAVE_FMA ? 0x1.fffffffffffffp1023 : 0x1p990;
  // Dekker's product without FMA (SSE4) splits d, which must stay below 2^996: d above kHuge
  // is scaled by 2^-600 (n may lose bits, or its remainder go subnormal, only where
  // n < 2^-369, i.e. n / d < 2^-1269, which rounds to 0).
  static constexpr double kHuge = 0x1p900, kScaleDown = 0x1p-600;
  static constexpr double kSplit = 134217729.0;  // 2^27 + 1
};

template <>
struct Atan2Constants<float> {
  static constexpr int kTerms = 9;
  static constexpr float kP[kTerms] = {-0.33333301544189453125f,
                                       0.1999863088130950927734375f,
                                       -0.142651736736297607421875f,
                                       0.109572328627109527587890625f,
                                       -8.4185130894184112548828125e-2f,
                                       5.821897089481353759765625e-2f,
                                       -3.1440563499927520751953125e-2f,
                                       1.105643808841705322265625e-2f,
                                       -1.825438695959746837615966796875e-3f};
  static constexpr float kRcp[4] = {0.998737335205078125f, -0.950793445110321044921875f,
                                    0.6862914562225341796875f, -0.235498011112213134765625f};
  static constexpr float kHalfPiHi = 0x1.921fb6p0f, kHalfPiLo = -0x1.777a5cp-25f;
  static constexpr float kPiHi = 0x1.921fb6p1f, kPiLo = -0x1.777a5cp-24f;
  static constexpr float kTiny = 0x1p-100f, kScaleUp = 0x1p60f;
  static constexpr float kClamp = GIMBAL_BATCH_HAVE_FMA ? 0x1.fffffep127f : 0x1p115f;
  static constexpr float kHuge = 0x1p100f, kScaleDown = 0x1p-60f;
  static constexpr float kSplit = 4097.0f;  // 2^12 + 1
};

/// a b - p exactly, where p = a b rounded (an error-free product): one FMA, or Dekker's
/// two-product on targets without FMA (a and b below 2^996 double, 2^116 float: the split
/// must not overflow; the callers keep them there).
template <class D, class V>
HWY_INLINE V ProductError(D d, V a, V b, V p) {
#if GIMBAL_BATCH_HAVE_FMA
  (void)d;
  return hn::MulSub(a, b, p);
#else
  using T = hn::TFromD<D>;
  const V split = hn::Set(d, Atan2Constants<T>::kSplit);
  const V ca = hn::Mul(a, split), cb = hn::Mul(b, split);
  const V ah = hn::Sub(ca, hn::Sub(ca, a)), al = hn::Sub(a, ah);
  const V bh = hn::Sub(cb, hn::Sub(cb, b)), bl = hn::Sub(b, bh);
  return hn::Add(hn::Add(hn::Add(hn::Sub(hn::Mul(ah, bh), p), hn::Mul(ah, bl)), hn::Mul(al, bh)),
                 hn::Mul(al, bl));
#endif
}

/// Whether ReciprocalInRange below avoids the divider for lanes of type T on this target:
/// AVX-512 double only. There the divider takes 16 cycles per vector, and three atan2 and a
/// square root per block of matrices kept it busier than the FMA units (matrix -> ZYX on
/// L2-resident data: 113 -> 123 M rotations/s, Xeon VM). vdivps is cheaper per lane, and
/// float kernels and the quaternion kernel (two divisions per block) measured no faster with
/// the estimate; AVX2 has no double estimate.
template <class T>
inline constexpr bool kFastReciprocal = HWY_TARGET == HWY_AVX3 && sizeof(T) == 8;

/// 1 / x for kTiny <= x <= kHuge (Atan2Constants: both the estimate and the result normal),
/// within about 1 ulp of the correctly rounded value: where kFastReciprocal, the hardware
/// estimate (vrcp14pd, relative error below 2^-14) refined by two Newton steps
/// y' = y + y (1 - x y), each squaring the relative error (2^-28, then 2^-56 plus the
/// rounding); elsewhere a division. Its caller needs only a few ulps: it corrects the
/// quotient with its exact remainder (Atan2Core).
template <class D, class V>
HWY_INLINE V ReciprocalInRange(D d, V x) {
  using T = hn::TFromD<D>;
  const V one = hn::Set(d, T(1));
  if constexpr (kFastReciprocal<T>) {
#if HWY_TARGET == HWY_AVX3
    // The zero-masking form: GCC 12's plain one reads an undefined vector
    // (-Wmaybe-uninitialized).
    V y = x;
    y.raw = _mm512_maskz_rcp14_pd(0xFF, x.raw);
    for (int k = 0; k < 2; ++k) y = hn::MulAdd(y, hn::NegMulAdd(x, y, one), y);
    return y;
#endif
  }
  return hn::Div(one, x);
}

/// n - t d for t d within a few ulps of n: exact, or within a relative 2^-53 of itself
/// (all t_lo needs), provided it is a normal number (n >= kTiny sees to that).
template <class D, class V>
HWY_INLINE V RemainderOfQuotient(D d, V n, V t, V den) {
#if GIMBAL_BATCH_HAVE_FMA
  (void)d;
  return hn::NegMulAdd(t, den, n);
#else
  const V p = hn::Mul(t, den);
  return hn::Sub(hn::Sub(n, p), ProductError(d, t, den, p));  // n - p is exact (Sterbenz)
#endif
}

/// The core of Atan2 for ratios n / den in [0, 1] (n = min, den = max of |y|, |x|) that need
/// no special handling: den finite, and n >= kTiny or n == 0 < kTiny <= den. Returns atan2
/// without y's sign, in [0, pi]. Works on M independent vectors in lockstep, so that their
/// long dependency chains (division, Horner's rule) overlap: one vector's chain alone left the
/// matrix -> Euler kernel waiting on the polynomial's FMAs.
template <bool kDenInRange, std::size_t M, class D, class V>
HWY_INLINE void Atan2Core(D d, const V (&x)[M], const V (&n)[M], const V (&den)[M],
                          const hn::Mask<D> (&swap)[M], V (&out)[M]) {
  using T = hn::TFromD<D>;
  using K = Atan2Constants<T>;
  const hn::RebindToSigned<D> di;
  const V one = hn::Set(d, T(1));
  V t[M], t_lo[M], u[M], t3[M], t3_lo[M], p[M], rcp[M];
  for (std::size_t k = 0; k < M; ++k) {
    // t + t_lo = n / den, t in [0, 1].
    // 1/den within a few ulps is enough: t_lo below takes up t's error (see ReciprocalInRange).
    V inv = ReciprocalInRange(d, den[k]);
    if constexpr (!kDenInRange && kFastReciprocal<T>)
      inv = hn::IfThenElse(hn::Le(den[k], hn::Set(d, K::kHuge)), inv, hn::Div(one, den[k]));
    t[k] = hn::Mul(n[k], inv);
    t_lo[k] = hn::Mul(RemainderOfQuotient(d, n[k], t[k], den[k]), inv);
  }
  for (std::size_t k = 0; k < M; ++k) {
    // t^3 = t3 + t3_lo to about the working precision squared: its rounding, times P ~ -1/3,
    // would otherwise cost up to 0.45 ulp.
    u[k] = hn::Mul(t[k], t[k]);
    t3[k] = hn::Mul(t[k], u[k]);
    t3_lo[k] =
        hn::MulAdd(t[k], ProductError(d, t[k], t[k], u[k]), ProductError(d, t[k], u[k], t3[k]));
    p[k] = hn::Set(d, K::kP[K::kTerms - 1]);
    rcp[k] = hn::Set(d, K::kRcp[3]);
  }
  // Horner's rule, the M polynomials side by side.
  HornerSteps<K::kTerms - 2>(d, u, K::kP, p);
  HornerSteps<2>(d, u, K::kRcp, rcp);
  const V sign_bit = hn::SignBit(d);
  for (std::size_t k = 0; k < M; ++k) {
    // atan(t + t_lo) - t.
    const V lo = hn::MulAdd(t3[k], p[k], hn::MulAdd(t3_lo[k], p[k], hn::Mul(t_lo[k], rcp[k])));
    // Quadrant: C = pi/2 where swapped, else pi where x is negative (sign bit: -0 counts),
    // else 0; s = -1 where exactly one of "swapped" and "x negative" holds.
    const auto x_neg = hn::RebindMask(d, hn::Lt(hn::BitCast(di, x[k]), hn::Zero(di)));
    const V s_bits = hn::Xor(hn::And(x[k], sign_bit), hn::IfThenElseZero(swap[k], sign_bit));
    const V c_hi = hn::IfThenElse(swap[k], hn::Set(d, K::kHalfPiHi),
                                  hn::IfThenElseZero(x_neg, hn::Set(d, K::kPiHi)));
    const V c_lo = hn::IfThenElse(swap[k], hn::Set(d, K::kHalfPiLo),
                                  hn::IfThenElseZero(x_neg, hn::Set(d, K::kPiLo)));
    const V st = hn::Xor(t[k], s_bits), slo = hn::Xor(lo, s_bits);
    const V sum = hn::Add(c_hi, st);
    const V sum_err = hn::Sub(st, hn::Sub(sum, c_hi));  // Fast2Sum: c_hi + st = sum + sum_err
    out[k] = hn::Add(sum, hn::Add(sum_err, hn::Add(c_lo, slo)));
  }
}

/// atan2(y[k], x[k]) per lane for k < M, radians in [-pi, pi], within 1 ulp of the correctly
/// rounded value for every input (special values as C11 F.10.1.4). When every lane of the M
/// vectors is ordinary (the case Atan2Core takes, which is every rotation matrix's), they skip
/// the special-value handling and run in lockstep.
template <std::size_t M, class D, class V>
HWY_INLINE void Atan2(D d, const V (&y)[M], const V (&x)[M], V (&out)[M]) {
  using T = hn::TFromD<D>;
  using K = Atan2Constants<T>;
  const V one = hn::Set(d, T(1)), tiny = hn::Set(d, K::kTiny);
  const V inf = hn::Set(d, std::numeric_limits<T>::infinity());
  // Ordinary: no NaN or Inf (the sum of every |x| and |y| compares false then; a finite sum
  // that overflows only takes the slower path), den below kHuge where ReciprocalInRange or
  // Dekker's product needs it, and n >= kTiny, or n == 0 with den >= kTiny, i.e.
  // (n == 0 ? den : n) >= kTiny, tested once on the least of those over the M vectors. (Min and Max
  // do not propagate a NaN in y on every target: the sum does.) Every lane that passes would get
  // the same result from the slower path, so a lane's result does not depend on its neighbours.
  const V limit = (GIMBAL_BATCH_HAVE_FMA && !kFastReciprocal<T>) ? inf : hn::Set(d, K::kHuge);
  V ax[M], ay[M], n[M], den[M], sign_y[M];
  hn::Mask<D> swap[M];
  V sum = hn::Zero(d), least = inf;
  for (std::size_t k = 0; k < M; ++k) {
    ay[k] = hn::Abs(y[k]);
    ax[k] = hn::Abs(x[k]);
    swap[k] = hn::Gt(ay[k], ax[k]);  // |y| > |x|: the angle is pi/2 -+ atan(|x| / |y|)
    n[k] = hn::Min(ay[k], ax[k]);
    den[k] = hn::Max(ay[k], ax[k]);
    sign_y[k] = hn::And(y[k], hn::SignBit(d));
    sum = hn::Add(sum, hn::Add(ax[k], ay[k]));
    least = hn::Min(least, hn::IfThenElse(hn::Eq(n[k], hn::Zero(d)), den[k], n[k]));
  }
  const auto ordinary = hn::And(hn::Lt(sum, limit), hn::Ge(least, tiny));
  if (HWY_LIKELY(hn::AllTrue(d, ordinary))) {
    Atan2Core<true>(d, x, n, den, swap, out);
    for (std::size_t k = 0; k < M; ++k) out[k] = hn::Xor(out[k], sign_y[k]);
    return;
  }
  for (std::size_t k = 0; k < M; ++k) {
    // den = inf: the ratio is 0, or 1 when both are infinite (atan2(inf, inf) = pi/4).
    const auto den_inf = hn::Eq(den[k], inf);
    n[k] = hn::IfThenElse(den_inf, hn::IfThenElseZero(hn::Eq(n[k], inf), one), n[k]);
    den[k] = hn::IfThenElse(den_inf, one, den[k]);
    // Keep the remainder normal, 1/den finite and 0/0 away: see kTiny.
    V scale = hn::IfThenElse(hn::Lt(n[k], tiny), hn::Set(d, K::kScaleUp), one);
#if !GIMBAL_BATCH_HAVE_FMA
    scale = hn::IfThenElse(hn::Gt(den[k], hn::Set(d, K::kHuge)), hn::Set(d, K::kScaleDown), scale);
#endif
    n[k] = hn::Mul(n[k], scale);
    den[k] = hn::Min(hn::Max(hn::Mul(den[k], scale), tiny), hn::Set(d, K::kClamp));
  }
  Atan2Core<false>(d, x, n, den, swap, out);
  for (std::size_t k = 0; k < M; ++k) {
    // The core's result is >= 0; the sign is y's (+-0 included).
    const V r = hn::Xor(out[k], sign_y[k]);
    out[k] = hn::IfThenElse(hn::IsNaN(hn::Add(ax[k], ay[k])), hn::Add(x[k], y[k]), r);
  }
}

/// atan2(y, x) per lane: Atan2 above for one vector.
template <class D, class V = hn::Vec<D>>
HWY_INLINE V Atan2(D d, V y, V x) {
  const V ys[1] = {y}, xs[1] = {x};
  V out[1];
  Atan2(d, ys, xs, out);
  return out[0];
}

}  // namespace gimbal::batch::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // toggle guard

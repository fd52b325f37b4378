// Vector sin and cos of one argument for the batch kernels (Euler -> matrix / quaternion), within
// 1 ulp of the correctly rounded values for |x| <= kMaxReduced (2^16 rad double, 2^12 float);
// the callers (simd-inl.hpp) send vectors with a larger, infinite or NaN lane to SLEEF's
// 1-ulp sincos instead. FMA targets only (the reduction's first step relies on the fused
// product); SSE4 keeps SLEEF. tests/batch/test_sincos.cpp checks both against MPFR.
//
// Reduction (Cody and Waite, with FMA): k = nearest integer to x 2/pi, found by adding
// 1.5 * 2^52 (the low bits of the sum's mantissa then hold k, and k mod 4 the quadrant);
// r = x - k pi/2 with pi/2 = C1 + C2 + C3 (159 bits): x - k C1 is exact with one FMA (the
// product and x agree in their leading bits), k C2 and the subtraction are made error-free
// (FMA, TwoSum), k C3 goes into the low word: r = r_hi + r_lo to about 2^-100 relative for
// |k| < 2^16, enough for the worst cancellation a double can reach near a multiple of pi/2
// (about 2^-61, Muller, Elementary Functions, ch. 11).
// Kernels on [-pi/4, pi/4], u = r_hi^2 (fdlibm's __kernel_sin / __kernel_cos forms):
//   sin(r) = r_hi + (r_lo (1 - u/2) + r_hi u S(u)),
//   cos(r) = w + (((1 - w) - u/2) + (u^2 C(u) - r_hi r_lo - e_u / 2)),  w = 1 - u/2,
// e_u = r_hi^2 - u exactly (FMA). S and C: Sollya fpminimax, working-type coefficients,
// absolute error 9.3e-18 / 2.3e-18 (double, 7 / 6 terms), 5.0e-9 / 1.2e-9 (float, 4 / 4).
// Budget: the final rounding 0.5 ulp plus under 0.2 ulp from the rest.
//
// Included once per Highway target (foreach_target.h), hence the toggle guard.

#if defined(GIMBAL_BATCH_SINCOS_INL_HPP_) == defined(HWY_TARGET_TOGGLE)
#ifdef GIMBAL_BATCH_SINCOS_INL_HPP_
#undef GIMBAL_BATCH_SINCOS_INL_HPP_
#else
#define GIMBAL_BATCH_SINCOS_INL_HPP_
#endif

#include <cstddef>
#include <cstdint>

#include "atan2-inl.hpp"  // Horner, GIMBAL_BATCH_HAVE_FMA
#include "hwy/highway.h"

HWY_BEFORE_NAMESPACE();
namespace gimbal::batch::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

template <class T>
struct SinCosConstants;

template <>
struct SinCosConstants<double> {
  // sin(r) = r + r^3 S(r^2), cos(r) = 1 - r^2/2 + r^4 C(r^2) on [-pi/4, pi/4].
  static constexpr int kSinTerms = 7, kCosTerms = 6;
  static constexpr double kS[kSinTerms] = {
      -0.1666666666666666574148081281236954964697360992431640625,
      8.3333333333329116798804392374222516082227230072021484375e-3,
      -1.9841269840720424512230113389676944279926829040050506591796875e-4,
      2.75573189165743976034570784927613118497902178205549716949462890625e-6,
      -2.505202442389759805735512630808781153746167547069489955902099609375e-8,
      1.604792167872514776926590887389488526704184323534718714654445648193359375e-10,
      -7.05747063219257188182148118567167086219449334549835839425213634967803955078125e-13};
  static constexpr double kC[kCosTerms] = {
      4.1666666666666664353702032030923874117434024810791015625e-2,
      -1.388888888888706145408047376577087561599910259246826171875e-3,
      2.480158729846069628143488683402750893947086296975612640380859375e-5,
      -2.7557317158643858939426275929396314978703230735845863819122314453125e-7,
      2.087612792148932317951798160187044939295475387552869506180286407470703125e-9,
      -1.138154992079323815684898463567725356189452856625621279818005859851837158203125e-11};
  static constexpr double kC1 = 0x1.921fb54442d18p0, kC2 = 0x1.1a62633145c07p-54,
                          kC3 = -0x1.f1976b7ed8fbcp-110;
  static constexpr double kTwoOverPi = 0x1.45f306dc9c883p-1;
  static constexpr double kRoundMagic = 0x1.8p52;  // x + magic rounds x to an integer (|x| < 2^51)
  static constexpr double kMaxReduced = 0x1p16;
  static constexpr int kQuadrantShift = 62;  // moves bit 1 of k to the sign bit
};

template <>
struct SinCosConstants<float> {
  static constexpr int kSinTerms = 4, kCosTerms = 4;
  static constexpr float kS[kSinTerms] = {
      -0.16666667163372039794921875f, 8.333397097885608673095703125e-3f,
      -1.98612935491837561130523681640625e-4f, 2.92174217975116334855556488037109375e-6f};
  static constexpr float kC[kCosTerms] = {
      4.16666679084300994873046875e-2f, -1.38890487141907215118408203125e-3f,
      2.4852770366123877465724945068359375e-5f, -3.21313535778244840912520885467529296875e-7f};
  static constexpr float kC1 = 0x1.921fb6p0f, kC2 = -0x1.777a5cp-25f, kC3 = -0x1.ee59dap-50f;
  static constexpr float kTwoOverPi = 0x1.45f306p-1f;
  static constexpr float kRoundMagic = 0x1.8p23f;
  static constexpr float kMaxReduced = 0x1p12f;  // 3 x 24 bits of pi/2 suffice up to here
  static constexpr int kQuadrantShift = 30;
};

/// Lanes where the fast sin/cos applies: |x| <= kMaxReduced (false for NaN and Inf).
template <class D, class V>
HWY_INLINE hn::Mask<D> SinCosInRange(D d, V x) {
  return hn::Le(hn::Abs(x), hn::Set(d, SinCosConstants<hn::TFromD<D>>::kMaxReduced));
}

#if GIMBAL_BATCH_HAVE_FMA
/// sin and cos of every lane, for lanes with |x| <= kMaxReduced (others: unspecified).
template <class D, class V>
HWY_INLINE void SinCosReduced(D d, V x, V& s, V& c) {
  using T = hn::TFromD<D>;
  using K = SinCosConstants<T>;
  const hn::RebindToUnsigned<D> du;
  const V magic = hn::Set(d, K::kRoundMagic);
  const V k_shifted = hn::MulAdd(x, hn::Set(d, K::kTwoOverPi), magic);
  const V k = hn::Sub(k_shifted, magic);
  // r = x - k pi/2 = r_hi + r_lo.
  const V r1 = hn::NegMulAdd(k, hn::Set(d, K::kC1), x);  // exact
  const V c2 = hn::Set(d, K::kC2);
  const V p = hn::Mul(k, c2);
  const V p_lo = hn::MulSub(k, c2, p);  // k C2 = p + p_lo
  const V r_hi = hn::Sub(r1, p);
  const V bb = hn::Sub(r_hi, r1);  // TwoSum(r1, -p): r1 - p = r_hi + e
  const V e = hn::Add(hn::Sub(r1, hn::Sub(r_hi, bb)), hn::Sub(hn::Neg(p), bb));
  const V r_lo = hn::NegMulAdd(k, hn::Set(d, K::kC3), hn::Sub(e, p_lo));
  const V u = hn::Mul(r_hi, r_hi);
  const V half = hn::Set(d, T(0.5)), one = hn::Set(d, T(1));
  const V hz = hn::Mul(half, u);
  // sin(r) = r_hi + (r_lo (1 - u/2) + r_hi u S(u)).
  const V sp = Horner<K::kSinTerms, 0>(d, u, K::kS);
  const V s_lo = hn::MulAdd(hn::Mul(r_hi, u), sp, hn::NegMulAdd(hz, r_lo, r_lo));
  const V sin_r = hn::Add(r_hi, s_lo);
  // cos(r) = w + (((1 - w) - hz) + (u^2 C(u) - r_hi r_lo - e_u / 2)).
  const V cp = Horner<K::kCosTerms, 0>(d, u, K::kC);
  const V e_u = hn::MulSub(r_hi, r_hi, u);
  const V w = hn::Sub(one, hz);
  const V tail =
      hn::NegMulAdd(half, e_u, hn::MulAdd(hn::Mul(u, u), cp, hn::Neg(hn::Mul(r_hi, r_lo))));
  const V cos_r = hn::Add(w, hn::Add(hn::Sub(hn::Sub(one, w), hz), tail));
  // Quadrant k mod 4 (the low bits of k_shifted): odd swaps sin and cos; sin is negated in
  // quadrants 2, 3 (bit 1 of k), cos in quadrants 1, 2 (bit 1 of k + 1).
  const auto qbits = hn::BitCast(du, k_shifted);
  const auto one_u = hn::Set(du, 1);
  const auto swap = hn::RebindMask(d, hn::Eq(hn::And(qbits, one_u), one_u));
  const V sign = hn::SignBit(d);
  const V sin_sign = hn::And(hn::BitCast(d, hn::ShiftLeft<K::kQuadrantShift>(qbits)), sign);
  const V cos_sign =
      hn::And(hn::BitCast(d, hn::ShiftLeft<K::kQuadrantShift>(hn::Add(qbits, one_u))), sign);
  s = hn::Xor(hn::IfThenElse(swap, cos_r, sin_r), sin_sign);
  c = hn::Xor(hn::IfThenElse(swap, sin_r, cos_r), cos_sign);
  // sin(-0) = -0 (the sum above gives +0).
  s = hn::IfThenElse(hn::Eq(x, hn::Zero(d)), x, s);
}
#endif  // GIMBAL_BATCH_HAVE_FMA

}  // namespace gimbal::batch::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // toggle guard

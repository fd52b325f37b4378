// SIMD kernels: rotation vector <-> unit quaternion. Each lane repeats the scalar reference
// (convert/axis_angle.hpp) to within kBatchUlpBudget: rotvec -> quaternion is t = |r|, the
// weight sin(t/2)/t (the series 1/2 - t^2/48 + t^4/3840 below kHalfSincCutoff), w = cos(t/2),
// then canonical(); quaternion -> rotvec is canonical(), n = |v|, angle = 2 atan2(n, w), r =
// (angle / n) v. Lanes with t^2 <= kMaxSquare (t up to pi minus 7e-7: every rotation vector
// SciPy or gimbal return) take cos(t/2) and sin(t/2)/t as polynomials in t^2 (HalfAngleK),
// with no square root, division or series branch; the others take the engine's own 1-ulp
// vector sin, cos and atan2 (SLEEF beyond their range). The choice is made lane by lane. A
// block with a non-finite lane, or (outside the polynomials' range) a norm where the scalar's
// scaled_norm rescales (below 2 sqrt(min)), is done lane by lane with the scalar reference.

// foreach_target.h comes first (Highway's per-target re-inclusion of this file).
// clang-format off
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "kernel_rotvec.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
// clang-format on

#include <cmath>
#include <limits>

#include "gimbal/convert/axis_angle.hpp"
#include "hwy/highway.h"
#include "rotation_ops_scalar.hpp"
#include "simd-inl.hpp"

#ifndef GIMBAL_MATRIX_STEP
#define GIMBAL_MATRIX_STEP 4
#endif
#ifndef GIMBAL_ROTVEC_STEP
#define GIMBAL_ROTVEC_STEP 8
#endif

HWY_BEFORE_NAMESPACE();
namespace gimbal::batch::HWY_NAMESPACE {

#if GIMBAL_BATCH_SIMD

/// The scalar reference for element i (NaN for a non-finite input, as batch.hpp says);
/// returns 1 when its output is not finite.
template <class T>
std::size_t RotvecScalar(const T* r, std::size_t i, bool xyzw, T* q) {
  const T* x = r + 3 * i;
  T* o = q + 4 * i;
  if (!(std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2]))) {
    for (int k = 0; k < 4; ++k) o[k] = std::numeric_limits<T>::quiet_NaN();
    return 1;
  }
  to_quaternion(RotationVector<T>(Vec3<T>{{x[0], x[1], x[2]}}))
      .store(xyzw ? QuaternionOrder::xyzw : QuaternionOrder::wxyz, o);
  return 0;
}

template <class T>
std::size_t QuatToRotvecScalar(const T* q, std::size_t i, bool xyzw,
                               const detail::InputChecks<T>& c, T* r) {
  const T* x = q + 4 * i;
  T* o = r + 3 * i;
  const Quaternion<T> qi =
      Quaternion<T>::from(xyzw ? QuaternionOrder::xyzw : QuaternionOrder::wxyz, x);
  if (!detail::finite_values(x, 4) || !detail::passes_unit(c, qi)) return detail::nan_out(o, 3);
  const Vec3<T> v = to_rotation_vector(qi).vector();
  for (int k = 0; k < 3; ++k) o[k] = v[k];
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]) ? 0 : 1;
}

/// to_matrix(to_quaternion(r)) for one rotation vector at x into o (NaN for a non-finite
/// input); returns 1 when the output is not finite.
template <class T>
std::size_t RotvecToMatrixScalar(const T* x, T* o) {
  return detail::rotvec_to_matrix_one(x, o);
}

// cos(t/2) and sin(t/2)/t as polynomials in u = t^2, for 0 <= u <= kMaxSquare (t <= pi - 7e-7
// double, pi - 1.7e-5 float; h = t/2 < pi/2):
//   cos(h)       = sum_n (-1)^n u^n / (4^n (2n)!),        n = 0 .. kCosTerms - 1,
//   sin(h) / t   = sum_n (-1)^n u^n / (2 4^n (2n + 1)!),  n = 0 .. kSincTerms - 1,
// the Taylor series of cos and sin at 0 (the coefficients: those rationals rounded to the
// working type). Both series alternate with terms that decrease from n = 1 on (h^2 < 12), so
// the truncation error is at most the first omitted term at h = pi/2: double (12 and 11
// terms) 8.3e-20 and 4.0e-19, float (7 and 7) 6.4e-9 and 2.2e-10, i.e. under 0.001 and 0.06
// of epsilon. Rounding (HalfAngleK's forms; each partial sum's half-ulp rounding times the
// power of u that multiplies it, Higham [28], sec. 5.1, term by term): about 0.6 epsilon for
// cos, at most 0.5 ulp of 1/2 + kt plus 0.1 epsilon for the components v sin(t/2) / t with
// |v| <= pi. Measured against long double over [0, pi] (tests/batch/test_batch_rotvec.cpp,
// HalfAnglePolynomials): quaternion components within 1.02 epsilon (double, the scalar
// reference 1.26 there, whose t = |r| is rounded first) and 1.07 (float, the scalar 1.23). The
// range stops short of pi so that w = cos(t/2) stays above 3.5e-7 (8e-6 float), far above
// those errors: its sign is the scalar's, and canonical() keeps every such lane as it is.
template <class T>
struct HalfAngleConstants;

template <>
struct HalfAngleConstants<double> {
  static constexpr int kCosTerms = 12, kSincTerms = 11;
  static constexpr double kC[kCosTerms] = {1.0,
                                           -0.125,
                                           0.0026041666666666665,
                                           -2.170138888888889e-05,
                                           9.68812003968254e-08,
                                           -2.691144455467372e-10,
                                           5.096864498991235e-13,
                                           -7.001187498614334e-16,
                                           7.292903644389931e-19,
                                           -5.958254611429682e-22,
                                           3.919904349624791e-25,
                                           -2.1211603623510776e-28};
  static constexpr double kS[kSincTerms] = {0.5,
                                            -0.020833333333333332,
                                            0.00026041666666666666,
                                            -1.5500992063492063e-06,
                                            5.382288910934745e-09,
                                            -1.2232474797578965e-11,
                                            1.9603324996120133e-14,
                                            -2.333729166204778e-17,
                                            2.1449716601146855e-20,
                                            -1.5679617398499164e-23,
                                            9.333105594344741e-27};
  static constexpr double kMaxSquare = 9.8696;  // pi^2 - 4.4e-6
};

template <>
struct HalfAngleConstants<float> {
  static constexpr int kCosTerms = 7, kSincTerms = 7;
  static constexpr float kC[kCosTerms] = {1.0f,
                                          -0.125f,
                                          0.0026041667442768812f,
                                          -2.1701389414374717e-05f,
                                          9.688120172768322e-08f,
                                          -2.691144529443079e-10f,
                                          5.0968642284141e-13f};
  static constexpr float kS[kSincTerms] = {0.5f,
                                           -0.02083333395421505f,
                                           0.0002604166802484542f,
                                           -1.5500992276429315e-06f,
                                           5.382288836841553e-09f,
                                           -1.2232474581874708e-11f,
                                           1.960332564950474e-14f};
  static constexpr float kMaxSquare = 9.8695f;  // pi^2 - 1.0e-4
};

/// Lanes where HalfAngleK applies: u <= kMaxSquare (false for NaN).
template <class D, class V>
HWY_INLINE hn::Mask<D> HalfAngleInRange(D d, V u) {
  return hn::Le(u, hn::Set(d, HalfAngleConstants<hn::TFromD<D>>::kMaxSquare));
}

/// For u = t^2 (lanes in HalfAngleInRange; others unspecified): c = cos(t/2) and kt with
/// sin(t/2) / t = 1/2 + kt, K vectors side by side (their Horner chains interleave). The
/// leading terms stay out of the rounded sums: c = (1 - u/8) + u^2 P(u), 1 - u/8 as an exact
/// sum hi + lo (Fast2Sum, |u/8| < 2); callers form 1/2 v + kt v (one FMA) for sin(t/2) v / t.
template <std::size_t K, class D, class V>
HWY_INLINE void HalfAngleK(D d, const V (&u)[K], V (&c)[K], V (&kt)[K]) {
  using T = hn::TFromD<D>;
  using C = HalfAngleConstants<T>;
  V p[K];
  for (std::size_t j = 0; j < K; ++j) {
    p[j] = hn::Set(d, C::kC[C::kCosTerms - 1]);
    kt[j] = hn::Set(d, C::kS[C::kSincTerms - 1]);
  }
  HornerSteps<C::kCosTerms - 4>(d, u, C::kC + 2, p);    // P(u) = c2 + c3 u + ...
  HornerSteps<C::kSincTerms - 3>(d, u, C::kS + 1, kt);  // s1 + s2 u + ...
  const V eighth = hn::Set(d, T(-0.125)), one = hn::Set(d, T(1));
  for (std::size_t j = 0; j < K; ++j) {
    const V a = hn::Mul(u[j], eighth);  // -u/8, exact
    const V hi = hn::Add(one, a);
    const V lo = hn::Sub(a, hn::Sub(hi, one));
    c[j] = hn::Add(hi, hn::MulAdd(hn::Mul(u[j], u[j]), p[j], lo));
    kt[j] = hn::Mul(kt[j], u[j]);
  }
}

/// rotvec -> quaternion lanes as to_quaternion(RotationVector) (canonical sign), for K vectors
/// of lanes at once: their dependency chains interleave, which the single-vector loop left
/// latency-bound. Lanes in HalfAngleInRange of their t^2 take the polynomials (w > 0 there:
/// canonical already), the others the square root, sin and cos of t/2 and the division of
/// the scalar. False when a lane of any of them needs the scalar path (NaN, Inf; outside the
/// polynomials' range, a norm where scaled_norm rescales), nothing written; every lane's value
/// depends on that lane alone (and is the same for any K).
template <std::size_t K, bool kCanonical = true, class D, class V>
HWY_INLINE bool RotvecLanesK(D d, const V (&x)[K], const V (&y)[K], const V (&z)[K], V (&w)[K],
                             V (&qx)[K], V (&qy)[K], V (&qz)[K]) {
  using T = hn::TFromD<D>;
  V ss[K], k[K];
  auto fast = hn::FirstN(d, hn::Lanes(d));
  for (std::size_t j = 0; j < K; ++j) {
    // ((x x + y y) + z z), as scaled_norm sums.
    ss[j] = hn::Add(hn::Add(hn::Mul(x[j], x[j]), hn::Mul(y[j], y[j])), hn::Mul(z[j], z[j]));
    fast = hn::And(fast, HalfAngleInRange(d, ss[j]));
  }
  HalfAngleK<K>(d, ss, w, k);
  const V half = hn::Set(d, T(0.5));
  // sin(t/2) v / t = v/2 + kt v, v/2 exact.
  const auto scaled = [&](V kt, V v) { return hn::MulAdd(v, kt, hn::Mul(half, v)); };
  if (HWY_LIKELY(hn::AllTrue(d, fast))) {
    for (std::size_t j = 0; j < K; ++j) {
      qx[j] = scaled(k[j], x[j]);
      qy[j] = scaled(k[j], y[j]);
      qz[j] = scaled(k[j], z[j]);
    }
    return true;
  }
  const V cutoff = hn::Set(d, gimbal::detail::kHalfSincCutoff<T>);
  const V c48 = hn::Set(d, T(48)), c3840 = hn::Set(d, T(3840));
  V t[K], h[K], s[K], c[K];
  auto plain = hn::FirstN(d, hn::Lanes(d));
  for (std::size_t j = 0; j < K; ++j) {
    t[j] = hn::Sqrt(ss[j]);
    plain = hn::And(plain, hn::Or(HalfAngleInRange(d, ss[j]), PlainNorm(d, ss[j], t[j])));
  }
  if (HWY_UNLIKELY(!hn::AllTrue(d, plain))) return false;  // NaN, Inf
  // t / 2 as the scalar writes it: t * 0.5 is the same number (both are t / 2 correctly
  // rounded), without the division.
  for (std::size_t j = 0; j < K; ++j) h[j] = hn::Mul(t[j], half);
  SinCosK<K>(h, s, c);
  for (std::size_t j = 0; j < K; ++j) {
    // half_sinc: sin(t/2) / t, or 1/2 - t^2/48 + t^4/3840 below the cutoff (its two
    // divisions only for a vector that has such a lane).
    const auto small = hn::Lt(t[j], cutoff);
    V kj = hn::Div(s[j], hn::IfThenElse(small, half, t[j]));
    if (HWY_UNLIKELY(!hn::AllFalse(d, small))) {
      const V t2 = hn::Mul(t[j], t[j]);
      const V series = hn::Add(hn::Sub(half, hn::Div(t2, c48)), hn::Div(hn::Mul(t2, t2), c3840));
      kj = hn::IfThenElse(small, series, kj);
    }
    const auto in_range = HalfAngleInRange(d, ss[j]);
    w[j] = hn::IfThenElse(in_range, w[j], c[j]);
    qx[j] = hn::IfThenElse(in_range, scaled(k[j], x[j]), hn::Mul(kj, x[j]));
    qy[j] = hn::IfThenElse(in_range, scaled(k[j], y[j]), hn::Mul(kj, y[j]));
    qz[j] = hn::IfThenElse(in_range, scaled(k[j], z[j]), hn::Mul(kj, z[j]));
    // The matrix of q and of -q are the same bits ((-a)(-b) = a b): the matrix kernels skip it.
    if (kCanonical) Canonicalize(d, w[j], qx[j], qy[j], qz[j]);
  }
  return true;
}

/// RotvecLanesK for one vector.
template <class D, class V>
HWY_INLINE bool RotvecLanes(D d, V x, V y, V z, V& w, V& qx, V& qy, V& qz) {
  V xs[1] = {x}, ys[1] = {y}, zs[1] = {z}, ws[1], as[1], bs[1], cs[1];
  if (!RotvecLanesK<1>(d, xs, ys, zs, ws, as, bs, cs)) return false;
  w = ws[0];
  qx = as[0];
  qy = bs[0];
  qz = cs[0];
  return true;
}

/// quaternion (finite) -> rotvec lanes as to_rotation_vector(Quaternion); false when a lane's
/// norm needs the scalar's rescaling, nothing written.
template <class D, class V>
HWY_INLINE bool QuatToRotvecLanes(D d, V w, V x, V y, V z, V& rx, V& ry, V& rz) {
  using T = hn::TFromD<D>;
  const V zero = hn::Zero(d), two = hn::Set(d, T(2));
  Canonicalize(d, w, x, y, z);
  const V ss = hn::Add(hn::Add(hn::Mul(x, x), hn::Mul(y, y)), hn::Mul(z, z));
  const V nrm = hn::Sqrt(ss);
  if (HWY_UNLIKELY(!hn::AllTrue(d, PlainNorm3(d, x, y, z, ss, nrm)))) return false;
  const V angle = hn::Mul(two, Atan2(d, nrm, w));
  const auto null = hn::Eq(nrm, zero);
  const V f = hn::IfThenZeroElse(null, hn::Div(angle, hn::IfThenElse(null, two, nrm)));
  rx = hn::Mul(f, x);
  ry = hn::Mul(f, y);
  rz = hn::Mul(f, z);
  return true;
}

/// Vectors of lanes per step in rotvec -> quaternion (RotvecLanesK). With the polynomials,
/// 8 measured 3.3-3.5 ns per rotation on L2-resident data against 3.6 for 4 and 3.9 for 2
/// (AVX2, Zen; streaming from memory level within noise).
inline constexpr std::size_t kRotvecStep = GIMBAL_ROTVEC_STEP;
/// The same for the kernels that go on to a matrix and for axis-angle (more registers live
/// per vector): 4 measured 5.2-5.4 ns per rotvec -> matrix on L2-resident data, 2 and 3
/// slower (6.0, 5.6), 6 and 8 level.
inline constexpr std::size_t kMatrixStep = GIMBAL_MATRIX_STEP;

template <class T>
detail::KernelCount RotvecToQuaternion(const T* r, std::size_t n, bool xyzw, T* q) {
  const hn::ScalableTag<T> d;
  using V = hn::Vec<decltype(d)>;
  const std::size_t N = hn::Lanes(d);
  // One vector of lanes; the scalar reference for all of them when one needs it.
  const auto block = [&](std::size_t i, T* dst) GIMBAL_BATCH_LAMBDA_INLINE {
    V x, y, z, w, qx, qy, qz;
    hn::LoadInterleaved3(d, r + 3 * i, x, y, z);
    if (HWY_UNLIKELY(!RotvecLanes(d, x, y, z, w, qx, qy, qz))) {
      std::size_t bad = 0;
      for (std::size_t j = 0; j < N; ++j)
        bad += RotvecScalar(r + 3 * (i + j), 0, xyzw, dst + 4 * j);
      return bad;
    }
    StoreQuats(d, w, qx, qy, qz, xyzw, dst);
    return std::size_t{0};
  };
  // kRotvecStep vectors per step (interleaved chains); a step with a lane for the scalar path
  // goes one vector at a time, so the lanes that take it are those of the one-vector loop.
  constexpr std::size_t K = kRotvecStep;
  const auto wide = [&](std::size_t i, T* dst) GIMBAL_BATCH_LAMBDA_INLINE {
    PrefetchAhead(r + 3 * i, 3 * K * N * sizeof(T));
    V x[K], y[K], z[K], w[K], qx[K], qy[K], qz[K];
    for (std::size_t j = 0; j < K; ++j)
      hn::LoadInterleaved3(d, r + 3 * (i + j * N), x[j], y[j], z[j]);
    if (HWY_UNLIKELY(!RotvecLanesK<K>(d, x, y, z, w, qx, qy, qz))) {
      std::size_t bad = 0;
      for (std::size_t j = 0; j < K; ++j) bad += block(i + j * N, dst + 4 * N * j);
      return bad;
    }
    for (std::size_t j = 0; j < K; ++j)
      StoreQuats(d, w[j], qx[j], qy[j], qz[j], xyzw, dst + 4 * N * j);
    return std::size_t{0};
  };
  return StreamBlocks<4, K>(d, n, q, block, wide);
}

template <class T>
detail::KernelCount QuaternionToRotvec(const T* q, std::size_t n, bool xyzw,
                                       const detail::InputChecks<T>& c, T* r) {
  const hn::ScalableTag<T> d;
  using V = hn::Vec<decltype(d)>;
  const std::size_t N = hn::Lanes(d);
  const V zero = hn::Zero(d), one = hn::Set(d, T(1));
  const V nan = hn::Set(d, std::numeric_limits<T>::quiet_NaN());
  std::size_t i = 0, nonfinite = 0;
  for (; i + N <= n; i += N) {
    V w, x, y, z, rx, ry, rz;
    LoadQuats(d, q + 4 * i, xyzw, w, x, y, z);
    auto bad = NonFinite(d, w, x, y, z);
    if (c.unit) bad = hn::Or(bad, NotUnit(d, w, x, y, z, c.unit_tolerance));
    if (HWY_UNLIKELY(!hn::AllFalse(d, bad))) {  // the identity there (neighbours unaffected)
      w = hn::IfThenElse(bad, one, w);
      x = hn::IfThenElse(bad, zero, x);
      y = hn::IfThenElse(bad, zero, y);
      z = hn::IfThenElse(bad, zero, z);
    }
    if (HWY_UNLIKELY(!QuatToRotvecLanes(d, w, x, y, z, rx, ry, rz))) {
      for (std::size_t j = i; j < i + N; ++j) nonfinite += QuatToRotvecScalar(q, j, xyzw, c, r);
      continue;
    }
    nonfinite += hn::CountTrue(d, bad);
    rx = hn::IfThenElse(bad, nan, rx);
    ry = hn::IfThenElse(bad, nan, ry);
    rz = hn::IfThenElse(bad, nan, rz);
    hn::StoreInterleaved3(rx, ry, rz, d, r + 3 * i);
  }
  return {i, nonfinite};
}

/// rotvec -> matrix, fused: the quaternion of RotvecLanes straight into QuaternionToMatrix (the
/// scalar to_matrix(to_quaternion(r))), 72 bytes out per 24 in, streamed when large.
template <class T>
detail::KernelCount RotvecToMatrix(const T* r, std::size_t n, T* m) {
  const hn::ScalableTag<T> d;
  using V = hn::Vec<decltype(d)>;
  const std::size_t N = hn::Lanes(d);
  const auto block = [&](std::size_t i, T* dst) GIMBAL_BATCH_LAMBDA_INLINE {
    V x, y, z, w, qx, qy, qz;
    PrefetchAhead(r + 3 * i, 3 * N * sizeof(T));
    hn::LoadInterleaved3(d, r + 3 * i, x, y, z);
    std::size_t bad = 0;
    if (HWY_UNLIKELY(!RotvecLanes(d, x, y, z, w, qx, qy, qz))) {
      for (std::size_t j = 0; j < N; ++j) bad += RotvecToMatrixScalar(r + 3 * (i + j), dst + 9 * j);
      return bad;
    }
    V R[9];
    QuaternionToMatrix(d, w, qx, qy, qz, R);
    StoreMatrices(d, R, dst);
    return bad;
  };
  // kMatrixStep vectors per step (RotvecLanesK: interleaved chains); a step with a lane for
  // the scalar path goes one vector at a time.
  constexpr std::size_t K = kMatrixStep;
  const auto wide = [&](std::size_t i, T* dst) GIMBAL_BATCH_LAMBDA_INLINE {
    V x[K], y[K], z[K], w[K], qx[K], qy[K], qz[K];
    PrefetchAhead(r + 3 * i, 3 * K * N * sizeof(T));
    for (std::size_t j = 0; j < K; ++j)
      hn::LoadInterleaved3(d, r + 3 * (i + j * N), x[j], y[j], z[j]);
    const bool ok = RotvecLanesK<K, false>(d, x, y, z, w, qx, qy, qz);
    if (HWY_UNLIKELY(!ok)) {
      std::size_t bad = 0;
      for (std::size_t j = 0; j < K; ++j) bad += block(i + j * N, dst + 9 * N * j);
      return bad;
    }
    for (std::size_t j = 0; j < K; ++j) {
      V R[9];
      QuaternionToMatrix(d, w[j], qx[j], qy[j], qz[j], R);
      StoreMatrices(d, R, dst + 9 * N * j);
    }
    return std::size_t{0};
  };
  return StreamBlocks<9, K>(d, n, m, block, wide);
}

/// matrix -> rotvec, fused: MatrixToQuaternionLanes (the batch matrix_to_quaternion) into
/// QuatToRotvecLanes, i.e. the two batch calls composed, bit for bit. Refused and non-finite
/// lanes compute the identity instead (their neighbours unaffected) and come out NaN; a block
/// with a lane whose vector norm the scalar rescales takes the scalar quaternion -> rotvec of
/// the lanes' quaternions, as quaternion_to_rotvec does.
template <class T>
detail::KernelCount MatrixToRotvec(const T* m, std::size_t n, const detail::InputChecks<T>& c,
                                   T* r) {
  const hn::ScalableTag<T> d;
  using V = hn::Vec<decltype(d)>;
  const std::size_t N = hn::Lanes(d);
  const V zero = hn::Zero(d), one = hn::Set(d, T(1));
  const V nan = hn::Set(d, std::numeric_limits<T>::quiet_NaN());
  return StreamBlocks<3>(d, n, r, [&](std::size_t i, T* dst) GIMBAL_BATCH_LAMBDA_INLINE {
    V R[9];
    LoadMatrices(d, m + 9 * i, R);
    auto bad = NonFinite(d, R);
    if (c.rotation) bad = hn::Or(bad, NotRotation(d, R, c.rotation_tolerance));
    if (HWY_UNLIKELY(!hn::AllFalse(d, bad)))
      for (int k = 0; k < 9; ++k) R[k] = hn::IfThenElse(bad, k % 4 == 0 ? one : zero, R[k]);
    V w, x, y, z, rx, ry, rz;
    MatrixToQuaternionLanes(d, R, w, x, y, z);
    if (HWY_UNLIKELY(!QuatToRotvecLanes(d, w, x, y, z, rx, ry, rz))) {
      HWY_ALIGN T qs[4 * hn::MaxLanes(d)];
      StoreQuats(d, w, x, y, z, false, qs);
      HWY_ALIGN T out[3 * hn::MaxLanes(d)];
      const detail::InputChecks<T> none{};
      for (std::size_t j = 0; j < N; ++j)
        static_cast<void>(QuatToRotvecScalar(qs, j, false, none, out));
      hn::LoadInterleaved3(d, out, rx, ry, rz);
    }
    rx = hn::IfThenElse(bad, nan, rx);
    ry = hn::IfThenElse(bad, nan, ry);
    rz = hn::IfThenElse(bad, nan, rz);
    hn::StoreInterleaved3(rx, ry, rz, d, dst);
    return static_cast<std::size_t>(hn::CountTrue(d, bad));
  });
}

/// Axis-angle -> quaternion lanes as to_quaternion(AxisAngle): u = axis / |axis| (three
/// divisions, as the scalar), (cos(angle/2), sin(angle/2) u), canonical sign; K vectors at
/// once (interleaved chains). False when a lane needs the scalar path (an axis not finite,
/// zero or with a norm that scaled_norm rescales), nothing written. A non-finite angle gives
/// NaN through sin and cos, and only it: every other output is finite (|sin|, |cos| <= 1,
/// |axis component| / |axis| <= 1). (Taylor polynomials of cos and sin(angle/2)/angle in
/// angle^2 over [0, pi], without the reduction, were 20 % faster but their sine, up to 1
/// epsilon off near angle = pi, put matrix entries up to 7 ulps of 1 from
/// to_matrix(AxisAngle)'s in 2^22 random cases, beyond kBatchUlpBudget; these stay within 4.)
template <std::size_t K, bool kCanonical = true, class D, class V>
HWY_INLINE bool AxisAngleLanesK(D d, const V (&ax)[K], const V (&ay)[K], const V (&az)[K],
                                const V (&angle)[K], V (&w)[K], V (&x)[K], V (&y)[K], V (&z)[K]) {
  using T = hn::TFromD<D>;
  const V half = hn::Set(d, T(0.5));
  const V lo = hn::Set(d, T(2) * std::sqrt(std::numeric_limits<T>::min()));
  const V hi = hn::Set(d, std::numeric_limits<T>::max());
  V nrm[K], h[K], s[K], c[K];
  auto plain = hn::FirstN(d, hn::Lanes(d));
  for (std::size_t j = 0; j < K; ++j) {
    const V ss =
        hn::Add(hn::Add(hn::Mul(ax[j], ax[j]), hn::Mul(ay[j], ay[j])), hn::Mul(az[j], az[j]));
    nrm[j] = hn::Sqrt(ss);
    plain = hn::And(plain, hn::And(hn::Ge(nrm[j], lo), hn::Le(nrm[j], hi)));
  }
  if (HWY_UNLIKELY(!hn::AllTrue(d, plain))) return false;
  for (std::size_t j = 0; j < K; ++j) h[j] = hn::Mul(angle[j], half);  // angle / 2, exactly
  SinCosK<K>(h, s, c);
  for (std::size_t j = 0; j < K; ++j) {
    w[j] = c[j];
    x[j] = hn::Mul(s[j], hn::Div(ax[j], nrm[j]));
    y[j] = hn::Mul(s[j], hn::Div(ay[j], nrm[j]));
    z[j] = hn::Mul(s[j], hn::Div(az[j], nrm[j]));
    if (kCanonical) Canonicalize(d, w[j], x[j], y[j], z[j]);
  }
  return true;
}

template <class T>
detail::KernelCount AxisAngle(const T* axes, bool axis_one, const T* angles, bool angle_one,
                              std::size_t n, bool matrix, bool xyzw, T* out) {
  const hn::ScalableTag<T> d;
  using V = hn::Vec<decltype(d)>;
  const std::size_t N = hn::Lanes(d);
  const std::size_t W = matrix ? 9 : 4;
  const auto load = [&](std::size_t at, V& x, V& y, V& z, V& a) GIMBAL_BATCH_LAMBDA_INLINE {
    LoadVectorsAt(d, axes, axis_one, at, x, y, z);
    a = angle_one ? hn::Set(d, angles[0]) : hn::LoadU(d, angles + at);
  };
  const auto emit = [&](V w, V x, V y, V z, T* dst) GIMBAL_BATCH_LAMBDA_INLINE {
    if (matrix) {
      V R[9];
      QuaternionToMatrix(d, w, x, y, z, R);
      StoreMatrices(d, R, dst);
    } else {
      StoreQuats(d, w, x, y, z, xyzw, dst);
    }
  };
  // The non-finite outputs are the lanes of a non-finite angle (AxisAngleLanesK).
  const auto count = [&](V a) GIMBAL_BATCH_LAMBDA_INLINE {
    return static_cast<std::size_t>(hn::CountTrue(d, hn::Not(hn::IsFinite(a))));
  };
  const auto block = [&](std::size_t i, T* dst) GIMBAL_BATCH_LAMBDA_INLINE {
    V x[1], y[1], z[1], a[1], qw[1], qx[1], qy[1], qz[1];
    load(i, x[0], y[0], z[0], a[0]);
    if (HWY_UNLIKELY(!AxisAngleLanesK<1>(d, x, y, z, a, qw, qx, qy, qz))) {
      std::size_t bad = 0;
      for (std::size_t j = 0; j < N; ++j)
        bad += detail::axis_angle_one(axes + (axis_one ? 0 : 3 * (i + j)),
                                      angles + (angle_one ? 0 : i + j), matrix, xyzw, dst + W * j);
      return bad;
    }
    emit(qw[0], qx[0], qy[0], qz[0], dst);
    return count(a[0]);
  };
  constexpr std::size_t K = kMatrixStep;
  const auto wide = [&](std::size_t i, T* dst) GIMBAL_BATCH_LAMBDA_INLINE {
    V x[K], y[K], z[K], a[K], qw[K], qx[K], qy[K], qz[K];
    if (!angle_one) PrefetchAhead(angles + i, K * N * sizeof(T));
    for (std::size_t j = 0; j < K; ++j) load(i + j * N, x[j], y[j], z[j], a[j]);
    std::size_t bad = 0;
    const bool ok = matrix ? AxisAngleLanesK<K, false>(d, x, y, z, a, qw, qx, qy, qz)
                           : AxisAngleLanesK<K>(d, x, y, z, a, qw, qx, qy, qz);
    if (HWY_UNLIKELY(!ok)) {
      for (std::size_t j = 0; j < K; ++j) bad += block(i + j * N, dst + W * N * j);
      return bad;
    }
    for (std::size_t j = 0; j < K; ++j) emit(qw[j], qx[j], qy[j], qz[j], dst + W * N * j);
    // One test for the K angle vectors first (NonFinite: their sum), as they are all finite
    // but for rare inputs.
    if (HWY_UNLIKELY(!hn::AllFalse(d, NonFinite(d, a))))
      for (std::size_t j = 0; j < K; ++j) bad += count(a[j]);
    return bad;
  };
  return matrix ? StreamBlocks<9, K>(d, n, out, block, wide)
                : StreamBlocks<4, K>(d, n, out, block, wide);
}

/// Quaternions or matrices -> axis-angle, as to_axis_angle(Quaternion): canonical sign,
/// n = |v|, axis (1/n) v, angle 2 atan2(n, w); the identity (n = 0) gives axis +x, angle 0.
/// Matrices through MatrixToQuaternionLanes (the batch matrix_to_quaternion). Refused and
/// non-finite lanes compute the identity instead and come out NaN; a vector with a lane whose
/// norm the scalar's scaled_norm rescales takes the scalar to_axis_angle of the lanes'
/// quaternions.
template <class T>
detail::KernelCount ToAxisAngle(const T* in, std::size_t n, bool matrix, bool xyzw,
                                const detail::InputChecks<T>& c, T* axes, T* angles) {
  const hn::ScalableTag<T> d;
  using V = hn::Vec<decltype(d)>;
  const std::size_t N = hn::Lanes(d);
  const V zero = hn::Zero(d), one = hn::Set(d, T(1)), two = hn::Set(d, T(2));
  const V nan = hn::Set(d, std::numeric_limits<T>::quiet_NaN());
  std::size_t i = 0, nonfinite = 0;
  for (; i + N <= n; i += N) {
    V w, x, y, z;
    hn::Mask<decltype(d)> bad;
    if (matrix) {
      V R[9];
      LoadMatrices(d, in + 9 * i, R);
      bad = NonFinite(d, R);
      if (c.rotation) bad = hn::Or(bad, NotRotation(d, R, c.rotation_tolerance));
      if (HWY_UNLIKELY(!hn::AllFalse(d, bad)))
        for (int k = 0; k < 9; ++k) R[k] = hn::IfThenElse(bad, k % 4 == 0 ? one : zero, R[k]);
      MatrixToQuaternionLanes(d, R, w, x, y, z);
    } else {
      LoadQuats(d, in + 4 * i, xyzw, w, x, y, z);
      bad = NonFinite(d, w, x, y, z);
      if (c.unit) bad = hn::Or(bad, NotUnit(d, w, x, y, z, c.unit_tolerance));
      if (HWY_UNLIKELY(!hn::AllFalse(d, bad))) {
        w = hn::IfThenElse(bad, one, w);
        x = hn::IfThenElse(bad, zero, x);
        y = hn::IfThenElse(bad, zero, y);
        z = hn::IfThenElse(bad, zero, z);
      }
      Canonicalize(d, w, x, y, z);
    }
    const V ss = hn::Add(hn::Add(hn::Mul(x, x), hn::Mul(y, y)), hn::Mul(z, z));
    const V nrm = hn::Sqrt(ss);
    V ax, ay, az, an;
    if (HWY_LIKELY(hn::AllTrue(d, PlainNorm3(d, x, y, z, ss, nrm)))) {
      const auto null = hn::Eq(nrm, zero);
      const V inv = hn::Div(one, hn::IfThenElse(null, one, nrm));  // T(1) / n, as the scalar
      ax = hn::IfThenElse(null, one, hn::Mul(inv, x));
      ay = hn::IfThenZeroElse(null, hn::Mul(inv, y));
      az = hn::IfThenZeroElse(null, hn::Mul(inv, z));
      an = hn::IfThenZeroElse(null, hn::Mul(two, Atan2(d, nrm, w)));
    } else {
      HWY_ALIGN T qs[4 * hn::MaxLanes(d)], a3[3 * hn::MaxLanes(d)], a1[hn::MaxLanes(d)];
      StoreQuats(d, w, x, y, z, false, qs);
      for (std::size_t j = 0; j < N; ++j) {
        const gimbal::AxisAngle<T> aa =
            to_axis_angle(Quaternion<T>::from(QuaternionOrder::wxyz, qs + 4 * j));
        for (int k = 0; k < 3; ++k) a3[3 * j + static_cast<std::size_t>(k)] = aa.axis[k];
        a1[j] = aa.angle;
      }
      hn::LoadInterleaved3(d, a3, ax, ay, az);
      an = hn::Load(d, a1);
    }
    nonfinite += hn::CountTrue(d, bad);
    hn::StoreInterleaved3(hn::IfThenElse(bad, nan, ax), hn::IfThenElse(bad, nan, ay),
                          hn::IfThenElse(bad, nan, az), d, axes + 3 * i);
    hn::StoreU(hn::IfThenElse(bad, nan, an), d, angles + i);
  }
  return {i, nonfinite};
}

void FillRotvec(detail::KernelTable& t) {
  t.d.rotvec_to_quaternion = &RotvecToQuaternion<double>;
  t.f.rotvec_to_quaternion = &RotvecToQuaternion<float>;
  t.d.quaternion_to_rotvec = &QuaternionToRotvec<double>;
  t.f.quaternion_to_rotvec = &QuaternionToRotvec<float>;
  t.d.rotvec_to_matrix = &RotvecToMatrix<double>;
  t.f.rotvec_to_matrix = &RotvecToMatrix<float>;
  t.d.matrix_to_rotvec = &MatrixToRotvec<double>;
  t.f.matrix_to_rotvec = &MatrixToRotvec<float>;
  t.d.axis_angle = &AxisAngle<double>;
  t.f.axis_angle = &AxisAngle<float>;
  t.d.to_axis_angle = &ToAxisAngle<double>;
  t.f.to_axis_angle = &ToAxisAngle<float>;
}

#else
void FillRotvec(detail::KernelTable&) {}
#endif  // GIMBAL_BATCH_SIMD

}  // namespace gimbal::batch::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include "fill_table.hpp"
GIMBAL_BATCH_DEFINE_FILL(fill_rotvec_kernels, FillRotvec)
#endif

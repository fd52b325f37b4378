// SIMD kernels: rotation vector <-> unit quaternion. Each lane repeats the scalar reference
// (convert/axis_angle.hpp) operation by operation: rotvec -> quaternion is t = |r|, the weight
// sin(t/2)/t (the series 1/2 - t^2/48 + t^4/3840 below kHalfSincCutoff), w = cos(t/2), then
// canonical(); quaternion -> rotvec is canonical(), n = |v|, angle = 2 atan2(n, w), r =
// (angle / n) v. sin, cos and atan2 are the engine's own 1-ulp vector functions (SLEEF beyond
// their range), so the results are within kBatchUlpBudget of the scalar's libm. A block with a
// non-finite lane, or a norm where the scalar's scaled_norm rescales (below 2 sqrt(min)), is
// done lane by lane with the scalar reference itself.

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
#include "simd-inl.hpp"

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
std::size_t QuatToRotvecScalar(const T* q, std::size_t i, bool xyzw, T* r) {
  const T* x = q + 4 * i;
  T* o = r + 3 * i;
  if (!(std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2]) && std::isfinite(x[3]))) {
    for (int k = 0; k < 3; ++k) o[k] = std::numeric_limits<T>::quiet_NaN();
    return 1;
  }
  const Quaternion<T> qi =
      Quaternion<T>::from(xyzw ? QuaternionOrder::xyzw : QuaternionOrder::wxyz, x);
  const Vec3<T> v = to_rotation_vector(qi).vector();
  for (int k = 0; k < 3; ++k) o[k] = v[k];
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]) ? 0 : 1;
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

template <class T>
detail::KernelCount RotvecToQuaternion(const T* r, std::size_t n, bool xyzw, T* q) {
  const hn::ScalableTag<T> d;
  using V = hn::Vec<decltype(d)>;
  const std::size_t N = hn::Lanes(d);
  const V half = hn::Set(d, T(0.5)), cutoff = hn::Set(d, gimbal::detail::kHalfSincCutoff<T>);
  const V c48 = hn::Set(d, T(48)), c3840 = hn::Set(d, T(3840));
  std::size_t i = 0, nonfinite = 0;
  for (; i + N <= n; i += N) {
    V x, y, z;
    hn::LoadInterleaved3(d, r + 3 * i, x, y, z);
    // ((x x + y y) + z z), as scaled_norm sums.
    const V ss = hn::Add(hn::Add(hn::Mul(x, x), hn::Mul(y, y)), hn::Mul(z, z));
    const V t = hn::Sqrt(ss);
    if (HWY_UNLIKELY(!hn::AllTrue(d, PlainNorm(d, ss, t)))) {  // NaN, Inf, tiny: scalar
      for (std::size_t j = i; j < i + N; ++j) nonfinite += RotvecScalar(r, j, xyzw, q);
      continue;
    }
    const V h = hn::Div(t, hn::Set(d, T(2)));  // t / 2, as the scalar writes it
    V s, c;
    SinCos(h, s, c);
    // half_sinc: sin(t/2) / t, or 1/2 - t^2/48 + t^4/3840 below the cutoff.
    const V t2 = hn::Mul(t, t);
    const V series = hn::Add(hn::Sub(half, hn::Div(t2, c48)), hn::Div(hn::Mul(t2, t2), c3840));
    const auto small = hn::Lt(t, cutoff);
    const V k = hn::IfThenElse(small, series, hn::Div(s, hn::IfThenElse(small, half, t)));
    V w = c, qx = hn::Mul(k, x), qy = hn::Mul(k, y), qz = hn::Mul(k, z);
    Canonicalize(d, w, qx, qy, qz);
    StoreQuats(d, w, qx, qy, qz, xyzw, q + 4 * i);
  }
  return {i, nonfinite};
}

template <class T>
detail::KernelCount QuaternionToRotvec(const T* q, std::size_t n, bool xyzw, T* r) {
  const hn::ScalableTag<T> d;
  using V = hn::Vec<decltype(d)>;
  const std::size_t N = hn::Lanes(d);
  const V zero = hn::Zero(d), two = hn::Set(d, T(2));
  std::size_t i = 0, nonfinite = 0;
  for (; i + N <= n; i += N) {
    V w, x, y, z;
    LoadQuats(d, q + 4 * i, xyzw, w, x, y, z);
    if (HWY_UNLIKELY(!hn::AllFalse(d, NonFinite(d, w, x, y, z)))) {
      for (std::size_t j = i; j < i + N; ++j) nonfinite += QuatToRotvecScalar(q, j, xyzw, r);
      continue;
    }
    Canonicalize(d, w, x, y, z);
    const V ss = hn::Add(hn::Add(hn::Mul(x, x), hn::Mul(y, y)), hn::Mul(z, z));
    const V nrm = hn::Sqrt(ss);
    if (HWY_UNLIKELY(!hn::AllTrue(d, PlainNorm(d, ss, nrm)))) {
      for (std::size_t j = i; j < i + N; ++j) nonfinite += QuatToRotvecScalar(q, j, xyzw, r);
      continue;
    }
    const V angle = hn::Mul(two, Atan2(d, nrm, w));
    const auto null = hn::Eq(nrm, zero);
    const V f = hn::IfThenZeroElse(null, hn::Div(angle, hn::IfThenElse(null, two, nrm)));
    hn::StoreInterleaved3(hn::Mul(f, x), hn::Mul(f, y), hn::Mul(f, z), d, r + 3 * i);
  }
  return {i, nonfinite};
}

void FillRotvec(detail::KernelTable& t) {
  t.d.rotvec_to_quaternion = &RotvecToQuaternion<double>;
  t.f.rotvec_to_quaternion = &RotvecToQuaternion<float>;
  t.d.quaternion_to_rotvec = &QuaternionToRotvec<double>;
  t.f.quaternion_to_rotvec = &QuaternionToRotvec<float>;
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

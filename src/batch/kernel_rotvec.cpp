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
#include "rotation_ops_scalar.hpp"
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

/// to_matrix(to_quaternion(r)) for one rotation vector at x into o (NaN for a non-finite
/// input); returns 1 when the output is not finite.
template <class T>
std::size_t RotvecToMatrixScalar(const T* x, T* o) {
  return detail::rotvec_to_matrix_one(x, o);
}

/// rotvec -> quaternion lanes as to_quaternion(RotationVector) (canonical sign); false when a
/// lane needs the scalar path (NaN, Inf, a norm where scaled_norm rescales), nothing written.
template <class D, class V>
HWY_INLINE bool RotvecLanes(D d, V x, V y, V z, V& w, V& qx, V& qy, V& qz) {
  using T = hn::TFromD<D>;
  const V half = hn::Set(d, T(0.5)), cutoff = hn::Set(d, gimbal::detail::kHalfSincCutoff<T>);
  const V c48 = hn::Set(d, T(48)), c3840 = hn::Set(d, T(3840));
  // ((x x + y y) + z z), as scaled_norm sums.
  const V ss = hn::Add(hn::Add(hn::Mul(x, x), hn::Mul(y, y)), hn::Mul(z, z));
  const V t = hn::Sqrt(ss);
  if (HWY_UNLIKELY(!hn::AllTrue(d, PlainNorm(d, ss, t)))) return false;  // NaN, Inf, tiny
  const V h = hn::Div(t, hn::Set(d, T(2)));  // t / 2, as the scalar writes it
  V s, c;
  SinCos(h, s, c);
  // half_sinc: sin(t/2) / t, or 1/2 - t^2/48 + t^4/3840 below the cutoff.
  const V t2 = hn::Mul(t, t);
  const V series = hn::Add(hn::Sub(half, hn::Div(t2, c48)), hn::Div(hn::Mul(t2, t2), c3840));
  const auto small = hn::Lt(t, cutoff);
  const V k = hn::IfThenElse(small, series, hn::Div(s, hn::IfThenElse(small, half, t)));
  w = c;
  qx = hn::Mul(k, x);
  qy = hn::Mul(k, y);
  qz = hn::Mul(k, z);
  Canonicalize(d, w, qx, qy, qz);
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

template <class T>
detail::KernelCount RotvecToQuaternion(const T* r, std::size_t n, bool xyzw, T* q) {
  const hn::ScalableTag<T> d;
  using V = hn::Vec<decltype(d)>;
  const std::size_t N = hn::Lanes(d);
  std::size_t i = 0, nonfinite = 0;
  for (; i + N <= n; i += N) {
    V x, y, z, w, qx, qy, qz;
    hn::LoadInterleaved3(d, r + 3 * i, x, y, z);
    if (HWY_UNLIKELY(!RotvecLanes(d, x, y, z, w, qx, qy, qz))) {
      for (std::size_t j = i; j < i + N; ++j) nonfinite += RotvecScalar(r, j, xyzw, q);
      continue;
    }
    StoreQuats(d, w, qx, qy, qz, xyzw, q + 4 * i);
  }
  return {i, nonfinite};
}

template <class T>
detail::KernelCount QuaternionToRotvec(const T* q, std::size_t n, bool xyzw, T* r) {
  const hn::ScalableTag<T> d;
  using V = hn::Vec<decltype(d)>;
  const std::size_t N = hn::Lanes(d);
  std::size_t i = 0, nonfinite = 0;
  for (; i + N <= n; i += N) {
    V w, x, y, z, rx, ry, rz;
    LoadQuats(d, q + 4 * i, xyzw, w, x, y, z);
    if (HWY_UNLIKELY(!hn::AllFalse(d, NonFinite(d, w, x, y, z)) ||
                     !QuatToRotvecLanes(d, w, x, y, z, rx, ry, rz))) {
      for (std::size_t j = i; j < i + N; ++j) nonfinite += QuatToRotvecScalar(q, j, xyzw, r);
      continue;
    }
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
  return StreamBlocks<9>(d, n, m, [&](std::size_t i, T* dst) {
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
  });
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
  return StreamBlocks<3>(d, n, r, [&](std::size_t i, T* dst) {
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
      for (std::size_t j = 0; j < N; ++j) static_cast<void>(QuatToRotvecScalar(qs, j, false, out));
      hn::LoadInterleaved3(d, out, rx, ry, rz);
    }
    rx = hn::IfThenElse(bad, nan, rx);
    ry = hn::IfThenElse(bad, nan, ry);
    rz = hn::IfThenElse(bad, nan, rz);
    hn::StoreInterleaved3(rx, ry, rz, d, dst);
    return static_cast<std::size_t>(hn::CountTrue(d, bad));
  });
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

// SIMD kernels: rotation matrix <-> unit quaternion. No transcendental function is involved:
// each lane repeats gimbal::to_quaternion(Mat3) (Shepperd's method, the four cases chosen by
// the same comparisons, then normalized() and canonical()) and gimbal::to_matrix(Quaternion)
// operation by operation (compiled with -ffp-contract=off). quaternion -> matrix equals the
// scalar bit for bit; matrix -> quaternion runs in the working type while the scalar runs in
// a wider one (detail::ShepperdPrecision), so it is within kBatchUlpBudget ulps of 1 of it.

// foreach_target.h comes first (Highway's per-target re-inclusion of this file).
// clang-format off
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "kernel_quaternion.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
// clang-format on

#include <limits>

#include "hwy/highway.h"
#include "simd-inl.hpp"

HWY_BEFORE_NAMESPACE();
namespace gimbal::batch::HWY_NAMESPACE {

#if GIMBAL_BATCH_SIMD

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

template <class T>
detail::KernelCount MatrixToQuaternion(const T* m, std::size_t n, bool xyzw,
                                       const detail::InputChecks<T>& checks, T* q) {
  const hn::ScalableTag<T> d;
  using V = hn::Vec<decltype(d)>;
  const std::size_t N = hn::Lanes(d);
  const V zero = hn::Zero(d), one = hn::Set(d, T(1)), two = hn::Set(d, T(2));
  const V quarter = hn::Set(d, T(0.25));  // s / 4 == s * 0.25 exactly
  const V nan = hn::Set(d, std::numeric_limits<T>::quiet_NaN());
  std::size_t i = 0, nonfinite = 0;
  for (; i + N <= n; i += N) {
    V R[9];
    LoadMatrices(d, m + 9 * i, R);
    auto bad = NonFinite(d, R);
    if (checks.rotation) bad = hn::Or(bad, NotRotation(d, R, checks.rotation_tolerance));
    const V r00 = R[0], r11 = R[4], r22 = R[8];
    const V t = hn::Add(hn::Add(r00, r11), r22);
    // Shepperd's case: the scalar's if / else if chain as disjoint masks.
    const auto c0 = hn::And(hn::And(hn::Ge(t, r00), hn::Ge(t, r11)), hn::Ge(t, r22));
    const auto c1 = hn::AndNot(c0, hn::And(hn::Ge(r00, r11), hn::Ge(r00, r22)));
    const auto c2 = hn::AndNot(hn::Or(c0, c1), hn::Ge(r11, r22));
    const auto c3 = hn::Not(hn::Or(hn::Or(c0, c1), c2));
    // Radicand per case: 1 + t, 1 + r00 - r11 - r22, 1 + r11 - r00 - r22, 1 + r22 - r00 - r11.
    V rad = hn::Add(one, t);
    rad = hn::IfThenElse(c1, hn::Sub(hn::Sub(hn::Add(one, r00), r11), r22), rad);
    rad = hn::IfThenElse(c2, hn::Sub(hn::Sub(hn::Add(one, r11), r00), r22), rad);
    rad = hn::IfThenElse(c3, hn::Sub(hn::Sub(hn::Add(one, r22), r00), r11), rad);
    const V s = hn::Mul(two, hn::Sqrt(rad));
    const V d21 = hn::Sub(R[7], R[5]), d02 = hn::Sub(R[2], R[6]), d10 = hn::Sub(R[3], R[1]);
    const V s01 = hn::Add(R[1], R[3]), s02 = hn::Add(R[2], R[6]), s12 = hn::Add(R[5], R[7]);
    // Numerators per component and case (case k puts s / 4 in its own component).
    const V wn = hn::IfThenElse(c0, zero, hn::IfThenElse(c1, d21, hn::IfThenElse(c2, d02, d10)));
    const V xn = hn::IfThenElse(c0, d21, hn::IfThenElse(c1, zero, hn::IfThenElse(c2, s01, s02)));
    const V yn = hn::IfThenElse(c0, d02, hn::IfThenElse(c1, s01, hn::IfThenElse(c2, zero, s12)));
    const V zn = hn::IfThenElse(c0, d10, hn::IfThenElse(c1, s02, hn::IfThenElse(c2, s12, zero)));
    const V s4 = hn::Mul(s, quarter);
    // numerator / s for the four components with one division: x = n (1/s), corrected by
    // the exact remainder n - x s (FMA), is the quotient to about 2^-104 relative, i.e. the
    // correctly rounded one but for the rarest near-halfway cases (the AVX-512 divider takes
    // 16 cycles per vector; the eight divisions of this kernel held it to twice its streaming
    // time).
    const V inv_s = hn::Div(one, s);
    V w = hn::IfThenElse(c0, s4, QuotientByReciprocal(wn, s, inv_s));
    V x = hn::IfThenElse(c1, s4, QuotientByReciprocal(xn, s, inv_s));
    V y = hn::IfThenElse(c2, s4, QuotientByReciprocal(yn, s, inv_s));
    V z = hn::IfThenElse(c3, s4, QuotientByReciprocal(zn, s, inv_s));
    // normalized(): each component / n, n = sqrt(w w + x x + y y + z z), through one
    // reciprocal as above. (A series for 1/n near 1 would save the square root too, but rounds
    // differently from the scalar's division where sqrt(n^2) rounds to 1.)
    const V nrm = hn::Sqrt(
        hn::Add(hn::Add(hn::Add(hn::Mul(w, w), hn::Mul(x, x)), hn::Mul(y, y)), hn::Mul(z, z)));
    const V inv_n = hn::Div(one, nrm);
    w = QuotientByReciprocal(w, nrm, inv_n);
    x = QuotientByReciprocal(x, nrm, inv_n);
    y = QuotientByReciprocal(y, nrm, inv_n);
    z = QuotientByReciprocal(z, nrm, inv_n);
    Canonicalize(d, w, x, y, z);
    w = hn::IfThenElse(bad, nan, w);
    x = hn::IfThenElse(bad, nan, x);
    y = hn::IfThenElse(bad, nan, y);
    z = hn::IfThenElse(bad, nan, z);
    StoreQuats(d, w, x, y, z, xyzw, q + 4 * i);
    // Each component is in [-1, 1] after the division by the norm, or NaN: the sum finds them.
    nonfinite += hn::CountTrue(d, hn::IsNaN(hn::Add(hn::Add(w, x), hn::Add(y, z))));
  }
  return {i, nonfinite};
}

template <class T>
detail::KernelCount QuaternionToMatrixKernel(const T* q, std::size_t n, bool xyzw,
                                             const detail::InputChecks<T>& checks, T* m) {
  const hn::ScalableTag<T> d;
  using V = hn::Vec<decltype(d)>;
  const std::size_t N = hn::Lanes(d);
  const V nan = hn::Set(d, std::numeric_limits<T>::quiet_NaN());
  std::size_t i = 0, nonfinite = 0;
  for (; i + N <= n; i += N) {
    V w, x, y, z;
    LoadQuats(d, q + 4 * i, xyzw, w, x, y, z);
    auto bad = NonFinite(d, w, x, y, z);
    if (checks.unit) bad = hn::Or(bad, NotUnit(d, w, x, y, z, checks.unit_tolerance));
    V r[9];
    QuaternionToMatrix(d, w, x, y, z, r);
    for (int k = 0; k < 9; ++k) r[k] = hn::IfThenElse(bad, nan, r[k]);
    StoreMatrices(d, r, m + 9 * i);
    // Huge finite components overflow the products: test every entry.
    nonfinite += hn::CountTrue(d, NonFinite(d, r));
  }
  return {i, nonfinite};
}

void FillQuaternion(detail::KernelTable& t) {
  t.d.matrix_to_quaternion = &MatrixToQuaternion<double>;
  t.f.matrix_to_quaternion = &MatrixToQuaternion<float>;
  t.d.quaternion_to_matrix = &QuaternionToMatrixKernel<double>;
  t.f.quaternion_to_matrix = &QuaternionToMatrixKernel<float>;
}

#else
void FillQuaternion(detail::KernelTable&) {}
#endif  // GIMBAL_BATCH_SIMD

}  // namespace gimbal::batch::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include "fill_table.hpp"
GIMBAL_BATCH_DEFINE_FILL(fill_quaternion_kernels, FillQuaternion)
#endif

// SIMD kernel: Euler angles -> rotation matrix, all 24 conventions. Each lane repeats
// gimbal::to_matrix(EulerAngles) (convert/euler_to_matrix.hpp): the three elementary matrices
// of convention order, multiplied as Mat3::operator* does (every product and sum, the ones
// with the constant 0 and 1 entries included, in the same order), so the matrix differs from
// the scalar one only through SLEEF's sincos against glibc's sin and cos (each within 1 ulp).

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "kernel_euler_to_matrix.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep

#include <limits>

#include "hwy/highway.h"
#include "simd-inl.hpp"

HWY_BEFORE_NAMESPACE();
namespace gimbal::batch::HWY_NAMESPACE {

#if GIMBAL_BATCH_SIMD

/// rotation_about(axis, t) lane-wise (elementary.hpp), row-major.
template <class D, class V>
HWY_INLINE void Elementary(D d, int axis, V s, V c, V (&r)[9]) {
  const V zero = hn::Zero(d), one = hn::Set(d, hn::TFromD<D>(1)), ms = hn::Neg(s);
  switch (axis) {
    case 0: r[0] = one; r[1] = zero; r[2] = zero; r[3] = zero; r[4] = c; r[5] = ms;
            r[6] = zero; r[7] = s; r[8] = c; break;
    case 1: r[0] = c; r[1] = zero; r[2] = s; r[3] = zero; r[4] = one; r[5] = zero;
            r[6] = ms; r[7] = zero; r[8] = c; break;
    default: r[0] = c; r[1] = ms; r[2] = zero; r[3] = s; r[4] = c; r[5] = zero;
             r[6] = zero; r[7] = zero; r[8] = one; break;
  }
}

/// Mat3::operator* lane-wise: c(i,j) = a(i,0) b(0,j) + a(i,1) b(1,j) + a(i,2) b(2,j).
template <class V>
HWY_INLINE void MatMul(const V (&a)[9], const V (&b)[9], V (&c)[9]) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      c[3 * i + j] = hn::Add(hn::Add(hn::Mul(a[3 * i], b[j]), hn::Mul(a[3 * i + 1], b[3 + j])),
                             hn::Mul(a[3 * i + 2], b[6 + j]));
}

template <class T>
detail::KernelCount EulerToMatrix(const T* angles, std::size_t n, const detail::AxisParams& p,
                                  T* m) {
  const hn::ScalableTag<T> d;
  using V = hn::Vec<decltype(d)>;
  const std::size_t N = hn::Lanes(d);
  const V zero = hn::Zero(d), nan = hn::Set(d, std::numeric_limits<T>::quiet_NaN());
  std::size_t i = 0, nonfinite = 0;
  for (; i + N <= n; i += N) {
    V t[3];
    hn::LoadInterleaved3(d, angles + 3 * i, t[0], t[1], t[2]);
    const auto bad = NonFinite(d, t);
    V r[3][9], s[3], c[3];
    // Non-finite lanes get 0 instead: they would send the vector to SinCos's slower path (and
    // SLEEF's sincos rounds the whole vector differently when any lane is huge, NaN or Inf);
    // their own output is NaN anyway.
    for (int k = 0; k < 3; ++k) t[k] = hn::IfThenElse(bad, zero, t[k]);
    SinCos3(t, s, c);
    for (int k = 0; k < 3; ++k) Elementary(d, p.axis[k], s[k], c[k], r[k]);
    V inner[9], out[9];
    if (p.intrinsic) {
      MatMul(r[1], r[2], inner);
      MatMul(r[0], inner, out);
    } else {
      MatMul(r[1], r[0], inner);
      MatMul(r[2], inner, out);
    }
    for (int k = 0; k < 9; ++k) out[k] = hn::IfThenElse(bad, nan, out[k]);
    StoreMatrices(d, out, m + 9 * i);
    // Finite angles give entries that are sums of products of sines and cosines (|x| <= 3):
    // the non-finite outputs are exactly the `bad` lanes.
    nonfinite += hn::CountTrue(d, bad);
  }
  return {i, nonfinite};
}

void FillEulerToMatrix(detail::KernelTable& t) {
  t.d.euler_to_matrix = &EulerToMatrix<double>;
  t.f.euler_to_matrix = &EulerToMatrix<float>;
}

#else
void FillEulerToMatrix(detail::KernelTable&) {}
#endif  // GIMBAL_BATCH_SIMD

}  // namespace gimbal::batch::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include "fill_table.hpp"
GIMBAL_BATCH_DEFINE_FILL(fill_euler_to_matrix_kernels, FillEulerToMatrix)
#endif

// SIMD kernel: Euler angles -> rotation matrix, all 24 conventions. Each lane repeats
// gimbal::to_matrix(EulerAngles) (convert/euler_to_matrix.hpp): the three elementary matrices
// of convention order, multiplied as Mat3::operator* does, in the same order, less the products
// with their constant 0 and 1 entries (which change no value: SparseMul), so the matrix differs
// from the scalar one only through the vector sin and cos (SinCos3) against glibc's sin and cos
// (each within 1 ulp of the correctly rounded value) and in the sign of zero entries.

// foreach_target.h comes first (Highway's per-target re-inclusion of this file).
// clang-format off
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "kernel_euler_to_matrix.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
// clang-format on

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
    case 0:
      r[0] = one;
      r[1] = zero;
      r[2] = zero;
      r[3] = zero;
      r[4] = c;
      r[5] = ms;
      r[6] = zero;
      r[7] = s;
      r[8] = c;
      break;
    case 1:
      r[0] = c;
      r[1] = zero;
      r[2] = s;
      r[3] = zero;
      r[4] = one;
      r[5] = zero;
      r[6] = ms;
      r[7] = zero;
      r[8] = c;
      break;
    default:
      r[0] = c;
      r[1] = ms;
      r[2] = zero;
      r[3] = s;
      r[4] = c;
      r[5] = zero;
      r[6] = zero;
      r[7] = zero;
      r[8] = one;
      break;
  }
}

// Mat3::operator* on elementary matrices, without the operations on their constant entries.
// The scalar product computes c(i,j) = (a(i,0) b(0,j) + a(i,1) b(1,j)) + a(i,2) b(2,j) in full;
// a product with an exact 0 is +-0 and adding it changes nothing, a product with an exact 1 is
// the other factor: dropping those terms gives the same value (the sign of a zero entry
// aside), left to right over the remaining terms. Which entries are 0 and 1 depends only on the
// axes, so it is worked out at compile time (Kinds); the full product was 90 of the kernel's
// roughly 290 vector operations.
struct Kinds {
  int k[9];  // 0: exactly 0, 1: exactly 1, 2: anything else
};

constexpr Kinds ElementaryKinds(int axis) {
  // rotation_about(axis, t): 1 on the axis' diagonal entry, c / +-s in the other rows and
  // columns, 0 elsewhere.
  Kinds r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.k[3 * i + j] = (i == axis || j == axis) ? (i == j ? 1 : 0) : 2;
  return r;
}

constexpr Kinds ProductKinds(const Kinds& a, const Kinds& b) {
  Kinds r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      int live = 0;
      bool ones = true;
      for (int t = 0; t < 3; ++t)
        if (a.k[3 * i + t] && b.k[3 * t + j]) {
          ++live;
          ones = ones && a.k[3 * i + t] == 1 && b.k[3 * t + j] == 1;
        }
      r.k[3 * i + j] = live == 0 ? 0 : (live == 1 && ones ? 1 : 2);
    }
  return r;
}

template <int AxisL, int AxisM, int AxisR>
struct Shape {  // L (M R), elementary matrices about these axes
  static constexpr Kinds kL = ElementaryKinds(AxisL), kM = ElementaryKinds(AxisM),
                         kR = ElementaryKinds(AxisR), kMR = ProductKinds(kM, kR);
};

template <const Kinds& KA, const Kinds& KB, int I, int T, int J, class V>
HWY_INLINE V Term(const V (&a)[9], const V (&b)[9]) {
  if constexpr (KA.k[3 * I + T] == 1)
    return b[3 * T + J];
  else if constexpr (KB.k[3 * T + J] == 1)
    return a[3 * I + T];
  else
    return hn::Mul(a[3 * I + T], b[3 * T + J]);
}

template <const Kinds& KA, const Kinds& KB, int I, int J, class D, class V>
HWY_INLINE V Entry(D d, const V (&a)[9], const V (&b)[9]) {
  constexpr bool l0 = KA.k[3 * I] && KB.k[J];
  constexpr bool l1 = KA.k[3 * I + 1] && KB.k[3 + J];
  constexpr bool l2 = KA.k[3 * I + 2] && KB.k[6 + J];
  if constexpr (l0) {
    V acc = Term<KA, KB, I, 0, J>(a, b);
    if constexpr (l1) acc = hn::Add(acc, Term<KA, KB, I, 1, J>(a, b));
    if constexpr (l2) acc = hn::Add(acc, Term<KA, KB, I, 2, J>(a, b));
    return acc;
  } else if constexpr (l1) {
    V acc = Term<KA, KB, I, 1, J>(a, b);
    if constexpr (l2) acc = hn::Add(acc, Term<KA, KB, I, 2, J>(a, b));
    return acc;
  } else if constexpr (l2) {
    return Term<KA, KB, I, 2, J>(a, b);
  } else {
    return hn::Zero(d);
  }
}

template <const Kinds& KA, const Kinds& KB, class D, class V>
HWY_INLINE void SparseMul(D d, const V (&a)[9], const V (&b)[9], V (&c)[9]) {
  c[0] = Entry<KA, KB, 0, 0>(d, a, b);
  c[1] = Entry<KA, KB, 0, 1>(d, a, b);
  c[2] = Entry<KA, KB, 0, 2>(d, a, b);
  c[3] = Entry<KA, KB, 1, 0>(d, a, b);
  c[4] = Entry<KA, KB, 1, 1>(d, a, b);
  c[5] = Entry<KA, KB, 1, 2>(d, a, b);
  c[6] = Entry<KA, KB, 2, 0>(d, a, b);
  c[7] = Entry<KA, KB, 2, 1>(d, a, b);
  c[8] = Entry<KA, KB, 2, 2>(d, a, b);
}

/// The kernel for one product shape L (M R): intrinsic conventions multiply the first, second
/// and third angle's matrices in that order, extrinsic ones in the reverse order (as
/// to_matrix does); `first` is the angle index of L (0 or 2).
template <class T, int AxisL, int AxisM, int AxisR>
detail::KernelCount EulerToMatrixShape(const T* angles, std::size_t n, int first, T* m) {
  using S = Shape<AxisL, AxisM, AxisR>;
  const hn::ScalableTag<T> d;
  using V = hn::Vec<decltype(d)>;
  const std::size_t N = hn::Lanes(d);
  const V zero = hn::Zero(d), nan = hn::Set(d, std::numeric_limits<T>::quiet_NaN());
  std::size_t i = 0, nonfinite = 0;
  for (; i + N <= n; i += N) {
    PrefetchAhead(angles + 3 * i, 3 * N * sizeof(T));
    V t[3];
    hn::LoadInterleaved3(d, angles + 3 * i, t[0], t[1], t[2]);
    const auto bad = NonFinite(d, t);
    V s[3], c[3];
    // Non-finite lanes get 0 instead: they would send the vector to SinCos's slower path (and
    // SLEEF's sincos rounds the whole vector differently when any lane is huge, NaN or Inf);
    // their own output is NaN anyway.
    for (int k = 0; k < 3; ++k) t[k] = hn::IfThenElse(bad, zero, t[k]);
    SinCos3(t, s, c);
    const int last = 2 - first;
    V l[9], mid[9], r[9], mr[9], out[9];
    Elementary(d, AxisL, s[first], c[first], l);
    Elementary(d, AxisM, s[1], c[1], mid);
    Elementary(d, AxisR, s[last], c[last], r);
    SparseMul<S::kM, S::kR>(d, mid, r, mr);
    SparseMul<S::kL, S::kMR>(d, l, mr, out);
    for (int k = 0; k < 9; ++k) out[k] = hn::IfThenElse(bad, nan, out[k]);
    StoreMatrices(d, out, m + 9 * i);
    // Finite angles give entries that are sums of products of sines and cosines (|x| <= 3):
    // the non-finite outputs are exactly the `bad` lanes.
    nonfinite += hn::CountTrue(d, bad);
  }
  return {i, nonfinite};
}

template <class T>
detail::KernelCount EulerToMatrix(const T* angles, std::size_t n, const detail::AxisParams& p,
                                  T* m) {
  const int first = p.intrinsic ? 0 : 2;
  const int al = p.axis[first], am = p.axis[1], ar = p.axis[2 - first];
  switch (9 * al + 3 * am + ar) {
    // The cases are macro calls, which clang-format cannot lay out.
    // clang-format off
#define GIMBAL_E2M_SHAPE(L, M, R) \
  case 9 * L + 3 * M + R:         \
    return EulerToMatrixShape<T, L, M, R>(angles, n, first, m);
    GIMBAL_E2M_SHAPE(0, 1, 0) GIMBAL_E2M_SHAPE(0, 1, 2) GIMBAL_E2M_SHAPE(0, 2, 0)
    GIMBAL_E2M_SHAPE(0, 2, 1) GIMBAL_E2M_SHAPE(1, 0, 1) GIMBAL_E2M_SHAPE(1, 0, 2)
    GIMBAL_E2M_SHAPE(1, 2, 0) GIMBAL_E2M_SHAPE(1, 2, 1) GIMBAL_E2M_SHAPE(2, 0, 1)
    GIMBAL_E2M_SHAPE(2, 0, 2) GIMBAL_E2M_SHAPE(2, 1, 0) GIMBAL_E2M_SHAPE(2, 1, 2)
#undef GIMBAL_E2M_SHAPE
    default: return {0, 0};  // not a convention: the scalar path takes all of it
    // clang-format on
  }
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

// SIMD kernels: rotation matrix -> Euler angles and quaternion -> Euler angles, all 24
// conventions. Each lane repeats gimbal::to_euler (convert/matrix_to_euler.hpp) operation by
// operation: the convention's signed permutation M = Q R Q^T is uniform across lanes, so it is
// folded into which entries are loaded and with which sign (EulerParams), and one solver per
// canonical case (Tait-Bryan, proper) serves every convention. h and the lock test are the
// same IEEE operations as the scalar code (this file is compiled with -ffp-contract=off), so
// every lane takes the scalar's gimbal-lock decision bit for bit; the angles differ from the
// scalar ones only through the vector atan2 (atan2-inl.hpp) against glibc's (each within 1 ulp
// of the correctly rounded value).

// foreach_target.h comes first (Highway's per-target re-inclusion of this file).
// clang-format off
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "kernel_matrix_to_euler.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
// clang-format on

#include <limits>

#include "hwy/highway.h"
#include "simd-inl.hpp"

HWY_BEFORE_NAMESPACE();
namespace gimbal::batch::HWY_NAMESPACE {

#if GIMBAL_BATCH_SIMD

/// What detail::solve_canonical computes before its three atan2 calls, for Lanes(d) elements:
/// their arguments (b, a, c) and the lock mask. EulerFinish takes the angles from there.
template <class D, class V = hn::Vec<D>>
struct EulerSetup {
  V ys[3], xs[3];
  hn::Mask<D> lock;
  bool any_lock;
};

template <bool kProper, class D, class V = hn::Vec<D>>
HWY_INLINE EulerSetup<D> EulerPrepare(D d, const V (&M)[detail::kNumCanonical],
                                      const detail::EulerParams<hn::TFromD<D>>& p) {
  using namespace detail;
  using T = hn::TFromD<D>;
  const V zero = hn::Zero(d), one = hn::Set(d, T(1));
  // (ya, xa) = h * (sin a, cos a).
  const V ya = kProper ? M[kM10] : hn::Neg(M[kM12]);
  const V xa = kProper ? hn::Neg(M[kM20]) : M[kM22];
  const V h = hn::Sqrt(hn::Add(hn::Mul(ya, ya), hn::Mul(xa, xa)));
  const auto lock = hn::Le(h, hn::Set(d, p.tolerance));  // false for NaN, as in the scalar
  const bool any_lock = !hn::AllFalse(d, lock);
  // The alternate solution (branch -1) exists only away from lock; at lock to_euler returns the
  // primary one as the alternate, so those lanes keep branch +1.
  const V branch = p.alternate ? hn::IfThenElse(lock, one, hn::Neg(one)) : one;
  const V bh = hn::Mul(branch, h);
  const V bya = hn::Mul(branch, ya), bxa = hn::Mul(branch, xa);
  V ca = bxa;  // h (cos a, sin a): atan2 below ignores the factor h, as in the scalar
  V sa = bya;
  if (any_lock && p.first_zero) {  // a = 0 at lock
    ca = hn::IfThenElse(lock, one, ca);
    sa = hn::IfThenElse(lock, zero, sa);
  }
  // Rows 1 and 2 of h N, N = Rx(-a) M; N is Ry(b) Rz(c) or Ry(b) Rx(c).
  V cy, cx;
  if (kProper) {
    cx = hn::Add(hn::Mul(ca, M[kM11]), hn::Mul(sa, M[kM21]));           // n11
    cy = hn::Neg(hn::Add(hn::Mul(ca, M[kM12]), hn::Mul(sa, M[kM22])));  // -n12
  } else {
    cy = hn::Add(hn::Mul(ca, M[kM10]), hn::Mul(sa, M[kM20]));  // n10
    cx = hn::Add(hn::Mul(ca, M[kM11]), hn::Mul(sa, M[kM21]));  // n11
  }
  // The three angles' atan2 arguments: b, a, c.
  return {{kProper ? bh : M[kM02], bya, cy}, {kProper ? M[kM00] : bh, bxa, cx}, lock, any_lock};
}

/// The rest of solve_canonical and the to_user step of to_euler from the three atan2 results
/// (b, a, c); stores the angles (and flags). Returns how many lanes got a non-finite angle.
template <bool kProper, class D, class V = hn::Vec<D>>
HWY_INLINE std::size_t EulerFinish(D d, const V (&M)[detail::kNumCanonical],
                                   const detail::EulerParams<hn::TFromD<D>>& p,
                                   const EulerSetup<D>& st, const V (&angles)[3], hn::Mask<D> bad,
                                   hn::TFromD<D>* out, std::uint8_t* flags) {
  using namespace detail;
  using T = hn::TFromD<D>;
  const V zero = hn::Zero(d);
  const auto lock = st.lock;
  const bool any_lock = st.any_lock;
  const V b = angles[0];
  V a = angles[1], c = angles[2];
  if (any_lock) {
    if (p.first_zero) {
      a = hn::IfThenElse(lock, zero, a);
    } else {
      // c = 0: M = Rx(a) Ry(b) in both cases, so m21 = sin a and m11 = cos a.
      a = hn::IfThenElse(lock, Atan2(d, M[kM21], M[kM11]), a);
      c = hn::IfThenElse(lock, zero, c);
    }
  }

  const V nan = hn::Set(d, std::numeric_limits<T>::quiet_NaN());
  const V A = hn::IfThenElse(bad, nan, NoMinusPi(d, a));
  // The primary solution's b is atan2(y, h) (Tait-Bryan) or atan2(h, x) (proper) with
  // h = sqrt(...) >= +0: in [-pi/2, pi/2] or [0, pi], never -pi, nor is middle_sign b
  // (middle_sign is -1 only for Tait-Bryan conventions): no_minus_pi is the identity there.
  const V sb = hn::Mul(hn::Set(d, p.middle_sign), p.alternate ? NoMinusPi(d, b) : b);
  const V B = hn::IfThenElse(bad, nan, p.alternate ? NoMinusPi(d, sb) : sb);
  const V C = hn::IfThenElse(bad, nan, NoMinusPi(d, c));
  if (p.reversed)
    hn::StoreInterleaved3(C, B, A, d, out);
  else
    hn::StoreInterleaved3(A, B, C, d, out);
  if (flags) StoreFlags(d, hn::AndNot(bad, lock), flags);
  // Each angle is an atan2 (|x| <= pi) or NaN: the sum finds the NaN lanes.
  return hn::CountTrue(d, hn::IsNaN(hn::Add(hn::Add(A, B), C)));
}

/// detail::solve_canonical + the to_user step of to_euler, on Lanes(d) elements at once.
/// M holds the signed canonical entries; `bad` marks lanes with a NaN input (all-NaN output).
/// Returns how many lanes got a non-finite angle.
template <bool kProper, class D, class V = hn::Vec<D>>
HWY_INLINE std::size_t SolveAndStore(D d, const V (&M)[detail::kNumCanonical],
                                     const detail::EulerParams<hn::TFromD<D>>& p, hn::Mask<D> bad,
                                     hn::TFromD<D>* out, std::uint8_t* flags) {
  const EulerSetup<D> st = EulerPrepare<kProper>(d, M, p);
  V angles[3];
  Atan2(d, st.ys, st.xs, angles);
  return EulerFinish<kProper>(d, M, p, st, angles, bad, out, flags);
}

/// SolveAndStore for two vectors of elements (at out and out + 3 Lanes(d)): their six atan2
/// side by side, so that the chains interleave (the one-vector kernel is latency-bound). Every
/// lane gets the value SolveAndStore gives it (Atan2's path never changes a lane's result).
template <bool kProper, class D, class V = hn::Vec<D>>
HWY_INLINE std::size_t SolveAndStore2(D d, const V (&M0)[detail::kNumCanonical],
                                      const V (&M1)[detail::kNumCanonical],
                                      const detail::EulerParams<hn::TFromD<D>>& p, hn::Mask<D> bad0,
                                      hn::Mask<D> bad1, hn::TFromD<D>* out, std::uint8_t* flags) {
  const std::size_t N = hn::Lanes(d);
  const EulerSetup<D> s0 = EulerPrepare<kProper>(d, M0, p);
  const EulerSetup<D> s1 = EulerPrepare<kProper>(d, M1, p);
  const V ys[6] = {s0.ys[0], s0.ys[1], s0.ys[2], s1.ys[0], s1.ys[1], s1.ys[2]};
  const V xs[6] = {s0.xs[0], s0.xs[1], s0.xs[2], s1.xs[0], s1.xs[1], s1.xs[2]};
  V angles[6];
  Atan2(d, ys, xs, angles);
  const V a0[3] = {angles[0], angles[1], angles[2]}, a1[3] = {angles[3], angles[4], angles[5]};
  return EulerFinish<kProper>(d, M0, p, s0, a0, bad0, out, flags) +
         EulerFinish<kProper>(d, M1, p, s1, a1, bad1, out + 3 * N, flags ? flags + N : nullptr);
}

template <class T, bool kProper>
detail::KernelCount MatrixToEulerImpl(const T* m, std::size_t n, const detail::EulerParams<T>& p,
                                      T* angles, std::uint8_t* flags) {
  using namespace detail;
  const hn::ScalableTag<T> d;
  using V = hn::Vec<decltype(d)>;
  const std::size_t N = hn::Lanes(d);
  V sign[kNumCanonical];
  for (int e = 0; e < kNumCanonical; ++e) sign[e] = hn::Set(d, p.sign[e]);
  std::size_t i = 0, nonfinite = 0;
  // The signed canonical entries of the block at `at` and its bad-input mask.
  const auto load = [&](std::size_t at, V(&M)[kNumCanonical]) GIMBAL_BATCH_LAMBDA_INLINE {
    V R[9];
    LoadMatrices(d, m + 9 * at, R);
    // NaN (or Inf) in any of the 9 inputs -> NaN, also in the entries the solver never reads.
    auto bad = NonFinite(d, R);
    if (p.checks.rotation) bad = hn::Or(bad, NotRotation(d, R, p.checks.rotation_tolerance));
    for (int e = 0; e < kNumCanonical; ++e) M[e] = hn::Mul(sign[e], R[p.index[e]]);
    return bad;
  };
  // Two vectors per step, their six atan2 side by side (SolveAndStore2).
  for (; i + 2 * N <= n; i += 2 * N) {
    V M0[kNumCanonical], M1[kNumCanonical];
    const auto bad0 = load(i, M0);
    const auto bad1 = load(i + N, M1);
    nonfinite += SolveAndStore2<kProper>(d, M0, M1, p, bad0, bad1, angles + 3 * i,
                                         flags ? flags + i : nullptr);
  }
  for (; i + N <= n; i += N) {
    V M[kNumCanonical];
    const auto bad = load(i, M);
    nonfinite += SolveAndStore<kProper>(d, M, p, bad, angles + 3 * i, flags ? flags + i : nullptr);
  }
  return {i, nonfinite};
}

template <class T>
detail::KernelCount MatrixToEuler(const T* m, std::size_t n, const detail::EulerParams<T>& p,
                                  T* angles, std::uint8_t* flags) {
  return p.proper ? MatrixToEulerImpl<T, true>(m, n, p, angles, flags)
                  : MatrixToEulerImpl<T, false>(m, n, p, angles, flags);
}

template <class T, bool kProper>
detail::KernelCount QuaternionToEulerImpl(const T* q, std::size_t n, bool xyzw,
                                          const detail::EulerParams<T>& p, T* angles,
                                          std::uint8_t* flags) {
  using namespace detail;
  const hn::ScalableTag<T> d;
  using V = hn::Vec<decltype(d)>;
  const std::size_t N = hn::Lanes(d);
  std::size_t i = 0, nonfinite = 0;
  // The signed canonical entries of the block at `at` (through its matrix) and its bad mask.
  const auto load = [&](std::size_t at, V(&M)[kNumCanonical]) GIMBAL_BATCH_LAMBDA_INLINE {
    V w, x, y, z;
    LoadQuats(d, q + 4 * at, xyzw, w, x, y, z);
    auto bad = NonFinite(d, w, x, y, z);
    if (p.checks.unit) bad = hn::Or(bad, NotUnit(d, w, x, y, z, p.checks.unit_tolerance));
    V r[9];
    QuaternionToMatrix(d, w, x, y, z, r);
    for (int e = 0; e < kNumCanonical; ++e) M[e] = hn::Mul(hn::Set(d, p.sign[e]), r[p.index[e]]);
    return bad;
  };
  for (; i + 2 * N <= n; i += 2 * N) {
    V M0[kNumCanonical], M1[kNumCanonical];
    const auto bad0 = load(i, M0);
    const auto bad1 = load(i + N, M1);
    nonfinite += SolveAndStore2<kProper>(d, M0, M1, p, bad0, bad1, angles + 3 * i,
                                         flags ? flags + i : nullptr);
  }
  for (; i + N <= n; i += N) {
    V M[kNumCanonical];
    const auto bad = load(i, M);
    nonfinite += SolveAndStore<kProper>(d, M, p, bad, angles + 3 * i, flags ? flags + i : nullptr);
  }
  return {i, nonfinite};
}

template <class T>
detail::KernelCount QuaternionToEuler(const T* q, std::size_t n, bool xyzw,
                                      const detail::EulerParams<T>& p, T* angles,
                                      std::uint8_t* flags) {
  return p.proper ? QuaternionToEulerImpl<T, true>(q, n, xyzw, p, angles, flags)
                  : QuaternionToEulerImpl<T, false>(q, n, xyzw, p, angles, flags);
}

void FillEuler(detail::KernelTable& t) {
  t.d.matrix_to_euler = &MatrixToEuler<double>;
  t.f.matrix_to_euler = &MatrixToEuler<float>;
  t.d.quaternion_to_euler = &QuaternionToEuler<double>;
  t.f.quaternion_to_euler = &QuaternionToEuler<float>;
}

#else
void FillEuler(detail::KernelTable&) {}
#endif  // GIMBAL_BATCH_SIMD

}  // namespace gimbal::batch::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include "fill_table.hpp"
GIMBAL_BATCH_DEFINE_FILL(fill_euler_kernels, FillEuler)
#endif

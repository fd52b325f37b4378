// SIMD kernel: Euler angles -> unit quaternion, all 24 conventions. Each lane repeats
// gimbal::to_quaternion(EulerAngles) (convert/euler_quaternion.hpp): the three elementary
// quaternions (cos t/2, sin t/2 on the axis, exact zeros elsewhere), the two Hamilton products
// of Quaternion::operator* in full and in the same order, then canonical(); it differs from the
// scalar result only through the vector sin and cos (SinCos3, simd-inl.hpp) against glibc's
// sin and cos (each within 1 ulp of the correctly rounded value).

// foreach_target.h comes first (Highway's per-target re-inclusion of this file).
// clang-format off
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "kernel_euler_to_quaternion.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
// clang-format on

#include <limits>

#include "hwy/highway.h"
#include "simd-inl.hpp"

HWY_BEFORE_NAMESPACE();
namespace gimbal::batch::HWY_NAMESPACE {

#if GIMBAL_BATCH_SIMD

template <class V>
struct QuatV {
  V w, x, y, z;
};

/// Quaternion::operator* lane-wise (Hamilton), term order as in quaternion.hpp.
template <class V>
HWY_INLINE QuatV<V> Hamilton(const QuatV<V>& a, const QuatV<V>& b) {
  using hn::Add;
  using hn::Mul;
  using hn::Sub;
  return {Sub(Sub(Sub(Mul(a.w, b.w), Mul(a.x, b.x)), Mul(a.y, b.y)), Mul(a.z, b.z)),
          Sub(Add(Add(Mul(a.w, b.x), Mul(a.x, b.w)), Mul(a.y, b.z)), Mul(a.z, b.y)),
          Add(Add(Sub(Mul(a.w, b.y), Mul(a.x, b.z)), Mul(a.y, b.w)), Mul(a.z, b.x)),
          Add(Sub(Add(Mul(a.w, b.z), Mul(a.x, b.y)), Mul(a.y, b.x)), Mul(a.z, b.w))};
}

template <class T>
detail::KernelCount EulerToQuaternion(const T* angles, std::size_t n, const detail::AxisParams& p,
                                      bool xyzw, T* q) {
  const hn::ScalableTag<T> d;
  using V = hn::Vec<decltype(d)>;
  const std::size_t N = hn::Lanes(d);
  const V zero = hn::Zero(d), half = hn::Set(d, T(0.5));
  const V nan = hn::Set(d, std::numeric_limits<T>::quiet_NaN());
  std::size_t i = 0, nonfinite = 0;
  for (; i + N <= n; i += N) {
    V t[3];
    hn::LoadInterleaved3(d, angles + 3 * i, t[0], t[1], t[2]);
    const auto bad = NonFinite(d, t);
    QuatV<V> e[3];
    V s[3], c[3];
    // radians / 2: the same (exact) halving. Non-finite lanes get 0 so that they do not
    // send the whole vector down the slower path (see kernel_euler_to_matrix.cpp).
    for (int k = 0; k < 3; ++k) t[k] = hn::IfThenElse(bad, zero, hn::Mul(t[k], half));
    SinCos3(t, s, c);
    for (int k = 0; k < 3; ++k)
      e[k] = {c[k], p.axis[k] == 0 ? s[k] : zero, p.axis[k] == 1 ? s[k] : zero,
              p.axis[k] == 2 ? s[k] : zero};
    QuatV<V> r =
        p.intrinsic ? Hamilton(e[0], Hamilton(e[1], e[2])) : Hamilton(e[2], Hamilton(e[1], e[0]));
    Canonicalize(d, r.w, r.x, r.y, r.z);
    r = {hn::IfThenElse(bad, nan, r.w), hn::IfThenElse(bad, nan, r.x),
         hn::IfThenElse(bad, nan, r.y), hn::IfThenElse(bad, nan, r.z)};
    StoreQuats(d, r.w, r.x, r.y, r.z, xyzw, q + 4 * i);
    // Finite angles give products of sines and cosines (|x| <= 1): the non-finite outputs are
    // exactly the `bad` lanes.
    nonfinite += hn::CountTrue(d, bad);
  }
  return {i, nonfinite};
}

void FillEulerToQuaternion(detail::KernelTable& t) {
  t.d.euler_to_quaternion = &EulerToQuaternion<double>;
  t.f.euler_to_quaternion = &EulerToQuaternion<float>;
}

#else
void FillEulerToQuaternion(detail::KernelTable&) {}
#endif  // GIMBAL_BATCH_SIMD

}  // namespace gimbal::batch::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include "fill_table.hpp"
GIMBAL_BATCH_DEFINE_FILL(fill_euler_to_quaternion_kernels, FillEulerToQuaternion)
#endif

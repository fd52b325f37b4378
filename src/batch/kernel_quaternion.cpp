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
#include <type_traits>

#include "hwy/highway.h"
#include "simd-inl.hpp"

HWY_BEFORE_NAMESPACE();
namespace gimbal::batch::HWY_NAMESPACE {

#if GIMBAL_BATCH_SIMD

/// Vectors of matrices per step in MatrixToQuaternion (MatrixToQuaternionLanesK): two chains
/// side by side.
constexpr int kMatrixToQuaternionStep = 2;

template <class T>
detail::KernelCount MatrixToQuaternion(const T* m, std::size_t n, bool xyzw,
                                       const detail::InputChecks<T>& checks, T* q) {
  const hn::ScalableTag<T> d;
  using V = hn::Vec<decltype(d)>;
  const std::size_t N = hn::Lanes(d);
  const V nan = hn::Set(d, std::numeric_limits<T>::quiet_NaN());
  std::size_t i = 0, nonfinite = 0;
  // K vectors from element i: load, check, convert side by side, store.
  const auto step = [&](auto k_const) GIMBAL_BATCH_LAMBDA_INLINE {
    constexpr int K = decltype(k_const)::value;
    V R[K][9], w[K], x[K], y[K], z[K];
    hn::Mask<decltype(d)> bad[K];
    for (int k = 0; k < K; ++k) {
      LoadMatrices(d, m + 9 * (i + k * N), R[k]);
      bad[k] = NonFinite(d, R[k]);
      if (checks.rotation) bad[k] = hn::Or(bad[k], NotRotation(d, R[k], checks.rotation_tolerance));
    }
    MatrixToQuaternionLanesK<K>(d, R, w, x, y, z);  // simd-inl.hpp
    for (int k = 0; k < K; ++k) {
      w[k] = hn::IfThenElse(bad[k], nan, w[k]);
      x[k] = hn::IfThenElse(bad[k], nan, x[k]);
      y[k] = hn::IfThenElse(bad[k], nan, y[k]);
      z[k] = hn::IfThenElse(bad[k], nan, z[k]);
      StoreQuats(d, w[k], x[k], y[k], z[k], xyzw, q + 4 * (i + k * N));
      // Each component is in [-1, 1] after the division by the norm, or NaN: the sum finds
      // them.
      nonfinite += hn::CountTrue(d, hn::IsNaN(hn::Add(hn::Add(w[k], x[k]), hn::Add(y[k], z[k]))));
    }
  };
  for (; i + kMatrixToQuaternionStep * N <= n; i += kMatrixToQuaternionStep * N)
    step(std::integral_constant<int, kMatrixToQuaternionStep>());
  for (; i + N <= n; i += N) step(std::integral_constant<int, 1>());
  return {i, nonfinite};
}

template <class T>
detail::KernelCount QuaternionToMatrixKernel(const T* q, std::size_t n, bool xyzw,
                                             const detail::InputChecks<T>& checks, T* m) {
  const hn::ScalableTag<T> d;
  using V = hn::Vec<decltype(d)>;
  const V nan = hn::Set(d, std::numeric_limits<T>::quiet_NaN());
  // 72 bytes out per 32 in: large outputs go out with non-temporal stores (StreamBlocks).
  return StreamBlocks<9>(d, n, m, [&](std::size_t i, T* dst) GIMBAL_BATCH_LAMBDA_INLINE {
    V w, x, y, z;
    LoadQuats(d, q + 4 * i, xyzw, w, x, y, z);
    auto bad = NonFinite(d, w, x, y, z);
    if (checks.unit) bad = hn::Or(bad, NotUnit(d, w, x, y, z, checks.unit_tolerance));
    V r[9];
    QuaternionToMatrix(d, w, x, y, z, r);
    for (int k = 0; k < 9; ++k) r[k] = hn::IfThenElse(bad, nan, r[k]);
    StoreMatrices(d, r, dst);
    // Huge finite components overflow the products: test every entry.
    return static_cast<std::size_t>(hn::CountTrue(d, NonFinite(d, r)));
  });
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

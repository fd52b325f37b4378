#pragma once
// Shared by the tests/guarantees/ suites: double and float typed tests, special values,
// long-double widening. Every test here backs a line of docs/guarantees.md.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "gimbal/gimbal.hpp"
#include "gimbal_test/support.hpp"

namespace gimbal::test {

using ScalarTypes = ::testing::Types<double, float>;

struct ScalarName {
  template <class T>
  static std::string GetName(int) {
    return sizeof(T) >= 8 ? "double" : "float";
  }
};

template <class T>
constexpr T kNaN = std::numeric_limits<T>::quiet_NaN();
template <class T>
constexpr T kInf = std::numeric_limits<T>::infinity();
template <class T>
constexpr T kEps = std::numeric_limits<T>::epsilon();

template <class T>
Mat3<LD> widen(const Mat3<T>& a) {
  return cast_matrix<LD>(a);
}
template <class T>
EulerAngles<LD> widen(const EulerAngles<T>& e) {
  return {e.convention, e.first, e.second, e.third};
}
template <class T>
Quaternion<LD> widen(const Quaternion<T>& q) {
  return Quaternion<LD>::from_wxyz(q.w(), q.x(), q.y(), q.z());
}

/// max(acc, v), NaN once either is NaN (std::fmax would drop it and hide a NaN result).
inline LD worse(LD acc, LD v) {
  return std::isnan(acc) || std::isnan(v) ? std::numeric_limits<LD>::quiet_NaN() : std::max(acc, v);
}

/// max |M^T M - I| and |det M - 1| of a T matrix, computed in long double.
template <class T>
LD orthogonality_ld(const Mat3<T>& m) {
  const Mat3<LD> a = widen(m);
  const Mat3<LD> g = a.transpose() * a;
  LD worst = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) worst = worse(worst, std::abs(g(i, j) - (i == j ? 1 : 0)));
  return worst;
}
template <class T>
LD det_error_ld(const Mat3<T>& m) {
  return std::abs(determinant(widen(m)) - 1);
}

template <class T>
bool all_nan(const Mat3<T>& m) {
  for (T v : m.m)
    if (!std::isnan(v)) return false;
  return true;
}
template <class T>
bool any_nan(const Mat3<T>& m) {
  for (T v : m.m)
    if (std::isnan(v)) return true;
  return false;
}
template <class T>
bool all_nan(const EulerAngles<T>& e) {
  return std::isnan(e.first) && std::isnan(e.second) && std::isnan(e.third);
}
template <class T>
bool all_finite(const EulerAngles<T>& e) {
  return std::isfinite(e.first) && std::isfinite(e.second) && std::isfinite(e.third);
}
template <class T>
int nan_count(const Quaternion<T>& q) {
  int n = 0;
  for (T v : q.to_wxyz()) n += std::isnan(v) ? 1 : 0;
  return n;
}

/// The identity with entry k (row-major) replaced by v.
template <class T>
Mat3<T> identity_with(std::size_t k, T v) {
  Mat3<T> m = Mat3<T>::identity();
  m.m[k] = v;
  return m;
}

/// A rotation far from gimbal lock in all 24 conventions, with entry k replaced by v.
template <class T>
Mat3<T> generic_with(std::size_t k, T v) {
  Mat3<T> m = to_matrix(EulerAngles<T>{Convention::zyx_intrinsic(), T(0.3), T(-0.7), T(1.1)});
  m.m[k] = v;
  return m;
}

/// Distance between quaternions up to sign (max norm), NaN when either has a NaN component.
/// (support.hpp's quat_distance uses std::fmax, which drops NaN: it reports 0 for a NaN
/// quaternion, so it cannot back a claim about bad input.)
template <class T>
LD strict_quat_distance(const Quaternion<T>& p, const Quaternion<LD>& q) {
  const auto a = p.to_wxyz();
  const auto b = q.to_wxyz();
  LD dm = 0, dp = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    if (std::isnan(a[i]) || std::isnan(b[i])) return std::numeric_limits<LD>::quiet_NaN();
    dm = std::max(dm, std::abs(static_cast<LD>(a[i]) - b[i]));
    dp = std::max(dp, std::abs(static_cast<LD>(a[i]) + b[i]));
  }
  return std::min(dm, dp);
}
template <class T>
LD strict_quat_distance(const Quaternion<T>& p, const Quaternion<T>& q) {
  return strict_quat_distance(p, Quaternion<LD>::from_wxyz(q.w(), q.x(), q.y(), q.z()));
}

}  // namespace gimbal::test

/// Same rotation up to sign within a max-norm tolerance; fails for NaN components.
#define EXPECT_SAME_QUATERNION(q, q_ref, tolerance) \
  EXPECT_LE(::gimbal::test::strict_quat_distance((q), (q_ref)), (tolerance))

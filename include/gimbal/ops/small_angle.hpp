#pragma once
// Small-angle approximations of Euler-angle rotation matrices ([1], sec. 4), for every
// convention, with an error function and an a-priori error bound (docs/toolkit.md,
// "Small angles").
//
// Notation. Write the exact matrix as a product of three factors, left to right,
//   R = F1 F2 F3,  F_k = exp(s_k K_k),  K_k = [e_k]x  (the unit axis of factor k),
// where (s_1, s_2, s_3) are the user's angles in factor order: (first, second, third) for an
// intrinsic convention, (third, second, first) for an extrinsic one (euler_to_matrix.hpp).
// Rodrigues: exp(s K) = I + sin(s) K + (1 - cos(s)) K^2.
//
//   second order  A2 = (I + s_1 K_1)(I + s_2 K_2)(I + s_3 K_3)   (cos ~ 1, sin ~ s, every
//                 product of angles kept: the form of [1], e.g. its 1 + phi theta psi entry);
//   first order   A1 = I + [s_1 e_1 + s_2 e_2 + s_3 e_3]x         (products dropped too).
//
// A1 depends only on the sum of angle * axis, so it is the same matrix for every convention
// that pairs the same angle with the same axis (erratum E2 of [1], docs/seed-errata.md: ZYX
// and XYZ agree).
//
// Accuracy. Both forms are off by O(s^2): cos ~ 1 drops (1 - cos s) K^2 ~ s^2/2 K^2 in every
// factor, so halving all angles divides the error of *both* forms by about 4. The name
// "second order" refers to the products of angles the form keeps, not to its error; it is
// smaller than first order's by the cross terms s_i s_j K_i K_j, not by a power of s.
//
// Bounds (Frobenius norm, exact arithmetic; proof in docs/toolkit.md):
//   E(s)   = |exp(sK) - (I + sK)|_F = sqrt(2) sqrt((s - sin s)^2 + (1 - cos s)^2)
//          <= (s^2 / sqrt 2) sqrt(1 + s^2/9)                              =: e(s)
//   |A2 - R|_F <= e(s_1) + n(s_1) e(s_2) + n(s_1) n(s_2) e(s_3),  n(s) = sqrt(1 + s^2)
//            (telescoping A2 - R = sum_k A_1..A_{k-1} (A_k - F_k) F_{k+1}..F_3, with
//             |A_k|_2 = n(s_k), |F_k|_2 = 1, |XY|_F <= |X|_2 |Y|_F)
//   |A1 - R|_F <= |A2 - R|_F + sum_{i<j} w_ij |s_i s_j| + sqrt(2) |s_1 s_2 s_3|,
//            w_ij = |K_i K_j|_F = sqrt(1 + (e_i . e_j)^2): 1 for different axes, sqrt(2) for
//            the repeated axis of a proper Euler convention.
//   Taylor (tighter when the quadratic terms partly cancel): |A - R|_F <= |Q|_F +
//            sqrt(2) sigma^3/6 e^sigma, sigma = sum |s_k|, Q the quadratic part of R - A.
//   small_angle_error_bound returns the smaller of the two.

#include <cmath>
#include <limits>

#include "gimbal/convert/euler_to_matrix.hpp"
#include "gimbal/core/euler_angles.hpp"
#include "gimbal/core/mat3.hpp"
#include "gimbal/ops/skew.hpp"

namespace gimbal {

namespace detail {

/// The three factors of to_matrix(e), left to right: axis and angle of each.
template <class T>
struct SmallAngleFactors {
  Axis axis[3];
  T angle[3];
};

template <class T>
[[nodiscard]] constexpr SmallAngleFactors<T> factor_order(const EulerAngles<T>& e) noexcept {
  const auto& a = e.convention.axes;
  if (e.convention.is_intrinsic()) return {{a[0], a[1], a[2]}, {e.first, e.second, e.third}};
  return {{a[2], a[1], a[0]}, {e.third, e.second, e.first}};
}

/// e(s) above: an upper bound on |exp(sK) - (I + sK)|_F for a unit axis, valid for every s.
template <class T>
[[nodiscard]] inline T small_angle_factor_bound(T s) noexcept {
  const T s2 = s * s;
  return s2 / std::sqrt(T(2)) * std::sqrt(T(1) + s2 / T(9));
}

}  // namespace detail

/// First-order small-angle matrix I + [sum_i angle_i e_{axis_i}]x ([1], sec. 4, corrected
/// by erratum E2). The same for every convention and frame; angles in radians. Error O(|angles|^2):
/// see small_angle_error_bound.
template <class T>
[[nodiscard]] constexpr Mat3<T> small_angle_matrix_first_order(const EulerAngles<T>& e) noexcept {
  Vec3<T> w{};
  const auto& a = e.convention.axes;
  w[index(a[0])] += e.first;
  w[index(a[1])] += e.second;
  w[index(a[2])] += e.third;
  return Mat3<T>::identity() + skew(w);
}

/// The "second-order" small-angle matrix of [1]: the product of (I + angle K_axis) in the
/// order of to_matrix(e) (intrinsic a1 a2 a3: factor 1 first; extrinsic: factor 3 first),
/// i.e. cos ~ 1 and sin ~ angle with every product of angles kept. For the ZYX of [1],
/// R = Rz(psi) Ry(theta) Rx(phi) becomes
/// [[1, phi theta - psi, theta + phi psi], [psi, 1 + phi theta psi, theta psi - phi],
///  [-theta, phi, 1]] (erratum E2). Error still O(|angles|^2) (cos ~ 1 drops s^2/2).
template <class T>
[[nodiscard]] constexpr Mat3<T> small_angle_matrix_second_order(const EulerAngles<T>& e) noexcept {
  const auto f = detail::factor_order(e);
  Mat3<T> out = Mat3<T>::identity();
  for (int k = 0; k < 3; ++k)
    out = out * (Mat3<T>::identity() + f.angle[k] * skew(unit_vector<T>(f.axis[k])));
  return out;
}

/// Frobenius distance between the small-angle matrix of `order` (1 or 2) and the exact
/// to_matrix(e), computed in T (so it adds rounding of a few eps to the true distance).
/// Any other order gives NaN.
template <class T>
[[nodiscard]] inline T small_angle_error(const EulerAngles<T>& e, int order) noexcept {
  if (order == 1) return frobenius_distance(small_angle_matrix_first_order(e), to_matrix(e));
  if (order == 2) return frobenius_distance(small_angle_matrix_second_order(e), to_matrix(e));
  return std::numeric_limits<T>::quiet_NaN();
}

/// An a-priori upper bound on small_angle_error(e, order) in exact arithmetic, valid for all
/// angles (useful when they are small); evaluated in T, so itself rounded by a few eps
/// (relative). The smaller of two bounds (header comment, docs/toolkit.md):
///   telescoping: leading term sum_k s_k^2 / sqrt(2) (order 2), plus the sum of |s_i s_j|
///                (order 1);
///   Taylor:      |Q|_F + sqrt(2) sigma^3 / 6 e^sigma, sigma = sum |s_k|, Q the exact
///                quadratic part of R - A (order 2: sum s_k^2 / 2 K_k^2; order 1: that plus
///                sum_{i<j} s_i s_j K_i K_j), so the bound is tight to 1 + O(sigma).
/// Any other order gives NaN.
template <class T>
[[nodiscard]] inline T small_angle_error_bound(const EulerAngles<T>& e, int order) noexcept {
  if (order != 1 && order != 2) return std::numeric_limits<T>::quiet_NaN();
  const auto f = detail::factor_order(e);
  const T s1 = f.angle[0], s2 = f.angle[1], s3 = f.angle[2];
  const T n1 = std::sqrt(T(1) + s1 * s1), n2 = std::sqrt(T(1) + s2 * s2);
  T telescoping = detail::small_angle_factor_bound(s1) + n1 * detail::small_angle_factor_bound(s2) +
                  n1 * n2 * detail::small_angle_factor_bound(s3);
  if (order == 1) {
    const T w13 = f.axis[0] == f.axis[2] ? std::sqrt(T(2)) : T(1);
    telescoping += std::abs(s1 * s2) + std::abs(s2 * s3) + w13 * std::abs(s1 * s3) +
                   std::sqrt(T(2)) * std::abs(s1 * s2 * s3);
  }
  // Taylor: R = prod_k sum_n (s_k K_k)^n / n!; every product of K's has spectral norm <= 1
  // and Frobenius norm <= sqrt(2), so the terms of total degree >= 3 sum to at most
  // sqrt(2) (e^sigma - 1 - sigma - sigma^2/2) <= sqrt(2) sigma^3 / 6 e^sigma.
  Mat3<T> K[3];
  for (int k = 0; k < 3; ++k) K[k] = skew(unit_vector<T>(f.axis[k]));
  Mat3<T> Q{};
  for (int k = 0; k < 3; ++k) Q = Q + (f.angle[k] * f.angle[k] / T(2)) * (K[k] * K[k]);
  if (order == 1)
    for (int i = 0; i < 3; ++i)
      for (int j = i + 1; j < 3; ++j) Q = Q + (f.angle[i] * f.angle[j]) * (K[i] * K[j]);
  const T sigma = std::abs(s1) + std::abs(s2) + std::abs(s3);
  const T taylor = frobenius_distance(Q, Mat3<T>{}) +
                   std::sqrt(T(2)) * sigma * sigma * sigma / T(6) * std::exp(sigma);
  return std::fmin(telescoping, taylor);
}

/// First-order inverse for a near-identity rotation R: w = vee(R) (the skew part, so R need
/// not be exactly a rotation), then each angle is the component of w along its axis.
/// Tait-Bryan: exact inverse of small_angle_matrix_first_order, and within O(|angles|^2) of
/// to_euler for the exact matrix. Proper Euler (first axis = third axis): near identity these
/// conventions sit at gimbal lock (middle angle 0), so only first + third is determined; as in
/// to_euler's default split the third angle is set to 0 and the first carries the sum. The
/// component of w along the axis the convention never uses cannot be written with small
/// proper-Euler angles and is dropped. Angles in radians; meaningful only for |w| << 1.
template <class T>
[[nodiscard]] constexpr EulerAngles<T> small_angle_from_matrix(const Mat3<T>& R,
                                                               const Convention& c) noexcept {
  const Vec3<T> w = vee(R);
  EulerAngles<T> out{c, w[index(c.axes[0])], w[index(c.axes[1])], T(0)};
  if (!c.is_proper()) out.third = w[index(c.axes[2])];
  return out;
}

}  // namespace gimbal

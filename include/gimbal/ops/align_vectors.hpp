#pragma once
// Attitude from weighted vector pairs (Wahba's problem, what SciPy's Rotation.align_vectors
// solves): the rotation R minimising sum_i w_i |a_i - R b_i|^2, its residual and its
// sensitivity, plus the primary-pair variant. docs/series.md, "Align vectors".
//
// Method: Davenport's q-method (Markley & Mortari, "Quaternion attitude estimation using
// vector observations", J. Astronautical Sciences 48, 2000). With B = sum_i w_i a_i b_i^T,
// sum_i w_i a_i . (R b_i) = trace(B^T R) = q^T K q for the symmetric 4x4 K of
// nearest_rotation (rotation_check.hpp), so R is the rotation of K's dominant eigenvector
// (the same R as the SVD form U diag(1, 1, det U V^T) V^T that SciPy uses). With s1 >= s2 >= s3'
// the singular values of B, the last one negated when det(U V^T) < 0, K's eigenvalues are
//   l0 = s1 + s2 + s3',  l1 = s1 - s2 - s3',  l2 = -s1 + s2 - s3',  l3 = -s1 - s2 + s3',
// so the pair sums come from the gaps without cancellation: s2 + s3' = (l0 - l1) / 2,
// s1 + s3' = (l0 - l2) / 2, s1 + s2 = (l0 - l3) / 2. The rotation is unique exactly when
// s2 + s3' > 0; its relative size (l0 - l1) / (2 l0) is the conditioning reported as `gap`.
//
// Sensitivity, SciPy 1.10's definition (its source, rotation.pyx, align_vectors):
//   mean(w) / zeta (kappa I + B B^T),  zeta = (s1 + s2)(s2 + s3')(s3' + s1),
//   kappa = s1 s2 + s2 s3' + s3' s1,
// the covariance of the rotation-vector error (in the frame of a) when the w_i are inverse
// variances of the measurement errors (Markley & Crassidis, Fundamentals of Spacecraft Attitude
// Determination and Control, Springer 2014, sec. 5.5).
//
// Primary pair (an infinite weight, as SciPy 1.11): R = R_theta R_1, R_1 the shortest-arc
// rotation taking b_p to a_p, R_theta the rotation by theta about k = a_p / |a_p| maximising
// sum_i w_i a_i . (R_theta b_i'), b_i' = R_1 b_i. By Rodrigues' formula that sum is
// cos(theta) C + sin(theta) S + const, C = sum w (a . b' - (k . a)(k . b')),
// S = sum w a . (k x b'), so theta = atan2(S, C).

#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>

#include "gimbal/convert/axis_angle.hpp"
#include "gimbal/convert/quaternion_matrix.hpp"
#include "gimbal/convert/rotation_check.hpp"
#include "gimbal/core/mat3.hpp"
#include "gimbal/core/quaternion.hpp"
#include "gimbal/core/vec3.hpp"
#include "gimbal/ops/series_status.hpp"
#include "gimbal/ops/skew.hpp"

namespace gimbal {

/// Below this relative gap (s2 + s3') / (s1 + s2 + s3') the vector pairs are parallel to
/// rounding and the rotation about their common direction is undetermined: the gap of B's
/// rank-1 part is computed to a few hundred eps for sums of up to 10^4 pairs (1e-12 double,
/// 1e-5 float, well above that rounding; a real gap of 1e-12 would leave the rotation about
/// the common axis uncertain by about eps / 1e-12 = 2e-4 rad from rounding alone).
template <class T>
inline constexpr T kAlignDegenerateGap = sizeof(T) >= 8 ? T(1e-12) : T(1e-5);

/// What align_vectors returns. Meaningful only when `status` is true.
template <class T>
struct AlignResult {
  SeriesStatus status;
  /// The optimal rotation: a_i ~ a_from_b b_i. Canonical sign.
  Quaternion<T> a_from_b;
  /// sqrt(sum_i w_i |a_i - R b_i|^2) over the pairs with finite weight (SciPy's `rmsd`: the
  /// root of the weighted sum of squares, not divided by the count or the weights' sum).
  T rmsd = 0;
  /// SciPy's sensitivity matrix (header comment); set only without a primary pair.
  Mat3<T> sensitivity = Mat3<T>::identity();
  bool has_sensitivity = false;
  /// Relative gap (s2 + s3') / (s1 + s2 + s3'), or with a primary pair |(C, S)| / sum w |a||b|
  /// of the secondary pairs: how well the pairs fix the rotation (0: not at all).
  T gap = 0;
  /// Index of the primary pair (the infinite weight), or n when there is none.
  std::size_t primary = 0;
};

namespace detail {

/// Keeps `weights` out of template deduction, so a null pointer can be passed.
template <class T>
struct NonDeduced {
  using type = T;
};

template <class T>
[[nodiscard]] constexpr bool finite3(const Vec3<T>& v) noexcept {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

/// The shortest-arc unit quaternion taking the unit vector u to the unit vector k. For
/// u = -k (both arcs of length pi) the axis is u x e, e the coordinate axis least aligned
/// with u.
template <class T>
[[nodiscard]] inline Quaternion<T> shortest_arc(const Vec3<T>& u, const Vec3<T>& k) noexcept {
  // q = (1 + u.k, u x k) / |.|: half-angle form, no trigonometry.
  const T w = T(1) + dot(u, k);
  Vec3<T> axis = cross(u, k);
  if (w <= T(8) * std::numeric_limits<T>::epsilon()) {
    int least = 0;
    for (int i = 1; i < 3; ++i)
      if (std::abs(u[i]) < std::abs(u[least])) least = i;
    Vec3<T> e{};
    e[least] = T(1);
    axis = cross(u, e);
    axis = (T(1) / norm(axis)) * axis;
    return Quaternion<T>::from_wxyz(T(0), axis[0], axis[1], axis[2]).canonical();
  }
  return Quaternion<T>::from_wxyz(w, axis[0], axis[1], axis[2]).normalized();
}

}  // namespace detail

/// The rotation R minimising sum_i weights[i] |a[i] - R b[i]|^2 over the n pairs (a[i] in the
/// target frame, b[i] in the source frame, any non-zero lengths), with SciPy's residual and
/// sensitivity. `weights` may be null (all 1). One infinite weight makes that pair primary:
/// its directions are aligned exactly and the others fix the rotation about it (no
/// sensitivity then). Degenerate input returns a status naming the first offender and leaves
/// the rotation at identity: n = 0; a NaN or infinite vector (non_finite_value); a zero
/// vector (zero_vector); a negative or NaN weight, or a second infinite one
/// (negative_weight); all weights zero; pairs that do not fix a rotation, i.e. all parallel
/// (degenerate, `measured` = the relative gap, below kAlignDegenerateGap).
template <class T>
[[nodiscard]] inline AlignResult<T> align_vectors(
    const Vec3<T>* a, const Vec3<T>* b, const typename detail::NonDeduced<T>::type* weights,
    std::size_t n, T degenerate_gap = kAlignDegenerateGap<T>) noexcept {
  AlignResult<T> out;
  out.primary = n;
  if (n == 0) {
    out.status = {SeriesError::too_few, 0, 0};
    return out;
  }
  T weight_sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!detail::finite3(a[i]) || !detail::finite3(b[i])) {
      out.status = {SeriesError::non_finite_value, i, 0};
      return out;
    }
    if (dot(a[i], a[i]) == T(0) || dot(b[i], b[i]) == T(0)) {
      out.status = {SeriesError::zero_vector, i, 0};
      return out;
    }
    const T w = weights ? weights[i] : T(1);
    if (!(w >= T(0)) || (std::isinf(w) && out.primary != n)) {
      out.status = {SeriesError::negative_weight, i, 0};
      return out;
    }
    if (std::isinf(w))
      out.primary = i;
    else
      weight_sum += w;
  }
  if (weight_sum == T(0) && out.primary == n) {
    out.status = {SeriesError::zero_weights, n, 0};
    return out;
  }

  if (out.primary != n) {
    const std::size_t p = out.primary;
    const Vec3<T> k = (T(1) / norm(a[p])) * a[p];
    const Vec3<T> u = (T(1) / norm(b[p])) * b[p];
    // Near u = -k, 1 + u.k cancels and the half-angle arc leaves u off k by about
    // eps / cos(angle / 2); a second arc from the rotated u (now that close to k, where the
    // form is well conditioned) takes the error back to rounding.
    const Quaternion<T> r0 = detail::shortest_arc(u, k);
    const Quaternion<T> r1 = (detail::shortest_arc(rotate(r0, u), k) * r0).normalized();
    T C = 0, S = 0, scale = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (i == p) continue;
      const T w = weights[i];
      const Vec3<T> bp = rotate(r1, b[i]);
      C += w * (dot(a[i], bp) - dot(k, a[i]) * dot(k, bp));
      S += w * dot(a[i], cross(k, bp));
      scale += w * norm(a[i]) * norm(b[i]);
    }
    out.gap = scale > T(0) ? std::hypot(C, S) / scale : T(0);
    if (!(out.gap > degenerate_gap)) {
      out.status = {SeriesError::degenerate, p, static_cast<double>(out.gap)};
      return out;
    }
    const T half = T(0.5) * std::atan2(S, C);
    const T sh = std::sin(half);
    const Quaternion<T> about_k =
        Quaternion<T>::from_wxyz(std::cos(half), sh * k[0], sh * k[1], sh * k[2]);
    out.a_from_b = (about_k * r1).normalized().canonical();
  } else {
    Mat3<T> B{};
    for (std::size_t i = 0; i < n; ++i) {
      const T w = weights ? weights[i] : T(1);
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) B(r, c) += w * a[i][r] * b[i][c];
    }
    const Mat3<T>& M = B;
    T K[4][4] = {
        {M(0, 0) + M(1, 1) + M(2, 2), M(2, 1) - M(1, 2), M(0, 2) - M(2, 0), M(1, 0) - M(0, 1)},
        {0, M(0, 0) - M(1, 1) - M(2, 2), M(0, 1) + M(1, 0), M(0, 2) + M(2, 0)},
        {0, 0, M(1, 1) - M(0, 0) - M(2, 2), M(1, 2) + M(2, 1)},
        {0, 0, 0, M(2, 2) - M(0, 0) - M(1, 1)}};
    for (int p = 0; p < 4; ++p)
      for (int q = 0; q < p; ++q) K[p][q] = K[q][p];
    const auto eig = detail::symmetric_eigen4(K);
    const T* l = eig.values;
    const T p23 = (l[0] - l[1]) / T(2), p13 = (l[0] - l[2]) / T(2), p12 = (l[0] - l[3]) / T(2);
    out.gap = l[0] > T(0) ? p23 / l[0] : T(0);
    if (!(out.gap > degenerate_gap)) {
      out.status = {SeriesError::degenerate, 0, static_cast<double>(out.gap)};
      return out;
    }
    const Quaternion<T> q0 =
        Quaternion<T>::from_wxyz(eig.dominant[0], eig.dominant[1], eig.dominant[2], eig.dominant[3])
            .normalized();
    // One Newton step on the optimality condition "R^T B symmetric": with M = R0^T B and
    // R = R0 exp([d]x), skew((I - [d]x) M) = 0 to first order gives
    // d = 2 (trace(S) I - S)^-1 vee(M), S = (M + M^T)/2 (vee([d]x S + S [d]x) = (tr S - S) d).
    // The matrix has eigenvalues s2 + s3', s1 + s3', s1 + s2 (the gap test above keeps it
    // invertible); the step removes the Jacobi eigenvector's error of order eps |K| / gap.
    const Mat3<T> M0 = to_matrix(q0).transpose() * B;
    const Mat3<T> S = T(0.5) * (M0 + M0.transpose());
    const T trace = S(0, 0) + S(1, 1) + S(2, 2);
    const Vec3<T> d = T(2) * (detail::inverse3(trace * Mat3<T>::identity() - S) * vee(M0));
    out.a_from_b = (q0 * to_quaternion(RotationVector(d))).normalized().canonical();
    // s_i = l0 - (sum of the other two).
    const T s1 = l[0] - p23, s2 = l[0] - p13, s3 = l[0] - p12;
    const T zeta = p12 * p23 * p13;
    const T kappa = s1 * s2 + s2 * s3 + s3 * s1;
    const T mean_w = weight_sum / static_cast<T>(n);
    const Mat3<T> BBt = B * B.transpose();
    out.sensitivity = (mean_w / zeta) * (kappa * Mat3<T>::identity() + BBt);
    out.has_sensitivity = true;
  }

  const Mat3<T> R = to_matrix(out.a_from_b);
  T ss = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (i == out.primary) continue;
    const T w = weights ? weights[i] : T(1);
    const Vec3<T> d = a[i] - R * b[i];
    ss += w * dot(d, d);
  }
  out.rmsd = std::sqrt(ss);
  return out;
}

}  // namespace gimbal

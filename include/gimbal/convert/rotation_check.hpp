#pragma once
// Is this matrix a rotation, and if not why not; the nearest rotation to one that is almost.

#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

#include "gimbal/convert/quaternion_matrix.hpp"
#include "gimbal/core/mat3.hpp"

namespace gimbal {

/// Default tolerance of is_rotation on max |M^T M - I| (and |det M - 1|): far above the
/// rounding of any chain of a few hundred products (1e-13 double, 1e-5 float), far below a
/// matrix that is visibly wrong.
template <class T>
inline constexpr T kRotationTolerance = sizeof(T) >= 8 ? T(1e-9) : T(1e-4);

/// Default tolerance for rotations that arrive as user input (CLI rows, Python arrays): a
/// matrix whose max |M^T M - I| or |det M - 1|, or a quaternion whose | |q| - 1 |, is within it
/// is accepted (a quaternion normalised); beyond it, rejected with the measured deviation. 1e-5
/// lets a rotation printed to six decimals pass (docs/guarantees.md, "Input tolerance"); float
/// keeps is_rotation's float default, which rounding alone can reach.
template <class T>
inline constexpr T kInputTolerance = sizeof(T) >= 8 ? T(1e-5) : kRotationTolerance<T>;

enum class RotationDefect : std::uint8_t {
  none,            ///< a rotation within tolerance
  non_finite,      ///< an entry is NaN or infinite
  not_orthogonal,  ///< max |M^T M - I| exceeds the tolerance
  reflection,      ///< orthogonal but det = -1 (an improper rotation)
};

/// What is_rotation found. Converts to true only for a rotation, so `if (!is_rotation(M))`
/// reads naturally and `reason()` says why.
template <class T>
struct RotationCheck {
  RotationDefect defect = RotationDefect::none;
  T orthogonality_error = 0;  ///< max |M^T M - I| over the nine entries
  T determinant = 1;

  [[nodiscard]] explicit constexpr operator bool() const noexcept {
    return defect == RotationDefect::none;
  }
  [[nodiscard]] constexpr const char* reason() const noexcept {
    switch (defect) {
      case RotationDefect::none:
        return "a rotation";
      case RotationDefect::non_finite:
        return "has a NaN or infinite entry";
      case RotationDefect::not_orthogonal:
        return "not orthogonal (max |M^T M - I| above tolerance)";
      default:
        return "a reflection (determinant -1), not a rotation";
    }
  }
};

/// Checks that M is a rotation: finite, M^T M = I within `tol` entry-wise, det M = +1 within
/// `tol`. Checks in that order and reports the first defect.
template <class T>
[[nodiscard]] inline RotationCheck<T> is_rotation(const Mat3<T>& M,
                                                  T tol = kRotationTolerance<T>) noexcept {
  RotationCheck<T> out;
  for (T v : M.m)
    if (!std::isfinite(v)) {
      out.defect = RotationDefect::non_finite;
      out.orthogonality_error = out.determinant = std::numeric_limits<T>::quiet_NaN();
      return out;
    }
  const Mat3<T> g = M.transpose() * M;
  T worst = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      worst = std::fmax(worst, std::abs(g(i, j) - (i == j ? T(1) : T(0))));
  out.orthogonality_error = worst;
  out.determinant = determinant(M);
  if (!(worst <= tol))
    out.defect = RotationDefect::not_orthogonal;
  else if (!(std::abs(out.determinant - T(1)) <= tol))
    out.defect = RotationDefect::reflection;
  return out;
}

namespace detail {

/// Eigenvalues (descending) and the eigenvector of the largest one of a symmetric 4x4
/// matrix, by cyclic Jacobi rotations ([7], sec. 8.5); `a` is overwritten:
/// eigenvalues to eps |K| absolute, the eigenvector to eps |K| / gap.
template <class T>
struct Eigen4 {
  T values[4];
  T dominant[4];
};

template <class T>
[[nodiscard]] inline Eigen4<T> symmetric_eigen4(T a[4][4]) noexcept {
  T v[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
  for (int sweep = 0; sweep < 32; ++sweep) {
    T off = 0, diag = 0;
    for (int p = 0; p < 4; ++p) {
      diag += a[p][p] * a[p][p];
      for (int q = p + 1; q < 4; ++q) off += a[p][q] * a[p][q];
    }
    if (!(off >
          std::numeric_limits<T>::epsilon() * std::numeric_limits<T>::epsilon() * T(1e-4) * diag))
      break;
    for (int p = 0; p < 3; ++p)
      for (int q = p + 1; q < 4; ++q) {
        if (a[p][q] == T(0)) continue;
        // Rotation that zeroes a[p][q]: t = tan(phi) from theta = (a_qq - a_pp) / (2 a_pq).
        const T theta = (a[q][q] - a[p][p]) / (T(2) * a[p][q]);
        const T t =
            (theta >= 0 ? T(1) : T(-1)) / (std::abs(theta) + std::sqrt(theta * theta + T(1)));
        const T c = T(1) / std::sqrt(t * t + T(1)), s = t * c;
        for (int k = 0; k < 4; ++k) {
          const T akp = a[k][p], akq = a[k][q];
          a[k][p] = c * akp - s * akq;
          a[k][q] = s * akp + c * akq;
        }
        for (int k = 0; k < 4; ++k) {
          const T apk = a[p][k], aqk = a[q][k];
          a[p][k] = c * apk - s * aqk;
          a[q][k] = s * apk + c * aqk;
        }
        for (int k = 0; k < 4; ++k) {
          const T vkp = v[k][p], vkq = v[k][q];
          v[k][p] = c * vkp - s * vkq;
          v[k][q] = s * vkp + c * vkq;
        }
      }
  }
  int order[4] = {0, 1, 2, 3};
  for (int i = 1; i < 4; ++i)
    for (int j = i; j > 0 && a[order[j]][order[j]] > a[order[j - 1]][order[j - 1]]; --j)
      std::swap(order[j], order[j - 1]);
  Eigen4<T> out{};
  for (int i = 0; i < 4; ++i) out.values[i] = a[order[i]][order[i]];
  for (int k = 0; k < 4; ++k) out.dominant[k] = v[k][order[0]];
  return out;
}

}  // namespace detail

/// The rotation nearest to M in Frobenius norm, for any finite M (also det < 0, where the
/// answer is not the polar factor). Method of Bar-Itzhack [3]: argmax over unit q of trace(M^T
/// R(q)) = q^T K q, the eigenvector of the largest eigenvalue of the symmetric 4x4 K below (q
/// ordered w, x, y, z). For M a rotation the eigenvalues are 3, -1, -1, -1, so the eigenvector is
/// well separated and exact to rounding. Precondition: M finite (NaN entries give NaN).
template <class T>
[[nodiscard]] inline Mat3<T> nearest_rotation(const Mat3<T>& M) noexcept {
  T k[4][4] = {
      {M(0, 0) + M(1, 1) + M(2, 2), M(2, 1) - M(1, 2), M(0, 2) - M(2, 0), M(1, 0) - M(0, 1)},
      {0, M(0, 0) - M(1, 1) - M(2, 2), M(0, 1) + M(1, 0), M(0, 2) + M(2, 0)},
      {0, 0, M(1, 1) - M(0, 0) - M(2, 2), M(1, 2) + M(2, 1)},
      {0, 0, 0, M(2, 2) - M(0, 0) - M(1, 1)}};
  for (int p = 0; p < 4; ++p)
    for (int q = 0; q < p; ++q) k[p][q] = k[q][p];
  for (auto& row : k)
    for (T& v : row)
      if (std::isnan(v)) return Mat3<T>{{v, v, v, v, v, v, v, v, v}};
  const detail::Eigen4<T> eig = detail::symmetric_eigen4(k);
  const T* e = eig.dominant;
  return to_matrix(Quaternion<T>::from_wxyz(e[0], e[1], e[2], e[3]).normalized());
}

/// Cheap re-orthonormalisation of a matrix that has drifted slightly from a rotation (a long
/// product, an integrated attitude): two Newton-Schulz steps X <- X (3I - X^T X) / 2 toward
/// the polar factor. Each step squares the orthogonality error, so a drift of 1e-6 ends
/// at rounding. For large errors use nearest_rotation.
template <class T>
[[nodiscard]] constexpr Mat3<T> orthonormalize(const Mat3<T>& M) noexcept {
  Mat3<T> x = M;
  for (int step = 0; step < 2; ++step) {
    const Mat3<T> g = x.transpose() * x;
    x = x * (T(0.5) * (T(3) * Mat3<T>::identity() - g));
  }
  return x;
}

}  // namespace gimbal

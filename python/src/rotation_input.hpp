#pragma once
// The module's one tolerance policy for rotations given as input (docs/guarantees.md, "Input
// tolerance"; the CLI applies the same):
//   - a NaN or Inf number, a matrix with det <= 0 and the zero quaternion are always refused;
//   - a matrix with max |M^T M - I| or |det M - 1| beyond `tol`, or a quaternion with
//     | |q| - 1 | beyond `tol`, is refused, or with orthonormalize=True replaced by the nearest
//     rotation (gimbal::nearest_rotation) / normalised;
//   - within `tol` it is accepted: a matrix as it is, a quaternion normalised.
// `tol` defaults to gimbal::kInputTolerance<T> (1e-5 float64, 1e-4 float32). check=False skips
// everything but the non-finite test (which the batch count gives for free), for callers that
// guarantee their input.

#include <cmath>
#include <vector>

#include "arrays.hpp"
#include "gimbal/convert/rotation_check.hpp"
#include "gimbal/core/mat3.hpp"
#include "gimbal/core/quaternion.hpp"

namespace gimbal::python {

struct RotationPolicy {
  double tol = -1;  ///< negative: kInputTolerance of the dtype
  bool orthonormalize = false;
  bool check = true;

  template <class T>
  [[nodiscard]] T tolerance() const noexcept {
    return tol < 0 ? kInputTolerance<T> : static_cast<T>(tol);
  }
};

/// The keywords `tol`, `orthonormalize`, `check`, checked.
RotationPolicy take_policy(const py::object& tol, bool orthonormalize, bool check);

/// |q|^2 of a quaternion rounded from a unit one is 1 within a few ulp; 8 eps leaves room.
/// Quaternions within it are used as they are (no copy, no normalisation).
template <class T>
constexpr T kQuaternionUnitTolerance = 8 * std::numeric_limits<T>::epsilon();

/// How many of the n matrices at p fail the policy's test (non-finite, det <= 0, or max
/// |M^T M - I| or |det M - 1| above tol), without branches, built for SSE2, AVX2 and AVX-512.
/// The same arithmetic as is_rotation (M^T M, then det), so the decisions agree but for
/// rounding at the edge; a matrix it counts is judged again by take_matrix (is_rotation).
std::size_t count_non_rotations(const double* p, std::size_t n, double tol);
std::size_t count_non_rotations(const float* p, std::size_t n, float tol);
/// The same test on n 4x4 poses (16 numbers each, row-major): the rotation block as above,
/// and the translation finite and the bottom row 0 0 0 1 within tol.
std::size_t count_non_poses(const double* p, std::size_t n, double tol);
std::size_t count_non_poses(const float* p, std::size_t n, float tol);

/// One matrix (9 numbers at `p`, element `index`) under the policy: true with `out` the matrix
/// to use (the input, or its nearest rotation under orthonormalize), else false with `f` set.
template <class T>
bool take_matrix(const T* p, std::size_t index, const RotationPolicy& pol, Mat3<T>& out,
                 Failure& f) {
  out = Mat3<T>::from_row_major(p);
  for (int k = 0; k < 9; ++k)
    if (!std::isfinite(p[k])) {
      f = {Problem::non_finite,       index, static_cast<std::size_t>(k),
           static_cast<double>(p[k]), 0,     0};
      return false;
    }
  if (!pol.check) return true;
  const T tol = pol.tolerance<T>();
  const auto c = is_rotation(out, tol);
  if (!std::isfinite(c.determinant) || !std::isfinite(c.orthogonality_error)) {
    f = {Problem::overflow_matrix, index, 0, 0, 0, 0};  // M^T M overflowed
    return false;
  }
  if (!(c.determinant > 0)) {
    f = {Problem::not_positive, index, 0, static_cast<double>(c.determinant), 0, 0};
    return false;
  }
  if (c) return true;
  if (pol.orthonormalize) {
    out = nearest_rotation(out);
    return true;
  }
  f = {Problem::beyond_tol,
       index,
       0,
       static_cast<double>(c.orthogonality_error),
       static_cast<double>(std::abs(c.determinant - T(1))),
       static_cast<double>(tol)};
  return false;
}

/// One quaternion (4 numbers at `p` in order `qo`) under the policy: true with `out` the unit
/// quaternion to use (normalised unless unit to rounding already), else false with `f` set.
template <class T>
bool take_quat(const T* p, std::size_t index, batch::QuaternionOrder qo, const RotationPolicy& pol,
               Quaternion<T>& out, Failure& f) {
  for (int k = 0; k < 4; ++k)
    if (!std::isfinite(p[k])) {
      f = {Problem::non_finite,       index, static_cast<std::size_t>(k),
           static_cast<double>(p[k]), 0,     0};
      return false;
    }
  out = Quaternion<T>::from(qo, p);
  if (all_unit(p, 1, kQuaternionUnitTolerance<T>)) return true;
  // hypot-style scaling keeps tiny and huge quaternions from under/overflowing.
  const T m = std::max({std::abs(p[0]), std::abs(p[1]), std::abs(p[2]), std::abs(p[3])});
  if (!(m > 0)) {
    f = {Problem::zero_norm, index, 0, 0, 0, 0};
    return false;
  }
  T s[4];
  for (int k = 0; k < 4; ++k) s[k] = p[k] / m;
  const T norm_scaled = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2] + s[3] * s[3]);
  const T tol = pol.tolerance<T>();
  const T deviation = std::abs(norm_scaled * m - T(1));  // m * norm_scaled overflows only to Inf
  if (pol.check && !pol.orthonormalize && !(deviation <= tol)) {
    f = {Problem::not_unit, index, 0, static_cast<double>(deviation), 0, static_cast<double>(tol)};
    return false;
  }
  for (int k = 0; k < 4; ++k) s[k] /= norm_scaled;
  out = Quaternion<T>::from(qo, s);
  return true;
}

/// The checked path for a chunk of n matrices (elements first .. first + n - 1 of `p`) in
/// which the engine's test (rotation_tolerance) refused some: each one under the policy, in
/// order. Returns the pointer to convert: p + 9 first itself when nothing needs replacing,
/// else `scratch` holding the chunk with the matrices beyond tol replaced by their nearest
/// rotations (orthonormalize=True); nullptr with `f` set for the first refused one.
template <class T>
const T* prepare_matrices(const T* p, std::size_t first, std::size_t n, const RotationPolicy& pol,
                          std::vector<T>& scratch, Failure& f) {
  const T* chunk = p + 9 * first;
  const T* use = chunk;
  for (std::size_t i = 0; i < n; ++i) {
    Mat3<T> m;
    if (!take_matrix(chunk + 9 * i, first + i, pol, m, f)) return nullptr;
    if (std::memcmp(m.m.data(), chunk + 9 * i, sizeof(T) * 9) != 0) {
      if (use == chunk) {
        scratch.assign(chunk, chunk + 9 * n);
        use = scratch.data();
      }
      m.to_row_major(scratch.data() + 9 * i);
    }
  }
  return use;
}

/// A chunk of n quaternions under the policy, as prepare_matrices: the input itself when all
/// are unit to rounding, else `scratch` with the others normalised (the unit ones copied
/// unchanged, so an element's result never depends on its neighbours); nullptr with `f` set
/// for the first refused one.
template <class T>
const T* prepare_quats(const T* p, std::size_t first, std::size_t n, batch::QuaternionOrder qo,
                       const RotationPolicy& pol, std::vector<T>& scratch, Failure& f) {
  const T* chunk = p + 4 * first;
  // A NaN or Inf component fails this test too, so in the usual case (all unit) this one pass
  // over the chunk is the whole check.
  if (all_unit(chunk, n, kQuaternionUnitTolerance<T>)) return chunk;
  scratch.resize(4 * n);
  for (std::size_t i = 0; i < n; ++i) {
    Quaternion<T> q;
    if (!take_quat(chunk + 4 * i, first + i, qo, pol, q, f)) return nullptr;
    q.store(qo, scratch.data() + 4 * i);
  }
  return scratch.data();
}

/// Quaternion sign continuity along a series (C order): each q_i after the first is negated
/// when its dot product with q_(i-1) is negative, so the series never jumps to the antipode;
/// the first keeps its sign (w >= 0 as computed), or faces `previous` when given.
template <class T>
void make_sign_continuous(T* q, std::size_t n, const T* previous) {
  for (std::size_t i = 0; i < n; ++i) {
    const T* ref = i ? q + 4 * (i - 1) : previous;
    if (!ref) continue;
    T* c = q + 4 * i;
    const T dot = c[0] * ref[0] + c[1] * ref[1] + c[2] * ref[2] + c[3] * ref[3];
    if (dot < 0)
      for (int k = 0; k < 4; ++k) c[k] = -c[k];
  }
}

}  // namespace gimbal::python

#pragma once
// Poses given as input to the binding files: one (..., 4, 4) element read under the module's
// policy (rotation_input.hpp), and the float64 / float32 dispatch the pose bindings share.

#include <cmath>
#include <cstddef>

#include "arrays.hpp"
#include "broadcast.hpp"
#include "gimbal/core/pose.hpp"
#include "rotation_input.hpp"

namespace gimbal::python {

/// One 4x4 pose under the policy: finite, bottom row 0 0 0 1 within tol (check=True), the
/// rotation block through take_matrix (tolerance, orthonormalize).
template <class T>
inline bool take_pose(const T* p, std::size_t index, const RotationPolicy& pol, Pose<T>& out,
                      Failure& f) {
  for (std::size_t k = 0; k < 16; ++k)
    if (!std::isfinite(p[k])) {
      f = {Problem::non_finite, index, k, static_cast<double>(p[k]), 0, 0};
      return false;
    }
  const T tol = pol.tolerance<T>();
  if (pol.check)
    for (std::size_t j = 0; j < 4; ++j) {
      const T e = std::abs(p[12 + j] - (j == 3 ? T(1) : T(0)));
      if (!(e <= tol)) {
        f = {Problem::bottom_row, index, j, static_cast<double>(e), 0, static_cast<double>(tol)};
        return false;
      }
    }
  const T block[9] = {p[0], p[1], p[2], p[4], p[5], p[6], p[8], p[9], p[10]};
  Mat3<T> R;
  if (!take_matrix(block, index, pol, R, f)) return false;
  out = Pose<T>(R, Vec3<T>{{p[3], p[7], p[11]}});
  return true;
}

/// Runs `fn` with T = double or float as the plan's dtype.
template <class Fn>
inline py::object dispatch(const Plan& p, Fn&& fn) {
  if (p.dtype == DType::f64) return fn(double{});
  return fn(float{});
}

}  // namespace gimbal::python

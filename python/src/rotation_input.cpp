// Out-of-line parts of rotation_input.hpp.

#include "rotation_input.hpp"

#include <algorithm>
#include <cstdint>

namespace gimbal::python {

RotationPolicy take_policy(const py::object& tol, bool orthonormalize, bool check) {
  RotationPolicy p;
  p.orthonormalize = orthonormalize;
  p.check = check;
  if (!tol.is_none()) {
    const double t = tol.cast<double>();
    if (!(t >= 0) || !std::isfinite(t)) throw py::value_error("tol: must be a finite number >= 0");
    p.tol = t;
  }
  if (orthonormalize && !check)
    throw py::value_error(
        "orthonormalize: needs check=True (check=False skips the test that "
        "finds what to orthonormalise)");
  return p;
}

namespace {

/// The policy's test on every matrix (the toolkit's pre-pass), counted without branches so that
/// it vectorises:
/// g = M^T M (its 6 distinct entries), d = det M; bad when !(max |g - I| <= tol and
/// |d - 1| <= tol and d > 0) (NaN fails every comparison, so non-finite entries count too).
/// kPose: the 16-number 4x4 layout of poses, whose rotation block is entries 0-2, 4-6, 8-10;
/// its translation must be finite and its bottom row 0 0 0 1 within tol as well.
template <class T, bool kPose = false>
inline __attribute__((always_inline)) std::size_t count_impl(const T* p, std::size_t n, T tol) {
  constexpr std::size_t kStride = kPose ? 16 : 9;
  constexpr std::size_t kAt[9] = {0,
                                  1,
                                  2,
                                  kPose ? 4u : 3u,
                                  kPose ? 5u : 4u,
                                  kPose ? 6u : 5u,
                                  kPose ? 8u : 6u,
                                  kPose ? 9u : 7u,
                                  kPose ? 10u : 8u};
  // Blocks of 16 matrices, transposed into 9 arrays of 16 first, so that the test below runs
  // across the block in SIMD lanes (the stride-9 layout alone does not vectorise).
  constexpr std::size_t B = 16;
  std::size_t bad = 0;
  for (std::size_t s = 0; s < n; s += B) {
    const std::size_t m = std::min(B, n - s);
    T e[9][B];
    for (std::size_t i = 0; i < B; ++i)
      for (std::size_t k = 0; k < 9; ++k)
        e[k][i] = i < m ? p[kStride * (s + i) + kAt[k]] : T(k % 4 == 0);
    // Poses: translation * 0 (NaN exactly when not finite) and the bottom row's deviations.
    T extra[4][B] = {};
    if (kPose)
      for (std::size_t i = 0; i < m; ++i) {
        const T* q = p + kStride * (s + i);
        for (std::size_t k = 0; k < 3; ++k) extra[k][i] = q[4 * k + 3] * T(0) + q[12 + k];
        extra[3][i] = q[15] - T(1);
      }
    std::int32_t fail[B];
    for (std::size_t i = 0; i < B; ++i) {
      const T a0 = e[0][i], a1 = e[1][i], a2 = e[2][i], b0 = e[3][i], b1 = e[4][i], b2 = e[5][i],
              c0 = e[6][i], c1 = e[7][i], c2 = e[8][i];
      // columns of M: (a0, b0, c0), (a1, b1, c1), (a2, b2, c2)
      const T g00 = a0 * a0 + b0 * b0 + c0 * c0 - T(1);
      const T g11 = a1 * a1 + b1 * b1 + c1 * c1 - T(1);
      const T g22 = a2 * a2 + b2 * b2 + c2 * c2 - T(1);
      const T g01 = a0 * a1 + b0 * b1 + c0 * c1;
      const T g02 = a0 * a2 + b0 * b2 + c0 * c2;
      const T g12 = a1 * a2 + b1 * b2 + c1 * c2;
      const T det = a0 * (b1 * c2 - b2 * c1) - a1 * (b0 * c2 - b2 * c0) + a2 * (b0 * c1 - b1 * c0);
      const T dd = det - T(1);
      const bool ok = (g00 <= tol) & (g00 >= -tol) & (g11 <= tol) & (g11 >= -tol) & (g22 <= tol) &
                      (g22 >= -tol) & (g01 <= tol) & (g01 >= -tol) & (g02 <= tol) & (g02 >= -tol) &
                      (g12 <= tol) & (g12 >= -tol) & (dd <= tol) & (dd >= -tol) & (det > T(0)) &
                      (extra[0][i] <= tol) & (extra[0][i] >= -tol) & (extra[1][i] <= tol) &
                      (extra[1][i] >= -tol) & (extra[2][i] <= tol) & (extra[2][i] >= -tol) &
                      (extra[3][i] <= tol) & (extra[3][i] >= -tol);
      fail[i] = ok ? 0 : 1;
    }
    for (std::size_t i = 0; i < B; ++i) bad += static_cast<std::size_t>(fail[i]);
  }
  return bad;
}

}  // namespace

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && \
    !defined(__SANITIZE_ADDRESS__)
#define GIMBAL_PY_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define GIMBAL_PY_CLONES
#endif

GIMBAL_PY_CLONES std::size_t count_non_rotations(const double* p, std::size_t n, double tol) {
  return count_impl(p, n, tol);
}
GIMBAL_PY_CLONES std::size_t count_non_rotations(const float* p, std::size_t n, float tol) {
  return count_impl(p, n, tol);
}
GIMBAL_PY_CLONES std::size_t count_non_poses(const double* p, std::size_t n, double tol) {
  return count_impl<double, true>(p, n, tol);
}
GIMBAL_PY_CLONES std::size_t count_non_poses(const float* p, std::size_t n, float tol) {
  return count_impl<float, true>(p, n, tol);
}

}  // namespace gimbal::python

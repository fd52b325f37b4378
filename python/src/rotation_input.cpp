// Out-of-line parts of rotation_input.hpp.

#include "rotation_input.hpp"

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
    throw py::value_error("orthonormalize: needs check=True (check=False skips the test that "
                          "finds what to orthonormalise)");
  return p;
}

namespace {

/// The policy's test on every matrix, counted without branches so that it vectorises:
/// g = M^T M (its 6 distinct entries), d = det M; bad when !(max |g - I| <= tol and
/// |d - 1| <= tol and d > 0) (NaN fails every comparison, so non-finite entries count too).
template <class T>
inline __attribute__((always_inline)) std::size_t count_impl(const T* p, std::size_t n, T tol) {
  std::size_t bad = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const T* m = p + 9 * i;
    const T a0 = m[0], a1 = m[1], a2 = m[2], b0 = m[3], b1 = m[4], b2 = m[5], c0 = m[6],
            c1 = m[7], c2 = m[8];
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
                    (g12 <= tol) & (g12 >= -tol) & (dd <= tol) & (dd >= -tol) & (det > T(0));
    bad += ok ? 0 : 1;
  }
  return bad;
}

}  // namespace

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(__SANITIZE_ADDRESS__)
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

}  // namespace gimbal::python

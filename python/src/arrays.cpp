// Out-of-line parts of arrays.hpp: the SIMD-cloned scans and the error messages.

#include "arrays.hpp"

namespace gimbal::python {

namespace {

/// True when all `count` numbers are finite. Branch-free on the bit pattern: the exponent
/// field is all ones exactly for Inf and NaN, and then adding one exponent unit carries into
/// the sign bit; ORing those sums vectorises with plain integer SIMD.
template <class T>
inline __attribute__((always_inline)) bool all_finite_impl(const T* p, std::size_t count) {
  using U = std::conditional_t<sizeof(T) == 8, std::uint64_t, std::uint32_t>;
  constexpr U exponent = sizeof(T) == 8 ? U(0x7ff0000000000000ULL) : U(0x7f800000U);
  constexpr U exponent_lsb = sizeof(T) == 8 ? U(0x0010000000000000ULL) : U(0x00800000U);
  constexpr int sign_bit = sizeof(T) * 8 - 1;
  U acc = 0;
  for (std::size_t i = 0; i < count; ++i) {
    U bits;
    std::memcpy(&bits, p + i, sizeof(U));
    acc |= (bits & exponent) + exponent_lsb;
  }
  return (acc >> sign_bit) == 0;
}

template <class T>
inline __attribute__((always_inline)) bool all_unit_impl(const T* q, std::size_t n, T tol) {
  // Counted as an integer from two comparisons (false for NaN): this form vectorises best
  // (measured 0.35 ms per 10^6 quaternions with AVX-512, against 0.5 for a |d| <= tol test).
  std::int64_t bad = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const T n2 = q[4 * i] * q[4 * i] + q[4 * i + 1] * q[4 * i + 1] + q[4 * i + 2] * q[4 * i + 2] +
                 q[4 * i + 3] * q[4 * i + 3];
    const T d = n2 - T(1);
    bad += ((d <= tol) & (d >= -tol)) ? 0 : 1;
  }
  return bad == 0;
}

}  // namespace

// The scans read every input number once; with AVX2 they run at about twice the SSE2 speed
// (measured 59 vs 30 GB/s in cache), so they are built for the wider targets too and the loader
// picks (GCC function multiversioning, resolved once through an ifunc).
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && \
    !defined(__SANITIZE_ADDRESS__)
#define GIMBAL_PY_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define GIMBAL_PY_CLONES
#endif

GIMBAL_PY_CLONES bool all_finite(const double* p, std::size_t count) {
  return all_finite_impl(p, count);
}
GIMBAL_PY_CLONES bool all_finite(const float* p, std::size_t count) {
  return all_finite_impl(p, count);
}
GIMBAL_PY_CLONES bool all_unit(const double* q, std::size_t n, double tol) {
  return all_unit_impl(q, n, tol);
}
GIMBAL_PY_CLONES bool all_unit(const float* q, std::size_t n, float tol) {
  return all_unit_impl(q, n, tol);
}

namespace {

/// A tolerance that accepts a deviation d: d rounded up to two significant digits.
double accepting_tol(double d) {
  if (!(d > 0) || !std::isfinite(d)) return d;
  const double scale = std::pow(10.0, std::floor(std::log10(d)) - 1);
  return std::ceil(d / scale * (1 + 1e-12)) * scale;
}

}  // namespace

void raise(const Failure& f, const char* name, const Input& in) {
  std::ostringstream s;
  s.precision(17);
  const std::string where =
      in.batch_shape.empty() ? std::string() : " at index " + index_string(f.index, in.batch_shape);
  std::ostringstream dev;  // deviations and tolerances: 3 significant digits say enough
  dev.precision(3);
  switch (f.problem) {
    case Problem::non_finite: {
      std::vector<py::ssize_t> full = in.batch_shape;
      if (in.width == 9 || in.width == 16) {
        const py::ssize_t side = in.width == 9 ? 3 : 4;
        full.push_back(side);
        full.push_back(side);
      } else {
        full.push_back(static_cast<py::ssize_t>(in.width));
      }
      s << name << ": non-finite value " << f.value << " at index "
        << index_string(f.index * in.width + f.component, full);
      break;
    }
    case Problem::zero_norm:
      s << name << ": zero quaternion (no rotation)" << where;
      break;
    case Problem::out_of_range:
      s << name << ": values too large to convert" << where << " (the result overflows)";
      break;
    case Problem::overflow_matrix:
      s << name << ": not a rotation matrix" << where
        << ": its entries are far too large to be a rotation";
      break;
    case Problem::not_positive:
      dev << f.value;
      s << name << ": not a rotation matrix" << where << ": det = " << dev.str()
        << " <= 0 (a reflection or a degenerate matrix); no tolerance accepts it and "
           "orthonormalize=True does not apply: fix the data (e.g. negate one axis of a "
           "left-handed frame)";
      break;
    case Problem::beyond_tol:
      dev << "max |R^T R - I| = " << f.value << ", |det R - 1| = " << f.value2
          << ", beyond tol = " << f.tol
          << "; pass tol=" << accepting_tol(std::max(f.value, f.value2));
      s << name << ": not a rotation matrix" << where << ": " << dev.str()
        << " to accept it as it is, orthonormalize=True to replace it by the nearest rotation, "
           "or check=False to skip the check (gimbal.is_rotation and gimbal.nearest_rotation "
           "test and project explicitly)";
      break;
    case Problem::not_unit:
      dev << "| |q| - 1 | = " << f.value << ", beyond tol = " << f.tol
          << "; pass tol=" << accepting_tol(f.value);
      s << name << ": not a unit quaternion" << where << ": " << dev.str()
        << " to accept it (it is then normalised), orthonormalize=True to normalise it, or "
           "check=False to skip the check";
      break;
    case Problem::bottom_row:
      dev << f.value << " (beyond tol = " << f.tol << ")";
      s << name << ": not a rigid transform" << where << ": bottom row entry (3, " << f.component
        << ") is off by " << dev.str()
        << "; a 4x4 pose ends in 0 0 0 1 (is it transposed, column-major, or projective?)";
      break;
    case Problem::not_unit_dual:
      dev << "|q_r . q_d| = " << f.value << ", beyond tol = " << f.tol;
      s << name << ": not a unit dual quaternion" << where << ": " << dev.str()
        << " (real and dual parts must be orthogonal); orthonormalize=True projects it";
      break;
    case Problem::none:
      s << name << ": internal error";
      break;
  }
  throw py::value_error(s.str());
}

}  // namespace gimbal::python

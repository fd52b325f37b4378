// The entry points of gimbal/batch/batch.hpp: split the array into chunks for the worker
// threads, run the dispatched SIMD kernel on each chunk's full vectors, and finish the tail
// (and everything, on the "scalar" target or in continuity mode) with the scalar reference,
// i.e. the gimbal/convert functions called element by element.

#include "gimbal/batch/batch.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <system_error>
#include <thread>
#include <vector>

#include "gimbal/convert/axis_angle.hpp"
#include "gimbal/convert/euler_continuity.hpp"
#include "gimbal/convert/euler_quaternion.hpp"
#include "gimbal/convert/euler_series.hpp"
#include "gimbal/convert/euler_to_matrix.hpp"
#include "gimbal/convert/quaternion_matrix.hpp"
#include "gimbal/convert/rotation_check.hpp"
#include "kernel_params.hpp"
#include "run_chunks.hpp"

namespace gimbal::batch {
namespace {

using detail::kBlock;

using detail::overlaps;
using detail::run_chunks;

template <class T>
bool all_finite(const T* p, int count) {
  for (int k = 0; k < count; ++k)
    if (!std::isfinite(p[k])) return false;
  return true;
}

template <class T>
void fill_nan(T* p, int count) {
  for (int k = 0; k < count; ++k) p[k] = std::numeric_limits<T>::quiet_NaN();
}

/// The unit_tolerance test (batch.hpp), as the kernels do it (NotUnit in simd-inl.hpp): true
/// when the check is off or | |q|^2 - 1 | is within the tolerance.
template <class T>
bool passes(const detail::InputChecks<T>& c, const Quaternion<T>& q) {
  return !c.unit || std::abs(q.squared_norm() - T(1)) <= c.unit_tolerance;
}

/// The rotation_tolerance test (batch.hpp), as the kernels do it (NotRotation in
/// simd-inl.hpp): true when the check is off, or M is a rotation within the tolerance with
/// det M > 0 (which a tolerance >= 1 would not imply).
template <class T>
bool passes(const detail::InputChecks<T>& c, const Mat3<T>& m) {
  if (!c.rotation) return true;
  const RotationCheck<T> r = is_rotation(m, c.rotation_tolerance);
  return r && r.determinant > 0;
}

template <class T>
EulerOptions<T> scalar_options(const EulerBatchOptions& o) {
  EulerOptions<T> s;
  s.split = o.split;
  if (o.lock_tolerance) s.lock_tolerance = static_cast<T>(*o.lock_tolerance);
  return s;
}

/// BatchOptions::threads, unset meaning one.
unsigned thread_count(const BatchOptions& o) { return o.threads.value_or(1u); }

// ---- scalar reference, element by element (tails, the "scalar" target, continuity) ----

/// Matrix (or quaternion, through its matrix) -> Euler for elements [begin, end). `load(i)`
/// returns element i's matrix; `valid(i)` whether its inputs are finite and pass the input
/// checks. Returns how many elements got a non-finite angle.
template <class T, class Load, class Valid>
std::size_t to_euler_scalar(const Load& load, const Valid& valid, std::size_t begin,
                            std::size_t end, const Convention& conv, T* out,
                            const EulerBatchOptions& o) {
  const EulerOptions<T> so = scalar_options<T>(o);
  std::size_t nonfinite = 0;
  for (std::size_t i = begin; i < end; ++i) {
    std::uint8_t flag = 0;
    if (!valid(i)) {
      fill_nan(out + 3 * i, 3);
    } else {
      const EulerSolution<T> s = to_euler(load(i), conv, so);
      (o.alternate ? s.alternate : s.angles).store(out + 3 * i);
      flag = s.gimbal_lock ? 1 : 0;
    }
    nonfinite += all_finite(out + 3 * i, 3) ? 0 : 1;
    if (o.lock_flags) o.lock_flags[i] = flag;
  }
  return nonfinite;
}

/// Continuity mode: sequential by nature (element i depends on its neighbour's output), the
/// whole-series rule of detail::euler_series (gimbal/convert/euler_series.hpp): causal from
/// `previous` when given, else anchored at the first element that determines its split. An
/// invalid element gives NaN, and its neighbour continues from the last finite output.
template <class T, class Load, class Valid>
std::size_t to_euler_continuous(const Load& load, const Valid& valid, std::size_t n,
                                const Convention& conv, T* out, const EulerBatchOptions& o) {
  ContinuityOptions<T> co;
  static_cast<EulerOptions<T>&>(co) = scalar_options<T>(o);
  if (o.continuity_tolerance) co.tolerance = static_cast<T>(*o.continuity_tolerance);
  EulerAngles<T> seed{conv};
  if (o.previous)
    seed = {conv, static_cast<T>(o.previous[0]), static_cast<T>(o.previous[1]),
            static_cast<T>(o.previous[2])};
  std::size_t nonfinite = 0;
  const auto emit = [&](std::size_t i, const EulerAngles<T>* e, bool lock) {
    if (o.lock_flags) o.lock_flags[i] = e && lock ? 1 : 0;
    if (!e) {
      fill_nan(out + 3 * i, 3);
      ++nonfinite;
      return false;
    }
    e->store(out + 3 * i);
    // Finite entries too large for the arithmetic: no anchor for the next one.
    const bool finite = all_finite(out + 3 * i, 3);
    nonfinite += finite ? 0 : 1;
    return finite;
  };
  gimbal::detail::euler_series<T>(n, conv, co, o.alternate, o.previous ? &seed : nullptr, load,
                                  valid, emit);
  return nonfinite;
}

template <class T>
std::size_t matrix_to_euler_impl(const T* m, std::size_t n, const Convention& conv, T* angles,
                                 const EulerBatchOptions& o) {
  const auto load = [m](std::size_t i) { return Mat3<T>::from_row_major(m + 9 * i); };
  const detail::InputChecks<T> checks = detail::make_input_checks<T>(o);
  const auto valid = [m, &checks](std::size_t i) {
    return all_finite(m + 9 * i, 9) && passes(checks, Mat3<T>::from_row_major(m + 9 * i));
  };
  if (o.continuous) return to_euler_continuous<T>(load, valid, n, conv, angles, o);
  const detail::KernelTable* k = detail::current_kernels();
  const auto kernel = k ? detail::typed<T>(*k).matrix_to_euler : nullptr;
  const detail::EulerParams<T> p = detail::make_euler_params<T>(conv, o);
  const bool alias = overlaps(m, n * 9 * sizeof(T), angles, n * 3 * sizeof(T));
  return run_chunks(n, alias ? 1 : thread_count(o), [&](std::size_t b, std::size_t e) {
    detail::KernelCount simd{};
    if (kernel)
      simd = kernel(m + 9 * b, e - b, p, angles + 3 * b, o.lock_flags ? o.lock_flags + b : nullptr);
    return simd.nonfinite + to_euler_scalar<T>(load, valid, b + simd.done, e, conv, angles, o);
  });
}

template <class T>
std::size_t quaternion_to_euler_impl(const T* q, std::size_t n, QuaternionOrder order,
                                     const Convention& conv, T* angles,
                                     const EulerBatchOptions& o) {
  const auto load = [q, order](std::size_t i) {
    return gimbal::detail::unchecked_to_matrix(Quaternion<T>::from(order, q + 4 * i));
  };
  // With unit_tolerance, a non-unit element counts as bad too, on the scalar tail as in the
  // kernels (batch.hpp).
  const detail::InputChecks<T> checks = detail::make_input_checks<T>(o);
  const auto valid = [q, order, &checks](std::size_t i) {
    return all_finite(q + 4 * i, 4) && passes(checks, Quaternion<T>::from(order, q + 4 * i));
  };
  if (o.continuous) return to_euler_continuous<T>(load, valid, n, conv, angles, o);
  const detail::KernelTable* k = detail::current_kernels();
  const auto kernel = k ? detail::typed<T>(*k).quaternion_to_euler : nullptr;
  const detail::EulerParams<T> p = detail::make_euler_params<T>(conv, o);
  const bool xyzw = order == QuaternionOrder::xyzw;
  const bool alias = overlaps(q, n * 4 * sizeof(T), angles, n * 3 * sizeof(T));
  return run_chunks(n, alias ? 1 : thread_count(o), [&](std::size_t b, std::size_t e) {
    detail::KernelCount simd{};
    if (kernel)
      simd = kernel(q + 4 * b, e - b, xyzw, p, angles + 3 * b,
                    o.lock_flags ? o.lock_flags + b : nullptr);
    return simd.nonfinite + to_euler_scalar<T>(load, valid, b + simd.done, e, conv, angles, o);
  });
}

/// The shape every element-wise conversion shares: the target's kernel takes as much of each
/// chunk as it can (`kernel(b, e)` returns the KernelCount of the elements from b it did), the
/// scalar reference finishes the tail (`convert(i)` writes element i, or returns false for an
/// element that fails an input check), and an element with a non-finite input or a failed
/// check is all NaN (batch.hpp). Overlapping arrays run on one thread. Returns the number of
/// elements with a non-finite output.
template <class T, class Kernel, class Convert>
std::size_t run_elementwise(const T* in, int in_width, T* out, int out_width, std::size_t n,
                            unsigned threads, const Kernel& kernel, const Convert& convert) {
  const std::size_t wi = static_cast<std::size_t>(in_width),
                    wo = static_cast<std::size_t>(out_width);
  const bool alias = overlaps(in, n * wi * sizeof(T), out, n * wo * sizeof(T));
  return run_chunks(n, alias ? 1 : threads, [&](std::size_t b, std::size_t e) {
    const detail::KernelCount k = kernel(b, e);
    std::size_t nonfinite = k.nonfinite;
    for (std::size_t i = b + k.done; i < e; ++i) {
      if (!all_finite(in + wi * i, in_width) || !convert(i)) fill_nan(out + wo * i, out_width);
      nonfinite += all_finite(out + wo * i, out_width) ? 0 : 1;
    }
    return nonfinite;
  });
}

template <class T>
std::size_t euler_to_matrix_impl(const T* a, std::size_t n, const Convention& conv, T* m,
                                 const BatchOptions& o) {
  const detail::KernelTable* k = detail::current_kernels();
  const auto kernel = k ? detail::typed<T>(*k).euler_to_matrix : nullptr;
  const detail::AxisParams p = detail::make_axis_params(conv);
  return run_elementwise(
      a, 3, m, 9, n, thread_count(o),
      [&](std::size_t b, std::size_t e) {
        return kernel ? kernel(a + 3 * b, e - b, p, m + 9 * b) : detail::KernelCount{};
      },
      [&](std::size_t i) {
        to_matrix(EulerAngles<T>::from(conv, a + 3 * i)).to_row_major(m + 9 * i);
        return true;
      });
}

template <class T>
std::size_t euler_to_quaternion_impl(const T* a, std::size_t n, const Convention& conv,
                                     QuaternionOrder order, T* q, const BatchOptions& o) {
  const detail::KernelTable* k = detail::current_kernels();
  const auto kernel = k ? detail::typed<T>(*k).euler_to_quaternion : nullptr;
  const detail::AxisParams p = detail::make_axis_params(conv);
  const bool xyzw = order == QuaternionOrder::xyzw;
  return run_elementwise(
      a, 3, q, 4, n, thread_count(o),
      [&](std::size_t b, std::size_t e) {
        return kernel ? kernel(a + 3 * b, e - b, p, xyzw, q + 4 * b) : detail::KernelCount{};
      },
      [&](std::size_t i) {
        to_quaternion(EulerAngles<T>::from(conv, a + 3 * i)).store(order, q + 4 * i);
        return true;
      });
}

template <class T>
std::size_t matrix_to_quaternion_impl(const T* m, std::size_t n, QuaternionOrder order, T* q,
                                      const BatchOptions& o) {
  const detail::KernelTable* k = detail::current_kernels();
  const auto kernel = k ? detail::typed<T>(*k).matrix_to_quaternion : nullptr;
  const bool xyzw = order == QuaternionOrder::xyzw;
  const detail::InputChecks<T> checks = detail::make_input_checks<T>(o);
  return run_elementwise(
      m, 9, q, 4, n, thread_count(o),
      [&](std::size_t b, std::size_t e) {
        return kernel ? kernel(m + 9 * b, e - b, xyzw, checks, q + 4 * b) : detail::KernelCount{};
      },
      [&](std::size_t i) {
        const Mat3<T> mi = Mat3<T>::from_row_major(m + 9 * i);
        if (!passes(checks, mi)) return false;
        to_quaternion(mi).store(order, q + 4 * i);
        return true;
      });
}

template <class T>
std::size_t quaternion_to_matrix_impl(const T* q, std::size_t n, QuaternionOrder order, T* m,
                                      const BatchOptions& o) {
  const detail::KernelTable* k = detail::current_kernels();
  const auto kernel = k ? detail::typed<T>(*k).quaternion_to_matrix : nullptr;
  const bool xyzw = order == QuaternionOrder::xyzw;
  const detail::InputChecks<T> checks = detail::make_input_checks<T>(o);
  return run_elementwise(
      q, 4, m, 9, n, thread_count(o),
      [&](std::size_t b, std::size_t e) {
        return kernel ? kernel(q + 4 * b, e - b, xyzw, checks, m + 9 * b) : detail::KernelCount{};
      },
      [&](std::size_t i) {
        const Quaternion<T> qi = Quaternion<T>::from(order, q + 4 * i);
        if (!passes(checks, qi)) return false;
        gimbal::detail::unchecked_to_matrix(qi).to_row_major(m + 9 * i);
        return true;
      });
}

template <class T>
std::size_t rotvec_to_quaternion_impl(const T* r, std::size_t n, QuaternionOrder order, T* q,
                                      const BatchOptions& o) {
  const detail::KernelTable* k = detail::current_kernels();
  const auto kernel = k ? detail::typed<T>(*k).rotvec_to_quaternion : nullptr;
  const bool xyzw = order == QuaternionOrder::xyzw;
  return run_elementwise(
      r, 3, q, 4, n, thread_count(o),
      [&](std::size_t b, std::size_t e) {
        return kernel ? kernel(r + 3 * b, e - b, xyzw, q + 4 * b) : detail::KernelCount{};
      },
      [&](std::size_t i) {
        to_quaternion(RotationVector<T>(Vec3<T>{{r[3 * i], r[3 * i + 1], r[3 * i + 2]}}))
            .store(order, q + 4 * i);
        return true;
      });
}

template <class T>
std::size_t quaternion_to_rotvec_impl(const T* q, std::size_t n, QuaternionOrder order, T* r,
                                      const BatchOptions& o) {
  const detail::KernelTable* k = detail::current_kernels();
  const auto kernel = k ? detail::typed<T>(*k).quaternion_to_rotvec : nullptr;
  const bool xyzw = order == QuaternionOrder::xyzw;
  const detail::InputChecks<T> checks = detail::make_input_checks<T>(o);
  return run_elementwise(
      q, 4, r, 3, n, thread_count(o),
      [&](std::size_t b, std::size_t e) {
        return kernel ? kernel(q + 4 * b, e - b, xyzw, checks, r + 3 * b) : detail::KernelCount{};
      },
      [&](std::size_t i) {
        const Quaternion<T> qi = Quaternion<T>::from(order, q + 4 * i);
        if (!passes(checks, qi)) return false;
        const Vec3<T> v = to_rotation_vector(qi).vector();
        for (int c = 0; c < 3; ++c) r[3 * i + static_cast<std::size_t>(c)] = v[c];
        return true;
      });
}

}  // namespace

#define GIMBAL_BATCH_DEFINE(T)                                                                     \
  std::size_t matrix_to_euler(const T* matrices, std::size_t n, const Convention& conv, T* angles, \
                              const EulerBatchOptions& options) {                                  \
    return matrix_to_euler_impl<T>(matrices, n, conv, angles, options);                            \
  }                                                                                                \
  std::size_t quaternion_to_euler(const T* quats, std::size_t n, QuaternionOrder order,            \
                                  const Convention& conv, T* angles,                               \
                                  const EulerBatchOptions& options) {                              \
    return quaternion_to_euler_impl<T>(quats, n, order, conv, angles, options);                    \
  }                                                                                                \
  std::size_t euler_to_matrix(const T* angles, std::size_t n, const Convention& conv, T* matrices, \
                              const BatchOptions& options) {                                       \
    return euler_to_matrix_impl<T>(angles, n, conv, matrices, options);                            \
  }                                                                                                \
  std::size_t matrix_to_quaternion(const T* matrices, std::size_t n, QuaternionOrder order,        \
                                   T* quats, const BatchOptions& options) {                        \
    return matrix_to_quaternion_impl<T>(matrices, n, order, quats, options);                       \
  }                                                                                                \
  std::size_t quaternion_to_matrix(const T* quats, std::size_t n, QuaternionOrder order,           \
                                   T* matrices, const BatchOptions& options) {                     \
    return quaternion_to_matrix_impl<T>(quats, n, order, matrices, options);                       \
  }                                                                                                \
  std::size_t euler_to_quaternion(const T* angles, std::size_t n, const Convention& conv,          \
                                  QuaternionOrder order, T* quats, const BatchOptions& options) {  \
    return euler_to_quaternion_impl<T>(angles, n, conv, order, quats, options);                    \
  }                                                                                                \
  std::size_t rotvec_to_quaternion(const T* rotvecs, std::size_t n, QuaternionOrder order,         \
                                   T* quats, const BatchOptions& options) {                        \
    return rotvec_to_quaternion_impl<T>(rotvecs, n, order, quats, options);                        \
  }                                                                                                \
  std::size_t quaternion_to_rotvec(const T* quats, std::size_t n, QuaternionOrder order,           \
                                   T* rotvecs, const BatchOptions& options) {                      \
    return quaternion_to_rotvec_impl<T>(quats, n, order, rotvecs, options);                        \
  }

GIMBAL_BATCH_DEFINE(double)
GIMBAL_BATCH_DEFINE(float)
#undef GIMBAL_BATCH_DEFINE

}  // namespace gimbal::batch

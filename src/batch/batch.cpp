// The entry points of gimbal/batch/batch.hpp: split the array into chunks for the worker
// threads, run the dispatched SIMD kernel on each chunk's full vectors, and finish the tail
// (and everything, on the "scalar" target or in continuity mode) with the scalar reference,
// i.e. the gimbal/convert functions called element by element.

#include "gimbal/batch/batch.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <system_error>
#include <thread>
#include <vector>

#include "gimbal/convert/euler_continuity.hpp"
#include "gimbal/convert/euler_quaternion.hpp"
#include "gimbal/convert/euler_to_matrix.hpp"
#include "gimbal/convert/quaternion_matrix.hpp"
#include "kernel_params.hpp"

namespace gimbal::batch {
namespace {

using detail::kBlock;

// Below this many rotations per thread, a thread costs more than it saves (starting one is
// ~20 us; a rotation ~10 ns). Only the number of threads depends on it, never a result.
constexpr std::size_t kMinPerThread = 16384;

/// Runs f(begin, end) over [0, n) on up to `threads` threads and returns the sum of what the
/// calls return (their non-finite element counts). Every chunk but the last starts and ends on
/// a multiple of kBlock, so which elements take the SIMD path and which the scalar tail is the
/// same for every thread count: the results do not depend on it.
template <class F>
std::size_t run_chunks(std::size_t n, unsigned threads, const F& f) {
  std::size_t t = std::max<std::size_t>(1, threads);
  t = std::min(t, std::max<std::size_t>(1, n / kMinPerThread));
  if (t <= 1) return f(std::size_t{0}, n);
  std::size_t chunk = (n + t - 1) / t;
  chunk = (chunk + kBlock - 1) / kBlock * kBlock;
  const std::size_t chunks = (n + chunk - 1) / chunk;
  std::vector<std::size_t> counts(chunks, 0);  // one slot per chunk: no sharing between threads
  std::vector<std::thread> pool;
  std::vector<std::size_t> inline_chunks;
  for (std::size_t c = 1; c < chunks; ++c) {
    const std::size_t begin = c * chunk, end = std::min(n, begin + chunk);
    try {
      pool.emplace_back([&f, &counts, c, begin, end] { counts[c] = f(begin, end); });
    } catch (const std::system_error&) {
      inline_chunks.push_back(c);  // no thread to be had: do it here instead
    }
  }
  counts[0] = f(std::size_t{0}, std::min(n, chunk));
  for (const std::size_t c : inline_chunks)
    counts[c] = f(c * chunk, std::min(n, c * chunk + chunk));
  for (auto& th : pool) th.join();
  std::size_t total = 0;
  for (const std::size_t c : counts) total += c;
  return total;
}

/// True when the byte ranges [a, a + na) and [b, b + nb) overlap (in-place use): then the
/// work runs on one thread, in order, so that every block is read before it is overwritten.
bool overlaps(const void* a, std::size_t na, const void* b, std::size_t nb) {
  const auto pa = reinterpret_cast<std::uintptr_t>(a), pb = reinterpret_cast<std::uintptr_t>(b);
  return pa < pb + nb && pb < pa + na;
}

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

template <class T>
Mat3<T> load_matrix(const T* p) {
  Mat3<T> m;
  std::memcpy(m.m.data(), p, sizeof(T) * 9);
  return m;
}

template <class T>
Quaternion<T> load_quat(const T* p, QuatOrder order) {
  return order == QuatOrder::wxyz ? Quaternion<T>::from_wxyz(p[0], p[1], p[2], p[3])
                                  : Quaternion<T>::from_xyzw(p[0], p[1], p[2], p[3]);
}

template <class T>
void store_quat(const Quaternion<T>& q, QuatOrder order, T* p) {
  const auto a = order == QuatOrder::wxyz ? q.to_wxyz() : q.to_xyzw();
  std::memcpy(p, a.data(), sizeof(T) * 4);
}

/// The unit_tolerance test (batch.hpp), as the kernels do it (NotUnit in simd-inl.hpp): true
/// when the tolerance is off (< 0) or | |q|^2 - 1 | is within it.
template <class T>
bool unit_within(const Quaternion<T>& q, T tolerance) {
  return tolerance < 0 || std::abs(q.squared_norm() - T(1)) <= tolerance;
}

template <class T>
EulerAngles<T> load_angles(const T* p, const Convention& conv) {
  return EulerAngles<T>{conv, p[0], p[1], p[2]};
}

template <class T>
void store_angles(const EulerAngles<T>& e, T* p) {
  p[0] = e.first;
  p[1] = e.second;
  p[2] = e.third;
}

template <class T>
EulerOptions<T> scalar_options(const EulerBatchOptions& o) {
  EulerOptions<T> s;
  s.split = o.split;
  if (o.lock_tolerance >= 0) s.lock_tolerance = static_cast<T>(o.lock_tolerance);
  return s;
}

// ---- scalar reference, element by element (tails, the "scalar" target, continuity) ----

/// Matrix (or quaternion, through its matrix) -> Euler for elements [begin, end). `load(i)`
/// returns element i's matrix; `finite(i)` whether all its inputs are finite. Returns how many
/// elements got a non-finite angle.
template <class T, class Load, class Finite>
std::size_t to_euler_scalar(const Load& load, const Finite& finite, std::size_t begin,
                            std::size_t end, const Convention& conv, T* out,
                            const EulerBatchOptions& o) {
  const EulerOptions<T> so = scalar_options<T>(o);
  std::size_t nonfinite = 0;
  for (std::size_t i = begin; i < end; ++i) {
    std::uint8_t flag = 0;
    if (!finite(i)) {
      fill_nan(out + 3 * i, 3);
    } else {
      const EulerSolution<T> s = to_euler(load(i), conv, so);
      store_angles(o.alternate ? s.alternate : s.angles, out + 3 * i);
      flag = s.gimbal_lock ? 1 : 0;
    }
    nonfinite += all_finite(out + 3 * i, 3) ? 0 : 1;
    if (o.lock_flags) o.lock_flags[i] = flag;
  }
  return nonfinite;
}

/// Continuity mode: sequential by nature (element i depends on element i - 1's output).
/// A non-finite element gives NaN and the next one continues from the last finite output.
template <class T, class Load, class Finite>
std::size_t to_euler_continuous(const Load& load, const Finite& finite, std::size_t n,
                                const Convention& conv, T* out, const EulerBatchOptions& o) {
  const EulerOptions<T> so = scalar_options<T>(o);
  EulerAngles<T> prev{conv};
  bool have_prev = o.previous != nullptr;
  if (have_prev)
    prev = {conv, static_cast<T>(o.previous[0]), static_cast<T>(o.previous[1]),
            static_cast<T>(o.previous[2])};
  std::size_t nonfinite = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::uint8_t flag = 0;
    if (!finite(i)) {
      fill_nan(out + 3 * i, 3);
      ++nonfinite;
    } else {
      const Mat3<T> m = load(i);
      const EulerSolution<T> s = to_euler(m, conv, so);
      EulerAngles<T> e = o.alternate ? s.alternate : s.angles;
      if (have_prev) e = to_euler_nearest(m, prev, so);
      store_angles(e, out + 3 * i);
      flag = s.gimbal_lock ? 1 : 0;
      if (all_finite(out + 3 * i, 3)) {
        prev = e;
        have_prev = true;
      } else {
        ++nonfinite;  // finite entries too large for the arithmetic: no anchor for the next one
      }
    }
    if (o.lock_flags) o.lock_flags[i] = flag;
  }
  return nonfinite;
}

template <class T>
std::size_t matrix_to_euler_impl(const T* m, std::size_t n, const Convention& conv, T* angles,
                                 const EulerBatchOptions& o) {
  const auto load = [m](std::size_t i) { return load_matrix(m + 9 * i); };
  const auto finite = [m](std::size_t i) { return all_finite(m + 9 * i, 9); };
  if (o.continuous) return to_euler_continuous<T>(load, finite, n, conv, angles, o);
  const detail::KernelTable* k = detail::current_kernels();
  const auto kernel = k ? detail::typed<T>(*k).matrix_to_euler : nullptr;
  const detail::EulerParams<T> p = detail::make_euler_params<T>(conv, o);
  const bool alias = overlaps(m, n * 9 * sizeof(T), angles, n * 3 * sizeof(T));
  return run_chunks(n, alias ? 1 : o.threads, [&](std::size_t b, std::size_t e) {
    detail::KernelCount simd{};
    if (kernel)
      simd = kernel(m + 9 * b, e - b, p, angles + 3 * b, o.lock_flags ? o.lock_flags + b : nullptr);
    return simd.nonfinite + to_euler_scalar<T>(load, finite, b + simd.done, e, conv, angles, o);
  });
}

template <class T>
std::size_t quat_to_euler_impl(const T* q, std::size_t n, QuatOrder order, const Convention& conv,
                               T* angles, const EulerBatchOptions& o) {
  const auto load = [q, order](std::size_t i) { return to_matrix(load_quat(q + 4 * i, order)); };
  // With unit_tolerance, a non-unit element counts as bad too, on the scalar tail as in the
  // kernels (batch.hpp).
  const T unit_tolerance = static_cast<T>(o.unit_tolerance);
  const auto finite = [q, order, unit_tolerance](std::size_t i) {
    return all_finite(q + 4 * i, 4) && unit_within(load_quat(q + 4 * i, order), unit_tolerance);
  };
  if (o.continuous) return to_euler_continuous<T>(load, finite, n, conv, angles, o);
  const detail::KernelTable* k = detail::current_kernels();
  const auto kernel = k ? detail::typed<T>(*k).quat_to_euler : nullptr;
  const detail::EulerParams<T> p = detail::make_euler_params<T>(conv, o);
  const bool xyzw = order == QuatOrder::xyzw;
  const bool alias = overlaps(q, n * 4 * sizeof(T), angles, n * 3 * sizeof(T));
  return run_chunks(n, alias ? 1 : o.threads, [&](std::size_t b, std::size_t e) {
    detail::KernelCount simd{};
    if (kernel)
      simd = kernel(q + 4 * b, e - b, xyzw, p, angles + 3 * b,
                    o.lock_flags ? o.lock_flags + b : nullptr);
    return simd.nonfinite + to_euler_scalar<T>(load, finite, b + simd.done, e, conv, angles, o);
  });
}

/// The shape every element-wise conversion shares: the target's kernel takes as much of each
/// chunk as it can (`kernel(b, e)` returns the KernelCount of the elements from b it did), the
/// scalar reference finishes the tail (`convert(i)` writes element i), and an element with a
/// non-finite input is all NaN (batch.hpp). Overlapping arrays run on one thread. Returns the
/// number of elements with a non-finite output.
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
      if (!all_finite(in + wi * i, in_width))
        fill_nan(out + wo * i, out_width);
      else
        convert(i);
      nonfinite += all_finite(out + wo * i, out_width) ? 0 : 1;
    }
    return nonfinite;
  });
}

template <class T>
void store_matrix(const Mat3<T>& r, T* p) {
  std::memcpy(p, r.m.data(), sizeof(T) * 9);
}

template <class T>
std::size_t euler_to_matrix_impl(const T* a, std::size_t n, const Convention& conv, T* m,
                                 unsigned threads) {
  const detail::KernelTable* k = detail::current_kernels();
  const auto kernel = k ? detail::typed<T>(*k).euler_to_matrix : nullptr;
  const detail::AxisParams p = detail::make_axis_params(conv);
  return run_elementwise(
      a, 3, m, 9, n, threads,
      [&](std::size_t b, std::size_t e) {
        return kernel ? kernel(a + 3 * b, e - b, p, m + 9 * b) : detail::KernelCount{};
      },
      [&](std::size_t i) { store_matrix(to_matrix(load_angles(a + 3 * i, conv)), m + 9 * i); });
}

template <class T>
std::size_t euler_to_quat_impl(const T* a, std::size_t n, const Convention& conv, QuatOrder order,
                               T* q, unsigned threads) {
  const detail::KernelTable* k = detail::current_kernels();
  const auto kernel = k ? detail::typed<T>(*k).euler_to_quat : nullptr;
  const detail::AxisParams p = detail::make_axis_params(conv);
  const bool xyzw = order == QuatOrder::xyzw;
  return run_elementwise(
      a, 3, q, 4, n, threads,
      [&](std::size_t b, std::size_t e) {
        return kernel ? kernel(a + 3 * b, e - b, p, xyzw, q + 4 * b) : detail::KernelCount{};
      },
      [&](std::size_t i) {
        store_quat(to_quaternion(load_angles(a + 3 * i, conv)), order, q + 4 * i);
      });
}

template <class T>
std::size_t matrix_to_quat_impl(const T* m, std::size_t n, QuatOrder order, T* q,
                                unsigned threads) {
  const detail::KernelTable* k = detail::current_kernels();
  const auto kernel = k ? detail::typed<T>(*k).matrix_to_quat : nullptr;
  const bool xyzw = order == QuatOrder::xyzw;
  return run_elementwise(
      m, 9, q, 4, n, threads,
      [&](std::size_t b, std::size_t e) {
        return kernel ? kernel(m + 9 * b, e - b, xyzw, q + 4 * b) : detail::KernelCount{};
      },
      [&](std::size_t i) { store_quat(to_quaternion(load_matrix(m + 9 * i)), order, q + 4 * i); });
}

template <class T>
std::size_t quat_to_matrix_impl(const T* q, std::size_t n, QuatOrder order, T* m,
                                unsigned threads, double unit_tolerance) {
  const detail::KernelTable* k = detail::current_kernels();
  const auto kernel = k ? detail::typed<T>(*k).quat_to_matrix : nullptr;
  const bool xyzw = order == QuatOrder::xyzw;
  const T tol = static_cast<T>(unit_tolerance);
  return run_elementwise(
      q, 4, m, 9, n, threads,
      [&](std::size_t b, std::size_t e) {
        return kernel ? kernel(q + 4 * b, e - b, xyzw, tol, m + 9 * b) : detail::KernelCount{};
      },
      [&](std::size_t i) {
        const Quaternion<T> qi = load_quat(q + 4 * i, order);
        if (unit_within(qi, tol))
          store_matrix(to_matrix(qi), m + 9 * i);
        else
          fill_nan(m + 9 * i, 9);
      });
}

}  // namespace

#define GIMBAL_BATCH_DEFINE(T)                                                                     \
  std::size_t matrix_to_euler(const T* matrices, std::size_t n, const Convention& conv, T* angles, \
                              const EulerBatchOptions& options) {                                  \
    return matrix_to_euler_impl<T>(matrices, n, conv, angles, options);                            \
  }                                                                                                \
  std::size_t quat_to_euler(const T* quats, std::size_t n, QuatOrder order,                        \
                            const Convention& conv, T* angles, const EulerBatchOptions& options) { \
    return quat_to_euler_impl<T>(quats, n, order, conv, angles, options);                          \
  }                                                                                                \
  std::size_t euler_to_matrix(const T* angles, std::size_t n, const Convention& conv, T* matrices, \
                              unsigned threads) {                                                  \
    return euler_to_matrix_impl<T>(angles, n, conv, matrices, threads);                            \
  }                                                                                                \
  std::size_t matrix_to_quat(const T* matrices, std::size_t n, QuatOrder order, T* quats,          \
                             unsigned threads) {                                                   \
    return matrix_to_quat_impl<T>(matrices, n, order, quats, threads);                             \
  }                                                                                                \
  std::size_t quat_to_matrix(const T* quats, std::size_t n, QuatOrder order, T* matrices,          \
                             unsigned threads, double unit_tolerance) {                            \
    return quat_to_matrix_impl<T>(quats, n, order, matrices, threads, unit_tolerance);             \
  }                                                                                                \
  std::size_t euler_to_quat(const T* angles, std::size_t n, const Convention& conv,                \
                            QuatOrder order, T* quats, unsigned threads) {                         \
    return euler_to_quat_impl<T>(angles, n, conv, order, quats, threads);                          \
  }

GIMBAL_BATCH_DEFINE(double)
GIMBAL_BATCH_DEFINE(float)
#undef GIMBAL_BATCH_DEFINE

}  // namespace gimbal::batch

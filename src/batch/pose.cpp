// The entry points of gimbal/batch/pose.hpp: the SIMD kernels of the dispatched target
// (kernel_pose.cpp) on whole blocks, the scalar element below for the tail (and for
// everything on the scalar target): the arithmetic of core/pose.hpp written out entry by
// entry, in the kernels' order, so both give the same bits. Split over threads by run_chunks.
// Memory-bound: a point is 24 bytes in and 24 out for 9 multiplies, a pose 128 bytes.

#include "gimbal/batch/pose.hpp"

#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <limits>
#include <utility>
#include <vector>

#include "block_sums.hpp"
#include "gimbal/convert/quaternion_matrix.hpp"
#include "gimbal/convert/rotation_check.hpp"
#include "kernel_params.hpp"
#include "run_chunks.hpp"

namespace gimbal::batch {
namespace {

using detail::InputChecks;
using detail::KernelCount;
using detail::TypedKernels;

/// 1 when any of the `count` values is NaN or Inf: x * 0 is NaN exactly then (no branch, so
/// the loops stay vectorised).
template <class T>
inline std::size_t non_finite(const T* v, std::size_t count) {
  T s = v[0] * T(0);
  for (std::size_t k = 1; k < count; ++k) s += v[k] * T(0);
  return s != s ? 1 : 0;
}

/// The rotation_tolerance test on one pose (16 numbers), in the kernels' arithmetic
/// (RigidMask and NotRotation in kernel_pose.cpp / simd-inl.hpp, so that the SIMD blocks and
/// the scalar tail refuse the same poses): true when the check is off, or the rotation block R
/// has max |R^T R - I| and |det R - 1| within the tolerance and det R > 0, the translation is
/// finite and the bottom row is 0 0 0 1 within the tolerance.
template <class T>
bool rigid(const InputChecks<T>& c, const T* m) {
  if (!c.rotation) return true;
  const T tol = c.rotation_tolerance;
  const auto within = [tol](T v) { return std::abs(v) <= tol; };  // false for NaN
  const T r[9] = {m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]};
  // g(i, j) = column i . column j of R, summed down the rows.
  const auto g = [&r](int i, int j) {
    return r[i] * r[j] + r[3 + i] * r[3 + j] + r[6 + i] * r[6 + j];
  };
  const T det = r[0] * (r[4] * r[8] - r[5] * r[7]) - r[1] * (r[3] * r[8] - r[5] * r[6]) +
                r[2] * (r[3] * r[7] - r[4] * r[6]);
  bool ok = within(g(0, 0) - T(1)) && within(g(1, 1) - T(1)) && within(g(2, 2) - T(1)) &&
            within(g(0, 1)) && within(g(0, 2)) && within(g(1, 2)) && within(det - T(1)) &&
            det > T(0);
  for (int k = 0; k < 3; ++k) ok = ok && within(m[4 * k + 3] * T(0) + m[12 + k]);
  return ok && within(m[15] - T(1));
}

/// Writes `count` outputs (NaN for all of them when `ok` is false) and returns non_finite.
template <class T>
std::size_t finish(const T* c, std::size_t count, bool ok, T* o) {
  for (std::size_t k = 0; k < count; ++k) o[k] = ok ? c[k] : std::numeric_limits<T>::quiet_NaN();
  return ok ? non_finite(c, count) : 1;
}

/// One point: o = R p + t, ((r0 x + r1 y) + r2 z) + t; for a direction with one pose t = 0
/// is added (one_pose), with many k t = 0 t (as the kernels: ApplyPoseKernel, ApplyPosesKernel).
template <class T>
std::size_t apply_point(const T* m, const T* p, bool direction, bool one_pose, bool ok, T* o) {
  const T x = p[0], y = p[1], z = p[2];
  const T k = direction ? T(0) : T(1);
  T c[3];
  for (int i = 0; i < 3; ++i)
    c[i] = m[4 * i] * x + m[4 * i + 1] * y + m[4 * i + 2] * z +
           (one_pose ? (direction ? T(0) : m[4 * i + 3]) : k * m[4 * i + 3]);
  return finish(c, 3, ok, o);
}

/// [Ra Rb, Ra tb + ta] and the bottom row 0 0 0 1, for one element.
template <class T>
std::size_t compose_one(const T* a, const T* b, bool ok, T* o) {
  T c[12];
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 4; ++j)
      c[4 * i + j] = a[4 * i] * b[j] + a[4 * i + 1] * b[4 + j] + a[4 * i + 2] * b[8 + j];
    c[4 * i + 3] += a[4 * i + 3];
  }
  o[12] = o[13] = o[14] = T(0);
  o[15] = T(1);
  return finish(c, 12, ok, o);
}

/// [R^T, -R^T t] and the bottom row 0 0 0 1, for one element.
template <class T>
std::size_t inverse_one(const T* m, bool ok, T* o) {
  T c[12];
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) c[4 * i + j] = m[4 * j + i];
    c[4 * i + 3] = -(m[i] * m[3] + m[4 + i] * m[7] + m[8 + i] * m[11]);
  }
  o[12] = o[13] = o[14] = T(0);
  o[15] = T(1);
  return finish(c, 12, ok, o);
}

/// The kernel table's entries of type T, or null on the scalar target.
template <class T>
const TypedKernels<T>* kernels() {
  const detail::KernelTable* k = detail::current_kernels();
  return k ? &detail::typed<T>(*k) : nullptr;
}

/// Threads for an output of out_bytes that may alias inputs: one when a range overlaps the
/// output other than exactly (in place), so that every block is read before it is written.
unsigned threads_for(const BatchOptions& o, const void* out, std::size_t out_bytes,
                     std::initializer_list<std::pair<const void*, std::size_t>> inputs) {
  for (const auto& [p, bytes] : inputs)
    if (p != out && detail::overlaps(p, bytes, out, out_bytes)) return 1u;
  return o.threads.value_or(1u);
}

/// Runs `kernel(begin, end) -> KernelCount` (may be null: none) and then `scalar(i)` for the
/// elements it left, chunk by chunk over the threads; returns the non-finite count.
template <class K, class S>
std::size_t run(std::size_t n, unsigned threads, const K& kernel, const S& scalar) {
  return detail::run_chunks(n, threads, [&](std::size_t begin, std::size_t end) {
    const KernelCount c = kernel(begin, end);
    std::size_t bad = c.nonfinite;
    for (std::size_t i = begin + c.done; i < end; ++i) bad += scalar(i);
    return bad;
  });
}

template <class T>
std::size_t apply_pose_t(const T* pose, const T* points, std::size_t n, T* out, bool direction,
                         const BatchOptions& options) {
  const InputChecks<T> checks = detail::make_input_checks<T>(options);
  if (!rigid(checks, pose)) {  // checked once: every output NaN
    for (std::size_t i = 0; i < 3 * n; ++i) out[i] = std::numeric_limits<T>::quiet_NaN();
    return n;
  }
  const TypedKernels<T>* k = kernels<T>();
  return run(
      n, threads_for(options, out, 3 * n * sizeof(T), {{points, 3 * n * sizeof(T)}}),
      [&](std::size_t b, std::size_t e) {
        return k && k->apply_pose
                   ? k->apply_pose(pose, points + 3 * b, e - b, direction, out + 3 * b)
                   : KernelCount{};
      },
      [&](std::size_t i) {
        return apply_point(pose, points + 3 * i, direction, true, true, out + 3 * i);
      });
}

template <class T>
std::size_t apply_poses_t(const T* poses, const T* points, std::size_t n, T* out, bool direction,
                          const BatchOptions& options) {
  const InputChecks<T> checks = detail::make_input_checks<T>(options);
  const TypedKernels<T>* k = kernels<T>();
  return run(
      n, threads_for(options, out, 3 * n * sizeof(T), {{points, 3 * n * sizeof(T)}}),
      [&](std::size_t b, std::size_t e) {
        return k && k->apply_poses ? k->apply_poses(poses + 16 * b, points + 3 * b, e - b,
                                                    direction, checks, out + 3 * b)
                                   : KernelCount{};
      },
      [&](std::size_t i) {
        const T* m = poses + 16 * i;
        return apply_point(m, points + 3 * i, direction, false, rigid(checks, m), out + 3 * i);
      });
}

template <class T>
std::size_t compose_t(const T* a, std::size_t na, const T* b, std::size_t nb, std::size_t n, T* out,
                      const BatchOptions& options) {
  const InputChecks<T> checks = detail::make_input_checks<T>(options);
  const TypedKernels<T>* k = kernels<T>();
  const std::size_t sa = na == 1 ? 0 : 16, sb = nb == 1 ? 0 : 16;
  // A broadcast pose is checked once (the others element by element below).
  const bool a_ok = sa != 0 || rigid(checks, a), b_ok = sb != 0 || rigid(checks, b);
  return run(
      n,
      threads_for(options, out, 16 * n * sizeof(T),
                  {{a, 16 * na * sizeof(T)}, {b, 16 * nb * sizeof(T)}}),
      [&](std::size_t begin, std::size_t end) {
        return k && k->compose_poses
                   ? k->compose_poses(a + sa * begin, sa == 0, b + sb * begin, sb == 0, end - begin,
                                      checks, out + 16 * begin)
                   : KernelCount{};
      },
      [&](std::size_t i) {
        const T* x = a + sa * i;
        const T* y = b + sb * i;
        const bool ok = (sa ? rigid(checks, x) : a_ok) && (sb ? rigid(checks, y) : b_ok);
        return compose_one(x, y, ok, out + 16 * i);
      });
}

template <class T>
std::size_t inverse_t(const T* poses, std::size_t n, T* out, const BatchOptions& options) {
  const InputChecks<T> checks = detail::make_input_checks<T>(options);
  const TypedKernels<T>* k = kernels<T>();
  return run(
      n, threads_for(options, out, 16 * n * sizeof(T), {{poses, 16 * n * sizeof(T)}}),
      [&](std::size_t b, std::size_t e) {
        return k && k->inverse_poses ? k->inverse_poses(poses + 16 * b, e - b, checks, out + 16 * b)
                                     : KernelCount{};
      },
      [&](std::size_t i) {
        const T* m = poses + 16 * i;
        return inverse_one(m, rigid(checks, m), out + 16 * i);
      });
}

template <class T>
std::size_t from_matrices_t(const T* t, const T* R, std::size_t n, T* out,
                            const BatchOptions& options) {
  return detail::run_chunks(n, options.threads.value_or(1u),
                            [&](std::size_t begin, std::size_t end) {
                              std::size_t bad = 0;
                              for (std::size_t i = begin; i < end; ++i) {
                                const T* r = R + 9 * i;
                                const T* v = t + 3 * i;
                                T c[12];
                                for (int row = 0; row < 3; ++row) {
                                  for (int j = 0; j < 3; ++j) c[4 * row + j] = r[3 * row + j];
                                  c[4 * row + 3] = v[row];
                                }
                                T* o = out + 16 * i;
                                o[12] = o[13] = o[14] = T(0);
                                o[15] = T(1);
                                bad += finish(c, 12, true, o);
                              }
                              return bad;
                            });
}

template <class T>
std::size_t from_quaternions_t(const T* t, const T* q, std::size_t n, QuaternionOrder order, T* out,
                               const BatchOptions& options) {
  const InputChecks<T> checks = detail::make_input_checks<T>(options);
  const TypedKernels<T>* k = kernels<T>();
  const bool xyzw = order == QuaternionOrder::xyzw;
  return run(
      n, options.threads.value_or(1u),
      [&](std::size_t b, std::size_t e) {
        return k && k->poses_from_quaternions
                   ? k->poses_from_quaternions(t ? t + 3 * b : nullptr, q + 4 * b, e - b, xyzw,
                                               checks, out + 16 * b)
                   : KernelCount{};
      },
      [&](std::size_t i) {
        const Quaternion<T> qi = Quaternion<T>::from(order, q + 4 * i);
        const bool ok = !checks.unit || std::abs(qi.squared_norm() - T(1)) <= checks.unit_tolerance;
        const Mat3<T> r = gimbal::detail::unchecked_to_matrix(qi);
        T c[12];
        for (int row = 0; row < 3; ++row) {
          for (int j = 0; j < 3; ++j) c[4 * row + j] = r(row, j);
          c[4 * row + 3] = t ? t[3 * i + static_cast<std::size_t>(row)] : T(0);
        }
        T* o = out + 16 * i;
        o[12] = o[13] = o[14] = T(0);
        o[15] = T(1);
        return finish(c, 12, ok, o);
      });
}

/// Sums for mean_poses: w_i times entries 0..11 (the rotation block and the translation) and
/// w_i, in double; returns the refused count.
std::size_t sum_poses(const double* m, const double* w, std::size_t count,
                      const InputChecks<double>& c, double* acc) {
  const TypedKernels<double>* k = kernels<double>();
  const KernelCount kc = k && k->pose_sums ? k->pose_sums(m, w, count, c, acc) : KernelCount{};
  std::size_t bad = kc.nonfinite;
  for (std::size_t i = kc.done; i < count; ++i) {
    const double* e = m + 16 * i;
    if (non_finite(e, 12) || !detail::weight_ok(w, i) || !rigid(c, e)) {
      ++bad;
      continue;
    }
    const double wi = w ? w[i] : 1.0;
    for (std::size_t j = 0; j < 12; ++j) acc[j] += wi * e[j];
    acc[12] += wi;
  }
  return bad;
}

template <class T>
std::size_t mean_poses_t(const T* m, std::size_t n, const T* w, T* out, const BatchOptions& o) {
  const InputChecks<double> c = detail::make_input_checks<double>(o);
  long double s[13];
  const std::size_t refused = detail::mean_sums<13>(
      n, o.threads.value_or(1u),
      [&](std::size_t first, std::size_t count, double* acc) {
        std::vector<double> ms, ws;
        const double* md = detail::as_double(m + 16 * first, 16 * count, ms);
        const double* wd = w ? detail::as_double(w + first, count, ws) : nullptr;
        return sum_poses(md, wd, count, c, acc);
      },
      s);
  if (refused != 0 || n == 0 || !(s[12] > 0)) {
    for (int k = 0; k < 16; ++k) out[k] = std::numeric_limits<T>::quiet_NaN();
    return refused;
  }
  Mat3<double> M;
  for (int row = 0; row < 3; ++row)
    for (int j = 0; j < 3; ++j) M(row, j) = static_cast<double>(s[4 * row + j] / s[12]);
  const Mat3<double> R = nearest_rotation(M);
  for (int row = 0; row < 3; ++row) {
    for (int j = 0; j < 3; ++j) out[4 * row + j] = static_cast<T>(R(row, j));
    out[4 * row + 3] = static_cast<T>(s[4 * row + 3] / s[12]);
  }
  out[12] = out[13] = out[14] = T(0);
  out[15] = T(1);
  return 0;
}

}  // namespace

std::size_t apply_pose(const double* pose, const double* points, std::size_t n, double* out,
                       bool direction, const BatchOptions& options) {
  return apply_pose_t(pose, points, n, out, direction, options);
}
std::size_t apply_pose(const float* pose, const float* points, std::size_t n, float* out,
                       bool direction, const BatchOptions& options) {
  return apply_pose_t(pose, points, n, out, direction, options);
}
std::size_t apply_poses(const double* poses, const double* points, std::size_t n, double* out,
                        bool direction, const BatchOptions& options) {
  return apply_poses_t(poses, points, n, out, direction, options);
}
std::size_t apply_poses(const float* poses, const float* points, std::size_t n, float* out,
                        bool direction, const BatchOptions& options) {
  return apply_poses_t(poses, points, n, out, direction, options);
}
std::size_t compose_poses(const double* a, std::size_t a_count, const double* b,
                          std::size_t b_count, std::size_t n, double* out,
                          const BatchOptions& options) {
  return compose_t(a, a_count, b, b_count, n, out, options);
}
std::size_t compose_poses(const float* a, std::size_t a_count, const float* b, std::size_t b_count,
                          std::size_t n, float* out, const BatchOptions& options) {
  return compose_t(a, a_count, b, b_count, n, out, options);
}
std::size_t inverse_poses(const double* poses, std::size_t n, double* out,
                          const BatchOptions& options) {
  return inverse_t(poses, n, out, options);
}
std::size_t inverse_poses(const float* poses, std::size_t n, float* out,
                          const BatchOptions& options) {
  return inverse_t(poses, n, out, options);
}
std::size_t poses_from_matrices(const double* translations, const double* matrices, std::size_t n,
                                double* out, const BatchOptions& options) {
  return from_matrices_t(translations, matrices, n, out, options);
}
std::size_t poses_from_matrices(const float* translations, const float* matrices, std::size_t n,
                                float* out, const BatchOptions& options) {
  return from_matrices_t(translations, matrices, n, out, options);
}

std::size_t poses_from_quaternions(const double* translations, const double* quats, std::size_t n,
                                   QuaternionOrder order, double* out,
                                   const BatchOptions& options) {
  return from_quaternions_t(translations, quats, n, order, out, options);
}
std::size_t poses_from_quaternions(const float* translations, const float* quats, std::size_t n,
                                   QuaternionOrder order, float* out, const BatchOptions& options) {
  return from_quaternions_t(translations, quats, n, order, out, options);
}
std::size_t mean_poses(const double* poses, std::size_t n, const double* weights, double* out,
                       const BatchOptions& options) {
  return mean_poses_t(poses, n, weights, out, options);
}
std::size_t mean_poses(const float* poses, std::size_t n, const float* weights, float* out,
                       const BatchOptions& options) {
  return mean_poses_t(poses, n, weights, out, options);
}

}  // namespace gimbal::batch

// The entry points of gimbal/batch/pose.hpp: one pose applied to points through the SIMD
// kernel of the dispatched target (kernel_pose.cpp) with the scalar point for the tail; the
// other functions as plain loops over the elements (the arithmetic of core/pose.hpp written out
// entry by entry). Split over threads by run_chunks. Memory-bound: a point is 24 bytes in and
// 24 out for 9 multiplies.

#include "gimbal/batch/pose.hpp"

#include <cstddef>

#include "kernel_params.hpp"
#include "run_chunks.hpp"

namespace gimbal::batch {
namespace {

/// 1 when any of the three values is NaN or Inf: x * 0 is NaN exactly then (no branch, so
/// the loops stay vectorised).
template <class T>
inline std::size_t non_finite3(T a, T b, T c) {
  const T s = a * T(0) + b * T(0) + c * T(0);
  return s != s ? 1 : 0;
}

/// One point of apply_one: o[3i..3i+3) = R p[3i..3i+3) (+ t unless direction).
template <class T>
std::size_t apply_one_scalar_point(const T* m, const T* p, std::size_t i, T* o, bool direction) {
  const T x = p[3 * i], y = p[3 * i + 1], z = p[3 * i + 2];
  const T a = m[0] * x + m[1] * y + m[2] * z + (direction ? T(0) : m[3]);
  const T b = m[4] * x + m[5] * y + m[6] * z + (direction ? T(0) : m[7]);
  const T c = m[8] * x + m[9] * y + m[10] * z + (direction ? T(0) : m[11]);
  o[3 * i] = a;
  o[3 * i + 1] = b;
  o[3 * i + 2] = c;
  return non_finite3(a, b, c);
}

/// One pose for points [begin, end): the target's SIMD kernel (kernel_pose.cpp) on whole
/// vectors, the scalar point for the rest (and for everything on the scalar target).
template <class T>
std::size_t apply_one(const T* m, const T* p, std::size_t begin, std::size_t end, T* o,
                      bool direction) {
  std::size_t bad = 0, i = begin;
  const detail::KernelTable* k = detail::current_kernels();
  if (k && detail::typed<T>(*k).apply_pose) {
    const detail::KernelCount c =
        detail::typed<T>(*k).apply_pose(m, p + 3 * begin, end - begin, direction, o + 3 * begin);
    i += c.done;
    bad += c.nonfinite;
  }
  for (; i < end; ++i) bad += apply_one_scalar_point(m, p, i, o, direction);
  return bad;
}

template <class T>
std::size_t apply_many(const T* m, const T* p, std::size_t begin, std::size_t end, T* o,
                       bool direction) {
  const T k = direction ? T(0) : T(1);
  std::size_t bad = 0;
  for (std::size_t i = begin; i < end; ++i) {
    const T* r = m + 16 * i;
    const T x = p[3 * i], y = p[3 * i + 1], z = p[3 * i + 2];
    const T a = r[0] * x + r[1] * y + r[2] * z + k * r[3];
    const T b = r[4] * x + r[5] * y + r[6] * z + k * r[7];
    const T c = r[8] * x + r[9] * y + r[10] * z + k * r[11];
    o[3 * i] = a;
    o[3 * i + 1] = b;
    o[3 * i + 2] = c;
    bad += non_finite3(a, b, c);
  }
  return bad;
}

/// [Ra Rb, Ra tb + ta] and the bottom row 0 0 0 1, for one element.
template <class T>
std::size_t compose_one(const T* a, const T* b, T* o) {
  T c[16];
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 4; ++j)
      c[4 * i + j] = a[4 * i] * b[j] + a[4 * i + 1] * b[4 + j] + a[4 * i + 2] * b[8 + j];
    c[4 * i + 3] += a[4 * i + 3];
  }
  c[12] = c[13] = c[14] = T(0);
  c[15] = T(1);
  T s = T(0);
  for (int k = 0; k < 12; ++k) s += c[k] * T(0);
  for (int k = 0; k < 16; ++k) o[k] = c[k];
  return s != s ? 1 : 0;
}

template <class T>
std::size_t inverse_one(const T* m, T* o) {
  T c[16];
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) c[4 * i + j] = m[4 * j + i];
    c[4 * i + 3] = -(m[i] * m[3] + m[4 + i] * m[7] + m[8 + i] * m[11]);
  }
  c[12] = c[13] = c[14] = T(0);
  c[15] = T(1);
  T s = T(0);
  for (int k = 0; k < 12; ++k) s += c[k] * T(0);
  for (int k = 0; k < 16; ++k) o[k] = c[k];
  return s != s ? 1 : 0;
}

unsigned threads_of(const BatchOptions& o) { return o.threads.value_or(1u); }

template <class T>
std::size_t apply_pose_t(const T* pose, const T* points, std::size_t n, T* out, bool direction,
                         const BatchOptions& options) {
  const unsigned t =
      detail::overlaps(points, 3 * n * sizeof(T), out, 3 * n * sizeof(T)) && points != out
          ? 1u
          : threads_of(options);
  return detail::run_chunks(n, t, [&](std::size_t b, std::size_t e) {
    return apply_one(pose, points, b, e, out, direction);
  });
}

template <class T>
std::size_t apply_poses_t(const T* poses, const T* points, std::size_t n, T* out, bool direction,
                          const BatchOptions& options) {
  const unsigned t =
      detail::overlaps(points, 3 * n * sizeof(T), out, 3 * n * sizeof(T)) && points != out
          ? 1u
          : threads_of(options);
  return detail::run_chunks(n, t, [&](std::size_t b, std::size_t e) {
    return apply_many(poses, points, b, e, out, direction);
  });
}

template <class T>
std::size_t compose_t(const T* a, std::size_t na, const T* b, std::size_t nb, std::size_t n, T* out,
                      const BatchOptions& options) {
  const std::size_t sa = na == 1 ? 0 : 16, sb = nb == 1 ? 0 : 16;
  const bool alias = detail::overlaps(a, 16 * na * sizeof(T), out, 16 * n * sizeof(T)) ||
                     detail::overlaps(b, 16 * nb * sizeof(T), out, 16 * n * sizeof(T));
  return detail::run_chunks(n, alias ? 1u : threads_of(options),
                            [&](std::size_t begin, std::size_t end) {
                              std::size_t bad = 0;
                              for (std::size_t i = begin; i < end; ++i)
                                bad += compose_one(a + sa * i, b + sb * i, out + 16 * i);
                              return bad;
                            });
}

template <class T>
std::size_t inverse_t(const T* poses, std::size_t n, T* out, const BatchOptions& options) {
  const bool alias = detail::overlaps(poses, 16 * n * sizeof(T), out, 16 * n * sizeof(T));
  return detail::run_chunks(n, alias ? 1u : threads_of(options),
                            [&](std::size_t begin, std::size_t end) {
                              std::size_t bad = 0;
                              for (std::size_t i = begin; i < end; ++i)
                                bad += inverse_one(poses + 16 * i, out + 16 * i);
                              return bad;
                            });
}

template <class T>
std::size_t from_matrices_t(const T* t, const T* R, std::size_t n, T* out,
                            const BatchOptions& options) {
  return detail::run_chunks(n, threads_of(options), [&](std::size_t begin, std::size_t end) {
    std::size_t bad = 0;
    for (std::size_t i = begin; i < end; ++i) {
      const T* r = R + 9 * i;
      const T* v = t + 3 * i;
      T* o = out + 16 * i;
      T s = T(0);
      for (int row = 0; row < 3; ++row) {
        for (int j = 0; j < 3; ++j) o[4 * row + j] = r[3 * row + j];
        o[4 * row + 3] = v[row];
      }
      for (int k = 0; k < 12; ++k) s += o[k] * T(0);
      o[12] = o[13] = o[14] = T(0);
      o[15] = T(1);
      bad += s != s ? 1 : 0;
    }
    return bad;
  });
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

}  // namespace gimbal::batch

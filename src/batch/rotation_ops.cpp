// The rotation operations of gimbal/batch/batch.hpp (apply, inverse, compose, geodesic
// distance, rotation vector <-> matrix, means): the array split into chunks for the worker
// threads, the dispatched kernel (kernel_rotation_ops.cpp, kernel_rotvec.cpp) on each chunk's
// full vectors, the scalar reference (rotation_ops_scalar.hpp) on the tail and on the "scalar"
// target.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>
#include <vector>

#include "block_sums.hpp"
#include "gimbal/batch/batch.hpp"
#include "gimbal/convert/rotation_check.hpp"
#include "kernel_params.hpp"
#include "rotation_ops_scalar.hpp"
#include "run_chunks.hpp"

namespace gimbal::batch {
namespace {

using detail::as_double;
using detail::InputChecks;
using detail::KernelCount;
using detail::mean_sums;
using detail::weight_ok;

unsigned thread_count(const BatchOptions& o) { return o.threads.value_or(1u); }

/// Element-wise work over two operands, each n elements or one broadcast (count 1):
/// `kernel(b, e)` runs the target's kernel on [b, e) and returns what it did, `one(i)` the
/// scalar reference for element i. An output that overlaps an input runs on one thread.
template <class T, class Kernel, class One>
std::size_t run_two(const T* a, std::size_t a_count, std::size_t a_width, const T* b,
                    std::size_t b_count, std::size_t b_width, T* out, std::size_t out_width,
                    std::size_t n, unsigned threads, const Kernel& kernel, const One& one) {
  const std::size_t ob = n * out_width * sizeof(T);
  const bool alias = detail::overlaps(a, a_count * a_width * sizeof(T), out, ob) ||
                     (b && detail::overlaps(b, b_count * b_width * sizeof(T), out, ob));
  return detail::run_chunks(n, alias ? 1u : threads, [&](std::size_t begin, std::size_t end) {
    const KernelCount k = kernel(begin, end);
    std::size_t bad = k.nonfinite;
    for (std::size_t i = begin + k.done; i < end; ++i) bad += one(i);
    return bad;
  });
}

/// The pointer to element i of an operand of `count` elements, `width` numbers each.
template <class T>
const T* at(const T* p, std::size_t count, std::size_t width, std::size_t i) {
  return count == 1 ? p : p + width * i;
}

template <class T>
const detail::TypedKernels<T>* kernels() {
  const detail::KernelTable* k = detail::current_kernels();
  return k ? &detail::typed<T>(*k) : nullptr;
}

bool xyzw_of(QuaternionOrder o) { return o == QuaternionOrder::xyzw; }

template <class T>
std::size_t apply_quaternions_t(const T* q, std::size_t nq, const T* v, std::size_t nv,
                                std::size_t n, QuaternionOrder order, T* out,
                                const ApplyOptions& o) {
  const auto* k = kernels<T>();
  const auto kernel = k ? k->apply_quaternion : nullptr;
  const InputChecks<T> c = detail::make_input_checks<T>(o);
  const bool xyzw = xyzw_of(order);
  return run_two(
      q, nq, 4, v, nv, 3, out, 3, n, thread_count(o),
      [&](std::size_t b, std::size_t e) {
        return kernel ? kernel(at(q, nq, 4, b), nq == 1, at(v, nv, 3, b), nv == 1, e - b, xyzw,
                               o.inverse, c, out + 3 * b)
                      : KernelCount{};
      },
      [&](std::size_t i) {
        return detail::apply_quaternion_one(at(q, nq, 4, i), at(v, nv, 3, i), xyzw, o.inverse, c,
                                            out + 3 * i);
      });
}

template <class T>
std::size_t apply_matrices_t(const T* m, std::size_t nm, const T* v, std::size_t nv, std::size_t n,
                             T* out, const ApplyOptions& o) {
  const auto* k = kernels<T>();
  const auto kernel = k ? k->apply_matrix : nullptr;
  const InputChecks<T> c = detail::make_input_checks<T>(o);
  return run_two(
      m, nm, 9, v, nv, 3, out, 3, n, thread_count(o),
      [&](std::size_t b, std::size_t e) {
        return kernel ? kernel(at(m, nm, 9, b), nm == 1, at(v, nv, 3, b), nv == 1, e - b, o.inverse,
                               c, out + 3 * b)
                      : KernelCount{};
      },
      [&](std::size_t i) {
        return detail::apply_matrix_one(at(m, nm, 9, i), at(v, nv, 3, i), o.inverse, c,
                                        out + 3 * i);
      });
}

/// inverse_quaternions (canonical) and conjugate_quaternions (w's sign kept).
template <class T>
std::size_t inverse_quaternions_t(const T* q, std::size_t n, QuaternionOrder order, bool canonical,
                                  T* out, const BatchOptions& o) {
  const auto* k = kernels<T>();
  const auto kernel = k ? k->inverse_quaternion : nullptr;
  const InputChecks<T> c = detail::make_input_checks<T>(o);
  const bool xyzw = xyzw_of(order);
  return run_two<T>(
      q, n, 4, nullptr, 0, 0, out, 4, n, thread_count(o),
      [&](std::size_t b, std::size_t e) {
        return kernel ? kernel(q + 4 * b, e - b, xyzw, canonical, c, out + 4 * b) : KernelCount{};
      },
      [&](std::size_t i) {
        return canonical ? detail::inverse_quaternion_one(q + 4 * i, xyzw, c, out + 4 * i)
                         : detail::conjugate_quaternion_one(q + 4 * i, xyzw, c, out + 4 * i);
      });
}

template <class T>
std::size_t copy_quaternions_t(const T* q, std::size_t n, T* out, const BatchOptions& o) {
  const auto* k = kernels<T>();
  const auto kernel = k ? k->copy_quaternion : nullptr;
  const InputChecks<T> c = detail::make_input_checks<T>(o);
  return run_two<T>(
      q, n, 4, nullptr, 0, 0, out, 4, n, thread_count(o),
      [&](std::size_t b, std::size_t e) {
        return kernel ? kernel(q + 4 * b, e - b, c, out + 4 * b) : KernelCount{};
      },
      [&](std::size_t i) { return detail::copy_quaternion_one(q + 4 * i, c, out + 4 * i); });
}

template <class T>
std::size_t inverse_matrices_t(const T* m, std::size_t n, T* out, const BatchOptions& o) {
  const auto* k = kernels<T>();
  const auto kernel = k ? k->inverse_matrix : nullptr;
  const InputChecks<T> c = detail::make_input_checks<T>(o);
  return run_two<T>(
      m, n, 9, nullptr, 0, 0, out, 9, n, thread_count(o),
      [&](std::size_t b, std::size_t e) {
        return kernel ? kernel(m + 9 * b, e - b, c, out + 9 * b) : KernelCount{};
      },
      [&](std::size_t i) { return detail::inverse_matrix_one(m + 9 * i, c, out + 9 * i); });
}

template <class T>
std::size_t compose_quaternions_t(const T* a, std::size_t na, const T* b, std::size_t nb,
                                  std::size_t n, QuaternionOrder order, T* out,
                                  const BatchOptions& o) {
  const auto* k = kernels<T>();
  const auto kernel = k ? k->compose_quaternion : nullptr;
  const InputChecks<T> c = detail::make_input_checks<T>(o);
  const bool xyzw = xyzw_of(order);
  return run_two(
      a, na, 4, b, nb, 4, out, 4, n, thread_count(o),
      [&](std::size_t s, std::size_t e) {
        return kernel ? kernel(at(a, na, 4, s), na == 1, at(b, nb, 4, s), nb == 1, e - s, xyzw, c,
                               out + 4 * s)
                      : KernelCount{};
      },
      [&](std::size_t i) {
        return detail::compose_quaternion_one(at(a, na, 4, i), at(b, nb, 4, i), xyzw, c,
                                              out + 4 * i);
      });
}

template <class T>
std::size_t compose_matrices_t(const T* a, std::size_t na, const T* b, std::size_t nb,
                               std::size_t n, T* out, const BatchOptions& o) {
  const auto* k = kernels<T>();
  const auto kernel = k ? k->compose_matrix : nullptr;
  const InputChecks<T> c = detail::make_input_checks<T>(o);
  return run_two(
      a, na, 9, b, nb, 9, out, 9, n, thread_count(o),
      [&](std::size_t s, std::size_t e) {
        return kernel ? kernel(at(a, na, 9, s), na == 1, at(b, nb, 9, s), nb == 1, e - s, c,
                               out + 9 * s)
                      : KernelCount{};
      },
      [&](std::size_t i) {
        return detail::compose_matrix_one(at(a, na, 9, i), at(b, nb, 9, i), c, out + 9 * i);
      });
}

template <class T>
std::size_t geodesic_t(const T* a, std::size_t na, const T* b, std::size_t nb, std::size_t n,
                       QuaternionOrder order, T* out, const BatchOptions& o) {
  const auto* k = kernels<T>();
  const auto kernel = k ? k->geodesic_quaternion : nullptr;
  const InputChecks<T> c = detail::make_input_checks<T>(o);
  const bool xyzw = xyzw_of(order);
  return run_two(
      a, na, 4, b, nb, 4, out, 1, n, thread_count(o),
      [&](std::size_t s, std::size_t e) {
        return kernel ? kernel(at(a, na, 4, s), na == 1, at(b, nb, 4, s), nb == 1, e - s, xyzw, c,
                               out + s)
                      : KernelCount{};
      },
      [&](std::size_t i) {
        return detail::geodesic_quaternion_one(at(a, na, 4, i), at(b, nb, 4, i), xyzw, c, out + i);
      });
}

template <class T>
std::size_t rotvec_to_matrix_t(const T* r, std::size_t n, T* m, const BatchOptions& o) {
  const auto* k = kernels<T>();
  const auto kernel = k ? k->rotvec_to_matrix : nullptr;
  return run_two<T>(
      r, n, 3, nullptr, 0, 0, m, 9, n, thread_count(o),
      [&](std::size_t b, std::size_t e) {
        return kernel ? kernel(r + 3 * b, e - b, m + 9 * b) : KernelCount{};
      },
      [&](std::size_t i) { return detail::rotvec_to_matrix_one(r + 3 * i, m + 9 * i); });
}

template <class T>
std::size_t matrix_to_rotvec_t(const T* m, std::size_t n, T* r, const BatchOptions& o) {
  const auto* k = kernels<T>();
  const auto kernel = k ? k->matrix_to_rotvec : nullptr;
  const InputChecks<T> c = detail::make_input_checks<T>(o);
  return run_two<T>(
      m, n, 9, nullptr, 0, 0, r, 3, n, thread_count(o),
      [&](std::size_t b, std::size_t e) {
        return kernel ? kernel(m + 9 * b, e - b, c, r + 3 * b) : KernelCount{};
      },
      [&](std::size_t i) { return detail::matrix_to_rotvec_one(m + 9 * i, c, r + 3 * i); });
}

template <class T>
std::size_t axis_angle_t(const T* axes, std::size_t nx, const T* angles, std::size_t na,
                         std::size_t n, bool matrix, QuaternionOrder order, T* out,
                         const BatchOptions& o) {
  const auto* k = kernels<T>();
  const auto kernel = k ? k->axis_angle : nullptr;
  const bool xyzw = xyzw_of(order);
  const std::size_t w = matrix ? 9 : 4;
  return run_two(
      axes, nx, 3, angles, na, 1, out, w, n, thread_count(o),
      [&](std::size_t b, std::size_t e) {
        return kernel ? kernel(at(axes, nx, 3, b), nx == 1, at(angles, na, 1, b), na == 1, e - b,
                               matrix, xyzw, out + w * b)
                      : KernelCount{};
      },
      [&](std::size_t i) {
        return detail::axis_angle_one(at(axes, nx, 3, i), at(angles, na, 1, i), matrix, xyzw,
                                      out + w * i);
      });
}

template <class T>
std::size_t to_axis_angle_t(const T* in, std::size_t n, bool matrix, QuaternionOrder order, T* axes,
                            T* angles, const BatchOptions& o) {
  const auto* k = kernels<T>();
  const auto kernel = k ? k->to_axis_angle : nullptr;
  const InputChecks<T> c = detail::make_input_checks<T>(o);
  const bool xyzw = xyzw_of(order);
  const std::size_t w = matrix ? 9 : 4;
  // Two outputs: the overlap test of run_two on the axes, and on the angles here.
  const bool alias = detail::overlaps(in, n * w * sizeof(T), angles, n * sizeof(T));
  return run_two<T>(
      in, n, w, nullptr, 0, 0, axes, 3, n, alias ? 1u : thread_count(o),
      [&](std::size_t b, std::size_t e) {
        return kernel ? kernel(in + w * b, e - b, matrix, xyzw, c, axes + 3 * b, angles + b)
                      : KernelCount{};
      },
      [&](std::size_t i) {
        return detail::to_axis_angle_one(in + w * i, matrix, xyzw, c, axes + 3 * i, angles + i);
      });
}

// ---- means ----

template <class T>
std::size_t mean_quaternions_t(const T* q, std::size_t n, QuaternionOrder order, const T* w, T* out,
                               const BatchOptions& o) {
  const auto* table = detail::current_kernels();
  const auto kernel = table ? table->quaternion_moments : nullptr;
  const InputChecks<double> c = detail::make_input_checks<double>(o);
  const bool xyzw = xyzw_of(order);
  long double s[11];
  const std::size_t refused = mean_sums<11>(
      n, thread_count(o),
      [&](std::size_t first, std::size_t count, double* acc) {
        std::vector<double> qs, ws;
        const double* qd = as_double(q + 4 * first, 4 * count, qs);
        const double* wd = w ? as_double(w + first, count, ws) : nullptr;
        const KernelCount k = kernel ? kernel(qd, wd, count, xyzw, c, acc) : KernelCount{};
        std::size_t bad = k.nonfinite;
        for (std::size_t i = k.done; i < count; ++i) {
          // In double, as the kernel tests it (float input too).
          const Quaternion<double> qi = Quaternion<double>::from(order, qd + 4 * i);
          if (!detail::finite_values(qd + 4 * i, 4) || !detail::passes_unit(c, qi) ||
              !weight_ok(wd, i)) {
            ++bad;
            continue;
          }
          const double k1 = wd ? wd[i] : 1.0;
          const double a[4] = {qi.w(), qi.x(), qi.y(), qi.z()};
          int e2 = 0;
          for (int r = 0; r < 4; ++r)
            for (int col = r; col < 4; ++col) acc[e2++] += k1 * a[r] * a[col];
          acc[10] += k1;
        }
        return bad;
      },
      s);
  if (refused != 0 || n == 0 || !(s[10] > 0)) {
    for (int k = 0; k < 4; ++k) out[k] = std::numeric_limits<T>::quiet_NaN();
    return refused;
  }
  // K = sum w q q^T / sum w (w, x, y, z order), its dominant eigenvector: the mean.
  double K[4][4];
  int e = 0;
  for (int r = 0; r < 4; ++r)
    for (int col = r; col < 4; ++col) K[r][col] = K[col][r] = static_cast<double>(s[e++] / s[10]);
  const gimbal::detail::Eigen4<double> eig = gimbal::detail::symmetric_eigen4(K);
  const double* v = eig.dominant;
  const Quaternion<double> m =
      Quaternion<double>::from_wxyz(v[0], v[1], v[2], v[3]).normalized().canonical();
  const Quaternion<T> mt = Quaternion<T>::from_wxyz(static_cast<T>(m.w()), static_cast<T>(m.x()),
                                                    static_cast<T>(m.y()), static_cast<T>(m.z()));
  mt.store(order, out);
  return 0;
}

template <class T>
std::size_t mean_matrices_t(const T* m, std::size_t n, const T* w, T* out, const BatchOptions& o) {
  const auto* table = detail::current_kernels();
  const auto kernel = table ? table->matrix_sums : nullptr;
  const InputChecks<double> c = detail::make_input_checks<double>(o);
  long double s[10];
  const std::size_t refused = mean_sums<10>(
      n, thread_count(o),
      [&](std::size_t first, std::size_t count, double* acc) {
        std::vector<double> ms, ws;
        const double* md = as_double(m + 9 * first, 9 * count, ms);
        const double* wd = w ? as_double(w + first, count, ws) : nullptr;
        const KernelCount k = kernel ? kernel(md, wd, count, c, acc) : KernelCount{};
        std::size_t bad = k.nonfinite;
        for (std::size_t i = k.done; i < count; ++i) {
          const double* e = md + 9 * i;
          if (!detail::finite_values(e, 9) ||
              !detail::passes_rotation(c, Mat3<double>::from_row_major(e)) || !weight_ok(wd, i)) {
            ++bad;
            continue;
          }
          const double k1 = wd ? wd[i] : 1.0;
          for (int r = 0; r < 9; ++r) acc[r] += k1 * md[9 * i + static_cast<std::size_t>(r)];
          acc[9] += k1;
        }
        return bad;
      },
      s);
  if (refused != 0 || n == 0 || !(s[9] > 0)) {
    for (int k = 0; k < 9; ++k) out[k] = std::numeric_limits<T>::quiet_NaN();
    return refused;
  }
  Mat3<double> M;
  for (std::size_t k = 0; k < 9; ++k) M.m[k] = static_cast<double>(s[k] / s[9]);
  const Mat3<double> R = nearest_rotation(M);
  for (std::size_t k = 0; k < 9; ++k) out[k] = static_cast<T>(R.m[k]);
  return 0;
}

}  // namespace

#define GIMBAL_BATCH_DEFINE_OPS(T)                                                                \
  std::size_t apply_quaternions(const T* quats, std::size_t quat_count, const T* vectors,         \
                                std::size_t vector_count, std::size_t n, QuaternionOrder order,   \
                                T* out, const ApplyOptions& options) {                            \
    return apply_quaternions_t<T>(quats, quat_count, vectors, vector_count, n, order, out,        \
                                  options);                                                       \
  }                                                                                               \
  std::size_t apply_matrices(const T* matrices, std::size_t matrix_count, const T* vectors,       \
                             std::size_t vector_count, std::size_t n, T* out,                     \
                             const ApplyOptions& options) {                                       \
    return apply_matrices_t<T>(matrices, matrix_count, vectors, vector_count, n, out, options);   \
  }                                                                                               \
  std::size_t inverse_quaternions(const T* quats, std::size_t n, QuaternionOrder order, T* out,   \
                                  const BatchOptions& options) {                                  \
    return inverse_quaternions_t<T>(quats, n, order, true, out, options);                         \
  }                                                                                               \
  std::size_t conjugate_quaternions(const T* quats, std::size_t n, QuaternionOrder order, T* out, \
                                    const BatchOptions& options) {                                \
    return inverse_quaternions_t<T>(quats, n, order, false, out, options);                        \
  }                                                                                               \
  std::size_t copy_quaternions(const T* quats, std::size_t n, T* out,                             \
                               const BatchOptions& options) {                                     \
    return copy_quaternions_t<T>(quats, n, out, options);                                         \
  }                                                                                               \
  std::size_t inverse_matrices(const T* matrices, std::size_t n, T* out,                          \
                               const BatchOptions& options) {                                     \
    return inverse_matrices_t<T>(matrices, n, out, options);                                      \
  }                                                                                               \
  std::size_t compose_quaternions(const T* a, std::size_t a_count, const T* b,                    \
                                  std::size_t b_count, std::size_t n, QuaternionOrder order,      \
                                  T* out, const BatchOptions& options) {                          \
    return compose_quaternions_t<T>(a, a_count, b, b_count, n, order, out, options);              \
  }                                                                                               \
  std::size_t compose_matrices(const T* a, std::size_t a_count, const T* b, std::size_t b_count,  \
                               std::size_t n, T* out, const BatchOptions& options) {              \
    return compose_matrices_t<T>(a, a_count, b, b_count, n, out, options);                        \
  }                                                                                               \
  std::size_t geodesic_distance_quaternions(                                                      \
      const T* a, std::size_t a_count, const T* b, std::size_t b_count, std::size_t n,            \
      QuaternionOrder order, T* out, const BatchOptions& options) {                               \
    return geodesic_t<T>(a, a_count, b, b_count, n, order, out, options);                         \
  }                                                                                               \
  std::size_t rotvec_to_matrix(const T* rotvecs, std::size_t n, T* matrices,                      \
                               const BatchOptions& options) {                                     \
    return rotvec_to_matrix_t<T>(rotvecs, n, matrices, options);                                  \
  }                                                                                               \
  std::size_t matrix_to_rotvec(const T* matrices, std::size_t n, T* rotvecs,                      \
                               const BatchOptions& options) {                                     \
    return matrix_to_rotvec_t<T>(matrices, n, rotvecs, options);                                  \
  }                                                                                               \
  std::size_t axis_angle_to_quaternion(                                                           \
      const T* axes, std::size_t axis_count, const T* angles, std::size_t angle_count,            \
      std::size_t n, QuaternionOrder order, T* quats, const BatchOptions& options) {              \
    return axis_angle_t<T>(axes, axis_count, angles, angle_count, n, false, order, quats,         \
                           options);                                                              \
  }                                                                                               \
  std::size_t axis_angle_to_matrix(const T* axes, std::size_t axis_count, const T* angles,        \
                                   std::size_t angle_count, std::size_t n, T* matrices,           \
                                   const BatchOptions& options) {                                 \
    return axis_angle_t<T>(axes, axis_count, angles, angle_count, n, true, QuaternionOrder::wxyz, \
                           matrices, options);                                                    \
  }                                                                                               \
  std::size_t quaternion_to_axis_angle(const T* quats, std::size_t n, QuaternionOrder order,      \
                                       T* axes, T* angles, const BatchOptions& options) {         \
    return to_axis_angle_t<T>(quats, n, false, order, axes, angles, options);                     \
  }                                                                                               \
  std::size_t matrix_to_axis_angle(const T* matrices, std::size_t n, T* axes, T* angles,          \
                                   const BatchOptions& options) {                                 \
    return to_axis_angle_t<T>(matrices, n, true, QuaternionOrder::wxyz, axes, angles, options);   \
  }                                                                                               \
  std::size_t mean_quaternions(const T* quats, std::size_t n, QuaternionOrder order,              \
                               const T* weights, T* out, const BatchOptions& options) {           \
    return mean_quaternions_t<T>(quats, n, order, weights, out, options);                         \
  }                                                                                               \
  std::size_t mean_matrices(const T* matrices, std::size_t n, const T* weights, T* out,           \
                            const BatchOptions& options) {                                        \
    return mean_matrices_t<T>(matrices, n, weights, out, options);                                \
  }

GIMBAL_BATCH_DEFINE_OPS(double)
GIMBAL_BATCH_DEFINE_OPS(float)
#undef GIMBAL_BATCH_DEFINE_OPS

}  // namespace gimbal::batch

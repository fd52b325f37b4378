// Reference implementation of gimbal/batch/batch.hpp: a loop over the scalar conversions.
// The SIMD kernels replace the loop bodies; this file keeps the entry points.

#include <cstring>

#include "gimbal/batch/batch.hpp"
#include "gimbal/convert/euler_continuity.hpp"
#include "gimbal/convert/euler_quaternion.hpp"
#include "gimbal/convert/euler_to_matrix.hpp"
#include "gimbal/convert/quaternion_matrix.hpp"

namespace gimbal::batch {
namespace {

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

template <class T>
EulerOptions<T> scalar_options(const EulerBatchOptions& o) {
  EulerOptions<T> s;
  s.split = o.split;
  if (o.lock_tolerance >= 0) s.lock_tolerance = static_cast<T>(o.lock_tolerance);
  return s;
}

template <class T, class LoadMatrix>
void to_euler_loop(LoadMatrix load, std::size_t n, const Convention& conv, T* out,
                   const EulerBatchOptions& options) {
  const EulerOptions<T> so = scalar_options<T>(options);
  EulerAngles<T> prev{conv};
  bool have_prev = options.previous != nullptr;
  if (have_prev) prev = {conv, T(options.previous[0]), T(options.previous[1]), T(options.previous[2])};
  for (std::size_t i = 0; i < n; ++i) {
    const Mat3<T> m = load(i);
    const EulerSolution<T> s = to_euler(m, conv, so);
    EulerAngles<T> e = options.alternate ? s.alternate : s.angles;
    if (options.continuous) {
      if (have_prev) e = to_euler_nearest(m, prev, so);
      prev = e;
      have_prev = true;
    }
    if (options.lock_flags) options.lock_flags[i] = s.gimbal_lock ? 1 : 0;
    out[3 * i + 0] = e.first;
    out[3 * i + 1] = e.second;
    out[3 * i + 2] = e.third;
  }
}

}  // namespace

#define GIMBAL_BATCH_DEFINE(T)                                                                   \
  void matrix_to_euler(const T* matrices, std::size_t n, const Convention& conv, T* angles,      \
                       const EulerBatchOptions& options) {                                       \
    to_euler_loop<T>([&](std::size_t i) { return load_matrix(matrices + 9 * i); }, n, conv,     \
                     angles, options);                                                           \
  }                                                                                              \
  void quat_to_euler(const T* quats, std::size_t n, QuatOrder order, const Convention& conv,    \
                     T* angles, const EulerBatchOptions& options) {                              \
    to_euler_loop<T>([&](std::size_t i) { return to_matrix(load_quat(quats + 4 * i, order)); }, \
                     n, conv, angles, options);                                                  \
  }                                                                                              \
  void euler_to_matrix(const T* angles, std::size_t n, const Convention& conv, T* matrices,     \
                       unsigned) {                                                               \
    for (std::size_t i = 0; i < n; ++i) {                                                        \
      const Mat3<T> m = to_matrix(EulerAngles<T>{conv, angles[3 * i], angles[3 * i + 1],        \
                                                 angles[3 * i + 2]});                            \
      std::memcpy(matrices + 9 * i, m.m.data(), sizeof(T) * 9);                                  \
    }                                                                                            \
  }                                                                                              \
  void matrix_to_quat(const T* matrices, std::size_t n, QuatOrder order, T* quats, unsigned) {   \
    for (std::size_t i = 0; i < n; ++i)                                                          \
      store_quat(to_quaternion(load_matrix(matrices + 9 * i)), order, quats + 4 * i);            \
  }                                                                                              \
  void quat_to_matrix(const T* quats, std::size_t n, QuatOrder order, T* matrices, unsigned) {   \
    for (std::size_t i = 0; i < n; ++i) {                                                        \
      const Mat3<T> m = to_matrix(load_quat(quats + 4 * i, order));                              \
      std::memcpy(matrices + 9 * i, m.m.data(), sizeof(T) * 9);                                  \
    }                                                                                            \
  }                                                                                              \
  void euler_to_quat(const T* angles, std::size_t n, const Convention& conv, QuatOrder order,   \
                     T* quats, unsigned) {                                                       \
    for (std::size_t i = 0; i < n; ++i)                                                          \
      store_quat(to_quaternion(EulerAngles<T>{conv, angles[3 * i], angles[3 * i + 1],           \
                                              angles[3 * i + 2]}),                               \
                 order, quats + 4 * i);                                                          \
  }

GIMBAL_BATCH_DEFINE(double)
GIMBAL_BATCH_DEFINE(float)
#undef GIMBAL_BATCH_DEFINE

std::string active_target() { return "scalar"; }
std::vector<std::string> available_targets() { return {"scalar"}; }
bool force_target(const std::string& name) { return name.empty() || name == "scalar"; }

}  // namespace gimbal::batch

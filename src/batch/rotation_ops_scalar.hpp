#pragma once
// The scalar reference of the rotation operations for one element, with the batch policy
// (batch.hpp): an element with a non-finite input, or one that fails an input check, gets NaN
// in all its outputs and counts; otherwise the scalar function itself (ops/compose.hpp,
// ops/distance.hpp, convert/axis_angle.hpp). Each returns 1 when its output is not finite, else
// 0. Shared by the kernels' lane-by-lane fallbacks and the scalar tails (rotation_ops.cpp),
// so both refuse the same elements. Internal to src/batch.

#include <cmath>
#include <cstddef>
#include <limits>

#include "gimbal/convert/axis_angle.hpp"
#include "gimbal/convert/quaternion_matrix.hpp"
#include "gimbal/convert/rotation_check.hpp"
#include "gimbal/core/mat3.hpp"
#include "gimbal/core/quaternion.hpp"
#include "gimbal/core/vec3.hpp"
#include "gimbal/ops/compose.hpp"
#include "gimbal/ops/distance.hpp"
#include "kernel_params.hpp"

namespace gimbal::batch::detail {

template <class T>
[[nodiscard]] inline bool finite_values(const T* p, int count) {
  for (int k = 0; k < count; ++k)
    if (!std::isfinite(p[k])) return false;
  return true;
}

template <class T>
inline std::size_t nan_out(T* o, int count) {
  for (int k = 0; k < count; ++k) o[k] = std::numeric_limits<T>::quiet_NaN();
  return 1;
}

template <class T>
[[nodiscard]] inline std::size_t count_out(const T* o, int count) {
  return finite_values(o, count) ? 0 : 1;
}

/// The unit_tolerance test, as NotUnit (simd-inl.hpp): | |q|^2 - 1 | within the tolerance.
template <class T>
[[nodiscard]] inline bool passes_unit(const InputChecks<T>& c, const Quaternion<T>& q) {
  return !c.unit || std::abs(q.squared_norm() - T(1)) <= c.unit_tolerance;
}

/// The rotation_tolerance test, as NotRotation: is_rotation and det > 0.
template <class T>
[[nodiscard]] inline bool passes_rotation(const InputChecks<T>& c, const Mat3<T>& m) {
  if (!c.rotation) return true;
  const RotationCheck<T> r = is_rotation(m, c.rotation_tolerance);
  return r && r.determinant > 0;
}

inline QuaternionOrder order_of(bool xyzw) {
  return xyzw ? QuaternionOrder::xyzw : QuaternionOrder::wxyz;
}

template <class T>
std::size_t rotvec_to_matrix_one(const T* x, T* o) {
  if (!finite_values(x, 3)) return nan_out(o, 9);
  to_matrix(RotationVector<T>(Vec3<T>{{x[0], x[1], x[2]}})).to_row_major(o);
  return count_out(o, 9);
}

/// to_quaternion(AxisAngle) (or its matrix) for one axis (3 numbers) and angle; a zero axis
/// gives NaN x, y, z, as the scalar does, and counts.
template <class T>
std::size_t axis_angle_one(const T* axis, const T* angle, bool matrix, bool xyzw, T* o) {
  const int w = matrix ? 9 : 4;
  if (!finite_values(axis, 3) || !std::isfinite(angle[0])) return nan_out(o, w);
  const AxisAngle<T> aa{Vec3<T>{{axis[0], axis[1], axis[2]}}, angle[0]};
  const Quaternion<T> q = to_quaternion(aa);
  if (matrix)
    gimbal::detail::unchecked_to_matrix(q).to_row_major(o);
  else
    q.store(order_of(xyzw), o);
  return count_out(o, w);
}

/// to_axis_angle of one quaternion (4 numbers in `xyzw` order) or matrix (9), under the
/// checks; NaN axis and angle for refused input.
template <class T>
std::size_t to_axis_angle_one(const T* x, bool matrix, bool xyzw, const InputChecks<T>& c, T* axis,
                              T* angle) {
  AxisAngle<T> aa;
  if (matrix) {
    const Mat3<T> m = Mat3<T>::from_row_major(x);
    if (!finite_values(x, 9) || !passes_rotation(c, m))
      return nan_out(axis, 3) + nan_out(angle, 1) - 1;
    aa = to_axis_angle(m);
  } else {
    const Quaternion<T> q = Quaternion<T>::from(order_of(xyzw), x);
    if (!finite_values(x, 4) || !passes_unit(c, q)) return nan_out(axis, 3) + nan_out(angle, 1) - 1;
    aa = to_axis_angle(q);
  }
  for (int k = 0; k < 3; ++k) axis[k] = aa.axis[k];
  angle[0] = aa.angle;
  return count_out(axis, 3) | count_out(angle, 1);
}

template <class T>
std::size_t matrix_to_rotvec_one(const T* x, const InputChecks<T>& c, T* o) {
  const Mat3<T> m = Mat3<T>::from_row_major(x);
  if (!finite_values(x, 9) || !passes_rotation(c, m)) return nan_out(o, 3);
  const Vec3<T> v = to_rotation_vector(m).vector();
  for (int k = 0; k < 3; ++k) o[k] = v[k];
  return count_out(o, 3);
}

template <class T>
std::size_t apply_quaternion_one(const T* q, const T* v, bool xyzw, bool inverse_rotation,
                                 const InputChecks<T>& c, T* o) {
  const Quaternion<T> a = Quaternion<T>::from(order_of(xyzw), q);
  if (!finite_values(q, 4) || !finite_values(v, 3) || !passes_unit(c, a)) return nan_out(o, 3);
  const Vec3<T> r = rotate(inverse_rotation ? inverse(a) : a, Vec3<T>{{v[0], v[1], v[2]}});
  for (int k = 0; k < 3; ++k) o[k] = r[k];
  return count_out(o, 3);
}

template <class T>
std::size_t apply_matrix_one(const T* m, const T* v, bool inverse_rotation, const InputChecks<T>& c,
                             T* o) {
  const Mat3<T> a = Mat3<T>::from_row_major(m);
  if (!finite_values(m, 9) || !finite_values(v, 3) || !passes_rotation(c, a)) return nan_out(o, 3);
  const Vec3<T> r = rotate(inverse_rotation ? inverse(a) : a, Vec3<T>{{v[0], v[1], v[2]}});
  for (int k = 0; k < 3; ++k) o[k] = r[k];
  return count_out(o, 3);
}

template <class T>
std::size_t inverse_quaternion_one(const T* q, bool xyzw, const InputChecks<T>& c, T* o) {
  const Quaternion<T> a = Quaternion<T>::from(order_of(xyzw), q);
  if (!finite_values(q, 4) || !passes_unit(c, a)) return nan_out(o, 4);
  inverse(a).canonical().store(order_of(xyzw), o);
  return 0;
}

/// The conjugate with w's sign kept (inverse(q) of ops/compose.hpp without canonical()).
template <class T>
std::size_t conjugate_quaternion_one(const T* q, bool xyzw, const InputChecks<T>& c, T* o) {
  const Quaternion<T> a = Quaternion<T>::from(order_of(xyzw), q);
  if (!finite_values(q, 4) || !passes_unit(c, a)) return nan_out(o, 4);
  inverse(a).store(order_of(xyzw), o);
  return 0;
}

/// The quaternion as it is (the finite check only).
template <class T>
std::size_t copy_quaternion_one(const T* q, const InputChecks<T>&, T* o) {
  if (!finite_values(q, 4)) return nan_out(o, 4);
  for (int k = 0; k < 4; ++k) o[k] = q[k];
  return 0;
}

template <class T>
std::size_t inverse_matrix_one(const T* m, const InputChecks<T>& c, T* o) {
  const Mat3<T> a = Mat3<T>::from_row_major(m);
  if (!finite_values(m, 9) || !passes_rotation(c, a)) return nan_out(o, 9);
  inverse(a).to_row_major(o);
  return 0;
}

template <class T>
std::size_t compose_quaternion_one(const T* a, const T* b, bool xyzw, const InputChecks<T>& c,
                                   T* o) {
  const Quaternion<T> qa = Quaternion<T>::from(order_of(xyzw), a);
  const Quaternion<T> qb = Quaternion<T>::from(order_of(xyzw), b);
  if (!finite_values(a, 4) || !finite_values(b, 4) || !passes_unit(c, qa) || !passes_unit(c, qb))
    return nan_out(o, 4);
  compose(qa, qb).canonical().store(order_of(xyzw), o);
  return count_out(o, 4);
}

template <class T>
std::size_t compose_matrix_one(const T* a, const T* b, const InputChecks<T>& c, T* o) {
  const Mat3<T> ma = Mat3<T>::from_row_major(a), mb = Mat3<T>::from_row_major(b);
  if (!finite_values(a, 9) || !finite_values(b, 9) || !passes_rotation(c, ma) ||
      !passes_rotation(c, mb))
    return nan_out(o, 9);
  compose(ma, mb).to_row_major(o);
  return count_out(o, 9);
}

template <class T>
std::size_t geodesic_quaternion_one(const T* a, const T* b, bool xyzw, const InputChecks<T>& c,
                                    T* o) {
  const Quaternion<T> qa = Quaternion<T>::from(order_of(xyzw), a);
  const Quaternion<T> qb = Quaternion<T>::from(order_of(xyzw), b);
  if (!finite_values(a, 4) || !finite_values(b, 4) || !passes_unit(c, qa) || !passes_unit(c, qb))
    return nan_out(o, 1);
  o[0] = geodesic_distance(qa, qb);
  return count_out(o, 1);
}

}  // namespace gimbal::batch::detail

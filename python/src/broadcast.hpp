#pragma once
// The binding files' walk over NumPy arguments: arrays with trailing item axes ((3,) vector,
// (4,) quaternion, (3, 3) matrix, () scalar, (4, 4) pose) and leading batch axes that broadcast
// as NumPy's do; a reader that applies the tolerance policy (rotation_input.hpp) to rotation
// arguments; and the loop that runs the scalar core over the elements without the GIL and
// raises the first failure's ValueError.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include "arrays.hpp"
#include "gimbal/convert/quaternion_matrix.hpp"
#include "gimbal/core/mat3.hpp"
#include "gimbal/core/quaternion.hpp"
#include "gimbal/core/vec3.hpp"
#include "rotation_input.hpp"

namespace gimbal::python {

// ---------------------------------------------------------------------------------------------
// Broadcasting arguments

enum class Rep : std::uint8_t { matrix, quat };

/// One argument after broadcasting: its data, and the step from one element to the next (0 for
/// an argument with a single element, used for all).
struct Arg {
  Input in;
  const char* name = "";
  std::size_t stride = 0;
  std::vector<py::ssize_t> core;
  DType source = DType::f64;  ///< the dtype it came in (before any conversion to float64)
};

/// Arguments broadcast to one batch shape, all in one dtype (float32 only if every one is).
struct Plan {
  std::vector<Arg> args;
  std::vector<py::ssize_t> shape;  ///< the broadcast batch shape
  std::size_t count = 1;
  DType dtype = DType::f64;

  template <class T>
  [[nodiscard]] const T* at(std::size_t k, std::size_t i) const {
    return static_cast<const T*>(args[k].in.array.data()) + i * args[k].stride;
  }
  /// `in` of argument k with the broadcast batch shape, for the index in an error message.
  [[nodiscard]] Input view(std::size_t k) const {
    Input v = args[k].in;
    if (args[k].stride != 0) v.batch_shape = shape;
    return v;
  }
  [[nodiscard]] std::vector<py::ssize_t> out_shape(std::vector<py::ssize_t> core) const {
    return with_core(shape, std::move(core));
  }
};

inline Plan make_plan(std::vector<Arg> args) {
  Plan p;
  bool all32 = true;
  for (const auto& a : args) all32 = all32 && a.in.dtype == DType::f32;
  p.dtype = all32 ? DType::f32 : DType::f64;
  py::module_ np = py::module_::import("numpy");
  py::tuple shapes(args.size());
  for (std::size_t k = 0; k < args.size(); ++k) {
    Arg& a = args[k];
    a.source = a.in.dtype;
    if (a.in.dtype != p.dtype) {
      a.in.array =
          py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a.in.array);
      a.in.dtype = DType::f64;
    }
    shapes[k] = py::tuple(py::cast(a.in.batch_shape));
  }
  try {
    p.shape = np.attr("broadcast_shapes")(*shapes).cast<std::vector<py::ssize_t>>();
  } catch (py::error_already_set&) {
    std::string names, got;
    for (std::size_t k = 0; k < args.size(); ++k) {
      names += std::string(k ? " and " : "") + args[k].name;
      got += std::string(k ? ", " : "") + shape_string(args[k].in.batch_shape);
    }
    throw py::value_error(names + ": batch shapes " + got + " do not broadcast together");
  }
  for (auto e : p.shape) p.count *= static_cast<std::size_t>(e);
  for (auto& a : args) {
    if (a.in.batch_shape == p.shape) {
      a.stride = a.in.width;
    } else if (a.in.count == 1) {
      a.stride = 0;
    } else {  // a real broadcast: one contiguous copy of the broadcast array
      py::object b = np.attr("ascontiguousarray")(
          np.attr("broadcast_to")(a.in.array, py::tuple(py::cast(with_core(p.shape, a.core)))));
      a.in.array = b.cast<py::array>();
      a.in.batch_shape = p.shape;
      a.in.count = p.count;
      a.stride = a.in.width;
    }
  }
  p.args = std::move(args);
  return p;
}

inline Arg vector_arg(const py::object& obj, const char* name) {
  return {take_array(obj, name, {3}, "(3,) or (..., 3)"), name, 0, {3}};
}
inline Arg scalar_arg(const py::object& obj, const char* name) {
  return {take_array(obj, name, {}, "() or (...)"), name, 0, {}};
}

/// A rotation argument: (..., 3, 3) matrices or (..., 4) quaternions.
inline Arg rotation_arg(const py::object& obj, const char* name, Rep& rep) {
  py::array a = py::array::ensure(obj);
  if (!a) throw py::value_error(std::string(name) + ": cannot be read as a NumPy array");
  const auto nd = a.ndim();
  if (nd >= 2 && a.shape(nd - 1) == 3 && a.shape(nd - 2) == 3) {
    rep = Rep::matrix;
    return {take_array(a, name, {3, 3}, "(3, 3)"), name, 0, {3, 3}};
  }
  if (nd >= 1 && a.shape(nd - 1) == 4) {
    rep = Rep::quat;
    return {take_array(a, name, {4}, "(4,)"), name, 0, {4}};
  }
  std::vector<py::ssize_t> shape(a.shape(), a.shape() + nd);
  throw py::value_error(std::string(name) +
                        ": expected rotation matrices (..., 3, 3) or "
                        "quaternions (..., 4), got shape " +
                        shape_string(shape));
}

/// The rotation of one element of argument k as a matrix or a quaternion, under the
/// tolerance policy. The default tolerance is that of the argument's own dtype: a float32
/// rotation computed in float64 (another argument being float64) keeps float32's tolerance.
/// An argument whose every element passed the policy's test in one vectorised pass
/// (`clean`, see make_reader) is read without a per-element check.
template <class T>
struct RotationReader {
  Rep rep;
  batch::QuaternionOrder qo;
  RotationPolicy pol;
  std::array<bool, 3> clean{};

  [[nodiscard]] RotationPolicy policy(const Plan& p, std::size_t k) const {
    RotationPolicy q = pol;
    if (q.tol < 0 && p.args[k].source == DType::f32)
      q.tol = static_cast<double>(kInputTolerance<float>);
    return q;
  }
  bool matrix(const Plan& p, std::size_t k, std::size_t i, Mat3<T>& out, Failure& f) const {
    const T* x = p.at<T>(k, i);
    if (rep == Rep::matrix) {
      if (clean[k]) {
        out = Mat3<T>::from_row_major(x);
        return true;
      }
      return take_matrix(x, i, policy(p, k), out, f);
    }
    Quaternion<T> q;
    if (!quat(p, k, i, q, f)) return false;
    out = to_matrix(q);
    return true;
  }
  bool quat(const Plan& p, std::size_t k, std::size_t i, Quaternion<T>& out, Failure& f) const {
    const T* x = p.at<T>(k, i);
    if (rep == Rep::quat) {
      if (clean[k]) {
        out = Quaternion<T>::from(qo, x);
        return true;
      }
      return take_quat(x, i, qo, policy(p, k), out, f);
    }
    Mat3<T> m;
    if (!matrix(p, k, i, m, f)) return false;
    out = to_quaternion(m);
    return true;
  }
};

/// A reader for the rotation arguments `ks` of `p`, each tested first in one vectorised pass
/// over its data: matrices by count_non_rotations (is_rotation's arithmetic), quaternions for
/// unit norm to rounding. A clean argument (the usual case) then
/// costs nothing per element; otherwise every element goes through the policy (messages,
/// normalisation, orthonormalisation).
template <class T>
RotationReader<T> make_reader(const Plan& p, Rep rep, batch::QuaternionOrder qo,
                              const RotationPolicy& pol, std::initializer_list<std::size_t> ks) {
  RotationReader<T> rd{rep, qo, pol, {}};
  py::gil_scoped_release release;
  for (std::size_t k : ks) {
    const auto& a = p.args[k];
    const T* x = static_cast<const T*>(a.in.array.data());
    const std::size_t n = a.in.count;
    if (rep == Rep::quat) {
      rd.clean[k] = all_unit(x, n, kQuaternionUnitTolerance<T>);
    } else if (pol.check) {
      rd.clean[k] = count_non_rotations(x, n, rd.policy(p, k).template tolerance<T>()) == 0;
    } else {
      rd.clean[k] = all_finite(x, 9 * n);
    }
  }
  return rd;
}

template <class T>
void store(const Quaternion<T>& q, batch::QuaternionOrder qo, T* out) {
  q.store(qo, out);
}
template <class T>
void store(const Mat3<T>& m, T* out) {
  m.to_row_major(out);
}
template <class T>
void store(const Vec3<T>& v, T* out) {
  std::copy(v.v.begin(), v.v.end(), out);
}
template <class T>
Vec3<T> load3(const T* p) {
  return Vec3<T>{{p[0], p[1], p[2]}};
}

/// Runs body(i, failed_arg) for every element without the GIL; stops at the first false and
/// raises for the argument it names.
template <class Body>
void run(const Plan& plan, Body&& body) {
  Failure f;
  std::size_t failed = 0;
  {
    py::gil_scoped_release release;
    for (std::size_t i = 0; i < plan.count; ++i)
      if (!body(i, f, failed)) break;
  }
  if (f.problem != Problem::none) raise(f, plan.args[failed].name, plan.view(failed));
}

template <class T>
bool finite_vector(const T* p, std::size_t i, Failure& f, std::size_t width = 3) {
  for (std::size_t k = 0; k < width; ++k)
    if (!std::isfinite(p[k])) {
      f = {Problem::non_finite, i, k, static_cast<double>(p[k]), 0, 0};
      return false;
    }
  return true;
}

template <class T>
T angle_factor(bool degrees) {
  return degrees ? kDegToRad<T> : T(1);
}
}  // namespace gimbal::python

// Rotation vectors and axis-angle in NumPy form: rotvec <-> matrix / quaternion, axis-angle <->
// matrix / quaternion, on the batch engine (gimbal/batch/batch.hpp: SIMD kernels, the policy's
// input test inside them, validated by the count they return); a call whose count is not 0
// takes the checked path, a loop over the scalar core (gimbal/convert/axis_angle.hpp) that names
// the problem or normalises. All run with the GIL released; no mathematics is written here,
// only the walk over the arrays. The argument conventions: toolkit_output.hpp.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <cmath>
#include <cstring>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "arrays.hpp"
#include "broadcast.hpp"
#include "gimbal/convert/axis_angle.hpp"
#include "gimbal/convert/quaternion_matrix.hpp"
#include "gimbal/convert/rotation_check.hpp"
#include "rotation_input.hpp"
#include "toolkit_docs.inc"
#include "toolkit_output.hpp"

namespace gimbal::python {
namespace {

template <class T>
py::object from_rotvec_impl(const Plan& p, Rep to, batch::QuaternionOrder qo, bool degrees,
                            bool continuous, const py::object& out_obj) {
  auto out = output_for<T>(
      out_obj, p, to == Rep::matrix ? std::vector<py::ssize_t>{3, 3} : std::vector<py::ssize_t>{4});
  T* o = out.mutable_data();
  const T k = angle_factor<T>(degrees);
  // The batch kernels (kernel_rotvec.cpp: rotvec -> quaternion, or fused rotvec -> matrix) over
  // the whole array in one call (large outputs streamed); in degrees through a scaled copy,
  // a chunk at a time. A non-finite input makes the count non-zero; the loop below then finds
  // it and raises.
  std::size_t bad = 0;
  {
    py::gil_scoped_release release;
    const T* src = p.at<T>(0, 0);
    const std::size_t n = p.count;
    const auto convert = [&](const T* r, std::size_t m, std::size_t s) {
      return to == Rep::matrix ? batch::rotvec_to_matrix(r, m, o + 9 * s)
                               : batch::rotvec_to_quaternion(r, m, qo, o + 4 * s);
    };
    if (!degrees) {
      bad = convert(src, n, 0);
    } else {
      const std::size_t chunk = chunk_size<T>(3);
      std::vector<T> scaled(3 * std::min(chunk, n));
      for (std::size_t s = 0; s < n && bad == 0; s += chunk) {
        const std::size_t m = std::min(chunk, n - s);
        for (std::size_t i = 0; i < 3 * m; ++i) scaled[i] = src[3 * s + i] * k;
        bad = convert(scaled.data(), m, s);
      }
    }
  }
  if (bad != 0)
    run(p, [&](std::size_t i, Failure& f, std::size_t& failed) {
      const T* r = p.at<T>(0, i);
      failed = 0;
      if (!finite_vector(r, i, f)) return false;
      const Vec3<T> v{{r[0] * k, r[1] * k, r[2] * k}};
      if (to == Rep::matrix)
        store(to_matrix(RotationVector(v)), o + 9 * i);
      else
        store(to_quaternion(RotationVector(v)), qo, o + 4 * i);
      return true;
    });
  if (continuous && to == Rep::quat)
    make_sign_continuous(o, p.count, static_cast<const T*>(nullptr));
  return std::move(out);
}

py::object from_rotvec_py(const py::object& rotvec, Rep to, bool degrees, bool scalar_first,
                          bool continuous, const py::object& out) {
  const Plan p = make_plan({vector_arg(rotvec, "rotvec")});
  return p.dtype == DType::f64
             ? from_rotvec_impl<double>(p, to, order(scalar_first), degrees, continuous, out)
             : from_rotvec_impl<float>(p, to, order(scalar_first), degrees, continuous, out);
}

template <class T>
py::object to_rotvec_impl(const Plan& p, Rep rep, batch::QuaternionOrder qo,
                          const RotationPolicy& pol, bool degrees, const py::object& out_obj) {
  auto out = output_for<T>(out_obj, p, {3});
  T* o = out.mutable_data();
  const T k = degrees ? kRadToDeg<T> : T(1);
  // The policy's test in the engine (engine_checks): a count of 0 validates the whole call.
  // One call over the array (matrices: the fused kernel, kernel_rotvec.cpp); in degrees a
  // chunk at a time, each scaled while in cache.
  std::size_t bad = 0;
  {
    py::gil_scoped_release release;
    const batch::BatchOptions bo = engine_checks<T>(rep, pol);
    const T* src = p.at<T>(0, 0);
    const std::size_t n = p.count;
    const std::size_t chunk =
        degrees ? chunk_size<T>(rep == Rep::matrix ? 9 : 4) : std::max<std::size_t>(1, n);
    for (std::size_t s = 0; s < n && bad == 0; s += chunk) {
      const std::size_t m = std::min(chunk, n - s);
      bad = rep == Rep::matrix ? batch::matrix_to_rotvec(src + 9 * s, m, o + 3 * s, bo)
                               : batch::quaternion_to_rotvec(src + 4 * s, m, qo, o + 3 * s, bo);
      if (degrees) scale_in_place(o + 3 * s, 3 * m, k);
    }
  }
  if (bad == 0) return std::move(out);
  // The checked path: every element through the policy (messages, normalisation,
  // orthonormalisation).
  const RotationReader<T> rd = make_reader<T>(p, rep, qo, pol, {0});
  run(p, [&](std::size_t i, Failure& f, std::size_t& failed) {
    failed = 0;
    Quaternion<T> q;
    if (!rd.quat(p, 0, i, q, f)) return false;
    const Vec3<T> r = to_rotation_vector(q).vector();
    for (int c = 0; c < 3; ++c) o[3 * i + static_cast<std::size_t>(c)] = r[c] * k;
    return true;
  });
  return std::move(out);
}

py::object to_rotvec_py(const py::object& rot, const char* name, Rep want, bool degrees,
                        bool scalar_first, const RotationPolicy& pol, const py::object& out) {
  Rep rep{};
  const Plan p = make_plan({rotation_arg(rot, name, rep)});
  if (rep != want)
    throw py::value_error(std::string(name) + (want == Rep::matrix
                                                   ? ": expected shape (3, 3) or (..., 3, 3)"
                                                   : ": expected shape (4,) or (..., 4)"));
  if (p.dtype == DType::f64)
    return to_rotvec_impl<double>(p, rep, order(scalar_first), pol, degrees, out);
  return to_rotvec_impl<float>(p, rep, order(scalar_first), pol, degrees, out);
}

template <class T>
py::object from_axis_angle_impl(const Plan& p, Rep to, batch::QuaternionOrder qo, bool degrees,
                                bool continuous, const py::object& out_obj) {
  auto out = output_for<T>(
      out_obj, p, to == Rep::matrix ? std::vector<py::ssize_t>{3, 3} : std::vector<py::ssize_t>{4});
  T* o = out.mutable_data();
  const T k = angle_factor<T>(degrees);
  // The batch kernel (kernel_rotvec.cpp, AxisAngle) over the whole array, a broadcast axis or
  // angle passed once; in degrees a chunk at a time through scaled angles. A non-finite input
  // or a zero axis makes the count non-zero: the loop below then names it.
  std::size_t bad = 0;
  {
    py::gil_scoped_release release;
    const std::size_t n = p.count, nx = count_of(p, 0), na = count_of(p, 1);
    const auto convert = [&](const T* ax, std::size_t mx, const T* an, std::size_t ma,
                             std::size_t m, std::size_t s) {
      return to == Rep::matrix ? batch::axis_angle_to_matrix(ax, mx, an, ma, m, o + 9 * s)
                               : batch::axis_angle_to_quaternion(ax, mx, an, ma, m, qo, o + 4 * s);
    };
    if (!degrees) {
      bad = convert(p.at<T>(0, 0), nx, p.at<T>(1, 0), na, n, 0);
    } else {
      const std::size_t chunk = chunk_size<T>(4);
      std::vector<T> scaled(std::min(chunk, n));
      for (std::size_t s = 0; s < n && bad == 0; s += chunk) {
        const std::size_t m = std::min(chunk, n - s), ma = na == 1 ? 1 : m;
        const T* an = p.at<T>(1, na == 1 ? 0 : s);
        for (std::size_t i = 0; i < ma; ++i) scaled[i] = an[i] * k;
        bad = convert(p.at<T>(0, nx == 1 ? 0 : s), nx == 1 ? 1 : m, scaled.data(), ma, m, s);
      }
    }
  }
  if (bad != 0)
    run(p, [&](std::size_t i, Failure& f, std::size_t& failed) {
      const T* ax = p.at<T>(0, i);
      const T* an = p.at<T>(1, i);
      failed = 0;
      if (!finite_vector(ax, i, f)) return false;
      if (!(std::max({std::abs(ax[0]), std::abs(ax[1]), std::abs(ax[2])}) > 0)) {
        f = {Problem::zero_norm, i, 0, 0, 0, 0};
        return false;
      }
      failed = 1;
      if (!finite_vector(an, i, f, 1)) return false;
      const AxisAngle<T> aa{load3(ax), an[0] * k};
      if (to == Rep::matrix)
        store(to_matrix(aa), o + 9 * i);
      else
        store(to_quaternion(aa), qo, o + 4 * i);
      return true;
    });
  if (continuous && to == Rep::quat)
    make_sign_continuous(o, p.count, static_cast<const T*>(nullptr));
  return std::move(out);
}

py::object from_axis_angle_py(const py::object& axis, const py::object& angle, Rep to, bool degrees,
                              bool scalar_first, bool continuous, const py::object& out) {
  const Plan p = make_plan({vector_arg(axis, "axis"), scalar_arg(angle, "angle")});
  return p.dtype == DType::f64
             ? from_axis_angle_impl<double>(p, to, order(scalar_first), degrees, continuous, out)
             : from_axis_angle_impl<float>(p, to, order(scalar_first), degrees, continuous, out);
}

template <class T>
py::object to_axis_angle_impl(const Plan& p, Rep rep, batch::QuaternionOrder qo,
                              const RotationPolicy& pol, bool degrees) {
  auto axis = output_cache::new_array<T>(p.out_shape({3}));
  auto angle = output_cache::new_array<T>(p.shape);
  T* ax = axis.mutable_data();
  T* an = angle.mutable_data();
  const T k = degrees ? kRadToDeg<T> : T(1);
  // The batch kernel (kernel_rotvec.cpp, ToAxisAngle; matrices through the batch matrix ->
  // quaternion) with the policy's test in the engine; a non-zero count takes the checked loop.
  std::size_t bad = 0;
  {
    py::gil_scoped_release release;
    const batch::BatchOptions bo = engine_checks<T>(rep, pol);
    bad = rep == Rep::matrix
              ? batch::matrix_to_axis_angle(p.at<T>(0, 0), p.count, ax, an, bo)
              : batch::quaternion_to_axis_angle(p.at<T>(0, 0), p.count, qo, ax, an, bo);
    if (bad == 0 && degrees) scale_in_place(an, p.count, k);
  }
  if (bad != 0) {
    const RotationReader<T> rd = make_reader<T>(p, rep, qo, pol, {0});
    run(p, [&](std::size_t i, Failure& f, std::size_t& failed) {
      failed = 0;
      Quaternion<T> q;
      if (!rd.quat(p, 0, i, q, f)) return false;
      const AxisAngle<T> aa = to_axis_angle(q);
      store(aa.axis, ax + 3 * i);
      an[i] = aa.angle * k;
      return true;
    });
  }
  if (p.shape.empty()) return py::make_tuple(axis, py::float_(an[0]));
  return py::make_tuple(axis, angle);
}

py::object to_axis_angle_py(const py::object& rot, const char* name, Rep want, bool degrees,
                            bool scalar_first, const RotationPolicy& pol) {
  Rep rep{};
  const Plan p = make_plan({rotation_arg(rot, name, rep)});
  if (rep != want)
    throw py::value_error(std::string(name) + (want == Rep::matrix
                                                   ? ": expected shape (3, 3) or (..., 3, 3)"
                                                   : ": expected shape (4,) or (..., 4)"));
  if (p.dtype == DType::f64)
    return to_axis_angle_impl<double>(p, rep, order(scalar_first), pol, degrees);
  return to_axis_angle_impl<float>(p, rep, order(scalar_first), pol, degrees);
}

}  // namespace
}  // namespace gimbal::python

void bind_rotvec(pybind11::module_& m) {
  using namespace gimbal::python;
  namespace py = pybind11;
  auto policy = [](const py::object& tol, bool orth, bool check) {
    return take_policy(tol, orth, check);
  };

  m.def(
      "rotvec_to_matrix",
      [](const py::object& r, bool degrees, const py::object& out) {
        return from_rotvec_py(r, Rep::matrix, degrees, false, false, out);
      },
      kRotvecToMatrixDoc, py::arg("rotvec"), py::arg("degrees") = false, py::kw_only(),
      py::arg("out") = py::none());
  m.def(
      "rotvec_to_quaternion",
      [](const py::object& r, bool degrees, bool scalar_first, bool continuous,
         const py::object& out) {
        return from_rotvec_py(r, Rep::quat, degrees, scalar_first, continuous, out);
      },
      kRotvecToQuaternionDoc, py::arg("rotvec"), py::arg("degrees") = false,
      py::arg("scalar_first") = false, py::kw_only(), py::arg("continuous") = false,
      py::arg("out") = py::none());
  m.def(
      "matrix_to_rotvec",
      [policy](const py::object& R, bool degrees, const py::object& tol, bool orth, bool check,
               const py::object& out) {
        return to_rotvec_py(R, "R", Rep::matrix, degrees, false, policy(tol, orth, check), out);
      },
      kMatrixToRotvecDoc, py::arg("R"), py::arg("degrees") = false, py::kw_only(),
      py::arg("tol") = py::none(), py::arg("orthonormalize") = false, py::arg("check") = true,
      py::arg("out") = py::none());
  m.def(
      "quaternion_to_rotvec",
      [policy](const py::object& q, bool degrees, bool scalar_first, const py::object& tol,
               bool orth, bool check, const py::object& out) {
        return to_rotvec_py(q, "q", Rep::quat, degrees, scalar_first, policy(tol, orth, check),
                            out);
      },
      kQuaternionToRotvecDoc, py::arg("q"), py::arg("degrees") = false,
      py::arg("scalar_first") = false, py::kw_only(), py::arg("tol") = py::none(),
      py::arg("orthonormalize") = false, py::arg("check") = true, py::arg("out") = py::none());
  m.def(
      "axis_angle_to_matrix",
      [](const py::object& axis, const py::object& angle, bool degrees, const py::object& out) {
        return from_axis_angle_py(axis, angle, Rep::matrix, degrees, false, false, out);
      },
      kAxisAngleToMatrixDoc, py::arg("axis"), py::arg("angle"), py::arg("degrees") = false,
      py::kw_only(), py::arg("out") = py::none());
  m.def(
      "axis_angle_to_quaternion",
      [](const py::object& axis, const py::object& angle, bool degrees, bool scalar_first,
         bool continuous, const py::object& out) {
        return from_axis_angle_py(axis, angle, Rep::quat, degrees, scalar_first, continuous, out);
      },
      kAxisAngleToQuaternionDoc, py::arg("axis"), py::arg("angle"), py::arg("degrees") = false,
      py::arg("scalar_first") = false, py::kw_only(), py::arg("continuous") = false,
      py::arg("out") = py::none());
  m.def(
      "matrix_to_axis_angle",
      [policy](const py::object& R, bool degrees, const py::object& tol, bool orth, bool check) {
        return to_axis_angle_py(R, "R", Rep::matrix, degrees, false, policy(tol, orth, check));
      },
      kMatrixToAxisAngleDoc, py::arg("R"), py::arg("degrees") = false, py::kw_only(),
      py::arg("tol") = py::none(), py::arg("orthonormalize") = false, py::arg("check") = true);
  m.def(
      "quaternion_to_axis_angle",
      [policy](const py::object& q, bool degrees, bool scalar_first, const py::object& tol,
               bool orth, bool check) {
        return to_axis_angle_py(q, "q", Rep::quat, degrees, scalar_first, policy(tol, orth, check));
      },
      kQuaternionToAxisAngleDoc, py::arg("q"), py::arg("degrees") = false,
      py::arg("scalar_first") = false, py::kw_only(), py::arg("tol") = py::none(),
      py::arg("orthonormalize") = false, py::arg("check") = true);
}

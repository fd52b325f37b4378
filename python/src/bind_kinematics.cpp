// Euler-rate kinematics and small-angle matrices in NumPy form: the rate matrix and its inverse,
// rates <-> angular velocity, the Jacobian, the small-angle matrix and its error bound and error
// (gimbal/ops/kinematics.hpp, gimbal/ops/small_angle.hpp), loops over the scalar core with the
// GIL released; no mathematics is written here, only the walk over the arrays. The argument
// conventions: toolkit_output.hpp.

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
#include "gimbal/ops/kinematics.hpp"
#include "gimbal/ops/small_angle.hpp"
#include "rotation_input.hpp"
#include "toolkit_docs.inc"

namespace gimbal::python {
namespace {

VelocityFrame take_frame(const std::string& frame) {
  if (frame == "body") return VelocityFrame::body;
  if (frame == "world" || frame == "fixed") return VelocityFrame::fixed;
  throw py::value_error("frame: must be 'body' or 'world' (also 'fixed'), got '" + frame + "'");
}

template <class T>
EulerAngles<T> load_angles(const T* a, const Convention& conv) {
  return EulerAngles<T>{conv, a[0], a[1], a[2]};
}

enum class RateOp : std::uint8_t { matrix, inverse_matrix, to_omega, to_rates };

template <class T>
py::object rates_impl(const Plan& p, const Convention& conv, VelocityFrame frame, RateOp op,
                      bool return_singular) {
  const bool matrix_out = op == RateOp::matrix || op == RateOp::inverse_matrix;
  auto out = output_cache::new_array<T>(
      p.out_shape(matrix_out ? std::vector<py::ssize_t>{3, 3} : std::vector<py::ssize_t>{3}));
  py::array_t<bool> singular(p.shape);
  T* o = out.mutable_data();
  bool* sg = singular.mutable_data();
  run(p, [&](std::size_t i, Failure& f, std::size_t& failed) {
    failed = 0;
    const T* a = p.at<T>(0, i);
    if (!finite_vector(a, i, f)) return false;
    const EulerAngles<T> e = load_angles(a, conv);
    Vec3<T> v{};
    if (p.args.size() > 1) {
      failed = 1;
      const T* x = p.at<T>(1, i);
      if (!finite_vector(x, i, f)) return false;
      v = load3(x);
    }
    switch (op) {
      case RateOp::matrix:
        store(euler_rates_to_angular_velocity(e, frame), o + 9 * i);
        break;
      case RateOp::to_omega:
        store(euler_rates_to_angular_velocity(e, frame) * v, o + 3 * i);
        break;
      case RateOp::inverse_matrix:
      case RateOp::to_rates: {
        const auto inv = angular_velocity_to_euler_rates(e, frame);
        sg[i] = inv.singular;
        if (op == RateOp::inverse_matrix)
          store(inv.matrix, o + 9 * i);
        else
          store(inv.matrix * v, o + 3 * i);
        break;
      }
    }
    return true;
  });
  if (!return_singular) return std::move(out);
  if (p.shape.empty()) return py::make_tuple(out, py::bool_(sg[0]));
  return py::make_tuple(out, singular);
}

py::object rates_py(const py::object& angles, const py::object* other, const char* other_name,
                    const std::string& seq, const std::string& frame, RateOp op,
                    bool return_singular) {
  const Convention conv = take_seq(seq);
  const VelocityFrame fr = take_frame(frame);
  std::vector<Arg> args;
  args.push_back(vector_arg(angles, "angles"));
  if (other) args.push_back(vector_arg(*other, other_name));
  const Plan p = make_plan(std::move(args));
  return p.dtype == DType::f64 ? rates_impl<double>(p, conv, fr, op, return_singular)
                               : rates_impl<float>(p, conv, fr, op, return_singular);
}

template <class T>
py::object jacobian_impl(const Plan& p, const Convention& conv) {
  auto out = output_cache::new_array<T>(p.out_shape({3, 3, 3}));
  T* o = out.mutable_data();
  run(p, [&](std::size_t i, Failure& f, std::size_t& failed) {
    failed = 0;
    const T* a = p.at<T>(0, i);
    if (!finite_vector(a, i, f)) return false;
    const auto J = rotation_jacobian(load_angles(a, conv));
    for (std::size_t k = 0; k < 3; ++k) store(J[k], o + 27 * i + 9 * k);
    return true;
  });
  return std::move(out);
}

py::object jacobian_py(const py::object& angles, const std::string& seq) {
  const Convention conv = take_seq(seq);
  const Plan p = make_plan({vector_arg(angles, "angles")});
  return p.dtype == DType::f64 ? jacobian_impl<double>(p, conv) : jacobian_impl<float>(p, conv);
}

enum class SmallOp : std::uint8_t { matrix, bound, error };

template <class T>
py::object small_impl(const Plan& p, const Convention& conv, int order_, bool degrees, SmallOp op) {
  auto out = output_cache::new_array<T>(op == SmallOp::matrix ? p.out_shape({3, 3}) : p.shape);
  T* o = out.mutable_data();
  const T k = angle_factor<T>(degrees);
  run(p, [&](std::size_t i, Failure& f, std::size_t& failed) {
    failed = 0;
    const T* a = p.at<T>(0, i);
    if (!finite_vector(a, i, f)) return false;
    const EulerAngles<T> e{conv, a[0] * k, a[1] * k, a[2] * k};
    if (op == SmallOp::matrix)
      store(order_ == 1 ? small_angle_matrix_first_order(e) : small_angle_matrix_second_order(e),
            o + 9 * i);
    else
      o[i] =
          op == SmallOp::bound ? small_angle_error_bound(e, order_) : small_angle_error(e, order_);
    return true;
  });
  if (op != SmallOp::matrix && p.shape.empty()) return py::float_(o[0]);
  return std::move(out);
}

py::object small_py(const py::object& angles, const std::string& seq, int order_, bool degrees,
                    SmallOp op) {
  const Convention conv = take_seq(seq);
  if (order_ != 1 && order_ != 2) throw py::value_error("order: must be 1 or 2");
  const Plan p = make_plan({vector_arg(angles, "angles")});
  return p.dtype == DType::f64 ? small_impl<double>(p, conv, order_, degrees, op)
                               : small_impl<float>(p, conv, order_, degrees, op);
}

}  // namespace
}  // namespace gimbal::python

void bind_kinematics(pybind11::module_& m) {
  using namespace gimbal::python;
  namespace py = pybind11;
  m.def(
      "euler_rate_matrix",
      [](const py::object& angles, const std::string& seq, const std::string& frame, bool inverse) {
        return rates_py(angles, nullptr, "", seq, frame,
                        inverse ? RateOp::inverse_matrix : RateOp::matrix, false);
      },
      kEulerRateMatrixDoc, py::arg("angles"), py::arg("seq"), py::arg("frame") = "body",
      py::kw_only(), py::arg("inverse") = false);
  m.def(
      "euler_rates_to_angular_velocity",
      [](const py::object& angles, const py::object& rates, const std::string& seq,
         const std::string& frame) {
        return rates_py(angles, &rates, "rates", seq, frame, RateOp::to_omega, false);
      },
      kEulerRatesToAngularVelocityDoc, py::arg("angles"), py::arg("rates"), py::arg("seq"),
      py::arg("frame") = "body");
  m.def(
      "angular_velocity_to_euler_rates",
      [](const py::object& angles, const py::object& omega, const std::string& seq,
         const std::string& frame, bool return_singular) {
        return rates_py(angles, &omega, "omega", seq, frame, RateOp::to_rates, return_singular);
      },
      kAngularVelocityToEulerRatesDoc, py::arg("angles"), py::arg("omega"), py::arg("seq"),
      py::arg("frame") = "body", py::kw_only(), py::arg("return_singular") = false);
  m.def("euler_jacobian", &jacobian_py, kEulerJacobianDoc, py::arg("angles"), py::arg("seq"));
  m.def(
      "small_angle_matrix",
      [](const py::object& angles, const std::string& seq, int order_, bool degrees) {
        return small_py(angles, seq, order_, degrees, SmallOp::matrix);
      },
      kSmallAngleMatrixDoc, py::arg("angles"), py::arg("seq"), py::arg("order") = 1,
      py::arg("degrees") = false);
  m.def(
      "small_angle_error_bound",
      [](const py::object& angles, const std::string& seq, int order_, bool degrees) {
        return small_py(angles, seq, order_, degrees, SmallOp::bound);
      },
      kSmallAngleErrorBoundDoc, py::arg("angles"), py::arg("seq"), py::arg("order") = 1,
      py::arg("degrees") = false);
  m.def(
      "small_angle_error",
      [](const py::object& angles, const std::string& seq, int order_, bool degrees) {
        return small_py(angles, seq, order_, degrees, SmallOp::error);
      },
      kSmallAngleErrorDoc, py::arg("angles"), py::arg("seq"), py::arg("order") = 1,
      py::arg("degrees") = false);
}

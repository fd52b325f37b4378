// The toolkit in NumPy form: rotation vectors and axis-angle, composition, inverse, applying to
// vectors, slerp, geodesic distance, the chordal mean, Euler-rate kinematics and small-angle
// matrices. Rotation vectors, axis-angle, compose, inverse, apply, geodesic distance and mean
// call the batch
// engine (gimbal/batch/batch.hpp: SIMD kernels, the policy's input test inside them, validated
// by the count they return); a call whose count is not 0 takes the checked path, a loop over
// the scalar C++ core (gimbal/convert, gimbal/ops) that names the problem or normalises. The
// others are such loops throughout. All run with the GIL released; no mathematics is written
// here, only the walk over the arrays.
//
// Every function takes arrays with trailing axes that hold one item ((3,) vector or angles,
// (4,) quaternion, (3, 3) matrix, () scalar) and any leading batch axes; the batch axes of the
// arguments broadcast against each other as NumPy's do. A rotation argument is a matrix when its
// last two axes are (3, 3), else a quaternion when its last axis is 4 (x, y, z, w unless
// scalar_first=True), and results come back in the argument's form. Rotations given as input
// go through the module's tolerance policy (rotation_input.hpp). docs/python.md, "Toolkit".

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <cmath>
#include <cstring>
#include <initializer_list>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "arrays.hpp"
#include "broadcast.hpp"
#include "gimbal/convert/axis_angle.hpp"
#include "gimbal/convert/quaternion_matrix.hpp"
#include "gimbal/convert/rotation_check.hpp"
#include "gimbal/ops/compose.hpp"
#include "gimbal/ops/distance.hpp"
#include "gimbal/ops/kinematics.hpp"
#include "gimbal/ops/slerp.hpp"
#include "gimbal/ops/small_angle.hpp"
#include "rotation_input.hpp"
#include "toolkit_docs.inc"

namespace gimbal::python {
namespace {

/// The output of a toolkit function: a new array of the plan's batch shape + `core`, or `out`
/// checked as NumPy's out= (docs/python.md, "out="), sharing no memory with any argument.
template <class T>
py::array_t<T> output_for(const py::object& out, const Plan& p, std::vector<py::ssize_t> core) {
  std::vector<const Input*> ins;
  for (const auto& a : p.args) ins.push_back(&a.in);
  return make_output<T>(out, p.out_shape(std::move(core)), ins);
}

/// Argument k's element count for the batch calls: n, or 1 when it is broadcast (stride 0).
std::size_t count_of(const Plan& p, std::size_t k) { return p.args[k].stride == 0 ? 1 : p.count; }

/// The engine's input check for rotations in the form `rep` under the policy: matrices by
/// rotation_tolerance (when the policy checks), quaternions unit to rounding (unit_tolerance,
/// kQuaternionUnitTolerance: those are used as they are). A refused element makes the count
/// non-zero, and the function then takes its checked path (messages, normalisation,
/// orthonormalisation) for the whole call.
template <class T, class O = batch::BatchOptions>
O engine_checks(Rep rep, const RotationPolicy& pol) {
  O o;
  if (rep == Rep::matrix) {
    if (pol.check) o.rotation_tolerance = static_cast<double>(pol.tolerance<T>());
  } else {
    o.unit_tolerance = static_cast<double>(kQuaternionUnitTolerance<T>);
  }
  return o;
}

// ---------------------------------------------------------------------------------------------
// Rotation vectors and axis-angle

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

// ---------------------------------------------------------------------------------------------
// compose, inverse, apply, slerp, geodesic distance, mean

std::vector<py::ssize_t> rep_core(Rep r) {
  return r == Rep::matrix ? std::vector<py::ssize_t>{3, 3} : std::vector<py::ssize_t>{4};
}

Plan two_rotations(const py::object& a, const char* na, const py::object& b, const char* nb,
                   Rep& rep) {
  Rep ra{}, rb{};
  Arg A = rotation_arg(a, na, ra);
  Arg B = rotation_arg(b, nb, rb);
  if (ra != rb)
    throw py::value_error(std::string(na) + " and " + nb +
                          ": one is a matrix and the other a quaternion; convert one first");
  rep = ra;
  return make_plan({std::move(A), std::move(B)});
}

template <class T>
py::object compose_impl(const Plan& p, Rep rep, batch::QuaternionOrder qo,
                        const RotationPolicy& pol, bool continuous, const py::object& out_obj) {
  auto out = output_for<T>(out_obj, p, rep_core(rep));
  T* o = out.mutable_data();
  std::size_t bad = 0;
  {
    // The batch kernels (kernel_rotation_ops.cpp) with the policy's test in the engine; a
    // broadcast argument (one rotation for all) is passed once, with count 1.
    py::gil_scoped_release release;
    const batch::BatchOptions bo = engine_checks<T>(rep, pol);
    const T* a = p.at<T>(0, 0);
    const T* b = p.at<T>(1, 0);
    bad =
        rep == Rep::matrix
            ? batch::compose_matrices(a, count_of(p, 0), b, count_of(p, 1), p.count, o, bo)
            : batch::compose_quaternions(a, count_of(p, 0), b, count_of(p, 1), p.count, qo, o, bo);
  }
  if (bad != 0) {
    const RotationReader<T> rd = make_reader<T>(p, rep, qo, pol, {0, 1});
    run(p, [&](std::size_t i, Failure& f, std::size_t& failed) {
      if (rd.rep == Rep::matrix) {
        Mat3<T> ma, mb;
        failed = 0;
        if (!rd.matrix(p, 0, i, ma, f)) return false;
        failed = 1;
        if (!rd.matrix(p, 1, i, mb, f)) return false;
        store(compose(ma, mb), o + 9 * i);
      } else {
        Quaternion<T> qa, qb;
        failed = 0;
        if (!rd.quat(p, 0, i, qa, f)) return false;
        failed = 1;
        if (!rd.quat(p, 1, i, qb, f)) return false;
        // Canonical sign unless a continuous series is asked for (then the nearest sign below).
        store(compose(qa, qb).canonical(), rd.qo, o + 4 * i);
      }
      return true;
    });
  }
  if (continuous && rep == Rep::quat)
    make_sign_continuous(o, p.count, static_cast<const T*>(nullptr));
  return std::move(out);
}

py::object compose_py(const py::object& a, const py::object& b, bool scalar_first, bool continuous,
                      const py::object& tol, bool orthonormalize, bool check,
                      const py::object& out) {
  Rep rep{};
  const Plan p = two_rotations(a, "a", b, "b", rep);
  const RotationPolicy pol = take_policy(tol, orthonormalize, check);
  if (p.dtype == DType::f64)
    return compose_impl<double>(p, rep, order(scalar_first), pol, continuous, out);
  return compose_impl<float>(p, rep, order(scalar_first), pol, continuous, out);
}

template <class T>
py::object inverse_impl(const Plan& p, Rep rep, batch::QuaternionOrder qo,
                        const RotationPolicy& pol, const py::object& out_obj) {
  auto out = output_for<T>(out_obj, p, rep_core(rep));
  T* o = out.mutable_data();
  std::size_t bad = 0;
  {
    py::gil_scoped_release release;
    const batch::BatchOptions bo = engine_checks<T>(rep, pol);
    bad = rep == Rep::matrix ? batch::inverse_matrices(p.at<T>(0, 0), p.count, o, bo)
                             : batch::inverse_quaternions(p.at<T>(0, 0), p.count, qo, o, bo);
  }
  if (bad != 0) {
    const RotationReader<T> rd = make_reader<T>(p, rep, qo, pol, {0});
    run(p, [&](std::size_t i, Failure& f, std::size_t& failed) {
      failed = 0;
      if (rd.rep == Rep::matrix) {
        Mat3<T> a;
        if (!rd.matrix(p, 0, i, a, f)) return false;
        store(inverse(a), o + 9 * i);
      } else {
        Quaternion<T> a;
        if (!rd.quat(p, 0, i, a, f)) return false;
        store(inverse(a).canonical(), rd.qo, o + 4 * i);
      }
      return true;
    });
  }
  return std::move(out);
}

py::object inverse_py(const py::object& r, bool scalar_first, const py::object& tol,
                      bool orthonormalize, bool check, const py::object& out) {
  Rep rep{};
  const Plan p = make_plan({rotation_arg(r, "r", rep)});
  const RotationPolicy pol = take_policy(tol, orthonormalize, check);
  if (p.dtype == DType::f64) return inverse_impl<double>(p, rep, order(scalar_first), pol, out);
  return inverse_impl<float>(p, rep, order(scalar_first), pol, out);
}

template <class T>
py::object apply_impl(const Plan& p, Rep rep, batch::QuaternionOrder qo, const RotationPolicy& pol,
                      bool inverse_rotation, const py::object& out_obj) {
  auto out = output_for<T>(out_obj, p, {3});
  T* o = out.mutable_data();
  std::size_t bad = 0;
  {
    // The batch kernels: N rotations with N vectors, one with N, N with one (count 1 for the
    // broadcast argument); a NaN or Inf anywhere, or a rotation the policy's test refuses,
    // makes the count non-zero and sends the call down the checked path below.
    py::gil_scoped_release release;
    auto bo = engine_checks<T, batch::ApplyOptions>(rep, pol);
    bo.inverse = inverse_rotation;
    const T* r = p.at<T>(0, 0);
    const T* v = p.at<T>(1, 0);
    bad = rep == Rep::matrix
              ? batch::apply_matrices(r, count_of(p, 0), v, count_of(p, 1), p.count, o, bo)
              : batch::apply_quaternions(r, count_of(p, 0), v, count_of(p, 1), p.count, qo, o, bo);
  }
  if (bad == 0) return std::move(out);
  const RotationReader<T> rd = make_reader<T>(p, rep, qo, pol, {0});
  run(p, [&](std::size_t i, Failure& f, std::size_t& failed) {
    failed = 1;
    const T* v = p.at<T>(1, i);
    if (!finite_vector(v, i, f)) return false;
    failed = 0;
    if (rd.rep == Rep::matrix) {
      Mat3<T> a;
      if (!rd.matrix(p, 0, i, a, f)) return false;
      store(rotate(inverse_rotation ? inverse(a) : a, load3(v)), o + 3 * i);
    } else {
      Quaternion<T> a;
      if (!rd.quat(p, 0, i, a, f)) return false;
      store(rotate(inverse_rotation ? inverse(a) : a, load3(v)), o + 3 * i);
    }
    return true;
  });
  return std::move(out);
}

py::object apply_py(const py::object& r, const py::object& vectors, bool scalar_first,
                    bool inverse_rotation, const py::object& tol, bool orthonormalize, bool check,
                    const py::object& out) {
  Rep rep{};
  Arg R = rotation_arg(r, "r", rep);
  const Plan p = make_plan({std::move(R), vector_arg(vectors, "vectors")});
  const RotationPolicy pol = take_policy(tol, orthonormalize, check);
  if (p.dtype == DType::f64)
    return apply_impl<double>(p, rep, order(scalar_first), pol, inverse_rotation, out);
  return apply_impl<float>(p, rep, order(scalar_first), pol, inverse_rotation, out);
}

template <class T>
py::object slerp_impl(const Plan& p, const RotationReader<T>& rd, bool continuous) {
  auto out = output_cache::new_array<T>(p.out_shape(rep_core(rd.rep)));
  T* o = out.mutable_data();
  run(p, [&](std::size_t i, Failure& f, std::size_t& failed) {
    Quaternion<T> a, b;
    failed = 0;
    if (!rd.quat(p, 0, i, a, f)) return false;
    failed = 1;
    if (!rd.quat(p, 1, i, b, f)) return false;
    failed = 2;
    const T* t = p.at<T>(2, i);
    if (!finite_vector(t, i, f, 1)) return false;
    const Quaternion<T> q = slerp(a, b, t[0]);
    if (rd.rep == Rep::matrix)
      store(to_matrix(q), o + 9 * i);
    else
      store(continuous ? q : q.canonical(), rd.qo, o + 4 * i);
    return true;
  });
  if (continuous && rd.rep == Rep::quat)
    make_sign_continuous(o, p.count, static_cast<const T*>(nullptr));
  return std::move(out);
}

py::object slerp_py(const py::object& r0, const py::object& r1, const py::object& t,
                    bool scalar_first, bool continuous, const py::object& tol, bool orthonormalize,
                    bool check) {
  Rep ra{}, rb{};
  Arg A = rotation_arg(r0, "r0", ra);
  Arg B = rotation_arg(r1, "r1", rb);
  if (ra != rb)
    throw py::value_error(
        "r0 and r1: one is a matrix and the other a quaternion; convert one first");
  const Plan p = make_plan({std::move(A), std::move(B), scalar_arg(t, "t")});
  const RotationPolicy pol = take_policy(tol, orthonormalize, check);
  if (p.dtype == DType::f64)
    return slerp_impl<double>(p, make_reader<double>(p, ra, order(scalar_first), pol, {0, 1}),
                              continuous);
  return slerp_impl<float>(p, make_reader<float>(p, ra, order(scalar_first), pol, {0, 1}),
                           continuous);
}

template <class T>
py::object distance_impl(const Plan& p, Rep rep, batch::QuaternionOrder qo,
                         const RotationPolicy& pol, bool degrees, const py::object& out_obj) {
  auto out = output_for<T>(out_obj, p, {});
  T* o = out.mutable_data();
  const T k = degrees ? kRadToDeg<T> : T(1);
  std::size_t bad = 0;
  {
    // Quaternions: the batch kernel (2 atan2(|v|, |w|) of a^* b) over the whole array.
    // Matrices: a chunk at a time, both arguments through the batch matrix -> quaternion
    // (with the policy's test) into buffers in cache, then the same kernel. In degrees each
    // chunk is scaled while in cache.
    py::gil_scoped_release release;
    const batch::BatchOptions bo = engine_checks<T>(rep, pol);
    const std::size_t n = p.count, na = count_of(p, 0), nb = count_of(p, 1);
    const std::size_t chunk =
        rep == Rep::matrix || degrees ? std::size_t{4096} : std::max<std::size_t>(1, n);
    std::vector<T> qa(rep == Rep::matrix ? 4 * std::min(chunk, na) : 0);
    std::vector<T> qb(rep == Rep::matrix ? 4 * std::min(chunk, nb) : 0);
    for (std::size_t s = 0; s < n && bad == 0; s += chunk) {
      const std::size_t m = std::min(chunk, n - s);
      const std::size_t ma = na == 1 ? 1 : m, mb = nb == 1 ? 1 : m;
      const T* a = p.at<T>(0, na == 1 ? 0 : s);
      const T* b = p.at<T>(1, nb == 1 ? 0 : s);
      auto qord = qo;
      if (rep == Rep::matrix) {
        // A broadcast matrix is converted once per chunk (it is one element).
        qord = batch::QuaternionOrder::wxyz;
        bad = batch::matrix_to_quaternion(a, ma, qord, qa.data(), bo);
        if (bad == 0) bad = batch::matrix_to_quaternion(b, mb, qord, qb.data(), bo);
        if (bad != 0) break;
        a = qa.data();
        b = qb.data();
      }
      bad = batch::geodesic_distance_quaternions(a, ma, b, mb, m, qord, o + s,
                                                 rep == Rep::matrix ? batch::BatchOptions{} : bo);
      if (degrees) scale_in_place(o + s, m, k);
    }
  }
  if (bad != 0) {
    const RotationReader<T> rd = make_reader<T>(p, rep, qo, pol, {0, 1});
    run(p, [&](std::size_t i, Failure& f, std::size_t& failed) {
      Quaternion<T> a, b;
      failed = 0;
      if (!rd.quat(p, 0, i, a, f)) return false;
      failed = 1;
      if (!rd.quat(p, 1, i, b, f)) return false;
      o[i] = geodesic_distance(a, b) * k;
      return true;
    });
  }
  if (p.shape.empty() && out_obj.is_none()) return py::float_(o[0]);
  return std::move(out);
}

py::object distance_py(const py::object& a, const py::object& b, bool scalar_first, bool degrees,
                       const py::object& tol, bool orthonormalize, bool check,
                       const py::object& out) {
  Rep rep{};
  const Plan p = two_rotations(a, "a", b, "b", rep);
  const RotationPolicy pol = take_policy(tol, orthonormalize, check);
  if (p.dtype == DType::f64)
    return distance_impl<double>(p, rep, order(scalar_first), pol, degrees, out);
  return distance_impl<float>(p, rep, order(scalar_first), pol, degrees, out);
}

/// The chordal L2 mean: the rotation R minimising sum_i w_i |R - R_i|_F^2, which is the
/// nearest rotation to M = sum_i w_i R_i (|R - R_i|^2 = 6 - 2 trace(R^T R_i)). For quaternions
/// the same rotation is the dominant eigenvector of K = sum_i w_i q_i q_i^T (Markley et al.,
/// "Averaging quaternions", SciPy's Rotation.mean). The batch engine sums K (10 entries) or M
/// (9) in vector lanes over blocks of 1024, the block sums in long double, and solves the 4x4
/// eigenproblem once (batch::mean_quaternions / mean_matrices). A refused element (NaN, a bad
/// weight, a rotation the policy's test refuses), no element or a zero weight sum sends the
/// call down the checked loop below, which names the problem or normalises / orthonormalises.
template <class T>
py::object mean_impl(const Plan& p, Rep rep, batch::QuaternionOrder qo, const RotationPolicy& pol,
                     bool weighted, const py::object& out_obj) {
  std::vector<const Input*> ins;
  for (const auto& a : p.args) ins.push_back(&a.in);
  auto out = make_output<T>(out_obj, rep_core(rep), ins);
  T* o = out.mutable_data();
  if (p.count > 0) {
    std::size_t refused = 0;
    {
      py::gil_scoped_release release;
      const batch::BatchOptions bo = engine_checks<T>(rep, pol);
      const T* w = weighted ? p.at<T>(1, 0) : nullptr;
      refused = rep == Rep::matrix ? batch::mean_matrices(p.at<T>(0, 0), p.count, w, o, bo)
                                   : batch::mean_quaternions(p.at<T>(0, 0), p.count, qo, w, o, bo);
    }
    if (refused == 0 && std::isfinite(o[0])) return std::move(out);
  }
  const RotationReader<T> rd = make_reader<T>(p, rep, qo, pol, {0});
  // Blocks of 1024 rotations are summed in double (T for float: double), the block sums in
  // long double: the rounding of the sum stays ~1024 eps relative per block instead of N eps,
  // at the speed of a double loop.
  using Acc = std::conditional_t<std::is_same_v<T, double>, long double, double>;
  constexpr std::size_t kBlock = 1024;
  std::array<Acc, 9> sum{};
  Acc weight_sum = 0;
  Failure f;
  std::size_t failed = 0;
  {
    py::gil_scoped_release release;
    for (std::size_t s = 0; s < p.count && f.problem == Problem::none; s += kBlock) {
      std::array<double, 9> block{};
      double block_weight = 0;
      for (std::size_t i = s; i < std::min(p.count, s + kBlock); ++i) {
        Mat3<T> m;
        failed = 0;
        if (!rd.matrix(p, 0, i, m, f)) break;
        double w = 1;
        if (weighted) {
          failed = 1;
          const T wi = *p.at<T>(1, i);
          if (!(wi >= 0) || !std::isfinite(wi)) {
            f = {Problem::out_of_range, i, 0, static_cast<double>(wi), 0, 0};
            break;
          }
          w = static_cast<double>(wi);
        }
        block_weight += w;
        for (std::size_t k = 0; k < 9; ++k) block[k] += w * static_cast<double>(m.m[k]);
      }
      weight_sum += block_weight;
      for (std::size_t k = 0; k < 9; ++k) sum[k] += block[k];
    }
  }
  if (f.problem == Problem::out_of_range)
    throw py::value_error("weights: must be finite and >= 0; got " + std::to_string(f.value) +
                          " at index " + index_string(f.index, p.shape));
  if (f.problem != Problem::none) raise(f, p.args[failed].name, p.view(failed));
  if (p.count == 0) throw py::value_error("r: the mean of no rotations is undefined");
  if (!(weight_sum > 0)) throw py::value_error("weights: sum to zero; the mean is undefined");
  Mat3<T> M;
  for (std::size_t k = 0; k < 9; ++k) M.m[k] = static_cast<T>(sum[k] / weight_sum);
  const Mat3<T> R = nearest_rotation(M);
  if (rd.rep == Rep::matrix)
    store(R, o);
  else
    store(to_quaternion(R), rd.qo, o);
  return std::move(out);
}

py::object mean_py(const py::object& r, const py::object& weights, bool scalar_first,
                   const py::object& tol, bool orthonormalize, bool check, const py::object& out) {
  Rep rep{};
  std::vector<Arg> args;
  args.push_back(rotation_arg(r, "r", rep));
  const bool weighted = !weights.is_none();
  if (weighted) {
    args.push_back(scalar_arg(weights, "weights"));
    if (args[1].in.batch_shape != args[0].in.batch_shape)
      throw py::value_error("weights: expected shape " + shape_string(args[0].in.batch_shape) +
                            " (one per rotation), got " + shape_string(args[1].in.batch_shape));
  }
  const Plan p = make_plan(std::move(args));
  const RotationPolicy pol = take_policy(tol, orthonormalize, check);
  if (p.dtype == DType::f64)
    return mean_impl<double>(p, rep, order(scalar_first), pol, weighted, out);
  return mean_impl<float>(p, rep, order(scalar_first), pol, weighted, out);
}

// ---------------------------------------------------------------------------------------------
// Kinematics and small angles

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

void bind_toolkit(pybind11::module_& m) {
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

  m.def("compose", &compose_py, kComposeDoc, py::arg("a"), py::arg("b"),
        py::arg("scalar_first") = false, py::kw_only(), py::arg("continuous") = false,
        py::arg("tol") = py::none(), py::arg("orthonormalize") = false, py::arg("check") = true,
        py::arg("out") = py::none());
  m.def("inverse", &inverse_py, kInverseDoc, py::arg("r"), py::arg("scalar_first") = false,
        py::kw_only(), py::arg("tol") = py::none(), py::arg("orthonormalize") = false,
        py::arg("check") = true, py::arg("out") = py::none());
  m.def("apply", &apply_py, kApplyDoc, py::arg("r"), py::arg("vectors"),
        py::arg("scalar_first") = false, py::kw_only(), py::arg("inverse") = false,
        py::arg("tol") = py::none(), py::arg("orthonormalize") = false, py::arg("check") = true,
        py::arg("out") = py::none());
  m.def("slerp", &slerp_py, kSlerpDoc, py::arg("r0"), py::arg("r1"), py::arg("t"),
        py::arg("scalar_first") = false, py::kw_only(), py::arg("continuous") = false,
        py::arg("tol") = py::none(), py::arg("orthonormalize") = false, py::arg("check") = true);
  m.def("geodesic_distance", &distance_py, kGeodesicDistanceDoc, py::arg("a"), py::arg("b"),
        py::arg("scalar_first") = false, py::arg("degrees") = false, py::kw_only(),
        py::arg("tol") = py::none(), py::arg("orthonormalize") = false, py::arg("check") = true,
        py::arg("out") = py::none());
  m.def("mean", &mean_py, kMeanDoc, py::arg("r"), py::arg("weights") = py::none(),
        py::arg("scalar_first") = false, py::kw_only(), py::arg("tol") = py::none(),
        py::arg("orthonormalize") = false, py::arg("check") = true, py::arg("out") = py::none());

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

// The rotation operations in NumPy form: compose, inverse, apply to vectors, slerp, geodesic
// distance and the chordal mean. Compose, inverse, apply, geodesic distance and mean call the
// batch engine (gimbal/batch/batch.hpp: SIMD kernels, the policy's input test inside them,
// validated by the count they return); a call whose count is not 0 takes the checked path, a
// loop over the scalar C++ core (gimbal/convert, gimbal/ops) that names the problem or
// normalises; slerp is such a loop throughout. All run with the GIL released; no mathematics is
// written here, only the walk over the arrays. The argument conventions: toolkit_output.hpp.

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
#include "gimbal/convert/quaternion_matrix.hpp"
#include "gimbal/convert/rotation_check.hpp"
#include "gimbal/ops/compose.hpp"
#include "gimbal/ops/distance.hpp"
#include "gimbal/ops/slerp.hpp"
#include "rotation_input.hpp"
#include "toolkit_docs.inc"
#include "toolkit_output.hpp"

namespace gimbal::python {
namespace {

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

}  // namespace
}  // namespace gimbal::python

void bind_toolkit(pybind11::module_& m) {
  using namespace gimbal::python;
  namespace py = pybind11;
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
}

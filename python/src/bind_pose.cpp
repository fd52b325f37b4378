// Poses in NumPy form: (..., 4, 4) row-major rigid transforms [R t; 0 0 0 1] built from and
// taken to components, dual quaternions, exponential coordinates and screw parameters;
// composition, inverse, application to points and directions, interpolation, and the SO(3) /
// SE(3) adjoints and Jacobians. Compose, inverse, apply and 4x4 from components run the batch
// kernels of gimbal/batch/pose.hpp with the input check fused into their pass (batch_checks);
// the others, and those on a bad input (to name it), are loops over the scalar core
// (core/pose.hpp, convert/pose_*.hpp, ops/se3.hpp, ops/so3.hpp: map_poses), all run without the
// GIL; the batch axes broadcast as NumPy's (broadcast.hpp). A pose given as input is checked:
// every entry finite, the bottom row 0 0 0 1 within `tol`, the rotation block under the
// module's rotation policy (rotation_input.hpp). docs/poses.md, "Python".

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "arrays.hpp"
#include "broadcast.hpp"
#include "gimbal/batch/pose.hpp"
#include "gimbal/convert/pose_dual_quaternion.hpp"
#include "gimbal/convert/pose_matrix4.hpp"
#include "gimbal/core/mat6.hpp"
#include "gimbal/core/pose.hpp"
#include "gimbal/core/twist.hpp"
#include "gimbal/ops/pose_interpolation.hpp"
#include "gimbal/ops/pose_screw.hpp"
#include "gimbal/ops/pose_series.hpp"
#include "gimbal/ops/se3.hpp"
#include "gimbal/ops/so3.hpp"
#include "pose_docs.inc"
#include "pose_input.hpp"
#include "rotation_input.hpp"

namespace gimbal::python {
namespace {

Arg pose_arg(const py::object& obj, const char* name) {
  return {take_array(obj, name, {4, 4}, "(4, 4) or (..., 4, 4)"), name, 0, {4, 4}};
}
Arg sized_arg(const py::object& obj, const char* name, py::ssize_t width, const char* expected) {
  return {take_array(obj, name, {width}, expected), name, 0, {width}};
}

/// True when every pose of argument k passes the policy in one vectorised pass
/// (count_non_poses; with check=False every entry finite), so that a batch function can take
/// the array as it is; false sends the caller to the per-element path (messages,
/// orthonormalize).
template <class T>
bool poses_clean(const Plan& p, std::size_t k, const RotationPolicy& pol) {
  if (pol.orthonormalize) return false;
  const T* x = static_cast<const T*>(p.args[k].in.array.data());
  const std::size_t n = p.args[k].in.count;
  py::gil_scoped_release release;
  if (!pol.check) return all_finite(x, 16 * n);
  return count_non_poses(x, n, pol.tolerance<T>()) == 0;
}

/// The options of a batch call that checks its pose arguments as the policy does, or nothing
/// when the per-element loop must run (orthonormalize). The check is fused into the batch pass
/// (rotation_tolerance: a pose it refuses gives NaN outputs, counted): with check=True the
/// policy's tolerance; with check=False an infinite one, which refuses exactly the poses with a
/// non-finite entry (the bottom row included) or a block of det <= 0 or whose R^T R overflows.
/// A non-zero count sends the caller to the loop, which names the element and the reason (or,
/// for a finite pose with check=False, computes the same numbers element by element).
template <class T>
std::optional<batch::BatchOptions> batch_checks(const RotationPolicy& pol) {
  if (pol.orthonormalize) return std::nullopt;
  batch::BatchOptions o;
  o.rotation_tolerance =
      pol.check ? static_cast<double>(pol.tolerance<T>()) : std::numeric_limits<double>::infinity();
  return o;
}

/// The output of core shape `core`: a new array, or `out` checked as NumPy's out= (exact
/// shape and dtype, C-contiguous, writeable, no overlap with any argument of p).
template <class T>
py::array_t<T> pose_output(const py::object& out, const Plan& p, std::vector<py::ssize_t> core) {
  std::vector<const Input*> ins;
  for (const auto& a : p.args) ins.push_back(&a.in);
  return make_output<T>(out, p.out_shape(std::move(core)), ins);
}

/// Number of elements of argument k the batch call reads: p.count, or 1 when broadcast.
std::size_t arg_count(const Plan& p, std::size_t k) { return p.args[k].stride ? p.count : 1; }

/// Runs a batch call without the GIL; true when no element gave a NaN or Inf (else the
/// caller's loop redoes the call element by element and reports the first bad input).
template <class Call>
bool batch_done(Call&& call) {
  std::size_t bad;
  {
    py::gil_scoped_release release;
    bad = call();
  }
  return bad == 0;
}

/// Reads poses k0 and k1 of element i under the policy, naming the argument that fails.
template <class T>
bool take_two_poses(const Plan& p, std::size_t i, const RotationPolicy& pol, Pose<T>& x, Pose<T>& y,
                    Failure& f, std::size_t& failed) {
  failed = 0;
  if (!take_pose(p.at<T>(0, i), i, pol, x, f)) return false;
  failed = 1;
  return take_pose(p.at<T>(1, i), i, pol, y, f);
}

/// The loop of the functions of one pose (argument 0): element i of `out` (a new array or the
/// caller's out=, of the result's shape) is written by fn(pose i, out + width i).
template <class T, class Fn>
py::object map_poses_into(const Plan& p, const RotationPolicy& pol, py::array_t<T> out, Fn&& fn) {
  const std::size_t width = p.count ? static_cast<std::size_t>(out.size()) / p.count : 0;
  T* o = out.mutable_data();
  run(p, [&](std::size_t i, Failure& f, std::size_t&) {
    Pose<T> x;
    if (!take_pose(p.at<T>(0, i), i, pol, x, f)) return false;
    fn(x, o + width * i);
    return true;
  });
  return std::move(out);
}

/// map_poses_into a new array of core shape `core`.
template <class T, class Fn>
py::object map_poses(const Plan& p, const RotationPolicy& pol, std::vector<py::ssize_t> core,
                     Fn&& fn) {
  return map_poses_into<T>(p, pol, output_cache::new_array<T>(p.out_shape(std::move(core))),
                           std::forward<Fn>(fn));
}

template <class T>
void store_pose(const Pose<T>& pose, T* out) {
  const std::array<T, 16> a = to_matrix4(pose, MatrixLayout::row_major);
  std::copy(a.begin(), a.end(), out);
}

template <class T>
void store6(const Mat6<T>& m, T* out) {
  std::copy(m.m.begin(), m.m.end(), out);
}

TwistOrder take_twist_order(const std::string& order) {
  if (order == "omega_v") return TwistOrder::omega_v;
  if (order == "v_omega") return TwistOrder::v_omega;
  throw py::value_error("order: '" + order +
                        "' is not a twist order; valid: 'omega_v' (SciPy, GTSAM, pytransform3d) "
                        "or 'v_omega' (Sophus, manif)");
}

// ---------------------------------------------------------------------------------------------
// Components

py::object from_components_py(const py::object& translation, const py::object& rotation,
                              bool scalar_first, const py::object& tol, bool orthonormalize,
                              bool check) {
  Rep rep{};
  Arg R = rotation_arg(rotation, "rotation", rep);
  const Plan p = make_plan({vector_arg(translation, "translation"), std::move(R)});
  const RotationPolicy pol = take_policy(tol, orthonormalize, check);
  return dispatch(p, [&](auto zero) -> py::object {
    using T = decltype(zero);
    const RotationReader<T> rd = make_reader<T>(p, rep, order(scalar_first), pol, {1});
    auto out = output_cache::new_array<T>(p.out_shape({4, 4}));
    T* o = out.mutable_data();
    if (rep == Rep::matrix && rd.clean[1] && p.args[0].stride == 3 && p.args[1].stride == 9) {
      std::size_t bad;
      {
        py::gil_scoped_release release;
        bad = batch::poses_from_matrices(p.at<T>(0, 0), p.at<T>(1, 0), p.count, o);
      }
      if (bad == 0) return std::move(out);  // else a NaN translation: the loop names it
    }
    if (rep == Rep::quat && rd.clean[1] && p.args[0].stride == 3 && p.args[1].stride == 4) {
      std::size_t bad;  // unit quaternions (clean): to_matrix of each, as the loop's reader
      {
        py::gil_scoped_release release;
        bad = batch::poses_from_quaternions(p.at<T>(0, 0), p.at<T>(1, 0), p.count,
                                            order(scalar_first), o);
      }
      if (bad == 0) return std::move(out);
    }
    run(p, [&](std::size_t i, Failure& f, std::size_t& failed) {
      failed = 0;
      const T* t = p.at<T>(0, i);
      if (!finite_vector(t, i, f)) return false;
      failed = 1;
      Mat3<T> m;
      if (!rd.matrix(p, 1, i, m, f)) return false;
      store_pose(Pose<T>(m, load3(t)), o + 16 * i);
      return true;
    });
    return std::move(out);
  });
}

py::object to_components_py(const py::object& pose, const std::string& rotation, bool scalar_first,
                            const py::object& tol, bool orthonormalize, bool check) {
  if (rotation != "matrix" && rotation != "quat")
    throw py::value_error("rotation: '" + rotation + "' is not 'matrix' or 'quat'");
  const bool as_quat = rotation == "quat";
  const Plan p = make_plan({pose_arg(pose, "pose")});
  const RotationPolicy pol = take_policy(tol, orthonormalize, check);
  return dispatch(p, [&](auto zero) -> py::object {
    using T = decltype(zero);
    auto t_out = output_cache::new_array<T>(p.out_shape({3}));
    auto r_out = output_cache::new_array<T>(as_quat ? p.out_shape({4}) : p.out_shape({3, 3}));
    T* to = t_out.mutable_data();
    T* ro = r_out.mutable_data();
    const auto qo = order(scalar_first);
    run(p, [&](std::size_t i, Failure& f, std::size_t&) {
      Pose<T> x;
      if (!take_pose(p.at<T>(0, i), i, pol, x, f)) return false;
      store(x.translation(), to + 3 * i);
      if (as_quat)
        store(to_quaternion(x.rotation()), qo, ro + 4 * i);
      else
        store(x.rotation(), ro + 9 * i);
      return true;
    });
    return py::make_tuple(t_out, r_out);
  });
}

// ---------------------------------------------------------------------------------------------
// Algebra

py::object compose_py(const py::object& a, const py::object& b, const py::object& tol,
                      bool orthonormalize, bool check, const py::object& out_obj) {
  const Plan p = make_plan({pose_arg(a, "a"), pose_arg(b, "b")});
  const RotationPolicy pol = take_policy(tol, orthonormalize, check);
  return dispatch(p, [&](auto zero) -> py::object {
    using T = decltype(zero);
    py::array_t<T> out = pose_output<T>(out_obj, p, {4, 4});
    T* o = out.mutable_data();
    if (const auto opt = batch_checks<T>(pol))
      if (batch_done([&] {
            return batch::compose_poses(p.at<T>(0, 0), arg_count(p, 0), p.at<T>(1, 0),
                                        arg_count(p, 1), p.count, o, *opt);
          }))
        return std::move(out);
    run(p, [&](std::size_t i, Failure& f, std::size_t& failed) {
      Pose<T> x, y;
      if (!take_two_poses(p, i, pol, x, y, f, failed)) return false;
      store_pose(x * y, o + 16 * i);
      return true;
    });
    return std::move(out);
  });
}

py::object inverse_py(const py::object& pose, const py::object& tol, bool orthonormalize,
                      bool check, const py::object& out_obj) {
  const Plan p = make_plan({pose_arg(pose, "pose")});
  const RotationPolicy pol = take_policy(tol, orthonormalize, check);
  return dispatch(p, [&](auto zero) -> py::object {
    using T = decltype(zero);
    py::array_t<T> out = pose_output<T>(out_obj, p, {4, 4});
    if (const auto opt = batch_checks<T>(pol)) {
      T* o = out.mutable_data();
      if (batch_done([&] { return batch::inverse_poses(p.at<T>(0, 0), p.count, o, *opt); }))
        return std::move(out);
    }
    return map_poses_into<T>(p, pol, std::move(out),
                             [](const Pose<T>& x, T* o) { store_pose(x.inverse(), o); });
  });
}

py::object mean_py(const py::object& pose, const py::object& weights, const py::object& tol,
                   bool orthonormalize, bool check) {
  const Plan p = make_plan({pose_arg(pose, "pose")});
  if (p.count == 0) throw py::value_error("pose: the mean of no poses is undefined");
  const RotationPolicy pol = take_policy(tol, orthonormalize, check);
  return dispatch(p, [&](auto zero) -> py::object {
    using T = decltype(zero);
    py::array_t<T, py::array::c_style | py::array::forcecast> w;
    if (!weights.is_none()) {
      w = py::array_t<T, py::array::c_style | py::array::forcecast>::ensure(weights);
      if (!w || static_cast<std::size_t>(w.size()) != p.count)
        throw py::value_error("weights: expected " + std::to_string(p.count) +
                              " weights, one per pose");
    }
    const T* wp = weights.is_none() ? nullptr : w.data();
    py::array_t<T> out(std::vector<py::ssize_t>{4, 4});
    T* o = out.mutable_data();
    if (const auto opt = batch_checks<T>(pol)) {
      std::size_t refused;
      {
        py::gil_scoped_release release;
        refused = batch::mean_poses(p.at<T>(0, 0), p.count, wp, o, *opt);
      }
      if (refused == 0) {
        if (!(o[0] == o[0])) throw py::value_error("weights: they sum to 0");
        return std::move(out);
      }
    }
    // A refused pose or weight (or orthonormalize): the first one named, else the poses as
    // the policy takes them (orthonormalised), averaged as above.
    std::vector<T> taken(16 * p.count);
    run(p, [&](std::size_t i, Failure& f, std::size_t&) {
      Pose<T> x;
      if (!take_pose(p.at<T>(0, i), i, pol, x, f)) return false;
      if (wp && !(std::isfinite(wp[i]) && wp[i] >= 0))
        throw py::value_error("weights[" + std::to_string(i) + "] = " + std::to_string(wp[i]) +
                              ": weights must be finite and >= 0");
      store_pose(x, taken.data() + 16 * i);
      return true;
    });
    std::size_t refused;
    {
      py::gil_scoped_release release;
      refused = batch::mean_poses(taken.data(), p.count, wp, o);
    }
    if (refused != 0 || !(o[0] == o[0])) throw py::value_error("weights: they sum to 0");
    return std::move(out);
  });
}

py::object apply_py(const py::object& pose, const py::object& points, bool direction,
                    bool inverse_pose, const py::object& tol, bool orthonormalize, bool check,
                    const py::object& out_obj) {
  const Plan p = make_plan({pose_arg(pose, "pose"), vector_arg(points, "points")});
  const RotationPolicy pol = take_policy(tol, orthonormalize, check);
  return dispatch(p, [&](auto zero) -> py::object {
    using T = decltype(zero);
    py::array_t<T> out = pose_output<T>(out_obj, p, {3});
    T* o = out.mutable_data();
    // The batch kernels when the poses pass the policy as they are and the points are not
    // broadcast (the common cases: one pose for many points, one pose per point).
    // One pose: checked here once (poses_clean), then applied unchecked; one pose per point:
    // the check fused into the batch pass (batch_checks). A bad pose, or a NaN or Inf point,
    // is found and reported by the loop below.
    const bool points_full = p.args[1].stride == 3 || p.count <= 1;
    if (!inverse_pose && points_full) {
      const T* x = p.at<T>(1, 0);
      if (p.args[0].stride == 0) {
        if (poses_clean<T>(p, 0, pol) &&
            batch_done([&] { return batch::apply_pose(p.at<T>(0, 0), x, p.count, o, direction); }))
          return std::move(out);
      } else if (const auto opt = batch_checks<T>(pol)) {
        if (batch_done(
                [&] { return batch::apply_poses(p.at<T>(0, 0), x, p.count, o, direction, *opt); }))
          return std::move(out);
      }
    }
    // One pose for all points: checked once, then a plain loop.
    const bool one_pose = p.args[0].stride == 0;
    Pose<T> fixed;
    if (one_pose) {
      Failure f;
      if (!take_pose(p.at<T>(0, 0), 0, pol, fixed, f)) raise(f, "pose", p.view(0));
      if (inverse_pose) fixed = fixed.inverse();
    }
    run(p, [&](std::size_t i, Failure& f, std::size_t& failed) {
      Pose<T> x = fixed;
      failed = 0;
      if (!one_pose) {
        if (!take_pose(p.at<T>(0, i), i, pol, x, f)) return false;
        if (inverse_pose) x = x.inverse();
      }
      failed = 1;
      const T* v = p.at<T>(1, i);
      if (!finite_vector(v, i, f)) return false;
      store(direction ? x.apply_direction(load3(v)) : x.apply_point(load3(v)), o + 3 * i);
      return true;
    });
    return std::move(out);
  });
}

py::object interpolate_py(const py::object& a, const py::object& b, const py::object& s,
                          const std::string& method, const py::object& tol, bool orthonormalize,
                          bool check) {
  if (method != "sclerp" && method != "decoupled")
    throw py::value_error("method: '" + method + "' is not 'sclerp' or 'decoupled'");
  const bool screw = method == "sclerp";
  const Plan p = make_plan({pose_arg(a, "a"), pose_arg(b, "b"), scalar_arg(s, "s")});
  const RotationPolicy pol = take_policy(tol, orthonormalize, check);
  return dispatch(p, [&](auto zero) -> py::object {
    using T = decltype(zero);
    auto out = output_cache::new_array<T>(p.out_shape({4, 4}));
    T* o = out.mutable_data();
    run(p, [&](std::size_t i, Failure& f, std::size_t& failed) {
      Pose<T> x, y;
      if (!take_two_poses(p, i, pol, x, y, f, failed)) return false;
      failed = 2;
      const T* t = p.at<T>(2, i);
      if (!finite_vector(t, i, f, 1)) return false;
      store_pose(screw ? sclerp(x, y, t[0]) : interpolate_decoupled(x, y, t[0]), o + 16 * i);
      return true;
    });
    return std::move(out);
  });
}

/// pose_interpolate_series: the series' poses read once under the policy, then one binary
/// search and one interpolation per query.
py::object interpolate_series_py(const py::object& times, const py::object& poses,
                                 const py::object& new_times, const std::string& method,
                                 const py::object& tol, bool orthonormalize, bool check) {
  if (method != "sclerp" && method != "decoupled")
    throw py::value_error("method: '" + method + "' is not 'sclerp' or 'decoupled'");
  const auto how = method == "sclerp" ? PoseInterpolation::sclerp : PoseInterpolation::decoupled;
  const py::array_t<double, py::array::c_style | py::array::forcecast> tt =
      py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(times);
  const Input P = take_array(poses, "poses", {4, 4}, "(N, 4, 4)");
  const py::array_t<double, py::array::c_style | py::array::forcecast> q =
      py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(new_times);
  if (!tt || tt.ndim() != 1 || P.batch_shape.size() != 1 ||
      static_cast<std::size_t>(tt.shape(0)) != P.count || P.count == 0)
    throw py::value_error("times and poses: expected shapes (N,) and (N, 4, 4) with N >= 1");
  if (!q) throw py::value_error("new_times: cannot be read as a NumPy array of numbers");
  const std::size_t n = P.count;
  const double* t = tt.data();
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(t[i]))
      throw py::value_error("times: non-finite value at index (" + std::to_string(i) + ",)");
    if (i > 0 && !(t[i] > t[i - 1]))
      throw py::value_error("times: must be strictly increasing; times[" + std::to_string(i) +
                            "] <= times[" + std::to_string(i - 1) + "]");
  }
  const RotationPolicy pol = take_policy(tol, orthonormalize, check);
  const auto P64 = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(P.array);
  const double* pp = P64.data();
  std::vector<Posed> series(n);
  for (std::size_t i = 0; i < n; ++i) {
    Failure f;
    if (!take_pose(pp + 16 * i, i, pol, series[i], f)) raise(f, "poses", P);
  }
  std::vector<py::ssize_t> shape(q.shape(), q.shape() + q.ndim());
  auto out = output_cache::new_array<double>(with_core(shape, {4, 4}));
  const double* qt = q.data();
  double* o = out.mutable_data();
  const auto count = static_cast<std::size_t>(q.size());
  for (std::size_t k = 0; k < count; ++k)
    if (!(qt[k] >= t[0] && qt[k] <= t[n - 1]))
      throw py::value_error("new_times: " + std::to_string(qt[k]) + " at flat index " +
                            std::to_string(k) + " is outside [times[0], times[-1]] = [" +
                            std::to_string(t[0]) + ", " + std::to_string(t[n - 1]) + "]");
  {
    py::gil_scoped_release release;
    for (std::size_t k = 0; k < count; ++k)
      store_pose(interpolate_pose_series(t, series.data(), n, qt[k], how), o + 16 * k);
  }
  return std::move(out);
}

// ---------------------------------------------------------------------------------------------
// Dual quaternions, exponential coordinates, screw parameters

py::object to_dual_quaternion_py(const py::object& pose, bool scalar_first, const py::object& tol,
                                 bool orthonormalize, bool check) {
  const Plan p = make_plan({pose_arg(pose, "pose")});
  const RotationPolicy pol = take_policy(tol, orthonormalize, check);
  const auto qo = order(scalar_first);
  return dispatch(p, [&](auto zero) -> py::object {
    using T = decltype(zero);
    return map_poses<T>(p, pol, {8},
                        [&](const Pose<T>& x, T* o) { to_dual_quaternion(x).store(qo, o); });
  });
}

py::object from_dual_quaternion_py(const py::object& dq, bool scalar_first, const py::object& tol,
                                   bool orthonormalize, bool check) {
  const Plan p = make_plan({sized_arg(dq, "dual_quaternion", 8, "(8,) or (..., 8)")});
  const RotationPolicy pol = take_policy(tol, orthonormalize, check);
  return dispatch(p, [&](auto zero) -> py::object {
    using T = decltype(zero);
    auto out = output_cache::new_array<T>(p.out_shape({4, 4}));
    T* o = out.mutable_data();
    const auto qo = order(scalar_first);
    run(p, [&](std::size_t i, Failure& f, std::size_t&) {
      const T* x = p.at<T>(0, i);
      Quaternion<T> real;
      if (!take_quat(x, i, qo, pol, real, f)) return false;  // | |q_r| - 1 | under the policy
      if (!finite_vector(x + 4, i, f, 4)) return false;
      const T n = detail::scaled_norm(Quaternion<T>::from(qo, x).to_wxyz());
      DualQuaternion<T> d = DualQuaternion<T>::from(qo, x);
      // Divide both parts by |q_r| (to_pose does) and measure q_r . q_d relative to |t| / 2.
      const T dot_rd = dual_orthogonality_error(d) / (n * n);
      const T half_t = detail::scaled_norm(d.dual.to_wxyz()) / n;
      const T tol_d = pol.tolerance<T>() * (T(1) + half_t);
      if (pol.check && !pol.orthonormalize && !(std::abs(dot_rd) <= tol_d)) {
        f = {Problem::not_unit_dual,      i, 0,
             static_cast<double>(dot_rd), 0, static_cast<double>(tol_d)};
        return false;
      }
      // The dual part's component along q_r is not a translation: drop it (projection).
      const Quaternion<T> r = d.real;
      const T k = dual_orthogonality_error(d) / (n * n);
      d.dual = Quaternion<T>::from_wxyz(d.dual.w() - k * r.w(), d.dual.x() - k * r.x(),
                                        d.dual.y() - k * r.y(), d.dual.z() - k * r.z());
      store_pose(to_pose(d), o + 16 * i);
      return true;
    });
    return std::move(out);
  });
}

py::object to_exp_coords_py(const py::object& pose, const std::string& order_name,
                            const py::object& tol, bool orthonormalize, bool check) {
  const TwistOrder to = take_twist_order(order_name);
  const Plan p = make_plan({pose_arg(pose, "pose")});
  const RotationPolicy pol = take_policy(tol, orthonormalize, check);
  return dispatch(p, [&](auto zero) -> py::object {
    using T = decltype(zero);
    return map_poses<T>(p, pol, {6}, [&](const Pose<T>& x, T* o) { se3_log(x).store(to, o); });
  });
}

py::object from_exp_coords_py(const py::object& xi, const std::string& order_name) {
  const TwistOrder from = take_twist_order(order_name);
  const Plan p = make_plan({sized_arg(xi, "exp_coords", 6, "(6,) or (..., 6)")});
  return dispatch(p, [&](auto zero) -> py::object {
    using T = decltype(zero);
    auto out = output_cache::new_array<T>(p.out_shape({4, 4}));
    T* o = out.mutable_data();
    run(p, [&](std::size_t i, Failure& f, std::size_t&) {
      const T* x = p.at<T>(0, i);
      if (!finite_vector(x, i, f, 6)) return false;
      store_pose(se3_exp(Twist<T>::from(from, x)), o + 16 * i);
      return true;
    });
    return std::move(out);
  });
}

py::object to_screw_py(const py::object& pose, const py::object& tol, bool orthonormalize,
                       bool check) {
  const Plan p = make_plan({pose_arg(pose, "pose")});
  const RotationPolicy pol = take_policy(tol, orthonormalize, check);
  return dispatch(p, [&](auto zero) -> py::object {
    using T = decltype(zero);
    auto point = output_cache::new_array<T>(p.out_shape({3}));
    auto dir = output_cache::new_array<T>(p.out_shape({3}));
    auto pitch = output_cache::new_array<T>(p.shape);
    auto angle = output_cache::new_array<T>(p.shape);
    T *po = point.mutable_data(), *d = dir.mutable_data(), *h = pitch.mutable_data(),
      *a = angle.mutable_data();
    run(p, [&](std::size_t i, Failure& f, std::size_t&) {
      Pose<T> x;
      if (!take_pose(p.at<T>(0, i), i, pol, x, f)) return false;
      const ScrewParameters<T> s = to_screw(x);
      store(s.point, po + 3 * i);
      store(s.direction, d + 3 * i);
      h[i] = s.pitch;
      a[i] = s.angle;
      return true;
    });
    return py::make_tuple(point, dir, pitch, angle);
  });
}

py::object from_screw_py(const py::object& point, const py::object& direction,
                         const py::object& pitch, const py::object& angle) {
  const Plan p = make_plan({vector_arg(point, "point"), vector_arg(direction, "direction"),
                            scalar_arg(pitch, "pitch"), scalar_arg(angle, "angle")});
  return dispatch(p, [&](auto zero) -> py::object {
    using T = decltype(zero);
    auto out = output_cache::new_array<T>(p.out_shape({4, 4}));
    T* o = out.mutable_data();
    run(p, [&](std::size_t i, Failure& f, std::size_t& failed) {
      failed = 0;
      if (!finite_vector(p.at<T>(0, i), i, f)) return false;
      failed = 1;
      if (!finite_vector(p.at<T>(1, i), i, f)) return false;
      const T h = *p.at<T>(2, i);
      const T a = *p.at<T>(3, i);
      failed = 3;
      if (!finite_vector(&a, i, f, 1)) return false;
      failed = 2;
      // +inf is a pure translation; NaN and -inf are refused.
      if (std::isnan(h) || h == -std::numeric_limits<T>::infinity())
        return finite_vector(&h, i, f, 1);
      ScrewParameters<T> s;
      s.point = load3(p.at<T>(0, i));
      const Vec3<T> u = load3(p.at<T>(1, i));
      s.direction = (T(1) / norm(u)) * u;  // any non-zero length, as an axis
      s.pitch = h;
      s.angle = a;
      store_pose(to_pose(s), o + 16 * i);
      return true;
    });
    return std::move(out);
  });
}

// ---------------------------------------------------------------------------------------------
// Adjoint and Jacobians

py::object adjoint_py(const py::object& pose, const std::string& order_name, const py::object& tol,
                      bool orthonormalize, bool check) {
  const TwistOrder to = take_twist_order(order_name);
  const Plan p = make_plan({pose_arg(pose, "pose")});
  const RotationPolicy pol = take_policy(tol, orthonormalize, check);
  return dispatch(p, [&](auto zero) -> py::object {
    using T = decltype(zero);
    return map_poses<T>(p, pol, {6, 6},
                        [&](const Pose<T>& x, T* o) { store6(se3_adjoint(x).reordered(to), o); });
  });
}

enum class JacobianKind : std::uint8_t { left, right, left_inverse, right_inverse };

py::object se3_jacobian_py(const py::object& xi, const std::string& order_name, JacobianKind kind) {
  const TwistOrder ord = take_twist_order(order_name);
  const Plan p = make_plan({sized_arg(xi, "exp_coords", 6, "(6,) or (..., 6)")});
  return dispatch(p, [&](auto zero) -> py::object {
    using T = decltype(zero);
    auto out = output_cache::new_array<T>(p.out_shape({6, 6}));
    T* o = out.mutable_data();
    run(p, [&](std::size_t i, Failure& f, std::size_t&) {
      const T* x = p.at<T>(0, i);
      if (!finite_vector(x, i, f, 6)) return false;
      const Twist<T> t = Twist<T>::from(ord, x);
      const Mat6<T> J = kind == JacobianKind::left           ? se3_left_jacobian(t)
                        : kind == JacobianKind::right        ? se3_right_jacobian(t)
                        : kind == JacobianKind::left_inverse ? se3_left_jacobian_inverse(t)
                                                             : se3_right_jacobian_inverse(t);
      store6(J.reordered(ord), o + 36 * i);
      return true;
    });
    return std::move(out);
  });
}

py::object so3_jacobian_py(const py::object& rotvec, JacobianKind kind) {
  const Plan p = make_plan({vector_arg(rotvec, "rotvec")});
  return dispatch(p, [&](auto zero) -> py::object {
    using T = decltype(zero);
    auto out = output_cache::new_array<T>(p.out_shape({3, 3}));
    T* o = out.mutable_data();
    run(p, [&](std::size_t i, Failure& f, std::size_t&) {
      const T* x = p.at<T>(0, i);
      if (!finite_vector(x, i, f)) return false;
      const RotationVector<T> w(load3(x));
      const Mat3<T> J = kind == JacobianKind::left           ? so3_left_jacobian(w)
                        : kind == JacobianKind::right        ? so3_right_jacobian(w)
                        : kind == JacobianKind::left_inverse ? so3_left_jacobian_inverse(w)
                                                             : so3_right_jacobian_inverse(w);
      store(J, o + 9 * i);
      return true;
    });
    return std::move(out);
  });
}

}  // namespace

void bind_pose(py::module_& m) {
  const auto tol = py::arg("tol") = py::none();
  const auto ortho = py::arg("orthonormalize") = false;
  const auto check = py::arg("check") = true;
  m.def("pose_from_components", &from_components_py, kPoseFromComponentsDoc, py::arg("translation"),
        py::arg("rotation"), py::kw_only(), py::arg("scalar_first") = false, tol, ortho, check);
  m.def("pose_to_components", &to_components_py, kPoseToComponentsDoc, py::arg("pose"),
        py::kw_only(), py::arg("rotation") = "matrix", py::arg("scalar_first") = false, tol, ortho,
        check);
  const auto out = py::arg("out") = py::none();
  m.def("pose_compose", &compose_py, kPoseComposeDoc, py::arg("a"), py::arg("b"), py::kw_only(),
        tol, ortho, check, out);
  m.def("pose_inverse", &inverse_py, kPoseInverseDoc, py::arg("pose"), py::kw_only(), tol, ortho,
        check, out);
  m.def("pose_apply", &apply_py, kPoseApplyDoc, py::arg("pose"), py::arg("points"), py::kw_only(),
        py::arg("direction") = false, py::arg("inverse") = false, tol, ortho, check, out);
  m.def("pose_mean", &mean_py, kPoseMeanDoc, py::arg("pose"), py::arg("weights") = py::none(),
        py::kw_only(), tol, ortho, check);
  m.def("pose_interpolate", &interpolate_py, kPoseInterpolateDoc, py::arg("a"), py::arg("b"),
        py::arg("s"), py::kw_only(), py::arg("method") = "sclerp", tol, ortho, check);
  m.def("pose_interpolate_series", &interpolate_series_py, kPoseInterpolateSeriesDoc,
        py::arg("times"), py::arg("poses"), py::arg("new_times"), py::kw_only(),
        py::arg("method") = "sclerp", tol, ortho, check);
  m.def("pose_to_dual_quaternion", &to_dual_quaternion_py, kPoseToDualQuaternionDoc,
        py::arg("pose"), py::kw_only(), py::arg("scalar_first") = false, tol, ortho, check);
  m.def("dual_quaternion_to_pose", &from_dual_quaternion_py, kDualQuaternionToPoseDoc,
        py::arg("dual_quaternion"), py::kw_only(), py::arg("scalar_first") = false, tol, ortho,
        check);
  m.def("pose_to_exp_coords", &to_exp_coords_py, kPoseToExpCoordsDoc, py::arg("pose"),
        py::kw_only(), py::arg("order") = "omega_v", tol, ortho, check);
  m.def("exp_coords_to_pose", &from_exp_coords_py, kExpCoordsToPoseDoc, py::arg("exp_coords"),
        py::kw_only(), py::arg("order") = "omega_v");
  m.def("pose_to_screw", &to_screw_py, kPoseToScrewDoc, py::arg("pose"), py::kw_only(), tol, ortho,
        check);
  m.def("screw_to_pose", &from_screw_py, kScrewToPoseDoc, py::arg("point"), py::arg("direction"),
        py::arg("pitch"), py::arg("angle"));
  m.def("se3_adjoint", &adjoint_py, kSe3AdjointDoc, py::arg("pose"), py::kw_only(),
        py::arg("order") = "omega_v", tol, ortho, check);
  const std::pair<const char*, JacobianKind> kinds[] = {
      {"left_jacobian", JacobianKind::left},
      {"right_jacobian", JacobianKind::right},
      {"left_jacobian_inverse", JacobianKind::left_inverse},
      {"right_jacobian_inverse", JacobianKind::right_inverse}};
  for (const auto& [name, kind] : kinds) {
    const JacobianKind k = kind;
    m.def(("se3_" + std::string(name)).c_str(),
          [k](const py::object& xi, const std::string& order) {
            return se3_jacobian_py(xi, order, k);
          },
          kSe3JacobianDoc, py::arg("exp_coords"), py::kw_only(), py::arg("order") = "omega_v");
    m.def(("so3_" + std::string(name)).c_str(),
          [k](const py::object& rotvec) { return so3_jacobian_py(rotvec, k); }, kSo3JacobianDoc,
          py::arg("rotvec"));
  }
}

}  // namespace gimbal::python

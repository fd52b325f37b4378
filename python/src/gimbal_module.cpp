// gimbal's Python module: NumPy arrays in, NumPy arrays out, through the batch engine.
//
// Every public function takes an array whose trailing axes are the rotation's own ((3,), (4,)
// or (3, 3)) and any number of leading batch axes. The flow is the same everywhere:
//   1. with the GIL held: dtype and shape checks (float64 and float32 pass through, integers
//      become float64, a non-C-contiguous array is copied once), output allocation;
//   2. GIL released: the batch is walked in cache-sized chunks handed to gimbal::batch, with
//      the tolerance policy's test in the engine (rotation_tolerance for matrices,
//      unit_tolerance for quaternions; rotation_input.hpp). The batch functions return how many
//      elements got non-finite output (which every NaN/Inf input and every refused element
//      does), so a valid chunk is validated by that count alone, with no scan; only a chunk
//      with a non-zero count goes down the checked path (messages, normalisation,
//      orthonormalisation), while it is in cache;
//   3. with the GIL held again: a ValueError naming the argument, the problem and the index,
//      or the result.
// The toolkit functions are in bind_rotvec.cpp, bind_toolkit.cpp and bind_kinematics.cpp, the
// shared argument code in arrays.hpp.
// No Python code runs per element. docs/python.md documents every choice made here.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <ctime>
#include <functional>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "arrays.hpp"
#include "gimbal/batch/batch.hpp"
#include "gimbal/convert/matrix_to_euler.hpp"
#include "gimbal/convert/quaternion_matrix.hpp"
#include "gimbal/convert/rotation_check.hpp"
#include "gimbal/core/convention.hpp"
#include "gimbal/core/scalar.hpp"
#include "rotation_input.hpp"

namespace gimbal::python {
namespace {

// ---------------------------------------------------------------------------------------------
// Euler angles -> matrix / quaternion

enum class EulerTarget : std::uint8_t { matrix, quat };

template <class T>
py::array euler_to_impl(const Input& in, const Convention& conv, bool degrees, EulerTarget target,
                        batch::QuaternionOrder qo, bool continuous, const py::object& out_obj) {
  auto out = make_output<T>(
      out_obj,
      with_core(in.batch_shape, target == EulerTarget::matrix ? std::vector<py::ssize_t>{3, 3}
                                                              : std::vector<py::ssize_t>{4}),
      in);
  const T* src = static_cast<const T*>(in.array.data());
  T* dst = out.mutable_data();
  const std::size_t n = in.count, chunk = chunk_size<T>(3);
  std::vector<T> scratch(degrees ? 3 * std::min(chunk, n) : 0);
  Failure f;
  {
    py::gil_scoped_release release;
    for (std::size_t s = 0; s < n; s += chunk) {
      const std::size_t m = std::min(chunk, n - s);
      const T* a = src + 3 * s;
      if (degrees) {
        for (std::size_t i = 0; i < 3 * m; ++i) scratch[i] = a[i] * kDegToRad<T>;
        a = scratch.data();
      }
      // Checked by the count the batch call returns: a NaN or Inf angle gives NaN output
      // (batch.hpp), so a valid chunk needs no scan; a bad one raises before it is returned.
      const std::size_t bad = target == EulerTarget::matrix
                                  ? batch::euler_to_matrix(a, m, conv, dst + 9 * s)
                                  : batch::euler_to_quaternion(a, m, conv, qo, dst + 4 * s);
      if (!check_batch_result(bad, src, 3, dst, target == EulerTarget::matrix ? 9 : 4, s, m, f))
        break;
      if (continuous) make_sign_continuous(dst + 4 * s, m, s ? dst + 4 * (s - 1) : nullptr);
    }
  }
  if (f.problem != Problem::none) raise(f, "angles", in);
  return std::move(out);
}

py::array euler_to_matrix_py(const py::object& angles, const std::string& seq, bool degrees,
                             const py::object& out) {
  const Convention conv = take_seq(seq);
  const Input in = take_array(angles, "angles", {3}, "(3,) or (..., 3)");
  return in.dtype == DType::f64
             ? euler_to_impl<double>(in, conv, degrees, EulerTarget::matrix, {}, false, out)
             : euler_to_impl<float>(in, conv, degrees, EulerTarget::matrix, {}, false, out);
}

py::array euler_to_quaternion_py(const py::object& angles, const std::string& seq, bool degrees,
                                 bool scalar_first, bool continuous, const py::object& out) {
  const Convention conv = take_seq(seq);
  const Input in = take_array(angles, "angles", {3}, "(3,) or (..., 3)");
  const auto qo = order(scalar_first);
  return in.dtype == DType::f64
             ? euler_to_impl<double>(in, conv, degrees, EulerTarget::quat, qo, continuous, out)
             : euler_to_impl<float>(in, conv, degrees, EulerTarget::quat, qo, continuous, out);
}

// ---------------------------------------------------------------------------------------------
// Matrix / quaternion -> Euler angles

struct EulerKeywords {
  bool degrees = false;
  bool alternate = false;
  bool continuous = false;
  std::optional<std::array<double, 3>> previous;  ///< radians
  LockSplit split = LockSplit::third_zero;
  std::optional<double> lock_tolerance;  ///< unset: the library default
  bool return_lock = false;
};

EulerKeywords take_euler_keywords(bool degrees, bool alternate, bool continuous,
                                  const py::object& previous, const std::string& lock_split,
                                  const py::object& lock_tolerance, bool return_lock) {
  EulerKeywords k;
  k.degrees = degrees;
  k.alternate = alternate;
  k.continuous = continuous;
  k.return_lock = return_lock;
  if (lock_split == "third")
    k.split = LockSplit::third_zero;
  else if (lock_split == "first")
    k.split = LockSplit::first_zero;
  else
    throw py::value_error("lock_split: must be 'third' or 'first', got '" + lock_split + "'");
  if (!lock_tolerance.is_none()) {
    const double t = lock_tolerance.cast<double>();
    if (!(t >= 0) || !std::isfinite(t))
      throw py::value_error("lock_tolerance: must be a finite number >= 0");
    k.lock_tolerance = t;
  }
  if (!previous.is_none()) {
    if (!continuous) throw py::value_error("previous: only used with continuous=True");
    const Input p = take_array(previous, "previous", {3}, "(3,)");
    if (!p.batch_shape.empty())
      throw py::value_error("previous: expected shape (3,), got " +
                            shape_string(with_core(p.batch_shape, {3})));
    std::array<double, 3> v{};
    for (std::size_t i = 0; i < 3; ++i) {
      v[i] = p.dtype == DType::f64 ? static_cast<const double*>(p.array.data())[i]
                                   : static_cast<const float*>(p.array.data())[i];
      if (!std::isfinite(v[i])) throw py::value_error("previous: non-finite value");
      if (degrees) v[i] = v[i] * kDegToRad<double>;
    }
    k.previous = v;
  }
  return k;
}

/// gimbal.LockInfo, the namedtuple return_lock=True returns (made once, at import).
py::object& lock_info_type() {
  static auto* type =
      new py::object(py::module_::import("collections")
                         .attr("namedtuple")("LockInfo", py::make_tuple("locked", "combination",
                                                                        "value", "distance")));
  return *type;
}

/// The gimbal-lock details of the scalar to_euler, per element, for return_lock=True: the
/// determined combination (+1 sum, -1 difference, 0 none), its value and the lock distance.
template <class T>
void lock_details(const T* rotations, std::size_t width, batch::QuaternionOrder qo, std::size_t n,
                  const Convention& conv, const EulerKeywords& k, std::int8_t* combination,
                  T* value, T* distance) {
  EulerOptions<T> o;
  if (k.lock_tolerance) o.lock_tolerance = static_cast<T>(*k.lock_tolerance);
  o.split = k.split;
  for (std::size_t i = 0; i < n; ++i) {
    Mat3<T> R;
    if (width == 9) {
      R = Mat3<T>::from_row_major(rotations + 9 * i);
    } else {
      const T* q = rotations + 4 * i;
      R = to_matrix(Quaternion<T>::from(qo, q));
    }
    const auto s = to_euler(R, conv, o);
    combination[i] = s.determined == LockCombination::sum          ? 1
                     : s.determined == LockCombination::difference ? -1
                                                                   : 0;
    value[i] = k.degrees ? s.determined_angle * kRadToDeg<T> : s.determined_angle;
    distance[i] = s.lock_distance;
  }
}

enum class EulerSource : std::uint8_t { matrix, quat };

template <class T>
py::object to_euler_impl(const Input& in, const Convention& conv, EulerSource source,
                         batch::QuaternionOrder qo, const EulerKeywords& k,
                         const RotationPolicy& pol, const py::object& out_obj) {
  auto out = make_output<T>(out_obj, with_core(in.batch_shape, {3}), in);
  py::array_t<bool> lock;
  py::array_t<std::int8_t> combination;
  py::array_t<T> value, distance;
  if (k.return_lock) {
    lock = py::array_t<bool>(in.batch_shape);
    combination = py::array_t<std::int8_t>(in.batch_shape);
    value = py::array_t<T>(in.batch_shape);
    distance = py::array_t<T>(in.batch_shape);
  }
  const T* src = static_cast<const T*>(in.array.data());
  T* dst = out.mutable_data();
  // NumPy's bool is one byte holding 0 or 1: the batch engine's flag layout.
  static_assert(sizeof(bool) == sizeof(std::uint8_t));
  auto* flags = k.return_lock ? reinterpret_cast<std::uint8_t*>(lock.mutable_data()) : nullptr;
  // Continuity mode takes the array as one series in one call (the engine's whole-series rule:
  // the samples at lock at its start follow the first one that determines a split, wherever
  // it is); otherwise chunks of ~256 KiB.
  const std::size_t n = in.count, w = in.width;
  const std::size_t chunk = k.continuous ? std::max<std::size_t>(1, n) : chunk_size<T>(w);
  std::vector<T> scratch;
  Failure f;
  {
    py::gil_scoped_release release;
    batch::EulerBatchOptions o;
    o.split = k.split;
    o.lock_tolerance = k.lock_tolerance;
    o.alternate = k.alternate;
    o.continuous = k.continuous;
    // A stated tol= is the input precision the caller vouches for: the continuity mode keeps
    // every output within it and, within it, the split nearest to the neighbour's.
    if (k.continuous && pol.tol >= 0) o.continuity_tolerance = pol.tol;
    double prev[3] = {0, 0, 0};
    if (k.previous) {
      std::copy(k.previous->begin(), k.previous->end(), prev);
      o.previous = prev;
    }
    for (std::size_t s = 0; s < n; s += chunk) {
      const std::size_t m = std::min(chunk, n - s);
      T* a = dst + 3 * s;
      o.lock_flags = flags ? flags + s : nullptr;
      const T* used = nullptr;  // the rotations the angles were computed from
      if (source == EulerSource::matrix) {
        // The engine applies the policy's test itself (rotation_tolerance: a refused element
        // gives NaN and is counted), so a count of 0 validates the chunk. Otherwise the checked
        // path names the first refused element or orthonormalises into `scratch`, and the
        // chunk is converted again.
        used = src + 9 * s;
        if (pol.check) o.rotation_tolerance = static_cast<double>(pol.tolerance<T>());
        std::size_t bad = batch::matrix_to_euler(used, m, conv, a, o);
        o.rotation_tolerance.reset();
        if (bad != 0 && pol.check) {
          used = prepare_matrices(src, s, m, pol, scratch, f);
          if (!used) break;
          bad = batch::matrix_to_euler(used, m, conv, a, o);
        }
        if (!check_batch_result(bad, src, 9, dst, 3, s, m, f)) break;
      } else {
        // Fast path: the batch engine marks non-finite and non-unit elements NaN
        // (unit_tolerance) and counts them, so a count of 0 validates the chunk. Otherwise the
        // chunk goes down the checked path: exact messages for non-finite, zero and beyond-tol
        // quaternions, and normalisation of the others into `scratch` (as SciPy), then the
        // call again.
        used = src + 4 * s;
        o.unit_tolerance = static_cast<double>(kQuaternionUnitTolerance<T>);
        const std::size_t bad = batch::quaternion_to_euler(used, m, qo, conv, a, o);
        o.unit_tolerance.reset();
        if (bad != 0) {
          used = prepare_quats(src, s, m, qo, pol, scratch, f);
          if (!used) break;
          // Finite unit quaternions now: every element converts, the count is 0.
          static_cast<void>(batch::quaternion_to_euler(used, m, qo, conv, a, o));
        }
      }
      if (k.return_lock)
        lock_details(used, w, qo, m, conv, k, combination.mutable_data() + s,
                     value.mutable_data() + s, distance.mutable_data() + s);
      // The next chunk continues from this chunk's last angles (radians, before degrees).
      if (k.continuous) {
        for (std::size_t i = 0; i < 3; ++i) prev[i] = static_cast<double>(a[3 * (m - 1) + i]);
        o.previous = prev;
      }
      if (k.degrees) scale_in_place(a, 3 * m, kRadToDeg<T>);
    }
  }
  if (f.problem != Problem::none) raise(f, source == EulerSource::matrix ? "R" : "q", in);
  if (!k.return_lock) return std::move(out);
  if (in.batch_shape.empty())
    return py::make_tuple(
        out, lock_info_type()(py::bool_(lock.data()[0]), py::int_(combination.data()[0]),
                              py::float_(value.data()[0]), py::float_(distance.data()[0])));
  return py::make_tuple(out, lock_info_type()(lock, combination, value, distance));
}

py::object matrix_to_euler_py(const py::object& R, const std::string& seq, bool degrees,
                              bool alternate, bool continuous, const py::object& previous,
                              const std::string& lock_split, const py::object& lock_tolerance,
                              bool return_lock, const py::object& tol, bool orthonormalize,
                              bool check, const py::object& out) {
  const Convention conv = take_seq(seq);
  const EulerKeywords k = take_euler_keywords(degrees, alternate, continuous, previous, lock_split,
                                              lock_tolerance, return_lock);
  const RotationPolicy pol = take_policy(tol, orthonormalize, check);
  const Input in = take_array(R, "R", {3, 3}, "(3, 3) or (..., 3, 3)");
  return in.dtype == DType::f64
             ? to_euler_impl<double>(in, conv, EulerSource::matrix, {}, k, pol, out)
             : to_euler_impl<float>(in, conv, EulerSource::matrix, {}, k, pol, out);
}

py::object quaternion_to_euler_py(const py::object& q, const std::string& seq, bool degrees,
                                  bool scalar_first, bool alternate, bool continuous,
                                  const py::object& previous, const std::string& lock_split,
                                  const py::object& lock_tolerance, bool return_lock,
                                  const py::object& tol, bool orthonormalize, bool check,
                                  const py::object& out) {
  const Convention conv = take_seq(seq);
  const EulerKeywords k = take_euler_keywords(degrees, alternate, continuous, previous, lock_split,
                                              lock_tolerance, return_lock);
  const RotationPolicy pol = take_policy(tol, orthonormalize, check);
  const Input in = take_array(q, "q", {4}, "(4,) or (..., 4)");
  const auto qo = order(scalar_first);
  return in.dtype == DType::f64
             ? to_euler_impl<double>(in, conv, EulerSource::quat, qo, k, pol, out)
             : to_euler_impl<float>(in, conv, EulerSource::quat, qo, k, pol, out);
}

// ---------------------------------------------------------------------------------------------
// Matrix <-> quaternion

template <class T>
py::array matrix_to_quaternion_impl(const Input& in, batch::QuaternionOrder qo,
                                    const RotationPolicy& pol, bool continuous,
                                    const py::object& out_obj) {
  auto out = make_output<T>(out_obj, with_core(in.batch_shape, {4}), in);
  const T* src = static_cast<const T*>(in.array.data());
  T* dst = out.mutable_data();
  const std::size_t n = in.count, chunk = chunk_size<T>(9);
  std::vector<T> scratch;
  Failure f;
  {
    py::gil_scoped_release release;
    for (std::size_t s = 0; s < n; s += chunk) {
      const std::size_t m = std::min(chunk, n - s);
      // As matrix_to_euler: the policy's test in the engine, the checked path only for a
      // chunk with a non-zero count.
      batch::BatchOptions o;
      if (pol.check) o.rotation_tolerance = static_cast<double>(pol.tolerance<T>());
      const T* used = src + 9 * s;
      std::size_t bad = batch::matrix_to_quaternion(used, m, qo, dst + 4 * s, o);
      if (bad != 0 && pol.check) {
        used = prepare_matrices(src, s, m, pol, scratch, f);
        if (!used) break;
        bad = batch::matrix_to_quaternion(used, m, qo, dst + 4 * s);
      }
      if (!check_batch_result(bad, src, 9, dst, 4, s, m, f)) break;
      if (continuous) make_sign_continuous(dst + 4 * s, m, s ? dst + 4 * (s - 1) : nullptr);
    }
  }
  if (f.problem != Problem::none) raise(f, "R", in);
  return std::move(out);
}

template <class T>
py::array quaternion_to_matrix_impl(const Input& in, batch::QuaternionOrder qo,
                                    const RotationPolicy& pol, const py::object& out_obj) {
  auto out = make_output<T>(out_obj, with_core(in.batch_shape, {3, 3}), in);
  const T* src = static_cast<const T*>(in.array.data());
  T* dst = out.mutable_data();
  const std::size_t n = in.count, chunk = chunk_size<T>(4);
  std::vector<T> scratch;
  Failure f;
  {
    py::gil_scoped_release release;
    batch::BatchOptions unit;
    unit.unit_tolerance = static_cast<double>(kQuaternionUnitTolerance<T>);
    // First the whole array in one call: the engine marks and counts non-finite and non-unit
    // elements, so a count of 0 validates it, and an output of 4 MiB or more is written with
    // non-temporal stores (src/batch/simd-inl.hpp, StreamBlocks), which chunked calls would not
    // reach: 72 bytes out per 32 in make the stores' read for ownership the largest cost beside
    // the page faults of a fresh array. Otherwise the chunks below.
    const std::size_t whole = batch::quaternion_to_matrix(src, n, qo, dst, unit);
    for (std::size_t s = 0; s < n && whole != 0; s += chunk) {
      const std::size_t m = std::min(chunk, n - s);
      // As quaternion_to_euler: a count of 0 validates the chunk; otherwise the checked path
      // (exact messages, or normalisation into `scratch`) and the call again.
      const std::size_t bad = batch::quaternion_to_matrix(src + 4 * s, m, qo, dst + 9 * s, unit);
      if (bad != 0) {
        const T* q = prepare_quats(src, s, m, qo, pol, scratch, f);
        if (!q) break;
        // Finite unit quaternions now: every element converts, the count is 0.
        static_cast<void>(batch::quaternion_to_matrix(q, m, qo, dst + 9 * s));
      }
    }
  }
  if (f.problem != Problem::none) raise(f, "q", in);
  return std::move(out);
}

py::array matrix_to_quaternion_py(const py::object& R, bool scalar_first, bool continuous,
                                  const py::object& tol, bool orthonormalize, bool check,
                                  const py::object& out) {
  const RotationPolicy pol = take_policy(tol, orthonormalize, check);
  const Input in = take_array(R, "R", {3, 3}, "(3, 3) or (..., 3, 3)");
  return in.dtype == DType::f64
             ? matrix_to_quaternion_impl<double>(in, order(scalar_first), pol, continuous, out)
             : matrix_to_quaternion_impl<float>(in, order(scalar_first), pol, continuous, out);
}

py::array quaternion_to_matrix_py(const py::object& q, bool scalar_first, const py::object& tol,
                                  bool orthonormalize, bool check, const py::object& out) {
  const RotationPolicy pol = take_policy(tol, orthonormalize, check);
  const Input in = take_array(q, "q", {4}, "(4,) or (..., 4)");
  return in.dtype == DType::f64
             ? quaternion_to_matrix_impl<double>(in, order(scalar_first), pol, out)
             : quaternion_to_matrix_impl<float>(in, order(scalar_first), pol, out);
}

// ---------------------------------------------------------------------------------------------
// Rotation checks (loops over the scalar functions)

template <class T>
py::object is_rotation_impl(const Input& in, const py::object& tol_obj) {
  const T tol = tol_obj.is_none() ? kRotationTolerance<T> : static_cast<T>(tol_obj.cast<double>());
  if (!(tol >= 0)) throw py::value_error("tol: must be a number >= 0");
  py::array_t<bool> ok(in.batch_shape);
  const T* src = static_cast<const T*>(in.array.data());
  bool* dst = ok.mutable_data();
  {
    py::gil_scoped_release release;
    for (std::size_t i = 0; i < in.count; ++i) {
      dst[i] = static_cast<bool>(is_rotation(Mat3<T>::from_row_major(src + 9 * i), tol));
    }
  }
  if (in.batch_shape.empty()) return py::bool_(dst[0]);
  return std::move(ok);
}

py::object is_rotation_py(const py::object& R, const py::object& tol) {
  const Input in = take_array(R, "R", {3, 3}, "(3, 3) or (..., 3, 3)");
  return in.dtype == DType::f64 ? is_rotation_impl<double>(in, tol)
                                : is_rotation_impl<float>(in, tol);
}

template <class T>
py::array nearest_rotation_impl(const Input& in) {
  auto out = output_cache::new_array<T>(with_core(in.batch_shape, {3, 3}));
  const T* src = static_cast<const T*>(in.array.data());
  T* dst = out.mutable_data();
  Failure f;
  {
    py::gil_scoped_release release;
    if (check_finite(src, 0, in.count, 9, f))
      for (std::size_t i = 0; i < in.count; ++i) {
        nearest_rotation(Mat3<T>::from_row_major(src + 9 * i)).to_row_major(dst + 9 * i);
      }
  }
  if (f.problem != Problem::none) raise(f, "R", in);
  return std::move(out);
}

py::array nearest_rotation_py(const py::object& R) {
  const Input in = take_array(R, "R", {3, 3}, "(3, 3) or (..., 3, 3)");
  return in.dtype == DType::f64 ? nearest_rotation_impl<double>(in)
                                : nearest_rotation_impl<float>(in);
}

// ---------------------------------------------------------------------------------------------
// Raw batch timing, for bench_vs_scipy.py's wrapper-overhead figure.

template <class T>
std::vector<double> time_batch_impl(const std::string& kind, const Input& in, int repeats,
                                    const Convention& conv, batch::QuaternionOrder qo, bool fresh,
                                    bool cpu_clock, bool checked, const py::object& out_obj) {
  const std::size_t n = in.count;
  const T* src = static_cast<const T*>(in.array.data());
  std::size_t ow = 0;
  std::function<void(T*)> call;
  // checked: the input checks the wrappers run in the engine with their defaults (matrices:
  // rotation_tolerance = kInputTolerance; quaternions: unit_tolerance = 8 eps).
  batch::EulerBatchOptions eo;
  if (checked) {
    eo.rotation_tolerance = static_cast<double>(kInputTolerance<T>);
    eo.unit_tolerance = static_cast<double>(kQuaternionUnitTolerance<T>);
  }
  const batch::BatchOptions& bo = eo;
  if (kind == "matrix_to_euler" && in.width == 9) {
    ow = 3;
    call = [&](T* o) { static_cast<void>(batch::matrix_to_euler(src, n, conv, o, eo)); };
  } else if (kind == "quaternion_to_euler" && in.width == 4) {
    ow = 3;
    call = [&](T* o) { static_cast<void>(batch::quaternion_to_euler(src, n, qo, conv, o, eo)); };
  } else if (kind == "euler_to_matrix" && in.width == 3) {
    ow = 9;
    call = [&](T* o) { static_cast<void>(batch::euler_to_matrix(src, n, conv, o)); };
  } else if (kind == "euler_to_quaternion" && in.width == 3) {
    ow = 4;
    call = [&](T* o) { static_cast<void>(batch::euler_to_quaternion(src, n, conv, qo, o)); };
  } else if (kind == "matrix_to_quaternion" && in.width == 9) {
    ow = 4;
    call = [&](T* o) { static_cast<void>(batch::matrix_to_quaternion(src, n, qo, o, bo)); };
  } else if (kind == "quaternion_to_matrix" && in.width == 4) {
    ow = 9;
    call = [&](T* o) { static_cast<void>(batch::quaternion_to_matrix(src, n, qo, o, bo)); };
  } else {
    throw py::value_error("kind: unknown kind '" + kind + "' for an input of this shape");
  }
  std::vector<double> seconds;
  // The output buffer: the caller's array when given (the very memory the wrapper's out= run
  // writes, so the two figures differ by nothing but the wrapper), else one allocated here.
  std::vector<T> own;
  T* buffer = nullptr;
  if (!out_obj.is_none()) {
    auto a = py::array::ensure(out_obj);
    if (!a || !(a.flags() & py::array::c_style) || !a.writeable() ||
        static_cast<std::size_t>(a.size()) != n * ow || a.itemsize() != sizeof(T))
      throw py::value_error(
          "out: must be a writeable C-contiguous array of the output's size "
          "and dtype");
    buffer = static_cast<T*>(a.mutable_data());
  } else if (!fresh) {
    own.resize(n * ow);  // not when fresh: the heap then looks as it does to the wrapper's call
    buffer = own.data();
  }
  if (!fresh) {
    py::gil_scoped_release release;
    call(buffer);  // warm-up: pages touched, code and data in cache as in the wrapper's run
  }
  // CPU time of this thread (user + system, so page faults count) is what the batch call costs
  // even on a machine shared with other jobs; wall time is what a user waits.
  auto now = [cpu_clock] {
    if (cpu_clock) {
      timespec ts{};
      clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
      return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
    }
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
  };
  for (int r = 0; r < repeats; ++r) {
    const double t0 = now();
    if (fresh) {
      // As a function returning a new array: a NumPy array allocated, first touched by the
      // batch call (its page faults) and freed again, all inside the timed region.
      py::array_t<T> fresh_out(static_cast<py::ssize_t>(n * ow));
      T* o = fresh_out.mutable_data();
      py::gil_scoped_release release;
      call(o);
    } else {
      py::gil_scoped_release release;
      call(buffer);
    }
    seconds.push_back(now() - t0);
  }
  return seconds;
}

std::vector<double> time_batch_py(const std::string& kind, const py::object& array, int repeats,
                                  const std::string& seq, bool scalar_first, bool fresh_output,
                                  const std::string& clock, bool checked, const py::object& out) {
  const Convention conv = take_seq(seq);
  py::array a = py::array::ensure(array);
  if (!a) throw py::value_error("array: cannot be read as a NumPy array");
  const bool matrix = a.ndim() >= 2 && a.shape(a.ndim() - 1) == 3 && a.shape(a.ndim() - 2) == 3 &&
                      (kind == "matrix_to_euler" || kind == "matrix_to_quaternion");
  const Input in = matrix
                       ? take_array(a, "array", {3, 3}, "(..., 3, 3)")
                       : take_array(a, "array", {a.ndim() ? a.shape(a.ndim() - 1) : 0}, "(..., k)");
  if (repeats < 1) throw py::value_error("repeats: must be >= 1");
  if (clock != "wall" && clock != "cpu") throw py::value_error("clock: must be 'wall' or 'cpu'");
  const bool cpu = clock == "cpu";
  return in.dtype == DType::f64
             ? time_batch_impl<double>(kind, in, repeats, conv, order(scalar_first), fresh_output,
                                       cpu, checked, out)
             : time_batch_impl<float>(kind, in, repeats, conv, order(scalar_first), fresh_output,
                                      cpu, checked, out);
}

std::vector<std::string> convention_names() {
  std::vector<std::string> out;
  for (const auto& c : all_conventions()) out.push_back(c.name());
  return out;
}

}  // namespace
}  // namespace gimbal::python

#include "docstrings.inc"

void bind_rotvec(pybind11::module_& m);      // bind_rotvec.cpp
void bind_toolkit(pybind11::module_& m);     // bind_toolkit.cpp
void bind_kinematics(pybind11::module_& m);  // bind_kinematics.cpp
void bind_identify(pybind11::module_& m);    // bind_identify.cpp
namespace gimbal::python {
void bind_series(py::module_& m);    // bind_series.cpp
void bind_pose(py::module_& m);      // bind_pose.cpp
void bind_rotation(py::module_& m);  // bind_rotation.cpp
void bind_frames(py::module_& m);    // bind_frames.cpp
}  // namespace gimbal::python

PYBIND11_MODULE(_gimbal, m) {
  using namespace gimbal::python;
  namespace gb = gimbal::batch;
  py::options options;
  options.disable_function_signatures();  // each docstring starts with its own signature line
  m.doc() = kModuleDoc;
  m.attr("LockInfo") = lock_info_type();
  lock_info_type().attr("__module__") = "gimbal";
  m.attr("__version__") = GIMBAL_VERSION;
  output_cache::bind(m);
  bind_series(m);
  bind_pose(m);
  bind_frames(m);
  m.def("euler_to_matrix", &euler_to_matrix_py, kEulerToMatrixDoc, py::arg("angles"),
        py::arg("seq"), py::arg("degrees") = false, py::kw_only(), py::arg("out") = py::none());
  m.def("euler_to_quaternion", &euler_to_quaternion_py, kEulerToQuaternionDoc, py::arg("angles"),
        py::arg("seq"), py::arg("degrees") = false, py::arg("scalar_first") = false, py::kw_only(),
        py::arg("continuous") = false, py::arg("out") = py::none());
  m.def("matrix_to_euler", &matrix_to_euler_py, kMatrixToEulerDoc, py::arg("R"), py::arg("seq"),
        py::arg("degrees") = false, py::kw_only(), py::arg("alternate") = false,
        py::arg("continuous") = false, py::arg("previous") = py::none(),
        py::arg("lock_split") = "third", py::arg("lock_tolerance") = py::none(),
        py::arg("return_lock") = false, py::arg("tol") = py::none(),
        py::arg("orthonormalize") = false, py::arg("check") = true, py::arg("out") = py::none());
  m.def("quaternion_to_euler", &quaternion_to_euler_py, kQuaternionToEulerDoc, py::arg("q"),
        py::arg("seq"), py::arg("degrees") = false, py::arg("scalar_first") = false, py::kw_only(),
        py::arg("alternate") = false, py::arg("continuous") = false,
        py::arg("previous") = py::none(), py::arg("lock_split") = "third",
        py::arg("lock_tolerance") = py::none(), py::arg("return_lock") = false,
        py::arg("tol") = py::none(), py::arg("orthonormalize") = false, py::arg("check") = true,
        py::arg("out") = py::none());
  m.def("matrix_to_quaternion", &matrix_to_quaternion_py, kMatrixToQuaternionDoc, py::arg("R"),
        py::arg("scalar_first") = false, py::kw_only(), py::arg("continuous") = false,
        py::arg("tol") = py::none(), py::arg("orthonormalize") = false, py::arg("check") = true,
        py::arg("out") = py::none());
  m.def("quaternion_to_matrix", &quaternion_to_matrix_py, kQuaternionToMatrixDoc, py::arg("q"),
        py::arg("scalar_first") = false, py::kw_only(), py::arg("tol") = py::none(),
        py::arg("orthonormalize") = false, py::arg("check") = true, py::arg("out") = py::none());
  m.def("is_rotation", &is_rotation_py, kIsRotationDoc, py::arg("R"), py::arg("tol") = py::none());
  m.def("nearest_rotation", &nearest_rotation_py, kNearestRotationDoc, py::arg("R"));
  bind_identify(m);
  m.def("conventions", &convention_names,
        "conventions() -> list[str]\n\nThe 24 Euler conventions: the 12 axis sequences intrinsic "
        "(upper case, 'XYZ' ... 'ZYZ'), then the same 12 extrinsic (lower case).");
  m.def("valid_convention_names", &gimbal::valid_convention_names,
        "valid_convention_names() -> str\n\nEvery string `seq` accepts, in one paragraph.");
  m.def("batch_target", &gb::active_target,
        "batch_target() -> str\n\nThe SIMD target the batch engine uses on this CPU "
        "('scalar', 'AVX2', 'AVX3', ...).");
  m.def(
      "_time_batch", &time_batch_py,
      "_time_batch(kind, array, repeats, seq='ZYX', scalar_first=False, fresh_output=False, "
      "clock='wall', checked=True, out=None) -> list[float]\n\n"
      "Private: seconds per call of the raw C++ batch function `kind` on `array` (C-contiguous "
      "float64/float32), timed in C++. The output is `out` (an array of the output's size and "
      "dtype) or a buffer allocated once, written by one untimed warm-up call first; or, with "
      "fresh_output=True, a new NumPy array allocated and freed inside each timed call, as a "
      "function returning a new array does. clock='cpu' times this thread's CPU time "
      "(CLOCK_THREAD_CPUTIME_ID), for machines shared with other jobs. checked=True runs the input "
      "checks the wrappers run in the engine by default (rotation_tolerance 1e-5 / 1e-4 for "
      "matrices, unit_tolerance 8 eps for quaternions).",
      py::arg("kind"), py::arg("array"), py::arg("repeats"), py::arg("seq") = "ZYX",
      py::arg("scalar_first") = false, py::arg("fresh_output") = false, py::arg("clock") = "wall",
      py::arg("checked") = true, py::arg("out") = py::none());
  bind_rotvec(m);
  bind_toolkit(m);
  bind_kinematics(m);
  bind_rotation(m);
}

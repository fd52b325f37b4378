#pragma once
// Argument handling shared by the module's binding files: NumPy arrays checked and made
// C-contiguous float64/float32, output arrays, chunking, and the ValueError messages that name
// the argument, the index and the problem. Validation of rotation inputs (the tolerance policy)
// is in rotation_input.hpp.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "gimbal/batch/batch.hpp"
#include "gimbal/core/convention.hpp"
#include "gimbal/core/scalar.hpp"
#include "output_cache.hpp"

namespace gimbal::python {

namespace py = pybind11;

// ---------------------------------------------------------------------------------------------
// Argument checking

enum class DType : std::uint8_t { f64, f32 };

/// A checked, C-contiguous float64 or float32 input array.
struct Input {
  py::array array;
  DType dtype = DType::f64;
  std::vector<py::ssize_t> batch_shape;  ///< the leading axes
  std::size_t count = 0;                 ///< number of rotations (product of batch_shape)
  std::size_t width = 0;                 ///< numbers per rotation: 3, 4 or 9
};

inline std::string shape_string(const std::vector<py::ssize_t>& shape) {
  std::ostringstream s;
  s << '(';
  for (std::size_t i = 0; i < shape.size(); ++i) s << (i ? ", " : "") << shape[i];
  if (shape.size() == 1) s << ',';
  s << ')';
  return s.str();
}

/// "(4, 1, 2)": the full index of flat element `flat` of a C-contiguous array of `shape`.
inline std::string index_string(std::size_t flat, const std::vector<py::ssize_t>& shape) {
  std::vector<py::ssize_t> idx(shape.size());
  for (std::size_t d = shape.size(); d-- > 0;) {
    const auto extent = static_cast<std::size_t>(shape[d]);
    idx[d] = static_cast<py::ssize_t>(flat % extent);
    flat /= extent;
  }
  return shape_string(idx);
}

/// Checks `obj` as an array of shape (..., core...) and returns it C-contiguous, float64 or
/// float32. `core` is {3}, {4} or {3, 3}. `expected` spells the shape for messages.
inline Input take_array(py::handle obj, const char* name, std::vector<py::ssize_t> core,
                        const char* expected) {
  py::array a = py::array::ensure(obj);
  if (!a) throw py::value_error(std::string(name) + ": cannot be read as a NumPy array");
  const char kind = a.dtype().kind();
  const auto itemsize = a.dtype().itemsize();
  Input in;
  bool to_f64 = false;
  if (kind == 'f' && itemsize == 8) {
    in.dtype = DType::f64;
  } else if (kind == 'f' && itemsize == 4) {
    in.dtype = DType::f32;
  } else if (kind == 'i' || kind == 'u') {
    in.dtype = DType::f64;  // as SciPy: integer input is converted to float64
    to_f64 = true;
  } else {
    throw py::value_error(std::string(name) + ": dtype " + py::str(a.dtype()).cast<std::string>() +
                          " is not supported; pass float64 or float32 (integer arrays are "
                          "converted to float64)");
  }
  std::vector<py::ssize_t> shape(a.shape(), a.shape() + a.ndim());
  const std::size_t nc = core.size();
  bool ok = shape.size() >= nc;
  for (std::size_t i = 0; ok && i < nc; ++i) ok = shape[shape.size() - nc + i] == core[i];
  if (!ok)
    throw py::value_error(std::string(name) + ": expected shape " + expected + ", got " +
                          shape_string(shape));
  in.batch_shape.assign(shape.begin(), shape.end() - static_cast<std::ptrdiff_t>(nc));
  in.count = 1;
  for (auto e : in.batch_shape) in.count *= static_cast<std::size_t>(e);
  in.width = 1;
  for (auto e : core) in.width *= static_cast<std::size_t>(e);
  // One contiguous copy when the input is strided, byte-swapped or integer; none otherwise.
  if (in.dtype == DType::f64 || to_f64)
    in.array = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
  else
    in.array = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(a);
  if (!in.array) throw py::error_already_set();
  return in;
}

inline Convention take_seq(const std::string& seq) {
  const auto c = Convention::parse(seq);
  if (!c)
    throw py::value_error("seq: unknown Euler convention '" + seq +
                          "'; valid: " + valid_convention_names());
  return *c;
}

inline std::vector<py::ssize_t> with_core(std::vector<py::ssize_t> batch,
                                          std::vector<py::ssize_t> core) {
  batch.insert(batch.end(), core.begin(), core.end());
  return batch;
}

inline const char* dtype_name(DType d) { return d == DType::f64 ? "float64" : "float32"; }

/// The output array: a new one (output_cache.hpp), or `out` after checking it as NumPy's out= is
/// checked (the exact shape and dtype, C-contiguous, writeable; ValueError naming expected vs got)
/// and that it shares no memory with any of the inputs `ins` (the arrays actually read).
template <class T>
py::array_t<T> make_output(const py::object& out, const std::vector<py::ssize_t>& shape,
                           const std::vector<const Input*>& ins) {
  if (out.is_none()) return output_cache::new_array<T>(shape);
  if (!py::isinstance<py::array>(out))
    throw py::value_error(std::string("out: must be a NumPy array, got ") +
                          py::str(py::type::of(out).attr("__name__")).cast<std::string>());
  auto a = py::reinterpret_borrow<py::array>(out);
  const DType want = std::is_same_v<T, double> ? DType::f64 : DType::f32;
  if (!py::isinstance<py::array_t<T>>(a) || a.dtype().kind() != 'f' ||
      a.dtype().itemsize() != static_cast<py::ssize_t>(sizeof(T)))
    throw py::value_error(std::string("out: dtype must be ") + dtype_name(want) + ", got " +
                          py::str(a.dtype()).cast<std::string>());
  const std::vector<py::ssize_t> got(a.shape(), a.shape() + a.ndim());
  if (got != shape)
    throw py::value_error("out: expected shape " + shape_string(shape) + ", got " +
                          shape_string(got));
  if (!(a.flags() & py::array::c_style))
    throw py::value_error("out: must be C-contiguous (got a non-contiguous array)");
  if (!a.writeable()) throw py::value_error("out: is read-only");
  const auto* o0 = static_cast<const char*>(a.data());
  const auto* o1 = o0 + a.nbytes();
  for (const Input* in : ins) {
    const auto* i0 = static_cast<const char*>(in->array.data());
    const auto* i1 = i0 + in->array.nbytes();
    if (a.nbytes() > 0 && in->array.nbytes() > 0 && o0 < i1 && i0 < o1)
      throw py::value_error("out: overlaps the input array (out= must be a separate array)");
  }
  return py::reinterpret_borrow<py::array_t<T>>(a);
}

template <class T>
py::array_t<T> make_output(const py::object& out, const std::vector<py::ssize_t>& shape,
                           const Input& in) {
  return make_output<T>(out, shape, std::vector<const Input*>{&in});
}

// ---------------------------------------------------------------------------------------------
// Chunked validation (runs without the GIL)

/// Elements per chunk: about 256 KiB of input, so a chunk is checked and converted while it
/// sits in L2.
template <class T>
std::size_t chunk_size(std::size_t width) {
  return std::max<std::size_t>(1, (std::size_t{256} << 10) / (width * sizeof(T)));
}

/// True when all `count` numbers are finite (branch-free, built for SSE2, AVX2 and AVX-512:
/// arrays.cpp).
bool all_finite(const double* p, std::size_t count);
bool all_finite(const float* p, std::size_t count);
/// True when every one of the n quaternions has | |q|^2 - 1 | <= tol (false for NaN and Inf).
bool all_unit(const double* q, std::size_t n, double tol);
bool all_unit(const float* q, std::size_t n, float tol);

enum class Problem : std::uint8_t {
  none,
  non_finite,       ///< a NaN or Inf number (always refused)
  zero_norm,        ///< the zero quaternion (always refused)
  not_positive,     ///< a matrix with det <= 0: a reflection or degenerate (always refused)
  beyond_tol,       ///< a matrix farther than tol from a rotation
  not_unit,         ///< a quaternion whose | |q| - 1 | exceeds tol
  overflow_matrix,  ///< finite entries so large that the conversion overflows
  out_of_range,     ///< other finite input whose result overflows
  bottom_row,       ///< a 4x4 pose whose bottom row is not 0 0 0 1 (component: its column)
  not_unit_dual,    ///< a dual quaternion whose parts are not orthogonal (value: q_r . q_d)
};

/// The first problem found, as the flat index of the rotation it is in.
struct Failure {
  Problem problem = Problem::none;
  std::size_t index = 0;      ///< rotation index (flat over the batch axes)
  std::size_t component = 0;  ///< for non_finite: which of the rotation's numbers
  double value = 0;           ///< non_finite: the value; not_positive: det; beyond_tol: max
                              ///< |M^T M - I|; not_unit: | |q| - 1 |
  double value2 = 0;          ///< beyond_tol: |det M - 1|
  double tol = 0;             ///< beyond_tol, not_unit: the tolerance applied
};

template <class T>
bool check_finite(const T* p, std::size_t first, std::size_t n, std::size_t width, Failure& f) {
  if (all_finite(p + first * width, n * width)) return true;
  for (std::size_t i = first * width; i < (first + n) * width; ++i)
    if (!std::isfinite(p[i])) {
      f = {Problem::non_finite, i / width, i % width, static_cast<double>(p[i]), 0, 0};
      return false;
    }
  return true;  // not reached
}

/// After a batch call on elements [first, first + n) that returned `nonfinite` (the number of
/// elements whose output holds a NaN or Inf, batch.hpp): true when that is 0, the usual case,
/// so a valid batch costs no scan of either array. Otherwise the input is searched for the
/// message: a NaN or Inf input is named by its index and value, and an element whose finite
/// input still gave non-finite output (entries so large that the arithmetic overflows) is
/// reported as not a rotation (matrices) or as out of range (other inputs).
template <class T>
bool check_batch_result(std::size_t nonfinite, const T* in, std::size_t in_width, const T* out,
                        std::size_t out_width, std::size_t first, std::size_t n, Failure& f) {
  if (nonfinite == 0) return true;
  if (!check_finite(in, first, n, in_width, f)) return false;
  for (std::size_t i = first; i < first + n; ++i)
    for (std::size_t k = 0; k < out_width; ++k)
      if (!std::isfinite(out[i * out_width + k])) {
        f = {in_width == 9 ? Problem::overflow_matrix : Problem::out_of_range, i, 0, 0, 0, 0};
        return false;
      }
  return true;  // not reached: the batch engine counted a non-finite output
}

/// Throws the ValueError for `f`: the argument `name`, the index in `in`'s batch shape, the
/// measured deviation and the remedies (docs/guarantees.md, "Input tolerance").
[[noreturn]] void raise(const Failure& f, const char* name, const Input& in);

inline batch::QuaternionOrder order(bool scalar_first) {
  return scalar_first ? batch::QuaternionOrder::wxyz : batch::QuaternionOrder::xyzw;
}

template <class T>
inline void scale_in_place(T* p, std::size_t count, T factor) {
  for (std::size_t i = 0; i < count; ++i) p[i] *= factor;
}

template <class T>
constexpr T kDegToRad = kPi<T> / T(180);  // the factor of deg_to_rad / np.deg2rad
template <class T>
constexpr T kRadToDeg = T(180) / kPi<T>;  // the factor of rad_to_deg / np.rad2deg

}  // namespace gimbal::python

// gimbal's Python module: NumPy arrays in, NumPy arrays out, through the batch engine.
//
// Every public function takes an array whose trailing axes are the rotation's own ((3,), (4,)
// or (3, 3)) and any number of leading batch axes. The flow is the same everywhere:
//   1. with the GIL held: dtype and shape checks (float64 and float32 pass through, integers
//      become float64, a non-C-contiguous array is copied once), output allocation;
//   2. GIL released: the batch is walked in cache-sized chunks handed to gimbal::batch. The
//      batch functions return how many elements got non-finite output (which every NaN/Inf
//      input does), so a valid chunk is validated by that count alone, with no scan; only a
//      bad chunk is searched, while it is in cache, for the message. Checks the engine cannot
//      do (is it a rotation, a unit quaternion to normalise) run on the chunk in cache;
//   3. with the GIL held again: a ValueError naming the argument, the problem and the index,
//      or the result.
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

#include "gimbal/batch/batch.hpp"
#include "gimbal/convert/rotation_check.hpp"
#include "gimbal/core/convention.hpp"
#include "gimbal/core/scalar.hpp"

namespace py = pybind11;

namespace gimbal::python {
namespace {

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

std::string shape_string(const std::vector<py::ssize_t>& shape) {
  std::ostringstream s;
  s << '(';
  for (std::size_t i = 0; i < shape.size(); ++i) s << (i ? ", " : "") << shape[i];
  if (shape.size() == 1) s << ',';
  s << ')';
  return s.str();
}

/// "(4, 1, 2)": the full index of flat element `flat` of a C-contiguous array of `shape`.
std::string index_string(std::size_t flat, const std::vector<py::ssize_t>& shape) {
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
Input take_array(py::handle obj, const char* name, std::vector<py::ssize_t> core,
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

Convention take_seq(const std::string& seq) {
  const auto c = Convention::parse(seq);
  if (!c)
    throw py::value_error("seq: unknown Euler convention '" + seq + "'; valid: " +
                          valid_convention_names());
  return *c;
}

std::vector<py::ssize_t> with_core(std::vector<py::ssize_t> batch, std::vector<py::ssize_t> core) {
  batch.insert(batch.end(), core.begin(), core.end());
  return batch;
}

const char* dtype_name(DType d) { return d == DType::f64 ? "float64" : "float32"; }

/// The output array: a new one, or `out` after checking dtype, shape, contiguity and overlap.
template <class T>
py::array_t<T> make_output(const py::object& out, const std::vector<py::ssize_t>& shape,
                           const Input& in) {
  if (out.is_none()) return py::array_t<T>(shape);
  if (!py::isinstance<py::array>(out)) throw py::value_error("out: must be a NumPy array");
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
  if (!(a.flags() & py::array::c_style)) throw py::value_error("out: must be C-contiguous");
  if (!a.writeable()) throw py::value_error("out: is read-only");
  const auto* o0 = static_cast<const char*>(a.data());
  const auto* o1 = o0 + a.nbytes();
  const auto* i0 = static_cast<const char*>(in.array.data());
  const auto* i1 = i0 + in.array.nbytes();
  if (a.nbytes() > 0 && in.array.nbytes() > 0 && o0 < i1 && i0 < o1)
    throw py::value_error("out: overlaps the input array");
  return py::reinterpret_borrow<py::array_t<T>>(a);
}

// ---------------------------------------------------------------------------------------------
// Chunked validation (runs without the GIL)

/// Elements per chunk: about 256 KiB of input, so a chunk is checked and converted while it
/// sits in L2.
template <class T>
std::size_t chunk_size(std::size_t width) {
  return std::max<std::size_t>(1, (std::size_t{256} << 10) / (width * sizeof(T)));
}

/// True when all `count` numbers are finite. Branch-free on the bit pattern: the exponent
/// field is all ones exactly for Inf and NaN, and then adding one exponent unit carries into
/// the sign bit; ORing those sums vectorises with plain integer SIMD.
template <class T>
inline __attribute__((always_inline)) bool all_finite_impl(const T* p, std::size_t count) {
  using U = std::conditional_t<sizeof(T) == 8, std::uint64_t, std::uint32_t>;
  constexpr U exponent = sizeof(T) == 8 ? U(0x7ff0000000000000ULL) : U(0x7f800000U);
  constexpr U exponent_lsb = sizeof(T) == 8 ? U(0x0010000000000000ULL) : U(0x00800000U);
  constexpr int sign_bit = sizeof(T) * 8 - 1;
  U acc = 0;
  for (std::size_t i = 0; i < count; ++i) {
    U bits;
    std::memcpy(&bits, p + i, sizeof(U));
    acc |= (bits & exponent) + exponent_lsb;
  }
  return (acc >> sign_bit) == 0;
}

// The check reads every input number once; with AVX2 it runs at about twice the SSE2 speed
// (measured 59 vs 30 GB/s in cache), so build it for the wider targets too and let the loader
// pick (GCC function multiversioning, resolved once through an ifunc).
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(__SANITIZE_ADDRESS__)
#define GIMBAL_PY_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define GIMBAL_PY_CLONES
#endif

GIMBAL_PY_CLONES bool all_finite(const double* p, std::size_t count) {
  return all_finite_impl(p, count);
}
GIMBAL_PY_CLONES bool all_finite(const float* p, std::size_t count) {
  return all_finite_impl(p, count);
}

/// True when every one of the n quaternions has | |q|^2 - 1 | <= tol (false for NaN and Inf).
/// Branch-free, so it vectorises; cloned for the wider targets like all_finite.
template <class T>
inline __attribute__((always_inline)) bool all_unit_impl(const T* q, std::size_t n, T tol) {
  // Counted as an integer from two comparisons (false for NaN): this form vectorises best
  // (measured 0.35 ms per 10^6 quaternions with AVX-512, against 0.5 for a |d| <= tol test).
  std::int64_t bad = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const T n2 = q[4 * i] * q[4 * i] + q[4 * i + 1] * q[4 * i + 1] + q[4 * i + 2] * q[4 * i + 2] +
                 q[4 * i + 3] * q[4 * i + 3];
    const T d = n2 - T(1);
    bad += ((d <= tol) & (d >= -tol)) ? 0 : 1;
  }
  return bad == 0;
}

GIMBAL_PY_CLONES bool all_unit(const double* q, std::size_t n, double tol) {
  return all_unit_impl(q, n, tol);
}
GIMBAL_PY_CLONES bool all_unit(const float* q, std::size_t n, float tol) {
  return all_unit_impl(q, n, tol);
}

enum class Problem : std::uint8_t { none, non_finite, zero_norm, not_rotation, out_of_range };

/// The first problem found, as the flat index of the rotation it is in.
struct Failure {
  Problem problem = Problem::none;
  std::size_t index = 0;       ///< rotation index (flat over the batch axes)
  std::size_t component = 0;   ///< for non_finite: which of the rotation's numbers
  double value = 0;            ///< for non_finite: the value
  std::string detail;          ///< for not_rotation: RotationCheck::reason()
};

template <class T>
bool check_finite(const T* p, std::size_t first, std::size_t n, std::size_t width, Failure& f) {
  if (all_finite(p + first * width, n * width)) return true;
  for (std::size_t i = first * width; i < (first + n) * width; ++i)
    if (!std::isfinite(p[i])) {
      f = {Problem::non_finite, i / width, i % width, static_cast<double>(p[i]), {}};
      return false;
    }
  return true;  // not reached
}

/// |q|^2 of a quaternion rounded from a unit one is 1 within a few ulp; 8 eps leaves room.
template <class T>
constexpr T kQuatUnitTolerance = 8 * std::numeric_limits<T>::epsilon();

/// Quaternions: finite, non-zero. Returns the chunk pointer to use: `p` itself when every
/// quaternion is unit to rounding (the usual case: no copy), else `scratch` holding the chunk
/// with the non-unit quaternions normalised (SciPy normalises too) and the unit ones copied
/// unchanged, so that an element's result never depends on its neighbours.
template <class T>
const T* check_quats(const T* p, std::size_t first, std::size_t n, std::vector<T>& scratch,
                     Failure& f) {
  const T* q = p + 4 * first;
  // A NaN or Inf component fails this test too, so in the usual case (all unit) this one pass
  // over the chunk is the whole check; only otherwise is it scanned for non-finite values.
  if (all_unit(q, n, kQuatUnitTolerance<T>)) return q;
  if (!check_finite(p, first, n, 4, f)) return nullptr;
  for (std::size_t i = 0; i < n; ++i) {
    if (all_unit(q + 4 * i, 1, kQuatUnitTolerance<T>)) {
      std::copy(q + 4 * i, q + 4 * i + 4, scratch.begin() + static_cast<std::ptrdiff_t>(4 * i));
      continue;
    }
    // hypot-style scaling keeps tiny and huge quaternions from under/overflowing.
    const T m = std::max({std::abs(q[4 * i]), std::abs(q[4 * i + 1]), std::abs(q[4 * i + 2]),
                          std::abs(q[4 * i + 3])});
    if (!(m > 0)) {
      f = {Problem::zero_norm, first + i, 0, 0, {}};
      return nullptr;
    }
    T s[4];
    for (int k = 0; k < 4; ++k) s[k] = q[4 * i + k] / m;
    const T norm = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2] + s[3] * s[3]);
    for (int k = 0; k < 4; ++k) scratch[4 * i + k] = s[k] / norm;
  }
  return scratch.data();
}

template <class T>
bool check_rotations(const T* p, std::size_t first, std::size_t n, Failure& f) {
  for (std::size_t i = first; i < first + n; ++i) {
    const auto c = is_rotation(Mat3<T>::from_row_major(p + 9 * i));
    if (!c) {
      f = {Problem::not_rotation, i, 0, 0, c.reason()};
      return false;
    }
  }
  return true;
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
        if (in_width == 9)
          f = {Problem::not_rotation, i, 0, 0, "its entries are far too large to be a rotation"};
        else
          f = {Problem::out_of_range, i, 0, 0, {}};
        return false;
      }
  return true;  // not reached: the batch engine counted a non-finite output
}

[[noreturn]] void raise(const Failure& f, const char* name, const Input& in) {
  std::ostringstream s;
  s.precision(17);
  const std::string where = in.batch_shape.empty() ? std::string()
                                                   : " at index " + index_string(f.index, in.batch_shape);
  switch (f.problem) {
    case Problem::non_finite: {
      std::vector<py::ssize_t> full = in.batch_shape;
      if (in.width == 9) {
        full.push_back(3);
        full.push_back(3);
      } else {
        full.push_back(static_cast<py::ssize_t>(in.width));
      }
      s << name << ": non-finite value " << f.value << " at index "
        << index_string(f.index * in.width + f.component, full);
      break;
    }
    case Problem::zero_norm: s << name << ": zero quaternion (no rotation)" << where; break;
    case Problem::out_of_range:
      s << name << ": values too large to convert" << where << " (the result overflows)";
      break;
    case Problem::not_rotation:
      s << name << ": not a rotation matrix" << where << ": " << f.detail
        << " (check with gimbal.is_rotation, project with gimbal.nearest_rotation)";
      break;
    case Problem::none: s << name << ": internal error"; break;
  }
  throw py::value_error(s.str());
}

batch::QuatOrder order(bool scalar_first) {
  return scalar_first ? batch::QuatOrder::wxyz : batch::QuatOrder::xyzw;
}

template <class T>
void scale_in_place(T* p, std::size_t count, T factor) {
  for (std::size_t i = 0; i < count; ++i) p[i] *= factor;
}

template <class T>
constexpr T kDegToRad = kPi<T> / T(180);  // the factor of deg_to_rad / np.deg2rad
template <class T>
constexpr T kRadToDeg = T(180) / kPi<T>;  // the factor of rad_to_deg / np.rad2deg

// ---------------------------------------------------------------------------------------------
// Euler angles -> matrix / quaternion

enum class EulerTarget : std::uint8_t { matrix, quat };

template <class T>
py::array euler_to_impl(const Input& in, const Convention& conv, bool degrees, EulerTarget target,
                        batch::QuatOrder qo, const py::object& out_obj) {
  auto out = make_output<T>(out_obj,
                            with_core(in.batch_shape, target == EulerTarget::matrix
                                                          ? std::vector<py::ssize_t>{3, 3}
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
                                  : batch::euler_to_quat(a, m, conv, qo, dst + 4 * s);
      if (!check_batch_result(bad, src, 3, dst, target == EulerTarget::matrix ? 9 : 4, s, m, f))
        break;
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
             ? euler_to_impl<double>(in, conv, degrees, EulerTarget::matrix, {}, out)
             : euler_to_impl<float>(in, conv, degrees, EulerTarget::matrix, {}, out);
}

py::array euler_to_quat_py(const py::object& angles, const std::string& seq, bool degrees,
                           bool scalar_first, const py::object& out) {
  const Convention conv = take_seq(seq);
  const Input in = take_array(angles, "angles", {3}, "(3,) or (..., 3)");
  return in.dtype == DType::f64
             ? euler_to_impl<double>(in, conv, degrees, EulerTarget::quat, order(scalar_first), out)
             : euler_to_impl<float>(in, conv, degrees, EulerTarget::quat, order(scalar_first), out);
}

// ---------------------------------------------------------------------------------------------
// Matrix / quaternion -> Euler angles

struct EulerKeywords {
  bool degrees = false;
  bool alternate = false;
  bool continuous = false;
  std::optional<std::array<double, 3>> previous;  ///< radians
  LockSplit split = LockSplit::third_zero;
  std::optional<double> lock_tolerance;  // unset: the library default
  bool return_lock = false;
  bool check_rotation = false;
};

EulerKeywords take_euler_keywords(bool degrees, bool alternate, bool continuous,
                                  const py::object& previous, const std::string& lock_split,
                                  const py::object& lock_tolerance, bool return_lock,
                                  bool check_rotation) {
  EulerKeywords k;
  k.degrees = degrees;
  k.alternate = alternate;
  k.continuous = continuous;
  k.return_lock = return_lock;
  k.check_rotation = check_rotation;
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

enum class EulerSource : std::uint8_t { matrix, quat };

template <class T>
py::object to_euler_impl(const Input& in, const Convention& conv, EulerSource source,
                         batch::QuatOrder qo, const EulerKeywords& k, const py::object& out_obj) {
  auto out = make_output<T>(out_obj, with_core(in.batch_shape, {3}), in);
  py::array_t<bool> lock;
  if (k.return_lock) lock = py::array_t<bool>(in.batch_shape);
  const T* src = static_cast<const T*>(in.array.data());
  T* dst = out.mutable_data();
  // NumPy's bool is one byte holding 0 or 1: the batch engine's flag layout.
  static_assert(sizeof(bool) == sizeof(std::uint8_t));
  auto* flags = k.return_lock ? reinterpret_cast<std::uint8_t*>(lock.mutable_data()) : nullptr;
  const std::size_t n = in.count, w = in.width, chunk = chunk_size<T>(w);
  std::vector<T> scratch(source == EulerSource::quat ? 4 * std::min(chunk, n) : 0);
  Failure f;
  {
    py::gil_scoped_release release;
    batch::EulerBatchOptions o;
    o.split = k.split;
    o.lock_tolerance = k.lock_tolerance;
    o.alternate = k.alternate;
    o.continuous = k.continuous;
    double prev[3] = {0, 0, 0};
    if (k.previous) {
      std::copy(k.previous->begin(), k.previous->end(), prev);
      o.previous = prev;
    }
    for (std::size_t s = 0; s < n; s += chunk) {
      const std::size_t m = std::min(chunk, n - s);
      T* a = dst + 3 * s;
      o.lock_flags = flags ? flags + s : nullptr;
      if (source == EulerSource::matrix) {
        if (k.check_rotation && (!check_finite(src, s, m, 9, f) || !check_rotations(src, s, m, f))) break;
        const std::size_t bad = batch::matrix_to_euler(src + 9 * s, m, conv, a, o);
        if (!check_batch_result(bad, src, 9, dst, 3, s, m, f)) break;
      } else {
        // Fast path: the batch engine marks non-finite and non-unit elements NaN
        // (unit_tolerance) and counts them, so a count of 0 validates the chunk. Otherwise the
        // chunk goes down the checked path: exact messages for non-finite and zero
        // quaternions, and normalisation of non-unit ones into `scratch` (as SciPy).
        o.unit_tolerance = static_cast<double>(kQuatUnitTolerance<T>);
        const std::size_t bad = batch::quat_to_euler(src + 4 * s, m, qo, conv, a, o);
        o.unit_tolerance.reset();
        if (bad != 0) {
          const T* q = check_quats(src, s, m, scratch, f);
          if (!q) break;
          // Finite unit quaternions now: every element converts, the count is 0.
          static_cast<void>(batch::quat_to_euler(q, m, qo, conv, a, o));
        }
      }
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
  if (in.batch_shape.empty()) return py::make_tuple(out, py::bool_(lock.data()[0]));
  return py::make_tuple(out, lock);
}

py::object matrix_to_euler_py(const py::object& R, const std::string& seq, bool degrees,
                              bool alternate, bool continuous, const py::object& previous,
                              const std::string& lock_split, const py::object& lock_tolerance,
                              bool return_lock, bool check_rotation, const py::object& out) {
  const Convention conv = take_seq(seq);
  const EulerKeywords k = take_euler_keywords(degrees, alternate, continuous, previous, lock_split,
                                              lock_tolerance, return_lock, check_rotation);
  const Input in = take_array(R, "R", {3, 3}, "(3, 3) or (..., 3, 3)");
  return in.dtype == DType::f64
             ? to_euler_impl<double>(in, conv, EulerSource::matrix, {}, k, out)
             : to_euler_impl<float>(in, conv, EulerSource::matrix, {}, k, out);
}

py::object quat_to_euler_py(const py::object& q, const std::string& seq, bool degrees,
                            bool scalar_first, bool alternate, bool continuous,
                            const py::object& previous, const std::string& lock_split,
                            const py::object& lock_tolerance, bool return_lock,
                            const py::object& out) {
  const Convention conv = take_seq(seq);
  const EulerKeywords k = take_euler_keywords(degrees, alternate, continuous, previous, lock_split,
                                              lock_tolerance, return_lock, false);
  const Input in = take_array(q, "q", {4}, "(4,) or (..., 4)");
  return in.dtype == DType::f64
             ? to_euler_impl<double>(in, conv, EulerSource::quat, order(scalar_first), k, out)
             : to_euler_impl<float>(in, conv, EulerSource::quat, order(scalar_first), k, out);
}

// ---------------------------------------------------------------------------------------------
// Matrix <-> quaternion

template <class T>
py::array matrix_to_quat_impl(const Input& in, batch::QuatOrder qo, bool check_rotation,
                              const py::object& out_obj) {
  auto out = make_output<T>(out_obj, with_core(in.batch_shape, {4}), in);
  const T* src = static_cast<const T*>(in.array.data());
  T* dst = out.mutable_data();
  const std::size_t n = in.count, chunk = chunk_size<T>(9);
  Failure f;
  {
    py::gil_scoped_release release;
    for (std::size_t s = 0; s < n; s += chunk) {
      const std::size_t m = std::min(chunk, n - s);
      if (check_rotation && (!check_finite(src, s, m, 9, f) || !check_rotations(src, s, m, f))) break;
      const std::size_t bad = batch::matrix_to_quat(src + 9 * s, m, qo, dst + 4 * s);
      if (!check_batch_result(bad, src, 9, dst, 4, s, m, f)) break;
    }
  }
  if (f.problem != Problem::none) raise(f, "R", in);
  return std::move(out);
}

template <class T>
py::array quat_to_matrix_impl(const Input& in, batch::QuatOrder qo, const py::object& out_obj) {
  auto out = make_output<T>(out_obj, with_core(in.batch_shape, {3, 3}), in);
  const T* src = static_cast<const T*>(in.array.data());
  T* dst = out.mutable_data();
  const std::size_t n = in.count, chunk = chunk_size<T>(4);
  std::vector<T> scratch(4 * std::min(chunk, n));
  Failure f;
  {
    py::gil_scoped_release release;
    for (std::size_t s = 0; s < n; s += chunk) {
      const std::size_t m = std::min(chunk, n - s);
      // As quat_to_euler: the engine marks and counts non-finite and non-unit elements, so a
      // count of 0 validates the chunk; otherwise the checked path (exact messages, or
      // normalisation into `scratch`) and the call again.
      batch::BatchOptions unit;
      unit.unit_tolerance = static_cast<double>(kQuatUnitTolerance<T>);
      const std::size_t bad = batch::quat_to_matrix(src + 4 * s, m, qo, dst + 9 * s, unit);
      if (bad != 0) {
        const T* q = check_quats(src, s, m, scratch, f);
        if (!q) break;
        // Finite unit quaternions now: every element converts, the count is 0.
        static_cast<void>(batch::quat_to_matrix(q, m, qo, dst + 9 * s));
      }
    }
  }
  if (f.problem != Problem::none) raise(f, "q", in);
  return std::move(out);
}

py::array matrix_to_quat_py(const py::object& R, bool scalar_first, bool check_rotation,
                            const py::object& out) {
  const Input in = take_array(R, "R", {3, 3}, "(3, 3) or (..., 3, 3)");
  return in.dtype == DType::f64
             ? matrix_to_quat_impl<double>(in, order(scalar_first), check_rotation, out)
             : matrix_to_quat_impl<float>(in, order(scalar_first), check_rotation, out);
}

py::array quat_to_matrix_py(const py::object& q, bool scalar_first, const py::object& out) {
  const Input in = take_array(q, "q", {4}, "(4,) or (..., 4)");
  return in.dtype == DType::f64 ? quat_to_matrix_impl<double>(in, order(scalar_first), out)
                                : quat_to_matrix_impl<float>(in, order(scalar_first), out);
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
  return in.dtype == DType::f64 ? is_rotation_impl<double>(in, tol) : is_rotation_impl<float>(in, tol);
}

template <class T>
py::array nearest_rotation_impl(const Input& in) {
  py::array_t<T> out(with_core(in.batch_shape, {3, 3}));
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
  return in.dtype == DType::f64 ? nearest_rotation_impl<double>(in) : nearest_rotation_impl<float>(in);
}

// ---------------------------------------------------------------------------------------------
// Raw batch timing, for bench_vs_scipy.py's wrapper-overhead figure.

template <class T>
std::vector<double> time_batch_impl(const std::string& kind, const Input& in, int repeats,
                                    const Convention& conv, batch::QuatOrder qo, bool fresh,
                                    bool cpu_clock, const py::object& out_obj) {
  const std::size_t n = in.count;
  const T* src = static_cast<const T*>(in.array.data());
  std::size_t ow = 0;
  std::function<void(T*)> call;
  if (kind == "matrix_to_euler" && in.width == 9) {
    ow = 3;
    call = [&](T* o) { static_cast<void>(batch::matrix_to_euler(src, n, conv, o)); };
  } else if (kind == "quat_to_euler" && in.width == 4) {
    ow = 3;
    call = [&](T* o) { static_cast<void>(batch::quat_to_euler(src, n, qo, conv, o)); };
  } else if (kind == "euler_to_matrix" && in.width == 3) {
    ow = 9;
    call = [&](T* o) { static_cast<void>(batch::euler_to_matrix(src, n, conv, o)); };
  } else if (kind == "euler_to_quat" && in.width == 3) {
    ow = 4;
    call = [&](T* o) { static_cast<void>(batch::euler_to_quat(src, n, conv, qo, o)); };
  } else if (kind == "matrix_to_quat" && in.width == 9) {
    ow = 4;
    call = [&](T* o) { static_cast<void>(batch::matrix_to_quat(src, n, qo, o)); };
  } else if (kind == "quat_to_matrix" && in.width == 4) {
    ow = 9;
    call = [&](T* o) { static_cast<void>(batch::quat_to_matrix(src, n, qo, o)); };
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
      throw py::value_error("out: must be a writeable C-contiguous array of the output's size "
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
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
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
                                  const std::string& clock, const py::object& out) {
  const Convention conv = take_seq(seq);
  py::array a = py::array::ensure(array);
  if (!a) throw py::value_error("array: cannot be read as a NumPy array");
  const bool matrix = a.ndim() >= 2 && a.shape(a.ndim() - 1) == 3 && a.shape(a.ndim() - 2) == 3 &&
                      (kind == "matrix_to_euler" || kind == "matrix_to_quat");
  const Input in = matrix ? take_array(a, "array", {3, 3}, "(..., 3, 3)")
                          : take_array(a, "array", {a.ndim() ? a.shape(a.ndim() - 1) : 0}, "(..., k)");
  if (repeats < 1) throw py::value_error("repeats: must be >= 1");
  if (clock != "wall" && clock != "cpu") throw py::value_error("clock: must be 'wall' or 'cpu'");
  const bool cpu = clock == "cpu";
  return in.dtype == DType::f64
             ? time_batch_impl<double>(kind, in, repeats, conv, order(scalar_first), fresh_output,
                                       cpu, out)
             : time_batch_impl<float>(kind, in, repeats, conv, order(scalar_first), fresh_output,
                                      cpu, out);
}

std::vector<std::string> convention_names() {
  std::vector<std::string> out;
  for (const auto& c : all_conventions()) out.push_back(c.name());
  return out;
}

}  // namespace
}  // namespace gimbal::python

#include "docstrings.inc"

PYBIND11_MODULE(_gimbal, m) {
  using namespace gimbal::python;
  namespace gb = gimbal::batch;
  py::options options;
  options.disable_function_signatures();  // each docstring starts with its own signature line
  m.doc() = kModuleDoc;
  m.attr("__version__") = GIMBAL_VERSION;
  m.def("euler_to_matrix", &euler_to_matrix_py, kEulerToMatrixDoc, py::arg("angles"),
        py::arg("seq"), py::arg("degrees") = false, py::kw_only(), py::arg("out") = py::none());
  m.def("euler_to_quat", &euler_to_quat_py, kEulerToQuatDoc, py::arg("angles"), py::arg("seq"),
        py::arg("degrees") = false, py::arg("scalar_first") = true, py::kw_only(),
        py::arg("out") = py::none());
  m.def("matrix_to_euler", &matrix_to_euler_py, kMatrixToEulerDoc, py::arg("R"), py::arg("seq"),
        py::arg("degrees") = false, py::kw_only(), py::arg("alternate") = false,
        py::arg("continuous") = false, py::arg("previous") = py::none(),
        py::arg("lock_split") = "third", py::arg("lock_tolerance") = py::none(),
        py::arg("return_lock") = false, py::arg("check_rotation") = false,
        py::arg("out") = py::none());
  m.def("quat_to_euler", &quat_to_euler_py, kQuatToEulerDoc, py::arg("q"), py::arg("seq"),
        py::arg("degrees") = false, py::arg("scalar_first") = true, py::kw_only(),
        py::arg("alternate") = false, py::arg("continuous") = false,
        py::arg("previous") = py::none(), py::arg("lock_split") = "third",
        py::arg("lock_tolerance") = py::none(), py::arg("return_lock") = false,
        py::arg("out") = py::none());
  m.def("matrix_to_quat", &matrix_to_quat_py, kMatrixToQuatDoc, py::arg("R"),
        py::arg("scalar_first") = true, py::kw_only(), py::arg("check_rotation") = false,
        py::arg("out") = py::none());
  m.def("quat_to_matrix", &quat_to_matrix_py, kQuatToMatrixDoc, py::arg("q"),
        py::arg("scalar_first") = true, py::kw_only(), py::arg("out") = py::none());
  m.def("is_rotation", &is_rotation_py, kIsRotationDoc, py::arg("R"), py::arg("tol") = py::none());
  m.def("nearest_rotation", &nearest_rotation_py, kNearestRotationDoc, py::arg("R"));
  m.def("conventions", &convention_names,
        "conventions() -> list[str]\n\nThe 24 Euler conventions: the 12 axis sequences intrinsic "
        "(upper case, 'XYZ' ... 'ZYZ'), then the same 12 extrinsic (lower case).");
  m.def("valid_convention_names", &gimbal::valid_convention_names,
        "valid_convention_names() -> str\n\nEvery string `seq` accepts, in one paragraph.");
  m.def("batch_target", &gb::active_target,
        "batch_target() -> str\n\nThe SIMD target the batch engine uses on this CPU "
        "('scalar', 'AVX2', 'AVX3', ...).");
  m.def("_time_batch", &time_batch_py,
        "_time_batch(kind, array, repeats, seq='ZYX', scalar_first=True, fresh_output=False, "
        "clock='wall', out=None) -> list[float]\n\n"
        "Private: seconds per call of the raw C++ batch function `kind` on `array` (C-contiguous "
        "float64/float32), timed in C++. The output is `out` (an array of the output's size and "
        "dtype) or a buffer allocated once, written by one untimed warm-up call first; or, with "
        "fresh_output=True, a new NumPy array allocated and freed inside each timed call, as a "
        "function returning a new array does. clock='cpu' times this thread's CPU time "
        "(CLOCK_THREAD_CPUTIME_ID), for machines shared with other jobs.",
        py::arg("kind"), py::arg("array"), py::arg("repeats"), py::arg("seq") = "ZYX",
        py::arg("scalar_first") = true, py::arg("fresh_output") = false,
        py::arg("clock") = "wall", py::arg("out") = py::none());
}

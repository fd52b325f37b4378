// gimbal's orientation-series functions for Python: align_vectors, RotationSpline,
// slerp_series, angular_velocity (docs/series.md). NumPy arrays in and out, double precision
// (float32 and integer input is converted to float64); the C++ in gimbal/ops/ does the work
// with the GIL released, and every SeriesStatus becomes a ValueError naming the argument and
// the index.
//
// Rotations are accepted as (N, 3, 3) matrices or (N, 4) quaternions, x y z w by default
// (scalar_first=False, SciPy's default). Tolerance policy (the module's): a matrix is accepted
// when is_rotation(M, tol) holds, a quaternion when | |q| - 1 | <= tol (then normalised);
// tol defaults to 1e-5 (kInputTolerance); beyond it, a ValueError with the index and the
// measured deviation.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cmath>
#include <cstring>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "gimbal/convert/quaternion_matrix.hpp"
#include "gimbal/convert/rotation_check.hpp"
#include "gimbal/ops/align_vectors.hpp"
#include "gimbal/ops/angular_velocity.hpp"
#include "gimbal/ops/rotation_spline.hpp"

namespace py = pybind11;

namespace gimbal::python {
namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

[[noreturn]] void fail(const std::string& message) { throw py::value_error(message); }

std::string num(double v) {
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}

Array as_array(const py::handle& obj, const char* name) {
  Array arr = Array::ensure(obj);
  if (!arr) {
    PyErr_Clear();
    fail(std::string(name) + ": expected an array of numbers");
  }
  return arr;
}

/// A 1-D array of float64 numbers, held (no copy when the input already is one); a scalar
/// gives one number and `scalar` says so.
struct Times {
  Array array;
  const double* data = nullptr;
  std::size_t size = 0;
  bool scalar = false;
};

Times take_times(const py::handle& obj, const char* name) {
  Times t;
  t.array = as_array(obj, name);
  if (t.array.ndim() > 1)
    fail(std::string(name) + ": expected a 1-D array, got " + std::to_string(t.array.ndim()) +
         " dimensions");
  t.scalar = t.array.ndim() == 0;
  t.data = t.array.data();
  t.size = static_cast<std::size_t>(t.array.size());
  return t;
}

/// Unit quaternions (w, x, y, z order inside) from (N, 4) quaternions or (N, 3, 3) matrices.
struct Rotations {
  std::vector<Quatd> q;
  bool matrices = false;
  bool scalar_first = false;
};

Rotations take_rotations(const py::handle& obj, const char* name, bool scalar_first,
                         const py::object& tol_obj) {
  const double tol = tol_obj.is_none() ? kInputTolerance<double> : tol_obj.cast<double>();
  if (!(tol >= 0)) fail("tol: must be a number >= 0");
  const Array a = as_array(obj, name);
  Rotations r;
  r.scalar_first = scalar_first;
  const auto* d = a.data();
  if (a.ndim() == 3 && a.shape(1) == 3 && a.shape(2) == 3) {
    r.matrices = true;
    const auto n = static_cast<std::size_t>(a.shape(0));
    r.q.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      Mat3d M;
      std::memcpy(M.m.data(), d + 9 * i, sizeof(M.m));
      const auto check = is_rotation(M, tol);
      if (!check)
        fail(std::string(name) + "[" + std::to_string(i) + "]: " + check.reason() +
             " (max |M^T M - I| = " + num(check.orthogonality_error) +
             ", det = " + num(check.determinant) + ", tol = " + num(tol) +
             "); pass gimbal.nearest_rotation(M) to repair a drifted matrix, or a larger tol=");
      r.q[i] = to_quaternion(M);
    }
  } else if (a.ndim() == 2 && a.shape(1) == 4) {
    const auto n = static_cast<std::size_t>(a.shape(0));
    r.q.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double* c = d + 4 * i;
      const Quatd q = scalar_first ? Quatd::from_wxyz(c[0], c[1], c[2], c[3])
                                   : Quatd::from_xyzw(c[0], c[1], c[2], c[3]);
      // A quaternion within tol of unit length has no overflow or underflow in |q|^2.
      const double norm = std::sqrt(q.squared_norm());
      if (!(std::abs(norm - 1) <= tol)) {
        if (!std::isfinite(c[0] + c[1] + c[2] + c[3]))
          fail(std::string(name) + "[" + std::to_string(i) +
               "]: quaternion has a NaN or infinite component");
        fail(std::string(name) + "[" + std::to_string(i) +
             "]: not a unit quaternion (| |q| - 1 | = " + num(std::abs(norm - 1)) +
             ", tol = " + num(tol) + "); normalise it first or pass a larger tol=");
      }
      const double inv = 1 / norm;
      r.q[i] = Quatd::from_wxyz(inv * q.w(), inv * q.x(), inv * q.y(), inv * q.z());
    }
  } else {
    std::string shape = "(";
    for (py::ssize_t k = 0; k < a.ndim(); ++k)
      shape += (k ? ", " : "") + std::to_string(a.shape(k));
    fail(std::string(name) + ": expected (N, 4) quaternions or (N, 3, 3) matrices, got shape " +
         shape + ")");
  }
  return r;
}

/// The rotations of a long series read straight from the NumPy array, one per call in
/// increasing order, checked and normalised on the way (the same policy as take_rotations,
/// in the same pass as the estimate). A bad rotation is recorded (first one only) and the
/// identity returned in its place; the caller raises after the pass.
struct RotationSource {
  const double* data = nullptr;
  std::size_t count = 0;
  bool matrices = false, scalar_first = false;
  double tol = 0;
  mutable std::size_t bad = static_cast<std::size_t>(-1);
  mutable std::string problem;

  GIMBAL_SERIES_INLINE Quatd operator()(std::size_t i) const {
    if (matrices) {
      Mat3d M;
      std::memcpy(M.m.data(), data + 9 * i, sizeof(M.m));
      const auto check = is_rotation(M, tol);
      if (!check)
        return record(
            i,
            std::string(check.reason()) + " (max |M^T M - I| = " + num(check.orthogonality_error) +
                ", det = " + num(check.determinant) + ", tol = " + num(tol) +
                "); pass gimbal.nearest_rotation(M) to repair a drifted matrix, or a larger tol=");
      return to_quaternion(M);
    }
    const double* c = data + 4 * i;
    const Quatd q = scalar_first ? Quatd::from_wxyz(c[0], c[1], c[2], c[3])
                                 : Quatd::from_xyzw(c[0], c[1], c[2], c[3]);
    const double norm = std::sqrt(q.squared_norm());
    if (!(std::abs(norm - 1) <= tol)) {
      if (!std::isfinite(c[0] + c[1] + c[2] + c[3]))
        return record(i, "quaternion has a NaN or infinite component");
      return record(i, "not a unit quaternion (| |q| - 1 | = " + num(std::abs(norm - 1)) +
                           ", tol = " + num(tol) + "); normalise it first or pass a larger tol=");
    }
    const double inv = 1 / norm;
    return Quatd::from_wxyz(inv * q.w(), inv * q.x(), inv * q.y(), inv * q.z());
  }

  /// Rotations first .. first + count - 1 as four arrays (angular_velocity_blocks' loader):
  /// the same checks and normalisation as operator(), without the message; false when one of
  /// them fails (the caller then reruns the per-sample pass, which records it).
  GIMBAL_SERIES_INLINE bool load(std::size_t first, std::size_t size, double* w, double* x,
                                 double* y, double* z) const {
    if (matrices) {
      bool ok = true;
      for (std::size_t j = 0; j < size; ++j) {
        Mat3d M;
        std::memcpy(M.m.data(), data + 9 * (first + j), sizeof(M.m));
        ok &= static_cast<bool>(is_rotation(M, tol));
        const Quatd q = to_quaternion(M);
        w[j] = q.w();
        x[j] = q.x();
        y[j] = q.y();
        z[j] = q.z();
      }
      return ok;
    }
    // One loop per component order, each a branch-free loop over the block (vectorised:
    // the four strided reads, |q|, the tolerance test, the normalisation).
    const double* c = data + 4 * first;
    int refused = 0;
    const auto run = [&](auto ow, auto ov) {  // std::integral_constant: offsets known
      for (std::size_t j = 0; j < size; ++j) {
        const double* p = c + 4 * j;
        const double qw = p[ow], qx = p[ov], qy = p[ov + 1], qz = p[ov + 2];
        const double norm = std::sqrt(qw * qw + qx * qx + qy * qy + qz * qz);
        refused |= !(std::abs(norm - 1) <= tol);
        const double inv = 1 / norm;
        w[j] = inv * qw;
        x[j] = inv * qx;
        y[j] = inv * qy;
        z[j] = inv * qz;
      }
    };
    if (scalar_first)
      run(std::integral_constant<std::size_t, 0>{}, std::integral_constant<std::size_t, 1>{});
    else
      run(std::integral_constant<std::size_t, 3>{}, std::integral_constant<std::size_t, 0>{});
    return refused == 0;
  }

 private:
  __attribute__((noinline, cold)) Quatd record(std::size_t i, std::string what) const {
    if (bad == static_cast<std::size_t>(-1)) {
      bad = i;
      problem = std::move(what);
    }
    return Quatd::identity();
  }
};

/// Checks the shape of a rotation array and sets up its streaming source.
RotationSource rotation_source(const Array& a, const char* name, bool scalar_first,
                               const py::object& tol_obj) {
  RotationSource src;
  src.tol = tol_obj.is_none() ? kInputTolerance<double> : tol_obj.cast<double>();
  if (!(src.tol >= 0)) fail("tol: must be a number >= 0");
  src.scalar_first = scalar_first;
  src.data = a.data();
  if (a.ndim() == 3 && a.shape(1) == 3 && a.shape(2) == 3) {
    src.matrices = true;
  } else if (!(a.ndim() == 2 && a.shape(1) == 4)) {
    std::string shape = "(";
    for (py::ssize_t k = 0; k < a.ndim(); ++k)
      shape += (k ? ", " : "") + std::to_string(a.shape(k));
    fail(std::string(name) + ": expected (N, 4) quaternions or (N, 3, 3) matrices, got shape " +
         shape + ")");
  }
  src.count = static_cast<std::size_t>(a.shape(0));
  return src;
}

/// A new array for m rotations in the input's representation, (m, 4) or (m, 3, 3) (without
/// the leading axis for a scalar time), and the writer for it.
struct RotationOut {
  Array array;
  double* data;
  bool matrices, scalar_first;

  RotationOut(std::size_t m, const Rotations& like, bool scalar)
      : array(like.matrices ? (scalar ? std::vector<py::ssize_t>{3, 3}
                                      : std::vector<py::ssize_t>{static_cast<py::ssize_t>(m), 3, 3})
                            : (scalar ? std::vector<py::ssize_t>{4}
                                      : std::vector<py::ssize_t>{static_cast<py::ssize_t>(m), 4})),
        data(array.mutable_data()),
        matrices(like.matrices),
        scalar_first(like.scalar_first) {}

  void operator()(std::size_t i, const Quatd& q) const noexcept {
    if (matrices) {
      const Mat3d M = to_matrix(q);
      std::memcpy(data + 9 * i, M.m.data(), sizeof(M.m));
    } else {
      const auto c = scalar_first ? q.to_wxyz() : q.to_xyzw();
      std::memcpy(data + 4 * i, c.data(), sizeof(c));
    }
  }
};

/// A new (m, 3) array (or (3,) for a scalar time) and its writer.
struct VectorOut {
  Array array;
  double* data;

  VectorOut(std::size_t m, bool scalar)
      : array(scalar ? std::vector<py::ssize_t>{3}
                     : std::vector<py::ssize_t>{static_cast<py::ssize_t>(m), 3}),
        data(array.mutable_data()) {}

  void operator()(std::size_t i, const Vec3d& v) const noexcept {
    std::memcpy(data + 3 * i, v.v.data(), sizeof(v.v));
  }

  /// Vectors first .. first + count - 1 from three arrays (the block sinks).
  GIMBAL_SERIES_INLINE void operator()(std::size_t first, std::size_t count, const double* x,
                                       const double* y, const double* z) const noexcept {
    double* o = data + 3 * first;
    for (std::size_t j = 0; j < count; ++j) {
      o[3 * j] = x[j];
      o[3 * j + 1] = y[j];
      o[3 * j + 2] = z[j];
    }
  }
};

// The loops themselves, built for x86-64-v3 (AVX2 + FMA: the series' multiply-adds fuse) and
// the baseline, the loader picking one (GCC function multiversioning, as gimbal_module.cpp).
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && \
    !defined(__SANITIZE_ADDRESS__)
#define GIMBAL_SERIES_CLONES __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define GIMBAL_SERIES_CLONES
#endif

GIMBAL_SERIES_CLONES SeriesStatus spline_rotations(const RotationSpline<double>& s, const double* t,
                                                   std::size_t m, const RotationOut& out) {
  return s.evaluate_each(t, m, out);
}

GIMBAL_SERIES_CLONES SeriesStatus spline_derivatives(const RotationSpline<double>& s,
                                                     const double* t, std::size_t m, int order,
                                                     VelocityFrame f, const VectorOut& out) {
  return s.derivative_each(t, m, order, f, out);
}

GIMBAL_SERIES_CLONES SeriesStatus slerp_rotations(const double* t, const Quatd* q, std::size_t n,
                                                  const double* nt, std::size_t m,
                                                  const RotationOut& out) {
  return slerp_series_each(t, q, n, nt, m, out);
}

/// The per-sample pass: exact diagnosis of bad input (the offender's index).
GIMBAL_SERIES_CLONES SeriesStatus series_rates(const double* t, const RotationSource& q,
                                               std::size_t n, VelocityFrame f,
                                               const VectorOut& out) {
  return angular_velocity_from(t, n, f, q, out);
}

/// RotationSource::load as angular_velocity_blocks' loader (a struct, not a lambda: lambdas
/// are not always-inline, and a call out of the target clone runs the baseline code).
struct BlockLoader {
  const RotationSource& source;
  GIMBAL_SERIES_INLINE bool operator()(std::size_t first, std::size_t size, double* w, double* x,
                                       double* y, double* z) const {
    return source.load(first, size, w, x, y, z);
  }
};

/// The vectorised pass (angular_velocity_blocks); false: some input is bad, run series_rates.
GIMBAL_SERIES_CLONES bool series_rates_blocks(const double* t, const RotationSource& q,
                                              std::size_t n, VelocityFrame f,
                                              const VectorOut& out) {
  return angular_velocity_blocks(t, n, f, BlockLoader{q}, out);
}

VelocityFrame take_frame(const std::string& frame) {
  if (frame == "body") return VelocityFrame::body;
  if (frame == "world" || frame == "fixed") return VelocityFrame::fixed;
  fail("frame: expected 'body' or 'world', got '" + frame + "'");
}

/// The ValueError for a failed series status. `times_name` names the knot times, `query_name`
/// the query times (out_of_range and non-finite query times), `values_name` the rotations.
[[noreturn]] void fail_status(const SeriesStatus& st, const char* times_name,
                              const char* values_name, const char* query_name = nullptr,
                              double first = 0, double last = 0) {
  const std::string i = std::to_string(st.index);
  switch (st.error) {
    case SeriesError::too_few:
      fail(std::string(values_name) + ": needs at least 2 samples, got " + i);
    case SeriesError::non_finite_time:
      fail(std::string(query_name ? query_name : times_name) + "[" + i + "] is NaN or infinite");
    case SeriesError::non_increasing_time:
      fail(std::string(times_name) + "[" + i + "] is not greater than " + times_name + "[" +
           std::to_string(st.index - 1) + "]: times must be strictly increasing (no repeats)");
    case SeriesError::non_finite_value:
      fail(std::string(values_name) + "[" + i + "] has a NaN or infinite component");
    case SeriesError::out_of_range:
      fail(std::string(query_name) + "[" + i + "] lies outside the samples' time range [" +
           num(first) + ", " + num(last) + "]; the spline does not extrapolate");
    default:
      fail(std::string(values_name) + ": " + st.reason());
  }
}

// ---------------------------------------------------------------------------------------------

std::vector<Vec3d> take_vectors(const py::handle& obj, const char* name) {
  const Array a = as_array(obj, name);
  if (!((a.ndim() == 2 && a.shape(1) == 3) || (a.ndim() == 1 && a.shape(0) == 3)))
    fail(std::string(name) + ": expected an (N, 3) array of vectors");
  std::vector<Vec3d> v(static_cast<std::size_t>(a.size() / 3));
  const double* d = a.data();
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = {{d[3 * i], d[3 * i + 1], d[3 * i + 2]}};
  return v;
}

py::tuple align_vectors_py(const py::object& a_obj, const py::object& b_obj,
                           const py::object& weights_obj, bool return_sensitivity) {
  const std::vector<Vec3d> a = take_vectors(a_obj, "a"), b = take_vectors(b_obj, "b");
  if (a.size() != b.size())
    fail("a and b: expected the same number of vectors, got " + std::to_string(a.size()) + " and " +
         std::to_string(b.size()));
  Times w;
  if (!weights_obj.is_none()) {
    w = take_times(weights_obj, "weights");
    if (w.size != a.size())
      fail("weights: expected one weight per pair (" + std::to_string(a.size()) + "), got " +
           std::to_string(w.size));
  }
  AlignResult<double> r;
  {
    py::gil_scoped_release release;
    r = align_vectors(a.data(), b.data(), w.data, a.size());
  }
  if (!r.status) {
    const std::string i = std::to_string(r.status.index);
    switch (r.status.error) {
      case SeriesError::too_few:
        fail("a and b: need at least one pair, got none");
      case SeriesError::non_finite_value:
        fail("a[" + i + "] or b[" + i + "] has a NaN or infinite component");
      case SeriesError::zero_vector:
        fail("a[" + i + "] or b[" + i + "] is a zero vector (no direction)");
      case SeriesError::negative_weight:
        fail("weights[" + i +
             "] is negative or NaN, or a second infinite weight (only one pair can be primary)");
      case SeriesError::zero_weights:
        fail("weights: all zero; at least two pairs need a positive weight");
      default:
        fail(
            "a and b: the vector pairs do not determine a rotation: they are all parallel "
            "(relative gap " +
            num(r.status.measured) + " <= 1e-12); add a pair in another direction");
    }
  }
  if (return_sensitivity && !r.has_sensitivity)
    fail("return_sensitivity: no sensitivity with a primary pair (an infinite weight), as SciPy");
  Array R(std::vector<py::ssize_t>{3, 3});
  const Mat3d M = to_matrix(r.a_from_b);
  std::memcpy(R.mutable_data(), M.m.data(), sizeof(M.m));
  if (!return_sensitivity) return py::make_tuple(R, r.rmsd);
  Array S(std::vector<py::ssize_t>{3, 3});
  std::memcpy(S.mutable_data(), r.sensitivity.m.data(), sizeof(r.sensitivity.m));
  return py::make_tuple(R, r.rmsd, S);
}

struct PySpline {
  RotationSpline<double> spline;
  Rotations like;

  py::array call(const py::object& t_obj, int order, const std::string& frame) const {
    if (order < 0 || order > 2) fail("order: expected 0, 1 or 2, got " + std::to_string(order));
    const VelocityFrame f = take_frame(frame);
    const Times t = take_times(t_obj, "times");
    SeriesStatus st;
    if (order == 0) {
      const RotationOut out(t.size, like, t.scalar);
      {
        py::gil_scoped_release release;
        st = spline_rotations(spline, t.data, t.size, out);
      }
      if (!st) fail_status(st, "times", "rotations", "times", spline.start(), spline.end());
      return out.array;
    }
    const VectorOut out(t.size, t.scalar);
    {
      py::gil_scoped_release release;
      st = spline_derivatives(spline, t.data, t.size, order, f, out);
    }
    if (!st) fail_status(st, "times", "rotations", "times", spline.start(), spline.end());
    return out.array;
  }
};

PySpline make_spline(const py::object& times, const py::object& rotations, bool scalar_first,
                     const py::object& tol) {
  const Times t = take_times(times, "times");
  PySpline s;
  s.like = take_rotations(rotations, "rotations", scalar_first, tol);
  if (t.size != s.like.q.size())
    fail("times and rotations: expected the same length, got " + std::to_string(t.size) +
         " times and " + std::to_string(s.like.q.size()) + " rotations");
  const SeriesStatus st = s.spline.fit(t.data, s.like.q.data(), t.size);
  if (!st) fail_status(st, "times", "rotations");
  return s;
}

void check_lengths(const Times& t, const Rotations& r) {
  if (t.size != r.q.size())
    fail("times and rotations: expected the same length, got " + std::to_string(t.size) +
         " times and " + std::to_string(r.q.size()) + " rotations");
}

py::array slerp_series_py(const py::object& times, const py::object& rotations,
                          const py::object& new_times, bool scalar_first, const py::object& tol) {
  const Times t = take_times(times, "times");
  const Rotations r = take_rotations(rotations, "rotations", scalar_first, tol);
  check_lengths(t, r);
  const Times nt = take_times(new_times, "new_times");
  const RotationOut out(nt.size, r, nt.scalar);
  SeriesStatus st;
  {
    py::gil_scoped_release release;
    st = slerp_rotations(t.data, r.q.data(), t.size, nt.data, nt.size, out);
  }
  if (!st) {
    // Query errors come after the knot checks have passed.
    const bool query =
        st.error == SeriesError::out_of_range ||
        (st.error == SeriesError::non_finite_time && check_series_times(t.data, t.size, 2));
    fail_status(st, "times", "rotations", query ? "new_times" : nullptr, t.size ? t.data[0] : 0,
                t.size ? t.data[t.size - 1] : 0);
  }
  return out.array;
}

py::array angular_velocity_py(const py::object& times, const py::object& rotations,
                              const std::string& frame, bool scalar_first, const py::object& tol) {
  const VelocityFrame f = take_frame(frame);
  const Times t = take_times(times, "times");
  const Array a = as_array(rotations, "rotations");
  const RotationSource src = rotation_source(a, "rotations", scalar_first, tol);
  if (t.size != src.count)
    fail("times and rotations: expected the same length, got " + std::to_string(t.size) +
         " times and " + std::to_string(src.count) + " rotations");
  const VectorOut out(t.size, false);
  SeriesStatus st;
  {
    py::gil_scoped_release release;
    if (!series_rates_blocks(t.data, src, t.size, f, out))
      st = series_rates(t.data, src, t.size, f, out);
  }
  if (src.bad != static_cast<std::size_t>(-1))
    fail("rotations[" + std::to_string(src.bad) + "]: " + src.problem);
  if (!st) fail_status(st, "times", "rotations");
  return out.array;
}

}  // namespace

void bind_series(py::module_& m) {
  m.def("align_vectors", &align_vectors_py,
        R"doc(align_vectors(a, b, weights=None, *, return_sensitivity=False)

The rotation matrix R (3, 3) minimising sum_i w_i |a_i - R b_i|^2 (Wahba's problem, as SciPy's
Rotation.align_vectors: a in the target frame, b in the source frame), with
rmsd = sqrt(sum_i w_i |a_i - R b_i|^2) (SciPy's definition: not divided by N or sum w) and,
with return_sensitivity=True, SciPy's 3x3 sensitivity matrix. One infinite weight makes that
pair primary: aligned exactly, the other pairs fix the rotation about it (no sensitivity then).
Raises ValueError for mismatched lengths, NaN, zero vectors, negative weights, all-zero weights
and pairs that are all parallel. Returns (R, rmsd) or (R, rmsd, sensitivity).)doc",
        py::arg("a"), py::arg("b"), py::arg("weights") = py::none(), py::kw_only(),
        py::arg("return_sensitivity") = false);

  py::class_<PySpline>(m, "RotationSpline",
                       R"doc(RotationSpline(times, rotations, *, scalar_first=False, tol=None)

Cubic rotation spline with continuous angular rate and acceleration through (times[i],
rotations[i]) (the construction of SciPy's RotationSpline, same solution to rounding).
rotations: (N, 4) quaternions (x y z w unless scalar_first=True) or (N, 3, 3) matrices, N >= 2;
times strictly increasing.

spline(t, order=0, frame="body"): order 0 gives rotations in the input's representation,
order 1 the angular rate, order 2 the angular acceleration, (M, 3), in the body frame (as
SciPy) or frame="world". t must lie inside [times[0], times[-1]] (no extrapolation).)doc")
      .def(py::init(&make_spline), py::arg("times"), py::arg("rotations"), py::kw_only(),
           py::arg("scalar_first") = false, py::arg("tol") = py::none())
      .def("__call__", &PySpline::call, py::arg("times"), py::arg("order") = 0,
           py::arg("frame") = "body")
      .def_property_readonly("times", [](const PySpline& s) {
        const auto& t = s.spline.times();
        return Array(static_cast<py::ssize_t>(t.size()), t.data());
      });

  m.def("slerp_series", &slerp_series_py,
        R"doc(slerp_series(times, rotations, new_times, *, scalar_first=False, tol=None)

Piecewise spherical linear interpolation (SciPy's Slerp) of the series (times, rotations) at
new_times, each inside [times[0], times[-1]]. Rotations in and out as (N, 4) quaternions (x y z
w unless scalar_first=True) or (N, 3, 3) matrices.)doc",
        py::arg("times"), py::arg("rotations"), py::arg("new_times"), py::kw_only(),
        py::arg("scalar_first") = false, py::arg("tol") = py::none());

  m.def("angular_velocity", &angular_velocity_py,
        R"doc(angular_velocity(times, rotations, frame="body", *, scalar_first=False, tol=None)

Angular velocity (N, 3), radians per unit of `times`, at every sample of an orientation series,
by finite differences on SO(3): the three-point central difference of log(R_i^T R_j) inside
(second order, non-uniform spacing allowed), one-sided at the two ends (first order).
frame="body" (what a gyro measures) or "world". Sign-robust for quaternions.)doc",
        py::arg("times"), py::arg("rotations"), py::arg("frame") = "body", py::kw_only(),
        py::arg("scalar_first") = false, py::arg("tol") = py::none());
}

}  // namespace gimbal::python

// Private helpers of the SciPy-compatible classes (python/gimbal/spatial/): the few quaternion
// operations whose result SciPy defines with the sign kept as it comes, where the public
// functions return the canonical sign (w >= 0). Each is a loop over the scalar core
// (gimbal/core/quaternion.hpp, gimbal/ops/compose.hpp) with the GIL released; no mathematics is
// written here. Arguments are C-contiguous float64 (N, 4) arrays, x, y, z, w, as the classes
// store them; the classes do the shape handling and broadcasting.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cmath>
#include <cstddef>
#include <string>

#include "gimbal/convert/axis_angle.hpp"
#include "gimbal/core/quaternion.hpp"
#include "gimbal/ops/align_vectors.hpp"
#include "gimbal/ops/compose.hpp"
#include "gimbal/ops/distance.hpp"

namespace gimbal::python {
namespace {

namespace py = pybind11;
using QArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

std::size_t rows(const QArray& q, const char* name) {
  if (q.ndim() != 2 || q.shape(1) != 4)
    throw py::value_error(std::string(name) + ": expected shape (N, 4)");
  return static_cast<std::size_t>(q.shape(0));
}

Quatd load(const double* p) { return Quatd::from(QuaternionOrder::xyzw, p); }

/// q / |q| row by row. A zero row raises SciPy's message; a NaN or infinite component raises
/// gimbal's (SciPy would carry the NaN on).
QArray normalize_py(const QArray& q) {
  const std::size_t n = rows(q, "quat");
  QArray out({static_cast<py::ssize_t>(n), py::ssize_t{4}});
  const double* in = q.data();
  double* o = out.mutable_data();
  std::size_t bad = n;
  bool zero = false;
  {
    py::gil_scoped_release release;
    for (std::size_t i = 0; i < n; ++i) {
      const double* p = in + 4 * i;
      if (!(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]) &&
            std::isfinite(p[3]))) {
        bad = i;
        break;
      }
      const Quatd a = load(p);
      if (a.norm() == 0) {
        bad = i;
        zero = true;
        break;
      }
      a.normalized().store(QuaternionOrder::xyzw, o + 4 * i);
    }
  }
  if (bad != n) {
    if (zero) throw py::value_error("Found zero norm quaternions in `quat`.");
    throw py::value_error("quat: non-finite value at index " + std::to_string(bad) +
                          " (gimbal refuses NaN and Inf rotations)");
  }
  return out;
}

/// The Hamilton product p * q, normalised, sign as it comes (SciPy's Rotation.__mul__). The row
/// counts are equal, or one of them is 1 (used for every row of the other).
QArray compose_py(const QArray& p, const QArray& q) {
  const std::size_t np = rows(p, "p"), nq = rows(q, "q");
  if (np != nq && np != 1 && nq != 1) throw py::value_error("p, q: row counts do not broadcast");
  const std::size_t n = np == 1 ? nq : np;
  const std::size_t sp = np == 1 ? 0 : 4, sq = nq == 1 ? 0 : 4;
  QArray out({static_cast<py::ssize_t>(n), py::ssize_t{4}});
  const double* a = p.data();
  const double* b = q.data();
  double* o = out.mutable_data();
  {
    py::gil_scoped_release release;
    for (std::size_t i = 0; i < n; ++i)
      compose(load(a + sp * i), load(b + sq * i))
          .normalized()
          .store(QuaternionOrder::xyzw, o + 4 * i);
  }
  return out;
}

/// The conjugate (the inverse of a unit quaternion), sign of w kept (SciPy's Rotation.inv).
QArray inverse_py(const QArray& q) {
  const std::size_t n = rows(q, "quat");
  QArray out({static_cast<py::ssize_t>(n), py::ssize_t{4}});
  const double* in = q.data();
  double* o = out.mutable_data();
  {
    py::gil_scoped_release release;
    for (std::size_t i = 0; i < n; ++i)
      inverse(load(in + 4 * i)).store(QuaternionOrder::xyzw, o + 4 * i);
  }
  return out;
}

/// The canonical sign (Quaternion::canonical: w >= 0, at w == 0 the first non-zero of x, y, z
/// positive), which is SciPy's as_quat(canonical=True) rule.
QArray canonical_py(const QArray& q) {
  const std::size_t n = rows(q, "quat");
  QArray out({static_cast<py::ssize_t>(n), py::ssize_t{4}});
  const double* in = q.data();
  double* o = out.mutable_data();
  {
    py::gil_scoped_release release;
    for (std::size_t i = 0; i < n; ++i)
      load(in + 4 * i).canonical().store(QuaternionOrder::xyzw, o + 4 * i);
  }
  return out;
}

/// The rotation angles in [0, pi] (ops/distance.hpp rotation_angle): Rotation.magnitude without
/// the toolkit's broadcasting against the identity.
py::array_t<double> magnitude_py(const QArray& q) {
  const std::size_t n = rows(q, "quat");
  py::array_t<double> out(static_cast<py::ssize_t>(n));
  const double* in = q.data();
  double* o = out.mutable_data();
  {
    py::gil_scoped_release release;
    for (std::size_t i = 0; i < n; ++i) o[i] = rotation_angle(load(in + 4 * i));
  }
  return out;
}

/// Rotation vectors, norm in [0, pi] (convert/axis_angle.hpp to_rotation_vector), radians or
/// degrees (the factor applied once at the edge): Rotation.as_rotvec for stored unit
/// quaternions, without the toolkit's argument plan and input check.
QArray rotvec_py(const QArray& q, bool degrees) {
  const std::size_t n = rows(q, "quat");
  QArray out({static_cast<py::ssize_t>(n), py::ssize_t{3}});
  const double* in = q.data();
  double* o = out.mutable_data();
  {
    py::gil_scoped_release release;
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3d r = to_rotation_vector(load(in + 4 * i)).vector();
      for (int c = 0; c < 3; ++c) o[3 * i + c] = degrees ? rad_to_deg(r[c]) : r[c];
    }
  }
  return out;
}

/// The shortest-arc rotation taking the direction of b onto that of a (SciPy's align_vectors
/// with one pair), as gimbal's align_vectors aligns a primary pair: the half-angle arc, then a
/// second arc from the rotated b to a, which takes the error back to rounding near a half turn.
py::array_t<double> shortest_arc_py(
    const py::array_t<double, py::array::c_style | py::array::forcecast>& a,
    const py::array_t<double, py::array::c_style | py::array::forcecast>& b) {
  if (a.size() != 3 || b.size() != 3) throw py::value_error("a, b: expected shape (3,)");
  const Vec3d va{{a.data()[0], a.data()[1], a.data()[2]}};
  const Vec3d vb{{b.data()[0], b.data()[1], b.data()[2]}};
  const Vec3d k = (1.0 / norm(va)) * va;
  const Vec3d u = (1.0 / norm(vb)) * vb;
  const Quatd r0 = detail::shortest_arc(u, k);
  const Quatd r1 = (detail::shortest_arc(rotate(r0, u), k) * r0).normalized().canonical();
  py::array_t<double> out(4);
  r1.store(QuaternionOrder::xyzw, out.mutable_data());
  return out;
}

}  // namespace

void bind_rotation(py::module_& m) {
  m.def("_rot_normalize", &normalize_py,
        "_rot_normalize(q) -> ndarray\n\nPrivate (gimbal.Rotation): (N, 4) x, y, z, w divided by "
        "their norms; zero or non-finite rows raise ValueError.",
        py::arg("q"));
  m.def("_rot_compose", &compose_py,
        "_rot_compose(p, q) -> ndarray\n\nPrivate (gimbal.Rotation.__mul__): the normalised "
        "Hamilton products p * q of (N, 4) or (1, 4) rows, sign as it comes.",
        py::arg("p"), py::arg("q"));
  m.def("_rot_inverse", &inverse_py,
        "_rot_inverse(q) -> ndarray\n\nPrivate (gimbal.Rotation.inv): the conjugates, w's sign "
        "kept.",
        py::arg("q"));
  m.def("_rot_canonical", &canonical_py,
        "_rot_canonical(q) -> ndarray\n\nPrivate (gimbal.Rotation.as_quat(canonical=True)): "
        "w >= 0, at w == 0 the first non-zero of x, y, z positive.",
        py::arg("q"));
  m.def("_rot_magnitude", &magnitude_py,
        "_rot_magnitude(q) -> ndarray\n\nPrivate (gimbal.Rotation.magnitude): the angles of "
        "(N, 4) unit quaternions, in [0, pi].",
        py::arg("q"));
  m.def("_rot_as_rotvec", &rotvec_py,
        "_rot_as_rotvec(q, degrees) -> ndarray\n\nPrivate (gimbal.Rotation.as_rotvec): rotation "
        "vectors (N, 3) of (N, 4) unit quaternions, norm in [0, pi].",
        py::arg("q"), py::arg("degrees"));
  m.def("_rot_shortest_arc", &shortest_arc_py,
        "_rot_shortest_arc(a, b) -> ndarray\n\nPrivate (gimbal.Rotation.align_vectors with one "
        "pair): the shortest-arc quaternion taking the direction of b onto that of a.",
        py::arg("a"), py::arg("b"));
}

}  // namespace gimbal::python

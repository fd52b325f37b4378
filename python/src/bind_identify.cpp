// gimbal.identify(rotations, angles, ...): which convention produced these angles? Binds
// gimbal/ops/identify.hpp directly (one call over all samples, no batch engine). docs/identify.md.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "gimbal/ops/identify.hpp"
#include "gimbal/ops/identify_calls.hpp"

namespace py = pybind11;

namespace gimbal::python {
namespace {

/// A hypothesis with the kind of sample it reads (the quaternion fields mean nothing for a matrix).
struct PyHypothesis {
  IdentifyHypothesis h;
  SampleKind kind;
};

struct PyGroup {
  IdentifyGroup g;
  SampleKind kind;
};

struct PySampleReport {
  IdentifySampleReport r;
};

struct PyResult {
  IdentifyResult r;
  [[nodiscard]] PyGroup group(std::size_t i) const { return {r.groups.at(i), r.kind}; }
};

py::tuple printed_order(const IdentifyHypothesis& h) {
  const auto inv = detail::printed_from(h);
  return py::make_tuple(inv[0] + 1, inv[1] + 1, inv[2] + 1);
}

template <class T>
std::optional<T> pick(const py::object& value, const char* name, const char* a, T va, const char* b,
                      T vb) {
  if (value.is_none()) return std::nullopt;
  const std::string s = py::str(value);
  if (s == a) return va;
  if (s == b) return vb;
  throw py::value_error(std::string(name) + " must be None, '" + a + "' or '" + b + "', got '" + s +
                        "'");
}

std::optional<bool> pick_bool(const py::object& value) {
  if (value.is_none()) return std::nullopt;
  return value.cast<bool>();
}

/// Half a unit in the last decimal for `decimals` (an int), or per value from its shortest
/// repr ("auto"); nullopt: exact.
struct Precision {
  bool automatic = false;
  double half_ulp = 0;
};

Precision precision(const py::object& decimals, const char* name) {
  Precision p;
  if (decimals.is_none()) return p;
  if (py::isinstance<py::str>(decimals)) {
    if (decimals.cast<std::string>() != "auto")
      throw py::value_error(std::string(name) + " must be None, an int >= 0 or 'auto'");
    p.automatic = true;
    return p;
  }
  const long d = decimals.cast<long>();
  if (d < 0 || d > 30)
    throw py::value_error(std::string(name) + " must be between 0 and 30, got " +
                          std::to_string(d));
  p.half_ulp = 0.5 * std::pow(10.0, -double(d));
  return p;
}

double half_ulp_of(const Precision& p, const double* v, std::size_t n) {
  if (!p.automatic) return p.half_ulp;
  double h = 0;
  for (std::size_t k = 0; k < n; ++k) h = std::max(h, shortest_half_ulp(v[k]));
  return h;
}

PyResult identify_py(const py::object& rotations, const py::object& angles,
                     const py::object& decimals, const py::object& rotation_decimals,
                     const py::object& tolerance, const py::object& unit, const py::object& frame,
                     const py::object& transposed, const py::object& letter_order,
                     const py::object& quaternion_order, const py::object& jpl,
                     const py::object& proper) {
  using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;
  const Array rot = Array::ensure(rotations);
  const Array ang = Array::ensure(angles);
  if (!rot) throw py::value_error("rotations: not convertible to a float64 array");
  if (!ang) throw py::value_error("angles: not convertible to a float64 array");
  SampleKind kind;
  std::size_t n = 0;
  const auto shape = [](const Array& a) {
    std::string s = "(";
    for (py::ssize_t k = 0; k < a.ndim(); ++k) s += (k ? ", " : "") + std::to_string(a.shape(k));
    return s + (a.ndim() == 1 ? ",)" : ")");
  };
  if (rot.ndim() >= 2 && rot.shape(rot.ndim() - 1) == 3 && rot.shape(rot.ndim() - 2) == 3 &&
      rot.ndim() <= 3) {
    kind = SampleKind::matrix;
    n = rot.ndim() == 3 ? std::size_t(rot.shape(0)) : 1;
  } else if (rot.ndim() >= 1 && rot.ndim() <= 2 && rot.shape(rot.ndim() - 1) == 4) {
    kind = SampleKind::quaternion;
    n = rot.ndim() == 2 ? std::size_t(rot.shape(0)) : 1;
  } else {
    throw py::value_error(
        "rotations: expected shape (3, 3) or (N, 3, 3) for matrices, (4,) or (N, 4) for "
        "quaternions, got " +
        shape(rot));
  }
  const bool ang_ok = (ang.ndim() == 1 && ang.shape(0) == 3 && n == 1) ||
                      (ang.ndim() == 2 && ang.shape(1) == 3 && std::size_t(ang.shape(0)) == n);
  if (!ang_ok)
    throw py::value_error("angles: expected shape (" + std::to_string(n) +
                          ", 3) (one printed triple per "
                          "rotation), got " +
                          shape(ang));
  const Precision pa = precision(decimals, "decimals");
  const Precision pr =
      rotation_decimals.is_none() ? pa : precision(rotation_decimals, "rotation_decimals");

  IdentifyOptions o;
  o.unit = pick(unit, "unit", "rad", AngleUnit::radians, "deg", AngleUnit::degrees);
  o.frame = pick(frame, "frame", "intrinsic", Frame::intrinsic, "extrinsic", Frame::extrinsic);
  o.quaternion_order = pick(quaternion_order, "quaternion_order", "wxyz", QuaternionOrder::wxyz,
                            "xyzw", QuaternionOrder::xyzw);
  o.transposed = pick_bool(transposed);
  o.letter_order = pick_bool(letter_order);
  o.jpl = pick_bool(jpl);
  o.proper = pick_bool(proper);
  if (!tolerance.is_none()) o.tolerance = tolerance.cast<double>();

  std::vector<IdentifySample> samples(n);
  const double* rv = rot.data();
  const double* av = ang.data();
  const std::size_t width = kind == SampleKind::matrix ? 9 : 4;
  for (std::size_t i = 0; i < n; ++i) {
    const double* r = rv + i * width;
    const double* a = av + i * 3;
    const std::array<double, 3> t{a[0], a[1], a[2]};
    samples[i] =
        kind == SampleKind::matrix
            ? IdentifySample::from_matrix(
                  Mat3d::from_rows(r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8]), t)
            : IdentifySample::from_quaternion({r[0], r[1], r[2], r[3]}, t);
    samples[i].angle_half_ulp = half_ulp_of(pa, a, 3);
    samples[i].rotation_half_ulp = half_ulp_of(pr, r, width);
  }
  PyResult out;
  {
    py::gil_scoped_release release;
    out.r = identify(samples, o);
  }
  if (out.r.status != IdentifyStatus::ok) throw py::value_error(out.r.message);
  return out;
}

}  // namespace
}  // namespace gimbal::python

void bind_identify(py::module_& m) {
  using namespace gimbal;
  using namespace gimbal::python;
  py::class_<PyHypothesis>(
      m, "IdentifyHypothesis",
      "One reading of the samples: convention, printed angle order, unit, transpose "
      "(and quaternion layout). t_i (letter order) = printed[position[i]].")
      .def_property_readonly("convention",
                             [](const PyHypothesis& p) { return p.h.convention.name(); })
      .def_property_readonly("frame",
                             [](const PyHypothesis& p) {
                               return p.h.convention.is_intrinsic() ? "intrinsic" : "extrinsic";
                             })
      .def_property_readonly("position",
                             [](const PyHypothesis& p) {
                               return py::make_tuple(p.h.position[0], p.h.position[1],
                                                     p.h.position[2]);
                             })
      .def_property_readonly(
          "printed_order", [](const PyHypothesis& p) { return printed_order(p.h); },
          "(i, j, k): the printed triple is (t_i, t_j, t_k), 1-based letter-order angles")
      .def_property_readonly("letter_order",
                             [](const PyHypothesis& p) { return p.h.letter_order(); })
      .def_property_readonly("degrees",
                             [](const PyHypothesis& p) { return p.h.unit == AngleUnit::degrees; })
      .def_property_readonly("transposed", [](const PyHypothesis& p) { return p.h.transposed; })
      .def_property_readonly(
          "quaternion_order",
          [](const PyHypothesis& p) -> py::object {
            if (p.kind != SampleKind::quaternion) return py::none();
            return py::str(p.h.quaternion_order == QuaternionOrder::wxyz ? "wxyz" : "xyzw");
          })
      .def_property_readonly("jpl",
                             [](const PyHypothesis& p) -> py::object {
                               if (p.kind != SampleKind::quaternion) return py::none();
                               return py::bool_(p.h.jpl);
                             })
      .def("__repr__",
           [](const PyHypothesis& p) {
             return "<IdentifyHypothesis " + describe(p.h, p.kind) + ">";
           })
      .def("__str__", [](const PyHypothesis& p) { return describe(p.h, p.kind); });

  py::class_<PyGroup>(
      m, "IdentifyGroup",
      "Hypotheses no data can tell apart (intrinsic ABC = extrinsic CBA reversed; JPL = "
      "transposed Hamilton), with their residual and the calls that reproduce them.")
      .def_property_readonly(
          "residual", [](const PyGroup& p) { return p.g.residual; },
          "radians: worst over samples of the angle between rebuilt and given rotation")
      .def_property_readonly("worst_ratio", [](const PyGroup& p) { return p.g.worst_ratio; })
      .def_property_readonly("fits", [](const PyGroup& p) { return p.g.fits; })
      .def_property_readonly("residuals", [](const PyGroup& p) { return p.g.residuals; })
      .def_property_readonly("members",
                             [](const PyGroup& p) {
                               std::vector<PyHypothesis> v;
                               for (const auto& h : p.g.members) v.push_back({h, p.kind});
                               return v;
                             })
      .def_property_readonly(
          "hypothesis",
          [](const PyGroup& p) {
            return PyHypothesis{p.g.members.front(), p.kind};
          },
          "the representative member (letter order where a member has it)")
      .def_property_readonly("named_software",
                             [](const PyGroup& p) { return named_software(p.g, p.kind); })
      .def_property_readonly(
          "calls",
          [](const PyGroup& p) {
            py::dict d;
            for (const auto& c : reproducing_calls(p.g, p.kind)) d[py::str(c.library)] = c.code;
            return d;
          },
          "library -> code that turns the given rotation into the printed triple")
      .def("__repr__", [](const PyGroup& p) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.3g", p.g.residual);
        return "<IdentifyGroup " + describe(p.g.members.front(), p.kind) + "; residual " + buf +
               " rad" +
               (p.g.members.size() > 1
                    ? "; +" + std::to_string(p.g.members.size() - 1) + " equivalent"
                    : "") +
               ">";
      });

  py::class_<PySampleReport>(m, "IdentifySampleReport")
      .def_property_readonly(
          "degenerate", [](const PySampleReport& p) { return degeneracy_names(p.r.flags); },
          "why this sample fits many hypotheses: near_identity, near_180_deg, gimbal_lock, "
          "zero_angle, coincidence (empty when generic)")
      .def_property_readonly("fitting_alone",
                             [](const PySampleReport& p) { return p.r.fitting_alone; })
      .def_property_readonly("rotation_angle",
                             [](const PySampleReport& p) { return p.r.rotation_angle; })
      .def_property_readonly("tolerance", [](const PySampleReport& p) { return p.r.tolerance; })
      .def("__repr__", [](const PySampleReport& p) {
        std::string s =
            "<IdentifySampleReport fits " + std::to_string(p.r.fitting_alone) + " groups alone";
        for (const auto& f : degeneracy_names(p.r.flags)) s += ", " + f;
        return s + ">";
      });

  py::class_<PyResult>(
      m, "IdentifyResult",
      "The groups that fit, best first: a sequence of IdentifyGroup (empty: no match; "
      "then `nearest` and `best_residual` say how close the space came).")
      .def("__len__", [](const PyResult& p) { return p.r.groups.size(); })
      .def("__getitem__",
           [](const PyResult& p, py::ssize_t i) {
             const auto n = py::ssize_t(p.r.groups.size());
             if (i < 0) i += n;
             if (i < 0 || i >= n) throw py::index_error("group index out of range");
             return p.group(std::size_t(i));
           })
      .def_property_readonly("groups",
                             [](const PyResult& p) {
                               std::vector<PyGroup> v;
                               for (const auto& g : p.r.groups) v.push_back({g, p.r.kind});
                               return v;
                             })
      .def_property_readonly("nearest",
                             [](const PyResult& p) {
                               std::vector<PyGroup> v;
                               for (const auto& g : p.r.nearest) v.push_back({g, p.r.kind});
                               return v;
                             })
      .def_property_readonly("matched", [](const PyResult& p) { return p.r.matched(); })
      .def_property_readonly("best_residual", [](const PyResult& p) { return p.r.best_residual(); })
      .def_property_readonly("kind",
                             [](const PyResult& p) {
                               return p.r.kind == SampleKind::matrix ? "matrix" : "quaternion";
                             })
      .def_property_readonly("samples",
                             [](const PyResult& p) {
                               std::vector<PySampleReport> v;
                               for (const auto& s : p.r.samples) v.push_back({s});
                               return v;
                             })
      .def_property_readonly("advice", [](const PyResult& p) { return p.r.advice; })
      .def("__repr__", [](const PyResult& p) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.3g", p.r.best_residual());
        return std::string("<IdentifyResult ") +
               (p.r.matched() ? std::to_string(p.r.groups.size()) + " group(s) fit"
                              : std::string("no match")) +
               ", best residual " + buf + " rad>";
      });

  m.def("identify", &identify_py,
        "identify(rotations, angles, *, decimals=None, rotation_decimals=None, tolerance=None, "
        "unit=None, "
        "frame=None, transposed=None, letter_order=None, quaternion_order=None, jpl=None, "
        "proper=None)\n\n"
        "Which convention turns these rotations into these printed angles? rotations: (3, 3) / (N, "
        "3, 3)\n"
        "matrices or (4,) / (N, 4) quaternions (component order unknown); angles: (3,) / (N, 3), "
        "the numbers\n"
        "as another program printed them. Searches 24 conventions x 6 angle orders x rad/deg x "
        "R/R^T (and\n"
        "w-first/w-last x Hamilton/JPL) and returns an IdentifyResult: a sequence of the "
        "IdentifyGroup that\n"
        "fit, best residual first. decimals: the angles were printed with that many decimals (an "
        "int), or\n"
        "'auto' (the decimals of each number's shortest repr); rotation_decimals likewise for the "
        "rotation\n"
        "(default: decimals); None: full precision. tolerance (radians) replaces the "
        "precision-derived one.\n"
        "unit ('rad'/'deg'), frame ('intrinsic'/'extrinsic'), transposed, letter_order, "
        "quaternion_order\n"
        "('wxyz'/'xyzw'), jpl, proper: what is known. Raises ValueError for bad input. "
        "docs/identify.md.",
        py::arg("rotations"), py::arg("angles"), py::kw_only(), py::arg("decimals") = py::none(),
        py::arg("rotation_decimals") = py::none(), py::arg("tolerance") = py::none(),
        py::arg("unit") = py::none(), py::arg("frame") = py::none(),
        py::arg("transposed") = py::none(), py::arg("letter_order") = py::none(),
        py::arg("quaternion_order") = py::none(), py::arg("jpl") = py::none(),
        py::arg("proper") = py::none());
}

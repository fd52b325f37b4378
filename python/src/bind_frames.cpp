// Named coordinate frames in NumPy form: the presets, basis-change matrices, and rotations
// ((..., 3, 3) matrices, (..., 4) quaternions), poses ((..., 4, 4)) and ecosystem Euler angles
// rewritten from one world:body frame pair to another (convert/frame_change.hpp: R' = C_w R C_b^T,
// t' = C_w t, the quaternion sign rule). Each function loops over the scalar core without the
// GIL; batch axes broadcast as NumPy's (broadcast.hpp). docs/frames.md, "Python".

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "arrays.hpp"
#include "broadcast.hpp"
#include "gimbal/convert/frame_change.hpp"
#include "gimbal/convert/pose_matrix4.hpp"
#include "gimbal/core/frame.hpp"
#include "gimbal/core/pose.hpp"
#include "pose_input.hpp"
#include "rotation_input.hpp"

namespace gimbal::python {
namespace {

FramePair take_pair(const std::string& text, const char* name) {
  const auto p = FramePair::parse(text);
  if (!p) throw py::value_error(std::string(name) + ": " + frame_pair_parse_error(text));
  return *p;
}

FrameConvention take_frame(const std::string& text, const char* name) {
  const auto f = FrameConvention::parse(text);
  if (!f)
    throw py::value_error(std::string(name) + ": '" + text + "' is not a frame: " +
                          frame_parse_error(text) + ". Valid: " + valid_frame_names());
  return *f;
}

template <class T>
FrameChange<T> take_change(const std::string& from, const std::string& to) {
  const FrameChange<T> c =
      frame_change<T>(take_pair(from, "from_frame"), take_pair(to, "to_frame"));
  if (!c)
    throw py::value_error("change_frame: " + from + " -> " + to + ": " + std::string(c.reason()));
  return c;
}

const Ecosystem& take_ecosystem(const std::string& text, const char* name) {
  if (const Ecosystem* e = find_ecosystem(text)) return *e;
  std::string names;
  for (const Ecosystem& e : ecosystem_presets())
    names += std::string(names.empty() ? "" : ", ") + e.name;
  throw py::value_error(std::string(name) + ": '" + text +
                        "' is not an ecosystem preset; valid: " + names);
}

enum class Kind : std::uint8_t { matrix, quat, pose };

Kind take_kind(const py::array& a, const std::string& rep) {
  const auto nd = a.ndim();
  const auto last = nd >= 1 ? a.shape(nd - 1) : 0;
  const auto second = nd >= 2 ? a.shape(nd - 2) : 0;
  if (rep == "matrix") return Kind::matrix;
  if (rep == "quat") return Kind::quat;
  if (rep == "pose") return Kind::pose;
  if (!rep.empty())
    throw py::value_error("rep: '" + rep +
                          "' is not 'matrix', 'quat' or 'pose' (or None: from "
                          "the shape)");
  if (nd >= 2 && last == 3 && second == 3) return Kind::matrix;
  if (nd >= 2 && last == 4 && second == 4) return Kind::pose;
  if (nd >= 1 && last == 4) return Kind::quat;
  std::vector<py::ssize_t> shape(a.shape(), a.shape() + nd);
  throw py::value_error(
      "x: expected rotation matrices (..., 3, 3), quaternions (..., 4) or "
      "poses (..., 4, 4), got shape " +
      shape_string(shape));
}

py::object change_frame_py(const py::object& x, const std::string& from, const std::string& to,
                           const py::object& rep_obj, bool scalar_first, const py::object& tol,
                           bool orthonormalize, bool check) {
  py::array a = py::array::ensure(x);
  if (!a) throw py::value_error("x: cannot be read as a NumPy array");
  const std::string rep = rep_obj.is_none() ? "" : rep_obj.cast<std::string>();
  const Kind kind = take_kind(a, rep);
  const RotationPolicy pol = take_policy(tol, orthonormalize, check);
  // Check the frames before reading any data, so a frame error is reported as such.
  static_cast<void>(take_change<double>(from, to));
  if (kind == Kind::pose) {
    const Plan p =
        make_plan({{take_array(a, "x", {4, 4}, "(4, 4) or (..., 4, 4)"), "x", 0, {4, 4}}});
    return dispatch(p, [&](auto zero) -> py::object {
      using T = decltype(zero);
      const FrameChange<T> c = take_change<T>(from, to);
      auto out = output_cache::new_array<T>(p.out_shape({4, 4}));
      T* o = out.mutable_data();
      run(p, [&](std::size_t i, Failure& f, std::size_t&) {
        Pose<T> P;
        if (!take_pose(p.at<T>(0, i), i, pol, P, f)) return false;
        const std::array<T, 16> m = to_matrix4(change_frame(c, P), MatrixLayout::row_major);
        std::copy(m.begin(), m.end(), o + 16 * i);
        return true;
      });
      return std::move(out);
    });
  }
  const Rep r = kind == Kind::matrix ? Rep::matrix : Rep::quat;
  Arg arg = kind == Kind::matrix
                ? Arg{take_array(a, "x", {3, 3}, "(3, 3) or (..., 3, 3)"), "x", 0, {3, 3}}
                : Arg{take_array(a, "x", {4}, "(4,) or (..., 4)"), "x", 0, {4}};
  const Plan p = make_plan({std::move(arg)});
  return dispatch(p, [&](auto zero) -> py::object {
    using T = decltype(zero);
    const FrameChange<T> c = take_change<T>(from, to);
    const auto qo = order(scalar_first);
    const RotationReader<T> rd = make_reader<T>(p, r, qo, pol, {0});
    auto out =
        output_cache::new_array<T>(r == Rep::matrix ? p.out_shape({3, 3}) : p.out_shape({4}));
    T* o = out.mutable_data();
    run(p, [&](std::size_t i, Failure& f, std::size_t&) {
      if (r == Rep::matrix) {
        Mat3<T> m;
        if (!rd.matrix(p, 0, i, m, f)) return false;
        store(change_frame(c, m), o + 9 * i);
      } else {
        Quaternion<T> q;
        if (!rd.quat(p, 0, i, q, f)) return false;
        store(change_frame(c, q), qo, o + 4 * i);
      }
      return true;
    });
    return std::move(out);
  });
}

py::object change_frame_euler_py(const py::object& angles, const std::string& from,
                                 const std::string& to) {
  const Ecosystem& ea = take_ecosystem(from, "from_ecosystem");
  const Ecosystem& eb = take_ecosystem(to, "to_ecosystem");
  const Plan p = make_plan({vector_arg(angles, "angles")});
  return dispatch(p, [&](auto zero) -> py::object {
    using T = decltype(zero);
    const FrameChange<T> c = frame_change<T>(ecosystem_frames(ea), ecosystem_frames(eb));
    auto out = output_cache::new_array<T>(p.out_shape({3}));
    T* o = out.mutable_data();
    run(p, [&](std::size_t i, Failure& f, std::size_t&) {
      const T* x = p.at<T>(0, i);
      if (!finite_vector(x, i, f)) return false;
      const Mat3<T> R = change_frame(c, to_matrix(ecosystem_euler<T>(ea, {x[0], x[1], x[2]})));
      const std::array<T, 3> n = ecosystem_numbers(eb, R);
      std::copy(n.begin(), n.end(), o + 3 * i);
      return true;
    });
    return std::move(out);
  });
}

py::array basis_change_py(const std::string& from, const std::string& to) {
  const Mat3d C = basis_change<double>(take_frame(from, "from_frame"), take_frame(to, "to_frame"));
  py::array_t<double> out(std::vector<py::ssize_t>{3, 3});
  C.to_row_major(out.mutable_data());
  return std::move(out);
}

py::dict frames_py() {
  py::dict d;
  for (const FramePreset& p : frame_presets()) {
    const FrameConvention f = *FrameConvention::parse(p.name);
    py::dict e;
    e["letters"] = p.letters;
    e["handedness"] = f.is_right_handed() ? "right" : "left";
    e["meaning"] = p.meaning;
    e["source"] = p.source;
    d[p.name] = e;
  }
  return d;
}

py::dict ecosystems_py() {
  py::dict d;
  for (const Ecosystem& x : ecosystem_presets()) {
    py::dict e;
    e["frames"] = ecosystem_frames(x).name();
    e["seq"] = x.convention.name();
    e["numbers"] = x.numbers;
    e["degrees"] = x.degrees;
    e["scalar_first"] = x.quaternion_order == QuaternionOrder::wxyz;
    e["source"] = x.source;
    d[x.name] = e;
  }
  return d;
}

constexpr const char* kFramesDoc =
    "frames() -> dict\n\n"
    "The frame presets: name -> {'letters': the directions of +x +y +z (F/B L/R U/D for bodies\n"
    "and cameras, N/S E/W U/D for world frames), 'handedness': 'right' or 'left', 'meaning',\n"
    "'source'}. Any three letters, e.g. 'FLU' or 'NED', are a frame too. docs/frames.md.\n";
constexpr const char* kEcosystemsDoc =
    "ecosystems() -> dict\n\n"
    "The ecosystem presets (ros, px4, unity, unreal, blender): name -> {'frames': world:body,\n"
    "'seq': the Euler convention (SciPy's spelling), 'numbers': what the three Euler numbers\n"
    "are and in which order, 'degrees', 'scalar_first': the quaternion order, 'source'}.\n";
constexpr const char* kBasisChangeDoc =
    "basis_change(from_frame, to_frame) -> ndarray (3, 3)\n\n"
    "C with v_to = C @ v_from for one vector's coordinates in two frames (presets or letters):\n"
    "a signed permutation, a reflection (det -1) when the handedness differs.\n"
    "basis_change('enu', 'ned') = [[0, 1, 0], [1, 0, 0], [0, 0, -1]].\n";
constexpr const char* kChangeFrameDoc =
    "change_frame(x, from_frame, to_frame, *, rep=None, scalar_first=False, tol=None,\n"
    "             orthonormalize=False, check=True) -> ndarray\n\n"
    "Rewrites world_from_body rotations or poses for other frame conventions: R' = C_w R C_b^T\n"
    "and t' = C_w t, with C_w, C_b the basis changes of the worlds and the bodies. from_frame\n"
    "and to_frame are 'world:body' ('enu:flu', 'ned:frd'), an ecosystem ('ros' = enu:flu,\n"
    "'px4' = ned:frd, 'unity', 'unreal', 'blender') or one frame for both sides ('unity',\n"
    "'rdf'). x is (..., 3, 3) matrices, (..., 4) quaternions ((x, y, z, w) unless\n"
    "scalar_first=True) or (..., 4, 4) poses, told apart by shape; rep='matrix', 'quat' or\n"
    "'pose' overrides (a (4, 4) array is a pose unless rep='quat'). Quaternions map by the\n"
    "sign rule of docs/frames.md (linear in q: w is kept when world and body change alike).\n"
    "A pair mixing a left-handed and a right-handed frame (e.g. 'enu:unity') raises\n"
    "ValueError: its rotation would be a reflection. Input is checked as everywhere (tol).\n";
constexpr const char* kChangeFrameEulerDoc =
    "change_frame_euler(angles, from_ecosystem, to_ecosystem) -> ndarray (..., 3)\n\n"
    "Euler numbers (..., 3) as one ecosystem writes them (its frames, convention, order,\n"
    "signs and unit: gimbal.ecosystems()) rewritten as another writes them, e.g. ROS roll\n"
    "pitch yaw (radians, ENU/FLU) -> Unity's transform.eulerAngles x y z (degrees). At gimbal\n"
    "lock the target's third angle is 0.\n";

}  // namespace

void bind_frames(py::module_& m) {
  m.def("frames", &frames_py, kFramesDoc);
  m.def("ecosystems", &ecosystems_py, kEcosystemsDoc);
  m.def("basis_change", &basis_change_py, kBasisChangeDoc, py::arg("from_frame"),
        py::arg("to_frame"));
  m.def("change_frame", &change_frame_py, kChangeFrameDoc, py::arg("x"), py::arg("from_frame"),
        py::arg("to_frame"), py::kw_only(), py::arg("rep") = py::none(),
        py::arg("scalar_first") = false, py::arg("tol") = py::none(),
        py::arg("orthonormalize") = false, py::arg("check") = true);
  m.def("change_frame_euler", &change_frame_euler_py, kChangeFrameEulerDoc, py::arg("angles"),
        py::arg("from_ecosystem"), py::arg("to_ecosystem"));
}

}  // namespace gimbal::python

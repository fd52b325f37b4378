#pragma once
// For a hypothesis found by identify(): the calls that reproduce the printed numbers in gimbal
// and its peers (docs/conventions.md, "Equivalent calls in other libraries"), and the named
// software documented to print them. Text only; docs/identify.md shows examples.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "gimbal/ops/identify.hpp"

namespace gimbal {

/// One way to get the printed triple from the given rotation in some library.
struct IdentifyCall {
  std::string library;  ///< "gimbal C++", "gimbal Python", "gimbal CLI", "SciPy", "Eigen", ...
  std::string code;     ///< the call, with how its angles map to the printed order
};

namespace detail {

[[nodiscard]] inline char axis_letter(Axis a, bool upper) noexcept {
  return upper ? upper_letter(a) : lower_letter(a);
}

/// transforms3d's axes string: 'r' (rotating = intrinsic) or 's' (static) and the letters.
[[nodiscard]] inline std::string transforms3d_axes(const Convention& c) {
  std::string s = c.is_intrinsic() ? "r" : "s";
  for (Axis a : c.axes) s += lower_letter(a);
  return s;
}

/// Eigen's eulerAngles(a0, a1, a2) arguments: the axes as indices 0, 1, 2.
[[nodiscard]] inline std::string eigen_indices(const Convention& c) {
  return std::to_string(int(c.axes[0])) + ", " + std::to_string(int(c.axes[1])) + ", " +
         std::to_string(int(c.axes[2]));
}

/// inverse[k]: which angle of the convention (0 = first) is printed at position k.
[[nodiscard]] inline std::array<std::uint8_t, 3> printed_from(
    const IdentifyHypothesis& h) noexcept {
  std::array<std::uint8_t, 3> inv{};
  for (std::uint8_t i = 0; i < 3; ++i) inv[h.position[i]] = i;
  return inv;
}

/// "" for letter order, else "  // printed order: (t3, t1, t2)" with the library's names of the
/// angles, after the comment marker of the language ("//" or "#").
[[nodiscard]] inline std::string printed_note(const IdentifyHypothesis& h,
                                              const char* const names[3],
                                              const char* comment = "//") {
  if (h.letter_order()) return "";
  const auto inv = printed_from(h);
  return std::string("  ") + comment + " printed order: (" + names[inv[0]] + ", " + names[inv[1]] +
         ", " + names[inv[2]] + ")";
}

/// "[2, 0, 1]" NumPy index that puts a letter-order triple into the printed order.
[[nodiscard]] inline std::string numpy_index(const IdentifyHypothesis& h) {
  if (h.letter_order()) return "";
  const auto inv = printed_from(h);
  return "[[" + std::to_string(inv[0]) + ", " + std::to_string(inv[1]) + ", " +
         std::to_string(inv[2]) + "]]";
}

/// The member of `g` with the wanted frame and Hamilton reading, if any.
[[nodiscard]] inline const IdentifyHypothesis* member(const IdentifyGroup& g,
                                                      Frame frame) noexcept {
  for (const auto& m : g.members)
    if (m.convention.frame == frame && !m.jpl) return &m;
  return nullptr;
}

/// The four printed numbers (p0..p3) as a quaternion in scalar-first order, conjugated when
/// `conj`, as an expression list "w, x, y, z".
[[nodiscard]] inline std::string wxyz_expression(QuaternionOrder order, bool conj) {
  const char* w = order == QuaternionOrder::wxyz ? "p0" : "p3";
  const std::string s = conj ? "-" : "";
  if (order == QuaternionOrder::wxyz)
    return std::string(w) + ", " + s + "p1, " + s + "p2, " + s + "p3";
  return std::string(w) + ", " + s + "p0, " + s + "p1, " + s + "p2";
}
[[nodiscard]] inline std::string xyzw_expression(QuaternionOrder order, bool conj) {
  const std::string s = conj ? "-" : "";
  if (order == QuaternionOrder::wxyz) return s + "p1, " + s + "p2, " + s + "p3, p0";
  return s + "p0, " + s + "p1, " + s + "p2, p3";
}

}  // namespace detail

/// "intrinsic ZYX (R = Rz(t1) Ry(t2) Rx(t3)), printed (t3, t1, t2), degrees, of R^T".
[[nodiscard]] inline std::string describe(const IdentifyHypothesis& h, SampleKind kind) {
  std::string s =
      std::string(h.convention.is_intrinsic() ? "intrinsic " : "extrinsic ") + h.convention.name();
  const auto inv = detail::printed_from(h);
  s += ", printed (t" + std::to_string(inv[0] + 1) + ", t" + std::to_string(inv[1] + 1) + ", t" +
       std::to_string(inv[2] + 1) + ")";
  s += h.unit == AngleUnit::degrees ? ", degrees" : ", radians";
  if (kind == SampleKind::quaternion) {
    s += h.quaternion_order == QuaternionOrder::wxyz ? ", quaternion w x y z"
                                                     : ", quaternion x y z w";
    s += h.jpl ? " (JPL)" : " (Hamilton)";
  }
  s += h.transposed ? ", angles of the transpose (passive / world->body / other storage)"
                    : ", angles of the rotation as given";
  return s;
}

/// Calls that turn the given rotation into the printed triple under the group's hypothesis.
/// R is the given matrix (row-major, as in gimbal and NumPy), p0..p3 the four printed
/// quaternion numbers. Each library gets the member it spells most naturally.
[[nodiscard]] inline std::vector<IdentifyCall> reproducing_calls(const IdentifyGroup& g,
                                                                 SampleKind kind) {
  std::vector<IdentifyCall> out;
  if (g.members.empty()) return out;
  const IdentifyHypothesis& rep = g.members.front();
  // The Hamilton reading of the group: conjugate (or transpose) when the angles describe R^T.
  const bool conj = rep.transposed != rep.jpl;
  const bool deg = rep.unit == AngleUnit::degrees;
  const bool quat = kind == SampleKind::quaternion;
  const QuaternionOrder qo = rep.quaternion_order;
  const IdentifyHypothesis* in = detail::member(g, Frame::intrinsic);
  const IdentifyHypothesis* ex = detail::member(g, Frame::extrinsic);
  const IdentifyHypothesis& lead = rep.jpl ? (in ? *in : *ex) : rep;  // a Hamilton member
  const std::string name = lead.convention.name();
  static const char* const kT[3] = {"t.first", "t.second", "t.third"};
  static const char* const kNum[3] = {"a1", "a2", "a3"};

  {  // gimbal C++
    std::string c =
        quat ? "auto q = gimbal::Quatd::from_wxyz(" + detail::wxyz_expression(qo, conj) +
                   ");\n"
                   "auto t = gimbal::to_euler(q, gimbal::Convention::parse(\"" +
                   name + "\").value()).angles;"
             : std::string("auto t = gimbal::to_euler(R") + (conj ? ".transpose()" : "") +
                   ", gimbal::Convention::parse(\"" + name + "\").value()).angles;";
    if (deg) c += "  // rad_to_deg each";
    c += detail::printed_note(lead, kT);
    out.push_back({"gimbal C++", c});
  }
  {  // gimbal Python
    std::string c = quat ? "gimbal.quaternion_to_euler(np.array([" +
                               detail::wxyz_expression(qo, conj) + "]), \"" + name + "\"" +
                               (deg ? ", degrees=True" : "") + ", scalar_first=True)"
                         : std::string("gimbal.matrix_to_euler(R") + (conj ? ".T" : "") + ", \"" +
                               name + "\"" + (deg ? ", degrees=True" : "") + ")";
    out.push_back({"gimbal Python", c + detail::numpy_index(lead)});
  }
  {  // gimbal CLI
    std::string c = "gimbal convert --from ";
    if (quat) {
      c += std::string("quat:") + (qo == QuaternionOrder::wxyz ? "wxyz" : "xyzw") +
           " --to euler:" + name + (deg ? " --deg " : " ") +
           (conj ? (qo == QuaternionOrder::wxyz ? "p0 -p1 -p2 -p3" : "-p0 -p1 -p2 p3")
                 : "p0 p1 p2 p3");
    } else {
      c += "matrix --to euler:" + name + (deg ? " --deg " : " ") +
           (conj ? "r11 r21 r31 r12 r22 r32 r13 r23 r33   # the transpose"
                 : "r11 r12 r13 r21 r22 r23 r31 r32 r33");
    }
    out.push_back({"gimbal CLI", c + detail::printed_note(lead, kNum, "#")});
  }
  {  // SciPy: same letters as gimbal; from_quat is scalar-last.
    std::string c =
        quat ? std::string("Rotation.from_quat(") +
                   (qo == QuaternionOrder::xyzw ? "[p0, p1, p2, p3]" : "[p1, p2, p3, p0]") + ")"
             : "Rotation.from_matrix(R)";
    if (conj) c += ".inv()";
    c += ".as_euler(\"" + name + "\"" + (deg ? ", degrees=True" : "") + ")" +
         detail::numpy_index(lead);
    out.push_back({"SciPy", c});
  }
  if (in) {  // Eigen: intrinsic only, axes as indices.
    const auto& ax = in->convention.axes;
    const std::string idx = detail::eigen_indices(in->convention);
    std::string m =
        quat ? "Eigen::Quaterniond(" + detail::wxyz_expression(qo, conj) + ").toRotationMatrix()"
             : std::string(conj ? "R.transpose()" : "R");
    std::string c = m + ".eulerAngles(" + idx + ")";
    if (deg) c += " * 180 / EIGEN_PI";
    const std::string order = detail::printed_note(*in, kNum);
    c += (order.empty() ? std::string("  //") : order + ";") +
         " first angle in [0, pi]: the same rotation, possibly the other solution";
    std::string s = "Eigen::EulerAngles<double, Eigen::EulerSystem";
    for (Axis a : ax) s += detail::axis_letter(a, true);
    s += ">(" + m + ").angles()";
    if (deg) s += " * 180 / EIGEN_PI";
    s += detail::printed_note(*in, kNum);
    out.push_back({"Eigen", c});
    out.push_back({"Eigen (unsupported EulerAngles)", s});
  }
  {  // transforms3d: 'r' + letters = intrinsic, 's' + letters = extrinsic; quaternions w first.
    const std::string axes = detail::transforms3d_axes(lead.convention);
    std::string c = quat ? "transforms3d.euler.quat2euler([" + detail::wxyz_expression(qo, conj) +
                               "], \"" + axes + "\")"
                         : std::string("transforms3d.euler.mat2euler(R") + (conj ? ".T" : "") +
                               ", \"" + axes + "\")";
    // mat2euler returns a tuple: an array for the unit change or the reordering.
    if (deg)
      c = "np.degrees(" + c + ")";
    else if (!lead.letter_order())
      c = "np.array(" + c + ")";
    out.push_back({"transforms3d", c + detail::numpy_index(lead)});
  }
  {  // ROS tf2: getRPY = extrinsic xyz, getEulerYPR = intrinsic ZYX.
    const IdentifyHypothesis* rpy = ex && ex->convention == Convention::rpy() ? ex : nullptr;
    const IdentifyHypothesis* ypr =
        in && in->convention == Convention::zyx_intrinsic() ? in : nullptr;
    if (rpy || ypr) {
      std::string m =
          quat ? "tf2::Matrix3x3(tf2::Quaternion(" + detail::xyzw_expression(qo, conj) + "))"
               : std::string("tf2::Matrix3x3(r11, r12, r13, r21, r22, r23, r31, r32, r33)") +
                     (conj ? ".transpose()" : "");
      static const char* const kRpy[3] = {"roll", "pitch", "yaw"};
      static const char* const kYpr[3] = {"yaw", "pitch", "roll"};
      const bool use_rpy = rpy && !(ypr && ypr->letter_order());  // the call in the printed order
      std::string c = use_rpy
                          ? m + ".getRPY(roll, pitch, yaw)" + detail::printed_note(*rpy, kRpy)
                          : m + ".getEulerYPR(yaw, pitch, roll)" + detail::printed_note(*ypr, kYpr);
      if (deg) c += "  (then to degrees)";
      out.push_back({"ROS tf2", c});
    } else {
      out.push_back({"ROS tf2",
                     "(tf2 has only getRPY = xyz and getEulerYPR = ZYX; use the matrix with "
                     "another library)"});
    }
  }
  return out;
}

/// Named software documented to print exactly this hypothesis (its own documentation): ROS
/// tf2 getRPY / getEulerYPR, SciPy as_euler, Eigen eulerAngles, transforms3d, three.js Euler.
[[nodiscard]] inline std::vector<std::string> named_software(const IdentifyGroup& g,
                                                             SampleKind kind) {
  std::vector<std::string> out;
  const bool quat = kind == SampleKind::quaternion;
  for (const IdentifyHypothesis& h : g.members) {
    if (h.jpl) continue;  // the peers below are all Hamilton
    const bool rad = h.unit == AngleUnit::radians;
    const bool xyzw = h.quaternion_order == QuaternionOrder::xyzw;
    const std::string name = h.convention.name();
    // three.js: Euler(x, y, z, order) keeps the angle about x in .x etc. whatever the order, and
    // its order 'ZYX' means R = Rz Ry Rx (intrinsic); radians; Quaternion(x, y, z, w); matrices'
    // .elements are column-major, i.e. the transpose of the row-major R.
    if (h.convention.is_intrinsic() && !h.convention.is_proper() && rad) {
      bool by_axis = true;
      for (std::size_t i = 0; i < 3; ++i)
        by_axis &= h.position[i] == std::uint8_t(h.convention.axes[i]);
      if (by_axis) {
        std::string order;
        for (Axis a : h.convention.axes) order += upper_letter(a);
        if (quat && xyzw && !h.transposed)
          out.push_back("three.js Euler().setFromQuaternion(new Quaternion(x, y, z, w), '" + order +
                        "') printed as (x, y, z)");
        else if (!quat)
          out.push_back(
              "three.js Euler().setFromRotationMatrix(m, '" + order +
              "') printed as (x, y, z), m given " +
              (h.transposed ? "as its column-major .elements" : "row-major (Matrix4.set order)"));
      }
    }
    if (!h.letter_order() || h.transposed) continue;
    if (quat && !xyzw) {
      if (rad)
        out.push_back("transforms3d euler.quat2euler(q, '" +
                      detail::transforms3d_axes(h.convention) + "'), q = (w, x, y, z)");
      out.push_back("SciPy Rotation.from_quat(q, scalar_first=True).as_euler('" + name + "'" +
                    (rad ? "" : ", degrees=True") + ") (SciPy >= 1.14)");
      if (h.convention.is_intrinsic() && rad)
        out.push_back("Eigen Quaterniond(w, x, y, z).toRotationMatrix().eulerAngles(" +
                      detail::eigen_indices(h.convention) + ") (first angle in [0, pi])");
      continue;
    }
    out.push_back(std::string("SciPy Rotation.") + (quat ? "from_quat(q)" : "from_matrix(R)") +
                  ".as_euler('" + name + "'" + (rad ? "" : ", degrees=True") + ")");
    if (!rad) continue;
    if (h.convention.is_intrinsic())
      out.push_back(std::string("Eigen ") +
                    (quat ? "Quaterniond::coeffs() order (x, y, z, w); " : "") + "eulerAngles(" +
                    detail::eigen_indices(h.convention) +
                    ") (first angle in [0, pi]) and EulerAngles<double, EulerSystem" + name + ">");
    if (!quat) {
      const std::string axes = detail::transforms3d_axes(h.convention);
      out.push_back("transforms3d euler.mat2euler(R, '" + axes + "')" +
                    (axes == "sxyz" ? " (its default axes)" : ""));
    }
    if (h.convention == Convention::rpy()) {
      out.push_back(
          std::string("ROS tf2 Matrix3x3::getRPY(roll, pitch, yaw)") +
          (quat ? " of tf2::Quaternion(x, y, z, w); tf_transformations.euler_from_quaternion"
                : ""));
    }
    if (h.convention == Convention::zyx_intrinsic())
      out.push_back(std::string("ROS tf2 Matrix3x3::getEulerYPR(yaw, pitch, roll)") +
                    (quat ? " of tf2::Quaternion(x, y, z, w)" : ""));
  }
  return out;
}

}  // namespace gimbal

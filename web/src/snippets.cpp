#include "snippets.hpp"

#include <charconv>
#include <cmath>

namespace gimbal::web {

namespace {

using cli::RepKind;

/// Shortest round-trip form, always with a '.', 'e' or "inf" so C++ and Python read a double;
/// -0 written 0.0 (the same rotation, and the page never shows -0).
std::string n(double v) {
  if (v == 0) v = 0;
  char buf[40];
  std::string s(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  return s;
}

std::string list(const double* v, std::size_t count, const char* sep = ", ") {
  std::string s;
  for (std::size_t i = 0; i < count; ++i) s += (i ? sep : "") + n(v[i]);
  return s;
}

std::string rows(const double* m, const char* open, const char* close, const char* between) {
  std::string s;
  for (int i = 0; i < 3; ++i)
    s += (i ? between : "") + std::string(open) + list(m + 3 * i, 3) + close;
  return s;
}

std::string cpp_axis(Axis a) {
  return std::string("Eigen::Vector3d::Unit") + static_cast<char>('X' + index(a)) + "()";
}

/// Radians as C++ / Python source: deg_to_rad(x) or np.radians(x) when the input is degrees.
std::string angle_cpp(double v, bool degrees) {
  return degrees ? "gimbal::deg_to_rad(" + n(v) + ")" : n(v);
}
std::string angle_py(double v, bool degrees) { return degrees ? "np.radians(" + n(v) + ")" : n(v); }

std::string cpp(const cli::Rep& from, const double* v, bool deg) {
  std::string s = "#include \"gimbal/gimbal.hpp\"\n";
  switch (from.kind) {
    case RepKind::euler:
      return s + "const gimbal::EulerAnglesd e{gimbal::Convention::parse(\"" +
             from.convention.name() + "\").value(),\n    " + angle_cpp(v[0], deg) + ", " +
             angle_cpp(v[1], deg) + ", " + angle_cpp(v[2], deg) +
             "};\nconst gimbal::Mat3d world_from_body = gimbal::to_matrix(e);\n";
    case RepKind::matrix:
      return s + "const gimbal::Mat3d world_from_body = gimbal::Mat3d::from_rows(\n    " +
             rows(v, "", "", ",\n    ") +
             ");\n// gimbal::is_rotation(world_from_body) says whether it is a rotation, and why "
             "not.\n";
    case RepKind::quat_wxyz:
      return s + "const gimbal::Quatd world_from_body = gimbal::Quatd::from_wxyz(" + list(v, 4) +
             ").normalized();\n";
    case RepKind::quat_xyzw:
      return s + "const gimbal::Quatd world_from_body = gimbal::Quatd::from_xyzw(" + list(v, 4) +
             ").normalized();\n";
    case RepKind::axisangle:
      return s +
             "const gimbal::Quatd world_from_body = gimbal::to_quaternion(\n    "
             "gimbal::AxisAngled{gimbal::Vec3d{{" +
             list(v, 3) + "}}, " + angle_cpp(v[3], deg) + "});\n";
    case RepKind::rotvec:
      return s +
             "const gimbal::Quatd world_from_body = "
             "gimbal::to_quaternion(gimbal::RotationVector(gimbal::Vec3d{{" +
             (deg ? angle_cpp(v[0], deg) + ", " + angle_cpp(v[1], deg) + ", " + angle_cpp(v[2], deg)
                  : list(v, 3)) +
             "}}));\n";
  }
  return s;
}

std::string python(const cli::Rep& from, const double* v, bool deg,
                   const cli::InputOptions& input) {
  std::string s = "import numpy as np\nimport gimbal\n";
  std::string policy;  // the page's input options, where they are not the module's defaults
  if (input.tolerance != kInputTolerance<double>) policy += ", tol=" + n(input.tolerance);
  if (input.orthonormalize) policy += ", orthonormalize=True";
  switch (from.kind) {
    case RepKind::euler:
      return s + "world_from_body = gimbal.euler_to_matrix([[" + list(v, 3) + "]], \"" +
             from.convention.name() + "\"" + (deg ? ", degrees=True" : "") + ")[0]\n";
    case RepKind::matrix:
      return s + "world_from_body = np.array([\n    " + rows(v, "[", "]", ",\n    ") + "])\n";
    // The module's quaternions are x y z w, as SciPy's, unless scalar_first=True.
    case RepKind::quat_wxyz:
      return s + "world_from_body = gimbal.quaternion_to_matrix([[" + list(v, 4) +
             "]], scalar_first=True" + policy + ")[0]  # w x y z\n";
    case RepKind::quat_xyzw:
      return s + "world_from_body = gimbal.quaternion_to_matrix([[" + list(v, 4) + "]]" + policy +
             ")[0]  # x y z w (the default)\n";
    case RepKind::axisangle:
      return s + "world_from_body = gimbal.axis_angle_to_matrix([" + list(v, 3) + "], " + n(v[3]) +
             (deg ? ", degrees=True" : "") + ")\n";
    case RepKind::rotvec:
      return s + "world_from_body = gimbal.rotvec_to_matrix([" + list(v, 3) + "]" +
             (deg ? ", degrees=True" : "") + ")\n";
  }
  return s;
}

/// A value as a command-line word: the CLI reads negative numbers as values.
std::string cli_command(const cli::Rep& from, const double* v, bool deg, const std::string& to,
                        const cli::InputOptions& input) {
  std::string s = "gimbal convert --from " + from.spelling;
  if (!to.empty()) s += " --to " + to;
  if (deg) s += " --deg";
  const bool checked = from.kind == RepKind::matrix || from.kind == RepKind::quat_wxyz ||
                       from.kind == RepKind::quat_xyzw;
  if (checked && input.tolerance != kInputTolerance<double>) {
    char buf[40];
    s += " --tol " + std::string(buf, std::to_chars(buf, buf + sizeof buf, input.tolerance).ptr);
  }
  if (checked && input.orthonormalize) s += " --orthonormalize";
  return s + " " + list(v, cli::value_count(from.kind), " ") + "\n";
}

/// The CLI command, and where the page's Euler output is not the CLI's (a non-Euler input
/// without `to`: the CLI shows rpy, the page `euler`), the command that prints the page's.
std::string cli_commands(const cli::Rep& from, const double* v, bool deg, const std::string& to,
                         const std::string& euler, const cli::InputOptions& input) {
  std::string s = cli_command(from, v, deg, to, input);
  if (to.empty() && from.kind != RepKind::euler && euler != "xyz")
    s += "# the Euler angles as the page shows them (the command above prints rpy):\n" +
         cli_command(from, v, deg, "euler:" + euler, input);
  return s;
}

std::string scipy(const cli::Rep& from, const double* v, bool deg) {
  std::string s = "import numpy as np\nfrom scipy.spatial.transform import Rotation\n";
  const std::string degrees = deg ? ", degrees=True" : "";
  switch (from.kind) {
    case RepKind::euler:
      return s + "rotation = Rotation.from_euler(\"" + from.convention.name() + "\", [" +
             list(v, 3) + "]" + degrees + ")\n";
    case RepKind::matrix:
      return s + "rotation = Rotation.from_matrix([\n    " + rows(v, "[", "]", ",\n    ") + "])\n";
    case RepKind::quat_wxyz:
      return s + "rotation = Rotation.from_quat([" + n(v[1]) + ", " + n(v[2]) + ", " + n(v[3]) +
             ", " + n(v[0]) + "])  # SciPy takes x y z w\n";
    case RepKind::quat_xyzw:
      return s + "rotation = Rotation.from_quat([" + list(v, 4) + "])  # x y z w\n";
    case RepKind::axisangle:
      return s + "axis = np.array([" + list(v, 3) +
             "])\nrotation = Rotation.from_rotvec(axis / np.linalg.norm(axis) * " +
             angle_py(v[3], deg) + ")\n";
    case RepKind::rotvec:
      return s + "rotation = Rotation.from_rotvec([" + list(v, 3) + "]" + degrees + ")\n";
  }
  return s;
}

std::string eigen(const cli::Rep& from, const double* v, bool deg) {
  std::string s = "#include <Eigen/Geometry>\n";
  const auto rad = [&](double x) { return deg ? "(" + n(x) + " * M_PI / 180)" : n(x); };
  switch (from.kind) {
    case RepKind::euler: {
      const Convention& c = from.convention;
      // Intrinsic: R = R_a1(t1) R_a2(t2) R_a3(t3); extrinsic: R = R_a3(t3) R_a2(t2) R_a1(t1).
      std::string f[3];
      for (std::size_t k = 0; k < 3; ++k)
        f[k] = "Eigen::AngleAxisd(" + rad(v[k]) + ", " + cpp_axis(c.axes[k]) + ")";
      const bool in = c.is_intrinsic();
      return s + "// " + c.name() +
             (in ? " (intrinsic): R = R1(t1) R2(t2) R3(t3)\n"
                 : " (extrinsic): R = R3(t3) R2(t2) R1(t1)\n") +
             "const Eigen::Matrix3d world_from_body =\n    (" + (in ? f[0] : f[2]) + " *\n     " +
             f[1] + " *\n     " + (in ? f[2] : f[0]) + ").toRotationMatrix();\n";
    }
    case RepKind::matrix:
      return s + "Eigen::Matrix3d world_from_body;\nworld_from_body <<\n    " +
             rows(v, "", "", ",\n    ") + ";\n";
    case RepKind::quat_wxyz:
      return s + "const Eigen::Quaterniond world_from_body = Eigen::Quaterniond(" + list(v, 4) +
             ").normalized();  // w x y z\n";
    case RepKind::quat_xyzw:
      return s + "const Eigen::Quaterniond world_from_body = Eigen::Quaterniond(" + n(v[3]) + ", " +
             list(v, 3) + ").normalized();  // Eigen's constructor takes w first\n";
    case RepKind::axisangle:
      return s + "const Eigen::AngleAxisd world_from_body(" + rad(v[3]) + ", Eigen::Vector3d(" +
             list(v, 3) + ").normalized());\n";
    case RepKind::rotvec:
      return s + "const Eigen::Vector3d r(" +
             (deg ? rad(v[0]) + ", " + rad(v[1]) + ", " + rad(v[2]) : list(v, 3)) +
             ");\nconst Eigen::AngleAxisd world_from_body(r.norm(), r.normalized());\n";
  }
  return s;
}

std::string transforms3d(const cli::Rep& from, const double* v, bool deg) {
  std::string s = "import numpy as np\n";
  switch (from.kind) {
    case RepKind::euler: {
      const Convention& c = from.convention;
      std::string axes = c.is_intrinsic() ? "r" : "s";
      for (Axis a : c.axes) axes += lower_letter(a);
      return s + "from transforms3d.euler import euler2mat\nworld_from_body = euler2mat(" +
             angle_py(v[0], deg) + ", " + angle_py(v[1], deg) + ", " + angle_py(v[2], deg) +
             ", axes=\"" + axes + "\")\n";
    }
    case RepKind::matrix:
      return s + "world_from_body = np.array([\n    " + rows(v, "[", "]", ",\n    ") + "])\n";
    case RepKind::quat_wxyz:
      return s + "from transforms3d.quaternions import quat2mat\nworld_from_body = quat2mat([" +
             list(v, 4) + "])  # w x y z\n";
    case RepKind::quat_xyzw:
      return s + "from transforms3d.quaternions import quat2mat\nworld_from_body = quat2mat([" +
             n(v[3]) + ", " + list(v, 3) + "])  # transforms3d takes w x y z\n";
    case RepKind::axisangle:
      return s + "from transforms3d.axangles import axangle2mat\nworld_from_body = axangle2mat([" +
             list(v, 3) + "], " + angle_py(v[3], deg) + ")\n";
    case RepKind::rotvec:
      return s + "from transforms3d.axangles import axangle2mat\nr = np.array([" + list(v, 3) +
             "])" + (deg ? "  # degrees\nr = np.radians(r)" : "") +
             "\nworld_from_body = axangle2mat(r, np.linalg.norm(r))\n";
  }
  return s;
}

std::string tf2(const cli::Rep& from, const double* v, bool deg, const Quatd& q, const Mat3d& R) {
  std::string s = "#include <tf2/LinearMath/Matrix3x3.h>\n#include <tf2/LinearMath/Quaternion.h>\n";
  const auto rad = [&](double x) { return deg ? "(" + n(x) + " * M_PI / 180)" : n(x); };
  if (from.kind == RepKind::euler) {
    const Convention& c = from.convention;
    if (c == Convention::rpy())
      return s + "tf2::Quaternion world_from_body;\nworld_from_body.setRPY(" + rad(v[0]) + ", " +
             rad(v[1]) + ", " + rad(v[2]) + ");  // roll, pitch, yaw\n";
    if (c == Convention::zyx_intrinsic())
      return s + "tf2::Matrix3x3 world_from_body;\nworld_from_body.setEulerYPR(" + rad(v[0]) +
             ", " + rad(v[1]) + ", " + rad(v[2]) + ");  // yaw, pitch, roll\n";
  }
  if (from.kind == RepKind::matrix)
    return s + "const tf2::Matrix3x3 world_from_body(\n    " + rows(R.m.data(), "", "", ",\n    ") +
           ");\n";
  const auto xyzw = q.to_xyzw();
  std::string why =
      "// tf2 has no constructor for this input; its quaternion (x y z w), from gimbal:\n";
  if (from.kind == RepKind::quat_wxyz || from.kind == RepKind::quat_xyzw)
    why = "// tf2 takes x y z w\n";
  return s + why + "const tf2::Quaternion world_from_body(" + list(xyzw.data(), 4) + ");\n";
}

}  // namespace

void write_snippets(Json& j, const cli::Rep& from, const double* values, bool degrees,
                    const Quatd& q, const Mat3d& R, const std::string& to, const std::string& euler,
                    const cli::InputOptions& input) {
  j.open('{');
  j.key("cpp").v(cpp(from, values, degrees));
  j.key("python").v(python(from, values, degrees, input));
  j.key("cli").v(cli_commands(from, values, degrees, to, euler, input));
  j.key("scipy").v(scipy(from, values, degrees));
  j.key("eigen").v(eigen(from, values, degrees));
  j.key("transforms3d").v(transforms3d(from, values, degrees));
  j.key("tf2").v(tf2(from, values, degrees, q, R));
  j.close('}');
}

}  // namespace gimbal::web

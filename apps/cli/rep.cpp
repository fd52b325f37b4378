#include "rep.hpp"

#include <cmath>
#include <limits>

#include "format.hpp"

namespace gimbal::cli {

std::optional<Rep> parse_rep(std::string_view text) {
  Rep rep;
  rep.spelling = std::string(text);
  if (text == "matrix")
    rep.kind = RepKind::matrix;
  else if (text == "quat" || text == "quat:wxyz")
    rep.kind = RepKind::quat_wxyz;
  else if (text == "quat:xyzw")
    rep.kind = RepKind::quat_xyzw;
  else if (text == "axisangle")
    rep.kind = RepKind::axisangle;
  else if (text == "rotvec")
    rep.kind = RepKind::rotvec;
  else if (text.substr(0, 6) == "euler:") {
    const auto conv = Convention::parse(text.substr(6));
    if (!conv) return std::nullopt;
    rep.kind = RepKind::euler;
    rep.convention = *conv;
    const std::string_view seq = text.substr(6);
    rep.preset = seq == "rpy" || seq == "ypr";
  } else {
    return std::nullopt;
  }
  return rep;
}

std::size_t value_count(RepKind kind) noexcept {
  switch (kind) {
    case RepKind::matrix:
      return 9;
    case RepKind::euler:
      return 3;
    case RepKind::rotvec:
      return 3;
    default:
      return 4;
  }
}

std::string value_names(const Rep& rep) {
  switch (rep.kind) {
    case RepKind::matrix:
      return "r11 r12 r13 r21 r22 r23 r31 r32 r33";
    case RepKind::euler: {
      std::string s;
      for (std::size_t i = 0; i < 3; ++i)
        s += std::string(i ? " " : "") + "a" + std::to_string(i + 1) + "(" +
             lower_letter(rep.convention.axes[i]) + ")";
      return s;
    }
    case RepKind::quat_wxyz:
      return "w x y z";
    case RepKind::quat_xyzw:
      return "x y z w";
    case RepKind::axisangle:
      return "x y z angle";
    default:
      return "x y z";
  }
}

std::string angle_name(const Convention& conv, std::size_t i) {
  if (conv.is_proper()) {
    static const char* const greek[] = {"alpha", "beta", "gamma"};
    return greek[i];
  }
  const char letter = lower_letter(conv.axes[i]);
  return letter == 'x' ? "roll" : letter == 'y' ? "pitch" : "yaw";
}

std::vector<std::string> output_names(const Rep& rep, bool degrees) {
  const std::string unit = degrees ? "_deg" : "_rad";
  switch (rep.kind) {
    case RepKind::matrix:
      return {"r11", "r12", "r13", "r21", "r22", "r23", "r31", "r32", "r33"};
    case RepKind::euler:
      return {angle_name(rep.convention, 0) + unit, angle_name(rep.convention, 1) + unit,
              angle_name(rep.convention, 2) + unit};
    case RepKind::quat_wxyz:
      return {"qw", "qx", "qy", "qz"};
    case RepKind::quat_xyzw:
      return {"qx", "qy", "qz", "qw"};
    case RepKind::axisangle:
      return {"axis_x", "axis_y", "axis_z", "angle" + unit};
    case RepKind::rotvec:
      return {"rotvec_x" + unit, "rotvec_y" + unit, "rotvec_z" + unit};
  }
  return {};
}

std::string rep_help() {
  return "REP (representation of a rotation; numbers in this order):\n"
         "  matrix      9 numbers, row-major: r11 r12 r13 r21 r22 r23 r31 r32 r33\n"
         "  euler:SEQ   3 angles a1 a2 a3 in the order of the letters of SEQ:\n"
         "              ZYX, XYZ, ZXZ, ... intrinsic (upper case, rotating axes, as SciPy)\n"
         "              zyx, xyz, zxz, ... extrinsic (lower case, fixed axes, as SciPy)\n"
         "              rzyx, sxyz, ...    transforms3d (r = rotating/intrinsic, s = "
         "static/extrinsic)\n"
         "              rpy (= xyz: roll pitch yaw), ypr (= ZYX)\n"
         "              `gimbal conventions` lists all 24\n"
         "  quat        4 numbers w x y z (Hamilton, scalar first; also quat:wxyz)\n"
         "  quat:xyzw   4 numbers x y z w (scalar last, as SciPy and ROS)\n"
         "  axisangle   4 numbers x y z angle (any non-zero axis, normalised)\n"
         "  rotvec      3 numbers x y z = unit axis * angle\n"
         "Angles are radians, or degrees with --deg (rotvec too: axis * angle in degrees).\n";
}

const Mat3d& Rotation::matrix() {
  if (!has_matrix) {
    R = source == RepKind::euler ? to_matrix(euler) : to_matrix(q);
    has_matrix = true;
  }
  return R;
}

const Quatd& Rotation::quaternion() {
  if (!has_quaternion) {
    q = source == RepKind::euler ? to_quaternion(euler) : to_quaternion(R);
    has_quaternion = true;
  }
  return q;
}

namespace {

std::string g(double v) { return format_double(v, 3); }

/// A --tol value that accepts a deviation `d`: d rounded up to two significant digits.
std::string accepting_tolerance(double d) {
  const double scale = std::pow(10.0, std::floor(std::log10(d)) - 1);
  return format_double(std::ceil(d / scale * (1 - 1e-12)) * scale, 2);
}

bool read_quaternion(const Quatd& raw, const InputOptions& options, Rotation& out,
                     InputProblem& problem) {
  const double n = raw.norm();
  if (!(n > 0)) {
    problem.message = "the zero quaternion is not a rotation";
    return false;
  }
  if (!std::isfinite(n)) {
    problem.message = "quaternion too large to normalise";
    return false;
  }
  const double off = std::abs(n - 1);
  if (off > options.tolerance) {
    if (!options.orthonormalize) {
      problem.message =
          "not a unit quaternion: | |q| - 1 | = " + g(off) + " > tolerance " +
          g(options.tolerance) + " (norm " + format_double(n, 17) + "); " +
          (off <= 1 ? "--tol " + accepting_tolerance(off) + " accepts it (normalised), "
                    : std::string()) +
          "--orthonormalize normalises it";
      return false;
    }
    problem.replaced = true;
    problem.replaced_by = off;
  }
  out.q = raw.normalized().canonical();
  out.has_quaternion = true;
  return true;
}

}  // namespace

bool read_rotation(const Rep& rep, const double* v, const InputOptions& options, Rotation& out,
                   InputProblem& problem) {
  out.source = rep.kind;
  out.has_matrix = out.has_quaternion = false;
  const auto angle = [&](double a) { return options.degrees ? deg_to_rad(a) : a; };
  switch (rep.kind) {
    case RepKind::matrix: {
      const Mat3d M = Mat3d::from_rows(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]);
      // The measures only: the policy (InputOptions) is applied here, not is_rotation's.
      const auto check = is_rotation(M, std::numeric_limits<double>::infinity());
      if (check.defect == RotationDefect::non_finite) {
        problem.message = std::string("not a rotation: ") + check.reason();
        return false;
      }
      if (!(check.determinant > 0)) {
        problem.message = "not a rotation: det = " + format_double(check.determinant, 6) +
                          " <= 0 (" + (check.determinant < 0 ? "a reflection" : "singular") +
                          "; max |M^T M - I| = " + g(check.orthogonality_error) +
                          "); neither --tol nor --orthonormalize accepts a matrix with det <= 0";
        return false;
      }
      const double det_off = std::abs(check.determinant - 1);
      const double off = std::fmax(check.orthogonality_error, det_off);
      if (!(off <= options.tolerance)) {
        if (!options.orthonormalize) {
          // A --tol that accepts it only where that is still a rotation with noise (<= 1).
          const std::string tol_hint =
              off <= 1 ? "--tol " + accepting_tolerance(off) + " accepts it as it is, " : "";
          problem.message = "not a rotation: max |M^T M - I| = " + g(check.orthogonality_error) +
                            ", |det M - 1| = " + g(det_off) + " > tolerance " +
                            g(options.tolerance) + "; " + tol_hint +
                            "--orthonormalize replaces it by the nearest rotation";
          return false;
        }
        out.R = nearest_rotation(M);
        problem.replaced = true;
        problem.replaced_by = frobenius_distance(M, out.R);
      } else {
        out.R = M;
      }
      out.has_matrix = true;
      return true;
    }
    case RepKind::euler:
      out.euler = EulerAnglesd{rep.convention, angle(v[0]), angle(v[1]), angle(v[2])};
      return true;
    case RepKind::quat_wxyz:
      return read_quaternion(Quatd::from_wxyz(v[0], v[1], v[2], v[3]), options, out, problem);
    case RepKind::quat_xyzw:
      return read_quaternion(Quatd::from_xyzw(v[0], v[1], v[2], v[3]), options, out, problem);
    case RepKind::axisangle: {
      const AxisAngled aa{Vec3d{{v[0], v[1], v[2]}}, angle(v[3])};
      const double n = norm(aa.axis);
      if (!(n > 0) || !std::isfinite(n)) {
        problem.message = n > 0 ? "axis too large to normalise" : "the axis is the zero vector";
        return false;
      }
      out.q = to_quaternion(aa);
      out.has_quaternion = true;
      return true;
    }
    case RepKind::rotvec: {
      const Vec3d r{{angle(v[0]), angle(v[1]), angle(v[2])}};
      if (!std::isfinite(norm(r))) {
        problem.message = "rotation vector too large";
        return false;
      }
      out.q = to_quaternion(RotationVector(r));
      out.has_quaternion = true;
      return true;
    }
  }
  return false;
}

EulerSolution<double> euler_solution(Rotation& rotation, const Convention& conv,
                                     const EulerOutputOptions& options) {
  EulerOptions<double> o;
  o.split = options.split;
  return to_euler(rotation.matrix(), conv, o);
}

std::size_t output_values(const Rep& to, Rotation& rotation, bool degrees,
                          const EulerOutputOptions& euler_options, double* out,
                          EulerSolution<double>* solution) {
  const auto angle = [&](double a) { return degrees ? rad_to_deg(a) : a; };
  switch (to.kind) {
    case RepKind::matrix: {
      const Mat3d& R = rotation.matrix();
      for (std::size_t k = 0; k < 9; ++k) out[k] = R.m[k];
      return 9;
    }
    case RepKind::euler: {
      const auto s = euler_solution(rotation, to.convention, euler_options);
      if (solution) *solution = s;
      const EulerAnglesd& e = euler_options.alternate ? s.alternate : s.angles;
      out[0] = angle(e.first);
      out[1] = angle(e.second);
      out[2] = angle(e.third);
      return 3;
    }
    case RepKind::quat_wxyz:
    case RepKind::quat_xyzw: {
      const auto a = to.kind == RepKind::quat_wxyz ? rotation.quaternion().to_wxyz()
                                                   : rotation.quaternion().to_xyzw();
      for (std::size_t k = 0; k < 4; ++k) out[k] = a[k];
      return 4;
    }
    case RepKind::axisangle: {
      const AxisAngled aa = to_axis_angle(rotation.quaternion());
      out[0] = aa.axis[0];
      out[1] = aa.axis[1];
      out[2] = aa.axis[2];
      out[3] = angle(aa.angle);
      return 4;
    }
    case RepKind::rotvec: {
      const Vec3d r = to_rotation_vector(rotation.quaternion()).vector();
      out[0] = angle(r[0]);
      out[1] = angle(r[1]);
      out[2] = angle(r[2]);
      return 3;
    }
  }
  return 0;
}

std::string describe_convention(const Convention& conv) {
  std::string s = conv.name() + (conv.is_intrinsic() ? " (intrinsic" : " (extrinsic");
  s += conv.is_proper() ? ", proper Euler: R = " : ", Tait-Bryan: R = ";
  const auto term = [&](std::size_t i) {
    return std::string("R") + lower_letter(conv.axes[i]) + "(a" + std::to_string(i + 1) + ")";
  };
  s += conv.is_intrinsic() ? term(0) + " " + term(1) + " " + term(2)
                           : term(2) + " " + term(1) + " " + term(0);
  return s + ")";
}

}  // namespace gimbal::cli

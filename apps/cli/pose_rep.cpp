#include "pose_rep.hpp"

#include <cmath>

#include "format.hpp"

namespace gimbal::cli {

bool looks_like_pose_rep(std::string_view text) noexcept {
  return text == "matrix4" || text.substr(0, 5) == "pose:" || text.substr(0, 8) == "dualquat" ||
         text.substr(0, 5) == "twist";
}

std::optional<PoseRep> parse_pose_rep(std::string_view text) {
  PoseRep rep;
  rep.spelling = std::string(text);
  if (text == "matrix4") {
    rep.kind = PoseKind::matrix4;
  } else if (text == "dualquat" || text == "dualquat:wxyz" || text == "dualquat:xyzw") {
    rep.kind = PoseKind::dualquat;
    rep.order = text == "dualquat:xyzw" ? QuaternionOrder::xyzw : QuaternionOrder::wxyz;
  } else if (text == "twist" || text == "twist:omega_v" || text == "twist:v_omega") {
    rep.kind = PoseKind::twist;
    rep.twist_order = text == "twist:v_omega" ? TwistOrder::v_omega : TwistOrder::omega_v;
  } else if (text.substr(0, 9) == "pose:xyz+") {
    const auto r = parse_rep(text.substr(9));
    if (!r) return std::nullopt;
    rep.kind = PoseKind::translation_rotation;
    rep.rotation = *r;
  } else {
    return std::nullopt;
  }
  return rep;
}

std::size_t pose_value_count(const PoseRep& rep) noexcept {
  switch (rep.kind) {
    case PoseKind::matrix4:
      return 16;
    case PoseKind::translation_rotation:
      return 3 + value_count(rep.rotation.kind);
    case PoseKind::dualquat:
      return 8;
    default:
      return 6;
  }
}

bool accepts_count(const PoseRep& rep, std::size_t n) noexcept {
  return n == pose_value_count(rep) || (rep.kind == PoseKind::matrix4 && n == 12);
}

std::string pose_value_names(const PoseRep& rep) {
  switch (rep.kind) {
    case PoseKind::matrix4:
      return "m11 m12 m13 m14 m21 ... m34 [m41 m42 m43 m44] (row-major; 12 or 16)";
    case PoseKind::translation_rotation:
      return "x y z " + value_names(rep.rotation);
    case PoseKind::dualquat:
      return rep.order == QuaternionOrder::wxyz ? "rw rx ry rz dw dx dy dz"
                                                : "rx ry rz rw dx dy dz dw";
    default:
      return rep.twist_order == TwistOrder::omega_v ? "wx wy wz vx vy vz" : "vx vy vz wx wy wz";
  }
}

std::vector<std::string> pose_output_names(const PoseRep& rep, bool degrees) {
  std::vector<std::string> names;
  switch (rep.kind) {
    case PoseKind::matrix4:
      for (int i = 1; i <= 4; ++i)
        for (int j = 1; j <= 4; ++j) names.push_back("m" + std::to_string(i) + std::to_string(j));
      return names;
    case PoseKind::translation_rotation: {
      names = {"tx", "ty", "tz"};
      const auto r = output_names(rep.rotation, degrees);
      names.insert(names.end(), r.begin(), r.end());
      return names;
    }
    case PoseKind::dualquat:
      return rep.order == QuaternionOrder::wxyz
                 ? std::vector<std::string>{"rw", "rx", "ry", "rz", "dw", "dx", "dy", "dz"}
                 : std::vector<std::string>{"rx", "ry", "rz", "rw", "dx", "dy", "dz", "dw"};
    default:
      return rep.twist_order == TwistOrder::omega_v
                 ? std::vector<std::string>{"wx_rad", "wy_rad", "wz_rad", "vx", "vy", "vz"}
                 : std::vector<std::string>{"vx", "vy", "vz", "wx_rad", "wy_rad", "wz_rad"};
  }
}

std::string pose_rep_help() {
  return "POSE (representation of a pose x_parent = R x_child + t; docs/poses.md):\n"
         "  matrix4          16 numbers, row-major [R t; 0 0 0 1] (12: the top three rows)\n"
         "  pose:xyz+REP     3 numbers x y z, then the rotation in any REP: pose:xyz+quat,\n"
         "                   pose:xyz+quat:xyzw, pose:xyz+euler:SEQ, pose:xyz+rotvec, ...\n"
         "  dualquat         8 numbers: real part w x y z, then dual part w x y z (q_d = t q_r / "
         "2);\n"
         "                   dualquat:xyzw: each part x y z w (as SciPy's as_dual_quat)\n"
         "  twist            6 numbers: exponential coordinates omega (rotation vector, "
         "radians), v\n"
         "                   (SciPy's as_exp_coords); twist:v_omega: v first (Sophus, manif)\n";
}

namespace {

std::string g(double v) { return format_double(v, 3); }

/// The remedy for a 4x4 matrix whose bottom row is not 0 0 0 1: a transposed (column-major)
/// pose has its translation there and zeros in the last column.
std::string bottom_row_hint(const double* v, double tol) {
  const bool last_column_zero =
      std::abs(v[3]) <= tol && std::abs(v[7]) <= tol && std::abs(v[11]) <= tol;
  if (last_column_zero && std::abs(v[15] - 1) <= tol)
    return "it looks column-major (the translation in the bottom row, 0 0 0 in the last "
           "column): transpose it (write it row by row)";
  return "a 4x4 pose ends in 0 0 0 1: is it transposed (column-major) or projective?";
}

}  // namespace

bool read_pose(const PoseRep& rep, const double* v, std::size_t n, const InputOptions& options,
               Posed& out, InputProblem& problem) {
  for (std::size_t k = 0; k < n; ++k)
    if (!std::isfinite(v[k])) {
      const std::vector<std::string> names = pose_output_names(rep, options.degrees);
      problem.message = "value " + std::to_string(k + 1) +
                        (k < names.size() ? " (" + names[k] + ")" : std::string()) + " is " +
                        format_double(v[k]) + ": a pose has finite entries";
      return false;
    }
  Rotation rotation;
  switch (rep.kind) {
    case PoseKind::matrix4: {
      if (n == 16)
        for (int j = 0; j < 4; ++j) {
          const double e = std::abs(v[12 + j] - (j == 3 ? 1.0 : 0.0));
          if (!(e <= options.tolerance)) {
            problem.message = "not a rigid transform: bottom row entry m4" + std::to_string(j + 1) +
                              " = " + format_double(v[12 + j], 6) + " should be " +
                              (j == 3 ? "1" : "0") + " (off by " + g(e) + " > tolerance " +
                              g(options.tolerance) + "); " + bottom_row_hint(v, options.tolerance);
            return false;
          }
        }
      const double block[9] = {v[0], v[1], v[2], v[4], v[5], v[6], v[8], v[9], v[10]};
      if (!read_rotation(Rep{RepKind::matrix, {}, "matrix", false}, block, options, rotation,
                         problem)) {
        problem.message = "rotation block (m11..m33): " + problem.message;
        return false;
      }
      out = Posed(rotation.matrix(), Vec3d{{v[3], v[7], v[11]}});
      return true;
    }
    case PoseKind::translation_rotation:
      if (!read_rotation(rep.rotation, v + 3, options, rotation, problem)) return false;
      out = Posed(rotation.matrix(), Vec3d{{v[0], v[1], v[2]}});
      return true;
    case PoseKind::dualquat: {
      const Rep real{rep.order == QuaternionOrder::wxyz ? RepKind::quat_wxyz : RepKind::quat_xyzw,
                     {},
                     "dualquat real part",
                     false};
      if (!read_rotation(real, v, options, rotation, problem)) {
        problem.message = "real part: " + problem.message;
        return false;
      }
      DualQuatd d = DualQuatd::from(rep.order, v);
      const double n2 = d.real.squared_norm();
      const double dot = dual_orthogonality_error(d) / n2;
      const double scale = 1 + d.dual.norm() / std::sqrt(n2);
      if (!(std::abs(dot) <= options.tolerance * scale) && !options.orthonormalize) {
        problem.message = "not a unit dual quaternion: real . dual = " + g(dot) +
                          " (the parts must be orthogonal) > tolerance " +
                          g(options.tolerance * scale) +
                          "; --orthonormalize projects the dual part";
        return false;
      }
      const Quatd r = d.real;
      d.dual = Quatd::from_wxyz(d.dual.w() - dot * r.w(), d.dual.x() - dot * r.x(),
                                d.dual.y() - dot * r.y(), d.dual.z() - dot * r.z());
      out = to_pose(d);
      return true;
    }
    default:
      out = se3_exp(Twistd::from(rep.twist_order, v));
      return true;
  }
}

std::size_t pose_output_values(const PoseRep& rep, const Posed& pose, bool degrees,
                               const EulerOutputOptions& euler, double* out) {
  switch (rep.kind) {
    case PoseKind::matrix4: {
      const auto m = to_matrix4(pose, MatrixLayout::row_major);
      for (std::size_t k = 0; k < 16; ++k) out[k] = m[k];
      return 16;
    }
    case PoseKind::translation_rotation: {
      for (int k = 0; k < 3; ++k) out[k] = pose.translation()[k];
      Rotation rotation;
      rotation.source = RepKind::matrix;
      rotation.R = pose.rotation();
      rotation.has_matrix = true;
      return 3 + output_values(rep.rotation, rotation, degrees, euler, out + 3);
    }
    case PoseKind::dualquat: {
      DualQuatd d = to_dual_quaternion(pose);
      d.store(rep.order, out);
      return 8;
    }
    default:
      se3_log(pose).store(rep.twist_order, out);
      return 6;
  }
}

}  // namespace gimbal::cli

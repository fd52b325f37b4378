#include "pose_frames.hpp"

#include <cmath>
#include <cstddef>

#include "format.hpp"    // apps/cli: format_double
#include "pose_rep.hpp"  // apps/cli: parse_pose_rep, pose_output_values

namespace gimbal::web {

namespace {

/// `key` (as displayed, each value rounded in the group of scale scales[i]) and `key_full`.
void scaled_texts(Json& j, const Display& d, const double* v, const double* scales, std::size_t n) {
  j.key("cells").open('[');
  for (std::size_t i = 0; i < n; ++i) j.v(shown(v[i], scales[i], d));
  j.close(']');
  j.key("cells_full").open('[');
  for (std::size_t i = 0; i < n; ++i) j.v(cli::format_double(v[i], 0));
  j.close(']');
}

/// Sets scales[first .. first + n) to the group scale of v[first .. first + n).
void group(const double* v, double* scales, std::size_t first, std::size_t n) {
  const double s = group_scale(v + first, n);
  for (std::size_t i = first; i < first + n; ++i) scales[i] = s;
}

}  // namespace

std::string read_frames(const std::string& ff, const std::string& tf, PageFrames& out,
                        std::string& field) {
  out = PageFrames{};
  if (ff.empty() && tf.empty()) return "";
  if (ff.empty() || tf.empty()) {
    field = ff.empty() ? "ff" : "tf";
    return std::string(ff.empty() ? "\"Output frames\" needs \"Input frames\" too"
                                  : "\"Input frames\" needs \"Output frames\" too") +
           " (the frames the rotation is rewritten from and to; e.g. enu:flu to ned:frd)";
  }
  out.from = FramePair::parse(ff);
  if (!out.from) {
    field = "ff";
    return "input frames: " + frame_pair_parse_error(ff);
  }
  out.to = FramePair::parse(tf);
  if (!out.to) {
    field = "tf";
    return "output frames: " + frame_pair_parse_error(tf);
  }
  const FrameChange<double> c = frame_change<double>(*out.from, *out.to);
  if (!c) {
    field = c.defect == FrameChangeDefect::from_mixed_handedness ? "ff" : "tf";
    return out.from->name() + " to " + out.to->name() + ": " + c.reason();
  }
  out.change = c;
  out.back = frame_change<double>(*out.to, *out.from);
  return "";
}

void change_rotation(const FrameChange<double>& c, cli::Rotation& rotation) {
  const bool quat_input =
      rotation.source == cli::RepKind::quat_wxyz || rotation.source == cli::RepKind::quat_xyzw;
  if (quat_input) {
    rotation.q = change_frame(c, rotation.quaternion());
    rotation.has_quaternion = true;
    rotation.has_matrix = false;
    return;
  }
  rotation.R = change_frame(c, rotation.matrix());
  rotation.has_matrix = true;
  rotation.has_quaternion = false;
  rotation.source = cli::RepKind::matrix;
}

void pose_outputs_member(Json& j, const Display& d, const Posed& pose, bool degrees,
                         const cli::EulerOutputOptions& euler) {
  struct Item {
    const char* rep;
    const char* label;
  };
  const Item items[] = {
      {"matrix4", "4x4 matrix [R p; 0 0 0 1] (rows; x_parent = R x_child + p)"},
      {"pose:xyz+quat", "Translation x y z + quaternion w x y z"},
      {"dualquat", "Unit dual quaternion: real part w x y z, dual part w x y z (q_d = p q_r / 2)"},
      {"twist", "Twist (exponential coordinates): omega x y z (rad), v x y z"},
  };
  j.key("pose_outputs").open('[');
  for (const Item& item : items) {
    const auto rep = cli::parse_pose_rep(item.rep);
    double v[16];
    const std::size_t n = cli::pose_output_values(*rep, pose, degrees, euler, v);
    double scales[16];
    switch (rep->kind) {
      case cli::PoseKind::matrix4: {
        // The rotation block is one group, the translation column another, the bottom row 1.
        const double R[9] = {v[0], v[1], v[2], v[4], v[5], v[6], v[8], v[9], v[10]};
        const double t[3] = {v[3], v[7], v[11]};
        const double sr = group_scale(R, 9), st = group_scale(t, 3);
        for (std::size_t i = 0; i < 16; ++i) scales[i] = i >= 12 ? 1.0 : i % 4 == 3 ? st : sr;
        break;
      }
      case cli::PoseKind::translation_rotation:
        group(v, scales, 0, 3);
        group(v, scales, 3, n - 3);
        break;
      case cli::PoseKind::dualquat:
        group(v, scales, 0, 4);
        group(v, scales, 4, 4);
        break;
      default:
        group(v, scales, 0, 3);
        group(v, scales, 3, 3);
        break;
    }
    j.open('{');
    j.key("rep").v(item.rep);
    j.key("label").v(item.label);
    j.key("values").nums(v, n);
    scaled_texts(j, d, v, scales, n);
    j.close('}');
  }
  j.close(']');
}

void pose_scene_members(Json& j, const Posed& pose, const PageFrames& frames) {
  const Vec3d& p = pose.translation();
  const double length = norm(p);
  const double k = length > kShownLength ? kShownLength / length : 1.0;
  j.key("p").nums(p.v.data(), 3);
  const double shown_p[3] = {k * p[0], k * p[1], k * p[2]};
  j.key("p_shown").nums(shown_p, 3);
  j.key("p_scaled").v(k < 1);
  j.key("world_labels").open('[');
  if (frames.change)
    for (char c : frames.to->world.letters_name()) j.v(std::string(1, c));
  j.close(']');
  j.key("body_labels").open('[');
  if (frames.change)
    for (char c : frames.to->body.letters_name()) j.v(std::string(1, c));
  j.close(']');
}

std::string pose_words(const Posed& pose, const PageFrames& frames) {
  std::string s;
  const Vec3d& p = pose.translation();
  const Display three{3, false};
  if (frames.change)
    s += " Frames: input " + frames.from->name() + ", shown in " + frames.to->name() +
         " (world axes x y z point " + frames.to->world.letters_name() + ", body axes n o a " +
         frames.to->body.letters_name() + ").";
  if (p[0] != 0 || p[1] != 0 || p[2] != 0) {
    const double scale = group_scale(p.v.data(), 3);
    s += " The body frame is moved by p = (" + shown(p[0], scale, three) + ", " +
         shown(p[1], scale, three) + ", " + shown(p[2], scale, three) + "), drawn as the arrow p" +
         (norm(p) > kShownLength ? " (scaled down to fit the view)" : "") + ".";
  }
  return s;
}

}  // namespace gimbal::web

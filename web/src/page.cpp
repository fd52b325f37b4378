#include "page.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "display.hpp"  // the page's number formatting (shown, measure)
#include "format.hpp"   // apps/cli: format_double, the CLI's text numbers
#include "identify_panel.hpp"
#include "json.hpp"
#include "paste.hpp"
#include "pose_frames.hpp"
#include "rep.hpp"  // apps/cli: parse_rep, read_rotation, output_values
#include "snippets.hpp"

namespace gimbal::web {

namespace {

using cli::Rep;
using cli::RepKind;

using Fields = std::map<std::string, std::string, std::less<>>;

Fields split_fields(std::string_view request) {
  Fields f;
  while (!request.empty()) {
    const std::size_t end = request.find('\x1f');
    const std::string_view field = request.substr(0, end);
    const std::size_t eq = field.find('=');
    if (eq != std::string_view::npos)
      f[std::string(field.substr(0, eq))] = std::string(field.substr(eq + 1));
    if (end == std::string_view::npos) break;
    request.remove_prefix(end + 1);
  }
  return f;
}

std::string get(const Fields& f, std::string_view key, std::string fallback = {}) {
  const auto it = f.find(key);
  return it == f.end() ? fallback : it->second;
}

/// A number field of the request that the page itself writes (not user text); a fallback when
/// missing or unreadable.
double number(const Fields& f, std::string_view key, double fallback) {
  const std::string s = get(f, key);
  if (s.empty()) return fallback;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && std::isfinite(v) ? v : fallback;
}

/// The page state read from the request.
struct State {
  Rep from;
  std::optional<Rep> to;
  bool degrees = false;
  cli::InputOptions input;
  cli::EulerOutputOptions euler;
  Display display;
  /// The Euler output's convention when neither `to` nor the input is Euler angles: the last
  /// one the page showed (the fragment's `euler`), else the tutorial's ZYX.
  Convention fallback = Convention::zyx_intrinsic();
  std::string values;
  /// The pose shown (the input rotation with the translation p, in the output frames) and the
  /// change of frames (none without `ff` and `tf`).
  Posed pose;
  PageFrames frames;
};

const char* units(bool degrees) { return degrees ? "deg" : "rad"; }

double shown_angle(const State& st, double radians) {
  return st.degrees ? rad_to_deg(radians) : radians;
}

/// One value alone (an angle in a sentence), as displayed.
std::string cell(const State& st, double v) { return shown(v, st.display); }

/// The members `key` (the values as displayed, a group of scale `scale`) and `key_full` (at
/// full precision: what the page copies).
void texts(Json& j, std::string_view key, const State& st, const double* v, std::size_t n,
           double scale) {
  j.key(key).open('[');
  for (std::size_t i = 0; i < n; ++i) j.v(shown(v[i], scale, st.display));
  j.close(']');
  j.key(std::string(key) + "_full").open('[');
  for (std::size_t i = 0; i < n; ++i) j.v(cli::format_double(v[i], 0));
  j.close(']');
}

/// A group of its own.
void texts(Json& j, std::string_view key, const State& st, const double* v, std::size_t n) {
  texts(j, key, st, v, n, group_scale(v, n));
}

/// A measure (distance, error, bound): `key` the number, `key_text` as displayed.
void measure_member(Json& j, std::string_view key, const State& st, double v) {
  j.key(key).v(v);
  j.key(std::string(key) + "_text").v(measure(v, st.display));
}

void matrix_member(Json& j, std::string_view name, const State& st, const Mat3d& M) {
  j.key(name).open('{');
  j.key("values").nums(M.m.data(), 9);
  texts(j, "cells", st, M.m.data(), 9);
  j.close('}');
}

Convention shown_convention(const State& st) {
  if (st.to && st.to->kind == RepKind::euler) return st.to->convention;
  return st.from.kind == RepKind::euler ? st.from.convention : st.fallback;
}

std::string rep_name(const Rep& r) {
  switch (r.kind) {
    case RepKind::matrix:
      return "matrix";
    case RepKind::euler:
      return "euler:" + r.convention.name();
    case RepKind::quat_wxyz:
      return "quat";
    case RepKind::quat_xyzw:
      return "quat:xyzw";
    case RepKind::axisangle:
      return "axisangle";
    case RepKind::rotvec:
      return "rotvec";
  }
  return "";
}

/// The CLI's text label of each section (apps/cli/convert.cpp, text_section).
std::string label(const Rep& r, const State& st) {
  const std::string unit_word = st.degrees ? "degrees" : "radians";
  switch (r.kind) {
    case RepKind::matrix:
      return "Rotation matrix (rows r11 r12 r13 / r21 r22 r23 / r31 r32 r33)";
    case RepKind::euler:
      return "Euler angles " + cli::describe_convention(r.convention) + ", " + unit_word;
    case RepKind::quat_wxyz:
      return "Quaternion w x y z (Hamilton, w >= 0)";
    case RepKind::quat_xyzw:
      return "Quaternion x y z w (Hamilton, w >= 0)";
    case RepKind::axisangle:
      return "Axis-angle (unit axis x y z, angle in " + unit_word +
             (st.degrees ? ", in [0, 180])" : ", in [0, pi])");
    case RepKind::rotvec:
      return "Rotation vector (axis * angle, " + unit_word + ")";
  }
  return "";
}

/// At or near gimbal lock: the combination that is (well) determined (apps/cli/convert.cpp).
LockCombination near_lock_combination(const EulerSolution<double>& s, const Mat3d& R,
                                      const Convention& conv) {
  if (s.gimbal_lock) return s.determined;
  if (!(s.lock_distance < cli::kNearLockDistance)) return LockCombination::none;
  EulerOptions<double> wide;
  wide.lock_tolerance = cli::kNearLockDistance;
  return to_euler(R, conv, wide).determined;
}

/// The Euler output: both solutions, the lock state and the CLI's note, in words.
void euler_member(Json& j, const State& st, cli::Rotation& rotation, const Convention& conv) {
  const Rep rep{RepKind::euler, conv, {}};
  double v[3];
  EulerSolution<double> sol;
  cli::EulerOutputOptions eo = st.euler;
  eo.alternate = false;
  cli::output_values(rep, rotation, st.degrees, eo, v, &sol);
  const double alt[3] = {shown_angle(st, sol.alternate.first),
                         shown_angle(st, sol.alternate.second),
                         shown_angle(st, sol.alternate.third)};
  const Mat3d& R = rotation.matrix();
  const LockCombination c = near_lock_combination(sol, R, conv);
  const std::string comb = c == LockCombination::sum ? "a1 + a3" : "a1 - a3";
  const std::string dist = conv.is_proper() ? "|sin a2|" : "|cos a2|";
  const std::string u = units(st.degrees);
  std::string note;
  if (sol.gimbal_lock) {
    const bool third = st.euler.split == LockSplit::third_zero;
    const std::string value = cell(st, shown_angle(st, sol.determined_angle)) + " " + u;
    note = "Gimbal lock: a2 = " + cell(st, v[1]) + " " + u + " (lock distance " + dist + " = " +
           measure(sol.lock_distance, st.display) +
           " <= " + cli::format_double(kLockTolerance<double>, 3) + "). The matrix fixes only " +
           comb + " (first " + (c == LockCombination::sum ? "plus" : "minus") +
           " third angle) = " + value +
           ". Split: " + (third ? "a3 (third) set to 0" : "a1 (first) set to 0") +
           "; every a1, a3 with " + comb + " = " + value + " gives this matrix.";
  } else if (c != LockCombination::none) {
    const double combined =
        wrap_angle(c == LockCombination::sum ? sol.angles.first + sol.angles.third
                                             : sol.angles.first - sol.angles.third);
    note = "Near gimbal lock: lock distance " + dist + " = " +
           measure(sol.lock_distance, st.display) + " < " +
           cli::format_double(cli::kNearLockDistance, 3) +
           ", so a1 and a3 are ill-conditioned (a change of 1e-16 in the matrix can move them by "
           "about " +
           cli::format_double(1.1e-16 / sol.lock_distance, 2) + " rad); " + comb + " = " +
           cell(st, shown_angle(st, combined)) + " " + u + " is determined to rounding.";
  }
  j.key("rep").v("euler:" + conv.name());
  j.key("label").v(label(rep, st));
  // Both solutions are one group (one column layout), at lock only the one shown.
  const double scale =
      sol.gimbal_lock ? group_scale(v, 3) : std::max(group_scale(v, 3), group_scale(alt, 3));
  j.key("values").nums(v, 3);
  texts(j, "cells", st, v, 3, scale);
  j.key("alternate").nums(alt, 3);
  texts(j, "alt_cells", st, alt, 3, scale);
  j.key("gimbal_lock").v(sol.gimbal_lock);
  j.key("lock").v(!sol.gimbal_lock                         ? "none"
                  : sol.determined == LockCombination::sum ? "sum"
                                                           : "difference");
  j.key("near_lock").v(!sol.gimbal_lock && c != LockCombination::none);
  j.key("lock_distance").v(sol.lock_distance);
  j.key("note").v(note);
}

/// is_rotation's verdict on a matrix input, with the nearest rotation: information shown
/// whether or not the input is accepted. The verdict follows the input tolerance policy
/// (docs/guarantees.md, "Input tolerance"): with a tolerance of 1 or more is_rotation would
/// let a reflection through, the policy never does.
void check_member(Json& j, const State& st, const Mat3d& M) {
  const auto check = is_rotation(M, st.input.tolerance);
  const bool refused_det = check && !(check.determinant > 0);
  j.key("check").open('{');
  j.key("rotation").v(check && !refused_det);
  j.key("reason").v(!refused_det            ? check.reason()
                    : check.determinant < 0 ? "a reflection (determinant < 0), not a rotation"
                                            : "singular (determinant 0), not a rotation");
  j.key("orthogonality_error").v(check.orthogonality_error);
  j.key("orthogonality_error_text")
      .v(std::isfinite(check.orthogonality_error) ? measure(check.orthogonality_error, st.display)
                                                  : "not finite");
  j.key("determinant").v(check.determinant);
  j.key("determinant_text")
      .v(std::isfinite(check.determinant) ? cell(st, check.determinant) : "not finite");
  j.key("tolerance").v(st.input.tolerance);
  j.key("tolerance_text").v(cli::format_double(st.input.tolerance, 3));  // as in the CLI's messages
  if (check.defect != RotationDefect::non_finite) {
    const Mat3d N = nearest_rotation(M);
    matrix_member(j, "nearest", st, N);
    measure_member(j, "distance", st, frobenius_distance(M, N));
    // "Use the nearest rotation" never replaces a matrix with det <= 0: N is information only.
    j.key("nearest_usable").v(check.determinant > 0);
  }
  j.close('}');
}

Quatd elementary(Axis a, double radians) {
  Vec3d axis{};
  axis[index(a)] = 1;
  return to_quaternion(AxisAngled{axis, radians});
}

void quat_xyzw(Json& j, const Quatd& q) {
  const auto a = q.to_xyzw();
  j.nums(a.data(), 4);
}

/// The body frame part way through the three elementary rotations, s in [0, 3]: intrinsic
/// conventions turn about the moving axes (Q = R1(t1) R2(t2 f) ...), extrinsic ones about the
/// fixed axes (Q = ... R2(t2 f) R1(t1)). Also the axis of the step in progress, in the
/// reference frame.
Quatd partial(const EulerAnglesd& e, double s, Vec3d& step_axis) {
  const double t[3] = {e.first, e.second, e.third};
  Quatd q = Quatd::identity();
  step_axis = Vec3d{};
  for (std::size_t k = 0; k < 3; ++k) {
    const double f = s >= double(k + 1) ? 1.0 : s <= double(k) ? 0.0 : s - double(k);
    const Axis a = e.convention.axes[k];
    if (s >= double(k) && (s < double(k + 1) || k == 2)) {
      Vec3d unit{};
      unit[index(a)] = 1;
      step_axis = e.convention.is_intrinsic() ? rotate(q, unit) : unit;
    }
    if (f == 0) break;
    q = e.convention.is_intrinsic() ? q * elementary(a, t[k] * f) : elementary(a, t[k] * f) * q;
  }
  return q;
}

/// The gimbal's rings at animation parameter s in [0, 3]: the convention's intrinsic form
/// b1 b2 b3 (outer ring first) with angles u1 u2 u3, ring k turned by the first k rotations.
/// Each angle is scaled by how far its elementary rotation has got: intrinsic steps turn the
/// outer ring first, extrinsic steps (R = R_a3(t3) R_a2(t2) R_a1(t1): a1 is the inner ring's
/// pivot) the inner ring first, so the product of the rings is the body part way through too.
void rings_member(Json& j, const EulerAnglesd& e, double s) {
  const Convention& conv = e.convention;
  const Convention in = conv.as_intrinsic();
  const auto fraction = [&](std::size_t step) {  // step 0, 1, 2 in the user's letter order
    return s >= double(step + 1) ? 1.0 : s <= double(step) ? 0.0 : s - double(step);
  };
  const bool intrinsic = conv.is_intrinsic();
  const double u[3] = {intrinsic ? e.first * fraction(0) : e.third * fraction(2),
                       e.second * fraction(1),
                       intrinsic ? e.third * fraction(2) : e.first * fraction(0)};
  j.key("rings").open('[');
  Quatd q = Quatd::identity();
  for (std::size_t k = 0; k < 3; ++k) {
    q = q * elementary(in.axes[k], u[k]);
    const std::size_t other =
        k < 2 ? 3 - index(in.axes[k]) - index(in.axes[k + 1]) : index(in.axes[1]);
    j.open('{').key("pivot").v(std::string(1, lower_letter(in.axes[k])));
    j.key("normal").v(std::string(1, "xyz"[other]));
    j.key("q");
    quat_xyzw(j, q);
    j.close('}');
  }
  j.close(']');
}

/// Where a unit vector of the reference frame points, in words and to 3 digits: "along +x"
/// (within about 2 degrees), "between +x and -y" (two components within 0.05), else "mostly +x,
/// tilted toward -z".
std::string direction_words(const Vec3d& v, const Display& d) {
  int order[3] = {0, 1, 2};
  std::sort(order, order + 3, [&](int a, int b) { return std::abs(v[a]) > std::abs(v[b]); });
  const auto axis = [&](int i) { return std::string(v[i] < 0 ? "-" : "+") + "xyz"[i]; };
  const double a = std::abs(v[order[0]]), b = std::abs(v[order[1]]);
  std::string s = a >= 0.9995    ? "along " + axis(order[0])
                  : a - b < 0.05 ? "between " + axis(order[0]) + " and " + axis(order[1])
                                 : "mostly " + axis(order[0]) + ", tilted toward " + axis(order[1]);
  const double scale = group_scale(v.v.data(), 3);
  return s + " (" + shown(v[0], scale, d) + ", " + shown(v[1], scale, d) + ", " +
         shown(v[2], scale, d) + ")";
}

/// The 3D view's text alternative: the rotation as an angle about an axis, where the body's
/// axes n, o, a point, and the gimbal's angles and lock state. Numbers to 3 digits (fewer
/// when the page shows fewer): a description of a picture.
std::string view_words(const State& st, cli::Rotation& rotation, const Convention& conv,
                       const EulerSolution<double>& sol) {
  const Display d{std::min(st.display.digits, 3), false};
  const std::string u = st.degrees ? " degrees" : " rad";
  const AxisAngled aa = to_axis_angle(rotation.quaternion());
  const Mat3d& R = rotation.matrix();
  std::string s = "3D view in words: ";
  const std::string turn = shown(shown_angle(st, aa.angle), d);
  if (turn == "0") {
    s += "the body is not turned: its axes n, o, a lie on the reference axes x, y, z.";
  } else {
    s += "the body is turned " + turn + u + " about the axis " + direction_words(aa.axis, d) +
         ". Its axis n (body x) points " + direction_words(R.col(0), d) + "; o (body y) " +
         direction_words(R.col(1), d) + "; a (body z) " + direction_words(R.col(2), d) + ".";
  }
  const double t[3] = {shown_angle(st, sol.angles.first), shown_angle(st, sol.angles.second),
                       shown_angle(st, sol.angles.third)};
  const double scale = group_scale(t, 3);
  s += " Gimbal (" + conv.name() + (conv.is_intrinsic() ? ", intrinsic" : ", extrinsic") +
       "): a1 = " + shown(t[0], scale, d) + ", a2 = " + shown(t[1], scale, d) +
       ", a3 = " + shown(t[2], scale, d) + u + ".";
  if (sol.gimbal_lock)
    s += " Two of its rings lie in one plane: gimbal lock, one degree of freedom lost.";
  return s;
}

/// The 3D view: the body, the frames after each elementary rotation, and the gimbal's three
/// rings (nested in the intrinsic form's order, ring k turned by the first k rotations; ring
/// k's plane holds its pivot axis b_k and the next pivot b_{k+1}, so at lock two rings lie in
/// one plane).
void scene_member(Json& j, const State& st, cli::Rotation& rotation, const Convention& conv) {
  EulerOptions<double> o;
  o.split = st.euler.split;
  const EulerSolution<double> sol = to_euler(rotation.matrix(), conv, o);
  const EulerAnglesd& e = sol.angles;
  j.key("scene").open('{');
  j.key("words").v(view_words(st, rotation, conv, sol) + pose_words(st.pose, st.frames));
  pose_scene_members(j, st.pose, st.frames);
  j.key("body");
  quat_xyzw(j, rotation.quaternion());
  j.key("angles_rad").open('[').v(e.first).v(e.second).v(e.third).close(']');
  j.key("axes").open('[');
  for (Axis a : conv.axes) j.v(std::string(1, lower_letter(a)));
  j.close(']');
  j.key("intrinsic").v(conv.is_intrinsic());
  j.key("frames").open('[');
  for (int k = 1; k <= 3; ++k) {
    Vec3d unused;
    quat_xyzw(j, partial(e, k, unused));
  }
  j.close(']');
  rings_member(j, e, 3);
  j.close('}');
}

void step_answer(Json& j, const State& st, cli::Rotation& rotation, double s) {
  EulerOptions<double> o;
  o.split = st.euler.split;
  const EulerAnglesd e = to_euler(rotation.matrix(), shown_convention(st), o).angles;
  Vec3d axis;
  const double clamped = s < 0 ? 0 : s > 3 ? 3 : s;
  const Quatd q = partial(e, clamped, axis);
  j.key("q");
  quat_xyzw(j, q);
  j.key("axis").nums(axis.v.data(), 3);
  rings_member(j, e, clamped);
}

/// Arcball drag: dragging by (dx, dy) pixels turns the body about the screen axis
/// perpendicular to the drag, (dy, dx, 0) in camera coordinates (screen y points down), by
/// 0.01 rad per pixel; the turn is applied in the reference frame, after the current rotation.
/// Answers the new rotation written in the input REP and units, at full precision.
void drag_answer(Json& j, const State& st, cli::Rotation& rotation, const Fields& f) {
  const double dx = number(f, "dx", 0), dy = number(f, "dy", 0);
  double cam[4] = {0, 0, 0, 1};
  {
    std::string s = get(f, "cam");
    std::size_t k = 0, p = 0;
    while (k < 4 && p <= s.size()) {
      const std::size_t e = s.find(',', p);
      const std::string part = s.substr(p, e == std::string::npos ? std::string::npos : e - p);
      char* end = nullptr;
      const double v = std::strtod(part.c_str(), &end);
      if (end != part.c_str() && std::isfinite(v)) cam[k] = v;
      ++k;
      if (e == std::string::npos) break;
      p = e + 1;
    }
  }
  const Quatd world_from_camera = Quatd::from_xyzw(cam[0], cam[1], cam[2], cam[3]).normalized();
  const double length = std::hypot(dx, dy);
  Quatd world_from_body = rotation.quaternion();
  if (length > 0) {
    const Vec3d axis_camera{{dy / length, dx / length, 0}};
    const Vec3d axis_world = rotate(world_from_camera, axis_camera);
    world_from_body = (to_quaternion(AxisAngled{axis_world, 0.01 * length}) * world_from_body)
                          .normalized()
                          .canonical();
  }
  cli::Rotation turned;
  turned.source = RepKind::quat_wxyz;
  turned.q = world_from_body;
  turned.has_quaternion = true;
  // The view shows the output frames: the turned rotation goes back to the input's.
  if (st.frames.back) change_rotation(*st.frames.back, turned);
  double v[9];
  const std::size_t n = cli::output_values(st.from, turned, st.degrees, st.euler, v);
  std::string text;
  for (std::size_t i = 0; i < n; ++i) {
    if (i) text += (st.from.kind == RepKind::matrix && i % 3 == 0) ? "\n" : ", ";
    char buf[40];
    text.append(buf, std::to_chars(buf, buf + sizeof buf, v[i]).ptr);
  }
  j.key("values").v(text);
}

// ---- guided panels (the seed's content; docs/seed-errata.md for the corrected forms) ----

void panels_member(Json& j, const State& st, cli::Rotation& rotation, const Convention& conv) {
  const Mat3d& R = rotation.matrix();
  EulerOptions<double> o;
  o.split = st.euler.split;
  const EulerSolution<double> sol = to_euler(R, conv, o);
  const EulerAnglesd& e = sol.angles;
  const double t[3] = {e.first, e.second, e.third};
  const std::string u = units(st.degrees);
  j.key("panels").open('{');

  // Elementary rotations, in product order, and their product.
  j.key("elementary").open('{');
  j.key("factors").open('[');
  Mat3d product = Mat3d::identity();
  for (std::size_t n = 0; n < 3; ++n) {
    const std::size_t k = conv.is_intrinsic() ? n : 2 - n;
    const Mat3d F = rotation_about(conv.axes[k], t[k]);
    product = product * F;
    j.open('{');
    j.key("name").v(std::string("R") + lower_letter(conv.axes[k]) + "(a" + std::to_string(k + 1) +
                    " = " + cell(st, shown_angle(st, t[k])) + " " + u + ")");
    matrix_member(j, "matrix", st, F);
    j.close('}');
  }
  j.close(']');
  matrix_member(j, "product", st, product);
  measure_member(j, "distance", st, frobenius_distance(product, R));
  j.close('}');

  // Order matters: the seed's ZYX and XYZ with the same yaw psi, pitch theta, roll phi.
  {
    const EulerAnglesd zyx =
        to_euler(R, Convention::zyx_intrinsic(), o).angles;  // (psi, theta, phi)
    const EulerAnglesd xyz{Convention::xyz_intrinsic(), zyx.third, zyx.second,
                           zyx.first};  // (phi, theta, psi)
    const Mat3d Rxyz = to_matrix(xyz);
    j.key("order").open('{');
    const double angles[3] = {shown_angle(st, zyx.first), shown_angle(st, zyx.second),
                              shown_angle(st, zyx.third)};
    texts(j, "psi_theta_phi", st, angles, 3);
    matrix_member(j, "zyx", st, R);
    matrix_member(j, "xyz", st, Rxyz);
    measure_member(j, "distance", st, frobenius_distance(R, Rxyz));
    j.close('}');
  }

  // The two inverse solutions, each mapped back to a matrix.
  {
    j.key("inverse").open('{');
    j.key("convention").v(conv.name());
    const EulerAnglesd* both[2] = {&sol.angles, &sol.alternate};
    double a[2][3];
    for (std::size_t k = 0; k < 2; ++k) {
      a[k][0] = shown_angle(st, both[k]->first);
      a[k][1] = shown_angle(st, both[k]->second);
      a[k][2] = shown_angle(st, both[k]->third);
    }
    const double scale = std::max(group_scale(a[0], 3), group_scale(a[1], 3));  // one table
    j.key("solutions").open('[');
    for (std::size_t k = 0; k < 2; ++k) {
      j.open('{');
      texts(j, "cells", st, a[k], 3, scale);
      measure_member(j, "round_trip", st, frobenius_distance(to_matrix(*both[k]), R));
      j.close('}');
    }
    j.close(']');
    j.key("gimbal_lock").v(sol.gimbal_lock);
    j.close('}');
  }

  // Gimbal lock: the current outer angles with the middle one at the pole.
  {
    const double pole = conv.is_proper() ? 0.0 : kPi<double> / 2;
    const EulerAnglesd locked{conv, e.first, pole, e.third};
    const Mat3d L = to_matrix(locked);
    const EulerSolution<double> ls = to_euler(L, conv, o);
    const bool sum = ls.determined == LockCombination::sum;
    const EulerAnglesd other{conv, e.first + 0.5, pole, e.third + (sum ? -0.5 : 0.5)};
    j.key("lock").open('{');
    j.key("middle").v(cell(st, shown_angle(st, pole)));
    j.key("flag").v(ls.gimbal_lock);
    j.key("determined").v(sum ? "a1 + a3" : "a1 - a3");
    j.key("determined_angle").v(cell(st, shown_angle(st, ls.determined_angle)));
    const double split[3] = {shown_angle(st, ls.angles.first), shown_angle(st, ls.angles.second),
                             shown_angle(st, ls.angles.third)};
    texts(j, "split", st, split, 3);
    const double moved[3] = {shown_angle(st, other.first), shown_angle(st, other.second),
                             shown_angle(st, other.third)};
    texts(j, "other", st, moved, 3);
    measure_member(j, "other_distance", st, frobenius_distance(to_matrix(other), L));
    matrix_member(j, "matrix", st, L);
    j.close('}');
  }

  // Small angles (seed section 4, corrected by erratum E2).
  {
    j.key("small").open('{');
    const double rad[3] = {e.first, e.second, e.third};
    texts(j, "angles_rad", st, rad, 3);
    matrix_member(j, "exact", st, R);
    matrix_member(j, "first", st, small_angle_matrix_first_order(e));
    matrix_member(j, "second", st, small_angle_matrix_second_order(e));
    measure_member(j, "first_error", st, small_angle_error(e, 1));
    measure_member(j, "second_error", st, small_angle_error(e, 2));
    measure_member(j, "first_bound", st, small_angle_error_bound(e, 1));
    measure_member(j, "second_bound", st, small_angle_error_bound(e, 2));
    // Above 0.1 rad the O(angle^2) terms the forms drop are over 1e-2: not small any more.
    j.key("not_small")
        .v(std::abs(e.first) > 0.1 || std::abs(e.second) > 0.1 || std::abs(e.third) > 0.1);
    j.close('}');
  }
  j.close('}');
}

/// The CLI's message in the page's words: its remedies are options there (`--tol 0.021`,
/// `--orthonormalize`), controls here ("Rotation tolerance" 0.021, "Use the nearest rotation").
std::string page_words(std::string message) {
  const std::pair<std::string_view, std::string_view> words[] = {
      {"--tol", "\"Rotation tolerance\""}, {"--orthonormalize", "\"Use the nearest rotation\""}};
  for (const auto& [option, control] : words)
    for (std::size_t at = message.find(option); at != std::string::npos;
         at = message.find(option, at + control.size()))
      message.replace(at, option.size(), control);
  return message;
}

void error_answer(Json& j, std::string_view field, const std::string& message) {
  j.key("ok").v(false);
  j.key("error").open('{').key("field").v(field).key("message").v(message).close('}');
}

}  // namespace

std::string handle_request(std::string_view request) {
  const Fields f = split_fields(request);
  Json j;
  j.open('{');
  State st;
  if (get(f, "op") == "defaults") {  // what the page's controls start with
    j.key("ok").v(true);
    j.key("tolerance").v(kInputTolerance<double>);
    return j.close('}').text();
  }
  const std::string from = get(f, "from", "euler:ZYX");
  const auto rep = cli::parse_rep(from);
  if (!rep) {
    error_answer(j, "from",
                 from.rfind("euler:", 0) == 0
                     ? "unknown Euler convention \"" + from.substr(6) +
                           "\"; valid: " + valid_convention_names()
                     : "unknown REP \"" + from +
                           "\"; valid: matrix, euler:SEQ, quat, quat:xyzw, axisangle, rotvec");
    return j.close('}').text();
  }
  st.from = *rep;
  const std::string to = get(f, "to");
  if (!to.empty()) {
    st.to = cli::parse_rep(to);
    if (!st.to) {
      error_answer(j, "to", "unknown REP for to: \"" + to + "\"");
      return j.close('}').text();
    }
  }
  st.degrees = get(f, "deg") == "1";
  st.input.degrees = st.degrees;
  // The CLI's and the Python module's default (kInputTolerance: a rotation printed to six
  // decimals passes).
  st.input.tolerance = get(f, "tol").empty() ? kInputTolerance<double> : number(f, "tol", -1);
  if (!(st.input.tolerance >= 0)) {
    error_answer(j, "tol",
                 "rotation tolerance \"" + get(f, "tol") +
                     "\": not a number >= 0 (the default is " +
                     cli::format_double(kInputTolerance<double>, 3) + ")");
    return j.close('}').text();
  }
  st.input.orthonormalize = get(f, "ortho") == "1";
  st.euler.split = get(f, "split") == "first" ? LockSplit::first_zero : LockSplit::third_zero;
  // digits: 1..17 significant digits (default 10); full=1 (or the older digits=0): shortest
  // round-trip.
  const double digits = number(f, "digits", 10);
  st.display.digits = digits >= 1 && digits <= 17 ? static_cast<int>(digits) : 10;
  st.display.full = get(f, "full") == "1" || get(f, "digits") == "0";
  if (const auto fallback = cli::parse_rep("euler:" + get(f, "euler", "ZYX"));
      fallback && fallback->kind == RepKind::euler)
    st.fallback = fallback->convention;
  st.values = get(f, "values");

  double v[9];
  const std::size_t count = cli::value_count(st.from.kind);
  const PasteResult pasted = parse_pasted(st.values, count, cli::value_names(st.from), v);
  if (!pasted.ok) {
    error_answer(j, "values", pasted.message);
    j.key("offset").v(static_cast<double>(pasted.offset));
    return j.close('}').text();
  }
  cli::Rotation rotation;
  cli::InputProblem problem;
  const std::string op = get(f, "op", "convert");
  if (op == "identify" && (st.from.kind == RepKind::matrix || st.from.kind == RepKind::quat_wxyz ||
                           st.from.kind == RepKind::quat_xyzw)) {
    // A matrix or quaternion as another program printed it: identify judges it against its
    // printed precision, not the converter's tolerance.
    write_identify(j, st.from, v, pasted, rotation, get(f, "ida"), st.display);
    j.key("ok").v(true);
    return j.close('}').text();
  }
  const bool read = cli::read_rotation(st.from, v, st.input, rotation, problem);
  if (st.from.kind == RepKind::matrix) {
    const Mat3d M = Mat3d::from_rows(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]);
    check_member(j, st, M);
  }
  if (!read) {
    error_answer(j, "values", page_words(problem.message));
    return j.close('}').text();
  }
  if (op != "identify") {
    // The translation p (optional: empty is 0) and the change of frames.
    double t[3] = {0, 0, 0};
    if (const std::string text = get(f, "t");
        text.find_first_not_of(" \t\r\n") != std::string::npos) {
      const PasteResult tp = parse_pasted(text, 3, "x y z", t);
      if (!tp.ok) {
        error_answer(j, "t", "translation: " + tp.message);
        j.key("offset").v(static_cast<double>(tp.offset));
        return j.close('}').text();
      }
    }
    std::string field;
    const std::string message = read_frames(get(f, "ff"), get(f, "tf"), st.frames, field);
    if (!message.empty()) {
      error_answer(j, field, message);
      return j.close('}').text();
    }
    // As `gimbal convert --from pose:xyz+REP --from-frame A --to-frame B`: the pose is read
    // with the input rotation's matrix, then changed as a whole; the rotation outputs change
    // as `convert --from REP` changes them (a quaternion keeps its quaternion path).
    st.pose = Posed(rotation.matrix(), Vec3d{{t[0], t[1], t[2]}});
    if (st.frames.change) {
      st.pose = change_frame(*st.frames.change, st.pose);
      change_rotation(*st.frames.change, rotation);
    }
  }
  if (op == "identify") {
    write_identify(j, st.from, v, pasted, rotation, get(f, "ida"), st.display);
    j.key("ok").v(true);
    return j.close('}').text();
  }
  if (op == "step") {
    step_answer(j, st, rotation, number(f, "s", 0));
    j.key("ok").v(true);
    return j.close('}').text();
  }
  if (op == "drag") {
    drag_answer(j, st, rotation, f);
    j.key("ok").v(true);
    return j.close('}').text();
  }

  j.key("ok").v(true);
  j.key("from").v(rep_name(st.from));
  j.key("units").v(units(st.degrees));
  j.key("input").nums(v, count);
  if (problem.replaced)
    j.key("replaced")
        .v(st.from.kind == RepKind::matrix
               ? "The input matrix is not a rotation; using the nearest rotation (Frobenius "
                 "distance " +
                     measure(problem.replaced_by, st.display) + ")."
               : "The input quaternion is not unit (| |q| - 1 | = " +
                     measure(problem.replaced_by, st.display) + "); using it normalised.");
  const Convention conv = shown_convention(st);
  const Rep plain[] = {Rep{RepKind::matrix, {}, {}}, Rep{RepKind::quat_wxyz, {}, {}},
                       Rep{RepKind::quat_xyzw, {}, {}}, Rep{RepKind::axisangle, {}, {}},
                       Rep{RepKind::rotvec, {}, {}}};
  j.key("outputs").open('[');
  for (const Rep& r : plain) {
    double w[9];
    const std::size_t n = cli::output_values(r, rotation, st.degrees, st.euler, w);
    j.open('{');
    j.key("rep").v(rep_name(r));
    j.key("label").v(label(r, st));
    j.key("values").nums(w, n);
    // Axis-angle: the unit axis and the angle are read apart (two groups).
    if (r.kind == RepKind::axisangle) {
      double cells_scale[4];
      for (std::size_t i = 0; i < 3; ++i) cells_scale[i] = group_scale(w, 3);
      cells_scale[3] = group_scale(w + 3, 1);
      j.key("cells").open('[');
      for (std::size_t i = 0; i < n; ++i) j.v(shown(w[i], cells_scale[i], st.display));
      j.close(']');
      j.key("cells_full").open('[');
      for (std::size_t i = 0; i < n; ++i) j.v(cli::format_double(w[i], 0));
      j.close(']');
    } else {
      texts(j, "cells", st, w, n);
    }
    j.close('}');
  }
  j.open('{');
  euler_member(j, st, rotation, conv);
  j.close('}');
  j.close(']');
  pose_outputs_member(j, st.display, st.pose, st.degrees, st.euler);
  j.key("frames").v(st.frames.change ? st.frames.from->name() + " to " + st.frames.to->name()
                                     : std::string());
  j.key("emphasis").v(st.to ? rep_name(*st.to) : std::string());
  scene_member(j, st, rotation, conv);
  panels_member(j, st, rotation, conv);
  j.key("snippets");
  write_snippets(j, st.from, v, st.degrees, rotation.quaternion(), rotation.matrix(),
                 st.to ? rep_name(*st.to) : "", conv.name(), st.input);
  return j.close('}').text();
}

}  // namespace gimbal::web

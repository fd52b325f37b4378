#pragma once
// Change of frame conventions: basis-change matrices, and a rotation, quaternion, Euler angles
// or pose that maps body coordinates to world coordinates rewritten for another world and body
// convention (R' = C_w R C_b^T, t' = C_w t); ecosystem presets (ROS, PX4, Unity, Unreal,
// Blender) bundling frames, Euler convention, angle order and signs, units and quaternion
// order. docs/frames.md has the model, the sign rule and worked examples.

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gimbal/convert/euler_to_matrix.hpp"
#include "gimbal/convert/matrix_to_euler.hpp"
#include "gimbal/convert/quaternion_matrix.hpp"
#include "gimbal/core/assert.hpp"
#include "gimbal/core/convention.hpp"
#include "gimbal/core/euler_angles.hpp"
#include "gimbal/core/frame.hpp"
#include "gimbal/core/pose.hpp"
#include "gimbal/core/quaternion.hpp"
#include "gimbal/core/scalar.hpp"

namespace gimbal {

/// The basis change `to_from` with v_to = C v_from for the coordinates of one vector in two
/// frame conventions: C = M_to^T M_from (M = to_reference(), orthogonal), so row i of C is +x_i
/// of `to` written in `from`. A signed permutation; a reflection (det -1) when the two differ
/// in handedness. Not a rotation: it never goes where a rotation is expected (STYLE 14).
///   Mat3d ned_from_enu = basis_change<double>(enu, ned);   // (x, y, z) -> (y, x, -z)
template <class T>
[[nodiscard]] constexpr Mat3<T> basis_change(const FrameConvention& from,
                                             const FrameConvention& to) noexcept {
  GIMBAL_ASSERT(from.is_valid() && to.is_valid(), "basis_change: valid frame conventions");
  return to.to_reference<T>().transpose() * from.to_reference<T>();
}

/// A world convention and a body convention: a rotation R (or pose) in this pair maps body
/// coordinates in `body` to world coordinates in `world`.
struct FramePair {
  FrameConvention world;
  FrameConvention body;

  /// "world:body" (each a frame preset or three letters, e.g. "enu:flu", "NED:FRD"), an
  /// ecosystem preset ("ros" = enu:flu, "px4" = ned:frd, "unity", "unreal", "blender": see
  /// ecosystem_presets()), or one frame for both sides ("unity" = RUF:RUF, "rdf" = RDF:RDF).
  /// frame_pair_parse_error() says why a string is refused.
  [[nodiscard]] static std::optional<FramePair> parse(std::string_view text) noexcept;

  /// "ENU:FLU".
  [[nodiscard]] std::string name() const {
    return world.letters_name() + ":" + body.letters_name();
  }
  /// R in this pair is a rotation (det +1) only when world and body have the same handedness.
  [[nodiscard]] constexpr bool same_handedness() const noexcept {
    return world.handedness() == body.handedness();
  }
};

/// An ecosystem's rotation conventions (docs/frames.md, "Ecosystem presets").
struct Ecosystem {
  const char* name;
  const char* world;  ///< frame convention of its world axes
  const char* body;   ///< and of its bodies
  Convention convention;
  /// The three numbers as the ecosystem lists them: convention angle i (in the order of
  /// convention.axes) is signs[i] * numbers[slot[i]], in `degrees` or radians.
  std::array<int, 3> slot;
  std::array<int, 3> signs;
  bool degrees;
  QuaternionOrder quaternion_order;
  const char* numbers;  ///< what the three numbers are, in their order
  const char* source;   ///< docs/references.md entry and the API it follows
};

/// ROS, PX4, Unity, Unreal, Blender.
[[nodiscard]] inline const std::vector<Ecosystem>& ecosystem_presets() {
  static const std::vector<Ecosystem> kEcosystems = {
      // tf2 Quaternion::setRPY / getRPY, REP 103: R = Rz(yaw) Ry(pitch) Rx(roll) about the
      // fixed axes (extrinsic x-y-z), ENU world, FLU body, radians, geometry_msgs x y z w.
      {"ros",
       "enu",
       "flu",
       Convention::rpy(),
       {0, 1, 2},
       {1, 1, 1},
       false,
       QuaternionOrder::xyzw,
       "roll pitch yaw (radians)",
       "REP 103 and tf2 Quaternion::setRPY, references [15], [25]"},
      // PX4's matrix::Eulerf(roll, pitch, yaw): the 3-2-1 (yaw, then pitch, then roll, about
      // the moving axes) sequence, NED world, FRD body, radians; matrix::Quatf is w x y z.
      {"px4",
       "ned",
       "frd",
       Convention::zyx_intrinsic(),
       {2, 1, 0},
       {1, 1, 1},
       false,
       QuaternionOrder::wxyz,
       "roll pitch yaw (radians; the 3-2-1 yaw-pitch-roll sequence)",
       "PX4 matrix library Euler.hpp / Quaternion.hpp, references [16]"},
      // Unity's Quaternion.Euler(x, y, z): z degrees about z, then x about x, then y about y,
      // about the fixed axes (extrinsic z-x-y); Quaternion is x y z w.
      {"unity",
       "unity",
       "unity",
       Convention::extrinsic(Axis::z, Axis::x, Axis::y),
       {2, 0, 1},
       {1, 1, 1},
       true,
       QuaternionOrder::xyzw,
       "x y z (degrees; transform.eulerAngles)",
       "Unity scripting reference Quaternion.Euler, references [19]"},
      // Unreal's FRotator: R = Rz(yaw) Ry(-pitch) Rx(-roll) in its left-handed FRU axes
      // (FRotationTranslationMatrix); positive pitch raises the nose, positive roll lowers the
      // right wing. The numbers in the editor's order X = roll, Y = pitch, Z = yaw (FRotator's
      // constructor takes pitch, yaw, roll). FQuat is x y z w.
      {"unreal",
       "unreal",
       "unreal",
       Convention::zyx_intrinsic(),
       {2, 1, 0},
       {1, -1, -1},
       true,
       QuaternionOrder::xyzw,
       "roll pitch yaw (degrees; the editor's X Y Z)",
       "Unreal FRotationTranslationMatrix, references [20]"},
      // Blender's rotation_mode 'XYZ': X first, then Y, then Z about the fixed axes
      // (eul_to_mat3: R = Rz Ry Rx), radians in the Python API; mathutils.Quaternion is w x y z.
      {"blender",
       "blender",
       "blender",
       Convention::extrinsic(Axis::x, Axis::y, Axis::z),
       {0, 1, 2},
       {1, 1, 1},
       false,
       QuaternionOrder::wxyz,
       "x y z (radians; rotation_euler)",
       "Blender BLI_math_rotation eul_to_mat3, references [21]"},
  };
  return kEcosystems;
}

/// The ecosystem preset called `name` (lower case), or null.
[[nodiscard]] inline const Ecosystem* find_ecosystem(std::string_view name) noexcept {
  for (const Ecosystem& e : ecosystem_presets())
    if (detail::same_name(name, e.name)) return &e;
  return nullptr;
}

/// The ecosystem's frame pair (world, body).
[[nodiscard]] inline FramePair ecosystem_frames(const Ecosystem& e) noexcept {
  return {*FrameConvention::parse(e.world), *FrameConvention::parse(e.body)};
}

/// The ecosystem's three numbers (its order, signs and unit) as gimbal Euler angles (radians).
template <class T>
[[nodiscard]] inline EulerAngles<T> ecosystem_euler(const Ecosystem& e,
                                                    const std::array<T, 3>& numbers) noexcept {
  std::array<T, 3> a{};
  for (std::size_t i = 0; i < 3; ++i) {
    const T v = T(e.signs[i]) * numbers[static_cast<std::size_t>(e.slot[i])];
    a[i] = e.degrees ? deg_to_rad(v) : v;
  }
  return EulerAngles<T>{e.convention, a[0], a[1], a[2]};
}

/// The ecosystem's three numbers for the rotation R (its order, signs and unit): to_euler's
/// primary solution in the ecosystem's convention (third angle 0 at gimbal lock).
template <class T>
[[nodiscard]] inline std::array<T, 3> ecosystem_numbers(const Ecosystem& e,
                                                        const Mat3<T>& R) noexcept {
  const std::array<T, 3> a = to_euler(R, e.convention).angles.angles();
  std::array<T, 3> n{};
  for (std::size_t i = 0; i < 3; ++i) {
    const T v = T(e.signs[i]) * a[i];
    n[static_cast<std::size_t>(e.slot[i])] = e.degrees ? rad_to_deg(v) : v;
  }
  return n;
}

namespace detail {

/// "" or why one side of "world:body" is not a frame.
[[nodiscard]] inline std::string pair_side_error(std::string_view s, const char* side) {
  if (s.empty()) return std::string("the ") + side + " frame is empty";
  const std::string e = frame_parse_error(s);
  return e.empty() ? e : std::string(side) + " frame '" + std::string(s) + "': " + e;
}

}  // namespace detail

/// Why `text` is not a frame pair ("" when it is one), with the valid forms.
[[nodiscard]] inline std::string frame_pair_parse_error(std::string_view text) {
  if (find_ecosystem(text)) return "";
  const std::size_t colon = text.find(':');
  std::string e;
  if (colon == std::string_view::npos) {
    e = frame_parse_error(text);
  } else if (text.find(':', colon + 1) != std::string_view::npos) {
    e = "more than one ':'";
  } else {
    e = detail::pair_side_error(text.substr(0, colon), "world");
    if (e.empty()) e = detail::pair_side_error(text.substr(colon + 1), "body");
  }
  if (e.empty()) return e;
  std::string eco;
  for (const Ecosystem& x : ecosystem_presets()) eco += std::string(" ") + x.name;
  return "'" + std::string(text) + "' is not a frame pair: " + e +
         ". Give world:body (e.g. enu:flu, ned:frd), an ecosystem (" + eco.substr(1) +
         ") or one frame for both sides; frames are " + valid_frame_names();
}

inline std::optional<FramePair> FramePair::parse(std::string_view text) noexcept {
  GIMBAL_DETAIL_TRY {
    if (const Ecosystem* e = find_ecosystem(text)) return ecosystem_frames(*e);
    const std::size_t colon = text.find(':');
    if (colon == std::string_view::npos) {
      const auto f = FrameConvention::parse(text);
      if (!f) return std::nullopt;
      return FramePair{*f, *f};
    }
    const auto w = FrameConvention::parse(text.substr(0, colon));
    const auto b = FrameConvention::parse(text.substr(colon + 1));
    if (!w || !b) return std::nullopt;
    return FramePair{*w, *b};
  }
  GIMBAL_DETAIL_CATCH_ALL {  // std::bad_alloc building the preset tables: no pair then
    return std::nullopt;
  }
}

/// Why a change of frames cannot be made.
enum class FrameChangeDefect : std::uint8_t {
  none,
  from_mixed_handedness,  ///< the source world and body differ in handedness
  to_mixed_handedness,    ///< the target world and body differ in handedness
};

/// The two basis changes of a change of frame pairs: C_w = basis_change(from.world, to.world),
/// C_b = basis_change(from.body, to.body). Converts to true only when the change maps rotations
/// to rotations; reason() says why not.
///
/// A rotation R between a world and a body of different handedness would be a reflection
/// (det R = det M_world det M_body), so such a pair holds no rotation, and it is refused on
/// either side: a left-handed world with a right-handed body (or the reverse) is a mix no
/// rotation, quaternion or Euler angles can express. When both pairs are consistent,
/// det C_w = det C_b and R' = C_w R C_b^T is a rotation.
template <class T>
struct FrameChange {
  Mat3<T> world = Mat3<T>::identity();  ///< C_w: new world coordinates from old
  Mat3<T> body = Mat3<T>::identity();   ///< C_b: new body coordinates from old
  FrameChangeDefect defect = FrameChangeDefect::none;

  [[nodiscard]] explicit constexpr operator bool() const noexcept {
    return defect == FrameChangeDefect::none;
  }
  [[nodiscard]] constexpr bool ok() const noexcept { return defect == FrameChangeDefect::none; }
  /// "" when ok, else one sentence with the remedy.
  [[nodiscard]] const char* reason() const noexcept {
    switch (defect) {
      case FrameChangeDefect::from_mixed_handedness:
        return "the source frames mix handedness (one of world and body is left-handed, the "
               "other right-handed), so a rotation between them would be a reflection; give a "
               "world and body of the same handedness (e.g. unity:unity, not unity:flu)";
      case FrameChangeDefect::to_mixed_handedness:
        return "the target frames mix handedness (one of world and body is left-handed, the "
               "other right-handed), so the result would be a reflection, not a rotation; give "
               "a world and body of the same handedness (e.g. enu:flu or unity:unity, not "
               "enu:unity)";
      case FrameChangeDefect::none:
        break;
    }
    return "";
  }
};

/// The change from the pair `from` to the pair `to`, or its defect.
template <class T>
[[nodiscard]] constexpr FrameChange<T> frame_change(const FramePair& from,
                                                    const FramePair& to) noexcept {
  FrameChange<T> c;
  c.world = basis_change<T>(from.world, to.world);
  c.body = basis_change<T>(from.body, to.body);
  if (!from.same_handedness())
    c.defect = FrameChangeDefect::from_mixed_handedness;
  else if (!to.same_handedness())
    c.defect = FrameChangeDefect::to_mixed_handedness;
  return c;
}

/// R' = C_w R C_b^T: world_from_body in the new conventions (v_w' = C_w v_w, v_b = C_b^T v_b').
/// Precondition: c.ok() (GIMBAL_ASSERT); R a rotation. Exact: C's entries are 0 and +-1.
template <class T>
[[nodiscard]] constexpr Mat3<T> change_frame(const FrameChange<T>& c, const Mat3<T>& R) noexcept {
  GIMBAL_ASSERT(c.ok(), "change_frame: a FrameChange without defect (check it first)");
  return c.world * R * c.body.transpose();
}

/// A world vector (a position, a velocity, an axis) in the new world convention: C_w v.
template <class T>
[[nodiscard]] constexpr Vec3<T> change_frame_vector(const FrameChange<T>& c,
                                                    const Vec3<T>& v) noexcept {
  return c.world * v;
}

/// The pose [C_w R C_b^T, C_w t] (the origin is a world point; the body origin does not move).
template <class T>
[[nodiscard]] constexpr Pose<T> change_frame(const FrameChange<T>& c, const Pose<T>& p) noexcept {
  return Pose<T>(change_frame(c, p.rotation()), c.world * p.translation());
}

/// The quaternion of C_w R C_b^T, linear in q (so -q gives -q' and a sign-continuous series
/// stays continuous; the result is not made canonical). The sign rule (docs/frames.md): with
/// s = det C_b and D = C_w C_b^T (a rotation, since det C_w = det C_b),
///   q' = q_D * (w, s C_b u)       for q = (w, u);
/// C_b R C_b^T turns the axis u into s C_b u (an axis is a pseudovector: a reflection flips it
/// in addition to moving it) and keeps the angle, so w is unchanged; q_D then turns the world.
/// When world and body change alike, D = I and q' = (w, s C u): for ROS FLU -> Unity RUF,
/// (x, y, z, w) -> (y, -z, -x, w), the ROS-TCP-Connector's (-y, z, x, -w) times -1.
template <class T>
[[nodiscard]] inline Quaternion<T> change_frame(const FrameChange<T>& c,
                                                const Quaternion<T>& q) noexcept {
  GIMBAL_ASSERT(c.ok(), "change_frame: a FrameChange without defect (check it first)");
  const T s = determinant(c.body);
  const Vec3<T> u = s * (c.body * q.vec());
  const Quaternion<T> inner = Quaternion<T>::from_wxyz(q.w(), u[0], u[1], u[2]);
  const Mat3<T> D = c.world * c.body.transpose();
  if (D == Mat3<T>::identity()) return inner;
  return to_quaternion(D) * inner;
}

/// Euler angles of `e` (any convention) rewritten for the new frames in the convention `to`:
/// to_euler(C_w R(e) C_b^T, to), primary solution.
template <class T>
[[nodiscard]] inline EulerAngles<T> change_frame(const FrameChange<T>& c, const EulerAngles<T>& e,
                                                 const Convention& to) noexcept {
  return to_euler(change_frame(c, to_matrix(e)), to).angles;
}

}  // namespace gimbal

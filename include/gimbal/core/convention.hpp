#pragma once
// Euler-angle conventions as values: an axis sequence and intrinsic/extrinsic.
// docs/conventions.md has the full table and the mapping to SciPy, Eigen, transforms3d, tf2.

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gimbal/core/axis.hpp"

namespace gimbal {

/// How the three rotations of an Euler convention are taken.
enum class Frame : std::uint8_t {
  intrinsic,  ///< about the moving (body) axes: R = R_a1(t1) * R_a2(t2) * R_a3(t3)
  extrinsic,  ///< about the fixed (reference) axes: R = R_a3(t3) * R_a2(t2) * R_a1(t1)
};

/// An Euler convention: three axes, in the order the three angles are given, and a Frame.
///
/// The angles always come in the order of the axes: for "ZYX" (intrinsic) the angles are
/// (about z, about y', about x''); for "xyz" (extrinsic) they are (about x, about y, about z).
/// An extrinsic sequence a1 a2 a3 is the same rotation as the intrinsic sequence a3 a2 a1 with
/// the angles reversed.
struct Convention {
  std::array<Axis, 3> axes{Axis::z, Axis::y, Axis::x};
  Frame frame = Frame::intrinsic;

  [[nodiscard]] static constexpr Convention intrinsic(Axis a1, Axis a2, Axis a3) noexcept {
    return {{a1, a2, a3}, Frame::intrinsic};
  }
  [[nodiscard]] static constexpr Convention extrinsic(Axis a1, Axis a2, Axis a3) noexcept {
    return {{a1, a2, a3}, Frame::extrinsic};
  }
  /// ZYX: R = Rz(psi) Ry(theta) Rx(phi), angles (psi, theta, phi) (references [1], sec. 3).
  [[nodiscard]] static constexpr Convention zyx_intrinsic() noexcept {
    return intrinsic(Axis::z, Axis::y, Axis::x);
  }
  /// XYZ: R = Rx(phi) Ry(theta) Rz(psi), angles (phi, theta, psi) (references [1], sec. 3).
  [[nodiscard]] static constexpr Convention xyz_intrinsic() noexcept {
    return intrinsic(Axis::x, Axis::y, Axis::z);
  }
  /// Roll, pitch, yaw: R = Rz(yaw) Ry(pitch) Rx(roll), angles (roll, pitch, yaw).
  /// The ZYX matrix, with the angles listed roll first; the same as extrinsic "xyz".
  [[nodiscard]] static constexpr Convention rpy() noexcept {
    return extrinsic(Axis::x, Axis::y, Axis::z);
  }

  /// True for the 24 conventions: each axis x, y or z, no axis twice in a row, a known frame.
  /// Every function taking a Convention requires this (GIMBAL_ASSERT); parse() returns only
  /// valid ones.
  [[nodiscard]] constexpr bool is_valid() const noexcept {
    for (const Axis a : axes)
      if (a != Axis::x && a != Axis::y && a != Axis::z) return false;
    return axes[0] != axes[1] && axes[1] != axes[2] &&
           (frame == Frame::intrinsic || frame == Frame::extrinsic);
  }
  /// Tait-Bryan (three different axes) or proper Euler (first axis repeated).
  [[nodiscard]] constexpr bool is_proper() const noexcept { return axes[0] == axes[2]; }
  [[nodiscard]] constexpr bool is_intrinsic() const noexcept { return frame == Frame::intrinsic; }

  /// The same rotations written as an intrinsic sequence: extrinsic a1 a2 a3 becomes
  /// intrinsic a3 a2 a1 (and the angles must be reversed with it).
  [[nodiscard]] constexpr Convention as_intrinsic() const noexcept {
    return is_intrinsic() ? *this : intrinsic(axes[2], axes[1], axes[0]);
  }

  /// "ZYX" for intrinsic, "zyx" for extrinsic (SciPy's spelling).
  [[nodiscard]] std::string name() const {
    std::string s(3, ' ');
    for (std::size_t i = 0; i < 3; ++i)
      s[i] = is_intrinsic() ? upper_letter(axes[i]) : lower_letter(axes[i]);
    return s;
  }

  /// Parses a convention string. Accepted forms:
  /// - "ZYX", "XYZ", "ZXZ", ...: intrinsic (upper case, as SciPy);
  /// - "zyx", "xyz", "zxz", ...: extrinsic (lower case, as SciPy);
  /// - "rzyx", "sxyz", ...: transforms3d's rotating (intrinsic) / static (extrinsic) axes;
  /// - presets "rpy" (= "xyz": roll, pitch, yaw) and "ypr" (= "ZYX": yaw, pitch, roll).
  /// Returns nothing for anything else; valid_convention_names() lists what is accepted.
  [[nodiscard]] static std::optional<Convention> parse(std::string_view text) noexcept;

  [[nodiscard]] friend constexpr bool operator==(const Convention& a,
                                                 const Convention& b) noexcept {
    return a.axes[0] == b.axes[0] && a.axes[1] == b.axes[1] && a.axes[2] == b.axes[2] &&
           a.frame == b.frame;
  }
  [[nodiscard]] friend constexpr bool operator!=(const Convention& a,
                                                 const Convention& b) noexcept {
    return !(a == b);
  }
};

namespace detail {

[[nodiscard]] constexpr std::optional<Axis> axis_from_letter(char c) noexcept {
  switch (c) {
    case 'x':
    case 'X':
      return Axis::x;
    case 'y':
    case 'Y':
      return Axis::y;
    case 'z':
    case 'Z':
      return Axis::z;
    default:
      return std::nullopt;
  }
}

/// Three letters of one case, no axis repeated back to back.
[[nodiscard]] constexpr std::optional<std::array<Axis, 3>> parse_axes(std::string_view s,
                                                                      bool upper) noexcept {
  if (s.size() != 3) return std::nullopt;
  std::array<Axis, 3> out{};
  for (std::size_t i = 0; i < 3; ++i) {
    const char c = s[i];
    const bool is_upper = c >= 'A' && c <= 'Z';
    if (is_upper != upper) return std::nullopt;
    const auto a = axis_from_letter(c);
    if (!a) return std::nullopt;
    out[i] = *a;
  }
  if (out[0] == out[1] || out[1] == out[2]) return std::nullopt;
  return out;
}

}  // namespace detail

inline std::optional<Convention> Convention::parse(std::string_view text) noexcept {
  if (text == "rpy") return rpy();
  if (text == "ypr") return zyx_intrinsic();
  if (text.size() == 3) {
    if (auto a = detail::parse_axes(text, true)) return Convention{*a, Frame::intrinsic};
    if (auto a = detail::parse_axes(text, false)) return Convention{*a, Frame::extrinsic};
    return std::nullopt;
  }
  if (text.size() == 4 && (text[0] == 'r' || text[0] == 's')) {
    if (auto a = detail::parse_axes(text.substr(1), false))
      return Convention{*a, text[0] == 'r' ? Frame::intrinsic : Frame::extrinsic};
  }
  return std::nullopt;
}

/// All 24 conventions: the 12 sequences intrinsic, then the same 12 extrinsic.
[[nodiscard]] inline std::vector<Convention> all_conventions() {
  static constexpr const char* kSequences[12] = {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX",
                                                 "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"};
  std::vector<Convention> out;
  for (Frame f : {Frame::intrinsic, Frame::extrinsic})
    for (const char* s : kSequences) {
      Convention c;
      for (std::size_t i = 0; i < 3; ++i) c.axes[i] = *detail::axis_from_letter(s[i]);
      c.frame = f;
      out.push_back(c);
    }
  return out;
}

/// A one-paragraph list of every accepted convention string, for error messages and --help.
[[nodiscard]] inline std::string valid_convention_names() {
  std::string s = "intrinsic (upper case): ";
  const auto all = all_conventions();
  for (std::size_t i = 0; i < 12; ++i) s += all[i].name() + (i + 1 < 12 ? " " : "");
  s += "; extrinsic (lower case): ";
  for (std::size_t i = 12; i < 24; ++i) s += all[i].name() + (i + 1 < 24 ? " " : "");
  s += "; transforms3d style: r<seq> (rotating = intrinsic) or s<seq> (static = extrinsic), "
       "e.g. rzyx sxyz; presets: rpy (= xyz: roll, pitch, yaw), ypr (= ZYX)";
  return s;
}

}  // namespace gimbal

#pragma once
// Frame conventions as values: which physical direction each of +x, +y, +z points to, written as
// three letters (FLU, NED, RDF, ...), with the handedness derived. docs/frames.md has the model,
// the presets and their sources.
//
// The type is FrameConvention, not Frame: gimbal::Frame already names intrinsic/extrinsic
// (core/convention.hpp), and a frame convention is to axes what a Convention is to Euler angles.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gimbal/core/mat3.hpp"

// The parsers catch std::bad_alloc (a message string, a preset table) and answer "no frame".
// A build without exceptions (the web page's WebAssembly module, -fno-exceptions) has nothing
// to catch: an allocation failure aborts there, as every other allocation does.
#if defined(__cpp_exceptions)
#define GIMBAL_DETAIL_TRY try
#define GIMBAL_DETAIL_CATCH_ALL catch (...)
#else
#define GIMBAL_DETAIL_TRY if (true)
#define GIMBAL_DETAIL_CATCH_ALL else
#endif

namespace gimbal {

/// A physical direction, on one of three lines: forward/back, left/right, up/down. Local world
/// frames name the same lines north/south, west/east, up/down; when a body letter meets a world
/// letter (a basis change between, say, Unity's RUF and ENU) forward is north, left is west and
/// right is east, the identification of Unity's ROS-TCP-Connector (docs/frames.md, "Model").
enum class Direction : std::uint8_t { forward, back, left, right, up, down };

/// The letters of a frame convention: body (F B L R U D, for bodies and cameras) or world
/// (N S W E U D, for local tangent planes). U and D belong to both.
enum class FrameLetters : std::uint8_t { body, world };

/// The directions of +x, +y, +z. Build with parse() or one of the presets. `letters` only
/// records the family the frame was written in, for letters_name(): ENU and RFU are the same
/// frame (operator== compares the directions).
struct FrameConvention {
  std::array<Direction, 3> axes{Direction::forward, Direction::left, Direction::up};
  FrameLetters letters = FrameLetters::body;

  /// The line a direction lies on: 0 forward/back (north/south), 1 left/right (west/east),
  /// 2 up/down.
  [[nodiscard]] static constexpr int line(Direction d) noexcept { return static_cast<int>(d) / 2; }
  /// +1 for forward, left, up (north, west, up); -1 for their opposites.
  [[nodiscard]] static constexpr int sign(Direction d) noexcept {
    return static_cast<int>(d) % 2 == 0 ? 1 : -1;
  }

  /// Three directions on three different lines: every function taking a FrameConvention
  /// requires this; parse() returns only valid ones.
  [[nodiscard]] constexpr bool is_valid() const noexcept {
    return line(axes[0]) != line(axes[1]) && line(axes[1]) != line(axes[2]) &&
           line(axes[0]) != line(axes[2]);
  }

  /// The matrix whose column i is axis i written in the reference basis (forward, left, up) =
  /// (north, west, up): v_ref = M v_frame. Its entries are 0 and +-1.
  template <class T>
  [[nodiscard]] constexpr Mat3<T> to_reference() const noexcept {
    Mat3<T> M{};
    for (int i = 0; i < 3; ++i) M(line(axes[i]), i) = T(sign(axes[i]));
    return M;
  }

  /// +1 when x cross y = z (right-handed), -1 when x cross y = -z (left-handed): the
  /// determinant of to_reference(), whose reference basis (F, L, U) is right-handed.
  [[nodiscard]] constexpr int handedness() const noexcept {
    return static_cast<int>(determinant(to_reference<double>()));
  }
  [[nodiscard]] constexpr bool is_right_handed() const noexcept { return handedness() > 0; }

  /// The three letters, upper case: "FLU", "NED", "RUF".
  [[nodiscard]] std::string letters_name() const {
    static constexpr char kBody[] = "FBLRUD";
    static constexpr char kWorld[] = "NSWEUD";
    std::string s(3, ' ');
    for (std::size_t i = 0; i < 3; ++i)
      s[i] = (letters == FrameLetters::world ? kWorld : kBody)[static_cast<int>(axes[i])];
    return s;
  }

  /// Parses a frame convention: a preset name (enu, ned, flu, frd, rdf, rub, unity, unreal,
  /// blender, gltf, opencv, opengl; see frame_presets()) or three letters in either case, one
  /// for each of +x, +y, +z, all body letters (F/B, L/R, U/D) or all world letters (N/S, E/W,
  /// U/D), each line once. Returns nothing for anything else; frame_parse_error() says why.
  [[nodiscard]] static std::optional<FrameConvention> parse(std::string_view text) noexcept;

  [[nodiscard]] friend constexpr bool operator==(const FrameConvention& a,
                                                 const FrameConvention& b) noexcept {
    return a.axes[0] == b.axes[0] && a.axes[1] == b.axes[1] && a.axes[2] == b.axes[2];
  }
  [[nodiscard]] friend constexpr bool operator!=(const FrameConvention& a,
                                                 const FrameConvention& b) noexcept {
    return !(a == b);
  }
};

/// A named frame convention and where the convention is stated.
struct FramePreset {
  const char* name;
  const char* letters;  ///< +x +y +z
  const char* meaning;
  const char* source;
};

/// The presets, in the order `gimbal frames` lists them (docs/frames.md, "Presets").
[[nodiscard]] inline const std::vector<FramePreset>& frame_presets() {
  static const std::vector<FramePreset> kPresets = {
      {"enu", "ENU", "local world: x east, y north, z up (ROS world frames)",
       "REP 103, references [15]"},
      {"ned", "NED", "local world: x north, y east, z down (aerospace, PX4 local frame)",
       "PX4 user guide, references [16]"},
      {"flu", "FLU", "body: x forward, y left, z up (ROS base_link)", "REP 103, references [15]"},
      {"frd", "FRD", "body: x forward, y right, z down (aerospace, PX4 body frame)",
       "PX4 user guide, references [16]"},
      {"rdf", "RDF", "camera: x right, y down, z forward (OpenCV, ROS *_optical_frame)",
       "OpenCV camera model, REP 103 suffix frames, references [15], [17]"},
      {"rub", "RUB", "camera: x right, y up, z back (OpenGL, three.js cameras)",
       "OpenGL / three.js camera, references [18]"},
      {"unity", "RUF", "Unity: x right, y up, z forward; left-handed",
       "Unity manual, references [19]"},
      {"unreal", "FRU", "Unreal: x forward, y right, z up; left-handed",
       "Unreal Engine coordinate system, references [20]"},
      {"blender", "LBU", "Blender: z up, an object's front facing -y (x its left, y its back)",
       "Blender glTF exporter axis conversion, references [21]"},
      {"gltf", "LUF", "glTF: y up, +z the asset's front, -x its right (x its left)",
       "glTF 2.0 specification 3.4, references [22]"},
      {"opencv", "RDF", "alias of rdf", "references [17]"},
      {"opengl", "RUB", "alias of rub", "references [18]"},
  };
  return kPresets;
}

namespace detail {

struct LetterValue {
  Direction direction;
  int family;  ///< 0 body only, 1 world only, 2 both (U, D)
};

[[nodiscard]] constexpr std::optional<LetterValue> frame_letter(char c) noexcept {
  switch (c) {
    case 'F':
    case 'f':
      return LetterValue{Direction::forward, 0};
    case 'B':
    case 'b':
      return LetterValue{Direction::back, 0};
    case 'L':
    case 'l':
      return LetterValue{Direction::left, 0};
    case 'R':
    case 'r':
      return LetterValue{Direction::right, 0};
    case 'N':
    case 'n':
      return LetterValue{Direction::forward, 1};
    case 'S':
    case 's':
      return LetterValue{Direction::back, 1};
    case 'W':
    case 'w':
      return LetterValue{Direction::left, 1};
    case 'E':
    case 'e':
      return LetterValue{Direction::right, 1};
    case 'U':
    case 'u':
      return LetterValue{Direction::up, 2};
    case 'D':
    case 'd':
      return LetterValue{Direction::down, 2};
    default:
      return std::nullopt;
  }
}

[[nodiscard]] inline bool same_name(std::string_view a, const char* b) noexcept {
  std::size_t i = 0;
  for (; i < a.size() && b[i] != '\0'; ++i) {
    const char c = (a[i] >= 'A' && a[i] <= 'Z') ? static_cast<char>(a[i] - 'A' + 'a') : a[i];
    if (c != b[i]) return false;
  }
  return i == a.size() && b[i] == '\0';
}

/// Three letters -> a convention, or the reason it is not one ("" when it is).
[[nodiscard]] inline std::string parse_frame_letters(std::string_view s, FrameConvention& out) {
  if (s.size() != 3)
    return "a frame is a preset name or three letters (one for each of +x, +y, +z), not " +
           std::to_string(s.size()) + " characters";
  int family = 2;
  for (std::size_t i = 0; i < 3; ++i) {
    const auto v = frame_letter(s[i]);
    if (!v)
      return std::string("unknown letter '") + s[i] + "' for +" + "xyz"[i] +
             " (letters: F B L R U D for bodies and cameras, N S E W U D for world frames)";
    if (v->family != 2) {
      if (family != 2 && family != v->family)
        return "mixes body letters (F B L R) with world letters (N S E W); use one family, "
               "e.g. FLU or ENU";
      family = v->family;
    }
    out.axes[i] = v->direction;
  }
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = i + 1; j < 3; ++j)
      if (FrameConvention::line(out.axes[i]) == FrameConvention::line(out.axes[j]))
        return std::string("+") + "xyz"[i] + " and +" + "xyz"[j] + " ('" + s[i] + "', '" + s[j] +
               "') lie on the same line; each of forward/back, left/right, up/down (north/south, "
               "east/west, up/down) must appear once";
  out.letters = family == 1 ? FrameLetters::world : FrameLetters::body;
  return "";
}

}  // namespace detail

/// Why `text` is not a frame convention ("" when it is one): the letter and axis at fault, and
/// the valid forms.
[[nodiscard]] inline std::string frame_parse_error(std::string_view text) {
  for (const FramePreset& p : frame_presets())
    if (detail::same_name(text, p.name)) return "";
  FrameConvention f;
  return detail::parse_frame_letters(text, f);
}

inline std::optional<FrameConvention> FrameConvention::parse(std::string_view text) noexcept {
  GIMBAL_DETAIL_TRY {
    for (const FramePreset& p : frame_presets())
      if (detail::same_name(text, p.name)) text = p.letters;
    FrameConvention f;
    if (!detail::parse_frame_letters(text, f).empty()) return std::nullopt;
    return f;
  }
  GIMBAL_DETAIL_CATCH_ALL {  // std::bad_alloc from a message string: no frame then
    return std::nullopt;
  }
}

/// A one-paragraph list of every accepted frame string, for error messages and --help.
[[nodiscard]] inline std::string valid_frame_names() {
  std::string s = "presets:";
  for (const FramePreset& p : frame_presets()) s += std::string(" ") + p.name;
  s += "; or three letters for +x +y +z from F/B L/R U/D (bodies, cameras) or N/S E/W U/D "
       "(world frames), each line once, e.g. FLU FRD RDF ENU NED";
  return s;
}

}  // namespace gimbal

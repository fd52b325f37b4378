// Fuzz target: Convention::parse on arbitrary bytes.
//
// Properties (abort on violation):
// - parse accepts exactly the spellings of the specification below, written out independently
//   of convention.hpp: 12 axis sequences (no axis twice in a row) x {upper case = intrinsic,
//   lower case = extrinsic, "r" + lower = intrinsic, "s" + lower = extrinsic}, plus the presets
//   rpy (= xyz) and ypr (= ZYX); and returns the specified value;
// - an accepted convention is one of all_conventions(); its name() is three letters, upper
//   case exactly when intrinsic, no axis twice in a row, proper exactly when the first and
//   last letters agree; name() parses back to the same convention and appears in
//   valid_convention_names();
// - rejected input returns nothing (and nothing crashes, leaks or reads out of bounds).

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>

#include "fuzz_check.hpp"
#include "gimbal/core/convention.hpp"

namespace {

using gimbal::Axis;
using gimbal::Convention;
using gimbal::Frame;

Axis axis_of(char lower) { return lower == 'x' ? Axis::x : lower == 'y' ? Axis::y : Axis::z; }

const std::map<std::string, Convention>& specification() {
  static const std::map<std::string, Convention> spec = [] {
    std::map<std::string, Convention> m;
    const char letters[3] = {'x', 'y', 'z'};
    for (char a : letters)
      for (char b : letters)
        for (char c : letters) {
          if (a == b || b == c) continue;
          const std::string lower{a, b, c};
          const std::string upper{static_cast<char>(a - 'a' + 'A'),
                                  static_cast<char>(b - 'a' + 'A'),
                                  static_cast<char>(c - 'a' + 'A')};
          const Convention in{{axis_of(a), axis_of(b), axis_of(c)}, Frame::intrinsic};
          const Convention ex{{axis_of(a), axis_of(b), axis_of(c)}, Frame::extrinsic};
          m[upper] = in;
          m[lower] = ex;
          m["r" + lower] = in;
          m["s" + lower] = ex;
        }
    m["rpy"] = Convention{{Axis::x, Axis::y, Axis::z}, Frame::extrinsic};
    m["ypr"] = Convention{{Axis::z, Axis::y, Axis::x}, Frame::intrinsic};
    return m;
  }();
  return spec;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const std::string shown(text.substr(0, 64));
  const auto parsed = Convention::parse(text);
  const auto& spec = specification();
  const auto it = spec.find(std::string(text));

  GIMBAL_FUZZ_CHECK(parsed.has_value() == (it != spec.end()), "input \"%s\" (%zu bytes): parse %s",
                    shown.c_str(), size, parsed ? "accepted" : "rejected");
  if (!parsed) return 0;
  GIMBAL_FUZZ_CHECK(*parsed == it->second, "input \"%s\": parsed to %s", shown.c_str(),
                    parsed->name().c_str());

  bool listed = false;
  for (const Convention& c : gimbal::all_conventions()) listed = listed || c == *parsed;
  GIMBAL_FUZZ_CHECK(listed, "input \"%s\": not one of all_conventions()", shown.c_str());

  const std::string name = parsed->name();
  GIMBAL_FUZZ_CHECK(name.size() == 3, "name \"%s\"", name.c_str());
  for (char ch : name) {
    const bool upper = ch == 'X' || ch == 'Y' || ch == 'Z';
    const bool lower = ch == 'x' || ch == 'y' || ch == 'z';
    GIMBAL_FUZZ_CHECK(upper || lower, "name \"%s\" has a non-axis letter", name.c_str());
    GIMBAL_FUZZ_CHECK(upper == parsed->is_intrinsic(), "name \"%s\": case does not match frame",
                      name.c_str());
  }
  GIMBAL_FUZZ_CHECK(name[0] != name[1] && name[1] != name[2], "name \"%s\" repeats an axis",
                    name.c_str());
  GIMBAL_FUZZ_CHECK(parsed->is_proper() == (name[0] == name[2]), "name \"%s\": is_proper wrong",
                    name.c_str());
  const auto again = Convention::parse(name);
  GIMBAL_FUZZ_CHECK(again && *again == *parsed, "name \"%s\" of input \"%s\" does not parse back",
                    name.c_str(), shown.c_str());
  GIMBAL_FUZZ_CHECK(gimbal::valid_convention_names().find(name) != std::string::npos,
                    "name \"%s\" missing from valid_convention_names()", name.c_str());
  return 0;
}

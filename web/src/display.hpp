#pragma once
// How the page writes a number for a person (docs/web.md, "Display precision"). One rule for
// every output, panel text and message the page composes:
//
// - A value belongs to a group that is read together: a matrix, a quaternion, a unit axis, a
//   rotation vector, the Euler angles (both solutions), or a single angle. `digits` significant
//   digits count from the group's largest |value| (at least 0.1, so a group of pure rounding
//   noise reads 0), and every value of the group is rounded to that same decimal place:
//   columns line up, a value below that place (4.7e-17 next to entries of size 1) reads 0,
//   never -0, trailing zeros are dropped, so a value that is an integer to that place
//   (29.999999999999993 at 10 digits) reads as the integer.
// - A measure (a distance, an error, a bound, a lock distance, a residual) is a magnitude whose
//   smallness is the information: 3 significant digits (fewer when `digits` is smaller), as
//   the CLI writes them in its messages.
// - Full precision: every number in the shortest form that reads back as the same double
//   (std::to_chars), -0 written 0. Copied values, "copy as" snippets and the URL always have it.

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <string>

#include "format.hpp"  // apps/cli: format_double

namespace gimbal::web {

struct Display {
  int digits = 10;    ///< significant digits of a group's largest value (1..17)
  bool full = false;  ///< shortest round-trip instead
};

/// The smallest scale digits count from: a group whose values are all below it (rounding
/// noise, a tiny rotation vector) is rounded as if its largest value were 0.1.
inline constexpr double kScaleFloor = 0.1;

/// max(kScaleFloor, largest finite |v_i|): the scale digits count from.
[[nodiscard]] inline double group_scale(const double* v, std::size_t n) {
  double s = kScaleFloor;
  for (std::size_t i = 0; i < n; ++i)
    if (std::isfinite(v[i])) s = std::max(s, std::abs(v[i]));
  return s;
}

/// `v` as shown in a group of scale `scale` (group_scale).
[[nodiscard]] inline std::string shown(double v, double scale, const Display& d) {
  if (d.full || !std::isfinite(v) || !(scale < 1e15))
    return cli::format_double(v, d.full ? 0 : d.digits);
  const int decimals = std::max(0, d.digits - 1 - static_cast<int>(std::floor(std::log10(scale))));
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
  std::string s(buf, r.ptr);
  if (s.find('.') != std::string::npos) {
    s.erase(s.find_last_not_of('0') + 1);
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

/// A value that is a group of its own (an angle in a sentence, a determinant).
[[nodiscard]] inline std::string shown(double v, const Display& d) {
  return shown(v, group_scale(&v, 1), d);
}

/// A distance, error, bound or other magnitude: 3 significant digits, or full precision.
[[nodiscard]] inline std::string measure(double v, const Display& d) {
  return cli::format_double(v, d.full ? 0 : std::min(d.digits, 3));
}

}  // namespace gimbal::web

#include "row_parser.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <system_error>

namespace gimbal::cli {

namespace {

// Tokens longer than this that from_chars reports out of range are "too large" without a
// second look; a tiny number needs far fewer characters to be written (e.g. 1e-400).
constexpr std::size_t kMaxRangeRecheck = 127;

constexpr bool is_blank(char c) noexcept {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

constexpr bool ends_token(char c) noexcept { return is_blank(c) || c == ',' || c == '#'; }

constexpr RowResult error_at(std::size_t index, std::string_view problem) noexcept {
  return {RowStatus::error, index + 1, problem};
}

// from_chars reports result_out_of_range for both overflow and underflow, leaving the value
// untouched; strtod (C locale: gimbal never calls setlocale) tells them apart, rounding
// underflow to a subnormal or zero and overflow to HUGE_VAL.
bool parse_out_of_range(const char* first, const char* last, double& value) noexcept {
  const auto length = static_cast<std::size_t>(last - first);
  if (length > kMaxRangeRecheck) return false;
  char copy[kMaxRangeRecheck + 1];
  std::memcpy(copy, first, length);
  copy[length] = '\0';
  const double v = std::strtod(copy, nullptr);
  if (std::isinf(v)) return false;
  value = v;
  return true;
}

RowResult parse(std::string_view line, std::size_t expected_count, double* out,
                bool allow_nonfinite) noexcept {
  const char* const base = line.data();
  const std::size_t n = line.size();
  std::size_t i = 0;
  std::size_t count = 0;
  bool after_comma = false;  // a comma was read and its value has not come yet
  for (;;) {
    while (i < n && is_blank(base[i])) ++i;
    if (i == n || base[i] == '#') {
      if (after_comma) return error_at(i, "empty field");
      break;
    }
    if (base[i] == ',') {
      if (after_comma || count == 0) return error_at(i, "empty field");
      after_comma = true;
      ++i;
      continue;
    }
    const std::size_t start = i;
    if (count == expected_count) return error_at(start, "too many numbers");
    std::size_t p = i;
    if (base[p] == '+') {
      ++p;
      // from_chars itself takes one '-' and no '+'; "+-1" and "++1" stay malformed.
      if (p == n || base[p] == '-' || base[p] == '+') return error_at(start, "not a number");
    }
    double value = 0;
    const auto r = std::from_chars(base + p, base + n, value, std::chars_format::general);
    std::size_t end = static_cast<std::size_t>(r.ptr - base);
    if (r.ec == std::errc::invalid_argument) return error_at(start, "not a number");
    if (end < n && !ends_token(base[end])) return error_at(start, "not a number");
    if (r.ec == std::errc::result_out_of_range &&
        !parse_out_of_range(base + p, base + end, value))
      return error_at(start, "number too large for a double");
    if (!allow_nonfinite) {
      if (std::isnan(value)) return error_at(start, "NaN is not allowed");
      if (std::isinf(value)) return error_at(start, "infinity is not allowed");
    }
    out[count++] = value;
    after_comma = false;
    i = end;
  }
  if (count == 0) return {RowStatus::skip, 0, {}};
  if (count < expected_count) return error_at(i, "too few numbers");
  return {RowStatus::values, 0, {}};
}

}  // namespace

RowResult parse_row(std::string_view line, std::size_t expected_count, double* out) noexcept {
  return parse(line, expected_count, out, false);
}

RowResult parse_row_allow_nonfinite(std::string_view line, std::size_t expected_count,
                                    double* out) noexcept {
  return parse(line, expected_count, out, true);
}

}  // namespace gimbal::cli

#include "row_parser.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <system_error>

namespace gimbal::cli {

namespace {

// A double, or the midpoint of two, has at most 767 significant decimal digits; a number
// written with more rounds as its first kKeptDigits digits followed by one non-zero digit
// standing for the rest (when any of it is non-zero), so that is all strtod needs to see.
constexpr std::size_t kKeptDigits = 780;

constexpr bool is_blank(char c) noexcept {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

constexpr bool ends_token(char c) noexcept { return is_blank(c) || c == ',' || c == '#'; }

constexpr RowResult error_at(std::size_t index, std::string_view problem) noexcept {
  return {RowStatus::error, index + 1, problem};
}

// from_chars reports result_out_of_range for both overflow and underflow, leaving the value
// untouched; strtod (C locale: gimbal never calls setlocale) tells them apart, rounding
// underflow to a subnormal or zero and overflow to HUGE_VAL. [first, last) is what from_chars
// read: [-]digits[.digits][(e|E)[+|-]digits]. It is copied, NUL-terminated, into a fixed
// buffer without leading zeros and with at most kKeptDigits + 1 significant digits, so a
// token of any length is read the way strtod reads it whole.
bool parse_out_of_range(const char* first, const char* last, double& value) noexcept {
  char copy[kKeptDigits + 32];
  std::size_t n = 0;
  const char* p = first;
  if (p < last && *p == '-') copy[n++] = *p++;
  long long shift = 0;  // decimal exponent to add for the digits dropped or the point moved
  std::size_t kept = 0;
  bool sticky = false, point = false;
  for (; p < last && (std::isdigit(static_cast<unsigned char>(*p)) || *p == '.'); ++p) {
    if (*p == '.') {
      point = true;
      continue;
    }
    if (kept == 0 && *p == '0') {  // leading zero: after the point it scales the number down
      if (point) --shift;
      continue;
    }
    if (kept < kKeptDigits) {
      copy[n++] = *p;
      ++kept;
      if (point) --shift;
    } else {
      sticky |= *p != '0';
      if (!point) ++shift;
    }
  }
  if (kept == 0) {  // every digit zero: from_chars does not call that out of range
    value = n == 1 ? -0.0 : 0.0;
    return true;
  }
  if (sticky) copy[n++] = '1', --shift;
  long long exponent = 0;
  if (p < last && (*p == 'e' || *p == 'E')) {
    ++p;
    const bool negative = p < last && *p == '-';
    if (p < last && (*p == '-' || *p == '+')) ++p;
    for (; p < last; ++p)
      exponent = std::min(exponent * 10 + (*p - '0'), 1000000000000000LL);  // saturate
    if (negative) exponent = -exponent;
  }
  const int written = std::snprintf(copy + n, sizeof copy - n, "e%lld", exponent + shift);
  if (written < 0) return false;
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
    if (r.ec == std::errc::result_out_of_range && !parse_out_of_range(base + p, base + end, value))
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

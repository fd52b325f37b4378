#include "paste.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <utility>

namespace gimbal::web {

namespace {

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
bool is_separator(char c) { return is_blank(c) || c == ',' || c == ';' || c == '[' || c == ']'; }

/// "line 2, column 5" (1-based; the line only when the text has several).
std::string where(std::string_view text, std::size_t offset) {
  std::size_t line = 1, column = 1;
  bool multi = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\n') {
      multi = true;
      if (i < offset) {
        ++line;
        column = 1;
      }
    } else if (i < offset) {
      ++column;
    }
  }
  return (multi ? "line " + std::to_string(line) + ", " : std::string()) + "column " +
         std::to_string(column);
}

/// The token as quoted in a message: at most 24 bytes, cut on a UTF-8 character boundary.
std::string quoted(std::string_view token) {
  if (token.size() <= 24) return "\"" + std::string(token) + "\"";
  std::size_t n = 24;
  while (n > 0 && (static_cast<unsigned char>(token[n]) & 0xC0) == 0x80) --n;
  return "\"" + std::string(token.substr(0, n)) + "...\"";
}

/// The message names the value (when there is one), then the place: `value 3 ("x"), column 7:
/// not a number`, as the CLI does.
PasteResult fail(std::string_view text, std::size_t offset, std::size_t count,
                 const std::string& what, const std::string& value_name = {}) {
  PasteResult r;
  r.count = count;
  r.offset = offset;
  r.message = (value_name.empty() ? "" : value_name + ", ") + where(text, offset) + ": " + what;
  return r;
}

/// Strips `array(...)`, `np.array(...)`, `numpy.array(...)` around the data; returns the
/// offset and length of what is inside (or the whole text).
std::string_view unwrap_array(std::string_view text, std::size_t& start) {
  std::size_t b = 0, e = text.size();
  while (b < e && is_blank(text[b])) ++b;
  while (e > b && is_blank(text[e - 1])) --e;
  start = 0;
  for (std::string_view prefix : {"numpy.array(", "np.array(", "array("}) {
    if (text.substr(b, prefix.size()) == prefix && e > b + prefix.size() && text[e - 1] == ')') {
      start = b + prefix.size();
      return text.substr(start, e - 1 - start);
    }
  }
  return text;
}

}  // namespace

PasteResult parse_pasted(std::string_view full, std::size_t expected, const std::string& what,
                         double* out) {
  std::size_t base = 0;
  const std::string_view text = unwrap_array(full, base);
  const std::size_t n = text.size();
  std::size_t count = 0, depth = 0, open_at = 0;
  bool after_comma = false, any = false;
  std::size_t comma_at = 0;
  std::vector<std::string> tokens;
  const std::string names = " (" + std::to_string(expected) + " numbers: " + what + ")";
  for (std::size_t i = 0; i < n;) {
    const char c = text[i];
    if (is_blank(c)) {
      ++i;
      continue;
    }
    if (c == '[') {
      if (depth == 0) open_at = i;
      ++depth;
      ++i;
      continue;
    }
    if (c == ']' || c == ',' || c == ';') {
      if (after_comma)
        return fail(full, base + comma_at, count,
                    "empty field (nothing between this comma and the next separator)");
      if (c == ']') {
        if (depth == 0) return fail(full, base + i, count, "']' without a matching '['");
        --depth;
      } else if (c == ',') {
        if (!any)
          return fail(full, base + i, count, "empty field (a comma before the first number)");
        after_comma = true;
        comma_at = i;
      }
      ++i;
      continue;
    }
    // A number: everything up to the next separator.
    std::size_t j = i;
    while (j < n && !is_separator(text[j])) ++j;
    const std::string token(text.substr(i, j - i));
    const std::string value_name =
        "value " + std::to_string(count + 1) + " (" + quoted(token) + ")";
    std::size_t skip = token[0] == '+' ? 1 : 0;
    const bool hex_or_named = token.find_first_of("xXpP", 0) != std::string::npos ||
                              token.find_first_of("nNiI", 0) != std::string::npos;
    const bool signed_twice = skip && token.size() > 1 && (token[1] == '+' || token[1] == '-');
    char* end = nullptr;
    errno = 0;
    const double v = hex_or_named || signed_twice ? 0 : std::strtod(token.c_str() + skip, &end);
    if (hex_or_named || signed_twice || end != token.c_str() + token.size()) {
      const std::string lower = [&] {
        std::string s;
        for (char ch : token) s += static_cast<char>(ch >= 'A' && ch <= 'Z' ? ch - 'A' + 'a' : ch);
        return s;
      }();
      const std::string_view t =
          std::string_view(lower).substr(lower[0] == '+' || lower[0] == '-' ? 1 : 0);
      if (t == "nan") return fail(full, base + i, count, "NaN is not allowed", value_name);
      if (t == "inf" || t == "infinity")
        return fail(full, base + i, count, "infinity is not allowed", value_name);
      return fail(full, base + i, count, "not a number", value_name);
    }
    if (std::isinf(v) || (errno == ERANGE && std::abs(v) > 1))
      return fail(full, base + i, count, "number too large for a double", value_name);
    if (count == expected) return fail(full, base + i, count, "too many numbers" + names);
    out[count++] = v;
    tokens.push_back(token);
    any = true;
    after_comma = false;
    i = j;
  }
  if (after_comma)
    return fail(full, base + comma_at, count, "empty field (a comma after the last number)");
  if (depth != 0) return fail(full, base + open_at, count, "'[' is never closed");
  if (count < expected) {
    PasteResult r =
        fail(full, base + n, count, "too few numbers, found " + std::to_string(count) + names);
    if (count == 0) r.message = "no numbers given" + names;
    return r;
  }
  PasteResult r;
  r.ok = true;
  r.count = count;
  r.tokens = std::move(tokens);
  return r;
}

}  // namespace gimbal::web

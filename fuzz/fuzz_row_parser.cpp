// Fuzz target: the CLI's row parser, gimbal::cli::parse_row and parse_row_allow_nonfinite
// (apps/cli/row_parser.hpp).
//
// Input: byte 0 picks expected_count = 1 + byte % 16 and, with bit 4 (byte & 16), the variant
// that accepts NaN and infinity (`gimbal check`); the rest is the line.
// Properties (abort on violation), all from the rules in row_parser.hpp:
// - the parser writes nothing outside out[0, expected_count): the output sits in a heap block
//   of exactly expected_count doubles (ASan reports any access past it) and is checked again
//   against a second, guarded copy filled with a sentinel bit pattern; two calls agree;
// - status values: the line, with its comment cut at the first '#' and split independently at
//   blanks and commas, has exactly expected_count tokens, and each reads with strtod (an
//   independent reader) to the same bits the parser wrote; the numbers are finite (parse_row)
//   and, formatted again with std::to_chars (shortest round-trip) and joined with the line's
//   separator, parse back to status values with identical bits (-0 stays -0; NaN stays NaN);
// - status skip: the line before the first '#' is blanks only;
// - status error: problem is one of the seven documented messages; 1 <= column <= size + 1
//   (a 1-based byte column); a number's problem ("not a number", "NaN ...", "infinity ...",
//   "number too large ...", "too many numbers") points at the first byte of a token (not a
//   blank, comma or '#', and at the start of the line or after a blank or comma); "empty field"
//   points at a comma, a '#' or the end; "too few numbers" at the end or at the '#'; and the
//   token strtod reads as NaN for "NaN ...", as an infinity for "infinity ..." and "too large"
//   (so a tiny number is never called too large);
// - the two variants agree: where parse_row gives values, so does parse_row_allow_nonfinite,
//   with the same bits; where the latter gives finite values only, parse_row gives them too;
// - any status: the call returns (no crash, hang, leak or undefined behaviour).

#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "fuzz_check.hpp"
#include "row_parser.hpp"

namespace {

using gimbal::cli::parse_row;
using gimbal::cli::parse_row_allow_nonfinite;
using gimbal::cli::RowResult;
using gimbal::cli::RowStatus;

using Parser = RowResult (*)(std::string_view, std::size_t, double*) noexcept;

constexpr std::uint64_t kSentinel = 0x7ff4dead5eed0001ULL;  // a signalling NaN no parser makes
constexpr std::size_t kGuard = 8;

// The parser's blanks, from row_parser.hpp: space, tab, '\r' (and '\v', '\f').
bool blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// Same value: identical bits, or both NaN with the same sign (a NaN's payload is not data).
bool same_value(double a, double b) {
  if (std::isnan(a) || std::isnan(b))
    return std::isnan(a) && std::isnan(b) && std::signbit(a) == std::signbit(b);
  return std::memcmp(&a, &b, sizeof a) == 0;
}

RowResult parse_guarded(Parser parse, std::string_view line, std::size_t n,
                        std::vector<double>& values) {
  // Exactly n doubles on the heap: ASan catches a write or read past the end.
  std::unique_ptr<double[]> exact(new double[n]);
  std::vector<std::uint64_t> guarded(n + kGuard, kSentinel);
  const RowResult r = parse(line, n, exact.get());
  const RowResult r2 = parse(line, n, reinterpret_cast<double*>(guarded.data()));
  GIMBAL_FUZZ_CHECK(r.status == r2.status && r.column == r2.column && r.problem == r2.problem,
                    "two calls on the same line disagree");
  for (std::size_t k = n; k < n + kGuard; ++k)
    GIMBAL_FUZZ_CHECK(guarded[k] == kSentinel, "out[%zu] written with expected_count %zu", k, n);
  values.assign(exact.get(), exact.get() + (r.status == RowStatus::values ? n : 0));
  if (r.status == RowStatus::values)
    for (std::size_t k = 0; k < n; ++k)
      GIMBAL_FUZZ_CHECK(std::memcmp(&values[k], &guarded[k], sizeof(double)) == 0,
                        "value %zu differs between two calls", k);
  return r;
}

// The tokens of the line before its first '#', split at blanks and commas (an independent
// reading of the row syntax; empty pieces dropped).
std::vector<std::string> tokens(std::string_view line) {
  const std::string_view data = line.substr(0, line.find('#'));
  std::vector<std::string> out;
  std::string cur;
  for (char c : data) {
    if (blank(c) || c == ',') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

void check_values(Parser parse, bool allow_nonfinite, std::string_view line, std::size_t n,
                  const std::vector<double>& values) {
  const auto t = tokens(line);
  GIMBAL_FUZZ_CHECK(t.size() == n, "values from %zu tokens, expected_count %zu", t.size(), n);
  std::string again;
  const char sep = line.find(',') != std::string_view::npos ? ',' : ' ';
  for (std::size_t k = 0; k < n; ++k) {
    if (!allow_nonfinite)
      GIMBAL_FUZZ_CHECK(std::isfinite(values[k]), "value %zu is %g", k, values[k]);
    char* end = nullptr;
    const double ref = std::strtod(t[k].c_str(), &end);
    GIMBAL_FUZZ_CHECK(end == t[k].c_str() + t[k].size(),
                      "token %zu \"%s\" accepted but not all a number for strtod", k, t[k].c_str());
    GIMBAL_FUZZ_CHECK(same_value(ref, values[k]), "token %zu \"%s\": parser %a, strtod %a", k,
                      t[k].c_str(), values[k], ref);
    char buf[64];
    const auto res = std::to_chars(buf, buf + sizeof(buf), values[k]);
    GIMBAL_FUZZ_CHECK(res.ec == std::errc(), "to_chars failed");
    if (k) again += sep;
    again.append(buf, res.ptr);
  }
  std::vector<double> values2;
  const RowResult r2 = parse_guarded(parse, again, n, values2);
  GIMBAL_FUZZ_CHECK(r2.status == RowStatus::values, "re-formatted line \"%s\" not accepted",
                    again.c_str());
  for (std::size_t k = 0; k < n; ++k)
    GIMBAL_FUZZ_CHECK(same_value(values[k], values2[k]),
                      "re-formatted line \"%s\" parses to other bits", again.c_str());
}

void check_error(std::string_view line, const RowResult& r) {
  const std::string_view p = r.problem;
  const bool number_problem = p == "not a number" || p == "NaN is not allowed" ||
                              p == "infinity is not allowed" ||
                              p == "number too large for a double" || p == "too many numbers";
  GIMBAL_FUZZ_CHECK(number_problem || p == "empty field" || p == "too few numbers",
                    "undocumented problem \"%.*s\"", static_cast<int>(p.size()), p.data());
  GIMBAL_FUZZ_CHECK(r.column >= 1 && r.column <= line.size() + 1,
                    "error column %zu in a line of %zu bytes", r.column, line.size());
  const std::size_t i = r.column - 1;
  const bool at_end = i == line.size();
  if (number_problem) {
    GIMBAL_FUZZ_CHECK(!at_end && !blank(line[i]) && line[i] != ',' && line[i] != '#',
                      "\"%.*s\" at column %zu, not the start of a token",
                      static_cast<int>(p.size()), p.data(), r.column);
    GIMBAL_FUZZ_CHECK(i == 0 || blank(line[i - 1]) || line[i - 1] == ',',
                      "\"%.*s\" at column %zu, inside a token", static_cast<int>(p.size()),
                      p.data(), r.column);
    // What the number is, read independently by strtod on the token (up to the next blank,
    // comma or '#'): NaN, an infinity, or (too large) a finite spelling that overflows.
    std::size_t j = i;
    while (j < line.size() && !blank(line[j]) && line[j] != ',' && line[j] != '#') ++j;
    const std::string token(line.substr(i, j - i));
    const double ref = std::strtod(token.c_str(), nullptr);
    if (p == "NaN is not allowed")
      GIMBAL_FUZZ_CHECK(std::isnan(ref), "\"%s\" called NaN, strtod reads %a", token.c_str(), ref);
    if (p == "infinity is not allowed" || p == "number too large for a double")
      GIMBAL_FUZZ_CHECK(std::isinf(ref), "\"%s\": %.*s, strtod reads %a", token.c_str(),
                        static_cast<int>(p.size()), p.data(), ref);
  } else if (p == "empty field") {
    GIMBAL_FUZZ_CHECK(at_end || line[i] == ',' || line[i] == '#', "empty field at column %zu",
                      r.column);
  } else {
    GIMBAL_FUZZ_CHECK(at_end || line[i] == '#', "too few numbers at column %zu", r.column);
  }
}

void check_one(bool allow_nonfinite, std::string_view line, std::size_t n, RowResult& r,
               std::vector<double>& values) {
  const Parser parse = allow_nonfinite ? parse_row_allow_nonfinite : parse_row;
  r = parse_guarded(parse, line, n, values);
  switch (r.status) {
    case RowStatus::values:
      check_values(parse, allow_nonfinite, line, n, values);
      break;
    case RowStatus::error:
      check_error(line, r);
      break;
    case RowStatus::skip:
      for (char c : line.substr(0, line.find('#')))
        GIMBAL_FUZZ_CHECK(blank(c), "row skipped but holds byte 0x%02x",
                          static_cast<unsigned>(c) & 0xffu);
      break;
    default:
      GIMBAL_FUZZ_CHECK(false, "status %d is not a RowStatus", static_cast<int>(r.status));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::size_t n = 1 + data[0] % 16;
  const bool allow_first = (data[0] & 16) != 0;
  const std::string_view line(reinterpret_cast<const char*>(data + 1), size - 1);
  RowResult r1{}, r2{};
  std::vector<double> v1, v2;
  check_one(allow_first, line, n, r1, v1);
  check_one(!allow_first, line, n, r2, v2);
  const RowResult& strict = allow_first ? r2 : r1;
  const RowResult& lenient = allow_first ? r1 : r2;
  const std::vector<double>& vs = allow_first ? v2 : v1;
  const std::vector<double>& vl = allow_first ? v1 : v2;
  if (strict.status == RowStatus::values) {
    GIMBAL_FUZZ_CHECK(lenient.status == RowStatus::values,
                      "parse_row accepts, parse_row_allow_nonfinite does not");
    for (std::size_t k = 0; k < n; ++k)
      GIMBAL_FUZZ_CHECK(same_value(vs[k], vl[k]), "variants differ at %zu", k);
  }
  if (lenient.status == RowStatus::values) {
    bool finite = true;
    for (double x : vl) finite &= std::isfinite(x);
    if (finite)
      GIMBAL_FUZZ_CHECK(strict.status == RowStatus::values, "finite row refused by parse_row only");
  }
  if (strict.status == RowStatus::skip || lenient.status == RowStatus::skip)
    GIMBAL_FUZZ_CHECK(strict.status == lenient.status, "only one variant skips the row");
  return 0;
}

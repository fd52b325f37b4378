// Fuzz target: the CLI's row parser, gimbal::cli::parse_row (apps/cli/row_parser.hpp).
//
// Input: byte 0 picks expected_count = 1 + byte % 16; the rest is the line.
// Properties (abort on violation):
// - the parser writes nothing outside out[0, expected_count): the output sits in a heap block
//   of exactly expected_count doubles (ASan reports any access past it) and is checked again
//   against a second, guarded copy filled with a sentinel bit pattern;
// - status values: the expected_count numbers are finite; formatted again with std::to_chars
//   (shortest round-trip form) and joined with the line's separator, they parse back to
//   status values with identical bits (-0 stays -0);
// - status error: 1 <= column <= (number of fields) + 1, with the fields counted generously
//   (whitespace-separated tokens plus commas plus one), and problem is a non-empty message;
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
using gimbal::cli::RowResult;
using gimbal::cli::RowStatus;

constexpr std::uint64_t kSentinel = 0x7ff4dead5eed0001ULL;  // a signalling NaN no parser makes
constexpr std::size_t kGuard = 8;

std::size_t generous_field_count(std::string_view line) {
  std::size_t tokens = 0, commas = 0;
  bool in_token = false;
  for (char c : line) {
    const bool space = c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
    if (c == ',') ++commas;
    if (!space && !in_token) ++tokens;
    in_token = !space;
  }
  return tokens + commas + 1;
}

RowResult parse_guarded(std::string_view line, std::size_t n, std::vector<double>& values) {
  // Exactly n doubles on the heap: ASan catches a write or read past the end.
  std::unique_ptr<double[]> exact(new double[n]);
  std::vector<std::uint64_t> guarded(n + kGuard, kSentinel);
  const RowResult r = parse_row(line, n, exact.get());
  const RowResult r2 = parse_row(line, n, reinterpret_cast<double*>(guarded.data()));
  GIMBAL_FUZZ_CHECK(r.status == r2.status && r.column == r2.column,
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

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::size_t n = 1 + data[0] % 16;
  const std::string_view line(reinterpret_cast<const char*>(data + 1), size - 1);
  std::vector<double> values;
  const RowResult r = parse_guarded(line, n, values);

  switch (r.status) {
    case RowStatus::values: {
      std::string again;
      const char sep = line.find(',') != std::string_view::npos ? ',' : ' ';
      for (std::size_t k = 0; k < n; ++k) {
        GIMBAL_FUZZ_CHECK(std::isfinite(values[k]), "value %zu is %g", k, values[k]);
        char buf[64];
        const auto res = std::to_chars(buf, buf + sizeof(buf), values[k]);
        GIMBAL_FUZZ_CHECK(res.ec == std::errc(), "to_chars failed");
        if (k) again += sep;
        again.append(buf, res.ptr);
      }
      std::vector<double> values2;
      const RowResult r2 = parse_guarded(again, n, values2);
      GIMBAL_FUZZ_CHECK(r2.status == RowStatus::values, "re-formatted line \"%s\" not accepted",
                        again.c_str());
      GIMBAL_FUZZ_CHECK(std::memcmp(values.data(), values2.data(), n * sizeof(double)) == 0,
                        "re-formatted line \"%s\" parses to other bits", again.c_str());
      break;
    }
    case RowStatus::error: {
      const std::size_t fields = generous_field_count(line);
      GIMBAL_FUZZ_CHECK(r.column >= 1 && r.column <= fields + 1,
                        "error column %zu with at most %zu fields", r.column, fields);
      GIMBAL_FUZZ_CHECK(!r.problem.empty(), "error without a problem message (column %zu)", r.column);
      std::size_t printable = 0;  // read every byte of the message (ASan checks it is live)
      for (char c : r.problem) printable += c >= ' ' && c <= '~';
      GIMBAL_FUZZ_CHECK(printable > 0, "problem message has no printable character");
      break;
    }
    case RowStatus::skip:
      break;
    default:
      GIMBAL_FUZZ_CHECK(false, "status %d is not a RowStatus", static_cast<int>(r.status));
  }
  return 0;
}

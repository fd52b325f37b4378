#pragma once
// One input row of numbers -> doubles: the parser of `gimbal` stream mode and of VALUES on the
// command line. Pure, allocation-free and exception-free, so it can be fuzzed on its own
// (target gimbal_cli_rows).
//
// A row is numbers separated by spaces, tabs or commas. Around a comma any blanks are allowed;
// two commas with nothing between them, or a comma at the start or end of the data, is an
// "empty field" (a missing value in a CSV file, never silently skipped). A `#` starts a
// comment that runs to the end of the row. A row with no numbers (blank, blanks only, or only
// a comment) is skipped. '\r' counts as a blank, so CRLF files read the same.
//
// Numbers are what std::from_chars (chars_format::general) accepts, plus one optional leading
// '+': 1, -0.5, .5, 1e-3, 2.5E+10. NaN and infinity are rejected; so is a number too large for
// a double. A number too small for a double rounds to the nearest subnormal or zero, as strtod
// does (it is a legitimate way to write a tiny entry).

#include <cstddef>
#include <string_view>

namespace gimbal::cli {

enum class RowStatus { values, skip, error };

struct RowResult {
  RowStatus status;
  std::size_t column;  ///< 1-based byte column in `line` where the problem starts (error only)
  std::string_view problem;  ///< static text, e.g. "not a number" (error only)
};

/// Parses `line` (without its '\n') into exactly `expected_count` finite doubles written to
/// `out[0 .. expected_count)`. Returns values, skip (no numbers on the row) or error with the
/// column and the problem: "not a number", "NaN is not allowed", "infinity is not allowed",
/// "number too large for a double", "empty field", "too few numbers", "too many numbers".
/// For "too few numbers" the column is just past the last number (or at the comment).
/// `out` may be written to even when the result is an error.
[[nodiscard]] RowResult parse_row(std::string_view line, std::size_t expected_count,
                                  double* out) noexcept;

/// The same parser with NaN and infinity accepted (as from_chars spells them: nan, inf,
/// infinity, any case, optional sign); `gimbal check` uses it to report a non-finite entry as
/// the defect of the matrix rather than as unreadable input.
[[nodiscard]] RowResult parse_row_allow_nonfinite(std::string_view line, std::size_t expected_count,
                                                  double* out) noexcept;

}  // namespace gimbal::cli

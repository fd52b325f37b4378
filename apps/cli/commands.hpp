#pragma once
// The four subcommands. Each returns the process exit status (docs/cli.md, "Exit status").

#include <string>
#include <vector>

#include "rep.hpp"

namespace gimbal::cli {

/// Exit statuses.
inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 1;   ///< unreadable or rejected input, unknown REP
inline constexpr int kExitUsage = 2;      ///< malformed command line
inline constexpr int kExitNotRotation = 3;  ///< `gimbal check`: well-formed input, not a rotation
inline constexpr int kExitNoMatch = 4;      ///< `gimbal identify`: no hypothesis fits

enum class Format { text, csv, json };

/// Significant digits of the text written for people: 15 hide the last-bit noise of a
/// computed value (29.999999999999996 reads 30) and stay within 1e-15 relative of it; csv
/// and json always write the shortest form that reads back as the same double.
inline constexpr int kTextDigits = 15;

struct ConvertArgs {
  std::string from, to;  ///< `to` empty: every representation
  bool degrees = false;
  bool format_given = false;
  Format format = Format::text;
  std::vector<std::string> values;  ///< empty: rows from standard input
  InputOptions input;
  EulerOutputOptions euler;
  bool skip_errors = false;  ///< --on-error skip
  int digits = kTextDigits;  ///< significant digits of text output for one rotation
};

struct CheckArgs {
  double tolerance = kRotationTolerance<double>;
  Format format = Format::text;
  std::vector<std::string> values;
  int digits = kTextDigits;
};

int run_convert(const ConvertArgs& args);
int run_check(const CheckArgs& args);
int run_conventions();
int run_demo();
/// `gimbal identify` parses its own arguments (argv[1] is "identify"); docs/identify.md.
int run_identify(int argc, char** argv);

/// Joins command-line VALUES into one row for parse_row and maps a column of that row back to
/// the argument it came from: "value 3 ("abc")" or "value 2 ("1,x"), column 3".
struct JoinedValues {
  std::string row;
  std::vector<std::size_t> starts;  ///< offset of each argument in `row`
  [[nodiscard]] std::string where(std::size_t column, const std::vector<std::string>& values) const;
};
[[nodiscard]] JoinedValues join_values(const std::vector<std::string>& values);

}  // namespace gimbal::cli

#pragma once
// The four subcommands. Each returns the process exit status (docs/cli.md, "Exit status").

#include <string>
#include <vector>

#include "frame_options.hpp"
#include "rep.hpp"
#include "table.hpp"

namespace gimbal::cli {

/// Exit statuses.
inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 1;     ///< unreadable or rejected input, unknown REP
inline constexpr int kExitUsage = 2;        ///< malformed command line
inline constexpr int kExitNotRotation = 3;  ///< `gimbal check`: well-formed input, not a rotation
                                            ///< (or, --from POSE, not a rigid transform)
inline constexpr int kExitNoMatch = 4;      ///< `gimbal identify`: no hypothesis fits

enum class Format { text, csv, json };

/// What stream mode does with a row it cannot convert (--on-error).
enum class OnError {
  stop,  ///< report it and end with status 1 (rows before it are written)
  skip,  ///< report it and write nothing for it
  nan,   ///< report it and write a row of NaN in its place, so output line N is input line N
};

/// Per-row messages on stderr before the rest are only counted.
inline constexpr std::size_t kMessageCap = 20;

/// Significant digits of the text written for people: 15 hide the last-bit noise of a
/// computed value (29.999999999999996 reads 30) and stay within 1e-15 relative of it; csv
/// and json write the shortest form that reads back as the same double unless --digits.
inline constexpr int kTextDigits = 15;

struct ConvertArgs {
  std::string from, to;  ///< `to` empty: every representation
  bool degrees = false;
  bool format_given = false;
  Format format = Format::text;
  std::vector<std::string> values;  ///< empty: rows from standard input
  InputOptions input;
  EulerOutputOptions euler;
  OnError on_error = OnError::stop;
  int digits = kTextDigits;   ///< significant digits of text output
  bool digits_given = false;  ///< --digits also applies to csv and json (else shortest form)
  TableOptions table;         ///< --header, --no-header, --columns, --keep, --keep-rest
  bool continuous =
      false;  ///< --continuous: Euler angles nearest the previous row's, quaternion sign too
  std::vector<double> previous;  ///< --previous A B C, in the output unit
  double noise = -1;             ///< --noise: ContinuityOptions::noise (negative: estimated)
  FrameOptions frames;           ///< --from-frame, --to-frame (frame_options.hpp)
  bool tol_given = false;  ///< --tol was given: --continuous keeps outputs within it (tolerance)
};

struct CheckArgs {
  double tolerance = kInputTolerance<double>;
  Format format = Format::text;
  std::vector<std::string> values;
  int digits = kTextDigits;
  std::string from = "matrix";       ///< --from: matrix (3x3) or a POSE (pose_rep.hpp)
  TableOptions table;                ///< --header, --no-header, --columns, --keep, --keep-rest
  OnError on_error = OnError::stop;  ///< an unreadable row (a defect is a report, not an error)
};

/// `gimbal resample` and `gimbal rates` (resample.cpp, rates.cpp, series_log.hpp).
struct SeriesLogArgs;
struct ResampleArgs;
struct RatesArgs;
int run_resample(const ResampleArgs& args);
int run_rates(const RatesArgs& args);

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

#pragma once
// Reading a timed log of rotations for `gimbal resample` and `gimbal rates`: every row is read
// first (a time column and the rotation's columns, through the log-reading Table), checked
// (numbers, rotation tolerance, strictly increasing times), and kept in memory with the text
// of the pass-through columns (docs/cli.md, "Series: resample and rates").

#include <cstddef>
#include <string>
#include <vector>

#include "commands.hpp"

namespace gimbal::cli {

struct SeriesLogArgs {
  std::string from;             ///< REP of the rotation columns
  std::string time = "1";       ///< --time: the time column, by name or 1-based index
  bool degrees = false;         ///< --deg: angles read (and written) in degrees
  InputOptions input;           ///< --tol, --orthonormalize
  TableOptions table;           ///< --header, --no-header, --columns, --keep, --keep-rest
  Format format = Format::csv;  ///< csv (default) or text (blank separated)
  int digits = 0;               ///< 0: shortest round-trip form
};

struct ResampleArgs {
  SeriesLogArgs log;
  std::string to;                 ///< output REP; empty: the input's
  std::string at;                 ///< --at FILE of new times
  double rate = 0;                ///< --rate HZ (when no --at)
  std::string method = "spline";  ///< spline or slerp
};

struct RatesArgs {
  SeriesLogArgs log;
  std::string frame = "body";  ///< body or world
};

struct SeriesLog {
  Rep from;
  std::vector<double> times;
  std::vector<Quatd> rotations;   ///< world_from_body, unit
  std::vector<std::string> kept;  ///< per row: the pass-through fields, each followed by sep
  std::string time_name = "t";    ///< the time column's header name (or "t")
  bool has_header = false;
  std::vector<std::string> kept_names;
};

/// Reads standard input into `log`. On bad input prints "gimbal: row N, column C (name): what"
/// and returns kExitBadInput (kExitUsage for a bad --columns / --time); kExitOk otherwise.
int read_series_log(const SeriesLogArgs& args, char sep, SeriesLog& log);

/// Writes one row: `prefix` (already separated), then the numbers, '\n'.
void write_series_row(Output& out, const std::string& prefix, const double* v, std::size_t n,
                      char sep, int digits);

}  // namespace gimbal::cli

#pragma once
// Reading logs as tables: a header row (detected or declared), the input columns picked by
// name or 1-based index, the other columns passed through unchanged, and the rows written
// back with the pass-through fields first (docs/cli.md, "Logs: headers and columns").
//
// The stream commands use it the same way:
//   Table table(options, value_count);
//   for each line:  if (table.skips(line)) continue;
//                   if (!table.started()) { table.start(line, error) ...; if header: continue; }
//                   table.read(line, values, problem) -> numbers of the picked columns
//                   table.write_kept(out, sep); then the command's own numbers
// with `table.header_row(names, sep)` for the output header when `table.has_header()`.
// Without a header, --columns or --keep, a row is the rotation's numbers alone, separated by
// blanks or commas in any mix, read by parse_row (row_parser.hpp) exactly as before.
// Library gimbal_cli_table (with format.cpp's Output); tests in tests/cli/test_table.cpp.

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "format.hpp"

namespace gimbal::cli {

enum class HeaderMode { detect, yes, no };

/// The command-line choices: --header / --no-header, --columns, --keep, --keep-rest.
struct TableOptions {
  HeaderMode header = HeaderMode::detect;
  std::vector<std::string> columns;  ///< names or 1-based indices; empty: every column not kept
  std::vector<std::string> keep;     ///< columns passed through, by name or index
  bool keep_rest = false;            ///< pass through every column not in `columns`
  bool allow_nonfinite = false;      ///< read NaN and infinity as numbers (`gimbal check`)
};

/// A problem with one data row: the 1-based column (a field index in table mode, a byte
/// position in plain mode; 0 when it concerns the whole row) and what is wrong.
struct RowProblem {
  std::size_t column = 0;
  std::string what;
};

class Table {
 public:
  /// `value_count`: how many numbers the command reads per row (9 for a matrix, ...).
  Table(TableOptions options, std::size_t value_count);

  /// A line with nothing but blanks, or whose first non-blank character is '#'.
  [[nodiscard]] static bool is_blank_or_comment(std::string_view line) noexcept;

  /// Whether the stream skips `line`: blank lines always, comment lines except the first line
  /// under --header (a commented header, as NumPy's savetxt writes it).
  [[nodiscard]] bool skips(std::string_view line) const noexcept;

  [[nodiscard]] bool started() const noexcept { return started_; }

  /// Sets the layout from the first line that is not blank or a comment. Returns true when that
  /// line was the header (consumed), false when it is data (read it with read()). A header
  /// is taken when declared, or when detected: no field is a number. On a problem with
  /// the options (an unknown column name, an index beyond the row, a name without a header),
  /// `error` is set (it then says what and lists the header) and the table stays unstarted.
  bool start(std::string_view line, std::string& error);

  /// The numbers of the picked columns of a data row, in the order of --columns. False with
  /// `problem` set for a field that is not a number, a missing field, a wrong count.
  [[nodiscard]] bool read(std::string_view line, double* values, RowProblem& problem);

  /// The pass-through fields of the row last given to read() (also when it failed, as far as
  /// it was split), each followed by `sep`; nothing when no column is kept.
  void write_kept(Output& out, char sep) const;

  /// True when the input had a header row (then outputs write one too).
  [[nodiscard]] bool has_header() const noexcept { return !names_.empty(); }

  /// The output header: the kept columns' names, then `value_names`, joined by `sep`, '\n'.
  [[nodiscard]] std::string header_row(const std::vector<std::string>& value_names, char sep) const;

  /// How the picked columns are named in messages: "columns 2-5 (qx,qy,qz,qw)", "columns 1-9".
  [[nodiscard]] std::string value_columns() const;

  /// Name of a 1-based value position for messages: "column 5 (qw)"; plain mode: "column 17".
  [[nodiscard]] std::string column_label(std::size_t column) const;

  /// The kept fields of the last row as (name, text) pairs, for json output.
  [[nodiscard]] std::vector<std::pair<std::string, std::string_view>> kept_fields() const;

  /// True in table mode (a header, --columns or --keep): rows are split into fields.
  [[nodiscard]] bool fielded() const noexcept { return fielded_; }

 private:
  bool resolve(const std::string& spec, std::size_t count, std::size_t& index,
               std::string& error) const;
  void split(std::string_view line);

  TableOptions options_;
  std::size_t value_count_;
  bool started_ = false;
  bool fielded_ = false;
  bool comma_ = false;                    ///< fields separated by commas (else blanks)
  std::size_t field_count_ = 0;           ///< fields per row (from the first line)
  std::vector<std::string> names_;        ///< header names; empty without a header
  std::vector<std::size_t> value_index_;  ///< 0-based fields read as numbers, in order
  std::vector<std::size_t> kept_index_;   ///< 0-based fields passed through, in file order
  std::vector<std::string_view> fields_;  ///< the fields of the current row
};

}  // namespace gimbal::cli

// Reading timed rotation logs for the series commands (series_log.hpp).

#include "series_log.hpp"

#include <cmath>
#include <cstdio>
#include <memory>

#include "format.hpp"
#include "line_reader.hpp"

namespace gimbal::cli {

void write_series_row(Output& out, const std::string& prefix, const double* v, std::size_t n,
                      char sep, int digits) {
  out.write(prefix);
  char* p = out.reserve(n * (kMaxDoubleChars + 1) + 1);
  for (std::size_t i = 0; i < n; ++i) {
    if (i) *p++ = sep;
    p = append_number(p, v[i], digits);
  }
  *p++ = '\n';
  out.commit(p);
}

int read_series_log(const SeriesLogArgs& args, char sep, SeriesLog& log) {
  const auto rep = parse_rep(args.from);
  if (!rep) {
    std::fprintf(stderr, "gimbal: unknown representation '%s'\n%s", args.from.c_str(),
                 rep_help().c_str());
    return kExitBadInput;
  }
  log.from = *rep;
  const std::size_t n_rot = value_count(rep->kind);
  TableOptions topt = args.table;
  // The time column is read as the first number of each row: picked explicitly when the
  // rotation columns are; otherwise the row is the time and the rotation's numbers in order.
  if (!topt.columns.empty())
    topt.columns.insert(topt.columns.begin(), args.time);
  else if (args.time != "1") {
    std::fprintf(stderr, "gimbal: --time %s needs --columns (the rotation's columns)\n",
                 args.time.c_str());
    return kExitUsage;
  }
  auto sink = std::make_unique<Output>(1);
  auto reader = std::make_unique<LineReader>(0, *sink);
  Table table(topt, 1 + n_rot);
  double v[10];
  InputProblem problem;
  RowProblem row_problem;
  std::string_view line;
  std::size_t row = 0;
  for (;;) {
    const auto next = reader->next(line);
    if (next == LineReader::Next::end) break;
    ++row;
    if (next == LineReader::Next::too_long) {
      std::fprintf(stderr, "gimbal: row %zu: row longer than %zu bytes\n", row,
                   LineReader::kSize - 1);
      return kExitBadInput;
    }
    if (table.skips(line)) continue;
    if (!table.started()) {
      std::string error;
      const bool header = table.start(line, error);
      if (!table.started()) {
        std::fprintf(stderr, "gimbal: row %zu: %s\n", row, error.c_str());
        return kExitUsage;
      }
      if (header) {
        log.has_header = true;
        // header_row: the kept names, then the value names; the first value is the time.
        const std::string h = table.header_row({}, '\x1f');
        std::string name;
        for (char ch : h) {
          if (ch == '\x1f' || ch == '\n') {
            if (!name.empty()) log.kept_names.push_back(name);
            name.clear();
          } else {
            name += ch;
          }
        }
        const std::string label = table.column_label(1);  // "column 1 (t)"
        const auto open = label.find('('), close = label.rfind(')');
        if (open != std::string::npos && close != std::string::npos && close > open)
          log.time_name = label.substr(open + 1, close - open - 1);
        continue;
      }
    }
    if (!table.read(line, v, row_problem)) {
      const std::string where =
          row_problem.column ? ", " + table.column_label(row_problem.column) : "";
      std::fprintf(stderr, "gimbal: row %zu%s: %s\n", row, where.c_str(), row_problem.what.c_str());
      return kExitBadInput;
    }
    const double t = v[0];
    if (!std::isfinite(t)) {
      std::fprintf(stderr, "gimbal: row %zu, %s: time is NaN or infinite\n", row,
                   table.column_label(1).c_str());
      return kExitBadInput;
    }
    if (!log.times.empty() && !(t > log.times.back())) {
      std::fprintf(
          stderr,
          "gimbal: row %zu, %s: time %s is not greater than the previous row's %s (times must be "
          "strictly increasing, no repeats)\n",
          row, table.column_label(1).c_str(), format_double(t).c_str(),
          format_double(log.times.back()).c_str());
      return kExitBadInput;
    }
    Rotation rotation;
    InputOptions in = args.input;
    in.degrees = args.degrees;
    if (!read_rotation(*rep, v + 1, in, rotation, problem)) {
      std::fprintf(stderr, "gimbal: row %zu, %s: %s\n", row, table.value_columns().c_str(),
                   problem.message.c_str());
      return kExitBadInput;
    }
    log.times.push_back(t);
    log.rotations.push_back(rotation.quaternion());
    std::string kept;
    for (const auto& field : table.kept_fields()) {
      kept.append(field.second.data(), field.second.size());
      kept += sep;
    }
    log.kept.push_back(std::move(kept));
  }
  if (log.times.size() < 2) {
    std::fprintf(stderr, "gimbal: the log has %zu row%s of data; a series needs at least 2\n",
                 log.times.size(), log.times.size() == 1 ? "" : "s");
    return kExitBadInput;
  }
  return kExitOk;
}

}  // namespace gimbal::cli

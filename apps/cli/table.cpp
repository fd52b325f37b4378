#include "table.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <utility>

#include "row_parser.hpp"

namespace gimbal::cli {

namespace {

constexpr bool is_blank(char c) noexcept {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

std::string_view trim(std::string_view s) noexcept {
  std::size_t b = 0, e = s.size();
  while (b < e && is_blank(s[b])) ++b;
  while (e > b && is_blank(s[e - 1])) --e;
  return s.substr(b, e - b);
}

bool all_digits(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

std::string join(const std::vector<std::string>& names, const char* sep) {
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i) s += (i ? sep : "") + names[i];
  return s;
}

}  // namespace

Table::Table(TableOptions options, std::size_t value_count)
    : options_(std::move(options)), value_count_(value_count) {}

bool Table::is_blank_or_comment(std::string_view line) noexcept {
  for (char c : line) {
    if (is_blank(c)) continue;
    return c == '#';
  }
  return true;
}

bool Table::skips(std::string_view line) const noexcept {
  if (!is_blank_or_comment(line)) return false;
  if (started_ || options_.header != HeaderMode::yes) return true;
  for (char c : line)
    if (!is_blank(c)) return false;  // the declared header, commented
  return true;
}

void Table::split(std::string_view line) {
  fields_.clear();
  const std::size_t n = line.size();
  std::size_t i = 0;
  if (comma_) {
    for (;;) {
      while (i < n && is_blank(line[i])) ++i;
      std::size_t start = i;
      if (i < n && line[i] == '"') {  // a quoted field: commas inside are text; "" is a quote
        ++i;
        while (i < n) {
          if (line[i] == '"') {
            if (i + 1 < n && line[i + 1] == '"') {
              i += 2;
              continue;
            }
            ++i;
            break;
          }
          ++i;
        }
      }
      const char* comma =
          i < n ? static_cast<const char*>(std::memchr(line.data() + i, ',', n - i)) : nullptr;
      const std::size_t end = comma ? static_cast<std::size_t>(comma - line.data()) : n;
      fields_.push_back(trim(line.substr(start, end - start)));
      if (!comma) break;
      i = end + 1;
    }
  } else {
    while (i < n) {
      while (i < n && is_blank(line[i])) ++i;
      if (i == n) break;
      const std::size_t start = i;
      while (i < n && !is_blank(line[i])) ++i;
      fields_.push_back(line.substr(start, i - start));
    }
  }
}

bool Table::resolve(const std::string& spec, std::size_t count, std::size_t& index,
                    std::string& error) const {
  const auto named = std::find(names_.begin(), names_.end(), spec);
  if (named != names_.end()) {
    index = static_cast<std::size_t>(named - names_.begin());
    return true;
  }
  if (all_digits(spec)) {
    const unsigned long long k = std::strtoull(spec.c_str(), nullptr, 10);
    if (k >= 1 && k <= count) {
      index = static_cast<std::size_t>(k - 1);
      return true;
    }
    error =
        "column " + spec + " does not exist: the input has " + std::to_string(count) + " columns";
    return false;
  }
  if (names_.empty())
    error =
        "no header to find column \"" + spec +
        "\" in (the first line is numbers; --header says it is a header, or give 1-based indices)";
  else
    error = "no column \"" + spec + "\" in the header: " + join(names_, ", ");
  return false;
}

bool Table::start(std::string_view line, std::string& error) {
  std::string_view content = line;
  if (!content.empty() && content.back() == '\r') content.remove_suffix(1);
  comma_ = content.find(',') != std::string_view::npos;
  // A declared header may be a comment line ("# t,qx,qy,qz,qw", as NumPy's savetxt writes).
  std::string_view body = trim(content);
  if (options_.header == HeaderMode::yes && !body.empty() && body[0] == '#') body.remove_prefix(1);
  split(body);
  // Detected: no field is a number (a data row with one bad field stays data, and gets its
  // message).
  bool header = options_.header == HeaderMode::yes;
  if (options_.header == HeaderMode::detect) {
    header = !fields_.empty();
    for (std::string_view f : fields_) {
      double v = 0;
      if (f.empty() || parse_row_allow_nonfinite(f, 1, &v).status == RowStatus::values)
        header = false;
    }
  }
  names_.clear();
  if (header)
    for (std::string_view f : fields_) names_.emplace_back(f);
  field_count_ = fields_.size();
  fielded_ = header || !options_.columns.empty() || !options_.keep.empty() || options_.keep_rest;
  value_index_.clear();
  kept_index_.clear();
  if (!fielded_) {
    started_ = true;
    return false;
  }
  std::vector<bool> kept(field_count_, false);
  for (const std::string& spec : options_.keep) {
    std::size_t k = 0;
    if (!resolve(spec, field_count_, k, error)) return false;
    kept[k] = true;
  }
  for (const std::string& spec : options_.columns) {
    std::size_t k = 0;
    if (!resolve(spec, field_count_, k, error)) return false;
    value_index_.push_back(k);
  }
  if (options_.columns.empty())
    for (std::size_t k = 0; k < field_count_; ++k)
      if (!kept[k]) value_index_.push_back(k);
  if (options_.keep_rest)
    for (std::size_t k = 0; k < field_count_; ++k)
      kept[k] = std::find(value_index_.begin(), value_index_.end(), k) == value_index_.end();
  for (std::size_t k = 0; k < field_count_; ++k)
    if (kept[k]) kept_index_.push_back(k);
  if (value_count_ && value_index_.size() != value_count_) {
    const std::string listed = names_.empty() ? "" : " (" + join(names_, ", ") + ")";
    error = options_.columns.empty()
                ? "the input has " + std::to_string(field_count_) + " columns" + listed + ", " +
                      std::to_string(value_index_.size()) + " of them not kept, but " +
                      std::to_string(value_count_) + " numbers are needed; --columns picks them"
                : "--columns names " + std::to_string(value_index_.size()) + " columns, but " +
                      std::to_string(value_count_) + " numbers are needed";
    return false;
  }
  started_ = true;
  return header;
}

bool Table::read(std::string_view line, double* values, RowProblem& problem) {
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);  // CRLF: no column of its own
  if (!fielded_) {
    const RowResult r = options_.allow_nonfinite
                            ? parse_row_allow_nonfinite(line, value_count_, values)
                            : parse_row(line, value_count_, values);
    if (r.status == RowStatus::values) return true;
    problem.column = r.column;
    problem.what = r.status == RowStatus::skip ? "no numbers" : std::string(r.problem);
    return false;
  }
  split(line);
  if (fields_.size() != field_count_) {
    problem.column = 0;
    problem.what = std::to_string(fields_.size()) + " fields, " +
                   (names_.empty() ? "the first row has " : "the header has ") +
                   std::to_string(field_count_);
    return false;
  }
  for (std::size_t i = 0; i < value_index_.size(); ++i) {
    const std::size_t k = value_index_[i];
    const RowResult r = options_.allow_nonfinite
                            ? parse_row_allow_nonfinite(fields_[k], 1, values + i)
                            : parse_row(fields_[k], 1, values + i);
    if (r.status == RowStatus::values) continue;
    problem.column = k + 1;
    problem.what = r.status == RowStatus::skip       ? "empty field"
                   : r.problem == "too many numbers" ? "not a number"
                                                     : std::string(r.problem);
    return false;
  }
  return true;
}

void Table::write_kept(Output& out, char sep) const {
  for (std::size_t k : kept_index_) {
    if (k < fields_.size()) out.write(fields_[k].data(), fields_[k].size());
    out.write(&sep, 1);
  }
}

std::string Table::header_row(const std::vector<std::string>& value_names, char sep) const {
  std::string s;
  const std::string separator(1, sep);
  for (std::size_t k : kept_index_) s += names_[k] + separator;
  for (std::size_t i = 0; i < value_names.size(); ++i) s += (i ? separator : "") + value_names[i];
  return s + "\n";
}

std::string Table::value_columns() const {
  if (!fielded_)
    return value_count_ == 1 ? "column 1" : "columns 1-" + std::to_string(value_count_);
  std::string s;
  bool consecutive = true;
  for (std::size_t i = 1; i < value_index_.size(); ++i)
    consecutive &= value_index_[i] == value_index_[i - 1] + 1;
  if (consecutive && value_index_.size() > 1) {
    s = "columns " + std::to_string(value_index_.front() + 1) + "-" +
        std::to_string(value_index_.back() + 1);
  } else {
    s = value_index_.size() == 1 ? "column " : "columns ";
    for (std::size_t i = 0; i < value_index_.size(); ++i)
      s += (i ? "," : "") + std::to_string(value_index_[i] + 1);
  }
  if (!names_.empty()) {
    s += " (";
    for (std::size_t i = 0; i < value_index_.size(); ++i)
      s += (i ? "," : "") + names_[value_index_[i]];
    s += ")";
  }
  return s;
}

std::string Table::column_label(std::size_t column) const {
  std::string s = "column " + std::to_string(column);
  if (fielded_ && !names_.empty() && column >= 1 && column <= names_.size())
    s += " (" + names_[column - 1] + ")";
  return s;
}

std::vector<std::pair<std::string, std::string_view>> Table::kept_fields() const {
  std::vector<std::pair<std::string, std::string_view>> out;
  for (std::size_t k : kept_index_)
    out.emplace_back(names_.empty() ? "column " + std::to_string(k + 1) : names_[k],
                     k < fields_.size() ? fields_[k] : std::string_view());
  return out;
}

}  // namespace gimbal::cli

// gimbal check: is this 3x3 matrix a rotation; if not, why not, and which rotation is nearest.

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "commands.hpp"
#include "format.hpp"
#include "line_reader.hpp"
#include "row_parser.hpp"

namespace gimbal::cli {

namespace {

const char* defect_name(RotationDefect d) {
  switch (d) {
    case RotationDefect::none:
      return "none";
    case RotationDefect::non_finite:
      return "non_finite";
    case RotationDefect::not_orthogonal:
      return "not_orthogonal";
    default:
      return "reflection";
  }
}

/// The report for one matrix; returns whether it is a rotation.
bool report(std::string& s, const double* v, const CheckArgs& a, std::size_t row) {
  const Mat3d M = Mat3d::from_rows(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]);
  const auto check = is_rotation(M, a.tolerance);
  const bool finite = check.defect != RotationDefect::non_finite;
  const Mat3d N = finite ? nearest_rotation(M) : Mat3d{};
  const double distance = finite ? frobenius_distance(M, N) : 0;
  if (a.format == Format::json) {
    char buf[kMaxDoubleChars];
    const auto num = [&](double x) {
      // JSON has no NaN: a non-finite measure is written as null.
      return std::isfinite(x) ? std::string(buf, append_double(buf, x)) : std::string("null");
    };
    s += '{';
    if (row) s += "\"row\":" + std::to_string(row) + ',';
    s += std::string("\"rotation\":") + (check ? "true" : "false") + ",\"defect\":\"" +
         defect_name(check.defect) + "\",\"reason\":\"" + check.reason() +
         "\",\"orthogonality_error\":" + num(check.orthogonality_error) +
         ",\"determinant\":" + num(check.determinant) + ",\"tolerance\":" + num(a.tolerance);
    if (finite) {
      s += ",\"nearest\":[";
      for (std::size_t k = 0; k < 9; ++k) s += (k ? "," : "") + num(N.m[k]);
      s += "],\"distance\":" + num(distance);
    }
    s += "}\n";
    return bool(check);
  }
  const int d = a.digits;
  if (row) s += "row " + std::to_string(row) + ": ";
  s += check ? std::string("a rotation")
             : std::string("NOT a rotation: ") + (check.defect == RotationDefect::reflection
                                                      ? "a reflection (determinant -1)"
                                                      : check.reason());
  if (!finite) {
    s += "\n";
    return false;
  }
  s += "\n  max |M^T M - I| = " + format_double(check.orthogonality_error, 3) + " (tolerance " +
       format_double(a.tolerance, 3) + "), det M = " + format_double(check.determinant, d) + "\n";
  s += "  nearest rotation (Frobenius distance " + format_double(distance, 3) + "):\n";
  for (int i = 0; i < 3; ++i) {
    s += "   ";
    for (int j = 0; j < 3; ++j) s += " " + format_double(N(i, j), d);
    s += "\n";
  }
  return bool(check);
}

}  // namespace

int run_check(const CheckArgs& a) {
  double v[9];
  if (!a.values.empty()) {
    const JoinedValues joined = join_values(a.values);
    const RowResult r = parse_row_allow_nonfinite(joined.row, 9, v);
    if (r.status != RowStatus::values) {
      const std::string where = r.status == RowStatus::skip ? "" : joined.where(r.column, a.values);
      std::fprintf(
          stderr, "gimbal: %s%s%s (check takes 9 numbers: r11 r12 r13 r21 r22 r23 r31 r32 r33)\n",
          where.c_str(), where.empty() ? "" : ": ",
          r.status == RowStatus::skip ? "no numbers given" : std::string(r.problem).c_str());
      return kExitBadInput;
    }
    std::string s;
    const bool ok = report(s, v, a, 0);
    std::fwrite(s.data(), 1, s.size(), stdout);
    return ok ? kExitOk : kExitNotRotation;
  }
  auto out = std::make_unique<Output>(1);
  auto reader = std::make_unique<LineReader>(0, *out);
  std::size_t row = 0;
  bool all_rotations = true;
  std::string s;
  std::string_view line;
  for (;;) {
    const auto next = reader->next(line);
    if (next == LineReader::Next::end) break;
    ++row;
    RowResult r{RowStatus::error, 1, "row too long"};
    if (next == LineReader::Next::row) r = parse_row_allow_nonfinite(line, 9, v);
    if (r.status == RowStatus::skip) continue;
    if (r.status == RowStatus::error) {
      out->flush();
      std::fprintf(stderr, "gimbal: row %zu, column %zu: %s (check takes 9 numbers: r11 ... r33)\n",
                   row, r.column, std::string(r.problem).c_str());
      return kExitBadInput;
    }
    s.clear();
    all_rotations = report(s, v, a, row) && all_rotations;
    out->write(s);
  }
  out->flush();
  return all_rotations ? kExitOk : kExitNotRotation;
}

}  // namespace gimbal::cli

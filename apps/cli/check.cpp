// gimbal check: is this 3x3 matrix a rotation (or, --from POSE, this pose a rigid transform);
// if not, why not, and which one is nearest. One input as VALUES, or a log on standard input
// with the log machinery of convert (headers, --columns, --keep, --on-error).

#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "commands.hpp"
#include "format.hpp"
#include "line_reader.hpp"
#include "pose_commands.hpp"
#include "pose_rep.hpp"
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

const char* defect_name(Matrix4Defect d) {
  switch (d) {
    case Matrix4Defect::none:
      return "none";
    case Matrix4Defect::non_finite:
      return "non_finite";
    case Matrix4Defect::bottom_row:
      return "bottom_row";
    default:
      return "rotation";
  }
}

/// A json number; JSON has no NaN: a non-finite measure is written as null.
void json_measure(std::string& s, double x) {
  if (std::isfinite(x))
    append_json_number(s, x, 0);
  else
    s += "null";
}

/// What is checked and how each report begins: "row 3 (t=0.5): " in text, "row":3,"keep":{...},
/// in json (nothing for VALUES).
struct Report {
  const CheckArgs& a;
  std::optional<PoseRep> pose;  ///< empty: a 3x3 matrix
  std::string text_head, json_head;

  void start(std::size_t row, const Table* table) {
    text_head.clear();
    json_head.clear();
    if (!row) return;
    text_head = "row " + std::to_string(row);
    json_head = "\"row\":" + std::to_string(row) + ',';
    if (table) {
      const auto kept = table->kept_fields();
      for (std::size_t i = 0; i < kept.size(); ++i)
        text_head +=
            std::string(i ? ", " : " (") + kept[i].first + "=" + std::string(kept[i].second);
      if (!kept.empty()) text_head += ")";
      append_json_kept(json_head, table);
    }
    text_head += ": ";
  }
};

/// The report for one 3x3 matrix; returns whether it is a rotation.
bool report_rotation(std::string& s, const double* v, const Report& r) {
  const CheckArgs& a = r.a;
  const Mat3d M = Mat3d::from_rows(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]);
  const auto check = is_rotation(M, a.tolerance);
  const bool finite = check.defect != RotationDefect::non_finite;
  const Mat3d N = finite ? nearest_rotation(M) : Mat3d{};
  const double distance = finite ? frobenius_distance(M, N) : 0;
  if (a.format == Format::json) {
    s += '{' + r.json_head;
    s += std::string("\"rotation\":") + (check ? "true" : "false") + ",\"defect\":\"" +
         defect_name(check.defect) + "\",\"reason\":\"" + check.reason() +
         "\",\"orthogonality_error\":";
    json_measure(s, check.orthogonality_error);
    s += ",\"determinant\":";
    json_measure(s, check.determinant);
    s += ",\"tolerance\":";
    json_measure(s, a.tolerance);
    if (finite) {
      s += ",\"nearest\":";
      append_json_array(s, N.m.data(), 9, 0);
      s += ",\"distance\":";
      json_measure(s, distance);
    }
    s += "}\n";
    return bool(check);
  }
  const int d = a.digits;
  s += r.text_head;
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

/// The report for one pose in `rep` (n numbers); returns whether it is a rigid transform.
/// The verdict and its reason are read_pose's, the one convert and apply give (with the entry
/// named and the remedy); a 4x4 matrix also gets the measures of check_matrix4 and, when it is
/// not rigid, the nearest rigid transform [nearest_rotation(R) t; 0 0 0 1]; a valid pose in
/// another POSE is shown as a 4x4 matrix.
bool report_pose(std::string& s, const double* v, std::size_t n, const Report& r) {
  const CheckArgs& a = r.a;
  const PoseRep& rep = *r.pose;
  InputOptions in;
  in.tolerance = a.tolerance;
  Posed pose;
  InputProblem problem;
  const bool rigid = read_pose(rep, v, n, in, pose, problem);
  const std::string prefix = "not a rigid transform: ";  // read_pose's, said once here
  if (problem.message.compare(0, prefix.size(), prefix) == 0)
    problem.message.erase(0, prefix.size());
  // A 4x4 matrix: the measures, and the nearest rigid transform when the entries are finite.
  const bool m4 = rep.kind == PoseKind::matrix4;
  double m[16] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1};
  for (std::size_t k = 0; k < n && k < 16; ++k) m[k] = v[k];
  const Matrix4Check<double> c = check_matrix4(m, MatrixLayout::row_major, a.tolerance);
  const RotationCheck<double> block =
      is_rotation(from_matrix4(m, MatrixLayout::row_major).rotation(), a.tolerance);
  const bool measured = m4 && c.defect != Matrix4Defect::non_finite;
  std::array<double, 16> nearest{};
  double distance = 0;
  if (measured) {
    const Posed p = from_matrix4(m, MatrixLayout::row_major);
    nearest =
        to_matrix4(Posed(nearest_rotation(p.rotation()), p.translation()), MatrixLayout::row_major);
    double sum = 0;
    for (std::size_t k = 0; k < 16; ++k) sum += (m[k] - nearest[k]) * (m[k] - nearest[k]);
    distance = std::sqrt(sum);
  } else if (rigid) {
    nearest = to_matrix4(pose, MatrixLayout::row_major);
  }
  const bool show_matrix = measured || rigid;
  if (a.format == Format::json) {
    s += '{' + r.json_head;
    s += std::string("\"rigid\":") + (rigid ? "true" : "false");
    if (m4) {
      s += std::string(",\"defect\":\"") + defect_name(c.defect) + "\"";
      if (c.entry_row >= 0 && c.entry_col >= 0)
        s += ",\"entry\":\"m" + std::to_string(c.entry_row + 1) + std::to_string(c.entry_col + 1) +
             "\"";
    }
    s += ",\"reason\":";
    append_json_string(s, rigid ? "a rigid transform" : problem.message);
    if (measured) {
      s += ",\"bottom_row_error\":";
      json_measure(s, c.bottom_row_error);
      s += ",\"orthogonality_error\":";
      json_measure(s, block.orthogonality_error);
      s += ",\"determinant\":";
      json_measure(s, block.determinant);
    }
    s += ",\"tolerance\":";
    json_measure(s, a.tolerance);
    if (show_matrix && !(measured && rigid)) {  // as the text: the remedy, or the pose
      s += measured ? ",\"nearest\":[" : ",\"matrix4\":[";
      for (std::size_t i = 0; i < 4; ++i) {
        if (i) s += ',';
        append_json_array(s, nearest.data() + 4 * i, 4, 0);
      }
      s += ']';
      if (measured) {
        s += ",\"distance\":";
        json_measure(s, distance);
      }
    }
    s += "}\n";
    return rigid;
  }
  const int d = a.digits;
  s += r.text_head;
  s += rigid ? std::string("a rigid transform") : "NOT a rigid transform: " + problem.message;
  s += "\n";
  if (measured)
    s += "  bottom row: max |(m41 m42 m43 m44) - (0 0 0 1)| = " +
         format_double(c.bottom_row_error, 3) +
         "; rotation block: max |R^T R - I| = " + format_double(block.orthogonality_error, 3) +
         ", det R = " + format_double(block.determinant, d) + " (tolerance " +
         format_double(a.tolerance, 3) + ")\n";
  if (show_matrix && !(measured && rigid)) {  // the remedy, or the pose read as a 4x4 matrix
    s += measured ? "  nearest rigid transform (Frobenius distance " + format_double(distance, 3) +
                        "):\n"
                  : std::string("  as a 4x4 matrix [R t; 0 0 0 1]:\n");
    for (int i = 0; i < 4; ++i) {
      s += "   ";
      for (int j = 0; j < 4; ++j) s += " " + format_double(nearest[4 * i + j], d);
      s += "\n";
    }
  }
  return rigid;
}

bool report(std::string& s, const double* v, std::size_t n, const Report& r) {
  return r.pose ? report_pose(s, v, n, r) : report_rotation(s, v, r);
}

std::string takes(const Report& r) {
  if (!r.pose) return "check takes 9 numbers: r11 r12 r13 r21 r22 r23 r31 r32 r33";
  return "check --from " + r.pose->spelling + " takes " +
         std::to_string(pose_value_count(*r.pose)) + " numbers: " + pose_value_names(*r.pose);
}

int check_values(Report& r) {
  const CheckArgs& a = r.a;
  double v[32];
  const JoinedValues joined = join_values(a.values);
  std::size_t n = r.pose ? pose_value_count(*r.pose) : 9;
  RowResult res = parse_row_allow_nonfinite(joined.row, n, v);
  if (res.status != RowStatus::values && r.pose && r.pose->kind == PoseKind::matrix4) {
    const RowResult twelve = parse_row_allow_nonfinite(joined.row, 12, v);  // the top 3 rows
    if (twelve.status == RowStatus::values) {
      res = twelve;
      n = 12;
    }
  }
  if (res.status != RowStatus::values) {
    const std::string where =
        res.status == RowStatus::skip ? "" : joined.where(res.column, a.values);
    std::fprintf(
        stderr, "gimbal: %s%s%s (%s)\n", where.c_str(), where.empty() ? "" : ": ",
        res.status == RowStatus::skip ? "no numbers given" : std::string(res.problem).c_str(),
        takes(r).c_str());
    return kExitBadInput;
  }
  std::string s;
  r.start(0, nullptr);
  const bool ok = report(s, v, n, r);
  std::fwrite(s.data(), 1, s.size(), stdout);
  return ok ? kExitOk : kExitNotRotation;
}

int check_stream(Report& r) {
  const CheckArgs& a = r.a;
  const std::size_t n = r.pose ? pose_value_count(*r.pose) : 9;
  auto out = std::make_unique<Output>(1);
  auto reader = std::make_unique<LineReader>(0, *out);
  TableOptions options = a.table;
  options.allow_nonfinite = true;  // a NaN entry is the defect the report names
  Table table(options, n);
  std::size_t row = 0, read = 0, rejected = 0, checked = 0;
  bool all_good = true;
  double v[32];
  std::string s;
  std::string_view line;
  RowProblem rp;
  // An unreadable row: reported on stderr (the first kMessageCap of them); under nan also in
  // the output, so that every data row has its report. True when the command must stop.
  const auto fail = [&](const std::string& where, const std::string& what) {
    out->flush();  // the reports before this row are complete
    ++rejected;
    const char* tail = a.on_error == OnError::skip  ? " (row skipped)"
                       : a.on_error == OnError::nan ? " (reported as unreadable)"
                                                    : "";
    const std::string message = where.empty() ? what : where + ": " + what;
    if (rejected <= kMessageCap || a.on_error == OnError::stop)
      std::fprintf(stderr, "gimbal: row %zu%s%s (%s)%s\n", row, where.empty() ? ": " : ", ",
                   message.c_str(), takes(r).c_str(), tail);
    if (a.on_error == OnError::stop) return true;
    if (a.on_error == OnError::nan) {
      r.start(row, table.fielded() ? &table : nullptr);
      s.clear();
      if (a.format == Format::json) {
        s = '{' + r.json_head + "\"error\":";
        append_json_string(s, message);
        s += "}\n";
      } else {
        s = r.text_head + "unreadable: " + message + "\n";
      }
      out->write(s);
    }
    return false;
  };
  for (;;) {
    const auto next = reader->next(line);
    if (next == LineReader::Next::end) break;
    ++row;
    if (next == LineReader::Next::too_long) {
      ++read;
      if (fail("", "row longer than " + std::to_string(LineReader::kSize - 1) + " bytes"))
        return kExitBadInput;
      continue;
    }
    if (table.skips(line)) continue;
    if (!table.started()) {
      std::string error;
      const bool header = table.start(line, error);
      if (!table.started()) {
        out->flush();
        std::fprintf(stderr, "gimbal: row %zu: %s\n", row, error.c_str());
        return kExitUsage;
      }
      if (header) continue;
    }
    ++read;
    if (!table.read(line, v, rp)) {
      if (fail(rp.column ? table.column_label(rp.column) : "", rp.what)) return kExitBadInput;
      continue;
    }
    ++checked;
    r.start(row, table.fielded() ? &table : nullptr);
    s.clear();
    all_good = report(s, v, n, r) && all_good;
    out->write(s);
  }
  out->flush();
  if (rejected > kMessageCap && a.on_error != OnError::stop)
    std::fprintf(stderr,
                 "gimbal: ... and %zu more unreadable rows not listed (the first %zu are above)\n",
                 rejected - kMessageCap, kMessageCap);
  if (rejected)
    std::fprintf(stderr, "gimbal: %zu of %zu rows unreadable (reported above)\n", rejected, read);
  if (!all_good) return kExitNotRotation;
  if (read > 0 && checked == 0) return kExitBadInput;
  return kExitOk;
}

}  // namespace

int run_check(const CheckArgs& a) {
  Report r{a, std::nullopt, {}, {}};
  if (looks_like_pose_rep(a.from)) {
    r.pose = parse_pose_rep(a.from);
    if (!r.pose) {
      std::fprintf(stderr, "gimbal: unknown representation for --from: \"%s\"\n%s", a.from.c_str(),
                   pose_rep_help().c_str());
      return kExitUsage;
    }
  } else if (a.from != "matrix") {
    std::fprintf(stderr,
                 "gimbal: check --from takes matrix (a 3x3 matrix, the default) or a POSE, not "
                 "\"%s\"\n%s",
                 a.from.c_str(), pose_rep_help().c_str());
    return kExitUsage;
  }
  if (!a.values.empty()) {
    if (!a.table.columns.empty() || !a.table.keep.empty() || a.table.keep_rest ||
        a.table.header != HeaderMode::detect) {
      std::fprintf(stderr,
                   "gimbal: --columns, --keep, --keep-rest, --header and --no-header are for "
                   "rows on standard input\n");
      return kExitUsage;
    }
    return check_values(r);
  }
  return check_stream(r);
}

}  // namespace gimbal::cli

// gimbal convert: one rotation from VALUES, or a stream of rows from standard input.

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "commands.hpp"
#include "format.hpp"
#include "line_reader.hpp"
#include "row_parser.hpp"

namespace gimbal::cli {

JoinedValues join_values(const std::vector<std::string>& values) {
  JoinedValues j;
  for (const auto& v : values) {
    if (!j.row.empty()) j.row += ' ';
    j.starts.push_back(j.row.size());
    j.row += v;
  }
  return j;
}

std::string JoinedValues::where(std::size_t column, const std::vector<std::string>& values) const {
  const std::size_t at = column - 1;
  for (std::size_t i = starts.size(); i-- > 0;) {
    if (at < starts[i]) continue;
    const std::size_t in_arg = at - starts[i];
    if (in_arg >= values[i].size()) break;  // past the last argument
    std::string s = "value " + std::to_string(i + 1) + " (\"" + values[i] + "\")";
    if (in_arg > 0) s += ", column " + std::to_string(in_arg + 1);
    return s;
  }
  return "";
}

namespace {

struct Context {
  const ConvertArgs& args;
  Rep from;
  std::optional<Rep> to;
  Format format;
};

const char* units(bool degrees) { return degrees ? "deg" : "rad"; }

// ---- JSON -------------------------------------------------------------------------------

void json_number(std::string& s, double v) {
  char buf[kMaxDoubleChars];
  s.append(buf, append_double(buf, v));
}

void json_array(std::string& s, const double* v, std::size_t n) {
  s += '[';
  for (std::size_t i = 0; i < n; ++i) {
    if (i) s += ',';
    json_number(s, v[i]);
  }
  s += ']';
}

std::string combination_name(LockCombination c) {
  return c == LockCombination::sum ? "first+third" : "first-third";
}

/// At or near gimbal lock: which combination is (well) determined; none otherwise.
LockCombination near_lock_combination(const EulerSolution<double>& s, Rotation& rotation,
                                      const Convention& conv) {
  if (s.gimbal_lock) return s.determined;
  if (!(s.lock_distance < kNearLockDistance)) return LockCombination::none;
  EulerOptions<double> wide;
  wide.lock_tolerance = kNearLockDistance;
  return to_euler(rotation.matrix(), conv, wide).determined;
}

double combination_value(const EulerSolution<double>& s, LockCombination c) {
  if (s.gimbal_lock) return s.determined_angle;
  return wrap_angle(c == LockCombination::sum ? s.angles.first + s.angles.third
                                              : s.angles.first - s.angles.third);
}

/// The primary solution as the output row shows it (v, in the output unit) and the whole
/// solution behind it, for the text and json writers that also show the alternate and lock.
EulerSolution<double> primary_euler(Rotation& rotation, const Convention& conv, const ConvertArgs& a,
                                    double (&v)[3]) {
  EulerSolution<double> sol;
  EulerOutputOptions eo = a.euler;
  eo.alternate = false;
  output_values(Rep{RepKind::euler, conv, {}}, rotation, a.degrees, eo, v, &sol);
  return sol;
}

void json_euler(std::string& s, Rotation& rotation, const Convention& conv, const ConvertArgs& a) {
  double v[3];
  const EulerSolution<double> sol = primary_euler(rotation, conv, a, v);
  const auto deg = [&](double x) { return a.degrees ? rad_to_deg(x) : x; };
  const double alt[3] = {deg(sol.alternate.first), deg(sol.alternate.second), deg(sol.alternate.third)};
  s += "{\"convention\":\"" + conv.name() + "\",\"frame\":\"" +
       (conv.is_intrinsic() ? "intrinsic" : "extrinsic") + "\",\"angles\":";
  json_array(s, v, 3);
  s += ",\"alternate\":";
  json_array(s, alt, 3);
  s += std::string(",\"gimbal_lock\":") + (sol.gimbal_lock ? "true" : "false");
  const bool near = !sol.gimbal_lock && sol.lock_distance < kNearLockDistance;
  s += std::string(",\"near_gimbal_lock\":") + (near ? "true" : "false") + ",\"lock_distance\":";
  json_number(s, sol.lock_distance);
  const LockCombination c = near_lock_combination(sol, rotation, conv);
  if (c != LockCombination::none) {
    s += ",\"determined\":\"" + combination_name(c) + "\",\"determined_angle\":";
    json_number(s, deg(combination_value(sol, c)));
  }
  if (sol.gimbal_lock)
    s += std::string(",\"split\":\"") +
         (a.euler.split == LockSplit::third_zero ? "third=0" : "first=0") + "\"";
  s += '}';
}

void json_member(std::string& s, const Rep& rep, Rotation& rotation, const ConvertArgs& a) {
  double v[9];
  switch (rep.kind) {
    case RepKind::matrix: {
      output_values(rep, rotation, a.degrees, a.euler, v);
      s += "\"matrix\":[";
      for (std::size_t i = 0; i < 3; ++i) {
        if (i) s += ',';
        json_array(s, v + 3 * i, 3);
      }
      s += ']';
      return;
    }
    case RepKind::euler:
      s += "\"euler\":";
      json_euler(s, rotation, rep.convention, a);
      return;
    case RepKind::quat_wxyz:
    case RepKind::quat_xyzw:
      s += rep.kind == RepKind::quat_wxyz ? "\"quat_wxyz\":" : "\"quat_xyzw\":";
      json_array(s, v, output_values(rep, rotation, a.degrees, a.euler, v));
      return;
    case RepKind::axisangle:
      output_values(rep, rotation, a.degrees, a.euler, v);
      s += "\"axis_angle\":{\"axis\":";
      json_array(s, v, 3);
      s += ",\"angle\":";
      json_number(s, v[3]);
      s += '}';
      return;
    case RepKind::rotvec:
      s += "\"rotvec\":";
      json_array(s, v, output_values(rep, rotation, a.degrees, a.euler, v));
      return;
  }
}

Convention shown_convention(const Context& ctx) {
  return ctx.from.kind == RepKind::euler ? ctx.from.convention : Convention::rpy();
}

/// One JSON object for one rotation: the requested representation, or all of them.
void json_object(std::string& s, const Context& ctx, Rotation& rotation, std::size_t row) {
  s += '{';
  if (row) s += "\"row\":" + std::to_string(row) + ',';
  s += std::string("\"units\":\"") + units(ctx.args.degrees) + "\",";
  if (ctx.to) {
    json_member(s, *ctx.to, rotation, ctx.args);
  } else {
    const Rep all[] = {Rep{RepKind::matrix, {}, {}}, Rep{RepKind::quat_wxyz, {}, {}},
                       Rep{RepKind::axisangle, {}, {}}, Rep{RepKind::rotvec, {}, {}},
                       Rep{RepKind::euler, shown_convention(ctx), {}}};
    for (std::size_t i = 0; i < 5; ++i) {
      if (i) s += ',';
      json_member(s, all[i], rotation, ctx.args);
    }
  }
  s += "}\n";
}

// ---- text -------------------------------------------------------------------------------

std::string list(const double* v, std::size_t n, int digits) {
  std::string s;
  for (std::size_t i = 0; i < n; ++i) s += (i ? "  " : "") + format_double(v[i], digits);
  return s;
}

void text_euler(std::string& s, Rotation& rotation, const Convention& conv, const ConvertArgs& a) {
  const int d = a.digits;
  double v[3];
  const EulerSolution<double> sol = primary_euler(rotation, conv, a, v);
  const auto deg = [&](double x) { return a.degrees ? rad_to_deg(x) : x; };
  const char* u = units(a.degrees);
  const auto triple = [&](const EulerAnglesd& e) {
    const double t[3] = {deg(e.first), deg(e.second), deg(e.third)};
    std::string r;
    for (std::size_t i = 0; i < 3; ++i)
      r += std::string(i ? "  " : "") + "a" + std::to_string(i + 1) + " = " + format_double(t[i], d);
    return r;
  };
  s += "Euler angles " + describe_convention(conv) + ", " + (a.degrees ? "degrees" : "radians") + ":\n";
  s += "  solution 1:  " + triple(sol.angles) + "\n";
  const std::string dist = conv.is_proper() ? "|sin a2|" : "|cos a2|";
  const LockCombination c = near_lock_combination(sol, rotation, conv);
  const std::string comb = c == LockCombination::sum ? "a1 + a3" : "a1 - a3";
  if (sol.gimbal_lock) {
    const bool third = a.euler.split == LockSplit::third_zero;
    const std::string value = format_double(deg(sol.determined_angle), d) + " " + u;
    s += "  gimbal lock: a2 = " + format_double(deg(sol.angles.second), d) + " " + u + " (lock distance " +
         dist + " = " + format_double(sol.lock_distance, 3) + " <= " + format_double(kLockTolerance<double>, 3) +
         "). The matrix fixes only\n    " + comb + " (first " + (c == LockCombination::sum ? "plus" : "minus") +
         " third angle) = " + value + ". Split: " + (third ? "a3 (third) set to 0" : "a1 (first) set to 0") +
         " (--lock-split " + (third ? "first" : "third") + "\n    sets " + (third ? "a1" : "a3") +
         " = 0 instead); every a1, a3 with " + comb + " = " + value + " gives this matrix.\n";
    return;
  }
  s += "  solution 2:  " + triple(sol.alternate) + "\n";
  if (c != LockCombination::none) {
    const double k = 1.1e-16 / sol.lock_distance;
    s += "  near gimbal lock: lock distance " + dist + " = " + format_double(sol.lock_distance, 3) +
         " < " + format_double(kNearLockDistance, 3) +
         ", so a1 and a3 are ill-conditioned\n    (a change of 1e-16 in the matrix can move them by about " +
         format_double(k, 2) + " rad);\n    " + comb + " = " + format_double(deg(combination_value(sol, c)), d) +
         " " + u + " is determined to rounding.\n";
  }
}

void text_section(std::string& s, const Rep& rep, Rotation& rotation, const ConvertArgs& a) {
  const int d = a.digits;
  double v[9];
  const char* unit_word = a.degrees ? "degrees" : "radians";
  switch (rep.kind) {
    case RepKind::matrix: {
      output_values(rep, rotation, a.degrees, a.euler, v);
      std::string cells[9];
      std::size_t width = 0;
      for (std::size_t k = 0; k < 9; ++k) {
        cells[k] = format_double(v[k], d);
        width = std::max(width, cells[k].size());
      }
      s += "Rotation matrix (rows r11 r12 r13 / r21 r22 r23 / r31 r32 r33):\n";
      for (std::size_t i = 0; i < 3; ++i) {
        s += " ";
        for (std::size_t j = 0; j < 3; ++j)
          s += " " + std::string(width - cells[3 * i + j].size(), ' ') + cells[3 * i + j];
        s += "\n";
      }
      return;
    }
    case RepKind::euler: text_euler(s, rotation, rep.convention, a); return;
    case RepKind::quat_wxyz:
      s += "Quaternion w x y z (Hamilton, w >= 0):  " + list(v, output_values(rep, rotation, a.degrees, a.euler, v), d) + "\n";
      return;
    case RepKind::quat_xyzw:
      s += "Quaternion x y z w (Hamilton, w >= 0):  " + list(v, output_values(rep, rotation, a.degrees, a.euler, v), d) + "\n";
      return;
    case RepKind::axisangle:
      output_values(rep, rotation, a.degrees, a.euler, v);
      s += "Axis-angle (unit axis x y z, angle in " + std::string(unit_word) + (a.degrees ? ", in [0, 180]" : ", in [0, pi]") + "):  axis " +
           list(v, 3, d) + "  angle " + format_double(v[3], d) + "\n";
      return;
    case RepKind::rotvec:
      s += "Rotation vector (axis * angle, " + std::string(unit_word) + "):  " +
           list(v, output_values(rep, rotation, a.degrees, a.euler, v), d) + "\n";
      return;
  }
}

void text_all(std::string& s, const Context& ctx, Rotation& rotation) {
  const Rep all[] = {Rep{RepKind::matrix, {}, {}}, Rep{RepKind::quat_wxyz, {}, {}},
                     Rep{RepKind::axisangle, {}, {}}, Rep{RepKind::rotvec, {}, {}},
                     Rep{RepKind::euler, shown_convention(ctx), {}}};
  for (const Rep& r : all) text_section(s, r, rotation, ctx.args);
  if (ctx.from.kind != RepKind::euler)
    s += "(Euler angles shown for rpy; --to euler:SEQ gives any other convention.)\n";
}

// ---- rows -------------------------------------------------------------------------------

void row_numbers(Output& out, const double* v, std::size_t n, char sep) {
  char* p = out.reserve(n * (kMaxDoubleChars + 1) + 1);
  for (std::size_t i = 0; i < n; ++i) {
    if (i) *p++ = sep;
    p = append_double(p, v[i]);
  }
  *p++ = '\n';
  out.commit(p);
}

std::string count_hint(const Rep& rep) {
  return " (" + rep.spelling + " takes " + std::to_string(value_count(rep.kind)) + ": " +
         value_names(rep) + ")";
}

std::string problem_hint(const RowResult& r, const Rep& rep) {
  if (r.problem == "too few numbers" || r.problem == "too many numbers") return count_hint(rep);
  return "";
}

void report_replaced(const InputProblem& p, const Rep& from) {
  if (from.kind == RepKind::matrix)
    std::fprintf(stderr, "gimbal: --orthonormalize: the input matrix is not a rotation; using the nearest rotation (Frobenius distance %s)\n",
                 format_double(p.replaced_by, 3).c_str());
  else
    std::fprintf(stderr, "gimbal: --orthonormalize: the input quaternion is not unit (| |q| - 1 | = %s); using it normalised\n",
                 format_double(p.replaced_by, 3).c_str());
}

int convert_one(const Context& ctx) {
  const ConvertArgs& a = ctx.args;
  const JoinedValues joined = join_values(a.values);
  double v[9];
  const RowResult r = parse_row(joined.row, value_count(ctx.from.kind), v);
  if (r.status != RowStatus::values) {
    const std::string where = r.status == RowStatus::skip ? "" : joined.where(r.column, a.values);
    const std::string problem = r.status == RowStatus::skip ? "no numbers given" : std::string(r.problem);
    std::fprintf(stderr, "gimbal: %s%s%s%s\n", where.c_str(), where.empty() ? "" : ": ", problem.c_str(),
                 r.status == RowStatus::skip ? count_hint(ctx.from).c_str() : problem_hint(r, ctx.from).c_str());
    return kExitBadInput;
  }
  Rotation rotation;
  InputProblem problem;
  if (!read_rotation(ctx.from, v, a.input, rotation, problem)) {
    std::fprintf(stderr, "gimbal: %s\n", problem.message.c_str());
    return kExitBadInput;
  }
  if (problem.replaced) report_replaced(problem, ctx.from);
  std::string s;
  if (ctx.format == Format::json) {
    json_object(s, ctx, rotation, 0);
  } else if (ctx.format == Format::csv) {
    double w[9];
    const std::size_t n = output_values(*ctx.to, rotation, a.degrees, a.euler, w);
    for (std::size_t i = 0; i < n; ++i) {
      if (i) s += ',';
      json_number(s, w[i]);  // the shortest round-trip form, -0 kept
    }
    s += '\n';
  } else if (ctx.to) {
    text_section(s, *ctx.to, rotation, a);
  } else {
    text_all(s, ctx, rotation);
  }
  std::fwrite(s.data(), 1, s.size(), stdout);
  return kExitOk;
}

int convert_stream(const Context& ctx) {
  const ConvertArgs& a = ctx.args;
  const std::size_t n_in = value_count(ctx.from.kind);
  auto out = std::make_unique<Output>(1);
  auto reader = std::make_unique<LineReader>(0, *out);
  const char sep = ctx.format == Format::csv ? ',' : ' ';
  const bool euler_out = ctx.to && ctx.to->kind == RepKind::euler;
  std::size_t row = 0, rows_read = 0, skipped = 0, replaced = 0, replaced_row = 0, at_lock = 0;
  double replaced_max = 0;
  double v[9], w[9];
  Rotation rotation;
  InputProblem problem;
  EulerSolution<double> sol;
  std::string json;

  // Reports a bad row; returns true when the command must stop (--on-error stop).
  const auto fail = [&](std::size_t column, const std::string& what) {
    out->flush();  // rows before this one are complete and valid
    const std::string at = column ? ", column " + std::to_string(column) : "";
    if (a.skip_errors) {
      ++skipped;
      std::fprintf(stderr, "gimbal: row %zu%s: %s (row skipped)\n", row, at.c_str(), what.c_str());
      return false;
    }
    std::fprintf(stderr, "gimbal: row %zu%s: %s\n", row, at.c_str(), what.c_str());
    return true;
  };

  std::string_view line;
  for (;;) {
    const auto next = reader->next(line);
    if (next == LineReader::Next::end) break;
    ++row;
    if (next == LineReader::Next::too_long) {
      if (fail(0, "row longer than " + std::to_string(LineReader::kSize - 1) + " bytes")) return kExitBadInput;
      continue;
    }
    const RowResult r = parse_row(line, n_in, v);
    if (r.status == RowStatus::skip) continue;
    ++rows_read;
    if (r.status == RowStatus::error) {
      if (fail(r.column, std::string(r.problem) + problem_hint(r, ctx.from)))
        return kExitBadInput;
      continue;
    }
    problem.replaced = false;
    if (!read_rotation(ctx.from, v, a.input, rotation, problem)) {
      if (fail(0, problem.message)) return kExitBadInput;
      continue;
    }
    if (problem.replaced) {
      ++replaced;
      if (problem.replaced_by >= replaced_max) {
        replaced_max = problem.replaced_by;
        replaced_row = row;
      }
    }
    if (ctx.format == Format::json) {
      json.clear();
      json_object(json, ctx, rotation, row);
      out->write(json);
      continue;
    }
    const std::size_t n_out = output_values(*ctx.to, rotation, a.degrees, a.euler, w, &sol);
    if (euler_out && sol.gimbal_lock) ++at_lock;
    row_numbers(*out, w, n_out, sep);
  }
  out->flush();
  if (replaced)
    std::fprintf(stderr, "gimbal: --orthonormalize replaced %zu of %zu rows by the nearest rotation (largest change %s, row %zu)\n",
                 replaced, rows_read, format_double(replaced_max, 3).c_str(), replaced_row);
  if (at_lock)
    std::fprintf(stderr, "gimbal: note: %zu of %zu rows at gimbal lock; there only first %s third is determined and the %s angle was set to 0\n",
                 at_lock, rows_read, "+/-", a.euler.split == LockSplit::third_zero ? "third" : "first");
  if (skipped)
    std::fprintf(stderr, "gimbal: skipped %zu of %zu rows (listed above)\n", skipped, rows_read);
  return kExitOk;
}

bool report_unknown_rep(const char* option, const std::string& text) {
  if (text.rfind("euler:", 0) == 0)
    std::fprintf(stderr, "gimbal: unknown Euler convention for %s: \"%s\"\nValid: %s\n", option,
                 text.substr(6).c_str(), valid_convention_names().c_str());
  else
    std::fprintf(stderr, "gimbal: unknown REP for %s: \"%s\"\n%s", option, text.c_str(), rep_help().c_str());
  return false;
}

}  // namespace

int run_convert(const ConvertArgs& args) {
  Context ctx{args, {}, {}, args.format};
  const auto from = parse_rep(args.from);
  if (!from) {
    report_unknown_rep("--from", args.from);
    return kExitBadInput;
  }
  ctx.from = *from;
  if (!args.to.empty()) {
    ctx.to = parse_rep(args.to);
    if (!ctx.to) {
      report_unknown_rep("--to", args.to);
      return kExitBadInput;
    }
  }
  const bool stream = args.values.empty();
  if (stream && !args.format_given) ctx.format = ctx.to ? Format::csv : Format::json;
  if (!ctx.to && ctx.format != Format::json && (ctx.format == Format::csv || stream)) {
    std::fprintf(stderr, "gimbal: --format %s needs --to REP (without --to, use text for one rotation or json)\n",
                 ctx.format == Format::csv ? "csv" : "text");
    return kExitUsage;
  }
  return stream ? convert_stream(ctx) : convert_one(ctx);
}

}  // namespace gimbal::cli

// gimbal convert: one rotation from VALUES, or a stream of rows from standard input.

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <sys/stat.h>
#include <unistd.h>

#include "commands.hpp"
#include "format.hpp"
#include "line_reader.hpp"
#include "pose_commands.hpp"
#include "pose_rep.hpp"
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
  FrameHook frames{};  ///< --from-frame / --to-frame (frame_options.hpp)
};

const char* units(bool degrees) { return degrees ? "deg" : "rad"; }

// ---- JSON -------------------------------------------------------------------------------

/// Significant digits of csv and json numbers: --digits when given, else 0 (shortest form).
int number_digits(const ConvertArgs& a) { return a.digits_given ? a.digits : 0; }

void json_number(std::string& s, double v, int digits) {
  char buf[kMaxDoubleChars];
  s.append(buf, append_number(buf, v, digits));
}

void json_array(std::string& s, const double* v, std::size_t n, int digits) {
  s += '[';
  for (std::size_t i = 0; i < n; ++i) {
    if (i) s += ',';
    json_number(s, v[i], digits);
  }
  s += ']';
}

void json_string(std::string& s, std::string_view text) {
  s += '"';
  for (char ch : text) {
    if (ch == '"' || ch == '\\') s += '\\';
    if (static_cast<unsigned char>(ch) < 0x20) continue;
    s += ch;
  }
  s += '"';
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
EulerSolution<double> primary_euler(Rotation& rotation, const Convention& conv,
                                    const ConvertArgs& a, double (&v)[3]) {
  EulerSolution<double> sol;
  EulerOutputOptions eo = a.euler;
  eo.alternate = false;
  output_values(Rep{RepKind::euler, conv, {}, false}, rotation, a.degrees, eo, v, &sol);
  return sol;
}

void json_euler(std::string& s, Rotation& rotation, const Convention& conv, const ConvertArgs& a) {
  const int nd = number_digits(a);
  double v[3];
  const EulerSolution<double> sol = primary_euler(rotation, conv, a, v);
  const auto deg = [&](double x) { return a.degrees ? rad_to_deg(x) : x; };
  const double alt[3] = {deg(sol.alternate.first), deg(sol.alternate.second),
                         deg(sol.alternate.third)};
  s += "{\"convention\":\"" + conv.name() + "\",\"frame\":\"" +
       (conv.is_intrinsic() ? "intrinsic" : "extrinsic") + "\",\"angles\":";
  json_array(s, v, 3, nd);
  s += ",\"alternate\":";
  json_array(s, alt, 3, nd);
  s += std::string(",\"gimbal_lock\":") + (sol.gimbal_lock ? "true" : "false");
  const bool near = !sol.gimbal_lock && sol.lock_distance < kNearLockDistance;
  s += std::string(",\"near_gimbal_lock\":") + (near ? "true" : "false") + ",\"lock_distance\":";
  json_number(s, sol.lock_distance, nd);
  const LockCombination c = near_lock_combination(sol, rotation, conv);
  if (c != LockCombination::none) {
    s += ",\"determined\":\"" + combination_name(c) + "\",\"determined_angle\":";
    json_number(s, deg(combination_value(sol, c)), nd);
  }
  if (sol.gimbal_lock)
    s += std::string(",\"split\":\"") +
         (a.euler.split == LockSplit::third_zero ? "third=0" : "first=0") + "\"";
  s += '}';
}

void json_member(std::string& s, const Rep& rep, Rotation& rotation, const ConvertArgs& a) {
  const int nd = number_digits(a);
  double v[9];
  switch (rep.kind) {
    case RepKind::matrix: {
      output_values(rep, rotation, a.degrees, a.euler, v);
      s += "\"matrix\":[";
      for (std::size_t i = 0; i < 3; ++i) {
        if (i) s += ',';
        json_array(s, v + 3 * i, 3, nd);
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
      json_array(s, v, output_values(rep, rotation, a.degrees, a.euler, v), nd);
      return;
    case RepKind::axisangle:
      output_values(rep, rotation, a.degrees, a.euler, v);
      s += "\"axis_angle\":{\"axis\":";
      json_array(s, v, 3, nd);
      s += ",\"angle\":";
      json_number(s, v[3], nd);
      s += '}';
      return;
    case RepKind::rotvec:
      s += "\"rotvec\":";
      json_array(s, v, output_values(rep, rotation, a.degrees, a.euler, v), nd);
      return;
  }
}

Convention shown_convention(const Context& ctx) {
  return ctx.from.kind == RepKind::euler ? ctx.from.convention : Convention::rpy();
}

/// Whether the json of this output holds angles (then "units" says which).
bool has_angles(const std::optional<Rep>& to) {
  return !to || to->kind == RepKind::euler || to->kind == RepKind::axisangle ||
         to->kind == RepKind::rotvec;
}

/// "keep":{"t":"0.5",...}: the pass-through fields of a stream row, verbatim, as strings.
void json_kept(std::string& s, const Table* table) {
  if (!table) return;
  const auto kept = table->kept_fields();
  if (kept.empty()) return;
  s += "\"keep\":{";
  for (std::size_t i = 0; i < kept.size(); ++i) {
    if (i) s += ',';
    json_string(s, kept[i].first);
    s += ':';
    json_string(s, kept[i].second);
  }
  s += "},";
}

/// One JSON object for one rotation: the requested representation, or all of them.
void json_object(std::string& s, const Context& ctx, Rotation& rotation, std::size_t row,
                 const Table* table = nullptr) {
  s += '{';
  if (row) s += "\"row\":" + std::to_string(row) + ',';
  json_kept(s, table);
  if (has_angles(ctx.to)) s += std::string("\"units\":\"") + units(ctx.args.degrees) + "\",";
  if (ctx.to) {
    json_member(s, *ctx.to, rotation, ctx.args);
  } else {
    const Rep all[] = {Rep{RepKind::matrix, {}, {}, false}, Rep{RepKind::quat_wxyz, {}, {}, false},
                       Rep{RepKind::axisangle, {}, {}, false}, Rep{RepKind::rotvec, {}, {}, false},
                       Rep{RepKind::euler, shown_convention(ctx), {}, false}};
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

void text_euler(std::string& s, Rotation& rotation, const Convention& conv, const ConvertArgs& a,
                bool preset) {
  const int d = a.digits;
  double v[3];
  const EulerSolution<double> sol = primary_euler(rotation, conv, a, v);
  const auto deg = [&](double x) { return a.degrees ? rad_to_deg(x) : x; };
  const char* u = units(a.degrees);
  // Presets (rpy, ypr, ...) name their angles roll, pitch, yaw; other conventions a1 a2 a3.
  const bool named = preset;
  const auto triple = [&](const EulerAnglesd& e) {
    const double t[3] = {deg(e.first), deg(e.second), deg(e.third)};
    std::string r;
    for (std::size_t i = 0; i < 3; ++i)
      r += std::string(i ? "  " : "") +
           (named ? angle_name(conv, i) : "a" + std::to_string(i + 1)) + " = " +
           format_double(t[i], d);
    return r;
  };
  s += "Euler angles " + describe_convention(conv) + ", " + (a.degrees ? "degrees" : "radians") +
       ":\n";
  s += "  solution 1:  " + triple(sol.angles) + "\n";
  const std::string dist = conv.is_proper() ? "|sin a2|" : "|cos a2|";
  const LockCombination c = near_lock_combination(sol, rotation, conv);
  const std::string comb = c == LockCombination::sum ? "a1 + a3" : "a1 - a3";
  if (sol.gimbal_lock) {
    const bool third = a.euler.split == LockSplit::third_zero;
    const std::string value = format_double(deg(sol.determined_angle), d) + " " + u;
    s += "  gimbal lock: a2 = " + format_double(deg(sol.angles.second), d) + " " + u +
         " (lock distance " + dist + " = " + format_double(sol.lock_distance, 3) +
         " <= " + format_double(kLockTolerance<double>, 3) + "). The matrix fixes only\n    " +
         comb + " (first " + (c == LockCombination::sum ? "plus" : "minus") +
         " third angle) = " + value +
         ". Split: " + (third ? "a3 (third) set to 0" : "a1 (first) set to 0") + " (--lock-split " +
         (third ? "first" : "third") + "\n    sets " + (third ? "a1" : "a3") +
         " = 0 instead); every a1, a3 with " + comb + " = " + value + " gives this matrix.\n";
    return;
  }
  s += "  solution 2:  " + triple(sol.alternate) + "\n";
  if (c != LockCombination::none) {
    const double k = 1.1e-16 / sol.lock_distance;
    s += "  near gimbal lock: lock distance " + dist + " = " + format_double(sol.lock_distance, 3) +
         " < " + format_double(kNearLockDistance, 3) +
         ", so a1 and a3 are ill-conditioned\n    (a change of 1e-16 in the matrix can move them "
         "by about " +
         format_double(k, 2) + " rad);\n    " + comb + " = " +
         format_double(deg(combination_value(sol, c)), d) + " " + u +
         " is determined to rounding.\n";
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
    case RepKind::euler:
      text_euler(s, rotation, rep.convention, a, rep.preset);
      return;
    case RepKind::quat_wxyz:
      s += "Quaternion w x y z (Hamilton, w >= 0):  " +
           list(v, output_values(rep, rotation, a.degrees, a.euler, v), d) + "\n";
      return;
    case RepKind::quat_xyzw:
      s += "Quaternion x y z w (Hamilton, w >= 0):  " +
           list(v, output_values(rep, rotation, a.degrees, a.euler, v), d) + "\n";
      return;
    case RepKind::axisangle:
      output_values(rep, rotation, a.degrees, a.euler, v);
      s += "Axis-angle (unit axis x y z, angle in " + std::string(unit_word) +
           (a.degrees ? ", in [0, 180]" : ", in [0, pi]") + "):  axis " + list(v, 3, d) +
           "  angle " + format_double(v[3], d) + "\n";
      return;
    case RepKind::rotvec:
      s += "Rotation vector (axis * angle, " + std::string(unit_word) +
           "):  " + list(v, output_values(rep, rotation, a.degrees, a.euler, v), d) + "\n";
      return;
  }
}

void text_all(std::string& s, const Context& ctx, Rotation& rotation) {
  const Rep all[] = {Rep{RepKind::matrix, {}, {}, false}, Rep{RepKind::quat_wxyz, {}, {}, false},
                     Rep{RepKind::axisangle, {}, {}, false}, Rep{RepKind::rotvec, {}, {}, false},
                     Rep{RepKind::euler,
                         shown_convention(ctx),
                         {},
                         ctx.from.kind != RepKind::euler || ctx.from.preset}};
  for (const Rep& r : all) text_section(s, r, rotation, ctx.args);
  if (ctx.from.kind != RepKind::euler)
    s += "(Euler angles shown for rpy; --to euler:SEQ gives any other convention.)\n";
}

// ---- rows -------------------------------------------------------------------------------

void row_numbers(Output& out, const double* v, std::size_t n, char sep, int digits) {
  char* p = out.reserve(n * (kMaxDoubleChars + 1) + 1);
  for (std::size_t i = 0; i < n; ++i) {
    if (i) *p++ = sep;
    p = append_number(p, v[i], digits);
  }
  *p++ = '\n';
  out.commit(p);
}

std::string count_hint(const Rep& rep) {
  return " (" + rep.spelling + " takes " + std::to_string(value_count(rep.kind)) + ": " +
         value_names(rep) + ")";
}

std::string problem_hint(std::string_view problem, const Rep& rep) {
  if (problem == "too few numbers" || problem == "too many numbers") return count_hint(rep);
  return "";
}

void report_replaced(const InputProblem& p, const Rep& from) {
  if (from.kind == RepKind::matrix)
    std::fprintf(stderr,
                 "gimbal: --orthonormalize: the input matrix is not a rotation; using the nearest "
                 "rotation (Frobenius distance %s)\n",
                 format_double(p.replaced_by, 3).c_str());
  else
    std::fprintf(stderr,
                 "gimbal: --orthonormalize: the input quaternion is not unit (| |q| - 1 | = %s); "
                 "using it normalised\n",
                 format_double(p.replaced_by, 3).c_str());
}

/// Pasted arrays: '[', ']', ';' and NumPy's "array(" ... ", dtype=float32)" become blanks, in
/// place, so that "[[1, 0, 0], [0, 1, 0], [0, 0, 1]]", NumPy's repr and MATLAB's
/// "[1 0 0; 0 1 0; 0 0 1]" read as their nine numbers and columns still point into the text.
void blank_brackets(std::string& row) {
  for (const char* word : {"array(", "dtype="}) {
    for (std::size_t at = row.find(word); at != std::string::npos; at = row.find(word, at)) {
      std::size_t end = at + std::char_traits<char>::length(word);
      if (word[0] == 'd')  // the dtype name, and the comma before it
        while (end < row.size() &&
               (std::isalnum(static_cast<unsigned char>(row[end])) || row[end] == '_'))
          ++end;
      for (std::size_t k = at; k < end; ++k) row[k] = ' ';
      if (word[0] == 'd') {
        std::size_t k = at;
        while (k > 0 && (row[k - 1] == ' ' || row[k - 1] == '\n' || row[k - 1] == '\t')) --k;
        if (k > 0 && row[k - 1] == ',') row[k - 1] = ' ';
      }
      at = end;
    }
  }
  for (char& ch : row)
    if (ch == '[' || ch == ']' || ch == ';' || ch == ')' || ch == '\n') ch = ' ';
}

/// One-off input in radians with an angle beyond 2 pi in magnitude: most likely degrees.
void radians_hint(const ConvertArgs& a, const Rep& from, const double* v) {
  if (a.degrees) return;
  double biggest = 0;
  if (from.kind == RepKind::euler)
    biggest = std::fmax(std::abs(v[0]), std::fmax(std::abs(v[1]), std::abs(v[2])));
  else if (from.kind == RepKind::axisangle)
    biggest = std::abs(v[3]);
  else if (from.kind == RepKind::rotvec)
    biggest = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (biggest > kTwoPi<double>)
    std::fprintf(stderr, "gimbal: note: an angle of %s: angles are radians; did you mean --deg?\n",
                 format_double(biggest, 6).c_str());
}

int convert_one(const Context& ctx) {
  const ConvertArgs& a = ctx.args;
  JoinedValues joined = join_values(a.values);
  blank_brackets(joined.row);
  double v[9];
  const RowResult r = parse_row(joined.row, value_count(ctx.from.kind), v);
  if (r.status != RowStatus::values) {
    const std::string where = r.status == RowStatus::skip ? "" : joined.where(r.column, a.values);
    const std::string problem =
        r.status == RowStatus::skip ? "no numbers given" : std::string(r.problem);
    std::fprintf(stderr, "gimbal: %s%s%s%s\n", where.c_str(), where.empty() ? "" : ": ",
                 problem.c_str(),
                 r.status == RowStatus::skip ? count_hint(ctx.from).c_str()
                                             : problem_hint(r.problem, ctx.from).c_str());
    return kExitBadInput;
  }
  Rotation rotation;
  InputProblem problem;
  if (!read_rotation(ctx.from, v, a.input, rotation, problem)) {
    std::fprintf(stderr, "gimbal: %s\n", problem.message.c_str());
    return kExitBadInput;
  }
  if (problem.replaced) report_replaced(problem, ctx.from);
  ctx.frames.apply(rotation);
  radians_hint(a, ctx.from, v);
  std::string s;
  if (ctx.format == Format::json) {
    json_object(s, ctx, rotation, 0);
  } else if (ctx.format == Format::csv) {
    double w[9];
    const std::size_t n = output_values(*ctx.to, rotation, a.degrees, a.euler, w);
    json_array(s, w, n, number_digits(a));
    s = s.substr(1, s.size() - 2) + '\n';  // the numbers without the brackets
  } else if (ctx.to) {
    text_section(s, *ctx.to, rotation, a);
  } else {
    text_all(s, ctx, rotation);
  }
  std::fwrite(s.data(), 1, s.size(), stdout);
  return kExitOk;
}

/// The state of --continuous across rows: the last output's Euler angles (radians) or
/// quaternion, once there is one; the angles of the file's first rows when they were worked
/// out ahead (whole_file_start), and, for a stream, the row whose split the series started
/// from when that row did not determine it (0: none).
struct Continuity {
  bool have_euler = false, have_quat = false;
  EulerAnglesd euler{};
  Quatd quat = Quatd::identity();
  std::vector<EulerAnglesd> start;
  std::size_t next_start = 0;
  bool file = false;
  std::size_t undetermined_start_row = 0;
};

/// --continuous: to_euler_nearest's options from --lock-split, --noise and a given --tol.
ContinuityOptions<double> continuity_options(const ConvertArgs& a) {
  ContinuityOptions<double> o;
  o.split = a.euler.split;
  o.noise = a.noise;
  if (a.tol_given) o.tolerance = a.input.tolerance;
  return o;
}

/// --continuous with Euler output, --tol or --noise given, no --previous, stdin a regular file:
/// the file is one series (docs/cli.md, "Time series"). Reads ahead, as the stream will, the rows
/// that convert, up to the first that determines its split (split_is_determined) or to the end, and
/// rewinds. Returns the angles of those rows by the whole-series rule (detail::euler_series: the
/// rows before the anchor follow it backward), or nothing where that is the stream's answer anyway
/// (the first row is the anchor, or every row is at lock). Rows that will be rejected are skipped
/// here; the stream reports them.
std::vector<EulerAnglesd> whole_file_start(const Context& ctx, const ContinuityOptions<double>& o,
                                           bool& file) {
  struct stat st {};
  file = false;
  if (fstat(0, &st) != 0 || !S_ISREG(st.st_mode)) return {};
  const off_t at = lseek(0, 0, SEEK_CUR);
  if (at < 0) return {};
  file = true;
  const ConvertArgs& a = ctx.args;
  const Convention conv = ctx.to->convention;
  std::vector<Mat3d> rows;
  {
    auto sink = std::make_unique<Output>(1);  // the reader flushes it; nothing is written to it
    auto reader = std::make_unique<LineReader>(0, *sink);
    Table table(a.table, value_count(ctx.from.kind));
    double v[9];
    Rotation rotation;
    InputProblem problem;
    RowProblem row_problem;
    std::string error;
    std::string_view line;
    for (;;) {
      const auto next = reader->next(line);
      if (next == LineReader::Next::end) break;
      if (next == LineReader::Next::too_long || table.skips(line)) continue;
      if (!table.started()) {
        const bool header = table.start(line, error);
        if (!table.started()) break;  // the stream reports it
        if (header) continue;
      }
      if (!table.read(line, v, row_problem)) continue;
      if (!read_rotation(ctx.from, v, a.input, rotation, problem)) continue;
      rows.push_back(rotation.matrix());
      if (split_is_determined(rows.back(), conv, o)) break;
    }
  }
  if (lseek(0, at, SEEK_SET) != at) {
    std::perror("gimbal: cannot rewind standard input");
    std::exit(kExitBadInput);
  }
  const auto load = [&rows](std::size_t i) { return rows[i]; };
  const auto valid = [](std::size_t) { return true; };
  const std::size_t anchor = detail::series_anchor(rows.size(), conv, o, load, valid);
  if (anchor == 0 || anchor >= rows.size()) return {};
  std::vector<EulerAnglesd> angles(rows.size(), EulerAnglesd{conv});
  detail::euler_series<double>(rows.size(), conv, o, a.euler.alternate, nullptr, load, valid,
                               [&angles](std::size_t i, const EulerAnglesd* e, bool) {
                                 angles[i] = *e;
                                 return true;
                               });
  return angles;
}

/// The numbers of the output row for `rotation` (Euler angles and quaternions following the
/// previous row under --continuous). Sets `at_lock` for Euler output at gimbal lock.
std::size_t convert_row(const Context& ctx, Rotation& rotation, Continuity& cont, double* w,
                        bool& at_lock, std::size_t row) {
  const ConvertArgs& a = ctx.args;
  const Rep& to = *ctx.to;
  at_lock = false;
  if (a.continuous && to.kind == RepKind::euler) {
    const EulerSolution<double> sol = euler_solution(rotation, to.convention, a.euler);
    at_lock = sol.gimbal_lock;
    EulerAnglesd e = a.euler.alternate ? sol.alternate : sol.angles;
    if (cont.next_start < cont.start.size()) {
      e = cont.start[cont.next_start++];  // worked out ahead: the file's start
    } else if (cont.have_euler) {
      e = to_euler_nearest(rotation.matrix(), cont.euler, continuity_options(a));
    } else if ((a.tol_given || a.noise >= 0) && !cont.file &&
               split_is_free(rotation.matrix(), to.convention, continuity_options(a))) {
      cont.undetermined_start_row = row;  // a stream starting where the split is open
    }
    cont.euler = e;
    cont.have_euler = true;
    const auto angle = [&](double x) { return a.degrees ? rad_to_deg(x) : x; };
    w[0] = angle(e.first);
    w[1] = angle(e.second);
    w[2] = angle(e.third);
    return 3;
  }
  if (a.continuous && (to.kind == RepKind::quat_wxyz || to.kind == RepKind::quat_xyzw)) {
    // The sign nearest to the previous quaternion (q and -q are the same rotation), so that a
    // series has no sign flips; the first row keeps the canonical w >= 0.
    Quatd q = rotation.quaternion();
    if (cont.have_quat) {
      const auto p = cont.quat.to_wxyz(), c = q.to_wxyz();
      if (p[0] * c[0] + p[1] * c[1] + p[2] * c[2] + p[3] * c[3] < 0)
        q = Quatd::from_wxyz(-c[0], -c[1], -c[2], -c[3]);
    }
    cont.quat = q;
    cont.have_quat = true;
    const auto v = to.kind == RepKind::quat_wxyz ? q.to_wxyz() : q.to_xyzw();
    for (std::size_t k = 0; k < 4; ++k) w[k] = v[k];
    return 4;
  }
  EulerSolution<double> sol;
  const std::size_t n = output_values(to, rotation, a.degrees, a.euler, w, &sol);
  at_lock = to.kind == RepKind::euler && sol.gimbal_lock;
  return n;
}

int convert_stream(const Context& ctx) {
  const ConvertArgs& a = ctx.args;
  const std::size_t n_in = value_count(ctx.from.kind);
  const std::size_t n_out = ctx.to ? value_count(ctx.to->kind) : 0;
  const int digits = number_digits(a);
  auto out = std::make_unique<Output>(1);
  auto reader = std::make_unique<LineReader>(0, *out);
  Table table(a.table, n_in);
  const char sep = ctx.format == Format::csv ? ',' : ' ';
  const bool json = ctx.format == Format::json;
  std::size_t row = 0, rows_read = 0, converted = 0, rejected = 0, replaced = 0, replaced_row = 0,
              at_lock = 0;
  double replaced_max = 0;
  double v[9], w[9];
  const double nan[9] = {NAN, NAN, NAN, NAN, NAN, NAN, NAN, NAN, NAN};
  Rotation rotation;
  InputProblem problem;
  RowProblem row_problem;
  Continuity cont;
  if (!a.previous.empty()) {
    const auto angle = [&](double x) { return a.degrees ? deg_to_rad(x) : x; };
    cont.euler = EulerAnglesd{ctx.to->convention, angle(a.previous[0]), angle(a.previous[1]),
                              angle(a.previous[2])};
    cont.have_euler = true;
  } else if (a.continuous && ctx.to->kind == RepKind::euler && (a.tol_given || a.noise >= 0)) {
    cont.start = whole_file_start(ctx, continuity_options(a), cont.file);
  }
  std::string text;

  // Reports a bad row (the first kMessageCap of them); returns true when the command must stop.
  const auto fail = [&](const std::string& where, const std::string& what) {
    out->flush();  // rows before this one are complete and valid
    ++rejected;
    const char* tail = a.on_error == OnError::skip  ? " (row skipped)"
                       : a.on_error == OnError::nan ? " (NaN written)"
                                                    : "";
    if (rejected <= kMessageCap || a.on_error == OnError::stop)
      std::fprintf(stderr, "gimbal: row %zu%s%s: %s%s\n", row, where.empty() ? "" : ", ",
                   where.c_str(), what.c_str(), tail);
    if (a.on_error == OnError::stop) return true;
    if (a.on_error == OnError::nan) {
      if (json) {
        text = "{\"row\":" + std::to_string(row) + ",";
        json_kept(text, table.fielded() ? &table : nullptr);
        text += "\"error\":";
        json_string(text, where.empty() ? what : where + ": " + what);
        text += "}\n";
        out->write(text);
      } else {
        table.write_kept(*out, sep);
        row_numbers(*out, nan, n_out, sep, 0);
      }
    }
    return false;
  };

  std::string_view line;
  for (;;) {
    const auto next = reader->next(line);
    if (next == LineReader::Next::end) break;
    ++row;
    if (next == LineReader::Next::too_long) {
      ++rows_read;
      if (fail("", "row longer than " + std::to_string(LineReader::kSize - 1) + " bytes"))
        return kExitBadInput;
      continue;
    }
    if (table.skips(line)) {
      if (a.on_error == OnError::nan && !json) {  // keep line N of the output = line N of the input
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        out->write(line.data(), line.size());
        out->write("\n", 1);
      }
      continue;
    }
    if (!table.started()) {
      std::string error;
      const bool header = table.start(line, error);
      if (!table.started()) {
        out->flush();
        std::fprintf(stderr, "gimbal: row %zu: %s\n", row, error.c_str());
        return kExitUsage;
      }
      if (header) {
        if (!json) out->write(table.header_row(output_names(*ctx.to, a.degrees), sep));
        continue;
      }
    }
    ++rows_read;
    if (!table.read(line, v, row_problem)) {
      const std::string where = row_problem.column ? table.column_label(row_problem.column) : "";
      if (fail(where, row_problem.what +
                          (table.fielded() ? "" : problem_hint(row_problem.what, ctx.from))))
        return kExitBadInput;
      continue;
    }
    problem.replaced = false;
    if (!read_rotation(ctx.from, v, a.input, rotation, problem)) {
      if (fail(table.value_columns(), problem.message)) return kExitBadInput;
      continue;
    }
    ++converted;
    ctx.frames.apply(rotation);
    if (problem.replaced) {
      ++replaced;
      if (problem.replaced_by >= replaced_max) {
        replaced_max = problem.replaced_by;
        replaced_row = row;
      }
    }
    if (json) {
      text.clear();
      json_object(text, ctx, rotation, row, table.fielded() ? &table : nullptr);
      out->write(text);
      continue;
    }
    bool lock = false;
    const std::size_t n = convert_row(ctx, rotation, cont, w, lock, row);
    at_lock += lock;
    table.write_kept(*out, sep);
    row_numbers(*out, w, n, sep, digits);
  }
  out->flush();
  if (rejected > kMessageCap && a.on_error != OnError::stop)
    std::fprintf(stderr,
                 "gimbal: ... and %zu more rejected rows not listed (the first %zu are above)\n",
                 rejected - kMessageCap, kMessageCap);
  if (replaced)
    std::fprintf(stderr,
                 "gimbal: --orthonormalize replaced %zu of %zu rows by the nearest rotation "
                 "(largest change %s, row %zu)\n",
                 replaced, converted, format_double(replaced_max, 3).c_str(), replaced_row);
  if (at_lock) {
    const char* split = a.continuous ? "the split followed the previous row"
                        : a.euler.split == LockSplit::third_zero ? "the third angle was set to 0"
                                                                 : "the first angle was set to 0";
    std::fprintf(stderr,
                 "gimbal: note: %zu of %zu converted rows at gimbal lock; there only first %s "
                 "third is determined and %s\n",
                 at_lock, converted, "+/-", split);
  }
  if (cont.undetermined_start_row)
    std::fprintf(stderr,
                 "gimbal: note: --continuous on a stream: row %zu, where the series starts, does "
                 "not determine the split of its outer angles (at or near gimbal lock), and the "
                 "rows after it keep that split as far as they allow (the causal rule); give the "
                 "log as a file on standard input (< FILE) to start them from the first row that "
                 "determines it, or --previous\n",
                 cont.undetermined_start_row);
  if (rejected)
    std::fprintf(stderr, "gimbal: %s %zu of %zu rows (reported above)\n",
                 a.on_error == OnError::nan ? "wrote NaN for" : "skipped", rejected, rows_read);
  if (rows_read > 0 && converted == 0) {
    std::fprintf(stderr, "gimbal: no row converted: all %zu rows were rejected\n", rows_read);
    return kExitBadInput;
  }
  return kExitOk;
}

bool report_unknown_rep(const char* option, const std::string& text) {
  if (text.rfind("euler:", 0) == 0)
    std::fprintf(stderr, "gimbal: unknown Euler convention for %s: \"%s\"\nValid: %s\n", option,
                 text.substr(6).c_str(), valid_convention_names().c_str());
  else
    std::fprintf(stderr, "gimbal: unknown REP for %s: \"%s\"\n%s", option, text.c_str(),
                 rep_help().c_str());
  return false;
}

}  // namespace

int run_convert(const ConvertArgs& args) {
  if (looks_like_pose_rep(args.from) || looks_like_pose_rep(args.to))
    return run_pose_convert(args);  // pose_commands.cpp
  Context ctx{args, {}, {}, args.format};
  const auto from = parse_rep(args.from);
  if (!from) {
    report_unknown_rep("--from", args.from);
    return kExitUsage;
  }
  ctx.from = *from;
  if (!ctx.frames.init(args.frames)) return kExitUsage;
  if (!args.to.empty()) {
    ctx.to = parse_rep(args.to);
    if (!ctx.to) {
      report_unknown_rep("--to", args.to);
      return kExitUsage;
    }
  }
  const bool stream = args.values.empty();
  if (stream && !args.format_given) ctx.format = ctx.to ? Format::csv : Format::json;
  if (!ctx.to && ctx.format != Format::json && (ctx.format == Format::csv || stream)) {
    std::fprintf(
        stderr,
        "gimbal: --format %s needs --to REP (without --to, use text for one rotation or json)\n",
        ctx.format == Format::csv ? "csv" : "text");
    return kExitUsage;
  }
  const auto usage = [](const char* message) {
    std::fprintf(stderr, "gimbal: %s\n", message);
    return kExitUsage;
  };
  const bool euler_out = ctx.to && ctx.to->kind == RepKind::euler;
  const bool quat_out =
      ctx.to && (ctx.to->kind == RepKind::quat_wxyz || ctx.to->kind == RepKind::quat_xyzw);
  if (args.continuous) {
    if (!stream)
      return usage("--continuous is for stream mode (rows on standard input, no VALUES)");
    if (!euler_out && !quat_out)
      return usage("--continuous needs --to euler:SEQ or a quaternion (quat, quat:xyzw)");
    if (ctx.format == Format::json) return usage("--continuous writes csv or text rows, not json");
  }
  if (!args.previous.empty() && (!args.continuous || !euler_out))
    return usage(
        "--previous A B C needs --continuous and --to euler:SEQ (the angles the series starts "
        "from)");
  if (args.noise >= 0 && (!args.continuous || !euler_out))
    return usage("--noise needs --continuous and --to euler:SEQ");
  if (!stream && (!args.table.columns.empty() || !args.table.keep.empty() || args.table.keep_rest ||
                  args.table.header != HeaderMode::detect))
    return usage(
        "--columns, --keep, --keep-rest, --header and --no-header are for stream mode (rows on "
        "standard input)");
  return stream ? convert_stream(ctx) : convert_one(ctx);
}

// The json writers above, for the pose output of pose_commands.cpp and check.cpp
// (declared in pose_commands.hpp).
void append_json_number(std::string& s, double v, int digits) { json_number(s, v, digits); }
void append_json_array(std::string& s, const double* v, std::size_t n, int digits) {
  json_array(s, v, n, digits);
}
void append_json_string(std::string& s, std::string_view text) { json_string(s, text); }
void append_json_kept(std::string& s, const Table* table) { json_kept(s, table); }
void append_json_rotation(std::string& s, const Rep& rep, Rotation& rotation,
                          const ConvertArgs& a) {
  json_member(s, rep, rotation, a);
}

}  // namespace gimbal::cli

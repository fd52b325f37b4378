// gimbal convert with poses, gimbal apply, gimbal compose, gimbal inverse (docs/cli.md, "Poses").

#include "pose_commands.hpp"

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <string_view>

#include "format.hpp"
#include "frame_options.hpp"
#include "line_reader.hpp"
#include "pose_rep.hpp"
#include "row_parser.hpp"

namespace gimbal::cli {

namespace {

/// Either side of a pose command: a POSE, or a rotation REP (a pose without translation on
/// input; only the rotation on output).
struct Side {
  std::optional<PoseRep> pose;
  std::optional<Rep> rotation;
  [[nodiscard]] std::size_t count() const {
    return pose ? pose_value_count(*pose) : value_count(rotation->kind);
  }
  [[nodiscard]] std::string spelling() const { return pose ? pose->spelling : rotation->spelling; }
};

std::optional<Side> parse_side(const std::string& text) {
  Side s;
  if (looks_like_pose_rep(text)) {
    s.pose = parse_pose_rep(text);
    if (!s.pose) return std::nullopt;
  } else {
    s.rotation = parse_rep(text);
    if (!s.rotation) return std::nullopt;
  }
  return s;
}

int unknown(const char* option, const std::string& text) {
  std::fprintf(stderr, "gimbal: unknown representation for %s: \"%s\"\n%s%s", option, text.c_str(),
               pose_rep_help().c_str(), rep_help().c_str());
  return kExitUsage;
}

bool read_side(const Side& side, const double* v, std::size_t n, const InputOptions& options,
               Posed& out, InputProblem& problem) {
  if (side.pose) return read_pose(*side.pose, v, n, options, out, problem);
  Rotation r;
  if (!read_rotation(*side.rotation, v, options, r, problem)) return false;
  out = Posed::from_rotation(r.matrix());
  return true;
}

std::size_t write_side(const Side& side, const Posed& pose, bool degrees, double* out) {
  if (side.pose) return pose_output_values(*side.pose, pose, degrees, {}, out);
  Rotation r;
  r.source = RepKind::matrix;
  r.R = pose.rotation();
  r.has_matrix = true;
  return output_values(*side.rotation, r, degrees, {}, out);
}

/// Parses one-off VALUES holding `copies` representations of `side`: exactly copies * count
/// numbers (matrix4 also 12 per pose). Returns the number of values per copy, 0 on an error
/// (reported).
std::size_t parse_values(const std::vector<std::string>& values, const Side& side,
                         std::size_t copies, double* v) {
  JoinedValues joined = join_values(values);
  for (char& ch : joined.row)
    if (ch == '[' || ch == ']' || ch == ';' || ch == '\n' || ch == '\r') ch = ' ';
  std::vector<std::size_t> counts{side.count()};
  if (side.pose && side.pose->kind == PoseKind::matrix4) counts.push_back(12);
  RowResult r{RowStatus::skip, 0, {}};
  for (std::size_t c : counts) {
    r = parse_row(joined.row, c * copies, v);
    if (r.status == RowStatus::values) return c;
  }
  const std::string where = r.status == RowStatus::skip ? "" : joined.where(r.column, values);
  std::fprintf(
      stderr, "gimbal: %s%s%s (%s takes %zu numbers%s: %s)\n", where.c_str(),
      where.empty() ? "" : ": ",
      r.status == RowStatus::skip ? "no numbers given" : std::string(r.problem).c_str(),
      side.spelling().c_str(), side.count() * copies,
      copies > 1 ? (", " + std::to_string(copies) + " of them").c_str() : "",
      side.pose ? pose_value_names(*side.pose).c_str() : value_names(*side.rotation).c_str());
  return 0;
}

void write_row(Output& out, const double* w, std::size_t n, char sep, int digits) {
  char* p = out.reserve(n * (kMaxDoubleChars + 1) + 1);
  for (std::size_t i = 0; i < n; ++i) {
    if (i) *p++ = sep;
    p = append_number(p, w[i], digits);
  }
  *p++ = '\n';
  out.commit(p);
}

std::string numbers(const double* v, std::size_t n, int digits) {
  std::string s;
  for (std::size_t i = 0; i < n; ++i) s += (i ? "  " : "") + format_double(v[i], digits);
  return s;
}

/// The text of one pose for people: every representation (or `only`).
std::string describe(const Posed& pose, const std::optional<PoseRep>& only, bool degrees,
                     int digits) {
  std::string s;
  double v[16];
  const auto section = [&](const char* title, const PoseRep& rep) {
    const std::size_t n = pose_output_values(rep, pose, degrees, {}, v);
    if (rep.kind == PoseKind::matrix4) {
      s += std::string(title) + ":\n";
      for (int i = 0; i < 4; ++i) s += "  " + numbers(v + 4 * i, 4, digits) + "\n";
    } else {
      s += std::string(title) + ":  " + numbers(v, n, digits) + "\n";
    }
  };
  const auto rep = [](const char* text) { return *parse_pose_rep(text); };
  if (only) {
    section(("Pose " + only->spelling + " (" + pose_value_names(*only) + ")").c_str(), *only);
    return s;
  }
  section("Pose as a 4x4 matrix [R t; 0 0 0 1] (x_parent = R x_child + t)", rep("matrix4"));
  section("Translation x y z, quaternion w x y z", rep("pose:xyz+quat"));
  section(degrees ? "Translation x y z, rotation vector (deg)"
                  : "Translation x y z, rotation vector (rad)",
          rep("pose:xyz+rotvec"));
  section("Dual quaternion: real w x y z, dual w x y z", rep("dualquat"));
  section("Twist (exp coordinates): omega (rad), v", rep("twist"));
  const ScrewParameters<double> sc = to_screw(pose);
  s += "Screw: point " + numbers(sc.point.v.data(), 3, digits) + "  direction " +
       numbers(sc.direction.v.data(), 3, digits);
  if (std::isfinite(sc.pitch))
    s += "  pitch " + format_double(sc.pitch, digits) + "  angle " +
         format_double(degrees ? rad_to_deg(sc.angle) : sc.angle, digits) +
         (degrees ? " deg" : " rad") + "\n";
  else  // a pure translation: infinite pitch, the "angle" is the distance moved
    s += "  pitch inf (a pure translation)  distance " + format_double(sc.angle, digits) + "\n";
  return s;
}

// ---- json ---------------------------------------------------------------------------------

int json_digits(const ConvertArgs& a) { return a.digits_given ? a.digits : 0; }

/// `rows` arrays of `cols` numbers: [[...],[...]].
void json_rows(std::string& s, const double* v, std::size_t rows, std::size_t cols, int digits) {
  s += '[';
  for (std::size_t i = 0; i < rows; ++i) {
    if (i) s += ',';
    append_json_array(s, v + cols * i, cols, digits);
  }
  s += ']';
}

Rotation rotation_of(const Posed& pose) {
  Rotation r;
  r.source = RepKind::matrix;
  r.R = pose.rotation();
  r.has_matrix = true;
  return r;
}

bool rep_has_angles(const Rep& rep) {
  return rep.kind == RepKind::euler || rep.kind == RepKind::axisangle ||
         rep.kind == RepKind::rotvec;
}

/// Whether the json of this output holds angles in the --deg unit (then "units" says which).
bool side_has_angles(const std::optional<Side>& to) {
  if (!to) return true;  // every representation: the rotation vector, the screw angle
  if (to->rotation) return rep_has_angles(*to->rotation);
  return to->pose->kind == PoseKind::translation_rotation && rep_has_angles(to->pose->rotation);
}

/// The member of one POSE: "matrix4":[[4 rows]], "translation":[x,y,z] and the rotation's
/// member as convert writes it ("quat_wxyz":[...], "euler":{...}), "dualquat_wxyz":[8],
/// "twist_omega_v":[6] (the order in the name).
void json_pose_member(std::string& s, const PoseRep& rep, const Posed& pose, const ConvertArgs& a) {
  const int nd = json_digits(a);
  double v[16];
  const std::size_t n = pose_output_values(rep, pose, a.degrees, a.euler, v);
  switch (rep.kind) {
    case PoseKind::matrix4:
      s += "\"matrix4\":";
      json_rows(s, v, 4, 4, nd);
      return;
    case PoseKind::translation_rotation: {
      s += "\"translation\":";
      append_json_array(s, v, 3, nd);
      s += ',';
      Rotation r = rotation_of(pose);
      append_json_rotation(s, rep.rotation, r, a);
      return;
    }
    case PoseKind::dualquat:
      s += rep.order == QuaternionOrder::wxyz ? "\"dualquat_wxyz\":" : "\"dualquat_xyzw\":";
      append_json_array(s, v, n, nd);
      return;
    default:
      s += rep.twist_order == TwistOrder::omega_v ? "\"twist_omega_v\":" : "\"twist_v_omega\":";
      append_json_array(s, v, n, nd);
      return;
  }
}

/// One json object for one pose: the requested representation, or every one (4x4 matrix,
/// translation + quaternion, rotation vector, dual quaternion, twist, screw).
void json_pose_object(std::string& s, const std::optional<Side>& to, const Posed& pose,
                      const ConvertArgs& a, std::size_t row, const Table* table) {
  s += '{';
  if (row) s += "\"row\":" + std::to_string(row) + ',';
  append_json_kept(s, table);
  if (side_has_angles(to)) s += std::string("\"units\":\"") + (a.degrees ? "deg" : "rad") + "\",";
  if (to && to->pose) {
    json_pose_member(s, *to->pose, pose, a);
  } else if (to) {
    Rotation r = rotation_of(pose);
    append_json_rotation(s, *to->rotation, r, a);
  } else {
    for (const char* rep : {"matrix4", "pose:xyz+quat", "pose:xyz+rotvec", "dualquat", "twist"}) {
      const PoseRep p = *parse_pose_rep(rep);
      if (p.kind == PoseKind::translation_rotation && p.rotation.kind == RepKind::rotvec) {
        s += ',';
        Rotation r = rotation_of(pose);
        append_json_rotation(s, p.rotation, r, a);  // the translation is written once
        continue;
      }
      if (p.kind != PoseKind::matrix4) s += ',';
      json_pose_member(s, p, pose, a);
    }
    const ScrewParameters<double> sc = to_screw(pose);
    const int nd = json_digits(a);
    s += ",\"screw\":{\"point\":";
    append_json_array(s, sc.point.v.data(), 3, nd);
    s += ",\"direction\":";
    append_json_array(s, sc.direction.v.data(), 3, nd);
    s += ",\"pitch\":";
    if (std::isfinite(sc.pitch))  // a pure translation: infinite pitch, null in json
      append_json_number(s, sc.pitch, nd);
    else
      s += "null";
    s += ",\"angle\":";  // a pure translation: the distance |t|, a length in any unit
    append_json_number(s, a.degrees && std::isfinite(sc.pitch) ? rad_to_deg(sc.angle) : sc.angle,
                       nd);
    s += '}';
  }
  s += "}\n";
}

}  // namespace

int run_pose_convert(const ConvertArgs& a) {
  FrameHook frames;  // --from-frame / --to-frame: R' = C_w R C_b^T, t' = C_w t
  if (!frames.init(a.frames)) return kExitUsage;
  const auto from = parse_side(a.from);
  if (!from) return unknown("--from", a.from);
  std::optional<Side> to;
  if (!a.to.empty()) {
    to = parse_side(a.to);
    if (!to) return unknown("--to", a.to);
  }
  if (to && !to->pose && from->pose) {
    std::fprintf(stderr,
                 "gimbal: --to %s drops the translation of a pose; write the pose with "
                 "pose:xyz+%s\n",
                 a.to.c_str(), a.to.c_str());
    return kExitUsage;
  }
  if (a.continuous) {
    std::fprintf(stderr, "gimbal: --continuous is for rotation output, not poses\n");
    return kExitUsage;
  }
  const int digits = a.digits_given ? a.digits : 0;
  if (!a.values.empty()) {  // one pose
    double v[32];
    const std::size_t n = parse_values(a.values, *from, 1, v);
    if (n == 0) return kExitBadInput;
    Posed pose;
    InputProblem problem;
    if (!read_side(*from, v, n, a.input, pose, problem)) {
      std::fprintf(stderr, "gimbal: %s\n", problem.message.c_str());
      return kExitBadInput;
    }
    frames.apply(pose);
    if (a.format == Format::csv && to) {
      double w[16];
      Output out(1);
      write_row(out, w, write_side(*to, pose, a.degrees, w), ',', digits);
      return kExitOk;
    }
    if (a.format == Format::csv) {
      std::fprintf(stderr, "gimbal: --format csv needs --to POSE (without --to: text or json)\n");
      return kExitUsage;
    }
    if (a.format == Format::json) {
      std::string s;
      json_pose_object(s, to, pose, a, 0, nullptr);
      std::fwrite(s.data(), 1, s.size(), stdout);
      return kExitOk;
    }
    const std::string s = describe(pose, to ? to->pose : std::nullopt, a.degrees, a.digits);
    std::fwrite(s.data(), 1, s.size(), stdout);
    return kExitOk;
  }
  // A stream: csv with --to, json (every representation) without, as for rotations.
  const Format format = a.format_given ? a.format : to ? Format::csv : Format::json;
  const bool json = format == Format::json;
  if (!to && !json) {
    std::fprintf(stderr,
                 "gimbal: a stream of poses as %s needs --to POSE (without --to: --format json)\n",
                 format == Format::csv ? "csv" : "text");
    return kExitUsage;
  }
  auto out = std::make_unique<Output>(1);
  auto reader = std::make_unique<LineReader>(0, *out);
  const std::size_t n_in = from->count();
  Table table(a.table, n_in);
  const char sep = format == Format::text ? ' ' : ',';
  std::vector<std::string> names;
  if (to)
    names =
        to->pose ? pose_output_names(*to->pose, a.degrees) : output_names(*to->rotation, a.degrees);
  std::vector<double> nan_row(names.size(), NAN);
  std::string text;
  std::size_t row = 0, read = 0, rejected = 0, converted = 0;
  double v[32], w[16];
  std::string_view line;
  RowProblem rp;
  const auto fail = [&](const std::string& where, const std::string& what) {
    out->flush();
    ++rejected;
    const char* tail = a.on_error == OnError::skip  ? " (row skipped)"
                       : a.on_error == OnError::nan ? " (NaN written)"
                                                    : "";
    if (rejected <= kMessageCap || a.on_error == OnError::stop)
      std::fprintf(stderr, "gimbal: row %zu%s%s: %s%s\n", row, where.empty() ? "" : ", ",
                   where.c_str(), what.c_str(), tail);
    if (a.on_error == OnError::nan) {
      if (json) {  // {"row":4,"keep":{...},"error":"..."}, as for rotations
        text = "{\"row\":" + std::to_string(row) + ",";
        append_json_kept(text, table.fielded() ? &table : nullptr);
        text += "\"error\":";
        append_json_string(text, where.empty() ? what : where + ": " + what);
        text += "}\n";
        out->write(text);
      } else {
        table.write_kept(*out, sep);
        write_row(*out, nan_row.data(), nan_row.size(), sep, 0);
      }
    }
    return a.on_error == OnError::stop;
  };
  for (;;) {
    const auto next = reader->next(line);
    if (next == LineReader::Next::end) break;
    ++row;
    if (next == LineReader::Next::too_long) {
      ++read;
      if (fail("", "row too long")) return kExitBadInput;
      continue;
    }
    if (table.skips(line)) {
      if (a.on_error == OnError::nan && !json) {  // line N of the output is line N of the input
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
        if (!json) out->write(table.header_row(names, sep));
        continue;
      }
    }
    ++read;
    if (!table.read(line, v, rp)) {
      if (fail(rp.column ? table.column_label(rp.column) : "", rp.what)) return kExitBadInput;
      continue;
    }
    Posed pose;
    InputProblem problem;
    if (!read_side(*from, v, n_in, a.input, pose, problem)) {
      if (fail(table.value_columns(), problem.message)) return kExitBadInput;
      continue;
    }
    ++converted;
    frames.apply(pose);
    if (json) {
      text.clear();
      json_pose_object(text, to, pose, a, row, table.fielded() ? &table : nullptr);
      out->write(text);
      continue;
    }
    table.write_kept(*out, sep);
    write_row(*out, w, write_side(*to, pose, a.degrees, w), sep, digits);
  }
  out->flush();
  if (rejected > kMessageCap && a.on_error != OnError::stop)
    std::fprintf(stderr,
                 "gimbal: ... and %zu more rejected rows not listed (the first %zu are above)\n",
                 rejected - kMessageCap, kMessageCap);
  if (rejected)
    std::fprintf(stderr, "gimbal: %s %zu of %zu rows (reported above)\n",
                 a.on_error == OnError::nan ? "wrote NaN for" : "skipped", rejected, read);
  if (read > 0 && converted == 0) return kExitBadInput;
  return kExitOk;
}

void add_pose_commands(CLI::App& app, PoseCommandArgs& p) {
  const auto common = [&](CLI::App* sub) {
    sub->add_flag("--deg", p.degrees, "Angles of the representations in degrees");
    sub->add_option("--tol", p.input.tolerance, "Input tolerance (as convert)")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    sub->add_flag("--orthonormalize", p.input.orthonormalize,
                  "Repair inputs beyond --tol (as convert)");
    sub->add_option("--digits", p.digits, "Significant digits (default: shortest round trip)")
        ->check(CLI::Range(1, 17));
  };
  p.apply = app.add_subcommand(
      "apply", "Apply a pose to points (or directions) read from standard input, one per row.");
  p.apply->add_option("--pose", p.pose, "The pose's representation POSE (or a rotation REP)")
      ->required()
      ->type_name("POSE");
  p.apply->add_flag("--direction", p.direction,
                    "The rows are directions (velocities, offsets): the translation is ignored");
  p.apply->add_flag("--inverse", p.invert, "Apply the inverse pose");
  p.apply->add_option("--format", p.format, "csv (default) or text (blank separated)")
      ->check(CLI::IsMember({"csv", "text"}));
  p.apply->add_option("--on-error", p.on_error, "A bad row: stop (default), skip, nan")
      ->check(CLI::IsMember({"stop", "skip", "nan"}));
  auto* h =
      p.apply->add_flag("--header", p.header, "The first line is a header (default: detected)");
  p.apply->add_flag("--no-header", p.no_header, "The first line is data")->excludes(h);
  p.apply->add_option("--columns", p.table.columns, "The point's three columns")
      ->delimiter(',')
      ->type_name("COLS");
  p.apply->add_option("--keep", p.table.keep, "Columns written unchanged before the point")
      ->delimiter(',')
      ->type_name("COLS");
  p.apply->add_flag("--keep-rest", p.table.keep_rest, "Keep every column not in --columns");
  common(p.apply);
  p.apply->add_option("VALUES", p.values, "The pose's numbers");
  p.apply->footer(
      "\nExamples:\n  gimbal apply --pose pose:xyz+quat 1 2 3 1 0 0 0 < points.csv\n"
      "  gimbal apply --pose matrix4 --direction 0 -1 0 0 1 0 0 0 0 0 1 0 0 0 0 1 < v.csv\n"
      "Exit status: 0 ok, 1 bad input (row and column named), 2 usage error.\n");
  for (CLI::App** sub : {&p.compose, &p.inverse}) {
    const bool is_compose = sub == &p.compose;
    *sub = app.add_subcommand(
        is_compose ? "compose" : "inverse",
        is_compose ? "A * B of two poses or rotations (B first, then A), both written in REP."
                   : "The inverse of a pose or rotation.");
    (*sub)
        ->add_option("--from", p.from, "Representation of the input: POSE or REP")
        ->required()
        ->type_name("REP");
    (*sub)
        ->add_option("--to", p.to, "Output representation (default: the input's)")
        ->type_name("REP");
    (*sub)
        ->add_option("--format", p.result_format, "text (default; blank separated) or csv")
        ->check(CLI::IsMember({"csv", "text"}));
    common(*sub);
    (*sub)->add_option("VALUES", p.values,
                       is_compose ? "A's numbers, then B's" : "The numbers of the input");
  }
  p.compose->footer(
      "\nExample:\n  gimbal compose --from pose:xyz+euler:ZYX --deg  1 0 0 90 0 0   0 1 0 0 0 0\n"
      "Exit status: 0 ok, 1 bad input, 2 usage error.\n");
  p.inverse->footer(
      "\nExample:\n  gimbal inverse --from matrix4 --to pose:xyz+quat 0 -1 0 1 1 0 0 2 0 0 1 3 "
      "0 0 0 1\nExit status: 0 ok, 1 bad input, 2 usage error.\n");
}

namespace {

int run_apply(const PoseCommandArgs& p) {
  const auto side = parse_side(p.pose);
  if (!side) return unknown("--pose", p.pose);
  double v[32];
  const std::size_t n = parse_values(p.values, *side, 1, v);
  if (n == 0) return kExitBadInput;
  Posed pose;
  InputProblem problem;
  InputOptions in = p.input;
  in.degrees = p.degrees;
  if (!read_side(*side, v, n, in, pose, problem)) {
    std::fprintf(stderr, "gimbal: --pose: %s\n", problem.message.c_str());
    return kExitBadInput;
  }
  if (p.invert) pose = pose.inverse();
  TableOptions t = p.table;
  t.header = p.header ? HeaderMode::yes : p.no_header ? HeaderMode::no : HeaderMode::detect;
  auto out = std::make_unique<Output>(1);
  auto reader = std::make_unique<LineReader>(0, *out);
  Table table(t, 3);
  const char sep = p.format == "text" ? ' ' : ',';
  const bool nan_rows = p.on_error == "nan";
  std::size_t row = 0, read = 0, rejected = 0;
  double x[3];
  std::string_view line;
  RowProblem rp;
  for (;;) {
    const auto next = reader->next(line);
    if (next == LineReader::Next::end) break;
    ++row;
    if (table.skips(line)) continue;
    if (!table.started()) {
      std::string error;
      const bool header = table.start(line, error);
      if (!table.started()) {
        out->flush();
        std::fprintf(stderr, "gimbal: row %zu: %s\n", row, error.c_str());
        return kExitUsage;
      }
      if (header) {
        out->write(table.header_row({"x", "y", "z"}, sep));
        continue;
      }
    }
    ++read;
    if (next == LineReader::Next::too_long || !table.read(line, x, rp)) {
      out->flush();
      ++rejected;
      const std::string where = rp.column ? table.column_label(rp.column) : "";
      std::fprintf(stderr, "gimbal: row %zu%s%s: %s\n", row, where.empty() ? "" : ", ",
                   where.c_str(),
                   next == LineReader::Next::too_long ? "row too long" : rp.what.c_str());
      if (p.on_error == "stop") return kExitBadInput;
      if (nan_rows) {
        const double nan3[3] = {NAN, NAN, NAN};
        table.write_kept(*out, sep);
        write_row(*out, nan3, 3, sep, 0);
      }
      continue;
    }
    const Vec3d in_point{{x[0], x[1], x[2]}};
    const Vec3d y = p.direction ? pose.apply_direction(in_point) : pose.apply_point(in_point);
    table.write_kept(*out, sep);
    write_row(*out, y.v.data(), 3, sep, p.digits);
  }
  out->flush();
  if (rejected) std::fprintf(stderr, "gimbal: %zu of %zu rows rejected\n", rejected, read);
  return rejected && rejected == read ? kExitBadInput : kExitOk;
}

int run_compose_or_inverse(const PoseCommandArgs& p, bool compose) {
  const auto from = parse_side(p.from);
  if (!from) return unknown("--from", p.from);
  const auto to = p.to.empty() ? from : parse_side(p.to);
  if (!to) return unknown("--to", p.to);
  if (from->pose && !to->pose) {
    std::fprintf(stderr, "gimbal: --to %s drops the translation; use pose:xyz+%s\n", p.to.c_str(),
                 p.to.c_str());
    return kExitUsage;
  }
  double v[64];
  const std::size_t copies = compose ? 2 : 1;
  const std::size_t n = parse_values(p.values, *from, copies, v);
  if (n == 0) return kExitBadInput;
  InputOptions in = p.input;
  in.degrees = p.degrees;
  Posed x[2];
  for (std::size_t k = 0; k < copies; ++k) {
    InputProblem problem;
    if (!read_side(*from, v + k * n, n, in, x[k], problem)) {
      std::fprintf(stderr, "gimbal: %s%s\n", compose ? (k == 0 ? "A: " : "B: ") : "",
                   problem.message.c_str());
      return kExitBadInput;
    }
  }
  const Posed result = compose ? x[0] * x[1] : x[0].inverse();
  double w[16];
  Output out(1);
  const bool csv = p.result_format == "csv";
  const int digits = p.digits > 0 ? p.digits : (csv ? 0 : kTextDigits);
  write_row(out, w, write_side(*to, result, p.degrees, w), csv ? ',' : ' ', digits);
  return kExitOk;
}

}  // namespace

std::optional<int> run_pose_commands(PoseCommandArgs& p) {
  if (p.apply && *p.apply) return run_apply(p);
  if (p.compose && *p.compose) return run_compose_or_inverse(p, true);
  if (p.inverse && *p.inverse) return run_compose_or_inverse(p, false);
  return std::nullopt;
}

}  // namespace gimbal::cli

// gimbal identify: which convention did another program use? One sample on the command line
// (--rotation REP VALUES... --angles A B C) or many from standard input, one per row (the
// rotation's numbers, then the three printed angles). docs/identify.md.

#include "gimbal/ops/identify.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include <unistd.h>

#include "commands.hpp"
#include "format.hpp"
#include "gimbal/ops/identify_calls.hpp"
#include "gimbal/ops/identify_frames.hpp"
#include "row_parser.hpp"

namespace gimbal::cli {

namespace {

/// Text output lists at most this many fitting groups in full (json lists all).
constexpr std::size_t kTextGroups = 8;

bool is_number(const std::string& a) {
  double v = 0;
  const char* first = a.data() + (a.size() > 1 && a[0] == '+' ? 1 : 0);
  const auto r = std::from_chars(first, a.data() + a.size(), v);
  return !a.empty() && r.ptr == a.data() + a.size() &&
         (r.ec == std::errc() || r.ec == std::errc::result_out_of_range);
}

/// The numbers of a row as text (split at blanks and commas, up to a '#'), for their digits.
std::vector<std::string_view> tokens(std::string_view row) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < row.size() && row[i] != '#') {
    const char c = row[i];
    if (c == ' ' || c == '\t' || c == ',' || c == '\r') {
      ++i;
      continue;
    }
    const std::size_t start = i;
    while (i < row.size() && row[i] != ' ' && row[i] != '\t' && row[i] != ',' && row[i] != '\r' &&
           row[i] != '#')
      ++i;
    out.push_back(row.substr(start, i - start));
  }
  return out;
}

double max_half_ulp(const std::vector<std::string_view>& t, std::size_t from, std::size_t to) {
  double h = 0;
  for (std::size_t k = from; k < to && k < t.size(); ++k) h = std::max(h, printed_half_ulp(t[k]));
  return h;
}

struct IdentifyArgs {
  std::string rotation = "matrix";
  bool rotation_deg = false;
  std::vector<std::string> rotation_values, angle_values;
  bool have_angles = false;
  bool letter_order = false;
  double tolerance = -1;
};

/// Reads one row (the rotation's numbers, then the three angles) into a sample.
/// Returns an empty string, or the problem.
std::string read_sample(std::string_view row, const Rep& rep, const IdentifyArgs& a,
                        IdentifySample& out, std::size_t& column) {
  const std::size_t nr = value_count(rep.kind);
  double v[12];
  const RowResult r = parse_row(row, nr + 3, v);
  column = r.column;
  if (r.status == RowStatus::skip) return "skip";
  if (r.status == RowStatus::error)
    return std::string(r.problem) + " (a row is the " + std::to_string(nr) + " numbers of " +
           rep.spelling + " (" + value_names(rep) + ") and then the 3 printed angles)";
  const auto t = tokens(row);
  const double rot_h = max_half_ulp(t, 0, nr), ang_h = max_half_ulp(t, nr, nr + 3);
  const std::array<double, 3> angles{v[nr], v[nr + 1], v[nr + 2]};
  if (rep.kind == RepKind::matrix) {
    out = IdentifySample::from_matrix(
        Mat3d::from_rows(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]), angles);
  } else if (rep.kind == RepKind::quat_wxyz || rep.kind == RepKind::quat_xyzw) {
    // As printed; the order is a hypothesis (fixed by quat:wxyz / quat:xyzw through the options).
    out = IdentifySample::from_quaternion({v[0], v[1], v[2], v[3]}, angles);
  } else {
    // Euler angles, axis-angle or a rotation vector: the rotation is known through the CLI's
    // own reading; its precision enters as that of a matrix (4.5 h bounds the 3 h that three
    // angles, or an axis and an angle, can move it).
    InputOptions in;
    in.degrees = a.rotation_deg;
    in.tolerance = std::max(kInputTolerance<double>, 8 * rot_h);
    Rotation rotation;
    InputProblem problem;
    if (!read_rotation(rep, v, in, rotation, problem)) return problem.message;
    out = IdentifySample::from_matrix(rotation.matrix(), angles);
    out.rotation_half_ulp = rot_h * (a.rotation_deg ? kPi<double> / 180 : 1.0);
    out.angle_half_ulp = ang_h;
    return "";
  }
  out.rotation_half_ulp = rot_h;
  out.angle_half_ulp = ang_h;
  return "";
}

std::string json_string(std::string_view s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      o += '\\';
      o += c;
    } else if (c == '\n') {
      o += "\\n";
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      o += buf;
    } else {
      o += c;
    }
  }
  return o + "\"";
}

std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[kMaxDoubleChars];
  return std::string(buf, append_double(buf, v));
}

std::string flag_text(std::uint8_t f) {
  std::string s;
  const auto add = [&](const char* t) { s += (s.empty() ? "" : "; ") + std::string(t); };
  if (f & kNearIdentity) add("near the identity (orders, sequences and R / R^T nearly coincide)");
  if (f & kNear180) add("near a 180 deg rotation (R = R^T there)");
  if (f & kNearGimbalLock) add("at or near gimbal lock (only first +- third is fixed)");
  if (f & kZeroAngle) add("an angle is (near) zero (sequences that differ in that axis coincide)");
  if (f & kCoincidence) add("close to a rotation where two hypotheses coincide");
  return s;
}

std::string members_json(const IdentifyGroup& g, SampleKind kind) {
  std::string s = "[";
  for (std::size_t k = 0; k < g.members.size(); ++k) {
    const IdentifyHypothesis& h = g.members[k];
    const auto inv = detail::printed_from(h);
    s += std::string(k ? "," : "") + "{\"convention\":" + json_string(h.convention.name()) +
         ",\"frame\":\"" + (h.convention.is_intrinsic() ? "intrinsic" : "extrinsic") +
         "\",\"printed\":[" + std::to_string(inv[0] + 1) + "," + std::to_string(inv[1] + 1) + "," +
         std::to_string(inv[2] + 1) + "],\"units\":\"" +
         (h.unit == AngleUnit::degrees ? "deg" : "rad") +
         "\",\"transposed\":" + (h.transposed ? "true" : "false");
    if (kind == SampleKind::quaternion)
      s += std::string(",\"quaternion_order\":\"") +
           (h.quaternion_order == QuaternionOrder::wxyz ? "wxyz" : "xyzw") + "\",\"product\":\"" +
           (h.jpl ? "jpl" : "hamilton") + "\"";
    s += ",\"description\":" + json_string(describe(h, kind)) + "}";
  }
  return s + "]";
}

std::string group_json(const IdentifyGroup& g, SampleKind kind, bool details) {
  std::string s = "{\"residual\":" + json_number(g.residual) +
                  ",\"worst_ratio\":" + json_number(g.worst_ratio) +
                  ",\"fits\":" + (g.fits ? "true" : "false") + ",\"residuals\":[";
  for (std::size_t i = 0; i < g.residuals.size(); ++i)
    s += (i ? "," : "") + json_number(g.residuals[i]);
  s += "],\"members\":" + members_json(g, kind);
  if (details) {
    s += ",\"named_software\":[";
    const auto names = named_software(g, kind);
    for (std::size_t i = 0; i < names.size(); ++i) s += (i ? "," : "") + json_string(names[i]);
    s += "],\"calls\":[";
    const auto calls = reproducing_calls(g, kind);
    for (std::size_t i = 0; i < calls.size(); ++i)
      s += std::string(i ? "," : "") + "{\"library\":" + json_string(calls[i].library) +
           ",\"code\":" + json_string(calls[i].code) + "}";
    s += "]";
  }
  return s + "}";
}

std::string result_json(const IdentifyResult& r) {
  std::string s = std::string("{\"kind\":\"") +
                  (r.kind == SampleKind::matrix ? "matrix" : "quaternion") +
                  "\",\"samples\":" + std::to_string(r.samples.size()) +
                  ",\"matched\":" + (r.matched() ? "true" : "false") +
                  ",\"best_residual\":" + json_number(r.best_residual()) + ",\"groups\":[";
  for (std::size_t i = 0; i < r.groups.size(); ++i)
    s += (i ? "," : "") + group_json(r.groups[i], r.kind, true);
  s += "],\"nearest\":[";
  for (std::size_t i = 0; i < r.nearest.size(); ++i)
    s += (i ? "," : "") + group_json(r.nearest[i], r.kind, false);
  s += "],\"sample_reports\":[";
  for (std::size_t i = 0; i < r.samples.size(); ++i) {
    const auto& p = r.samples[i];
    s += std::string(i ? "," : "") + "{\"sample\":" + std::to_string(i + 1) +
         ",\"rotation_angle\":" + json_number(p.rotation_angle) +
         ",\"tolerance\":" + json_number(p.tolerance) +
         ",\"fitting_alone\":" + std::to_string(p.fitting_alone) + ",\"degenerate\":[";
    const auto f = degeneracy_names(p.flags);
    for (std::size_t k = 0; k < f.size(); ++k) s += (k ? "," : "") + json_string(f[k]);
    s += "]}";
  }
  s += "],\"advice\":[";
  for (std::size_t i = 0; i < r.advice.size(); ++i) s += (i ? "," : "") + json_string(r.advice[i]);
  return s + "]}\n";
}

std::string result_text(const IdentifyResult& r) {
  const SampleKind kind = r.kind;
  std::string s;
  const std::size_t n = r.samples.size();
  s += std::to_string(n) + (n == 1 ? " sample" : " samples") + " (" +
       (kind == SampleKind::matrix ? "matrix" : "quaternion") + "), " +
       (kind == SampleKind::matrix ? "576 hypotheses in 288 groups"
                                   : "2304 hypotheses in 576 groups") +
       "\n";
  if (!r.matched()) {
    s += "no match: no hypothesis reproduces the sample" + std::string(n == 1 ? "" : "s") +
         " within the tolerance (best residual " + format_double(r.best_residual(), 3) + " rad";
    if (!r.nearest.empty())
      s += ", " + format_double(r.nearest.front().worst_ratio, 3) + " x the tolerance, by " +
           describe(r.nearest.front().members.front(), kind);
    s += ").\n  Check that the angles and the rotation belong together, or give --tol if the "
         "numbers "
         "were rounded more than they show.\n";
  } else {
    s += "fits: " + std::to_string(r.groups.size()) +
         (r.groups.size() == 1 ? " group" : " groups") +
         " (each group: readings that no data can tell apart), best first\n";
    for (std::size_t i = 0; i < r.groups.size() && i < kTextGroups; ++i) {
      const IdentifyGroup& g = r.groups[i];
      s += "\n" + std::to_string(i + 1) + ". residual " + format_double(g.residual, 3) + " rad (" +
           format_double(g.worst_ratio, 2) + " x tolerance)\n";
      for (std::size_t k = 0; k < g.members.size(); ++k)
        s += std::string(k ? "   = " : "   ") + describe(g.members[k], kind) + "\n";
      const auto names = named_software(g, kind);
      for (const auto& name : names) s += "   software: " + name + "\n";
      for (const auto& c : reproducing_calls(g, kind)) {
        std::string code = c.code;
        for (std::size_t p = code.find('\n'); p != std::string::npos; p = code.find('\n', p + 1))
          code.replace(p, 1, "\n      ");
        s += "   " + c.library + ":\n      " + code + "\n";
      }
    }
    if (r.groups.size() > kTextGroups)
      s += "\n... and " + std::to_string(r.groups.size() - kTextGroups) +
           " more groups (--format json lists all)\n";
  }
  s += "\nsamples:\n";
  for (std::size_t i = 0; i < n; ++i) {
    const auto& p = r.samples[i];
    s += "  " + std::to_string(i + 1) + ": rotation angle " +
         format_double(p.rotation_angle * 180 / kPi<double>, 6) + " deg, tolerance " +
         format_double(p.tolerance, 3) + " rad, fits " + std::to_string(p.fitting_alone) +
         (p.fitting_alone == 1 ? " group" : " groups") + " alone";
    if (p.degenerate()) s += "; degenerate: " + flag_text(p.flags);
    s += "\n";
  }
  if (!r.advice.empty()) {
    s += "to separate the remaining groups, add:\n";
    for (const auto& a : r.advice) s += "  - " + a + "\n";
  }
  return s;
}

/// --frames: the changes of frames under which something fits, after the plain answer.
std::string frames_text(const IdentifyFramesResult& fr) {
  std::string s = "\nframe changes: " + std::to_string(fr.changes_tried) + " tried, " +
                  std::to_string(fr.matches.size()) + " fit" +
                  (fr.matches.empty() ? "" : ", best first") + " (docs/frames.md)\n";
  for (std::size_t i = 0; i < fr.matches.size() && i < kTextGroups; ++i) {
    const IdentifyFrameMatch& m = fr.matches[i];
    const IdentifyGroup& g = m.result.groups.front();
    s += "  " + std::to_string(i + 1) + ". after " + m.change.from + " -> " + m.change.to +
         ": residual " + format_double(g.residual, 3) + " rad, " +
         describe(g.members.front(), m.result.kind) +
         (m.result.groups.size() > 1
              ? " (and " + std::to_string(m.result.groups.size() - 1) + " more groups)"
              : "") +
         "\n";
  }
  if (fr.matches.size() > kTextGroups)
    s += "  ... and " + std::to_string(fr.matches.size() - kTextGroups) +
         " more (--format json lists all)\n";
  return s;
}

std::string frames_json(const IdentifyFramesResult& fr) {
  const auto strip = [](std::string j) {
    if (!j.empty() && j.back() == '\n') j.pop_back();
    return j;
  };
  std::string s = "{\"plain\":" + strip(result_json(fr.plain)) +
                  ",\"changes_tried\":" + std::to_string(fr.changes_tried) + ",\"frames\":[";
  for (std::size_t i = 0; i < fr.matches.size(); ++i)
    s += std::string(i ? "," : "") + "{\"from\":" + json_string(fr.matches[i].change.from) +
         ",\"to\":" + json_string(fr.matches[i].change.to) +
         ",\"result\":" + strip(result_json(fr.matches[i].result)) + "}";
  return s + "]}\n";
}

}  // namespace

int run_identify(int argc, char** argv) {
  // --rotation REP takes the numbers that follow it and --angles the numbers that follow it, so
  // both are collected here (negative numbers would read as options to CLI11); the rest of the
  // command line goes to CLI11.
  IdentifyArgs a;
  std::vector<std::string> rest;
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--rotation" && i + 1 < argc) {
      a.rotation = argv[++i];
      while (i + 1 < argc && (is_number(argv[i + 1]) ||
                              std::string_view(argv[i + 1]).find(',') != std::string_view::npos))
        a.rotation_values.push_back(argv[++i]);
    } else if (arg == "--angles") {
      a.have_angles = true;
      while (i + 1 < argc && (is_number(argv[i + 1]) ||
                              std::string_view(argv[i + 1]).find(',') != std::string_view::npos))
        a.angle_values.push_back(argv[++i]);
    } else {
      rest.push_back(arg);
    }
  }
  CLI::App app{
      "Which convention is this? Finds the Euler convention, angle order, unit, transpose (and "
      "quaternion layout) under which the printed angles reproduce the rotation."};
  app.name("gimbal identify");
  std::string format = "text", unit = "any", frame = "any", transposed = "any", product = "any";
  app.add_option(
         "--rotation", a.rotation,
         "REP of the given rotation, followed by its numbers (none: rows from stdin). matrix, "
         "quat (component order unknown: both tried), quat:wxyz, quat:xyzw, euler:SEQ, axisangle, "
         "rotvec")
      ->type_name("REP VALUES...");
  app.add_flag("--angles", a.have_angles, "followed by the three numbers the other program printed")
      ->type_name("A B C");
  app.add_flag("--rotation-deg", a.rotation_deg,
               "the angles inside --rotation (euler:SEQ, axisangle, rotvec) are degrees");
  app.add_option("--format", format, "text (default) or json")
      ->check(CLI::IsMember({"text", "json"}));
  app.add_option("--unit", unit, "what is known of the printed angles' unit")
      ->check(CLI::IsMember({"any", "rad", "deg"}));
  app.add_option("--frame", frame, "known frame")
      ->check(CLI::IsMember({"any", "intrinsic", "extrinsic"}));
  app.add_option("--transposed", transposed,
                 "known: the angles describe the rotation (no) or its transpose (yes)")
      ->check(CLI::IsMember({"any", "no", "yes"}));
  app.add_option("--product", product, "quaternion product, if known")
      ->check(CLI::IsMember({"any", "hamilton", "jpl"}));
  app.add_flag("--letter-order", a.letter_order,
               "the angles are printed in the order of the convention's letters");
  bool frames = false, all_frames = false;
  app.add_flag("--frames", frames,
               "also try the rotation rewritten between frame presets before it was printed "
               "(ENU:FLU, NED:FRD, Unity, Unreal, ...; docs/frames.md)");
  app.add_flag("--all-frames", all_frames,
               "as --frames, with every signed axis permutation of world and body (1151 changes)");
  app.add_option("--tol", a.tolerance,
                 "tolerance in radians (default: from the digits printed, at least 1e-9)")
      ->check(CLI::NonNegativeNumber);
  app.footer(
      "\nExamples:\n"
      "  gimbal identify --rotation quat:xyzw 0.0381 0.1893 0.2393 0.9515 --angles 0.1745 0.3491 "
      "0.5236\n"
      "  gimbal identify --rotation matrix 0.8138 -0.4410 0.3785 0.4698 0.8826 0.0180 -0.3420 "
      "0.1632 0.9254 "
      "--angles 30 20 10\n"
      "  gimbal identify --rotation quat --format json < samples.csv   # rows: 4 numbers, then 3 "
      "angles\n"
      "Exit status: 0 some hypothesis fits, 4 none fits, 1 bad input, 2 usage error. "
      "docs/identify.md.\n");
  std::vector<std::string> reversed(rest.rbegin(), rest.rend());
  try {
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    const int status = app.exit(e);
    return status == 0 ? kExitOk : kExitUsage;
  }
  const auto rep = parse_rep(a.rotation);
  if (!rep) {
    std::fprintf(stderr, "gimbal: unknown REP for --rotation: \"%s\"\n%s", a.rotation.c_str(),
                 rep_help().c_str());
    return kExitBadInput;
  }
  // `quat` without an order: both orders are hypotheses; quat:wxyz / quat:xyzw fix it.
  const bool quat_any = a.rotation == "quat";
  IdentifyOptions o;
  if (unit != "any") o.unit = unit == "deg" ? AngleUnit::degrees : AngleUnit::radians;
  if (frame != "any") o.frame = frame == "intrinsic" ? Frame::intrinsic : Frame::extrinsic;
  if (transposed != "any") o.transposed = transposed == "yes";
  if (product != "any") o.jpl = product == "jpl";
  if (a.letter_order) o.letter_order = true;
  if (a.tolerance >= 0) o.tolerance = a.tolerance;
  if (!quat_any && rep->kind == RepKind::quat_wxyz) o.quaternion_order = QuaternionOrder::wxyz;
  if (!quat_any && rep->kind == RepKind::quat_xyzw) o.quaternion_order = QuaternionOrder::xyzw;

  std::vector<IdentifySample> samples;
  if (!a.rotation_values.empty() || !a.angle_values.empty()) {
    if (!a.have_angles || a.angle_values.empty()) {
      std::fprintf(
          stderr,
          "gimbal: --angles A B C is missing (the three numbers the other program printed)\n");
      return kExitUsage;
    }
    std::vector<std::string> values = a.rotation_values;
    values.insert(values.end(), a.angle_values.begin(), a.angle_values.end());
    const JoinedValues joined = join_values(values);
    IdentifySample s;
    std::size_t column = 0;
    const std::string problem = read_sample(joined.row, *rep, a, s, column);
    if (!problem.empty()) {
      const std::string where =
          problem == "skip" || column == 0 ? "" : joined.where(column, values);
      std::fprintf(stderr, "gimbal: %s%s%s\n", where.c_str(), where.empty() ? "" : ": ",
                   problem == "skip" ? "no numbers given" : problem.c_str());
      return kExitBadInput;
    }
    samples.push_back(s);
  } else {
    if (isatty(STDIN_FILENO))
      std::fprintf(
          stderr,
          "gimbal: reading samples from standard input, one per row: %zu numbers of %s, then 3 "
          "angles (Ctrl-D ends)\n",
          value_count(rep->kind), rep->spelling.c_str());
    std::string input;
    char buf[65536];
    for (std::size_t got; (got = std::fread(buf, 1, sizeof buf, stdin)) > 0;)
      input.append(buf, got);
    std::size_t line = 0, start = 0;
    while (start < input.size()) {
      std::size_t end = input.find('\n', start);
      if (end == std::string::npos) end = input.size();
      ++line;
      IdentifySample s;
      std::size_t column = 0;
      const std::string problem =
          read_sample(std::string_view(input).substr(start, end - start), *rep, a, s, column);
      start = end + 1;
      if (problem == "skip") continue;
      if (!problem.empty()) {
        std::fprintf(stderr, "gimbal: row %zu%s: %s\n", line,
                     column ? (", column " + std::to_string(column)).c_str() : "", problem.c_str());
        return kExitBadInput;
      }
      samples.push_back(s);
    }
    if (samples.empty()) {
      std::fprintf(stderr, "gimbal: no samples on standard input\n");
      return kExitBadInput;
    }
  }
  if (frames || all_frames) {
    const IdentifyFramesResult fr = identify_frames(samples, o, all_frames);
    if (fr.plain.status != IdentifyStatus::ok) {
      std::fprintf(stderr, "gimbal: %s\n", fr.plain.message.c_str());
      return kExitBadInput;
    }
    const std::string out =
        format == "json" ? frames_json(fr) : result_text(fr.plain) + frames_text(fr);
    std::fwrite(out.data(), 1, out.size(), stdout);
    return fr.matched() ? kExitOk : kExitNoMatch;
  }
  const IdentifyResult r = identify(samples, o);
  if (r.status != IdentifyStatus::ok) {
    std::fprintf(stderr, "gimbal: %s\n", r.message.c_str());
    return kExitBadInput;
  }
  const std::string out = format == "json" ? result_json(r) : result_text(r);
  std::fwrite(out.data(), 1, out.size(), stdout);
  return r.matched() ? kExitOk : kExitNoMatch;
}

}  // namespace gimbal::cli

// gimbal: convert, inspect and stream rotations (docs/cli.md).

#include <CLI/CLI.hpp>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <iterator>
#include <string>
#include <vector>

#include "commands.hpp"
#include "pose_commands.hpp"
#include "series_log.hpp"

namespace {

using namespace gimbal::cli;

const char* const kConvertExamples =
    "Examples:\n"
    "  gimbal convert --from euler:ZYX --to matrix --deg 30 20 10\n"
    "  gimbal convert --from matrix --deg 0 -1 0 1 0 0 0 0 1        # every representation\n"
    "  gimbal convert --from quat:xyzw --to euler:zyx --deg 0 0 0.3826834 0.9238795 --tol 1e-6\n"
    "  gimbal convert --from euler:rpy --to quat --format json --deg 10 20 30\n"
    "  gimbal convert --from matrix --to euler:ZYX < poses.txt > angles.csv   # one row per row\n"
    "  gimbal convert --from matrix --to rotvec --on-error skip --orthonormalize < noisy.csv\n"
    "  gimbal convert --from quat:xyzw --to euler:rpy --deg --columns qx,qy,qz,qw --keep-rest \\\n"
    "      --continuous < imu.csv        # a log with a header: t,qx,qy,qz,qw -> t,roll_deg,...\n"
    "VALUES: the numbers of one rotation (spaces or commas; [[...]], NumPy and MATLAB arrays "
    "too).\n"
    "Without VALUES, rows are read from standard input: numbers separated by spaces, tabs or\n"
    "commas; blank lines and # comments skipped; a first line that is not numbers is a header;\n"
    "one output row per input row: csv with --to, json (every representation) without.\n"
    "Exit status: 0 ok, 1 bad input (message names row, column and problem), 2 usage error.\n";

/// Whether `a` is a number as the row parser reads it (NaN and infinity included, so that
/// they reach the parser and get its message).
bool is_number(const std::string& a) {
  double v = 0;
  const char* first = a.data() + (a.size() > 1 && a[0] == '+' ? 1 : 0);
  const auto r = std::from_chars(first, a.data() + a.size(), v);
  return r.ptr == a.data() + a.size() &&
         (r.ec == std::errc() || r.ec == std::errc::result_out_of_range);
}

/// CLI11 reads "-.5", "-inf" or "-nan" as option names. So every argument after the command
/// name that is not an option or an option's value (numbers, and words such as "x" that the
/// row parser will reject with a message) is moved, in order, behind a "--", where CLI11 takes
/// everything as VALUES. Values keep their relative order; options their positions.
std::vector<std::string> normalise_arguments(int argc, char** argv) {
  static const char* const kTakesValue[] = {"--from", "--to",         "--format", "--on-error",
                                            "--tol",  "--lock-split", "--digits", "--columns",
                                            "--keep", "--noise",      "--time",   "--at",
                                            "--rate", "--method",     "--frame",  "--pose"};
  std::vector<std::string> kept, values;
  bool have_command = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--") {
      values.insert(values.end(), argv + i + 1, argv + argc);
      break;
    }
    const bool takes_value =
        std::find(std::begin(kTakesValue), std::end(kTakesValue), a) != std::end(kTakesValue) ||
        is_frame_option(a);
    if (a == "--previous") {  // three angles, which may be negative
      kept.push_back(a);
      for (int k = 0; k < 3 && i + 1 < argc; ++k) kept.push_back(argv[++i]);
    } else if (takes_value && i + 1 < argc) {
      kept.push_back(a);
      kept.push_back(argv[++i]);
    } else if (is_number(a) || (have_command && !a.empty() && a[0] != '-')) {
      values.push_back(a);
    } else {
      if (!a.empty() && a[0] != '-') have_command = true;
      kept.push_back(a);
    }
  }
  if (!values.empty()) {
    kept.push_back("--");
    kept.insert(kept.end(), values.begin(), values.end());
  }
  return kept;
}

/// CLI11's message with the tool's prefix, and without the "--" that normalise_arguments
/// inserted (the user never typed it).
std::string failure_message(const CLI::App* app, const CLI::Error& e) {
  std::string what = e.what();
  for (std::size_t at; (at = what.find(" -- ")) != std::string::npos ||
                       (at = what.find(": --\n")) != std::string::npos;)
    what.erase(at + 1, 3);
  if (what.size() >= 3 && what.compare(what.size() - 3, 3, " --") == 0) what.erase(what.size() - 3);
  // CLI11 was given the arguments reversed: list unexpected ones in the order typed.
  const std::string unexpected = "were not expected: ";
  if (const std::size_t at = what.find(unexpected); at != std::string::npos) {
    std::vector<std::string> words;
    std::string word;
    for (std::size_t i = at + unexpected.size(); i <= what.size(); ++i) {
      if (i == what.size() || what[i] == ' ') {
        if (!word.empty()) words.insert(words.begin(), word);
        word.clear();
      } else {
        word += what[i];
      }
    }
    what.erase(at + unexpected.size());
    for (std::size_t i = 0; i < words.size(); ++i) what += (i ? " " : "") + words[i];
  }
  std::string s = "gimbal: " + what + "\n";
  s += "Run 'gimbal " + std::string(app->get_name() == "gimbal" ? "" : app->get_name() + " ") +
       "--help' for more information.\n";
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "gimbal: convert, inspect and stream 3D rotations (Euler angles in all 24 "
      "conventions, matrices, quaternions, axis-angle, rotation vectors)."};
  app.name("gimbal");
  app.set_version_flag("--version", "gimbal " GIMBAL_VERSION);
  app.require_subcommand(1);
  app.failure_message(failure_message);
  app.footer(
      "\n" + rep_help() + "\n" + kConvertExamples +
      "  gimbal check 1 0 0 0 1 0 0 0 -1       # not a rotation: a reflection\n"
      "  gimbal conventions                    # the 24 conventions and the presets\n"
      "  gimbal demo                           # a guided tour of the seed's example\n"
      "\n`gimbal COMMAND --help` has the options of each command; docs/cli.md the full reference.");

  std::string format = "text", check_format = "text", on_error = "stop", split = "third";

  ConvertArgs c;
  bool header = false, no_header = false;
  auto* convert =
      app.add_subcommand("convert", "Convert one rotation (VALUES) or a stream of rows (stdin).");
  convert->add_option("--from", c.from, "Input representation REP (see below)")
      ->required()
      ->type_name("REP");
  convert->add_option("--to", c.to, "Output representation REP; without it, every representation")
      ->type_name("REP");
  convert->add_flag("--deg", c.degrees,
                    "Every angle read and written is in degrees (default radians)");
  auto* fmt =
      convert
          ->add_option("--format", format,
                       "text (default for one rotation), csv (default for a stream with --to),\n"
                       "json (default for a stream without --to: every representation)")
          ->check(CLI::IsMember({"text", "csv", "json"}));
  convert
      ->add_option("--on-error", on_error,
                   "Stream mode, a bad row: stop (default), skip it, or write a row of NaN in its\n"
                   "place (nan: output line N is input line N); each reported on stderr")
      ->check(CLI::IsMember({"stop", "skip", "nan"}));
  convert->add_flag("--orthonormalize", c.input.orthonormalize,
                    "Replace an input beyond --tol (det > 0) by the nearest rotation, a non-unit\n"
                    "quaternion by its normalisation, saying so on stderr; never a reflection");
  auto* tol =
      convert
          ->add_option(
              "--tol", c.input.tolerance,
              "Input tolerance: max |M^T M - I| and |det M - 1| of a matrix, | |q| - 1 | of a\n"
              "quaternion; within it the input is used (a quaternion normalised); with\n"
              "--continuous every output reproduces its input within it (rotation angle)")
          ->capture_default_str()
          ->check(CLI::PositiveNumber);
  convert
      ->add_option("--lock-split", split,
                   "At gimbal lock set the third angle (default) or the first angle to 0")
      ->check(CLI::IsMember({"third", "first"}));
  convert->add_flag(
      "--alternate", c.euler.alternate,
      "csv/text stream output of Euler angles: the second solution instead of the first");
  auto* digits =
      convert
          ->add_option(
              "--digits", c.digits,
              "Significant digits of the numbers written (text default 15; csv and json default:\n"
              "the shortest form that reads back as the same double)")
          ->capture_default_str()
          ->check(CLI::Range(1, 17));
  auto* header_flag = convert->add_flag(
      "--header", header,
      "Stream mode: the first line is a header (default: detected, a line of no numbers);\n"
      "a leading '#' is dropped");
  convert->add_flag("--no-header", no_header, "Stream mode: the first line is data")
      ->excludes(header_flag);
  convert
      ->add_option("--columns", c.table.columns,
                   "Stream mode: the input columns, by header name or 1-based index (qx,qy,qz,qw)")
      ->delimiter(',')
      ->type_name("COLS");
  convert
      ->add_option("--keep", c.table.keep,
                   "Stream mode: columns written unchanged before the converted ones (t,frame)")
      ->delimiter(',')
      ->type_name("COLS");
  convert->add_flag("--keep-rest", c.table.keep_rest,
                    "Stream mode: keep every column not in --columns");
  convert->add_flag(
      "--continuous", c.continuous,
      "Stream mode: Euler angles nearest to the previous row's (no jumps at +-180 deg or\n"
      "through gimbal lock, also on noisy data: near the pole the split nearest the previous\n"
      "row's within --noise and a given --tol), quaternions with the previous row's sign.\n"
      "With --tol or --noise a file on stdin (< FILE) is one series: rows at lock before the\n"
      "first row that determines the split take it from it; a pipe is streamed (causal rule)");
  convert
      ->add_option("--previous", c.previous,
                   "With --continuous: the Euler angles the series starts from")
      ->expected(3)
      ->type_name("A B C");
  convert
      ->add_option(
          "--noise", c.noise,
          "With --continuous: how far (rotation angle, radians) an input may be from the true\n"
          "orientation; near gimbal lock the split is held within it (default: estimated\n"
          "from each matrix's own defect; give it for quaternion logs, whose noise the\n"
          "normalisation hides: 6-10x the components' noise)")
      ->check(CLI::NonNegativeNumber);
  add_frame_options(*convert, c.frames);
  convert->add_option("VALUES", c.values, "Numbers of one rotation; none: read rows from stdin");
  convert->footer("\n" + rep_help() + "\n" + kConvertExamples);

  CheckArgs k;
  std::string check_on_error = "stop";
  bool check_header = false, check_no_header = false;
  auto* check = app.add_subcommand(
      "check",
      "Is this 3x3 matrix a rotation (--from POSE: this pose a rigid transform)? If not, why "
      "not; the nearest one.");
  check
      ->add_option("--from", k.from,
                   "matrix (default: 9 numbers, a 3x3 matrix) or a POSE: matrix4, pose:xyz+REP,\n"
                   "dualquat, twist (docs/cli.md, \"Poses\")")
      ->type_name("REP");
  check->add_option("--tol", k.tolerance, "Tolerance on max |M^T M - I| and |det M - 1|")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  check
      ->add_option("--on-error", check_on_error,
                   "An unreadable row: stop (default), skip it, or nan (report it as unreadable\n"
                   "in the output too); a row that is read is always reported")
      ->check(CLI::IsMember({"stop", "skip", "nan"}));
  auto* check_header_flag =
      check->add_flag("--header", check_header, "The first line is a header (default: detected)");
  check->add_flag("--no-header", check_no_header, "The first line is data")
      ->excludes(check_header_flag);
  check->add_option("--columns", k.table.columns, "The input columns, by header name or index")
      ->delimiter(',')
      ->type_name("COLS");
  check
      ->add_option("--keep", k.table.keep,
                   "Columns shown with each report (text: row 3 (t=0.5): ...; json: keep)")
      ->delimiter(',')
      ->type_name("COLS");
  check->add_flag("--keep-rest", k.table.keep_rest, "Keep every column not in --columns");
  check->add_option("--format", check_format, "text (default) or json")
      ->check(CLI::IsMember({"text", "json"}));
  check->add_option("--digits", k.digits, "Significant digits of text output")
      ->capture_default_str()
      ->check(CLI::Range(1, 17));
  check->add_option("VALUES", k.values,
                    "r11 r12 r13 r21 r22 r23 r31 r32 r33 (or the POSE's numbers); none: rows "
                    "from stdin");
  check->footer(
      "\nExamples:\n  gimbal check 1 0 0 0 1 0 0 0 -1\n  gimbal check --tol 1e-6 < matrices.txt\n"
      "  gimbal check --from matrix4 0 -1 0 1 1 0 0 2 0 0 1 3 0 0 0 1\n"
      "  gimbal check --from matrix4 --keep t --format json < transforms.csv\n"
      "Exit status: 0 every matrix is a rotation (every pose a rigid transform), 3 some is not,\n"
      "1 bad input (unreadable: row and column named), 2 usage error.\n"
      "NaN and infinite entries are read here and reported as the defect.\n");

  // The series commands (resample.cpp, rates.cpp): a log with a time column.
  ResampleArgs rs;
  RatesArgs rt;
  std::string series_format[2] = {"csv", "csv"};
  bool series_header[2] = {false, false}, series_no_header[2] = {false, false};
  const auto series_options = [&](CLI::App* sub, SeriesLogArgs& l, int i) {
    sub->add_option("--from", l.from, "Representation REP of the rotation columns")
        ->required()
        ->type_name("REP");
    sub->add_option("--time", l.time,
                    "The time column, by header name or 1-based index (default 1)")
        ->type_name("COL");
    sub->add_option(
           "--columns", l.table.columns,
           "The rotation's columns, by name or index (default: the columns after the time)")
        ->delimiter(',')
        ->type_name("COLS");
    sub->add_flag("--deg", l.degrees, "Angles read and written in degrees (rates in deg/s)");
    sub->add_option("--tol", l.input.tolerance, "Input tolerance (as convert)")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    sub->add_flag("--orthonormalize", l.input.orthonormalize,
                  "Repair inputs beyond --tol (as convert)");
    auto* h = sub->add_flag("--header", series_header[i],
                            "The first line is a header (default: detected)");
    sub->add_flag("--no-header", series_no_header[i], "The first line is data")->excludes(h);
    sub->add_option("--format", series_format[i], "csv (default) or text (blank separated)")
        ->check(CLI::IsMember({"csv", "text"}));
    sub->add_option("--digits", l.digits, "Significant digits (default: shortest round trip)")
        ->check(CLI::Range(1, 17));
  };
  auto* resample = app.add_subcommand(
      "resample", "Resample a timed log of rotations at new times (spline or slerp).");
  series_options(resample, rs.log, 0);
  resample->add_option("--to", rs.to, "Output REP (default: the input's)")->type_name("REP");
  auto* at =
      resample->add_option("--at", rs.at, "File of new times, one per line")->type_name("FILE");
  resample->add_option("--rate", rs.rate, "New sample rate in Hz, from the first time")
      ->check(CLI::PositiveNumber)
      ->excludes(at);
  resample
      ->add_option("--method", rs.method,
                   "spline (default: continuous rate and acceleration) or slerp")
      ->check(CLI::IsMember({"spline", "slerp"}));
  resample->footer(
      "\nExamples:\n  gimbal resample --from quat:xyzw --rate 200 < log50hz.csv   # t,qx,qy,qz,qw\n"
      "  gimbal resample --from euler:rpy --deg --time t --columns roll,pitch,yaw --at times.txt < "
      "log.csv\n"
      "Exit status: 0 ok, 1 bad input (row and column named), 2 usage error.\n");
  auto* rates =
      app.add_subcommand("rates", "Angular velocity per row of a timed log of rotations.");
  series_options(rates, rt.log, 1);
  rates->add_option("--frame", rt.frame, "body (default: what a gyro measures) or world")
      ->check(CLI::IsMember({"body", "world"}));
  rates->add_option("--keep", rt.log.table.keep, "Columns written unchanged before the rates")
      ->delimiter(',')
      ->type_name("COLS");
  rates->add_flag("--keep-rest", rt.log.table.keep_rest, "Keep every column not read");
  rates->footer(
      "\nExamples:\n  gimbal rates --from quat:xyzw --keep t < pose.csv      # t,qx,qy,qz,qw -> "
      "t,wx_rad_s,...\n"
      "  gimbal rates --from matrix --frame world --deg < log.txt\n"
      "Exit status: 0 ok, 1 bad input (row and column named), 2 usage error.\n");

  PoseCommandArgs poses;  // apply, compose, inverse (pose_commands.cpp)
  add_pose_commands(app, poses);

  auto* conventions =
      app.add_subcommand("conventions", "List the 24 Euler conventions and the presets.");
  auto* demo = app.add_subcommand("demo", "A guided tour of the seed document's worked example.");
  auto* frames =
      app.add_subcommand("frames", "List the frame presets (ENU, FLU, Unity, ...) and ecosystems.");
  app.add_subcommand(
      "identify",
      "Which convention is this? The conventions that turn a rotation into the printed angles.");

  // An unknown command: say so and list the commands (CLI11 would call it an extra argument).
  if (argc > 1 && argv[1][0] != '-') {
    bool known = false;
    std::string names;
    for (const CLI::App* sub : app.get_subcommands({})) {
      known |= sub->get_name() == argv[1];
      names += (names.empty() ? "" : ", ") + sub->get_name();
    }
    if (!known) {
      std::fprintf(stderr,
                   "gimbal: unknown command '%s'; the commands are: %s\nRun 'gimbal --help' for "
                   "more information.\n",
                   argv[1], names.c_str());
      return kExitUsage;
    }
  }

  if (argc > 1 && std::string(argv[1]) == "identify") return run_identify(argc, argv);

  const std::vector<std::string> args = normalise_arguments(argc, argv);
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them reversed
  try {
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    const int status = app.exit(e);
    return status == 0 ? kExitOk : kExitUsage;
  }
  c.format_given = fmt->count() > 0;
  c.tol_given = tol->count() > 0;
  c.digits_given = digits->count() > 0;
  c.input.degrees = c.degrees;
  c.format = format == "csv" ? Format::csv : format == "json" ? Format::json : Format::text;
  c.on_error = on_error == "skip"  ? OnError::skip
               : on_error == "nan" ? OnError::nan
                                   : OnError::stop;
  c.table.header = header ? HeaderMode::yes : no_header ? HeaderMode::no : HeaderMode::detect;
  c.euler.split = split == "first" ? gimbal::LockSplit::first_zero : gimbal::LockSplit::third_zero;
  k.format = check_format == "json" ? Format::json : Format::text;
  k.on_error = check_on_error == "skip"  ? OnError::skip
               : check_on_error == "nan" ? OnError::nan
                                         : OnError::stop;
  k.table.header = check_header      ? HeaderMode::yes
                   : check_no_header ? HeaderMode::no
                                     : HeaderMode::detect;
  for (int i = 0; i < 2; ++i) {
    SeriesLogArgs& l = i == 0 ? rs.log : rt.log;
    l.format = series_format[i] == "text" ? Format::text : Format::csv;
    l.table.header = series_header[i]      ? HeaderMode::yes
                     : series_no_header[i] ? HeaderMode::no
                                           : HeaderMode::detect;
  }
  if (*resample) {
    if (rs.at.empty() && !(rs.rate > 0)) {
      std::fprintf(stderr, "gimbal: resample needs --at FILE or --rate HZ\n");
      return kExitUsage;
    }
    return run_resample(rs);
  }
  if (*rates) return run_rates(rt);
  if (const auto status = run_pose_commands(poses)) return *status;
  if (*convert) return run_convert(c);
  if (*check) return run_check(k);
  if (*conventions) return run_conventions();
  if (*demo) return run_demo();
  if (*frames) return run_frames();
  return kExitUsage;
}

// gimbal: convert, inspect and stream rotations (docs/cli.md).

#include <CLI/CLI.hpp>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <iterator>
#include <string>
#include <vector>

#include "commands.hpp"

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
    "VALUES: the numbers of one rotation (spaces or commas). Without VALUES, rows are read\n"
    "from standard input: numbers separated by spaces, tabs or commas; blank lines and\n"
    "# comments skipped; one output row per input row (csv by default, --to needed unless json).\n"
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
  static const char* const kTakesValue[] = {"--from", "--to", "--format", "--on-error", "--tol",
                                            "--lock-split", "--digits"};
  std::vector<std::string> kept, values;
  bool have_command = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--") {
      values.insert(values.end(), argv + i + 1, argv + argc);
      break;
    }
    const bool takes_value = std::find(std::begin(kTakesValue), std::end(kTakesValue), a) != std::end(kTakesValue);
    if (takes_value && i + 1 < argc) {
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

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"gimbal: convert, inspect and stream 3D rotations (Euler angles in all 24 "
               "conventions, matrices, quaternions, axis-angle, rotation vectors)."};
  app.name("gimbal");
  app.require_subcommand(1);
  app.footer("\n" + rep_help() + "\n" + kConvertExamples +
             "  gimbal check 1 0 0 0 1 0 0 0 -1       # not a rotation: a reflection\n"
             "  gimbal conventions                    # the 24 conventions and the presets\n"
             "  gimbal demo                           # a guided tour of the seed's example\n"
             "\n`gimbal COMMAND --help` has the options of each command; docs/cli.md the full reference.");

  std::string format = "text", check_format = "text", on_error = "stop", split = "third";

  ConvertArgs c;
  auto* convert = app.add_subcommand("convert", "Convert one rotation (VALUES) or a stream of rows (stdin).");
  convert->add_option("--from", c.from, "Input representation REP (see below)")->required()->type_name("REP");
  convert->add_option("--to", c.to, "Output representation REP; without it, every representation")
      ->type_name("REP");
  convert->add_flag("--deg", c.degrees, "Every angle read and written is in degrees (default radians)");
  auto* fmt = convert->add_option("--format", format,
                                  "text (default for one rotation), csv (default for a stream), json")
                  ->check(CLI::IsMember({"text", "csv", "json"}));
  convert->add_option("--on-error", on_error,
                      "Stream mode: stop at the first bad row (default) or skip it, reported on stderr")
      ->check(CLI::IsMember({"stop", "skip"}));
  convert->add_flag("--orthonormalize", c.input.orthonormalize,
                    "Replace a matrix that is not a rotation by the nearest rotation (and a non-unit "
                    "quaternion by its normalisation), saying so on stderr");
  convert->add_option("--tol", c.input.tolerance,
                      "Tolerance of the rotation test: max |M^T M - I|, |det M - 1|, | |q| - 1 |")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  convert->add_option("--lock-split", split,
                      "At gimbal lock set the third angle (default) or the first angle to 0")
      ->check(CLI::IsMember({"third", "first"}));
  convert->add_flag("--alternate", c.euler.alternate,
                    "csv/text stream output of Euler angles: the second solution instead of the first");
  convert->add_option("--digits", c.digits,
                      "Significant digits of text output for one rotation (csv and json always write\n"
                      "the shortest form that reads back as the same double)")
      ->capture_default_str()
      ->check(CLI::Range(1, 17));
  convert->add_option("VALUES", c.values, "Numbers of one rotation; none: read rows from stdin");
  convert->footer("\n" + rep_help() + "\n" + kConvertExamples);

  CheckArgs k;
  auto* check = app.add_subcommand("check", "Is this 3x3 matrix a rotation? If not, why not; the nearest rotation.");
  check->add_option("--tol", k.tolerance, "Tolerance on max |M^T M - I| and |det M - 1|")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  check->add_option("--format", check_format, "text (default) or json")
      ->check(CLI::IsMember({"text", "json"}));
  check->add_option("--digits", k.digits, "Significant digits of text output")->capture_default_str()->check(CLI::Range(1, 17));
  check->add_option("VALUES", k.values, "r11 r12 r13 r21 r22 r23 r31 r32 r33; none: rows from stdin");
  check->footer(
      "\nExamples:\n  gimbal check 1 0 0 0 1 0 0 0 -1\n  gimbal check --tol 1e-6 < matrices.txt\n"
      "Exit status: 0 every matrix is a rotation, 3 some matrix is not, 1 bad input, 2 usage error.\n"
      "NaN and infinite entries are read here and reported as the defect.\n");

  auto* conventions = app.add_subcommand("conventions", "List the 24 Euler conventions and the presets.");
  auto* demo = app.add_subcommand("demo", "A guided tour of the seed document's worked example.");
  app.add_subcommand("identify", "Which convention is this? The conventions that turn a rotation into the printed angles.");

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
  c.input.degrees = c.degrees;
  c.format = format == "csv" ? Format::csv : format == "json" ? Format::json : Format::text;
  c.skip_errors = on_error == "skip";
  c.euler.split = split == "first" ? gimbal::LockSplit::first_zero : gimbal::LockSplit::third_zero;
  k.format = check_format == "json" ? Format::json : Format::text;
  if (*convert) return run_convert(c);
  if (*check) return run_check(k);
  if (*conventions) return run_conventions();
  if (*demo) return run_demo();
  return kExitUsage;
}

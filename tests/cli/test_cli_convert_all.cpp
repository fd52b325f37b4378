// gimbal convert on the real binary: every REP to every REP on the test rotations, against the
// library's own conversions. test_cli runs every pair in radians and, in degrees, every input
// to the angle-bearing outputs; test_cli_degrees (label slow, skipped by the sanitizer pass)
// runs every pair in degrees.

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>

#include "cli_model.hpp"
#include "cli_runner.hpp"

namespace gimbal::test {
namespace {

/// Output values agree with the library when within a few ulp of the value's magnitude
/// (or of 1); angles modulo a full turn (an angle at +-pi may come out at either end).
/// The CLI calls the same functions on the same doubles, so the differences are 0 unless a
/// compiler contracts differently in the two binaries; 8 eps leaves room for that only.
bool same_value(double got, double want, bool angle, bool deg) {
  double d = std::abs(got - want);
  if (angle) {
    const double turn = deg ? 360.0 : kTwoPi<double>;
    d = std::min(d, std::abs(d - turn));
  }
  return d <= 8 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(want));
}

/// The rotation a written row stands for, read back with the library (a round-trip identity).
Mat3d row_rotation(const TestRep& rep, const std::vector<double>& v, bool deg) {
  return model_read(rep, v, deg).R;
}

class ConvertAll : public ::testing::TestWithParam<std::string> {};

// For one input REP: every output REP, radians and degrees, on all test rotations streamed
// through stdin as csv. Checks (1) each number against the library's own conversion of the
// same input, and (2) that the output is the input rotation (Frobenius <= 1e-13, loose
// enough for degrees and for the Euler split at lock, which moves the matrix by 6e-16).
TEST_P(ConvertAll, EveryOutputMatchesTheLibrary) {
  const auto reps = all_test_reps();
  const TestRep from = *std::find_if(reps.begin(), reps.end(),
                                     [&](const TestRep& r) { return r.name == GetParam(); });
  const auto rotations = test_rotations();
#ifdef GIMBAL_CLI_ALL_DEGREES
  const bool modes[] = {true};
#else
  const bool modes[] = {false, true};
#endif
  for (bool deg : modes) {
    std::string input = "# " + from.name + (deg ? " degrees\n" : " radians\n");
    std::vector<std::vector<double>> rows;
    for (const Mat3d& R : rotations) {
      rows.push_back(input_values(from, R, deg));
      input += exact_row(rows.back(), ",") + "\n";
    }
    for (const TestRep& to : reps) {
#ifndef GIMBAL_CLI_ALL_DEGREES
      const bool angle_output = to.name == "euler:ZYX" || to.name == "euler:ZXZ" ||
                                to.kind == Kind::axisangle || to.kind == Kind::rotvec ||
                                to.kind == Kind::matrix;
      if (deg && !angle_output) continue;  // all of them: test_cli_degrees
#endif
      std::vector<std::string> args{"convert", "--from",   from.name, "--to",
                                    to.name,   "--format", "csv"};
      if (deg) args.push_back("--deg");
      const CliResult r = run_cli(args, input);
      ASSERT_EQ(r.status, 0) << from.name << " -> " << to.name << ": " << r.err;
      const auto out = lines(r.out);
      ASSERT_EQ(out.size(), rows.size()) << from.name << " -> " << to.name;
      const auto slots = angle_slots(to);
      for (std::size_t i = 0; i < rows.size(); ++i) {
        bool ok = false;
        const auto got = csv_numbers(out[i], &ok);
        ASSERT_TRUE(ok) << out[i];
        const ModelRotation m = model_read(from, rows[i], deg);
        const auto want = model_write(to, m, deg);
        ASSERT_EQ(got.size(), want.size()) << out[i];
        for (std::size_t k = 0; k < got.size(); ++k)
          EXPECT_TRUE(same_value(got[k], want[k], slots[k], deg))
              << from.name << " -> " << to.name << (deg ? " --deg" : "") << " row " << i + 1
              << " value " << k + 1 << ": got " << got[k] << " want " << want[k];
        EXPECT_SAME_MATRIX(row_rotation(to, got, deg), m.R, 1e-13)
            << from.name << " -> " << to.name << (deg ? " --deg" : "") << " row " << i + 1 << ": "
            << out[i];
      }
    }
  }
}

std::vector<std::string> rep_names() {
  std::vector<std::string> names;
  for (const auto& r : all_test_reps()) names.push_back(r.name);
  return names;
}

#ifdef GIMBAL_CLI_ALL_DEGREES
#define GIMBAL_CLI_SUITE CliDegrees  // distinct test names: ctest sets labels by name
#else
#define GIMBAL_CLI_SUITE Cli
#endif
INSTANTIATE_TEST_SUITE_P(GIMBAL_CLI_SUITE, ConvertAll, ::testing::ValuesIn(rep_names()),
                         [](const ::testing::TestParamInfo<std::string>& param) {
                           std::string s = param.param;
                           for (char& c : s)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return s;
                         });

}  // namespace
}  // namespace gimbal::test

// gimbal convert --continuous on estimator output (issue 25): --tol holds orthonormal noise,
// --noise composes with it; a file on standard input is one series (the rows at lock at its
// start follow the first row that determines the split), a pipe is streamed with the causal
// rule and says so. The full bar (24 conventions, both poles, two noise levels, matrix and
// quaternion input) is test_cli_continuity_bars.cpp.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "estimator_log.hpp"

namespace gimbal::test {

// Without --tol nothing holds orthonormal noise (its defect is 0): the 1.4 rad jump.
// --noise still works and composes with --tol (the larger of the two reaches; here --tol's).
TEST(CliContinuity, WithoutTolTheNoiseJumpsAndNoiseComposes) {
  const Convention c = Convention::zyx_intrinsic();
  const Log noisy = estimator_log(c, kPi<LD> / 2, 1e-9, false, test_seed());
  const std::vector<std::string> base{"convert", "--from",    "matrix",
                                      "--to",    "euler:ZYX", "--continuous"};
  EXPECT_GE(worst_step(rows_of(run_cli(base, noisy.text).out)), 0.1);
  std::vector<std::string> both = base;
  both.insert(both.end(), {"--tol", "1e-6", "--noise", "1e-8"});
  std::vector<std::string> tol_only = base;
  tol_only.insert(tol_only.end(), {"--tol", "1e-6"});
  const CliResult r = run_cli(both, noisy.text);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = rows_of(r.out);
  EXPECT_EQ(r.out, run_cli(tol_only, noisy.text).out);  // 1e-8 reaches less than 1e-6
  EXPECT_LE(worst_step(rows), 10 * generator_step());
  EXPECT_LE(worst_excess(c, rows, noisy.rotations), 1e-6);
  // --noise alone, as before: the reach of 1e-8 holds this 1e-9 noise too.
  std::vector<std::string> noise_only = base;
  noise_only.insert(noise_only.end(), {"--noise", "1e-8"});
  const auto held = rows_of(run_cli(noise_only, noisy.text).out);
  EXPECT_LE(worst_step(held), 10 * generator_step());
  EXPECT_LE(worst_excess(c, held, noisy.rotations), 1e-8);
}

// The first row exactly at the pole (the series is noise-free), --tol given: as a file the rows
// at lock at the start take the split of the first row that determines it, so there is no jump
// (without --tol the causal rule stays, as before); through a pipe the stream keeps the causal
// rule (the first row's lock split, third angle 0), the second
// row jumps by the third angle's 0.7 rad, and a note on stderr says why and what to do.
// Pass-through columns, a header and a bad row in the look-ahead keep their places.
TEST(CliContinuity, FileStartsAtTheFirstDeterminedRowPipeIsCausal) {
  const Convention c = Convention::zyx_intrinsic();
  const Log clean = estimator_log(c, kPi<LD> / 2, 0.0, false, test_seed());
  ASSERT_TRUE(to_euler(cast_matrix<double>(clean.rotations[0]), c).gimbal_lock);
  // --tol 1e-12: a stated tolerance (the whole-series rule comes with it) whose hold is
  // negligible on this noise-free log.
  const std::vector<std::string> args{"convert",   "--from",       "matrix", "--to",
                                      "euler:ZYX", "--continuous", "--tol",  "1e-12"};
  const CliResult file = run_cli(args, clean.text);
  ASSERT_EQ(file.status, 0) << file.err;
  const auto rows = rows_of(file.out);
  EXPECT_LE(worst_step(rows), 1.01 * generator_step());
  EXPECT_LE(worst_excess(c, rows, clean.rotations), 1e-12);
  EXPECT_FALSE(contains(file.err, "on a stream")) << file.err;
  // Without --tol the file keeps the causal rule (as before): the lock split, then the jump.
  const std::vector<std::string> plain_args(args.begin(), args.end() - 2);
  EXPECT_GE(worst_step(rows_of(run_cli(plain_args, clean.text).out)), 0.1);

  std::string command = "cat | " + shell_quote(GIMBAL_CLI_BINARY);
  for (const auto& a : args) command += " " + shell_quote(a);
  const CliResult pipe = run_program("/bin/sh", {"-c", command}, clean.text);
  ASSERT_EQ(pipe.status, 0) << pipe.err;
  const auto streamed = rows_of(pipe.out);
  ASSERT_EQ(streamed.size(), rows.size());
  EXPECT_NEAR(streamed[0][2], 0.0, 1e-15);  // the lock split
  EXPECT_GE(worst_step(streamed), 0.1);
  EXPECT_TRUE(contains(pipe.err, "--continuous on a stream: row 1")) << pipe.err;
  EXPECT_TRUE(contains(pipe.err, "the causal rule")) << pipe.err;
  // Given --previous, a file is causal from it too (no look-ahead, no note).
  std::vector<std::string> with_previous = args;
  with_previous.insert(with_previous.end(), {"--previous", "0", "1.5707963267948966", "0.7"});
  const auto from_previous = rows_of(run_cli(with_previous, clean.text).out);
  EXPECT_NEAR(from_previous[0][0], 0.0, 1e-12);
  EXPECT_NEAR(from_previous[0][2], 0.7, 1e-12);
  EXPECT_LE(worst_step(from_previous), 1.01 * generator_step());

  // A log with a header, a kept time column and a bad row among the first rows: the output
  // has the header, t in place, NaN for the bad row, the others as without it.
  std::string log = "t,m00,m01,m02,m10,m11,m12,m20,m21,m22\n";
  const auto body = lines(clean.text);
  for (std::size_t k = 0; k < 40; ++k) {
    std::string row = body[k];
    std::replace(row.begin(), row.end(), ' ', ',');
    log += std::to_string(k) + "," + (k == 1 ? "1,2,3,4,5,6,7,8,9" : row) + "\n";
  }
  const CliResult kept =
      run_cli({"convert", "--from", "matrix", "--to", "euler:ZYX", "--continuous", "--tol", "1e-12",
               "--keep", "t", "--on-error", "nan"},
              log);
  ASSERT_EQ(kept.status, 0) << kept.err;
  const auto out = lines(kept.out);
  ASSERT_EQ(out.size(), 41u) << kept.out;
  EXPECT_EQ(out[0], "t,yaw_rad,pitch_rad,roll_rad");
  EXPECT_EQ(out[2], "1,nan,nan,nan");
  // Row 0 now takes its split from row 2 (row 1 is gone): within a generator step of before.
  for (std::size_t k = 0; k < 40; ++k) {
    if (k == 1) continue;
    const auto v = csv_numbers(out[k + 1]);
    ASSERT_EQ(v.size(), 4u) << out[k + 1];
    EXPECT_EQ(v[0], static_cast<double>(k));
    for (std::size_t i = 0; i < 3; ++i)
      EXPECT_NEAR(v[i + 1], rows[k][i], k == 0 ? 2 * generator_step() : 1e-12) << k;
  }
}

}  // namespace gimbal::test

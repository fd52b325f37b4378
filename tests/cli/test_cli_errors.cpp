// Bad input on the real binary: each case's message (row, column, problem) and exit status,
// --on-error skip, --orthonormalize, and matrices that are not rotations.

#include <gtest/gtest.h>

#include <limits>

#include "cli_model.hpp"
#include "cli_runner.hpp"

namespace gimbal::test {
namespace {

const std::string kIdentity = "1 0 0 0 1 0 0 0 1";

struct BadRow {
  std::string row;      // the third row of the input
  std::string message;  // what stderr must say about it
};

// Each malformed row in stream mode: status 1, the message names row 3, the column and the
// problem, and the two good rows before it were written (and are complete).
TEST(BadInput, StreamRowsNameRowColumnAndProblem) {
  const std::vector<BadRow> cases{
      {"1 0 0 0 1 0 0 0 abc", "row 3, column 17: not a number"},
      {"1 0 0 0 1 0 0 0 1.5x", "row 3, column 17: not a number"},
      {"1 0 0 0 1 0 0 0",
       "row 3, column 16: too few numbers (matrix takes 9: r11 r12 r13 r21 r22 r23 r31 r32 r33)"},
      {"1 0 0 0 1 0 0 0 1 0", "row 3, column 19: too many numbers (matrix takes 9"},
      {"1 0 0 0 1 0 0 0 nan", "row 3, column 17: NaN is not allowed"},
      {"1 0 0 0 1 0 0 0 -NaN", "row 3, column 17: NaN is not allowed"},
      {"1 0 0 0 1 0 0 0 inf", "row 3, column 17: infinity is not allowed"},
      {"1 0 0 0 1 0 0 0 -Infinity", "row 3, column 17: infinity is not allowed"},
      {"1 0 0 0 1 0 0 0 1e400", "row 3, column 17: number too large for a double"},
      {"1,0,0,,0,1,0,0,0,1", "row 3, column 7: empty field"},
      {",1,0,0,0,1,0,0,0,1", "row 3, column 1: empty field"},
      {"1,0,0,0,1,0,0,0,1,", "row 3, column 19: empty field"},
      {"1 0 0 0 1 0 0 0 -1", "row 3, columns 1-9: not a rotation: det = -1 <= 0 (a reflection"},
      {"1 0 0 0 1 0 0 0 1.001",
       "row 3, columns 1-9: not a rotation: max |M^T M - I| = 0.002, |det M - 1| = 0.001 > "
       "tolerance 1e-05; --tol 0.0021 accepts it as it is, --orthonormalize replaces it"},
  };
  for (const BadRow& c : cases) {
    const std::string in = kIdentity + "\n" + kIdentity + "\n" + c.row + "\n" + kIdentity + "\n";
    const CliResult r = run_cli({"convert", "--from", "matrix", "--to", "quat"}, in);
    EXPECT_EQ(r.status, 1) << c.row;
    EXPECT_TRUE(contains(r.err, "gimbal: " + c.message)) << c.row << "\n" << r.err;
    EXPECT_EQ(r.out, "1,0,0,0\n1,0,0,0\n") << c.row;  // rows before the error, complete
  }
}

// A quaternion that is not unit, the zero quaternion, a zero axis, a tiny number (rounds to a
// subnormal, accepted).
TEST(BadInput, QuaternionAndAxisProblems) {
  CliResult r = run_cli({"convert", "--from", "quat", "--to", "matrix"}, "0.5 0.5 0.5 0.6\n");
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.err,
                       "row 1, columns 1-4: not a unit quaternion: | |q| - 1 | = 0.0536 > "
                       "tolerance 1e-05 (norm 1.053565"))
      << r.err;
  EXPECT_TRUE(contains(r.err, "--tol 0.054 accepts it (normalised)")) << r.err;
  EXPECT_TRUE(contains(r.err, "--orthonormalize normalises it")) << r.err;
  r = run_cli({"convert", "--from", "quat:xyzw", "--to", "matrix", "0", "0", "0", "0"});
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.err, "the zero quaternion is not a rotation")) << r.err;
  r = run_cli({"convert", "--from", "axisangle", "--to", "matrix", "0", "0", "0", "1"});
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.err, "the axis is the zero vector")) << r.err;
  r = run_cli({"convert", "--from", "rotvec", "--to", "quat", "1e-400", "0", "0"});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "Quaternion w x y z (Hamilton, w >= 0):  1  0  0  0\n");
}

// VALUES on the command line: the message names the value (and the column inside it).
TEST(BadInput, CommandLineValues) {
  CliResult r = run_cli({"convert", "--from", "euler:ZYX", "--to", "quat", "0.1", "x", "0.3"});
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.err, "gimbal: value 2 (\"x\"): not a number")) << r.err;
  r = run_cli({"convert", "--from", "euler:ZYX", "--to", "quat", "0.1", "0.2"});
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.err, "too few numbers (euler:ZYX takes 3: a1(z) a2(y) a3(x))")) << r.err;
  r = run_cli({"convert", "--from", "euler:ZYX", "--to", "quat", "0.1,0.2,0.3,0.4"});
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.err, "value 1 (\"0.1,0.2,0.3,0.4\"), column 13: too many numbers"))
      << r.err;
  r = run_cli({"convert", "--from", "euler:ZYX", "--to", "quat", "0.1", "nan", "0.3"});
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.err, "value 2 (\"nan\"): NaN is not allowed")) << r.err;
  // negative numbers, also written "-.5", are values and not options
  r = run_cli({"convert", "--from", "euler:ZYX", "--to", "euler:ZYX", "--format", "csv", "-.5",
               "-0.25", "-1e-1"});
  EXPECT_EQ(r.status, 0) << r.err;
  const auto v = csv_numbers(lines(r.out).at(0));
  EXPECT_NEAR(v.at(0), -0.5, 1e-15);
  EXPECT_NEAR(v.at(1), -0.25, 1e-15);
  EXPECT_NEAR(v.at(2), -0.1, 1e-15);
}

// Unknown REPs and conventions: usage errors (status 2, like every bad option) with the list of
// valid ones.
TEST(BadInput, UnknownRep) {
  CliResult r = run_cli({"convert", "--from", "matrx", "--to", "quat", "1"});
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(contains(r.err, "unknown REP for --from: \"matrx\"")) << r.err;
  EXPECT_TRUE(contains(r.err, "quat:xyzw")) << r.err;
  r = run_cli({"convert", "--from", "matrix", "--to", "euler:ZZY"}, kIdentity);
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(contains(r.err, "unknown Euler convention for --to: \"ZZY\"")) << r.err;
  EXPECT_TRUE(contains(r.err, "XYZ XZY YXZ")) << r.err;
  // The tutorial's names are a document's, not conventions: refused like any unknown one.
  for (const std::string name : {"seed_zyx", "seed_xyz"}) {
    r = run_cli({"convert", "--from", "euler:" + name, "--to", "quat", "0", "0", "0"});
    EXPECT_EQ(r.status, 2) << name;
    EXPECT_TRUE(contains(r.err, "unknown Euler convention for --from: \"" + name + "\"")) << r.err;
    EXPECT_EQ(r.out, "") << name;
  }
}

// Usage errors: status 2.
TEST(BadInput, UsageErrorsExitTwo) {
  const std::vector<std::vector<std::string>> cases{
      {},                                               // no command
      {"rotate"},                                       // unknown command
      {"convert", "--to", "quat", "1", "0", "0", "0"},  // --from missing
      {"convert", "--from", "quat", "--bogus", "1", "0", "0", "0"},
      {"convert", "--from", "quat", "--format", "xml", "1", "0", "0", "0"},
      {"convert", "--from", "quat", "--on-error", "ignore"},
      {"convert", "--from", "quat", "--tol", "abc", "1", "0", "0", "0"},
      {"convert", "--from", "quat", "--format", "csv", "1", "0", "0", "0"},  // csv needs --to
      {"check", "--format", "csv"},
  };
  for (const auto& args : cases) {
    const CliResult r = run_cli(args, kIdentity + "\n");
    std::string joined;
    for (const auto& a : args) joined += a + " ";
    EXPECT_EQ(r.status, 2) << joined << "\n" << r.err;
    EXPECT_FALSE(r.err.empty()) << joined;
  }
}

// --on-error skip: bad rows are reported with their row numbers, the good ones converted,
// exit status 0.
TEST(OnError, SkipReportsRowsAndKeepsGoodOnes) {
  const std::string in = "0 0 0\n0 x 0\n0.1 0.2 0.3\n\n0.1 0.2\n0.4 0.5 0.6\n";
  const CliResult r =
      run_cli({"convert", "--from", "rotvec", "--to", "rotvec", "--on-error", "skip"}, in);
  EXPECT_EQ(r.status, 0) << r.err;
  const auto out = lines(r.out);
  ASSERT_EQ(out.size(), 3u) << r.out;
  EXPECT_NEAR(csv_numbers(out[1]).at(2), 0.3, 1e-15);
  EXPECT_NEAR(csv_numbers(out[2]).at(2), 0.6, 1e-15);
  EXPECT_TRUE(contains(r.err, "row 2, column 3: not a number (row skipped)")) << r.err;
  EXPECT_TRUE(contains(r.err, "row 5, column 8: too few numbers")) << r.err;
  EXPECT_TRUE(contains(r.err, "skipped 2 of 5 rows")) << r.err;
  // default and explicit stop: the first bad row ends the command
  const CliResult stop =
      run_cli({"convert", "--from", "rotvec", "--to", "rotvec", "--on-error", "stop"}, in);
  EXPECT_EQ(stop.status, 1);
  EXPECT_EQ(lines(stop.out).size(), 1u);
  EXPECT_TRUE(contains(stop.err, "row 2, column 3: not a number")) << stop.err;
  EXPECT_FALSE(contains(stop.err, "row 5")) << stop.err;
}

// A row longer than the reader's buffer is an error of that row, not a crash or a silent cut.
TEST(OnError, OverlongRow) {
  const std::string in = "0 0 0\n" + std::string(2 << 20, ' ') + "0 0 0\n0.1 0 0\n";
  const CliResult r =
      run_cli({"convert", "--from", "rotvec", "--to", "rotvec", "--on-error", "skip"}, in);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(contains(r.err, "row 2: row longer than")) << r.err;
  EXPECT_EQ(lines(r.out).size(), 2u);
}

// --orthonormalize: a drifted matrix is replaced by the library's nearest_rotation, said on
// stderr; without it the matrix is rejected. Identity check of the result: R^T R = I.
TEST(Orthonormalize, NearestRotationReplacesDriftedMatrix) {
  std::mt19937_64 rng(test_seed() + 7);
  std::normal_distribution<double> noise(0, 1e-4);
  Mat3d M = random_rotation<double>(rng);
  for (double& x : M.m) x += noise(rng);
  const std::string row = exact_row(std::vector<double>(M.m.begin(), M.m.end()));

  const CliResult reject =
      run_cli({"convert", "--from", "matrix", "--to", "matrix", "--format", "csv", row});
  EXPECT_EQ(reject.status, 1);
  EXPECT_TRUE(contains(reject.err, "not a rotation: max |M^T M - I| = ")) << reject.err;
  EXPECT_TRUE(contains(reject.err, "--orthonormalize replaces it by the nearest rotation"))
      << reject.err;

  const CliResult fixed = run_cli({"convert", "--from", "matrix", "--to", "matrix", "--format",
                                   "csv", "--orthonormalize", row});
  ASSERT_EQ(fixed.status, 0) << fixed.err;
  EXPECT_TRUE(contains(fixed.err, "using the nearest rotation (Frobenius distance")) << fixed.err;
  const auto got = csv_numbers(lines(fixed.out).at(0));
  const Mat3d N = nearest_rotation(M);
  for (std::size_t k = 0; k < 9; ++k) EXPECT_EQ(got[k], N.m[k]);
  // G^T G in long double, so the check adds no rounding of its own. The bound is the one the
  // library documents for nearest_rotation (docs/guarantees.md: a rotation to 16 eps; it is
  // to_matrix of a normalised quaternion, measured worst 12.3 eps in
  // GuaranteesAccuracy.QuaternionToMatrixOrthogonal). 1e-15 (4.5 eps) held for this seed only:
  // over 1e5 drifted matrices like M, 21% exceed it and the worst reaches 3.2e-15 (14 eps).
  const Mat3<LD> G =
      Mat3<LD>::from_rows(got[0], got[1], got[2], got[3], got[4], got[5], got[6], got[7], got[8]);
  EXPECT_SAME_MATRIX(G.transpose() * G, Mat3<LD>::identity(),
                     16 * std::numeric_limits<double>::epsilon());

  // stream mode: one summary line with the count and the largest change; a reflection is
  // refused even with --orthonormalize
  std::string drifted_more = row;
  {
    Mat3d M2 = M;
    for (double& x : M2.m) x *= 1.001;
    drifted_more = exact_row(std::vector<double>(M2.m.begin(), M2.m.end()));
  }
  const CliResult stream =
      run_cli({"convert", "--from", "matrix", "--to", "quat", "--orthonormalize"},
              row + "\n" + kIdentity + "\n" + drifted_more + "\n");
  EXPECT_EQ(stream.status, 0) << stream.err;
  EXPECT_EQ(lines(stream.out).size(), 3u);
  EXPECT_TRUE(contains(stream.err, "--orthonormalize replaced 2 of 3 rows by the nearest rotation"))
      << stream.err;
  EXPECT_TRUE(contains(stream.err, "row 3)")) << stream.err;  // the scaled one moved most
  const CliResult reflection =
      run_cli({"convert", "--from", "matrix", "--to", "quat", "--orthonormalize"},
              kIdentity + "\n1 0 0 0 1 0 0 0 -1\n");
  EXPECT_EQ(reflection.status, 1);
  EXPECT_TRUE(
      contains(reflection.err, "row 2, columns 1-9: not a rotation: det = -1 <= 0 (a reflection"))
      << reflection.err;
  EXPECT_TRUE(contains(reflection.err, "neither --tol nor --orthonormalize accepts"))
      << reflection.err;

  // a non-unit quaternion is normalised
  const CliResult q = run_cli({"convert", "--from", "quat", "--to", "quat", "--format", "csv",
                               "--orthonormalize", "2", "0", "0", "0"});
  EXPECT_EQ(q.status, 0) << q.err;
  EXPECT_EQ(q.out, "1,0,0,0\n");
  EXPECT_TRUE(contains(q.err, "normalised")) << q.err;
}

// --tol moves the input tolerance: 1e-7 off is accepted by default (1e-5), rejected with
// --tol 1e-8; 1e-4 off is rejected by default, accepted with --tol 1e-3.
TEST(Orthonormalize, ToleranceOption) {
  const std::string row = "1.0000001 0 0 0 1 0 0 0 1";
  EXPECT_EQ(run_cli({"convert", "--from", "matrix", "--to", "quat", row}).status, 0);
  EXPECT_EQ(run_cli({"convert", "--from", "matrix", "--to", "quat", "--tol", "1e-8", row}).status,
            1);
  const std::string far = "1.0001 0 0 0 1 0 0 0 1";
  EXPECT_EQ(run_cli({"convert", "--from", "matrix", "--to", "quat", far}).status, 1);
  EXPECT_EQ(run_cli({"convert", "--from", "matrix", "--to", "quat", "--tol", "1e-3", far}).status,
            0);
}

}  // namespace
}  // namespace gimbal::test

// The CLI on real logs: headers, columns, pass-through, skipped rows in both modes, time series
// through +-180 deg and gimbal lock (also noisy), quaternion sign continuity, the input
// tolerance policy, and the small things (version, unknown command, brackets, labels).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "cli_runner.hpp"
#include "gimbal/gimbal.hpp"
#include "gimbal_test/support.hpp"

namespace gimbal::test {
namespace {

std::string printed(double v, const char* fmt = "%.17g") {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

/// A ROS-style log: header, timestamp, quaternion x y z w, frame name; CRLF line ends.
std::string imu_log(const std::vector<Quatd>& qs, const char* eol = "\r\n") {
  std::string s = std::string("t,qx,qy,qz,qw,frame") + eol;
  for (std::size_t i = 0; i < qs.size(); ++i) {
    const auto v = qs[i].to_xyzw();
    s += printed(0.01 * static_cast<double>(i), "%.2f") + "," +
         exact_row({v[0], v[1], v[2], v[3]}, ",") + ",imu" + eol;
  }
  return s;
}

std::vector<std::vector<double>> csv_body(const std::string& out, std::size_t skip_header = 1) {
  std::vector<std::vector<double>> rows;
  const auto ls = lines(out);
  for (std::size_t i = skip_header; i < ls.size(); ++i) rows.push_back(csv_numbers(ls[i]));
  return rows;
}

// A header is detected, --columns picks by name, --keep-rest passes t and frame through in file
// order before the converted columns, the output header names them, CRLF is no column.
TEST(Logs, HeaderColumnsAndPassThrough) {
  const std::vector<Quatd> qs{Quatd::identity(),
                              to_quaternion(EulerAnglesd{Convention::rpy(), 0.1, 0.2, 0.3})};
  const std::string log = imu_log(qs);
  const CliResult r = run_cli({"convert", "--from", "quat:xyzw", "--to", "euler:rpy", "--columns",
                               "qx,qy,qz,qw", "--keep-rest"},
                              log);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto out = lines(r.out);
  ASSERT_EQ(out.size(), 3u) << r.out;
  EXPECT_EQ(out[0], "t,frame,roll_rad,pitch_rad,yaw_rad");
  EXPECT_EQ(out[1].substr(0, 9), "0.00,imu,");
  const std::string row2 = out[2];
  ASSERT_EQ(row2.substr(0, 9), "0.01,imu,");
  const auto v = csv_numbers(row2.substr(9));
  ASSERT_EQ(v.size(), 3u);
  EXPECT_NEAR(v[0], 0.1, 1e-15);
  EXPECT_NEAR(v[1], 0.2, 1e-15);
  EXPECT_NEAR(v[2], 0.3, 1e-15);

  // by 1-based index, --keep one column, ZYX named yaw, pitch, roll; degrees in the names
  const CliResult k = run_cli({"convert", "--from", "quat:xyzw", "--to", "euler:ZYX", "--deg",
                               "--columns", "2,3,4,5", "--keep", "t"},
                              log);
  ASSERT_EQ(k.status, 0) << k.err;
  EXPECT_EQ(lines(k.out).at(0), "t,yaw_deg,pitch_deg,roll_deg");
  EXPECT_EQ(lines(k.out).at(1), "0.00,0,0,0");

  // --keep lists columns in any order; they come out in the file's order
  const CliResult order = run_cli({"convert", "--from", "quat:xyzw", "--to", "quat", "--columns",
                                   "qx,qy,qz,qw", "--keep", "frame,t"},
                                  log);
  ASSERT_EQ(order.status, 0) << order.err;
  EXPECT_EQ(lines(order.out).at(0), "t,frame,qw,qx,qy,qz");
}

// --header reads a commented header (NumPy's savetxt); --no-header makes a text first line an
// error of row 1; an unknown column name is a usage error listing the header.
TEST(Logs, DeclaredHeaderAndBadColumns) {
  const std::string body = "0.5 1 0 0 0\n";
  CliResult r = run_cli({"convert", "--from", "quat", "--to", "quat", "--header", "--columns",
                         "qw,qx,qy,qz", "--keep", "t"},
                        "# t qw qx qy qz\n" + body);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "t,qw,qx,qy,qz\n0.5,1,0,0,0\n");  // csv out, whatever the input separator
  r = run_cli({"convert", "--from", "quat", "--to", "quat", "--no-header"},
              "qw qx qy qz\n1 0 0 0\n");
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.err, "gimbal: row 1, column 1: not a number")) << r.err;
  r = run_cli({"convert", "--from", "quat", "--to", "quat", "--columns", "w,x,y,z"},
              "t qw qx qy qz\n" + body);
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(contains(r.err, "gimbal: row 1: no column \"w\" in the header: t, qw, qx, qy, qz"))
      << r.err;
  // a header with more columns than the rotation and no --columns: say so
  r = run_cli({"convert", "--from", "quat", "--to", "quat"}, "t qw qx qy qz\n" + body);
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(contains(r.err, "--columns picks them")) << r.err;
  // names need a header
  r = run_cli({"convert", "--from", "quat", "--to", "quat", "--columns", "qw,qx,qy,qz"},
              "1 0 0 0\n");
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(contains(r.err, "no header to find column \"qw\"")) << r.err;
}

// A bad field names its row, its column and the column's name; CRLF does not shift columns.
TEST(Logs, MessagesNameRowAndColumn) {
  const std::string log = "t,qx,qy,qz,qw\r\n0,0,0,0,1\r\n0.1,0,0,oops,1\r\n";
  const CliResult r =
      run_cli({"convert", "--from", "quat:xyzw", "--to", "quat", "--columns", "qx,qy,qz,qw"}, log);
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.err, "gimbal: row 3, column 4 (qz): not a number")) << r.err;
  // plain rows: a trailing comma before CRLF is an empty field at its own column (17), not 18
  const CliResult e =
      run_cli({"convert", "--from", "matrix", "--to", "quat"}, "1,0,0,0,1,0,0,0,\r\n");
  EXPECT_TRUE(contains(e.err, "row 1, column 17: empty field")) << e.err;
  // a quaternion beyond tolerance in a log: row and columns by name, deviation and remedies
  const CliResult q =
      run_cli({"convert", "--from", "quat:xyzw", "--to", "quat", "--columns", "qx,qy,qz,qw"},
              "t,qx,qy,qz,qw\n0,0,0,0,1.01\n");
  EXPECT_EQ(q.status, 1);
  EXPECT_TRUE(contains(q.err,
                       "row 2, columns 2-5 (qx,qy,qz,qw): not a unit quaternion: | |q| - 1 | = "
                       "0.01 > tolerance 1e-05"))
      << q.err;
  EXPECT_TRUE(contains(q.err, "--tol 0.01 accepts it (normalised), --orthonormalize normalises it"))
      << q.err;
}

// --on-error skip drops bad rows; --on-error nan writes NaN rows in their place (pass-through
// fields kept), and blank and comment lines are copied, so line N out is line N in.
TEST(Logs, SkippedRowsInBothModes) {
  const std::string log =
      "t,qx,qy,qz,qw\n0,0,0,0,1\n\n0.1,0,0,x,1\n# note\n0.2,0,0,0,2\n0.3,0,0,1,0\n";
  const std::vector<std::string> args{"convert",   "--from",      "quat:xyzw", "--to", "quat",
                                      "--columns", "qx,qy,qz,qw", "--keep",    "t"};
  std::vector<std::string> skip = args, nan = args;
  skip.insert(skip.end(), {"--on-error", "skip"});
  nan.insert(nan.end(), {"--on-error", "nan"});
  const CliResult s = run_cli(skip, log);
  EXPECT_EQ(s.status, 0) << s.err;
  EXPECT_EQ(s.out, "t,qw,qx,qy,qz\n0,1,0,0,0\n0.3,0,0,0,1\n");
  EXPECT_TRUE(contains(s.err, "row 4, column 4 (qz): not a number (row skipped)")) << s.err;
  EXPECT_TRUE(contains(s.err, "row 6, columns 2-5 (qx,qy,qz,qw): not a unit quaternion")) << s.err;
  EXPECT_TRUE(contains(s.err, "skipped 2 of 4 rows")) << s.err;
  const CliResult n = run_cli(nan, log);
  EXPECT_EQ(n.status, 0) << n.err;
  EXPECT_EQ(n.out,
            "t,qw,qx,qy,qz\n0,1,0,0,0\n\n0.1,nan,nan,nan,nan\n# "
            "note\n0.2,nan,nan,nan,nan\n0.3,0,0,0,1\n");
  EXPECT_EQ(lines(n.out).size(), lines(log).size());
  EXPECT_TRUE(contains(n.err, "wrote NaN for 2 of 4 rows")) << n.err;
  // json: the rejected row is an object with its row, kept fields and the error
  std::vector<std::string> json = nan;
  json.insert(json.end(), {"--format", "json"});
  const CliResult j = run_cli(json, log);
  EXPECT_TRUE(contains(
      j.out, "{\"row\":4,\"keep\":{\"t\":\"0.1\"},\"error\":\"column 4 (qz): not a number\"}\n"))
      << j.out;
  EXPECT_TRUE(contains(j.out, "{\"row\":7,\"keep\":{\"t\":\"0.3\"},\"quat_wxyz\":[0,0,0,1]}\n"))
      << j.out;
}

// No row converted: status 1 with a summary; more than 20 bad rows: 20 messages and a count.
TEST(Logs, NothingConvertedAndMessageCap) {
  std::string bad;
  for (int i = 0; i < 25; ++i) bad += "1 0 0 0 1 0 0 0 x\n";
  const CliResult r =
      run_cli({"convert", "--from", "matrix", "--to", "quat", "--on-error", "skip"}, bad);
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.err, "row 20, column 17: not a number")) << r.err;
  EXPECT_FALSE(contains(r.err, "row 21, column 17")) << r.err;
  EXPECT_TRUE(contains(r.err, "and 5 more rejected rows not listed")) << r.err;
  EXPECT_TRUE(contains(r.err, "no row converted: all 25 rows were rejected")) << r.err;
  // the lock summary counts converted rows only: 1 at lock of 2 converted (1 rejected)
  const CliResult lock = run_cli(
      {"convert", "--from", "euler:ZYX", "--to", "euler:ZYX", "--deg", "--on-error", "skip"},
      "10 90 5\n10 20 5\nx 0 0\n");
  EXPECT_EQ(lock.status, 0) << lock.err;
  EXPECT_TRUE(contains(lock.err, "1 of 2 converted rows at gimbal lock")) << lock.err;
}

/// The largest change of any angle between consecutive rows.
double worst_step(const std::vector<std::vector<double>>& rows) {
  double worst = 0;
  for (std::size_t i = 1; i < rows.size(); ++i)
    for (std::size_t k = 0; k < rows[i].size(); ++k)
      worst = std::max(worst, std::abs(rows[i][k] - rows[i - 1][k]));
  return worst;
}

// --continuous: a yaw turning through +-180 deg comes out smooth and unwrapped (past 180),
// and each row still gives its rotation; --previous starts the series from given angles.
TEST(Logs, ContinuousThroughPlusMinus180) {
  std::string in;
  const int n = 200;
  for (int i = 0; i < n; ++i) in += exact_row({170.0 + 0.1 * i, 10.0, -175.0 - 0.1 * i}) + "\n";
  const std::vector<std::string> base{"convert", "--from",    "euler:ZYX",
                                      "--to",    "euler:ZYX", "--deg"};
  std::vector<std::string> args = base;
  args.push_back("--continuous");
  const CliResult r = run_cli(args, in);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = csv_body(r.out, 0);
  ASSERT_EQ(rows.size(), static_cast<std::size_t>(n));
  EXPECT_LE(worst_step(rows), 0.1 + 1e-9);
  EXPECT_NEAR(rows.back()[0], 170.0 + 0.1 * (n - 1), 1e-9);  // 189.9, not -170.1
  EXPECT_NEAR(rows.back()[2], -175.0 - 0.1 * (n - 1), 1e-9);
  const CliResult plain = run_cli(base, in);
  EXPECT_GE(worst_step(csv_body(plain.out, 0)), 300.0);  // without it: the wrap jumps 360
  // --previous: the nearest to 360 + 170
  args.insert(args.end(), {"--previous", "530", "10", "-175"});
  const CliResult p = run_cli(args, "170 10 -175\n");
  ASSERT_EQ(p.status, 0) << p.err;
  const auto first = csv_numbers(lines(p.out).at(0));
  EXPECT_NEAR(first.at(0), 530.0, 1e-9);
  EXPECT_NEAR(first.at(2), -175.0, 1e-9);
}

// The noisy near-pole series (pitch = pi/2 + 1e-4 sin 3t, 1e-9 Gaussian noise on the matrix
// entries) through the CLI: every step within 10x the largest step of the noise-free series,
// and every output row reproducing its input matrix to the noise (well within --tol).
TEST(Logs, ContinuousNoisyNearThePole) {
  const Convention c = Convention::zyx_intrinsic();
  std::mt19937_64 rng(test_seed());
  std::normal_distribution<double> noise(0.0, 1e-9);
  const int n = 2001;
  std::string clean, noisy;
  std::vector<Mat3d> inputs;
  for (int k = 0; k < n; ++k) {
    const LD t = 4.18879020478639098461685784437267051L * k / (n - 1);
    const Mat3<LD> exact = to_matrix(EulerAngles<LD>{
        c, 2.7L + 0.4L * t, 1.570796326794896619231321691639751442L + 1e-4L * std::sin(3 * t),
        -0.2L - 0.25L * t});
    Mat3d M = cast_matrix<double>(exact);
    clean += exact_row(std::vector<double>(M.m.begin(), M.m.end())) + "\n";
    for (double& x : M.m) x += noise(rng);
    inputs.push_back(M);
    noisy += exact_row(std::vector<double>(M.m.begin(), M.m.end())) + "\n";
  }
  const std::vector<std::string> args{"convert",    "--from",    "matrix",
                                      "--to",       "euler:ZYX", "--continuous",
                                      "--previous", "2.7",       "1.5707963267948966",
                                      "-0.2"};
  const CliResult a = run_cli(args, clean), b = run_cli(args, noisy);
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(b.status, 0) << b.err;
  const auto ra = csv_body(a.out, 0), rb = csv_body(b.out, 0);
  ASSERT_EQ(rb.size(), static_cast<std::size_t>(n));
  const double clean_step = worst_step(ra), noisy_step = worst_step(rb);
  EXPECT_LE(clean_step, 2e-3);
  EXPECT_LE(noisy_step, 10 * clean_step) << "clean " << clean_step;
  double worst_fit = 0;
  for (int k = 0; k < n; ++k) {
    const Mat3d R = to_matrix(EulerAnglesd{c, rb[k][0], rb[k][1], rb[k][2]});
    worst_fit = std::max(worst_fit, frobenius_ld(R, inputs[k]));
  }
  EXPECT_LE(worst_fit, 1e-7);  // noise 1e-9 per entry; the hold adds at most ~10x that
  // The same series as exact input (--noise 0) jumps: the hold is what keeps it smooth.
  std::vector<std::string> exact_args = args;
  exact_args.insert(exact_args.end(), {"--noise", "0"});
  EXPECT_GE(worst_step(csv_body(run_cli(exact_args, noisy).out, 0)), 0.1);
}

// A quaternion log through the pole: noise-free (rounded in double) it is smooth by default; with
// 1e-9 noise on the components, which normalisation hides from the estimate, --noise 8e-9 holds
// it within 10x the noise-free steps, and without --noise it jumps.
TEST(Logs, ContinuousQuaternionLogNearThePole) {
  const Convention c = Convention::zyx_intrinsic();
  std::mt19937_64 rng(test_seed() + 11);
  std::normal_distribution<double> noise(0.0, 1e-9);
  const int n = 2001;
  std::string clean, noisy;
  for (int k = 0; k < n; ++k) {
    const double t = 4.1887902047863905 * k / (n - 1);
    const Quatd q = to_quaternion(
        EulerAnglesd{c, 2.7 + 0.4 * t, kHalfPi<double> + 1e-4 * std::sin(3 * t), -0.2 - 0.25 * t});
    const auto v = q.to_wxyz();
    clean += exact_row({v[0], v[1], v[2], v[3]}) + "\n";
    noisy +=
        exact_row({v[0] + noise(rng), v[1] + noise(rng), v[2] + noise(rng), v[3] + noise(rng)}) +
        "\n";
  }
  const std::vector<std::string> args{"convert",    "--from",    "quat",
                                      "--to",       "euler:ZYX", "--continuous",
                                      "--previous", "2.7",       "1.5707963267948966",
                                      "-0.2"};
  const double clean_step = worst_step(csv_body(run_cli(args, clean).out, 0));
  EXPECT_LE(clean_step, 2e-3);
  std::vector<std::string> with_noise = args;
  with_noise.insert(with_noise.end(), {"--noise", "8e-9"});  // 4e-9 fails 2 seeds in 20
  const auto held = csv_body(run_cli(with_noise, noisy).out, 0);
  ASSERT_EQ(held.size(), static_cast<std::size_t>(n));
  EXPECT_LE(worst_step(held), 10 * clean_step);
  EXPECT_GE(worst_step(csv_body(run_cli(args, noisy).out, 0)), 0.1);
}

// Quaternion output under --continuous keeps the sign nearest the previous row's (no flips when
// the rotation angle passes pi, where w >= 0 output flips), and is the same rotation.
TEST(Logs, QuaternionSignContinuity) {
  std::string in;
  const int n = 100;
  for (int i = 0; i < n; ++i)
    in += exact_row({0.0, 0.0, 170.0 + 0.2 * i}) + "\n";  // yaw through 180
  const std::vector<std::string> base{"convert", "--from",    "euler:ZYX",
                                      "--to",    "quat:xyzw", "--deg"};
  std::vector<std::string> args = base;
  args.push_back("--continuous");
  const auto smooth = csv_body(run_cli(args, in).out, 0);
  const auto plain = csv_body(run_cli(base, in).out, 0);
  ASSERT_EQ(smooth.size(), static_cast<std::size_t>(n));
  int flips = 0;
  for (int i = 1; i < n; ++i) {
    double dot_s = 0, dot_p = 0;
    for (int k = 0; k < 4; ++k) {
      dot_s += smooth[i][k] * smooth[i - 1][k];
      dot_p += plain[i][k] * plain[i - 1][k];
    }
    EXPECT_GT(dot_s, 0.99) << "row " << i + 1;
    flips += dot_p < 0;
    // same rotation: equal up to sign
    double same = 0;
    for (int k = 0; k < 4; ++k) same += smooth[i][k] * plain[i][k];
    EXPECT_NEAR(std::abs(same), 1.0, 1e-15);
  }
  EXPECT_EQ(flips, 1);  // the canonical w >= 0 output flips once, at 180 deg
}

// The input tolerance: a rotation printed to 6 decimals passes (matrix and quaternion); det <= 0
// never does, not even with --orthonormalize.
TEST(Logs, SixDigitInputsAcceptedReflectionsRefused) {
  std::mt19937_64 rng(test_seed() + 3);
  std::string matrices, quats;
  for (int i = 0; i < 200; ++i) {
    const Mat3d R = random_rotation<double>(rng);
    for (std::size_t k = 0; k < 9; ++k) matrices += (k ? " " : "") + printed(R.m[k], "%.6f");
    matrices += "\n";
    const auto q = to_quaternion(R).to_wxyz();
    for (std::size_t k = 0; k < 4; ++k) quats += (k ? " " : "") + printed(q[k], "%.6f");
    quats += "\n";
  }
  CliResult r = run_cli({"convert", "--from", "matrix", "--to", "euler:ZYX"}, matrices);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(lines(r.out).size(), 200u);
  r = run_cli({"convert", "--from", "quat", "--to", "matrix"}, quats);
  EXPECT_EQ(r.status, 0) << r.err;
  for (const char* m :
       {"1 0 0 0 1 0 0 0 -1", "-1 0 0 0 -1 0 0 0 -1", "0 0 0 0 0 0 0 0 0", "1 0 0 0 1 0 0 0 0"}) {
    r = run_cli({"convert", "--from", "matrix", "--to", "quat", "--orthonormalize", m});
    EXPECT_EQ(r.status, 1) << m;
    EXPECT_TRUE(contains(r.err, "<= 0")) << m << "\n" << r.err;
    EXPECT_TRUE(contains(r.err, "neither --tol nor --orthonormalize accepts")) << r.err;
  }
}

// --digits applies to csv and json; signed zeros print as 0; json says units only with angles.
TEST(Logs, DigitsZerosAndUnits) {
  CliResult r = run_cli({"convert", "--from", "euler:ZYX", "--to", "quat", "--format", "csv",
                         "--digits", "4", "0.1", "0.2", "0.3"});
  ASSERT_EQ(r.status, 0) << r.err;
  const Quatd q = to_quaternion(EulerAnglesd{Convention::zyx_intrinsic(), 0.1, 0.2, 0.3});
  const auto w = q.to_wxyz();
  std::string want;
  for (std::size_t k = 0; k < 4; ++k) want += (k ? "," : "") + printed(w[k], "%.4g");
  EXPECT_EQ(r.out, want + "\n");
  r = run_cli({"convert", "--from", "matrix", "--to", "quat", "--format", "json", "--digits", "3",
               "1", "0", "0", "0", "1", "0", "0", "0", "1"});
  EXPECT_EQ(r.out, "{\"quat_wxyz\":[1,0,0,0]}\n");  // no units: a quaternion has no angle unit
  r = run_cli({"convert", "--from", "matrix", "--to", "rotvec", "--format", "json", "--digits", "3",
               "1", "0", "0", "0", "1", "0", "0", "0", "1"});
  EXPECT_EQ(r.out, "{\"units\":\"rad\",\"rotvec\":[0,0,0]}\n");
  // -0 from the input is written 0
  r = run_cli({"convert", "--from", "matrix", "--to", "matrix", "--format", "csv", "1", "-0", "0",
               "0", "1", "0", "-0", "0", "1"});
  EXPECT_EQ(r.out, "1,0,0,0,1,0,0,0,1\n");
  // stream mode without --to and --format: json of every representation (as --help says)
  r = run_cli({"convert", "--from", "quat"}, "1 0 0 0\n");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "{\"row\":1,\"units\":\"rad\",\"matrix\":")) << r.out;
  const CliResult help = run_cli({"convert", "--help"});
  EXPECT_TRUE(contains(help.out, "json (default for a stream without --to")) << help.out;
}

// The small things: --version, an unknown command, CLI11's messages with the prefix and
// without a "--" the user did not type, the radians hint, pasted arrays, preset labels.
TEST(Logs, SmallThings) {
  CliResult r = run_cli({"--version"});
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out.rfind("gimbal ", 0), 0u) << r.out;
  r = run_cli({"convrt", "--from", "matrix"});
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(contains(r.err, "gimbal: unknown command 'convrt'; the commands are: convert, check"))
      << r.err;
  r = run_cli({"conventions", "1", "2"});
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(contains(r.err, "gimbal: The following arguments were not expected: 1 2")) << r.err;
  EXPECT_FALSE(contains(lines(r.err).at(0), "--")) << r.err;  // normalise_arguments' "--" hidden
  r = run_cli({"convert", "--from", "matrix", "--format", "xml", "1", "0", "0", "0", "1", "0", "0",
               "0", "1"});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err.rfind("gimbal: ", 0), 0u) << r.err;
  // radians hint: printed once, the result still written
  r = run_cli({"convert", "--from", "euler:ZYX", "--to", "quat", "30", "20", "10"});
  EXPECT_EQ(r.status, 0);
  EXPECT_TRUE(contains(r.err, "angles are radians; did you mean --deg?")) << r.err;
  EXPECT_FALSE(r.out.empty());
  EXPECT_TRUE(
      run_cli({"convert", "--from", "euler:ZYX", "--to", "quat", "3", "2", "1"}).err.empty());
  // pasted arrays
  for (const char* m : {"[[1, 0, 0], [0, 1, 0], [0, 0, 1]]", "[1 0 0; 0 1 0; 0 0 1]",
                        "array([[1., 0., 0.],\n       [0., 1., 0.],\n       [0., 0., 1.]])",
                        "array([[1., 0., 0.], [0., 1., 0.], [0., 0., 1.]], dtype=float32)"}) {
    r = run_cli({"convert", "--from", "matrix", "--to", "quat", "--format", "csv", m});
    EXPECT_EQ(r.status, 0) << m << "\n" << r.err;
    EXPECT_EQ(r.out, "1,0,0,0\n") << m;
  }
  // preset labels; other conventions a1 a2 a3
  r = run_cli({"convert", "--from", "euler:ypr", "--to", "euler:ypr", "--deg", "30", "20", "10"});
  EXPECT_TRUE(contains(r.out, "solution 1:  yaw = 30  pitch = 20  roll = 10")) << r.out;
  r = run_cli({"convert", "--from", "euler:ZYX", "--to", "euler:ZYX", "--deg", "30", "20", "10"});
  EXPECT_TRUE(contains(r.out, "solution 1:  a1 = 30  a2 = 20  a3 = 10")) << r.out;
}

}  // namespace
}  // namespace gimbal::test

// gimbal resample and gimbal rates on logs of a closed-form motion (a constant rate about a
// fixed axis, whose rotation at any time and whose rate are known exactly), with headers,
// columns and pass-through, and the bad-input messages (row and column, exit 1).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "gimbal/gimbal.hpp"

namespace gimbal::test {
namespace {

const Vec3d kRate{{0.3, -0.2, 1.0}};  // rad/s, body frame
const Quatd kStart = Quatd::from_wxyz(0.9, 0.1, -0.3, 0.2).normalized();

Quatd truth(double t) { return kStart * to_quaternion(RotationVector(t * kRate)); }

/// t,qx,qy,qz,qw,frame at `hz` for one second, 17 significant digits.
std::string make_log(double hz) {
  std::string s = "t,qx,qy,qz,qw,frame\n";
  char buf[256];
  for (int i = 0; i <= static_cast<int>(hz); ++i) {
    const double t = i / hz;
    const auto q = truth(t).to_xyzw();
    std::snprintf(buf, sizeof buf, "%.17g,%.17g,%.17g,%.17g,%.17g,base\n", t, q[0], q[1], q[2],
                  q[3]);
    s += buf;
  }
  return s;
}

double quat_distance(const std::vector<double>& xyzw, const Quatd& q) {
  const auto c = q.to_xyzw();
  double d1 = 0, d2 = 0;
  for (int k = 0; k < 4; ++k) {
    d1 = std::fmax(d1, std::abs(xyzw[k] - c[k]));
    d2 = std::fmax(d2, std::abs(xyzw[k] + c[k]));
  }
  return std::fmin(d1, d2);
}

TEST(CliSeries, ResampleFiftyToTwoHundredHertz) {
  for (const char* method : {"spline", "slerp"}) {
    const CliResult r = run_cli({"resample", "--from", "quat:xyzw", "--columns", "qx,qy,qz,qw",
                                 "--rate", "200", "--method", method},
                                make_log(50));
    ASSERT_EQ(r.status, 0) << r.err;
    const auto rows = lines(r.out);
    ASSERT_EQ(rows.size(), 202u);  // header + 201 rows
    EXPECT_EQ(rows[0], "t,qx,qy,qz,qw");
    double worst = 0;
    for (std::size_t i = 1; i < rows.size(); ++i) {
      bool ok = false;
      const auto v = csv_numbers(rows[i], &ok);
      ASSERT_TRUE(ok && v.size() == 5) << rows[i];
      EXPECT_NEAR(v[0], static_cast<double>(i - 1) / 200.0, 1e-15);
      worst = std::fmax(worst, quat_distance({v[1], v[2], v[3], v[4]}, truth(v[0])));
    }
    EXPECT_LE(worst, 1e-14) << method;  // a constant rate is reproduced exactly by both
  }
}

TEST(CliSeries, ResampleAtTimesFromAFileToMatrices) {
  const std::string at = scratch_dir() + "/times.txt";
  write_file(at, "# new times\n0.013\n0.5\n0.9999\n");
  const CliResult r = run_cli({"resample", "--from", "quat:xyzw", "--columns", "qx,qy,qz,qw",
                               "--at", at, "--to", "matrix", "--format", "text"},
                              make_log(50));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = lines(r.out);
  ASSERT_EQ(rows.size(), 4u);
  for (std::size_t i = 1; i < rows.size(); ++i) {
    std::vector<double> v;
    for (std::size_t p = 0; p < rows[i].size();) {
      char* end = nullptr;
      v.push_back(std::strtod(rows[i].c_str() + p, &end));
      p = static_cast<std::size_t>(end - rows[i].c_str());
      while (p < rows[i].size() && rows[i][p] == ' ') ++p;
    }
    ASSERT_EQ(v.size(), 10u);
    const Mat3d R = to_matrix(truth(v[0]));
    for (int k = 0; k < 9; ++k) EXPECT_NEAR(v[1 + k], R.m[static_cast<std::size_t>(k)], 1e-14);
  }
}

TEST(CliSeries, RatesPerRowWithPassThrough) {
  const CliResult body =
      run_cli({"rates", "--from", "quat:xyzw", "--columns", "qx,qy,qz,qw", "--keep", "t,frame"},
              make_log(100));
  ASSERT_EQ(body.status, 0) << body.err;
  const auto rows = lines(body.out);
  ASSERT_EQ(rows.size(), 102u);
  EXPECT_EQ(rows[0], "t,frame,wx_rad_s,wy_rad_s,wz_rad_s");
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto f = rows[i].substr(rows[i].find(",base,") + 6);
    const auto v = csv_numbers(f);
    ASSERT_EQ(v.size(), 3u);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(v[k], kRate[k], 1e-12) << rows[i];
  }
  const CliResult world = run_cli({"rates", "--from", "quat:xyzw", "--columns", "qx,qy,qz,qw",
                                   "--keep", "t", "--frame", "world", "--deg"},
                                  make_log(100));
  ASSERT_EQ(world.status, 0) << world.err;
  const auto wrows = lines(world.out);
  EXPECT_EQ(wrows[0], "t,wx_deg_s,wy_deg_s,wz_deg_s");
  for (std::size_t i = 1; i < wrows.size(); ++i) {
    const auto v = csv_numbers(wrows[i]);
    ASSERT_EQ(v.size(), 4u);
    const Vec3d expect = (180 / kPi<double>)*rotate(truth(v[0]), kRate);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(v[1 + k], expect[k], 1e-10) << wrows[i];
  }
}

TEST(CliSeries, BadInputNamesRowAndColumn) {
  std::string log = make_log(10);
  // Repeat the time of data row 4 (input line 5) in row 5 (line 6).
  auto rows = lines(log);
  rows[5] = rows[4];
  std::string repeated;
  for (const auto& r : rows) repeated += r + "\n";
  CliResult r = run_cli({"rates", "--from", "quat:xyzw", "--columns", "qx,qy,qz,qw"}, repeated);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("row 6, column 1 (t)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("strictly increasing"), std::string::npos) << r.err;
  rows = lines(log);
  rows[3] = "0.2,0.5,0.5,0.5,nan,base";
  std::string with_nan;
  for (const auto& row : rows) with_nan += row + "\n";
  r = run_cli({"resample", "--from", "quat:xyzw", "--columns", "qx,qy,qz,qw", "--rate", "100"},
              with_nan);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("row 4"), std::string::npos) << r.err;
  rows[3] = "0.2,0.5,0.5,0.5,0.9,base";  // |q| = 1.14
  std::string non_unit;
  for (const auto& row : rows) non_unit += row + "\n";
  r = run_cli({"rates", "--from", "quat:xyzw", "--columns", "qx,qy,qz,qw"}, non_unit);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("row 4, columns"), std::string::npos) << r.err;
  const std::string at = scratch_dir() + "/late.txt";
  write_file(at, "0.5\n1.5\n");
  r = run_cli({"resample", "--from", "quat:xyzw", "--columns", "qx,qy,qz,qw", "--at", at}, log);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("time 2 (1.5) lies outside"), std::string::npos) << r.err;
  r = run_cli({"resample", "--from", "quat:xyzw", "--columns", "qx,qy,qz,qw"}, log);
  EXPECT_EQ(r.status, 2);
  r = run_cli({"rates", "--from", "quat:xyzw", "--columns", "qx,qy,qz,qw"},
              "t,qx,qy,qz,qw\n0,0,0,0,1\n");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("at least 2"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace gimbal::test

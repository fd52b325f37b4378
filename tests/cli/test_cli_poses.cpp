// gimbal convert with POSE representations, gimbal apply, compose and inverse: the numbers
// printed against closed forms (a pose written by hand from its rotation and translation) and
// against Eigen's Isometry3d (an independent implementation); round trips through every POSE;
// logs with headers, kept columns and --on-error; bad input with the entry named and exit 1.
#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "gimbal/gimbal.hpp"
#include "gimbal_test/support.hpp"

namespace gimbal::test {
namespace {

std::string exact(const std::vector<double>& v) { return exact_row(v); }

/// Rz(90 deg) with t = (1, 2, 3), written by hand.
const std::vector<double> kMatrix4 = {0, -1, 0, 1, 1, 0, 0, 2, 0, 0, 1, 3, 0, 0, 0, 1};

TEST(CliPoses, ConvertToEveryPoseAndBack) {
  std::mt19937_64 rng(test_seed());
  std::normal_distribution<double> n;
  const char* reps[] = {"matrix4",         "pose:xyz+quat",      "pose:xyz+quat:xyzw",
                        "pose:xyz+rotvec", "pose:xyz+euler:ZYX", "pose:xyz+euler:zxz",
                        "pose:xyz+matrix", "dualquat",           "dualquat:xyzw",
                        "twist",           "twist:v_omega"};
  for (int k = 0; k < 5; ++k) {
    const Mat3d R = random_rotation<double>(rng);
    const Posed p(R, Vec3d{{100 * n(rng), n(rng), n(rng)}});
    const auto m = to_matrix4(p, MatrixLayout::row_major);
    const std::vector<double> row(m.begin(), m.end());
    for (const char* rep : reps) {
      const CliResult to =
          run_cli({"convert", "--from", "matrix4", "--to", rep, "--format", "csv", exact(row)});
      ASSERT_EQ(to.status, 0) << rep << to.err;
      const CliResult back =
          run_cli({"convert", "--from", rep, "--to", "matrix4", "--format", "csv", to.out});
      ASSERT_EQ(back.status, 0) << rep << back.err;
      const std::vector<double> got = csv_numbers(back.out);
      ASSERT_EQ(got.size(), 16u) << rep;
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) EXPECT_NEAR(got[4 * i + j], R(i, j), 2e-15) << rep;
        EXPECT_NEAR(got[4 * i + 3], p.translation()[i], 2e-15 * (1 + 100 * 3)) << rep;
      }
      EXPECT_EQ(got[15], 1.0);
    }
  }
}

TEST(CliPoses, ClosedFormsOfTheHandWrittenPose) {
  // pose:xyz+quat of Rz(90) and t: t then w x y z = (cos 45, 0, 0, sin 45).
  CliResult r = run_cli({"convert", "--from", "matrix4", "--to", "pose:xyz+quat", "--format", "csv",
                         exact(kMatrix4)});
  ASSERT_EQ(r.status, 0) << r.err;
  std::vector<double> v = csv_numbers(r.out);
  const std::vector<double> expect = {1, 2, 3, std::sqrt(0.5), 0, 0, std::sqrt(0.5)};
  ASSERT_EQ(v.size(), 7u);
  for (std::size_t i = 0; i < 7; ++i) EXPECT_NEAR(v[i], expect[i], 1e-16);
  // The twist: omega = (0, 0, pi/2); v = J_l(omega)^-1 t, J_l^-1 = I - W/2 + g W^2 with
  // g = (1 - (pi/4) cot(pi/4)) / (pi/2)^2 = (1 - pi/4) / (pi^2/4).
  r = run_cli(
      {"convert", "--from", "matrix4", "--to", "twist", "--format", "csv", exact(kMatrix4)});
  v = csv_numbers(r.out);
  const double th = kPi<double> / 2, g = (1 - kPi<double> / 4) / (th * th);
  // W t = (0,0,th) x (1,2,3) = (-2 th, th, 0); W^2 t = (0,0,th) x (-2th, th, 0) = (-th^2, -2 th^2,
  // 0)
  const double vx = 1 + th - g * th * th, vy = 2 - th / 2 - 2 * g * th * th, vz = 3;
  ASSERT_EQ(v.size(), 6u);
  EXPECT_NEAR(v[2], th, 1e-15);
  EXPECT_NEAR(v[3], vx, 1e-15);
  EXPECT_NEAR(v[4], vy, 1e-15);
  EXPECT_NEAR(v[5], vz, 1e-15);
  // 12 numbers are the top three rows.
  const std::vector<double> twelve(kMatrix4.begin(), kMatrix4.begin() + 12);
  r = run_cli(
      {"convert", "--from", "matrix4", "--to", "matrix4", "--format", "csv", exact(twelve)});
  EXPECT_EQ(csv_numbers(r.out), kMatrix4);
}

TEST(CliPoses, ApplyMatchesEigenOnALog) {
  std::mt19937_64 rng(test_seed() + 1);
  std::normal_distribution<double> n;
  const Mat3d R = random_rotation<double>(rng);
  const Vec3d t{{1e3 * n(rng), n(rng), n(rng)}};
  Eigen::Isometry3d e = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) e.linear()(i, j) = R(i, j);
    e.translation()(i) = t[i];
  }
  const auto m = to_matrix4(Posed(R, t), MatrixLayout::row_major);
  std::string log = "id,px,py,pz\n";
  std::vector<Eigen::Vector3d> points;
  char buf[160];
  for (int k = 0; k < 50; ++k) {
    const Eigen::Vector3d x(n(rng), n(rng), n(rng));
    points.push_back(x);
    std::snprintf(buf, sizeof buf, "p%d,%.17g,%.17g,%.17g\n", k, x(0), x(1), x(2));
    log += buf;
  }
  for (bool direction : {false, true}) {
    std::vector<std::string> args = {"apply", "--pose",    "matrix4", "--keep",
                                     "id",    "--columns", "px,py,pz"};
    if (direction) args.push_back("--direction");
    args.push_back(exact(std::vector<double>(m.begin(), m.end())));
    const CliResult r = run_cli(args, log);
    ASSERT_EQ(r.status, 0) << r.err;
    const auto rows = lines(r.out);
    ASSERT_EQ(rows.size(), 51u);
    EXPECT_EQ(rows[0], "id,x,y,z");
    for (int k = 0; k < 50; ++k) {
      const Eigen::Vector3d ref =
          direction ? Eigen::Vector3d(e.linear() * points[k]) : Eigen::Vector3d(e * points[k]);
      EXPECT_EQ(rows[k + 1].substr(0, rows[k + 1].find(',')), "p" + std::to_string(k));
      const std::vector<double> got = csv_numbers(rows[k + 1].substr(rows[k + 1].find(',') + 1));
      ASSERT_EQ(got.size(), 3u);
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], ref(i), 1e-12);
    }
  }
  // --inverse undoes the pose.
  const CliResult fwd = run_cli({"apply", "--pose", "matrix4", exact(kMatrix4)}, "1 1 1\n");
  const CliResult inv =
      run_cli({"apply", "--pose", "matrix4", "--inverse", exact(kMatrix4)}, fwd.out);
  EXPECT_EQ(csv_numbers(inv.out), (std::vector<double>{1, 1, 1}));
}

TEST(CliPoses, ComposeAndInverseOnPosesAndRotations) {
  // Translate 1 along x after rotating 90 deg about z, then the second pose (translate 1
  // along y): A * B applies B first: x -> Rz (x + e_y) + e_x; t = Rz e_y + e_x = (0, 0, 0).
  CliResult r = run_cli({"compose", "--from", "pose:xyz+euler:ZYX", "--deg", "--format", "csv",
                         "1 0 0 90 0 0", "0 1 0 0 0 0"});
  ASSERT_EQ(r.status, 0) << r.err;
  std::vector<double> v = csv_numbers(r.out);
  ASSERT_EQ(v.size(), 6u);
  EXPECT_NEAR(v[0], 0, 1e-16);
  EXPECT_NEAR(v[1], 0, 1e-16);
  EXPECT_NEAR(v[3], 90, 1e-13);
  r = run_cli({"inverse", "--from", "matrix4", "--format", "csv", exact(kMatrix4)});
  v = csv_numbers(r.out);
  // [R^T, -R^T t]: R^T = Rz(-90), -R^T (1, 2, 3) = -(2, -1, 3).
  const std::vector<double> expect = {0, 1, 0, -2, -1, 0, 0, 1, 0, 0, 1, -3, 0, 0, 0, 1};
  ASSERT_EQ(v.size(), 16u);
  for (std::size_t i = 0; i < 16; ++i) EXPECT_NEAR(v[i], expect[i], 1e-16) << i;
  // Rotations: two 90-degree turns about z are a half turn.
  r = run_cli({"compose", "--from", "rotvec", "--to", "axisangle", "--deg", "--format", "csv",
               "0 0 90", "0 0 90"});
  v = csv_numbers(r.out);
  ASSERT_EQ(v.size(), 4u);
  EXPECT_NEAR(std::abs(v[2]), 1, 1e-15);
  EXPECT_NEAR(v[3], 180, 1e-12);
}

TEST(CliPoses, FramesChangeRotationAndTranslation) {
  // A body at (1, 2, 3) east-north-up facing east (FLU aligned with ENU), written in NED/FRD:
  // t' = C_w t = (2, 1, -3); R' = C_w C_b^T = Rz(90 deg) in NED (facing east).
  const std::vector<double> pose = {1, 0, 0, 1, 0, 1, 0, 2, 0, 0, 1, 3, 0, 0, 0, 1};
  const CliResult r = run_cli({"convert", "--from", "matrix4", "--to", "matrix4", "--format", "csv",
                               "--from-frame", "enu:flu", "--to-frame", "ned:frd", exact(pose)});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::vector<double> expect = {0, -1, 0, 2, 1, 0, 0, 1, 0, 0, 1, -3, 0, 0, 0, 1};
  EXPECT_EQ(csv_numbers(r.out), expect);
}

TEST(CliPoses, BadInputNamesTheEntryAndExitsOne) {
  std::vector<double> bad = kMatrix4;
  bad[14] = 0.5;
  CliResult r = run_cli({"convert", "--from", "matrix4", "--to", "twist", exact(bad)});
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.err, "bottom row entry m43 = 0.5 should be 0")) << r.err;
  bad = kMatrix4;
  bad[10] = -1;  // reflection block
  r = run_cli({"convert", "--from", "matrix4", "--to", "twist", exact(bad)});
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.err, "rotation block (m11..m33): not a rotation: det = -1")) << r.err;
  r = run_cli({"convert", "--from", "matrix4", "--to", "twist", "1 2 3"});
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.err, "matrix4 takes 16 numbers")) << r.err;
  // In a log: the bad row is named, NaN written in its place, the others converted.
  const std::string good = exact(kMatrix4);
  bad = kMatrix4;
  bad[12] = 1;
  r = run_cli({"convert", "--from", "matrix4", "--to", "pose:xyz+quat", "--on-error", "nan"},
              good + "\n" + exact(bad) + "\n" + good + "\n");
  EXPECT_EQ(r.status, 0) << r.err;
  const auto rows = lines(r.out);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_TRUE(contains(rows[1], "nan"));
  EXPECT_EQ(csv_numbers(rows[2])[0], 1.0);
  EXPECT_TRUE(contains(r.err, "row 2")) << r.err;
  // A dual quaternion whose parts are not orthogonal.
  r = run_cli({"convert", "--from", "dualquat", "--to", "matrix4", "1 0 0 0 0.5 0 0 0"});
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.err, "not a unit dual quaternion")) << r.err;
  // Usage errors: exit 2.
  EXPECT_EQ(run_cli({"convert", "--from", "matrix4", "--to", "quat", good}).status, 2);
  EXPECT_EQ(run_cli({"convert", "--from", "pose:xyz+nothing", "--to", "matrix4", good}).status, 2);
}

}  // namespace
}  // namespace gimbal::test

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

// ---- gimbal check --from POSE ------------------------------------------------------------

/// The numbers of the json member `key` of `text` (nested arrays flattened; null as NaN).
std::vector<double> json_numbers(const std::string& text, const std::string& key) {
  const std::size_t at = text.find("\"" + key + "\":");
  if (at == std::string::npos) return {};
  std::size_t i = at + key.size() + 3, depth = 0, end = i;
  for (; end < text.size(); ++end) {
    const char c = text[end];
    if (c == '[') ++depth;
    if (c == ']' && depth > 0 && --depth == 0) {
      ++end;
      break;
    }
    if (depth == 0 && (c == ',' || c == '}')) break;
  }
  std::string inner;
  for (std::size_t k = i; k < end; ++k)
    if (text[k] != '[' && text[k] != ']') inner += text[k];
  std::vector<double> v;
  for (const double x : csv_numbers(inner)) v.push_back(x);
  if (inner == "null") v = {std::nan("")};
  return v;
}

/// Each line of `out` parsed by Python's json module; the keys asked for, printed one line
/// per object (an independent reader of the json: every line must be valid JSON).
std::string python_json(const std::string& out, const std::string& fields) {
  write_file(scratch_dir() + "/poses.json", out);
  write_file(scratch_dir() + "/poses.py",
             "import json, sys\n"
             "for line in open(sys.argv[1]):\n"
             "    o = json.loads(line)\n"
             "    print(' '.join(str(o.get(k)) for k in sys.argv[2].split(',')))\n");
  const CliResult py = run_program(
      GIMBAL_PYTHON3, {scratch_dir() + "/poses.py", scratch_dir() + "/poses.json", fields});
  EXPECT_EQ(py.status, 0) << py.err;
  return py.out;
}

TEST(CliPoses, CheckRigidTransformAndEachDefect) {
  // A rigid transform: exit 0, the measures, no nearest (it is its own).
  CliResult r = run_cli({"check", "--from", "matrix4", exact(kMatrix4)});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "a rigid transform\n")) << r.out;
  EXPECT_TRUE(contains(r.out, "det R = 1")) << r.out;
  EXPECT_FALSE(contains(r.out, "NOT")) << r.out;
  // 12 numbers: the top three rows.
  EXPECT_EQ(run_cli({"check", "--from", "matrix4",
                     exact(std::vector<double>(kMatrix4.begin(), kMatrix4.begin() + 12))})
                .status,
            0);
  // A wrong bottom row: the entry, the remedy, exit 3; the nearest rigid transform keeps R and
  // t and ends in 0 0 0 1, at distance |0.5| (only m43 changes).
  std::vector<double> bad = kMatrix4;
  bad[14] = 0.5;
  r = run_cli({"check", "--from", "matrix4", exact(bad)});
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_TRUE(contains(r.out,
                       "NOT a rigid transform: bottom row entry m43 = 0.5 should be 0 (off by 0.5 "
                       "> tolerance 1e-05); a 4x4 pose ends in 0 0 0 1: is it transposed "
                       "(column-major) or projective?"))
      << r.out;
  EXPECT_TRUE(contains(r.out, "nearest rigid transform (Frobenius distance 0.5)")) << r.out;
  // The transpose (column-major storage): recognised as such.
  std::vector<double> transposed(16);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      transposed[static_cast<std::size_t>(4 * i + j)] =
          kMatrix4[static_cast<std::size_t>(4 * j + i)];
  r = run_cli({"check", "--from", "matrix4", exact(transposed)});
  EXPECT_EQ(r.status, 3);
  EXPECT_TRUE(contains(r.out, "bottom row entry m41 = 1 should be 0")) << r.out;
  EXPECT_TRUE(contains(r.out, "it looks column-major")) << r.out;
  // A reflection block: det -1, refused at any tolerance; the nearest is a rotation at
  // Frobenius distance 2 (the singular values are all 1, one sign flips).
  bad = kMatrix4;
  bad[10] = -1;
  r = run_cli({"check", "--from", "matrix4", "--tol", "0.5", exact(bad)});
  EXPECT_EQ(r.status, 3);
  EXPECT_TRUE(contains(r.out, "rotation block (m11..m33): not a rotation: det = -1 <= 0")) << r.out;
  EXPECT_TRUE(contains(r.out, "Frobenius distance 2)")) << r.out;
  // Not orthogonal by 2e-3: refused at 1e-5 with the --tol that accepts it, accepted at 3e-3.
  bad = kMatrix4;
  bad[10] = 1.001;
  r = run_cli({"check", "--from", "matrix4", exact(bad)});
  EXPECT_EQ(r.status, 3);
  EXPECT_TRUE(contains(r.out, "max |M^T M - I| = 0.002")) << r.out;
  EXPECT_TRUE(contains(r.out, "--tol 0.0021 accepts it")) << r.out;
  EXPECT_EQ(run_cli({"check", "--from", "matrix4", "--tol", "3e-3", exact(bad)}).status, 0);
  // NaN: the entry named, exit 3 (read, and reported as the defect).
  r = run_cli({"check", "--from", "matrix4", "0 -1 0 1 1 0 0 2 0 0 1 nan 0 0 0 1"});
  EXPECT_EQ(r.status, 3);
  EXPECT_TRUE(contains(r.out, "NOT a rigid transform: value 12 (m34) is nan")) << r.out;
  // A wrong count: unreadable input, exit 1, what the POSE takes.
  r = run_cli({"check", "--from", "matrix4", "1 0 0 0 0 1 0 0 0 0 1 0 0 0 0"});
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.err, "too few numbers (check --from matrix4 takes 16 numbers")) << r.err;
  // Other POSEs: the same checks as convert, the pose shown as a 4x4 matrix when valid.
  r = run_cli(
      {"check", "--from", "pose:xyz+quat", "1 2 3 0.7071067811865476 0 0 0.7071067811865476"});
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(contains(r.out, "as a 4x4 matrix")) << r.out;
  r = run_cli({"check", "--from", "pose:xyz+quat", "1 2 3 1 0 0 0.1"});
  EXPECT_EQ(r.status, 3);
  EXPECT_TRUE(contains(r.out, "not a unit quaternion")) << r.out;
  r = run_cli({"check", "--from", "dualquat", "1 0 0 0 0.5 0 0 0"});
  EXPECT_EQ(r.status, 3);
  EXPECT_TRUE(contains(r.out, "not a unit dual quaternion")) << r.out;
  // Usage: a rotation REP other than matrix, an unknown POSE.
  EXPECT_EQ(run_cli({"check", "--from", "quat", "1 0 0 0"}).status, 2);
  EXPECT_EQ(run_cli({"check", "--from", "pose:xyz+nothing", "1 2 3"}).status, 2);
}

TEST(CliPoses, CheckLogKeepsEveryRow) {
  const std::string header = "t,m11,m12,m13,m14,m21,m22,m23,m24,m31,m32,m33,m34,m41,m42,m43,m44\n";
  const auto row = [](const char* t, std::vector<double> m) {
    return t + ("," + exact_row(m, ",")) + "\n";
  };
  std::vector<double> bottom = kMatrix4, nan_entry = kMatrix4;
  bottom[14] = 0.5;
  nan_entry[3] = std::nan("");
  const std::string unreadable = "0.3,0,-1,0,1,1,0,x,2,0,0,1,3,0,0,0,1\n";
  const std::string log = header + row("0.1", kMatrix4) + row("0.2", bottom) + unreadable +
                          row("0.4", nan_entry) + "\n" + row("0.5", kMatrix4);
  // json, --on-error nan: one object per data row, by row number, with the kept field; the
  // unreadable row as an error; valid JSON (Python's reader).
  CliResult r = run_cli(
      {"check", "--from", "matrix4", "--keep", "t", "--format", "json", "--on-error", "nan"}, log);
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_EQ(python_json(r.out, "row,keep,rigid,defect,entry,error"),
            "2 {'t': '0.1'} True none None None\n"
            "3 {'t': '0.2'} False bottom_row m43 None\n"
            "4 {'t': '0.3'} None None None column 8 (m23): not a number\n"
            "5 {'t': '0.4'} False non_finite m14 None\n"
            "7 {'t': '0.5'} True none None None\n");
  EXPECT_TRUE(contains(r.err, "gimbal: row 4, column 8 (m23): not a number")) << r.err;
  EXPECT_TRUE(contains(r.err, "1 of 5 rows unreadable")) << r.err;
  // The nearest of row 3 in json: the input with m43 = 0, at distance 0.5.
  const std::vector<std::string> objects = lines(r.out);
  ASSERT_EQ(objects.size(), 5u);
  std::vector<double> nearest = json_numbers(objects[1], "nearest");
  ASSERT_EQ(nearest.size(), 16u);
  for (std::size_t k = 0; k < 16; ++k) EXPECT_NEAR(nearest[k], kMatrix4[k], 1e-15) << k;
  EXPECT_EQ(json_numbers(objects[1], "distance"), (std::vector<double>{0.5}));
  // text, --on-error skip: the reports name the row and the kept field; the unreadable row is
  // on stderr only.
  r = run_cli({"check", "--from", "matrix4", "--keep", "t", "--on-error", "skip"}, log);
  EXPECT_EQ(r.status, 3);
  EXPECT_TRUE(contains(r.out, "row 2 (t=0.1): a rigid transform")) << r.out;
  EXPECT_TRUE(contains(r.out, "row 3 (t=0.2): NOT a rigid transform: bottom row entry m43"))
      << r.out;
  EXPECT_TRUE(contains(r.out, "row 7 (t=0.5): a rigid transform")) << r.out;
  EXPECT_FALSE(contains(r.out, "row 4")) << r.out;
  EXPECT_TRUE(contains(r.err, "(row skipped)")) << r.err;
  // --on-error stop: the reports before the bad row are written, then exit 1.
  r = run_cli({"check", "--from", "matrix4", "--keep", "t"}, log);
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.out, "row 3 (t=0.2)")) << r.out;
  EXPECT_FALSE(contains(r.out, "row 5")) << r.out;
  // --columns by name in another order: a quaternion log.
  r = run_cli({"check", "--from", "pose:xyz+quat", "--columns", "x,y,z,qw,qx,qy,qz", "--keep", "t"},
              "t,qx,qy,qz,qw,x,y,z\n1,0,0,0,1,5,6,7\n2,0,0,0,2,5,6,7\n");
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_TRUE(contains(r.out, "row 2 (t=1): a rigid transform")) << r.out;
  EXPECT_TRUE(contains(r.out, "row 3 (t=2): NOT a rigid transform: not a unit quaternion"))
      << r.out;
  // All rigid: exit 0; nothing readable: exit 1.
  EXPECT_EQ(run_cli({"check", "--from", "matrix4"}, exact(kMatrix4) + "\n").status, 0);
  EXPECT_EQ(run_cli({"check", "--from", "matrix4", "--on-error", "skip"}, "1 2 3\n").status, 1);
}

TEST(CliPoses, CheckOfMatricesHasTheLogMachineryToo) {
  // The 3x3 check reads a log the same way: a header, --keep, NaN read as the defect.
  const std::string log =
      "t,r11,r12,r13,r21,r22,r23,r31,r32,r33\n1,1,0,0,0,1,0,0,0,1\n"
      "2,1,0,0,0,1,0,0,0,-1\n3,1,0,0,0,nan,0,0,0,1\n4,1,0,0,0,1,0,0,0,?\n";
  CliResult r = run_cli({"check", "--keep", "t", "--format", "json", "--on-error", "nan"}, log);
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_EQ(python_json(r.out, "row,keep,rotation,defect,error"),
            "2 {'t': '1'} True none None\n3 {'t': '2'} False reflection None\n"
            "4 {'t': '3'} False non_finite None\n5 {'t': '4'} None None column 10 (r33): not a "
            "number\n");
  r = run_cli({"check", "--columns", "r11,r12,r13,r21,r22,r23,r31,r32,r33", "--keep", "t"},
              "t,r11,r12,r13,r21,r22,r23,r31,r32,r33\n1,1,0,0,0,1,0,0,0,1\n");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "row 2 (t=1): a rotation")) << r.out;
  // --columns and friends are for a log: a usage error with VALUES.
  EXPECT_EQ(run_cli({"check", "--keep", "t", "1 0 0 0 1 0 0 0 1"}).status, 2);
}

TEST(CliPoses, ConvertWritesPosesAsJson) {
  // One pose, --to pose:xyz+quat: t and (cos 45, 0, 0, sin 45).
  CliResult r = run_cli({"convert", "--from", "matrix4", "--to", "pose:xyz+quat", "--format",
                         "json", exact(kMatrix4)});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(json_numbers(r.out, "translation"), (std::vector<double>{1, 2, 3}));
  const std::vector<double> q = json_numbers(r.out, "quat_wxyz");
  ASSERT_EQ(q.size(), 4u);
  EXPECT_NEAR(q[0], std::sqrt(0.5), 1e-16);
  EXPECT_NEAR(q[3], std::sqrt(0.5), 1e-16);
  EXPECT_FALSE(contains(r.out, "units")) << r.out;  // no angles in it
  // Every representation: the matrix as given; the screw of Rz(90) with t = (1, 2, 3): axis
  // z through the fixed point p of the xy part, (I - Rz) p = (1, 2): p = (-1/2, 3/2); pitch
  // = t_z / angle = 3 / (pi/2); the twist's omega = (0, 0, pi/2).
  r = run_cli({"convert", "--from", "matrix4", "--format", "json", exact(kMatrix4)});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(json_numbers(r.out, "matrix4"), kMatrix4);
  const std::vector<double> point = json_numbers(r.out, "point");
  ASSERT_EQ(point.size(), 3u);
  EXPECT_NEAR(point[0], -0.5, 1e-15);
  EXPECT_NEAR(point[1], 1.5, 1e-15);
  EXPECT_NEAR(point[2], 0, 1e-15);
  EXPECT_NEAR(json_numbers(r.out, "pitch").at(0), 6 / kPi<double>, 1e-15);
  EXPECT_NEAR(json_numbers(r.out, "twist_omega_v").at(2), kPi<double> / 2, 1e-15);
  EXPECT_EQ(python_json(r.out, "units"), "rad\n");
  // A pure translation: pitch null (infinite), angle the distance |t| in any unit.
  r = run_cli({"convert", "--from", "pose:xyz+quat", "--format", "json", "--deg", "3 4 0 1 0 0 0"});
  EXPECT_TRUE(contains(r.out, "\"pitch\":null,\"angle\":5}")) << r.out;
  // A stream: json without --to (default), the rows numbered, kept fields, error rows.
  r = run_cli({"convert", "--from", "matrix4", "--to", "pose:xyz+euler:ZYX", "--deg", "--format",
               "json", "--keep", "t", "--on-error", "nan"},
              "t,m11,m12,m13,m14,m21,m22,m23,m24,m31,m32,m33,m34,m41,m42,m43,m44\n0.1," +
                  exact_row(kMatrix4, ",") + "\n0.2,1,0,0,0,0,1,0,0,0,0,1,0,0,0,9,1\n");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(python_json(r.out, "row,keep,units"), "2 {'t': '0.1'} deg\n3 {'t': '0.2'} None\n");
  const std::vector<std::string> rows = lines(r.out);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_NEAR(json_numbers(rows[0], "angles").at(0), 90, 1e-13);
  EXPECT_TRUE(contains(rows[1], "\"error\":\"columns 2-17 (m11,")) << rows[1];
  r = run_cli({"convert", "--from", "twist"}, "0 0 0 1 2 3\n");  // no --to: json
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "{\"row\":1,\"units\":\"rad\",\"matrix4\":[[1,0,0,1],")) << r.out;
  // A pose stream as csv is the default with --to.
  r = run_cli({"convert", "--from", "matrix4", "--to", "twist"}, exact(kMatrix4) + "\n");
  EXPECT_EQ(csv_numbers(r.out).size(), 6u) << r.out;
}

}  // namespace
}  // namespace gimbal::test

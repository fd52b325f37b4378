// gimbal convert on the real binary: every REP to every REP against the library, degrees,
// exact csv round trip, json, and the text output's gimbal-lock notes.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "cli_model.hpp"
#include "cli_runner.hpp"
#include "gimbal_test/closed_forms.hpp"

namespace gimbal::test {
namespace {

// Degrees at the edges: the seed's ZYX matrix written out entry by entry (seed, section 3)
// for psi = 30, theta = 20, phi = 10 degrees, against `--deg` on the command line.
TEST(ConvertDegrees, SeedZyxClosedForm) {
  const CliResult r = run_cli({"convert", "--from", "euler:ZYX", "--to", "matrix", "--deg",
                               "--format", "csv", "30", "20", "10"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto got = csv_numbers(lines(r.out).at(0));
  const LD d = 3.141592653589793238462643383279502884L / 180;
  const auto want = test::tutorial_zyx_matrix<LD>(30 * d, 20 * d, 10 * d);
  ASSERT_EQ(got.size(), 9u);
  for (int k = 0; k < 9; ++k)
    EXPECT_NEAR(got[k], static_cast<double>(want[k]), 4e-16) << "entry " << k;
  // and back: the angles in degrees, to within a few ulp of 30 / 20 / 10
  const CliResult back = run_cli({"convert", "--from", "matrix", "--to", "euler:ZYX", "--deg",
                                  "--format", "csv", exact_row(got)});
  ASSERT_EQ(back.status, 0) << back.err;
  const auto angles = csv_numbers(lines(back.out).at(0));
  EXPECT_NEAR(angles.at(0), 30, 1e-13);
  EXPECT_NEAR(angles.at(1), 20, 1e-13);
  EXPECT_NEAR(angles.at(2), 10, 1e-13);
}

// A value written by --format csv reads back as the same double: matrix -> matrix returns
// the input bit for bit (subnormal entries included; -0 is written 0, the one change), and
// euler/quat outputs equal the library's doubles exactly.
TEST(CsvRoundTrip, WrittenValuesReadBackExactly) {
  std::mt19937_64 rng(test_seed());
  std::string input;
  std::vector<std::vector<double>> rows;
  for (int i = 0; i < 200; ++i) {
    const Mat3d R = random_rotation<double>(rng);
    rows.emplace_back(R.m.begin(), R.m.end());
  }
  rows.push_back({1, -0.0, 0, 0, 1, 4.9406564584124654e-324, -0.0, -2.2250738585072014e-308, 1});
  for (const auto& v : rows) input += exact_row(v) + "\n";
  const CliResult r =
      run_cli({"convert", "--from", "matrix", "--to", "matrix", "--format", "csv"}, input);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto out = lines(r.out);
  ASSERT_EQ(out.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto got = csv_numbers(out[i]);
    ASSERT_EQ(got.size(), 9u);
    for (std::size_t k = 0; k < 9; ++k) {
      const double want = rows[i][k] == 0 ? 0.0 : rows[i][k];  // signed zero printed as 0
      EXPECT_EQ(std::memcmp(&got[k], &want, sizeof(double)), 0)
          << "row " << i + 1 << " entry " << k << ": wrote " << out[i];
    }
  }
  for (const char* to : {"euler:ZYX", "quat:xyzw"}) {
    const CliResult e = run_cli({"convert", "--from", "matrix", "--to", to}, input);
    ASSERT_EQ(e.status, 0) << e.err;
    const auto eout = lines(e.out);
    ASSERT_EQ(eout.size(), rows.size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const Mat3d M = Mat3d::from_rows(rows[i][0], rows[i][1], rows[i][2], rows[i][3], rows[i][4],
                                       rows[i][5], rows[i][6], rows[i][7], rows[i][8]);
      std::vector<double> want;
      if (std::strcmp(to, "euler:ZYX") == 0) {
        const auto a = to_euler(M, Convention::zyx_intrinsic()).angles;
        want = {a.first, a.second, a.third};
      } else {
        const auto q = to_quaternion(M).to_xyzw();
        want.assign(q.begin(), q.end());
      }
      const auto got = csv_numbers(eout[i]);
      ASSERT_EQ(got.size(), want.size());
      for (std::size_t k = 0; k < got.size(); ++k)
        EXPECT_EQ(got[k], want[k]) << to << " row " << i + 1;
    }
  }
}

// --format json: every line is one JSON object that Python's json module parses, with the
// numbers of the requested representation (or of all of them) exactly as the library's.
TEST(Json, OneObjectPerRotationParsesWithPython) {
  std::mt19937_64 rng(test_seed() + 1);
  std::vector<Mat3d> rotations;
  for (int i = 0; i < 20; ++i) rotations.push_back(random_rotation<double>(rng));
  rotations.push_back(Mat3d::from_rows(0, 0, 1, 0, 1, 0, -1, 0, 0));  // pitch 90 deg exactly: lock
  std::string input;
  for (const Mat3d& R : rotations)
    input += exact_row(std::vector<double>(R.m.begin(), R.m.end())) + "\n";
  const CliResult r = run_cli({"convert", "--from", "matrix", "--format", "json"}, input);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string json_path = scratch_dir() + "/all.json";
  write_file(json_path, r.out);
  // Python flattens each object: row, matrix, quat_wxyz, axis, angle, rotvec, euler angles,
  // alternate, gimbal_lock, then the convention; repr() keeps every double exact.
  const std::string script =
      "import json, sys\n"
      "for line in open(sys.argv[1]):\n"
      "    o = json.loads(line)\n"
      "    e = o['euler']\n"
      "    v = [o['row']] + sum(o['matrix'], []) + o['quat_wxyz'] + o['axis_angle']['axis'] + "
      "[o['axis_angle']['angle']] + o['rotvec'] + e['angles'] + e['alternate'] + "
      "[int(e['gimbal_lock'])]\n"
      "    print(','.join(repr(float(x)) for x in v) + ',' + e['convention'] + ',' + o['units'])\n";
  write_file(scratch_dir() + "/flatten.py", script);
  const CliResult py = run_program(GIMBAL_PYTHON3, {scratch_dir() + "/flatten.py", json_path});
  ASSERT_EQ(py.status, 0) << py.err;
  const auto out = lines(py.out);
  ASSERT_EQ(out.size(), rotations.size());
  for (std::size_t i = 0; i < rotations.size(); ++i) {
    const std::string row = out[i];
    ASSERT_TRUE(contains(row, ",xyz,rad")) << row;  // Euler angles of rpy for non-Euler input
    const auto got = csv_numbers(row.substr(0, row.find(",xyz,rad")));
    ASSERT_EQ(got.size(), 1u + 9 + 4 + 3 + 1 + 3 + 3 + 3 + 1);
    const Mat3d& R = rotations[i];
    const Quatd q = to_quaternion(R);
    const AxisAngled aa = to_axis_angle(q);
    const Vec3d rv = to_rotation_vector(q).vector();
    const auto s = to_euler(R, Convention::rpy());
    std::vector<double> want{double(i + 1)};
    want.insert(want.end(), R.m.begin(), R.m.end());
    for (double x : q.to_wxyz()) want.push_back(x);
    want.insert(want.end(), {aa.axis[0], aa.axis[1], aa.axis[2], aa.angle, rv[0], rv[1], rv[2]});
    want.insert(want.end(), {s.angles.first, s.angles.second, s.angles.third});
    want.insert(want.end(), {s.alternate.first, s.alternate.second, s.alternate.third});
    want.push_back(s.gimbal_lock ? 1.0 : 0.0);
    for (std::size_t k = 0; k < want.size(); ++k)
      EXPECT_EQ(got[k], want[k]) << "object " << i + 1 << " field " << k;
  }
  const std::string last = out.back().substr(0, out.back().find(",xyz,rad"));
  EXPECT_EQ(csv_numbers(last).back(), 1.0) << "the last rotation is at gimbal lock";
}

// The json of one Euler rotation at lock names the determined combination and the split.
TEST(Json, GimbalLockFields) {
  const CliResult r = run_cli({"convert", "--from", "euler:ZYX", "--to", "euler:ZYX", "--deg",
                               "--format", "json", "40", "90", "15"});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string script =
      "import json, sys\n"
      "e = json.loads(sys.stdin.read())['euler']\n"
      "print(e['gimbal_lock'], e['determined'], repr(float(e['determined_angle'])), e['split'], "
      "repr(float(e['angles'][2])))\n";
  write_file(scratch_dir() + "/lock.py", script);
  const CliResult py = run_program(GIMBAL_PYTHON3, {scratch_dir() + "/lock.py"}, r.out);
  ASSERT_EQ(py.status, 0) << py.err;
  // Seed erratum E4: at theta = +90 deg only psi - phi = 40 - 15 = 25 deg is determined.
  const auto words = lines(py.out).at(0);
  EXPECT_TRUE(contains(words, "True first-third 25.0")) << words;
  EXPECT_TRUE(contains(words, "third=0 0.0")) << words;
}

// Text output for people: both solutions, and the notes at and near gimbal lock.
TEST(TextOutput, BothSolutionsAndLockNotes) {
  const CliResult plain =
      run_cli({"convert", "--from", "euler:ZYX", "--to", "euler:ZYX", "--deg", "30", "20", "10"});
  ASSERT_EQ(plain.status, 0) << plain.err;
  EXPECT_TRUE(contains(plain.out, "solution 1:  a1 = 30")) << plain.out;
  // the second branch: theta' = 180 - 20, outer angles moved by 180 (seed erratum E3)
  EXPECT_TRUE(contains(plain.out, "solution 2:  a1 = -150")) << plain.out;
  EXPECT_TRUE(contains(plain.out, "a2 = 160")) << plain.out;
  EXPECT_FALSE(contains(plain.out, "gimbal lock")) << plain.out;

  const CliResult lock =
      run_cli({"convert", "--from", "euler:ZYX", "--to", "euler:ZYX", "--deg", "40", "90", "15"});
  ASSERT_EQ(lock.status, 0) << lock.err;
  EXPECT_TRUE(contains(lock.out, "gimbal lock")) << lock.out;
  EXPECT_TRUE(contains(lock.out, "a1 - a3 (first minus third angle) = 25 deg")) << lock.out;
  EXPECT_TRUE(contains(lock.out, "a3 (third) set to 0")) << lock.out;
  EXPECT_TRUE(contains(lock.out, "solution 1:  a1 = 25  a2 = 90  a3 = 0")) << lock.out;

  const CliResult first = run_cli({"convert", "--from", "euler:ZYX", "--to", "euler:ZYX", "--deg",
                                   "--lock-split", "first", "40", "90", "15"});
  EXPECT_TRUE(contains(first.out, "solution 1:  a1 = 0  a2 = 90  a3 = -25")) << first.out;

  // theta = -90 deg: the sum psi + phi = 55 deg is what is left.
  const CliResult minus =
      run_cli({"convert", "--from", "euler:ZYX", "--to", "euler:ZYX", "--deg", "40", "-90", "15"});
  EXPECT_TRUE(contains(minus.out, "a1 + a3 (first plus third angle) = 55 deg")) << minus.out;

  // 1e-7 deg from the pole: not locked, both solutions, and a near-lock warning.
  const CliResult near = run_cli(
      {"convert", "--from", "euler:ZYX", "--to", "euler:ZYX", "--deg", "40", "89.9999999", "15"});
  EXPECT_TRUE(contains(near.out, "near gimbal lock")) << near.out;
  EXPECT_TRUE(contains(near.out, "solution 2:")) << near.out;
  EXPECT_TRUE(contains(near.out, "a1 - a3 = 25")) << near.out;

  // proper Euler lock at a2 = 0 fixes the sum
  const CliResult proper =
      run_cli({"convert", "--from", "euler:ZXZ", "--to", "euler:ZXZ", "--deg", "40", "0", "15"});
  EXPECT_TRUE(contains(proper.out, "a1 + a3 (first plus third angle) = 55 deg")) << proper.out;
}

// Without --to: every representation, Euler in the input's convention (or rpy).
TEST(TextOutput, AllRepresentations) {
  const CliResult r = run_cli(
      {"convert", "--from", "matrix", "--deg", "0", "-1", "0", "1", "0", "0", "0", "0", "1"});
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* section : {"Rotation matrix", "Quaternion w x y z", "Axis-angle",
                              "Rotation vector", "Euler angles xyz (extrinsic"})
    EXPECT_TRUE(contains(r.out, section)) << section << "\n" << r.out;
  // 90 degrees about z: axis (0, 0, 1), angle 90, yaw a3 = 90 in rpy
  EXPECT_TRUE(contains(r.out, "axis 0  0  1  angle 90")) << r.out;
  EXPECT_TRUE(contains(r.out, "solution 1:  roll = 0  pitch = 0  yaw = 90")) << r.out;  // rpy names
  const CliResult e = run_cli({"convert", "--from", "euler:zxz", "0.1", "0.2", "0.3"});
  EXPECT_TRUE(contains(e.out, "Euler angles zxz (extrinsic, proper Euler")) << e.out;
}

// Stream mode reads spaces, tabs, commas, comments, blank lines, CRLF and a last row without
// '\n', and writes one row per data row.
TEST(Stream, RowSyntax) {
  const std::string input =
      "# header\n\n1 0 0\t0 1 0 0 0 1\r\n  0,-1,0, 1,0,0, 0,0,1  # 90 deg about z\n\n0 1 0 -1 0 0 "
      "0 0 1";
  const CliResult r = run_cli({"convert", "--from", "matrix", "--to", "rotvec", "--deg"}, input);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto out = lines(r.out);
  ASSERT_EQ(out.size(), 3u) << r.out;
  EXPECT_EQ(csv_numbers(out[0]), (std::vector<double>{0, 0, 0}));
  EXPECT_NEAR(csv_numbers(out[1]).at(2), 90, 1e-13);
  EXPECT_NEAR(csv_numbers(out[2]).at(2), -90, 1e-13);
  const CliResult text =
      run_cli({"convert", "--from", "quat", "--to", "quat:xyzw", "--format", "text"}, "1 0 0 0\n");
  EXPECT_EQ(text.out, "0 0 0 1\n");  // text in stream mode: space-separated
}

}  // namespace
}  // namespace gimbal::test

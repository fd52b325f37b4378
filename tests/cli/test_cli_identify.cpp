// `gimbal identify`: exit statuses, the JSON it writes (read back with Python's json module, an
// independent parser), the tolerance taken from the printed digits, stream input and errors.
// Samples are built here from the elementary rotations written out (docs/conventions.md).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"

namespace {

using gimbal::test::CliResult;
using gimbal::test::contains;
using gimbal::test::run_cli;
using gimbal::test::run_program;

using M3 = std::array<double, 9>;

M3 mul(const M3& a, const M3& b) {
  M3 c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) c[3 * i + j] += a[3 * i + k] * b[3 * k + j];
  return c;
}
M3 rx(double a) { return {1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a)}; }
M3 ry(double a) { return {std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a)}; }
M3 rz(double a) { return {std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1}; }

/// ROS setRPY(roll, pitch, yaw): R = Rz(yaw) Ry(pitch) Rx(roll).
M3 rpy(double roll, double pitch, double yaw) { return mul(rz(yaw), mul(ry(pitch), rx(roll))); }

std::vector<std::string> numbers(const std::vector<double>& v, int digits = 17) {
  std::vector<std::string> out;
  for (double x : v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*g", digits, x);
    out.emplace_back(buf);
  }
  return out;
}

std::vector<std::string> fixed(const std::vector<double>& v, int decimals) {
  std::vector<std::string> out;
  for (double x : v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, x);
    out.emplace_back(buf);
  }
  return out;
}

std::vector<std::string> identify_args(const std::string& rep, const std::vector<std::string>& rot,
                                       const std::vector<std::string>& angles,
                                       std::vector<std::string> extra = {}) {
  std::vector<std::string> a{"identify", "--rotation", rep};
  a.insert(a.end(), rot.begin(), rot.end());
  a.push_back("--angles");
  a.insert(a.end(), angles.begin(), angles.end());
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

/// Runs a Python expression over the JSON document `json` (bound to `d`) and returns its output.
std::string python_on_json(const std::string& json, const std::string& expression) {
  const std::string path = gimbal::test::scratch_dir() + "/identify.json";
  gimbal::test::write_file(path, json);
  const CliResult r = run_program(
      GIMBAL_PYTHON3,
      {"-c", "import json; d = json.load(open('" + path + "')); print(" + expression + ")"});
  EXPECT_EQ(r.status, 0) << r.err;
  return r.out;
}

// Full-precision values (17 significant digits when printed): a short text such as "-0.5" is
// read as rounded to one decimal (docs/identify.md, "Tolerance").
const double kRoll = 0.3141592653589793, kPitch = -0.5772156649015329, kYaw = 2.718281828459045;

TEST(CliIdentify, RosRpyMatrixIsFoundWithItsNamedSoftware) {
  const M3 R = rpy(kRoll, kPitch, kYaw);
  const CliResult r = run_cli(
      identify_args("matrix", numbers({R.begin(), R.end()}), numbers({kRoll, kPitch, kYaw})));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "fits: 1 group")) << r.out;
  EXPECT_TRUE(contains(r.out, "ROS tf2 Matrix3x3::getRPY(roll, pitch, yaw)")) << r.out;
  EXPECT_TRUE(contains(r.out, "Rotation.from_matrix(R).as_euler(\"xyz\")")) << r.out;
}

TEST(CliIdentify, JsonNamesTheHypothesisAndTheResidual) {
  const M3 R = rpy(kRoll, kPitch, kYaw);
  // Printed as yaw, pitch, roll in degrees: intrinsic ZYX in letter order.
  const double d = 180 / 3.14159265358979323846;
  const CliResult r =
      run_cli(identify_args("matrix", numbers({R.begin(), R.end()}),
                            numbers({kYaw * d, kPitch * d, kRoll * d}), {"--format", "json"}));
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string got = python_on_json(
      r.out,
      "d['matched'], len(d['groups']), d['best_residual'] <= 1e-12, "
      "sorted((m['convention'], m['frame'], tuple(m['printed']), m['units'], m['transposed']) for "
      "m in d['groups'][0]['members']), "
      "any('getEulerYPR' in s for s in d['groups'][0]['named_software']), "
      "[c['library'] for c in d['groups'][0]['calls']][:4], d['sample_reports'][0]['degenerate']");
  EXPECT_EQ(got,
            "True 1 True [('ZYX', 'intrinsic', (1, 2, 3), 'deg', False), ('xyz', 'extrinsic', (3, "
            "2, 1), 'deg', False)] "
            "False ['gimbal C++', 'gimbal Python', 'gimbal CLI', 'SciPy'] []\n");
}

TEST(CliIdentify, UnrelatedAnglesGiveNoMatchAndStatus4) {
  const M3 R = rpy(kRoll, kPitch, kYaw);
  CliResult r =
      run_cli(identify_args("matrix", numbers({R.begin(), R.end()}), {"0.7", "-1.1", "0.25"}));
  EXPECT_EQ(r.status, 4) << r.out << r.err;
  EXPECT_TRUE(contains(r.out, "no match")) << r.out;
  r = run_cli(identify_args("matrix", numbers({R.begin(), R.end()}), {"0.7", "-1.1", "0.25"},
                            {"--format", "json"}));
  EXPECT_EQ(r.status, 4);
  EXPECT_EQ(
      python_on_json(r.out,
                     "d['matched'], d['groups'], d['best_residual'] > 1e-3, len(d['nearest']) > 0"),
      "False [] True True\n");
}

TEST(CliIdentify, ToleranceFollowsThePrintedDigits) {
  // A w-last quaternion and degrees printed to 4 decimals fit; the same text held to 1e-12 rad
  // does not: the tolerance comes from the digits.
  const double h = 0.5;
  const double q[4] = {std::sin(h / 2), 0, 0, std::cos(h / 2)};  // 0.5 rad about x, x y z w
  const auto rot = fixed({q[0], q[1], q[2], q[3]}, 4);
  const auto ang = fixed({h * 180 / 3.14159265358979323846, 0.0, 0.0}, 4);
  CliResult r = run_cli(identify_args("quat", rot, ang, {"--format", "json"}));
  ASSERT_EQ(r.status, 0) << r.err;
  // A rotation about x with two zero angles fits many groups: flagged, with advice.
  EXPECT_EQ(python_on_json(r.out,
                           "d['matched'], 'zero_angle' in d['sample_reports'][0]['degenerate'], "
                           "len(d['advice']) > 0, d['sample_reports'][0]['tolerance'] > 1e-5"),
            "True True True True\n");
  r = run_cli(identify_args("quat", rot, ang, {"--tol", "1e-12"}));
  EXPECT_EQ(r.status, 4) << r.out;
}

TEST(CliIdentify, StreamOfSamplesNarrowsToOneGroup) {
  // Two quaternions (x y z w) with their getRPY angles: together one group (w last, Hamilton
  // or the equivalent JPL-transposed reading).
  std::string rows = "# x y z w roll pitch yaw\n";
  for (const auto& a : std::vector<std::array<double, 3>>{{0.3, -0.5, 2.0}, {-1.2, 0.4, 0.9}}) {
    const double cr = std::cos(a[0] / 2), sr = std::sin(a[0] / 2), cp = std::cos(a[1] / 2),
                 sp = std::sin(a[1] / 2), cy = std::cos(a[2] / 2), sy = std::sin(a[2] / 2);
    // q = qz(yaw) qy(pitch) qx(roll), written out.
    const double w = cy * cp * cr + sy * sp * sr, x = cy * cp * sr - sy * sp * cr,
                 y = cy * sp * cr + sy * cp * sr, z = sy * cp * cr - cy * sp * sr;
    for (const auto& s : numbers({x, y, z, w, a[0], a[1], a[2]})) rows += s + ",";
    rows.back() = '\n';
  }
  const CliResult r = run_cli({"identify", "--rotation", "quat", "--format", "json"}, rows);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(python_on_json(
                r.out,
                "d['samples'], len(d['groups']), d['advice'], "
                "sorted({(m['convention'], m['quaternion_order'], m['product'], m['transposed']) "
                "for m in d['groups'][0]['members']})"),
            "2 1 [] [('ZYX', 'xyzw', 'hamilton', False), ('ZYX', 'xyzw', 'jpl', True), "
            "('xyz', 'xyzw', 'hamilton', False), ('xyz', 'xyzw', 'jpl', True)]\n");
}

TEST(CliIdentify, BadInputIsStatus1AndUsageErrorsStatus2) {
  CliResult r = run_cli(identify_args("matrix", {"1", "0", "0", "0", "1", "0", "0", "0.10000", "1"},
                                      {"0", "0", "0"}));
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.err, "sample 1: the matrix is not a rotation")) << r.err;
  r = run_cli(
      identify_args("matrx", {"1", "0", "0", "0", "1", "0", "0", "0", "1"}, {"0", "0", "0"}));
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.err, "unknown REP")) << r.err;
  r = run_cli(identify_args("matrix", {"1", "0", "0", "0", "1", "0", "0", "0"}, {"0", "0", "0"}));
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.err, "too few numbers")) << r.err;
  r = run_cli(identify_args("quat", {"1", "0", "0", "0"}, {"0", "nan", "0"}));
  EXPECT_EQ(r.status, 1);
  r = run_cli({"identify", "--rotation", "matrix", "1", "0", "0", "0", "1", "0", "0", "0", "1"});
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(contains(r.err, "--angles")) << r.err;
  r = run_cli(identify_args("matrix", {"1", "0", "0", "0", "1", "0", "0", "0", "1"},
                            {"0", "0", "0"}, {"--format", "xml"}));
  EXPECT_EQ(r.status, 2);
  r = run_cli({"identify", "--rotation", "quat"}, "1 0 0 0 0 0 0\n1 0 0 0 0 0\n");
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.err, "row 2")) << r.err;
  r = run_cli({"identify", "--help"});
  EXPECT_EQ(r.status, 0);
  EXPECT_TRUE(contains(r.out, "--rotation")) << r.out;
}

TEST(CliIdentify, EulerInputAndNegativeValues) {
  // The rotation given as Euler angles of a known convention; the printed angles are the same
  // rotation in ZYZ, negative numbers included (values, never options).
  const CliResult r =
      run_cli(identify_args("euler:ZYZ", {"-0.4", "1.1", "-2.5"}, {"-2.5", "1.1", "-0.4"}));
  ASSERT_EQ(r.status, 0) << r.err;
  // Printed in reverse: ZYZ printed (t3, t2, t1), the same group as extrinsic zyz in letter order.
  EXPECT_TRUE(contains(r.out, "extrinsic zyz, printed (t1, t2, t3), radians")) << r.out;
}

/// Runs the `gimbal CLI` call printed for the first group, with the sample's numbers put in,
/// and returns its three angles in the printed order.
std::vector<double> run_printed_cli_call(const std::string& json, const std::vector<double>& rot) {
  std::string code = python_on_json(
      json, "[c['code'] for c in d['groups'][0]['calls'] if c['library'] == 'gimbal CLI'][0]");
  code.pop_back();  // '\n'
  std::string order = "a1, a2, a3";
  if (const auto at = code.find("# printed order: ("); at != std::string::npos)
    order = code.substr(at + 18, code.find(')', at) - at - 18);
  code = code.substr(0, code.find('#'));
  std::vector<std::string> args;
  std::stringstream words(code);
  for (std::string w; words >> w;) {
    const bool neg = w[0] == '-' && w.size() > 1 && (w[1] == 'p' || w[1] == 'r');
    const std::string name = neg ? w.substr(1) : w;
    int index = -1;
    if (name.size() == 2 && name[0] == 'p') index = name[1] - '0';
    if (name.size() == 3 && name[0] == 'r') index = (name[1] - '1') * 3 + (name[2] - '1');
    if (index >= 0) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.17g",
                    neg ? -rot[std::size_t(index)] : rot[std::size_t(index)]);
      w = buf;
    }
    args.push_back(w);
  }
  EXPECT_EQ(args.front(), "gimbal");
  args.erase(args.begin());
  args.insert(args.end(), {"--format", "csv"});
  const CliResult r = run_cli(args);
  EXPECT_EQ(r.status, 0) << code << r.err;
  bool ok = false;
  const std::vector<double> a = gimbal::test::csv_numbers(r.out.substr(0, r.out.find('\n')), &ok);
  EXPECT_TRUE(ok && a.size() == 3) << r.out;
  std::vector<double> printed;
  for (std::size_t k = 0; k < 3; ++k) printed.push_back(a.at(std::size_t(order[4 * k + 1] - '1')));
  return printed;
}

TEST(CliIdentify, PrintedCliCallReproducesThePrintedAngles) {
  // Intrinsic ZYX, printed (roll, yaw, pitch) in degrees, of the transpose; and a w-first
  // quaternion printed by extrinsic zxz in letter order.
  const double d = 180 / 3.14159265358979323846;
  const M3 R = mul(rz(kYaw), mul(ry(kPitch), rx(kRoll)));
  M3 Rt{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) Rt[3 * i + j] = R[3 * j + i];
  const std::vector<double> printed{kRoll * d, kYaw * d, kPitch * d};
  CliResult r = run_cli(identify_args("matrix", numbers({Rt.begin(), Rt.end()}), numbers(printed),
                                      {"--format", "json"}));
  ASSERT_EQ(r.status, 0) << r.err;
  std::vector<double> got = run_printed_cli_call(r.out, {Rt.begin(), Rt.end()});
  for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(got[k], printed[k], 1e-9) << k;
  // zxz (0.4, 1.2, -2.2): R = Rz(-2.2) Rx(1.2) Rz(0.4), quaternion w x y z written out.
  const double a = 0.4, b = 1.2, c = -2.2;
  const double w = std::cos(b / 2) * std::cos((a + c) / 2),
               x = std::sin(b / 2) * std::cos((a - c) / 2),
               y = std::sin(b / 2) * std::sin((a - c) / 2),
               z = std::cos(b / 2) * std::sin((a + c) / 2);
  r = run_cli(
      identify_args("quat", numbers({w, x, y, z}), numbers({a, b, c}), {"--format", "json"}));
  ASSERT_EQ(r.status, 0) << r.err;
  got = run_printed_cli_call(r.out, {w, x, y, z});
  const std::vector<double> want{a, b, c};
  for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(got[k], want[k], 1e-9) << k;
}

}  // namespace

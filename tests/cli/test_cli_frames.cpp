// gimbal convert --from-frame / --to-frame and gimbal frames on the real binary, against the
// published maps (Unity ROS-TCP-Connector, mavros, OpenCV/OpenGL) and closed forms written
// here; usage errors exit 2 with the reason.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "cli_runner.hpp"

namespace gimbal::test {
namespace {

std::vector<double> one_csv(const std::vector<std::string>& args) {
  const CliResult r = run_cli(args);
  EXPECT_EQ(r.status, 0) << r.err;
  const auto rows = lines(r.out);
  EXPECT_EQ(rows.size(), 1u) << r.out;
  bool ok = false;
  const auto v = rows.empty() ? std::vector<double>{} : csv_numbers(rows[0], &ok);
  EXPECT_TRUE(ok) << r.out;
  return v;
}

double sign_free_distance(const std::vector<double>& a, const std::vector<double>& b) {
  double dm = 0, dp = 0;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
    dm = std::fmax(dm, std::abs(a[i] - b[i]));
    dp = std::fmax(dp, std::abs(a[i] + b[i]));
  }
  return a.size() == b.size() ? std::fmin(dm, dp) : 1e300;
}

// A rotation about (1, 2, 3)/|.| by 0.7 rad, x y z w.
std::vector<double> make_q() {
  const double n = std::sqrt(14.0), s = std::sin(0.35);
  return {s / n, 2 * s / n, 3 * s / n, std::cos(0.35)};
}
const std::vector<double> kQ = make_q();

std::vector<std::string> quat_args() {
  std::vector<std::string> a;
  for (double x : kQ) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", x);
    a.emplace_back(buf);
  }
  return a;
}

/// x y z w -> 3x3 row-major (the textbook formula, references [2] of docs/references.md).
std::vector<double> quat_matrix(const std::vector<double>& q) {
  const double x = q[0], y = q[1], z = q[2], w = q[3];
  return {1 - 2 * (y * y + z * z), 2 * (x * y - w * z),     2 * (x * z + w * y),
          2 * (x * y + w * z),     1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
          2 * (x * z - w * y),     2 * (y * z + w * x),     1 - 2 * (x * x + y * y)};
}

std::vector<double> mul(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> c(9, 0.0);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) c[3 * i + j] += a[3 * i + k] * b[3 * k + j];
  return c;
}
std::vector<double> transpose(const std::vector<double>& a) {
  return {a[0], a[3], a[6], a[1], a[4], a[7], a[2], a[5], a[8]};
}

std::vector<std::string> cat(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace

TEST(CliFrames, UnityConnectorQuaternionRule) {
  // ROS-TCP-Connector FLU.ConvertToRUF(q) = (-q.y, q.z, q.x, -q.w) (references [23]).
  const auto out = one_csv(cat({"convert", "--from", "quat:xyzw", "--to", "quat:xyzw", "--format",
                                "csv", "--from-frame", "flu", "--to-frame", "unity"},
                               quat_args()));
  const std::vector<double> connector = {-kQ[1], kQ[2], kQ[0], -kQ[3]};
  EXPECT_LE(sign_free_distance(out, connector), 1e-15);
}

TEST(CliFrames, MavrosEnuFluToNedFrdMatrix) {
  // C_w = ENU -> NED (mavros: swap x, y; negate z), C_b = FLU -> FRD = diag(1, -1, -1)
  // (references [24]); R' = C_w R C_b^T.
  const std::vector<double> Cw = {0, 1, 0, 1, 0, 0, 0, 0, -1};
  const std::vector<double> Cb = {1, 0, 0, 0, -1, 0, 0, 0, -1};
  const auto expected = mul(mul(Cw, quat_matrix(kQ)), transpose(Cb));
  for (const char* from : {"enu:flu", "ros", "ENU:FLU"}) {
    const auto out = one_csv(cat({"convert", "--from", "quat:xyzw", "--to", "matrix", "--format",
                                  "csv", "--from-frame", from, "--to-frame", "ned:frd"},
                                 quat_args()));
    ASSERT_EQ(out.size(), 9u);
    for (int k = 0; k < 9; ++k) EXPECT_NEAR(out[k], expected[k], 1e-15) << from << " " << k;
  }
}

TEST(CliFrames, RosRpyToPx4YawPitchRoll) {
  // ROS (roll, pitch, yaw) in ENU/FLU is PX4 (roll, -pitch, 90 deg - yaw) in NED/FRD; written
  // as ZYX (yaw, pitch, roll).
  const auto out =
      one_csv({"convert", "--from", "euler:rpy", "--to", "euler:ZYX", "--deg", "--format", "csv",
               "--from-frame", "ros", "--to-frame", "px4", "10", "20", "30"});
  ASSERT_EQ(out.size(), 3u);
  EXPECT_NEAR(out[0], 60, 1e-12);
  EXPECT_NEAR(out[1], -20, 1e-12);
  EXPECT_NEAR(out[2], 10, 1e-12);
}

TEST(CliFrames, OpenCvToOpenGlCameraFlip) {
  // world_from_cam: R' = R diag(1, -1, -1) (references [17], [18]).
  const auto R = quat_matrix(kQ);
  std::vector<std::string> args = {"convert",    "--from",     "matrix",    "--to",
                                   "matrix",     "--format",   "csv",       "--from-frame",
                                   "enu:opencv", "--to-frame", "enu:opengl"};
  for (double x : R) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", x);
    args.emplace_back(buf);
  }
  const auto out = one_csv(args);
  ASSERT_EQ(out.size(), 9u);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      EXPECT_NEAR(out[3 * i + j], (j == 0 ? 1 : -1) * R[3 * i + j], 1e-15);
}

TEST(CliFrames, StreamRowsAndRoundTrip) {
  std::string input;
  for (int k = 0; k < 5; ++k) {
    const double a = 0.4 * k - 0.9;
    input +=
        std::to_string(std::sin(a / 2)) + "," + "0,0," + std::to_string(std::cos(a / 2)) + "\n";
  }
  const CliResult there = run_cli({"convert", "--from", "quat:xyzw", "--to", "quat:xyzw",
                                   "--from-frame", "ros", "--to-frame", "unity"},
                                  input);
  ASSERT_EQ(there.status, 0) << there.err;
  ASSERT_EQ(lines(there.out).size(), 5u);
  const CliResult back = run_cli({"convert", "--from", "quat:xyzw", "--to", "quat:xyzw",
                                  "--from-frame", "unity", "--to-frame", "ros", "--digits", "17"},
                                 there.out);
  ASSERT_EQ(back.status, 0) << back.err;
  const auto in_rows = lines(input), out_rows = lines(back.out);
  ASSERT_EQ(out_rows.size(), 5u);
  for (std::size_t k = 0; k < 5; ++k)
    EXPECT_LE(sign_free_distance(csv_numbers(out_rows[k]), csv_numbers(in_rows[k])), 1e-6)
        << k;  // the input rows carry 6 decimals
}

TEST(CliFrames, UsageErrorsExit2WithTheReason) {
  const struct {
    std::vector<std::string> frames;
    const char* phrase;
  } kBad[] = {
      {{"--from-frame", "ros"}, "--from-frame needs --to-frame too"},
      {{"--to-frame", "ros"}, "--to-frame needs --from-frame too"},
      {{"--from-frame", "enu:ffu", "--to-frame", "ros"}, "lie on the same line"},
      {{"--from-frame", "ros", "--to-frame", "ned:fqd"}, "unknown letter 'q'"},
      {{"--from-frame", "feu", "--to-frame", "ros"}, "mixes body letters"},
      {{"--from-frame", "mars", "--to-frame", "ros"}, "world:body"},
      {{"--from-frame", "ros", "--to-frame", "enu:unity"}, "would be a reflection"},
      {{"--from-frame", "unity:flu", "--to-frame", "ros"}, "source frames mix handedness"},
  };
  for (const auto& b : kBad) {
    const CliResult r = run_cli(
        cat(cat({"convert", "--from", "quat", "--to", "matrix"}, b.frames), {"1", "0", "0", "0"}));
    EXPECT_EQ(r.status, 2) << b.phrase << ": " << r.err;
    EXPECT_TRUE(contains(r.err, b.phrase)) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
}

TEST(CliFrames, FramesListsThePresets) {
  const CliResult r = run_cli({"frames"});
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* s : {"enu", "ned", "flu", "frd", "rdf", "rub", "unity", "unreal", "blender",
                        "gltf", "ros", "px4", "ENU:FLU", "NED:FRD", "RUF:RUF"})
    EXPECT_TRUE(contains(r.out, s)) << s;
  EXPECT_TRUE(contains(r.out, "unity    RUF  left")) << r.out;
  EXPECT_TRUE(contains(r.out, "references [19]")) << r.out;
}

TEST(CliFrames, IdentifyFramesFindsRosRpyAfterEnuNedFluFrd) {
  // The rotation as given is ENU:FLU; the printed numbers are roll, pitch, yaw of the NED:FRD
  // attitude, computed here with the textbook ZYX formulas (roll = atan2(r32, r33), pitch =
  // -asin(r31), yaw = atan2(r21, r11)), three samples.
  const std::vector<double> Cw = {0, 1, 0, 1, 0, 0, 0, 0, -1};
  const std::vector<double> Cb = {1, 0, 0, 0, -1, 0, 0, 0, -1};
  std::string input;
  const auto g17 = [](double x) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", x);
    return std::string(buf);
  };
  for (int k = 0; k < 3; ++k) {
    // About (1, k, 1) / |.| by 2 h.
    const double n = std::sqrt(2.0 + k * k), h = 0.4 + 0.5 * k, sh = std::sin(h);
    const std::vector<double> qu = {sh / n, sh * k / n, sh / n, std::cos(h)};
    const auto R = quat_matrix(qu);
    const auto P = mul(mul(Cw, R), transpose(Cb));
    for (double x : R) input += g17(x) + " ";
    input += g17(std::atan2(P[7], P[8])) + " " + g17(-std::asin(P[6])) + " " +
             g17(std::atan2(P[3], P[0])) + "\n";
  }
  const CliResult r =
      run_cli({"identify", "--rotation", "matrix", "--frames", "--format", "json"}, input);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto first = r.out.find("\"frames\":[{\"from\":\"ENU:FLU\",\"to\":\"NED:FRD\"");
  EXPECT_NE(first, std::string::npos) << r.out.substr(0, 400);
  // Without --frames nothing fits these samples.
  const CliResult plain = run_cli({"identify", "--rotation", "matrix"}, input);
  EXPECT_EQ(plain.status, 4) << plain.out;
  // Unrelated numbers: nothing fits with --all-frames either (exit 4).
  std::string junk;
  for (int k = 0; k < 3; ++k) {
    const auto R = quat_matrix(kQ);
    for (double x : R) junk += g17(x) + " ";
    junk += std::to_string(0.3 + k) + " " + std::to_string(-1.1 + 0.2 * k) + " " +
            std::to_string(2.0 - k) + "\n";
  }
  const CliResult none = run_cli({"identify", "--rotation", "matrix", "--all-frames"}, junk);
  EXPECT_EQ(none.status, 4) << none.out;
  EXPECT_TRUE(contains(none.out, "frame changes: 1151 tried, 0 fit")) << none.out;
}

}  // namespace gimbal::test

// The web page's model, natively: what the WebAssembly module computes, checked against
// independent formulas (the tutorial's closed-form ZYX matrix) and identities.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "gimbal/gimbal.hpp"
#include "gimbal_test/closed_forms.hpp"
#include "page.hpp"
#include "paste.hpp"

namespace {

using gimbal::web::handle_request;
using gimbal::web::parse_pasted;

std::string request(std::initializer_list<std::pair<const char*, std::string>> fields) {
  std::string r;
  for (const auto& [k, v] : fields) r += std::string(r.empty() ? "" : "\x1f") + k + "=" + v;
  return handle_request(r);
}

/// The numbers of the first `"values":[...]` after `anchor` in a JSON answer.
std::vector<double> values_after(const std::string& json, const std::string& anchor) {
  const std::size_t at = json.find(anchor);
  EXPECT_NE(at, std::string::npos) << anchor << " in " << json;
  std::size_t p = json.find("\"values\":[", at);
  EXPECT_NE(p, std::string::npos);
  p += 10;
  std::vector<double> out;
  while (json[p] != ']') {
    char* end = nullptr;
    out.push_back(std::strtod(json.c_str() + p, &end));
    p = static_cast<std::size_t>(end - json.c_str());
    if (json[p] == ',') ++p;
  }
  return out;
}

TEST(WebPaste, EveryFormatReadsTheSameNumbers) {
  const double want[9] = {0, -1, 0, 1, 0, 0, 0, 0, 1};
  for (const char* text :
       {"0 -1 0 1 0 0 0 0 1", "0, -1, 0\n1, 0, 0\n0, 0, 1\n",
        "array([[ 0., -1.,  0.],\n       [ 1.,  0.,  0.],\n       [ 0.,  0.,  1.]])",
        "np.array([[0, -1, 0], [1, 0, 0], [0, 0, 1]])", "[0 -1 0; 1 0 0; 0 0 1]",
        "[[0,-1,0],[1,0,0],[0,0,1]]", "+0 -1 0 1 0 0 0 0 1e0"}) {
    double v[9];
    const auto r = parse_pasted(text, 9, "r11 ... r33", v);
    ASSERT_TRUE(r.ok) << text << ": " << r.message;
    for (int i = 0; i < 9; ++i) EXPECT_EQ(v[i], want[i]) << text;
  }
}

TEST(WebPaste, ErrorsSayWhatAndWhere) {
  double v[9];
  const auto expect = [&](const char* text, std::size_t n, const std::string& message,
                          std::size_t offset) {
    const auto r = parse_pasted(text, n, "names", v);
    EXPECT_FALSE(r.ok) << text;
    EXPECT_EQ(r.message, message) << text;
    EXPECT_EQ(r.offset, offset) << text;
  };
  expect("1 x 3", 3, "value 2 (\"x\"), column 3: not a number", 2);
  expect("1 2\n3 nan", 4, "value 4 (\"nan\"), line 2, column 3: NaN is not allowed", 6);
  expect("1 -inf 3", 3, "value 2 (\"-inf\"), column 3: infinity is not allowed", 2);
  expect("1 1e400 3", 3, "value 2 (\"1e400\"), column 3: number too large for a double", 2);
  expect("0x10 1 2", 3, "value 1 (\"0x10\"), column 1: not a number", 0);
  expect("1,,2", 3, "column 2: empty field (nothing between this comma and the next separator)", 1);
  expect("1 2", 3, "column 4: too few numbers, found 2 (3 numbers: names)", 3);
  expect("1 2 3 4", 3, "column 7: too many numbers (3 numbers: names)", 6);
  expect("[1 2 3", 3, "column 1: '[' is never closed", 0);
  expect("1 2 3]", 3, "column 6: ']' without a matching '['", 5);
  expect("  ", 3, "no numbers given (3 numbers: names)", 2);
  // A subnormal is a number, as strtod reads it.
  const auto r = parse_pasted("1e-310 0 0", 3, "names", v);
  EXPECT_TRUE(r.ok);
  EXPECT_EQ(v[0], 1e-310);
}

TEST(WebModel, ZyxMatrixIsTheTutorialsClosedForm) {
  const std::string a = request({{"from", "euler:ZYX"}, {"deg", "1"}, {"values", "30, 20, 10"}});
  ASSERT_NE(a.find("\"ok\":true"), std::string::npos) << a;
  const double d = M_PI / 180;
  // The tutorial's ZYX = Rz(psi) Ry(theta) Rx(phi), entry by entry.
  const auto want = gimbal::test::tutorial_zyx_matrix(30 * d, 20 * d, 10 * d);
  const auto m = values_after(a, "\"rep\":\"matrix\"");
  ASSERT_EQ(m.size(), 9u);
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(m[i], want[i], 4e-16) << i;
  const auto e = values_after(a, "\"rep\":\"euler:ZYX\"");
  ASSERT_EQ(e.size(), 3u);
  EXPECT_NEAR(e[0], 30, 1e-13);
  EXPECT_NEAR(e[1], 20, 1e-13);
  EXPECT_NEAR(e[2], 10, 1e-13);
}

// Poses and frames (docs/web.md, "Poses and frames"): the closed forms of the pose outputs and of
// the ENU:FLU -> NED:FRD change, C_w = [0 1 0; 1 0 0; 0 0 -1], C_b = diag(1, -1, -1).
TEST(WebModel, PoseOutputsAndFrameChangeAreTheClosedForms) {
  const std::string a = request({{"from", "euler:ZYX"},
                                 {"deg", "1"},
                                 {"values", "30, 20, 10"},
                                 {"t", "1, 2, 3"},
                                 {"ff", "enu:flu"},
                                 {"tf", "ned:frd"}});
  ASSERT_NE(a.find("\"ok\":true"), std::string::npos) << a;
  const double d = M_PI / 180;
  const auto R = gimbal::test::tutorial_zyx_matrix(30 * d, 20 * d, 10 * d);  // row-major
  const double Cw[9] = {0, 1, 0, 1, 0, 0, 0, 0, -1};
  const double Cb[9] = {1, 0, 0, 0, -1, 0, 0, 0, -1};
  double want[9];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double s = 0;
      for (int k = 0; k < 3; ++k)
        for (int l = 0; l < 3; ++l) s += Cw[3 * i + k] * R[3 * k + l] * Cb[3 * j + l];
      want[3 * i + j] = s;
    }
  const auto m = values_after(a, "\"rep\":\"matrix\"");
  ASSERT_EQ(m.size(), 9u);
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(m[i], want[i], 4e-16) << i;
  const auto m4 = values_after(a, "\"rep\":\"matrix4\"");
  ASSERT_EQ(m4.size(), 16u);
  const double t[3] = {2, 1, -3};  // C_w (1, 2, 3)
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(m4[4 * i + j], want[3 * i + j], 4e-16);
    EXPECT_EQ(m4[4 * i + 3], t[i]);
    EXPECT_EQ(m4[12 + i], 0);
  }
  EXPECT_EQ(m4[15], 1);
  const auto xyzq = values_after(a, "\"rep\":\"pose:xyz+quat\"");
  ASSERT_EQ(xyzq.size(), 7u);
  EXPECT_EQ(xyzq[0], 2);
  EXPECT_EQ(xyzq[1], 1);
  EXPECT_EQ(xyzq[2], -3);
  // A pure translation: twist (0, 0, 0, p), dual quaternion (1, 0, 0, 0; 0, p / 2).
  const std::string b = request({{"from", "rotvec"}, {"values", "0 0 0"}, {"t", "1 -2 3"}});
  EXPECT_EQ(values_after(b, "\"rep\":\"twist\""), (std::vector<double>{0, 0, 0, 1, -2, 3}));
  EXPECT_EQ(values_after(b, "\"rep\":\"dualquat\""),
            (std::vector<double>{1, 0, 0, 0, 0, 0.5, -1, 1.5}));
  // Errors name their field.
  EXPECT_NE(
      request({{"from", "rotvec"}, {"values", "0 0 0"}, {"t", "1 2"}}).find("\"field\":\"t\""),
      std::string::npos);
  EXPECT_NE(
      request({{"from", "rotvec"}, {"values", "0 0 0"}, {"ff", "enu:unity"}, {"tf", "ned:frd"}})
          .find("mix handedness"),
      std::string::npos);
}

TEST(WebModel, LockIsReportedWithTheDeterminedCombination) {
  const std::string a = request({{"from", "euler:ZYX"}, {"deg", "1"}, {"values", "40 90 15"}});
  EXPECT_NE(a.find("\"gimbal_lock\":true,\"lock\":\"difference\""), std::string::npos) << a;
  const std::string b = request({{"from", "euler:ZYX"}, {"deg", "1"}, {"values", "40 -90 15"}});
  EXPECT_NE(b.find("\"lock\":\"sum\""), std::string::npos) << b;
  const auto e = values_after(b, "\"rep\":\"euler:ZYX\"");
  EXPECT_NEAR(e[0], 55, 1e-12);  // yaw + roll, third angle set to 0
  EXPECT_EQ(e[2], 0);
}

TEST(WebModel, UserTextStaysData) {
  for (const char* hostile :
       {"<img src=x onerror=alert(1)>", "\"};alert(1);//", "</script><script>x</script>"}) {
    const std::string a = request({{"from", "euler:ZYX"}, {"values", hostile}});
    EXPECT_NE(a.find("\"ok\":false"), std::string::npos) << a;
    EXPECT_EQ(a.find('<'), std::string::npos) << a;
    EXPECT_EQ(a.find('>'), std::string::npos) << a;
  }
  const std::string bad_rep = request({{"from", "<b>"}, {"values", "1 2 3"}});
  EXPECT_NE(bad_rep.find("unknown REP \\\"\\u003cb\\u003e\\\""), std::string::npos) << bad_rep;
}

TEST(WebModel, ABadToleranceIsAnError) {
  for (const char* tol : {"abc", "-1", "nan", "1e999"}) {
    const std::string a = request({{"from", "euler:ZYX"}, {"values", "1 2 3"}, {"tol", tol}});
    EXPECT_NE(a.find("\"field\":\"tol\""), std::string::npos) << tol << ": " << a;
  }
  EXPECT_NE(
      request({{"from", "euler:ZYX"}, {"values", "1 2 3"}, {"tol", "1e-6"}}).find("\"ok\":true"),
      std::string::npos);
}

/// The JSON string after `"key":"` in a JSON answer (the first one), unescaped (\" \\ and the
/// \u00XX the writer uses for < > &).
std::string string_after(const std::string& json, const std::string& key) {
  const std::string anchor = "\"" + key + "\":\"";
  std::size_t p = json.find(anchor);
  EXPECT_NE(p, std::string::npos) << key << " in " << json;
  if (p == std::string::npos) return {};
  std::string out;
  for (p += anchor.size(); p < json.size() && json[p] != '"'; ++p) {
    if (json[p] == '\\' && json[p + 1] == 'u') {
      out += static_cast<char>(std::strtol(json.substr(p + 2, 4).c_str(), nullptr, 16));
      p += 5;
      continue;
    }
    if (json[p] == '\\') ++p;
    out += json[p];
  }
  return out;
}

/// The number after `"key":` in a JSON answer (the first one).
double number_after(const std::string& json, const std::string& key) {
  const std::size_t p = json.find("\"" + key + "\":");
  EXPECT_NE(p, std::string::npos) << key << " in " << json;
  return p == std::string::npos ? std::nan("")
                                : std::strtod(json.c_str() + p + key.size() + 3, nullptr);
}

// The input tolerance policy (docs/guarantees.md, "Input tolerance"), as the CLI applies it.

TEST(WebModel, DefaultToleranceIsTheInputTolerance) {
  const std::string a = request({{"op", "defaults"}});
  EXPECT_EQ(number_after(a, "tolerance"), gimbal::kInputTolerance<double>) << a;
  EXPECT_EQ(number_after(a, "tolerance"), 1e-5) << a;  // the documented value
  const std::string m = request({{"from", "matrix"}, {"values", "1 0 0 0 1 0 0 0 1"}});
  EXPECT_EQ(number_after(m, "tolerance"), 1e-5) << m;  // the verdict's, with no tol field
  EXPECT_NE(request({{"from", "euler:ZYX"}, {"values", "1 2 3"}, {"tol", "x"}})
                .find("the default is 1e-05"),
            std::string::npos);
}

TEST(WebModel, RotationPrintedToSixDecimalsIsAccepted) {
  // ZYX (30, 20, 10) degrees from the tutorial's closed form, printed with 6 decimals: off by
  // up to 5e-7 per entry, so max |M^T M - I| is about 1e-6, inside 1e-5 and outside 1e-9.
  const double d = M_PI / 180;
  const auto exact = gimbal::test::tutorial_zyx_matrix(30 * d, 20 * d, 10 * d);
  std::string printed;
  for (double x : exact) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6f ", x);
    printed += buf;
  }
  const std::string a = request({{"from", "matrix"}, {"values", printed}, {"to", "euler:ZYX"}});
  ASSERT_NE(a.find("\"ok\":true"), std::string::npos) << a;
  EXPECT_NE(a.find("\"rotation\":true"), std::string::npos) << a;
  EXPECT_EQ(a.find("\"replaced\""), std::string::npos) << a;  // used as it is
  const auto e = values_after(a, "\"rep\":\"euler:ZYX\"");
  ASSERT_EQ(e.size(), 3u);
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(e[i] / d, 30.0 - 10 * i, 1e-4) << i;  // 6 decimals: ~1e-6 rad
  // The same text with the old 1e-9 tolerance is refused, with the measured deviation.
  const std::string b = request({{"from", "matrix"}, {"values", printed}, {"tol", "1e-9"}});
  EXPECT_NE(b.find("\"ok\":false"), std::string::npos) << b;
  EXPECT_NE(string_after(b, "message").find("> tolerance 1e-09"), std::string::npos) << b;
}

TEST(WebModel, ReflectionIsRefusedWithAndWithoutTheNearestRotation) {
  for (const char* ortho : {"0", "1"})
    for (const char* tol : {"", "0.5", "3"}) {
      const std::string a = request(
          {{"from", "matrix"}, {"values", "1 0 0 0 1 0 0 0 -1"}, {"ortho", ortho}, {"tol", tol}});
      const std::string where = std::string("ortho=") + ortho + " tol=" + tol + ": " + a;
      EXPECT_NE(a.find("\"ok\":false"), std::string::npos) << where;
      EXPECT_EQ(string_after(a, "message"),
                "not a rotation: det = -1 <= 0 (a reflection; max |M^T M - I| = 0); neither "
                "\"Rotation tolerance\" nor "
                "\"Use the nearest rotation\" accepts a matrix with det <= 0")
          << where;
      // The verdict and the nearest rotation are shown as information, marked as not usable.
      EXPECT_NE(a.find("\"rotation\":false,\"reason\":\"a reflection"), std::string::npos) << where;
      EXPECT_EQ(number_after(a, "determinant"), -1) << where;
      EXPECT_EQ(values_after(a, "\"nearest\""), (std::vector<double>{1, 0, 0, 0, 1, 0, 0, 0, 1}))
          << where;
      EXPECT_EQ(number_after(a, "distance"), 2) << where;  // |diag(0, 0, -2)|_F
      EXPECT_NE(a.find("\"nearest_usable\":false"), std::string::npos) << where;
    }
  // Singular (det = 0) likewise, also with a huge tolerance.
  const std::string z =
      request({{"from", "matrix"}, {"values", "1 0 0 0 1 0 0 0 0"}, {"ortho", "1"}, {"tol", "10"}});
  EXPECT_NE(string_after(z, "message").find("det = 0 <= 0 (singular"), std::string::npos) << z;
  EXPECT_NE(z.find("\"rotation\":false,\"reason\":\"singular"), std::string::npos) << z;
}

TEST(WebModel, MatrixOffByTwoHundredthsIsRefusedWithTheMeasuredDeviation) {
  // diag(1, 1, 1.01): M^T M - I = diag(0, 0, 1.01^2 - 1) = 0.0201, det - 1 = 0.01.
  const std::string values = "1 0 0 0 1 0 0 0 1.01";
  const std::string a = request({{"from", "matrix"}, {"values", values}});
  EXPECT_NE(a.find("\"ok\":false"), std::string::npos) << a;
  EXPECT_EQ(string_after(a, "message"),
            "not a rotation: max |M^T M - I| = 0.0201, |det M - 1| = 0.01 > tolerance 1e-05; "
            "\"Rotation tolerance\" "
            "0.021 accepts it as it is, \"Use the nearest rotation\" replaces it by the nearest "
            "rotation");
  EXPECT_NEAR(number_after(a, "orthogonality_error"), 1.01 * 1.01 - 1, 1e-15);
  EXPECT_NEAR(number_after(a, "determinant"), 1.01, 1e-15);
  // The tolerance the message offers accepts it as it is (the matrix output is the input).
  const std::string b = request({{"from", "matrix"}, {"values", values}, {"tol", "0.021"}});
  ASSERT_NE(b.find("\"ok\":true"), std::string::npos) << b;
  EXPECT_EQ(values_after(b, "\"rep\":\"matrix\""),
            (std::vector<double>{1, 0, 0, 0, 1, 0, 0, 0, 1.01}));
  EXPECT_EQ(b.find("\"replaced\""), std::string::npos) << b;
  // Just below the deviation it is still refused.
  EXPECT_NE(request({{"from", "matrix"}, {"values", values}, {"tol", "0.02"}}).find("\"ok\":false"),
            std::string::npos);
  // "Use the nearest rotation": the identity, 0.01 away (Frobenius), said in the answer.
  const std::string c = request({{"from", "matrix"}, {"values", values}, {"ortho", "1"}});
  ASSERT_NE(c.find("\"ok\":true"), std::string::npos) << c;
  EXPECT_EQ(values_after(c, "\"rep\":\"matrix\""),
            (std::vector<double>{1, 0, 0, 0, 1, 0, 0, 0, 1}));
  EXPECT_NE(c.find("using the nearest rotation (Frobenius distance 0.01)"), std::string::npos) << c;
  EXPECT_NE(c.find("\"nearest_usable\":true"), std::string::npos) << c;
  // The CLI snippet carries the options, so it accepts what the page accepted.
  EXPECT_NE(string_after(b, "cli").find("gimbal convert --from matrix --tol 0.021 1.0 0.0"),
            std::string::npos)
      << b;
  EXPECT_NE(string_after(c, "cli").find("--orthonormalize"), std::string::npos) << c;
}

TEST(WebModel, NonUnitQuaternionFollowsThePolicy) {
  // |(1, 0, 0, 0.1)| = sqrt(1.01): | |q| - 1 | = 0.00499 > 1e-5.
  const std::string a = request({{"from", "quat"}, {"values", "1 0 0 0.1"}});
  EXPECT_NE(a.find("\"ok\":false"), std::string::npos) << a;
  EXPECT_NE(string_after(a, "message")
                .find("not a unit quaternion: | |q| - 1 | = 0.00499 > tolerance 1e-05"),
            std::string::npos)
      << a;
  EXPECT_NE(string_after(a, "message").find("\"Rotation tolerance\" 0.005 accepts it (normalised)"),
            std::string::npos)
      << a;
  for (const auto& extra : {std::pair<const char*, const char*>{"tol", "0.005"}, {"ortho", "1"}}) {
    const std::string b =
        request({{"from", "quat"}, {"values", "1 0 0 0.1"}, {extra.first, extra.second}});
    ASSERT_NE(b.find("\"ok\":true"), std::string::npos) << b;
    const auto q = values_after(b, "\"rep\":\"quat\"");
    ASSERT_EQ(q.size(), 4u);
    const double n = std::sqrt(1.01);  // normalised
    EXPECT_NEAR(q[0], 1 / n, 1e-16);
    EXPECT_NEAR(q[3], 0.1 / n, 1e-16);
  }
}

TEST(WebModel, StepAnimationEndsAtTheBodyAndStartsAtTheIdentity) {
  const auto step = [](const char* s) {
    return request({{"op", "step"}, {"from", "euler:zxy"}, {"values", "0.3 -1.2 2.5"}, {"s", s}});
  };
  const auto numbers = [](const std::string& json, const std::string& key) {
    std::vector<double> out;
    std::size_t p = json.find(key);
    EXPECT_NE(p, std::string::npos) << key << " in " << json;
    for (p += key.size(); json[p] != ']';) {
      char* end = nullptr;
      out.push_back(std::strtod(json.c_str() + p, &end));
      p = static_cast<std::size_t>(end - json.c_str());
      if (json[p] == ',') ++p;
    }
    return out;
  };
  // The product of the three elementary rotations (from the angles read back off the matrix)
  // is the body's quaternion to rounding; at s = 0 nothing has turned yet.
  const auto body =
      numbers(request({{"from", "euler:zxy"}, {"values", "0.3 -1.2 2.5"}}), "\"body\":[");
  const auto end = numbers(step("3"), "\"q\":[");
  ASSERT_EQ(end.size(), 4u);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(end[i], body[i], 1e-15) << i;
  EXPECT_EQ(numbers(step("0"), "\"q\":["), (std::vector<double>{0, 0, 0, 1}));
}

}  // namespace

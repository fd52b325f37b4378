// The rows of docs/guarantees.md section 4 that the other CLI tests do not cover, on the real
// binary: huge finite angles give a rotation (against closed forms written out here from
// std::sin / std::cos), axes and rotation vectors beyond what the tool normalises are refused
// rather than answered wrongly, and --on-error skip drops every kind of rejected row.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>

#include "cli_runner.hpp"
#include "gimbal_test/support.hpp"

namespace gimbal::test {
namespace {

using LD = long double;

std::vector<double> csv_row(const CliResult& r) {
  const auto rows = lines(r.out);
  EXPECT_EQ(rows.size(), 1u) << r.out;
  if (rows.empty()) return {};
  bool ok = false;
  auto v = csv_numbers(rows[0], &ok);
  EXPECT_TRUE(ok) << rows[0];
  return v;
}

/// Rz(a1) Ry(a2) Rx(a3) entry by entry (seed section 1), from the double sines and cosines of
/// the given angles (std::sin/std::cos reduce any finite argument exactly).
Mat3<LD> zyx_closed_form(double a1, double a2, double a3) {
  const LD c1 = std::cos(a1), s1 = std::sin(a1), c2 = std::cos(a2), s2 = std::sin(a2);
  const LD c3 = std::cos(a3), s3 = std::sin(a3);
  return Mat3<LD>::from_rows(c1 * c2, c1 * s2 * s3 - s1 * c3, c1 * s2 * c3 + s1 * s3,  //
                             s1 * c2, s1 * s2 * s3 + c1 * c3, s1 * s2 * c3 - c1 * s3,  //
                             -s2, c2 * s3, c2 * c3);
}

Mat3<LD> as_matrix(const std::vector<double>& v) {
  Mat3<LD> M;
  for (std::size_t k = 0; k < 9 && k < v.size(); ++k) M.m[k] = v[k];
  return M;
}

void expect_rotation(const Mat3<LD>& M, const std::string& what) {
  EXPECT_SAME_MATRIX(M.transpose() * M, Mat3<LD>::identity(), 8 * 2.3e-16) << what;
  EXPECT_NEAR(static_cast<double>(determinant(M)), 1.0, 8 * 2.3e-16) << what;
}

// Huge finite angles (1e300 rad, 1e22, the largest double in degrees) are accepted and give
// the rotation std::sin/std::cos give: the CLI reduces them like the library (exactly).
TEST(CliGuarantees, HugeAnglesGiveARotation) {
  const std::vector<std::array<double, 3>> cases{
      {1e300, -1e300, 1e22}, {1e22, 0.5, -1e200}, {-1.7976931348623157e308, 1e300, 3.0}};
  for (const auto& a : cases) {
    const std::string row = exact_row({a[0], a[1], a[2]});
    const CliResult r =
        run_cli({"convert", "--from", "euler:ZYX", "--to", "matrix", "--format", "csv", row});
    ASSERT_EQ(r.status, 0) << row << "\n" << r.err;
    const Mat3<LD> M = as_matrix(csv_row(r));
    expect_rotation(M, row);
    EXPECT_SAME_MATRIX(M, zyx_closed_form(a[0], a[1], a[2]), 4 * 2.3e-16) << row;

    // Back to Euler angles: canonical ranges, and they reproduce the matrix.
    const CliResult e =
        run_cli({"convert", "--from", "euler:ZYX", "--to", "euler:ZYX", "--format", "csv", row});
    ASSERT_EQ(e.status, 0) << e.err;
    const auto b = csv_row(e);
    ASSERT_EQ(b.size(), 3u);
    for (double x : b) EXPECT_TRUE(x > -kPi<double> && x <= kPi<double>) << row << ": " << x;
    EXPECT_LE(std::abs(b[1]), kPi<double> / 2) << row;
    EXPECT_SAME_MATRIX(zyx_closed_form(b[0], b[1], b[2]), M, 1e-15) << row;
  }
  // In degrees: the largest finite value is converted to radians (finite) and gives a rotation.
  const CliResult d = run_cli({"convert", "--from", "euler:ZYX", "--to", "matrix", "--format",
                               "csv", "--deg", "1.7976931348623157e308", "-1e300", "1e20"});
  ASSERT_EQ(d.status, 0) << d.err;
  expect_rotation(as_matrix(csv_row(d)), "degrees");

  // Axis-angle with a huge angle: the quaternion (cos(a/2), sin(a/2) u), canonical sign.
  const CliResult q = run_cli({"convert", "--from", "axisangle", "--to", "quat", "--format", "csv",
                               "0", "0", "2", "1e300"});
  ASSERT_EQ(q.status, 0) << q.err;
  const auto w = csv_row(q);
  ASSERT_EQ(w.size(), 4u);
  LD c = std::cos(0.5e300), s = std::sin(0.5e300);
  if (c < 0) c = -c, s = -s;
  EXPECT_NEAR(w[0], static_cast<double>(c), 4 * 2.3e-16);
  EXPECT_EQ(w[1], 0.0);
  EXPECT_EQ(w[2], 0.0);
  EXPECT_NEAR(w[3], static_cast<double>(s), 4 * 2.3e-16);
}

// An input the tool does not normalise is refused with exit status 1 and a message; it is
// never answered with a wrong rotation. Today: an axis whose squared norm underflows (below
// ~1.5e-154) counts as the zero vector, one whose squared norm overflows (above ~1.3e154) is
// "too large to normalise", and so is a rotation vector of such a norm. Were the tool to
// accept them, the answer must be the rotation the input means: that is checked instead.
TEST(CliGuarantees, AxesAndRotationVectorsBeyondNormalisingAreRefused) {
  struct Case {
    std::vector<std::string> args;
    std::string refusal;
    std::array<double, 4> wxyz;  // the rotation the input means (canonical)
  };
  const double c = std::cos(0.5), s = std::sin(0.5);  // a 1 rad turn about +x
  const std::vector<Case> cases{
      {{"axisangle", "1e-200", "0", "0", "1"}, "the axis is the zero vector", {c, s, 0, 0}},
      {{"axisangle", "3e-310", "0", "0", "1"}, "the axis is the zero vector", {c, s, 0, 0}},
      {{"axisangle", "1e200", "0", "0", "1"}, "axis too large to normalise", {c, s, 0, 0}},
      {{"axisangle", "0", "0", "0", "1"}, "the axis is the zero vector", {}},
      {{"rotvec", "1e200", "0", "0"},
       "rotation vector too large",
       {std::abs(std::cos(0.5e200)), std::cos(0.5e200) < 0 ? -std::sin(0.5e200) : std::sin(0.5e200),
        0, 0}},
  };
  for (const Case& k : cases) {
    std::vector<std::string> args{"convert", "--from",   k.args[0], "--to",
                                  "quat",    "--format", "csv"};
    args.insert(args.end(), k.args.begin() + 1, k.args.end());
    const CliResult r = run_cli(args);
    std::string joined;
    for (const auto& a : k.args) joined += a + " ";
    if (r.status != 0) {
      EXPECT_EQ(r.status, 1) << joined;
      EXPECT_TRUE(contains(r.err, k.refusal)) << joined << "\n" << r.err;
      EXPECT_TRUE(r.out.empty()) << joined << "\n" << r.out;
    } else {
      ASSERT_FALSE(k.refusal == "the axis is the zero vector" && k.args[1] == "0")
          << "zero axis accepted";
      const auto w = csv_row(r);
      ASSERT_EQ(w.size(), 4u) << joined;
      for (std::size_t i = 0; i < 4; ++i) EXPECT_NEAR(w[i], k.wxyz[i], 4 * 2.3e-16) << joined << i;
    }
  }
}

// --on-error skip drops every kind of rejected row (NaN, Inf, reflection, not orthogonal, too
// few numbers) with its row and column, converts the others
// exactly as without skipping, and exits 0; the default stops at the first with status 1.
TEST(CliGuarantees, SkipDropsEveryRejectedRow) {
  const std::string id = "1 0 0 0 1 0 0 0 1";
  const std::string rz = "0 -1 0 1 0 0 0 0 1";  // 90 degrees about z
  const std::string in = id + "\n" + "1 0 0 0 1 0 0 0 nan\n" + rz + "\n" + "inf 0 0 0 1 0 0 0 1\n" +
                         "1 0 0 0 1 0 0 0 -1\n" + "2 0 0 0 2 0 0 0 2\n" + "1 0 0 0 1 0\n" + rz +
                         "\n";
  const std::vector<std::string> args{"convert", "--from",   "matrix", "--to",
                                      "quat",    "--format", "csv"};
  std::vector<std::string> skip = args;
  skip.insert(skip.end(), {"--on-error", "skip"});
  const CliResult r = run_cli(skip, in);
  EXPECT_EQ(r.status, 0) << r.err;
  const double h = std::sqrt(0.5);
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", h);
  const auto out = lines(r.out);
  ASSERT_EQ(out.size(), 3u) << r.out;
  EXPECT_EQ(out[0], "1,0,0,0");
  for (std::size_t i : {1u, 2u}) {
    const auto q = csv_numbers(out[i]);
    ASSERT_EQ(q.size(), 4u);
    EXPECT_NEAR(q[0], h, 2.3e-16);
    EXPECT_EQ(q[1], 0.0);
    EXPECT_EQ(q[2], 0.0);
    EXPECT_NEAR(q[3], h, 2.3e-16);
  }
  for (const char* m : {"row 2, column 17: NaN is not allowed (row skipped)",
                        "row 4, column 1: infinity is not allowed (row skipped)",
                        "row 5, columns 1-9: not a rotation: det = -1 <= 0 (a reflection",
                        "row 6, columns 1-9: not a rotation: max |M^T M - I| = ",
                        "row 7, column 12: too few numbers", "skipped 5 of 8 rows"})
    EXPECT_TRUE(contains(r.err, m)) << m << "\n" << r.err;

  const CliResult stop = run_cli(args, in);
  EXPECT_EQ(stop.status, 1);
  EXPECT_EQ(stop.out, "1,0,0,0\n");
  EXPECT_TRUE(contains(stop.err, "row 2, column 17: NaN is not allowed")) << stop.err;
  EXPECT_FALSE(contains(stop.err, "row 4")) << stop.err;
}

// A number of any length reads as strtod reads it: a tiny one written with many digits rounds to
// a subnormal or zero (never "too large"), and a huge one is refused. (The row parser once
// called every out-of-range token over 127 bytes "too large"; fuzz_row_parser's corpus keeps
// that input as regress-long-tiny-number-called-too-large.)
TEST(CliGuarantees, LongNumbersReadAsStrtodReadsThem) {
  const std::vector<std::string> tiny{
      "0." + std::string(130, '0') + "1e-300",
      "0." + std::string(320, '0') + "4940656458412465441765687928682213723651e-3",
      "-" + std::string(300, '0') + "1e-330",
      "0." + std::string(300, '0') + std::string(900, '9') + "e-10",
      "2."
      "47032822920623272088284396434110686182529901307162382212792841250337753635104375932649918180"
      "81799618989828234772285886546332835517796989819938739800539093906315035659515570226392290858"
      "39244910518443593180284993653615250031937045767824921936562366986365848075700158576926990370"
      "63119282795585513329278343384093519780155312465972635795746227664652728272200563740064854999"
      "77096599470454020828166226237857393450736339007967761930577506740176324673600968951340535537"
      "45851666113422376667860416215968046191446729184030053005753084904876539171138659164623952491"
      "26236538818796362393732804238910186723484976682350898633885879256283027559956575244555072551"
      "89313690836254779186948667994968324049705821028513185451396213837722826145437693412532098591"
      "327667236328125e-324",
      "2."
      "47032822920623272088284396434110686182529901307162382212792841250337753635104375932649918180"
      "81799618989828234772285886546332835517796989819938739800539093906315035659515570226392290858"
      "39244910518443593180284993653615250031937045767824921936562366986365848075700158576926990370"
      "63119282795585513329278343384093519780155312465972635795746227664652728272200563740064854999"
      "77096599470454020828166226237857393450736339007967761930577506740176324673600968951340535537"
      "45851666113422376667860416215968046191446729184030053005753084904876539171138659164623952491"
      "26236538818796362393732804238910186723484976682350898633885879256283027559956575244555072551"
      "89313690836254779186948667994968324049705821028513185451396213837722826145437693412532098591"
      "327667236328125000000001e-324",
  };
  for (const std::string& t : tiny) {
    double want = std::strtod(t.c_str(), nullptr);
    if (want == 0) want = 0;  // csv prints a signed zero as 0
    const CliResult r = run_cli({"convert", "--from", "matrix", "--to", "matrix", "--format", "csv",
                                 "1 " + t + " 0 0 1 0 0 0 1"});
    ASSERT_EQ(r.status, 0) << t.substr(0, 40) << "...\n" << r.err;
    const auto v = csv_row(r);
    ASSERT_EQ(v.size(), 9u);
    EXPECT_EQ(std::memcmp(&v[1], &want, sizeof want), 0)
        << t.substr(0, 40) << "...: " << v[1] << " vs " << want;
  }
  const CliResult big =
      run_cli({"convert", "--from", "rotvec", "--to", "rotvec", std::string(400, '1'), "0", "0"});
  EXPECT_EQ(big.status, 1);
  EXPECT_TRUE(contains(big.err, "number too large for a double")) << big.err;
}

}  // namespace
}  // namespace gimbal::test

namespace gimbal::test {
namespace {

// --orthonormalize of a quaternion at any scale gives the unit quaternion: (3, 4, 0, 0) * s
// for s tiny or huge comes back as (0.6, 0.8, 0, 0), never a non-unit answer.
TEST(CliGuarantees, OrthonormalizeQuaternionAtAnyScale) {
  for (const char* s : {"1e-160", "1e-300", "1e150"}) {
    const double scale = std::strtod(s, nullptr);
    const CliResult r = run_cli({"convert", "--from", "quat", "--to", "quat", "--format", "csv",
                                 "--orthonormalize", exact_row({3 * scale, 4 * scale, 0.0, 0.0})});
    ASSERT_EQ(r.status, 0) << s << "\n" << r.err;
    const std::vector<double> q = csv_row(r);
    ASSERT_EQ(q.size(), 4u);
    EXPECT_NEAR(q[0], 0.6, 1e-15) << s;
    EXPECT_NEAR(q[1], 0.8, 1e-15) << s;
    EXPECT_EQ(q[2], 0.0);
    EXPECT_EQ(q[3], 0.0);
  }
}

}  // namespace
}  // namespace gimbal::test

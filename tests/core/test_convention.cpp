// Conventions as values: every accepted spelling, every rejected one, names, the angle order.
#include <set>
#include <string>

#include "gimbal/convert/elementary.hpp"
#include "gimbal/convert/euler_to_matrix.hpp"
#include "gimbal/core/convention.hpp"
#include "gimbal_test/support.hpp"

using namespace gimbal;
using gimbal::test::frobenius_ld;

namespace {

const char* const kSequences[12] = {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX",
                                    "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"};

Axis axis_of(char c) {
  switch (c) {
    case 'X':
    case 'x':
      return Axis::x;
    case 'Y':
    case 'y':
      return Axis::y;
    default:
      return Axis::z;
  }
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(c - 'A' + 'a');
  return s;
}

}  // namespace

TEST(ConventionParse, UpperCaseIsIntrinsicLowerCaseIsExtrinsic) {
  for (const char* seq : kSequences) {
    const std::string up = seq, lo = lower(seq);
    const auto ci = Convention::parse(up);
    const auto ce = Convention::parse(lo);
    ASSERT_TRUE(ci.has_value()) << up;
    ASSERT_TRUE(ce.has_value()) << lo;
    EXPECT_EQ(ci->frame, Frame::intrinsic) << up;
    EXPECT_EQ(ce->frame, Frame::extrinsic) << lo;
    for (std::size_t k = 0; k < 3; ++k) {
      EXPECT_EQ(ci->axes[k], axis_of(seq[k])) << up;
      EXPECT_EQ(ce->axes[k], axis_of(seq[k])) << lo;
    }
    EXPECT_EQ(ci->is_proper(), seq[0] == seq[2]) << up;
  }
}

TEST(ConventionParse, Transforms3dRotatingAndStaticPrefixes) {
  // transforms3d: 'r' = rotating axes = intrinsic, 's' = static axes = extrinsic, letters in
  // the order the angles are given.
  for (const char* seq : kSequences) {
    const std::string lo = lower(seq);
    const auto r = Convention::parse("r" + lo);
    const auto s = Convention::parse("s" + lo);
    ASSERT_TRUE(r.has_value()) << "r" << lo;
    ASSERT_TRUE(s.has_value()) << "s" << lo;
    EXPECT_EQ(*r, *Convention::parse(seq)) << "r" << lo;
    EXPECT_EQ(*s, *Convention::parse(lo)) << "s" << lo;
  }
}

TEST(ConventionParse, Presets) {
  EXPECT_EQ(*Convention::parse("rpy"), Convention::parse("xyz").value());
  EXPECT_EQ(*Convention::parse("ypr"), Convention::parse("ZYX").value());
  EXPECT_EQ(Convention::rpy(), Convention::parse("xyz").value());
  EXPECT_EQ(Convention::zyx_intrinsic(), Convention::parse("ZYX").value());
  EXPECT_EQ(Convention::xyz_intrinsic(), Convention::parse("XYZ").value());
}

TEST(ConventionParse, RejectsEverythingElse) {
  // "seed" and "seed_*" are names of a document, not conventions.
  const char* const bad[] = {"",     "XYz",      "xYZ",   "XXY",      "XYY",      "xxy",  "abc",
                             "XY",   "XYZX",     "rxyz ", " rxyz",    "RXYZ",     "Sxyz", "rXYZ",
                             "sXYZ", "txyz",     "rxxy",  "sxyy",     "RPY",      "rpy ", "Ypr",
                             "seed", "seed_yxz", "XYW",   "seed_zyx", "seed_xyz", "x y",  "123",
                             "r",    "s",        "zyx\n"};
  for (const char* s : bad) EXPECT_FALSE(Convention::parse(s).has_value()) << "'" << s << "'";
  // A string_view with an embedded NUL is not "ZYX".
  EXPECT_FALSE(Convention::parse(std::string_view("ZY\0", 3)).has_value());
}

TEST(ConventionParse, ValidNamesListEveryConvention) {
  const std::string names = valid_convention_names();
  for (const auto& c : all_conventions())
    EXPECT_NE(names.find(c.name()), std::string::npos) << c.name();
  for (const char* p : {"rpy", "ypr", "rzyx", "sxyz"})
    EXPECT_NE(names.find(p), std::string::npos) << p;
}

TEST(ConventionName, RoundTripsThroughParse) {
  for (const auto& c : all_conventions()) {
    const auto back = Convention::parse(c.name());
    ASSERT_TRUE(back.has_value()) << c.name();
    EXPECT_EQ(*back, c) << c.name();
  }
  EXPECT_EQ(Convention::rpy().name(), "xyz");
  EXPECT_EQ(Convention::zyx_intrinsic().name(), "ZYX");
}

TEST(ConventionAll, TwentyFourDistinctTwelveOfEachFrame) {
  const auto all = all_conventions();
  ASSERT_EQ(all.size(), 24u);
  std::set<std::string> names;
  int intrinsic = 0, proper = 0;
  for (const auto& c : all) {
    names.insert(c.name());
    intrinsic += c.is_intrinsic();
    proper += c.is_proper();
    EXPECT_NE(c.axes[0], c.axes[1]) << c.name();
    EXPECT_NE(c.axes[1], c.axes[2]) << c.name();
  }
  EXPECT_EQ(names.size(), 24u);
  EXPECT_EQ(intrinsic, 12);
  EXPECT_EQ(proper, 12);  // 6 proper sequences, each intrinsic and extrinsic
}

TEST(ConventionAsIntrinsic, ExtrinsicIsReversedIntrinsic) {
  for (const auto& c : all_conventions()) {
    const Convention ic = c.as_intrinsic();
    EXPECT_TRUE(ic.is_intrinsic());
    if (c.is_intrinsic()) {
      EXPECT_EQ(ic, c);
    } else {
      EXPECT_EQ(ic.axes[0], c.axes[2]) << c.name();
      EXPECT_EQ(ic.axes[1], c.axes[1]) << c.name();
      EXPECT_EQ(ic.axes[2], c.axes[0]) << c.name();
    }
  }
}

// The angle order rule: angles come in the order of the letters.
TEST(ConventionAngleOrder, ZyxTakesZThenYThenX) {
  const double a = 0.3, b = -0.7, c = 1.1;
  // "ZYX": (about z, about y', about x'') = Rz(a) Ry(b) Rx(c).
  const Mat3d R = to_matrix(EulerAnglesd{*Convention::parse("ZYX"), a, b, c});
  EXPECT_LE(frobenius_ld(R, Rz(a) * Ry(b) * Rx(c)), 1e-15);
  // "zyx" (extrinsic): about fixed z by a first, then fixed y, then fixed x: Rx(c) Ry(b) Rz(a).
  const Mat3d E = to_matrix(EulerAnglesd{*Convention::parse("zyx"), a, b, c});
  EXPECT_LE(frobenius_ld(E, Rx(c) * Ry(b) * Rz(a)), 1e-15);
}

TEST(ConventionAngleOrder, RpyTakesRollPitchYaw) {
  const double roll = 0.3, pitch = -0.7, yaw = 1.1;
  const Mat3d R = to_matrix(EulerAnglesd{*Convention::parse("rpy"), roll, pitch, yaw});
  EXPECT_LE(frobenius_ld(R, Rz(yaw) * Ry(pitch) * Rx(roll)), 1e-15);
  // ... the same rotation as "ZYX" / ypr with the angles listed yaw first.
  const Mat3d Y = to_matrix(EulerAnglesd{*Convention::parse("ypr"), yaw, pitch, roll});
  EXPECT_LE(frobenius_ld(R, Y), 1e-15);
}

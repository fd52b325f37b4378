// GIMBAL_ASSERT on the documented preconditions: a violated one reaches the installed handler
// (with the source position, the condition and what the precondition is) or, by default,
// prints and aborts; input that meets it, NaN and Inf included, reaches nothing. This file is
// its own test binary and turns the checks on whatever the build type (GIMBAL_ENABLE_ASSERTS),
// so that every inline function in it is the checking version.
#define GIMBAL_ENABLE_ASSERTS 1

#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <vector>

#include "gimbal/convert/euler_quaternion.hpp"
#include "gimbal/convert/euler_to_matrix.hpp"
#include "gimbal/convert/matrix_to_euler.hpp"
#include "gimbal/convert/quaternion_matrix.hpp"
#include "gimbal/core/assert.hpp"
#include "gimbal/ops/slerp.hpp"

namespace gimbal {
namespace {

static_assert(GIMBAL_ASSERTS_ENABLED == 1);

struct Report {
  std::string file, condition, message;
  int line = 0;
};
std::vector<Report> g_reports;

void record(const char* file, int line, const char* condition, const char* message) {
  g_reports.push_back({file, condition, message, line});
}

/// Installs the recording handler for one test and restores the previous one after it.
class Asserts : public ::testing::Test {
 protected:
  void SetUp() override {
    g_reports.clear();
    previous_ = set_assert_handler(&record);
  }
  void TearDown() override { EXPECT_EQ(set_assert_handler(previous_), &record); }

 private:
  AssertHandler previous_ = nullptr;
};

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

TEST_F(Asserts, NonUnitQuaternionToMatrixReachesTheHandler) {
  const Quatd q = Quatd::from_wxyz(0.5, 0.5, 0.5, 0.0);  // |q|^2 = 0.75
  const Mat3d m = to_matrix(q);
  ASSERT_EQ(g_reports.size(), 1u);
  EXPECT_TRUE(ends_with(g_reports[0].file, "quaternion_matrix.hpp")) << g_reports[0].file;
  EXPECT_GT(g_reports[0].line, 0);
  EXPECT_NE(g_reports[0].condition.find("unit_or_non_finite"), std::string::npos);
  EXPECT_NE(g_reports[0].message.find("unit quaternion"), std::string::npos);
  // A handler that returns lets the function go on as in Release: the documented formula.
  EXPECT_EQ(m, detail::unchecked_to_matrix(q));
}

TEST_F(Asserts, UnitToleranceIsTheBoundary) {
  // |q|^2 - 1 at half and at twice kUnitAssertTolerance, for double and float.
  const double td = detail::kUnitAssertTolerance<double>;
  static_cast<void>(to_matrix(Quatd::from_wxyz(std::sqrt(1 + td / 2), 0, 0, 0)));
  EXPECT_TRUE(g_reports.empty());
  static_cast<void>(to_matrix(Quatd::from_wxyz(std::sqrt(1 + 2 * td), 0, 0, 0)));
  static_cast<void>(to_matrix(Quatd::from_wxyz(std::sqrt(1 - 2 * td), 0, 0, 0)));
  EXPECT_EQ(g_reports.size(), 2u);
  g_reports.clear();
  const float tf = detail::kUnitAssertTolerance<float>;
  static_cast<void>(to_matrix(Quatf::from_wxyz(std::sqrt(1 + tf / 2), 0, 0, 0)));
  EXPECT_TRUE(g_reports.empty());
  static_cast<void>(to_matrix(Quatf::from_wxyz(std::sqrt(1 + 2 * tf), 0, 0, 0)));
  EXPECT_EQ(g_reports.size(), 1u);
}

TEST_F(Asserts, ValidInputAndNonFiniteInputReachNothing) {
  const Quatd q = Quatd::from_wxyz(0.5, 0.5, 0.5, 0.5);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  static_cast<void>(to_matrix(q));
  static_cast<void>(to_euler(q, Convention::zyx_intrinsic()));
  static_cast<void>(slerp(q, Quatd::identity(), 0.3));
  static_cast<void>(to_matrix(Quatd::from_wxyz(nan, 0, 0, 0)));  // documented: NaN out
  static_cast<void>(to_matrix(Quatd::from_wxyz(inf, 0, 0, 0)));
  for (const Convention& c : all_conventions()) {
    const EulerAnglesd e{c, 0.1, 0.2, 0.3};
    static_cast<void>(to_euler(to_matrix(e), c));
    static_cast<void>(to_quaternion(e));
  }
  EXPECT_TRUE(g_reports.empty()) << g_reports.front().message;
}

TEST_F(Asserts, InvalidConventionReachesTheHandler) {
  const Convention bad{{Axis::x, Axis::x, Axis::y}, Frame::intrinsic};  // x twice in a row
  ASSERT_FALSE(bad.is_valid());
  // The handler returns: to_euler then answers NaN (no out-of-range axis read).
  const EulerSolution<double> s = to_euler(Mat3d::identity(), bad);
  EXPECT_TRUE(std::isnan(s.angles.first) && std::isnan(s.alternate.third));
  static_cast<void>(to_matrix(EulerAnglesd{bad, 0.1, 0.2, 0.3}));
  static_cast<void>(to_quaternion(EulerAnglesd{bad, 0.1, 0.2, 0.3}));
  ASSERT_EQ(g_reports.size(), 3u);
  EXPECT_NE(g_reports[0].message.find("to_euler"), std::string::npos);
  EXPECT_NE(g_reports[1].message.find("to_matrix"), std::string::npos);
  EXPECT_NE(g_reports[2].message.find("to_quaternion"), std::string::npos);
  for (const Report& r : g_reports) EXPECT_NE(r.condition.find("is_valid"), std::string::npos);
}

TEST_F(Asserts, SlerpOfNonUnitQuaternionsReachesTheHandler) {
  static_cast<void>(slerp(Quatd::identity(), Quatd::from_wxyz(2, 0, 0, 0), 0.5));
  ASSERT_EQ(g_reports.size(), 1u);
  EXPECT_NE(g_reports[0].message.find("slerp"), std::string::npos);
}

TEST_F(Asserts, QuaternionToEulerChecksOnce) {
  static_cast<void>(to_euler(Quatd::from_wxyz(3, 0, 0, 0), Convention::zyx_intrinsic()));
  ASSERT_EQ(g_reports.size(), 1u);
  EXPECT_NE(g_reports[0].message.find("to_euler"), std::string::npos);
}

TEST(AssertsDeathTest, DefaultHandlerPrintsAndAborts) {
  ASSERT_EQ(set_assert_handler(nullptr), nullptr);  // the default is installed
  EXPECT_DEATH(static_cast<void>(to_matrix(Quatd::from_wxyz(0, 0, 0, 0))),
               "precondition violated: to_matrix: a unit quaternion");
}

}  // namespace
}  // namespace gimbal

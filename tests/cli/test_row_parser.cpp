// gimbal::cli::parse_row on its own: syntax, each error with its column, and exact reading of
// doubles compared with strtod (an independent implementation).

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstring>
#include <random>
#include <string>

#include "gimbal_test/support.hpp"
#include "row_parser.hpp"

namespace gimbal::cli {
namespace {

struct Parsed {
  RowResult result;
  std::vector<double> values;
};

Parsed parse(const std::string& line, std::size_t n) {
  Parsed p{{}, std::vector<double>(n, -7.0)};
  p.result = parse_row(line, n, p.values.data());
  return p;
}

TEST(RowParser, SeparatorsCommentsAndBlankRows) {
  for (const char* line : {"1 2 3", "1,2,3", "1\t2\t3", " 1 ,\t2 , 3 ", "1 2,3", "+1 2 3",
                           "1 2 3 # note", "1 2 3#note", "1 2 3\r", "1.0e0 2E0 0.3e1"}) {
    const Parsed p = parse(line, 3);
    EXPECT_EQ(p.result.status, RowStatus::values) << line << ": " << p.result.problem;
    EXPECT_EQ(p.values, (std::vector<double>{1, 2, 3})) << line;
  }
  for (const char* line : {"", "   ", "\t\r", "# comment", "   # indented comment"})
    EXPECT_EQ(parse(line, 3).result.status, RowStatus::skip) << "[" << line << "]";
  const Parsed neg = parse("-.5 -0 .25", 3);
  EXPECT_EQ(neg.result.status, RowStatus::values);
  EXPECT_EQ(neg.values[0], -0.5);
  EXPECT_TRUE(std::signbit(neg.values[1]));
  EXPECT_EQ(neg.values[2], 0.25);
}

struct ErrorCase {
  const char* line;
  std::size_t column;
  const char* problem;
};

TEST(RowParser, ErrorsNameColumnAndProblem) {
  const ErrorCase cases[] = {
      {"1 x 3", 3, "not a number"},
      {"1 2 3x", 5, "not a number"},
      {"1 2 1.2.3", 5, "not a number"},
      {"1 2 0x10", 5, "not a number"},
      {"1 2 1e", 5, "not a number"},
      {"1 2 +-1", 5, "not a number"},
      {"1 2 ++1", 5, "not a number"},
      {"1 2 +", 5, "not a number"},
      {"1 2 -", 5, "not a number"},
      {"1 2 nan", 5, "NaN is not allowed"},
      {"1 2 -nan", 5, "NaN is not allowed"},
      {"1 2 NaN(0x1)", 5, "NaN is not allowed"},
      {"1 2 inf", 5, "infinity is not allowed"},
      {"1 2 -Infinity", 5, "infinity is not allowed"},
      {"1 2 1e309", 5, "number too large for a double"},
      {"1 2 -1e99999", 5, "number too large for a double"},
      {"1 2", 4, "too few numbers"},
      {"1 2   ", 7, "too few numbers"},
      {"1 2 # 3", 5, "too few numbers"},
      {"1 2 3 4", 7, "too many numbers"},
      {"1 2 3 x", 7, "too many numbers"},
      {"1,,2,3", 3, "empty field"},
      {",1,2,3", 1, "empty field"},
      {"1,2,3,", 7, "empty field"},
      {"1,2,3, # c", 8, "empty field"},
      {"1 , , 2 3", 5, "empty field"},
  };
  for (const auto& c : cases) {
    const Parsed p = parse(c.line, 3);
    EXPECT_EQ(p.result.status, RowStatus::error) << c.line;
    EXPECT_EQ(p.result.column, c.column) << c.line;
    EXPECT_EQ(p.result.problem, c.problem) << c.line;
  }
}

// Numbers too small for a double round as strtod rounds them (to a subnormal or zero).
TEST(RowParser, UnderflowRoundsLikeStrtod) {
  for (const char* s :
       {"1e-400", "-1e-400", "2.4703282292062328e-324", "2.4703282292062327e-324", "3e-324"}) {
    const Parsed p = parse(s, 1);
    ASSERT_EQ(p.result.status, RowStatus::values) << s << ": " << p.result.problem;
    const double want = std::strtod(s, nullptr);
    EXPECT_EQ(std::memcmp(&p.values[0], &want, sizeof want), 0) << s;
  }
}

// Every double written with %.17g or with to_chars' shortest form reads back bit for bit,
// and equals strtod on the same text.
TEST(RowParser, ReadsDoublesExactly) {
  std::mt19937_64 rng(gimbal::test::test_seed());
  std::uniform_int_distribution<std::uint64_t> bits;
  int checked = 0;
  while (checked < 20000) {
    const std::uint64_t b = bits(rng);
    double v;
    std::memcpy(&v, &b, sizeof v);
    if (!std::isfinite(v)) continue;
    ++checked;
    char a[40], s[40];
    std::snprintf(a, sizeof a, "%.17g", v);
    *std::to_chars(s, s + sizeof s, v).ptr = '\0';
    const std::string line = std::string(a) + ", " + s;
    const Parsed p = parse(line, 2);
    ASSERT_EQ(p.result.status, RowStatus::values) << line;
    EXPECT_EQ(std::memcmp(&p.values[0], &v, sizeof v), 0) << line;
    EXPECT_EQ(std::memcmp(&p.values[1], &v, sizeof v), 0) << line;
    const double ref = std::strtod(a, nullptr);
    EXPECT_EQ(std::memcmp(&p.values[0], &ref, sizeof v), 0) << line;
  }
}

TEST(RowParser, NonFiniteVariantForCheck) {
  double v[3];
  const RowResult r = parse_row_allow_nonfinite("nan -inf 1", 3, v);
  EXPECT_EQ(r.status, RowStatus::values);
  EXPECT_TRUE(std::isnan(v[0]));
  EXPECT_TRUE(std::isinf(v[1]) && v[1] < 0);
  EXPECT_EQ(parse_row_allow_nonfinite("1 2 x", 3, v).problem, "not a number");
}

}  // namespace
}  // namespace gimbal::cli

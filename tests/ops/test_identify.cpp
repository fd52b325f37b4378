// identify(): every hypothesis of the space is found from samples built independently (Eigen's
// AngleAxis products, angle order, unit, transpose and quaternion layout applied here), the
// residual is accurate, unrelated data gives no match, degenerate samples are flagged, and bad
// input gets a status with a message.

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "gimbal/ops/identify.hpp"
#include "gimbal/ops/identify_calls.hpp"
#include "gimbal_test/support.hpp"

namespace {

using namespace gimbal;

constexpr double kPiD = 3.14159265358979323846;
/// The accuracy required for full-precision numbers: the true hypothesis rebuilds the rotation to
/// 1e-12 rad (measured: a few 1e-16).
constexpr double kFullPrecisionResidual = 1e-12;

Eigen::Vector3d unit_axis(Axis a) { return Eigen::Vector3d::Unit(index(a)); }

/// The rotation of convention c with letter-order angles t, from Eigen's AngleAxis: intrinsic
/// R = R_a1(t1) R_a2(t2) R_a3(t3), extrinsic R = R_a3(t3) R_a2(t2) R_a1(t1).
Eigen::Quaterniond eigen_rotation(const Convention& c, const std::array<double, 3>& t) {
  const Eigen::Quaterniond q1(Eigen::AngleAxisd(t[0], unit_axis(c.axes[0])));
  const Eigen::Quaterniond q2(Eigen::AngleAxisd(t[1], unit_axis(c.axes[1])));
  const Eigen::Quaterniond q3(Eigen::AngleAxisd(t[2], unit_axis(c.axes[2])));
  return c.is_intrinsic() ? q1 * q2 * q3 : q3 * q2 * q1;
}

Mat3d to_gimbal(const Eigen::Matrix3d& m) {
  return Mat3d::from_rows(m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0), m(2, 1),
                          m(2, 2));
}

/// Generic letter-order angles: all away from 0, the poles and +-pi.
std::array<double, 3> generic_angles(std::mt19937_64& rng, const Convention& c) {
  std::uniform_real_distribution<double> outer(0.3, 2.8), sign(-1, 1);
  const double s1 = sign(rng) < 0 ? -1 : 1, s3 = sign(rng) < 0 ? -1 : 1;
  std::uniform_real_distribution<double> mid =
      c.is_proper() ? std::uniform_real_distribution<double>(0.3, 2.8)
                    : std::uniform_real_distribution<double>(-1.25, 1.25);
  double m = mid(rng);
  if (!c.is_proper() && std::abs(m) < 0.3) m = m < 0 ? -0.3 : 0.3;
  return {s1 * outer(rng), m, s3 * outer(rng)};
}

struct Truth {
  IdentifyHypothesis h;
  std::array<double, 3> t;  // letter order, radians
};

/// The sample that software following `h` prints for letter-order angles t: the printed
/// triple in h's order and unit, and the rotation (or its transpose) in h's layout.
IdentifySample make_sample(const Truth& truth, SampleKind kind) {
  const IdentifyHypothesis& h = truth.h;
  Eigen::Quaterniond q = eigen_rotation(h.convention, truth.t);  // what the angles build
  // transposed: the angles describe R^T, so the given rotation is the inverse.
  if (h.transposed) q = q.conjugate();
  std::array<double, 3> printed{};
  for (std::size_t i = 0; i < 3; ++i)
    printed[h.position[i]] = h.unit == AngleUnit::degrees ? truth.t[i] * 180.0 / kPiD : truth.t[i];
  if (kind == SampleKind::matrix)
    return IdentifySample::from_matrix(to_gimbal(q.toRotationMatrix()), printed);
  // A JPL quaternion of rotation R has the components of the Hamilton quaternion of R^T.
  if (h.jpl) q = q.conjugate();
  const std::array<double, 4> v = h.quaternion_order == QuaternionOrder::wxyz
                                      ? std::array<double, 4>{q.w(), q.x(), q.y(), q.z()}
                                      : std::array<double, 4>{q.x(), q.y(), q.z(), q.w()};
  return IdentifySample::from_quaternion(v, printed);
}

bool same_hypothesis(const IdentifyHypothesis& a, const IdentifyHypothesis& b, SampleKind kind) {
  bool same = a.convention == b.convention && a.position == b.position && a.unit == b.unit &&
              a.transposed == b.transposed;
  if (kind == SampleKind::quaternion)
    same = same && a.quaternion_order == b.quaternion_order && a.jpl == b.jpl;
  return same;
}

bool group_has(const IdentifyGroup& g, const IdentifyHypothesis& h, SampleKind kind) {
  for (const auto& m : g.members)
    if (same_hypothesis(m, h, kind)) return true;
  return false;
}

/// Every hypothesis of the space for this kind of sample.
std::vector<IdentifyHypothesis> whole_space(SampleKind kind) {
  std::vector<IdentifyHypothesis> out;
  for (const Convention& c : all_conventions())
    for (const auto& p : detail::kIdentifyPositions)
      for (AngleUnit u : {AngleUnit::radians, AngleUnit::degrees})
        for (bool t : {false, true})
          for (QuaternionOrder o : {QuaternionOrder::wxyz, QuaternionOrder::xyzw})
            for (bool jpl : {false, true}) {
              if (kind == SampleKind::matrix && (o != QuaternionOrder::wxyz || jpl)) continue;
              IdentifyHypothesis h;
              h.convention = c;
              h.position = {p[0], p[1], p[2]};
              h.unit = u;
              h.transposed = t;
              h.quaternion_order = o;
              h.jpl = jpl;
              out.push_back(h);
            }
  return out;
}

std::string label(const IdentifyHypothesis& h, SampleKind kind) { return describe(h, kind); }

/// Rounds x to `decimals` places through text, as a program printing it would, and returns
/// the text's half-ulp.
double print_and_read(double& x, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, x);
  x = std::strtod(buf, nullptr);
  return printed_half_ulp(buf);
}

IdentifySample printed_to(IdentifySample s, int decimals) {
  double h = 0;
  for (double& a : s.angles) h = std::max(h, print_and_read(a, decimals));
  s.angle_half_ulp = h;
  h = 0;
  if (s.kind == SampleKind::matrix)
    for (double& v : s.matrix.m) h = std::max(h, print_and_read(v, decimals));
  else
    for (double& v : s.quaternion) h = std::max(h, print_and_read(v, decimals));
  s.rotation_half_ulp = h;
  return s;
}

/// For every hypothesis: `samples` generic samples, printed to `decimals` places (0: full
/// precision). The true hypothesis must fit, rank first, and (full precision) rebuild the
/// rotation to 1e-12. With one sample printed to few digits a random rotation can lie within
/// the tolerance of a coincidence of two hypotheses (e.g. a rotation symmetric under swapping
/// two axes); then the true one must still fit and the sample must say it is ambiguous.
void check_whole_space(SampleKind kind, int decimals, int samples) {
  std::mt19937_64 rng(gimbal::test::test_seed());
  std::size_t count = 0, ambiguous = 0, single = 0;
  double worst = 0;
  for (const IdentifyHypothesis& h : whole_space(kind)) {
    std::vector<IdentifySample> s;
    for (int k = 0; k < samples; ++k) {
      s.push_back(make_sample({h, generic_angles(rng, h.convention)}, kind));
      if (decimals > 0) s.back() = printed_to(s.back(), decimals);
    }
    const IdentifyResult r = identify(s);
    ASSERT_EQ(r.status, IdentifyStatus::ok) << r.message;
    ASSERT_TRUE(r.matched()) << label(h, kind) << ": no match, best residual " << r.best_residual();
    const IdentifyGroup* truth = nullptr;
    for (const auto& g : r.groups)
      if (group_has(g, h, kind)) truth = &g;
    ASSERT_NE(truth, nullptr) << label(h, kind) << " does not fit";
    single += r.groups.size() == 1;
    if (truth != &r.groups.front()) {
      ++ambiguous;
      bool flagged = false;
      for (const auto& rep : r.samples) flagged |= rep.fitting_alone > 1 && rep.degenerate();
      EXPECT_TRUE(flagged && samples == 1)
          << label(h, kind) << " is not in the first group ("
          << describe(r.groups.front().members.front(), kind) << ", residual "
          << r.groups.front().residual << " of " << r.groups.size() << " groups; printed "
          << ::testing::PrintToString(s.front().angles) << ")";
    }
    const double e = truth->residual;
    worst = std::max(worst, e);
    if (decimals == 0) {
      EXPECT_LE(e, kFullPrecisionResidual) << label(h, kind);
    }
    EXPECT_LE(truth->worst_ratio, 1.0) << label(h, kind);
    ++count;
  }
  std::printf(
      "[identify] %zu hypotheses (%s, %s, %d sample%s): true one fits, worst residual %.3g rad; "
      "first group %zu times, the only group %zu times\n",
      count, kind == SampleKind::matrix ? "matrix" : "quaternion",
      decimals ? (std::to_string(decimals) + " decimals").c_str() : "full precision", samples,
      samples > 1 ? "s" : "", worst, count - ambiguous, single);
}

TEST(IdentifyWholeSpace, MatrixFullPrecision) { check_whole_space(SampleKind::matrix, 0, 1); }
TEST(IdentifyWholeSpace, QuaternionFullPrecision) {
  check_whole_space(SampleKind::quaternion, 0, 1);
}
TEST(IdentifyWholeSpace, MatrixPrinted4_6_9) {
  for (int d : {4, 6, 9})
    for (int n : {1, 2}) check_whole_space(SampleKind::matrix, d, n);
}
TEST(IdentifyWholeSpace, QuaternionPrinted4_6_9) {
  for (int d : {4, 6, 9})
    for (int n : {1, 2}) check_whole_space(SampleKind::quaternion, d, n);
}

TEST(IdentifyGroups, EquivalentHypothesesShareAGroup) {
  // Intrinsic ZYX (a, b, c) is extrinsic xyz (c, b, a); a JPL quaternion is the transposed
  // Hamilton one: one group holds all four, for every sample.
  IdentifyHypothesis h;
  h.convention = Convention::zyx_intrinsic();
  const IdentifySample s = make_sample({h, {0.4, -0.6, 1.9}}, SampleKind::quaternion);
  const IdentifyResult r = identify({s});
  ASSERT_EQ(r.groups.size(), 1u);
  const IdentifyGroup& g = r.groups.front();
  ASSERT_EQ(g.members.size(), 4u);
  IdentifyHypothesis ex = h;
  ex.convention = Convention::rpy();
  ex.position = {2, 1, 0};
  IdentifyHypothesis jpl = h;
  jpl.jpl = true;
  jpl.transposed = true;
  EXPECT_TRUE(group_has(g, h, SampleKind::quaternion));
  EXPECT_TRUE(group_has(g, ex, SampleKind::quaternion));
  EXPECT_TRUE(group_has(g, jpl, SampleKind::quaternion));
  EXPECT_TRUE(g.members.front().letter_order());
}

TEST(IdentifyResidual, IsTheRotationAngleToFullRelativeAccuracy) {
  // The given rotation is the true one turned by d about a generic axis: the true hypothesis's
  // residual must be d itself, also for d = 1e-10 where acos of a trace would read 0 or 2e-8.
  IdentifyHypothesis h;
  h.convention = *Convention::parse("YXZ");
  const std::array<double, 3> t{0.7, 0.2, -1.3};
  const Eigen::Quaterniond exact = eigen_rotation(h.convention, t);
  for (double d : {1e-10, 1e-7, 1e-4, 0.3, 3.0}) {
    const Eigen::Quaterniond off =
        exact * Eigen::Quaterniond(Eigen::AngleAxisd(d, Eigen::Vector3d(1, 2, 2) / 3.0));
    IdentifyOptions o;
    o.tolerance = 4.0;  // everything fits, so the true group is listed with its residual
    const IdentifyResult r =
        identify({IdentifySample::from_matrix(to_gimbal(off.toRotationMatrix()), t)}, o);
    bool found = false;
    for (const auto& g : r.groups)
      if (group_has(g, h, SampleKind::matrix)) {
        found = true;
        EXPECT_NEAR(g.residual, d, 4e-16 + 1e-15 * d) << "d = " << d;
      }
    EXPECT_TRUE(found);
  }
}

TEST(IdentifyNoMatch, RandomUnrelatedPairs) {
  std::mt19937_64 rng(gimbal::test::test_seed() + 1);
  std::uniform_real_distribution<double> u(-1, 1), a(-3, 3);
  double smallest = 1e9;
  for (int k = 0; k < 200; ++k) {
    // One draw per statement (argument order is unspecified): z, y, x, w as GCC 12 drew them.
    const double z = u(rng), y = u(rng), x = u(rng), w = u(rng);
    Eigen::Quaterniond q(w, x, y, z);
    q.normalize();
    const std::array<double, 3> angles{a(rng), a(rng), a(rng)};
    for (SampleKind kind : {SampleKind::matrix, SampleKind::quaternion}) {
      const IdentifySample s =
          kind == SampleKind::matrix
              ? IdentifySample::from_matrix(to_gimbal(q.toRotationMatrix()), angles)
              : IdentifySample::from_quaternion({q.w(), q.x(), q.y(), q.z()}, angles);
      const IdentifyResult r = identify({s});
      EXPECT_EQ(r.status, IdentifyStatus::ok);
      EXPECT_FALSE(r.matched()) << "pair " << k << " matched "
                                << describe(r.groups.front().members.front(), kind);
      ASSERT_FALSE(r.nearest.empty());
      EXPECT_GT(r.best_residual(), kIdentifyToleranceFloor);
      smallest = std::min(smallest, r.best_residual());
    }
  }
  std::printf("[identify] 400 unrelated pairs: no match, smallest best residual %.3g rad\n",
              smallest);
}

IdentifySample zyx_matrix_sample(std::array<double, 3> t) {
  IdentifyHypothesis h;
  h.convention = Convention::zyx_intrinsic();
  return make_sample({h, t}, SampleKind::matrix);
}

TEST(IdentifyDegenerate, IdentityIsFlaggedAndFitsMany) {
  const IdentifyResult r = identify({zyx_matrix_sample({0, 0, 0})});
  ASSERT_TRUE(r.matched());
  EXPECT_EQ(r.groups.size(), 12u * 6u * 2u * 2u);  // every group rebuilds the identity
  EXPECT_TRUE(r.samples[0].flags & kNearIdentity);
  EXPECT_TRUE(r.samples[0].flags & kZeroAngle);
  EXPECT_EQ(r.samples[0].fitting_alone, r.groups.size());
  EXPECT_FALSE(r.advice.empty());
}

TEST(IdentifyDegenerate, ZeroAngleGimbalLockAnd180AreFlagged) {
  {
    const IdentifyResult r = identify({zyx_matrix_sample({0.5, 0.3, 0.0})});
    EXPECT_TRUE(r.samples[0].flags & kZeroAngle);
    EXPECT_GT(r.groups.size(), 1u);  // ZYX (a, b, 0) = ZYZ (a, b, 0), ...
    EXPECT_GT(r.samples[0].fitting_alone, 1u);
  }
  {
    const IdentifyResult r = identify({zyx_matrix_sample({0.5, kPiD / 2, 0.2})});
    ASSERT_TRUE(r.matched());
    EXPECT_TRUE(r.samples[0].flags & kNearGimbalLock);
  }
  {
    // 180 degrees about z as ZYX (pi, 0, 0): R = R^T.
    const IdentifyResult r = identify({zyx_matrix_sample({kPiD, 0.0, 0.0})});
    EXPECT_TRUE(r.samples[0].flags & kNear180);
    bool transposed = false, plain = false;
    for (const auto& g : r.groups) (g.members.front().transposed ? transposed : plain) = true;
    EXPECT_TRUE(transposed && plain);
  }
  {
    const IdentifyResult r = identify({zyx_matrix_sample({0.5, -0.7, 1.2})});
    EXPECT_EQ(r.samples[0].flags, 0);
    EXPECT_EQ(r.samples[0].fitting_alone, 1u);
    EXPECT_EQ(r.groups.size(), 1u);
    EXPECT_TRUE(r.advice.empty());
  }
}

TEST(IdentifyDegenerate, TwoWellChosenSamplesNarrowToOneGroup) {
  // Each sample alone is degenerate (a zero angle), so each fits several groups; together
  // they leave one.
  const IdentifySample a = zyx_matrix_sample({0.5, 0.3, 0.0});
  const IdentifySample b = zyx_matrix_sample({0.0, -0.4, 0.9});
  const IdentifyResult ra = identify({a}), rb = identify({b}), both = identify({a, b});
  EXPECT_GT(ra.groups.size(), 1u);
  EXPECT_GT(rb.groups.size(), 1u);
  ASSERT_EQ(both.groups.size(), 1u);
  EXPECT_EQ(both.groups.front().members.front().convention, Convention::zyx_intrinsic());
  EXPECT_TRUE(both.advice.empty());
  // A zero angle leaves sequences apart; the advice asks for angles that are not.
  ASSERT_FALSE(ra.advice.empty());
  EXPECT_NE(ra.advice.front().find("non-zero"), std::string::npos);
}

TEST(IdentifyOptions, WhatIsKnownRemovesHypotheses) {
  // At the identity every group fits; fixing the unit, frame and transposition leaves only
  // hypotheses with those values.
  IdentifyOptions o;
  o.unit = AngleUnit::degrees;
  o.frame = Frame::extrinsic;
  o.transposed = false;
  o.letter_order = true;
  const IdentifyResult r = identify({zyx_matrix_sample({0, 0, 0})}, o);
  EXPECT_EQ(r.groups.size(), 12u);  // 12 sequences, one order, one unit, one transposition
  for (const auto& g : r.groups)
    for (const auto& m : g.members) {
      EXPECT_EQ(m.unit, AngleUnit::degrees);
      EXPECT_EQ(m.convention.frame, Frame::extrinsic);
      EXPECT_FALSE(m.transposed);
      EXPECT_TRUE(m.letter_order());
    }
}

TEST(IdentifyBadInput, StatusAndMessageSayWhatAndWhere) {
  const IdentifySample good = zyx_matrix_sample({0.5, -0.7, 1.2});
  EXPECT_EQ(identify({}).status, IdentifyStatus::no_samples);
  IdentifySample nan = good;
  nan.angles[1] = std::nan("");
  auto r = identify({good, nan});
  EXPECT_EQ(r.status, IdentifyStatus::bad_sample);
  EXPECT_EQ(r.bad_sample, 1u);
  EXPECT_NE(r.message.find("sample 2"), std::string::npos) << r.message;
  IdentifySample skew = good;
  skew.matrix(0, 1) += 0.01;
  r = identify({skew});
  EXPECT_EQ(r.status, IdentifyStatus::bad_sample);
  EXPECT_NE(r.message.find("not a rotation"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("0.01"), std::string::npos) << r.message;  // the measured deviation
  // The same matrix printed to 2 decimals is within its precision.
  skew.rotation_half_ulp = 0.005;
  EXPECT_EQ(identify({skew}).status, IdentifyStatus::ok);
  IdentifySample reflection = good;
  for (int j = 0; j < 3; ++j) reflection.matrix(2, j) = -reflection.matrix(2, j);
  EXPECT_EQ(identify({reflection}).status, IdentifyStatus::bad_sample);
  const IdentifySample long_q = IdentifySample::from_quaternion({1.0, 0.1, 0.0, 0.0}, {0, 0, 0});
  r = identify({long_q});
  EXPECT_EQ(r.status, IdentifyStatus::bad_sample);
  EXPECT_NE(r.message.find("unit quaternion"), std::string::npos) << r.message;
  r = identify({good, IdentifySample::from_quaternion({1, 0, 0, 0}, {0, 0, 0})});
  EXPECT_EQ(r.status, IdentifyStatus::mixed_kinds);
  IdentifyOptions o;
  o.tolerance = -1;
  EXPECT_EQ(identify({good}, o).status, IdentifyStatus::bad_option);
}

TEST(IdentifyPrecision, PrintedHalfUlpCountsTheDigits) {
  EXPECT_DOUBLE_EQ(printed_half_ulp("12.3457"), 5e-5);
  EXPECT_DOUBLE_EQ(printed_half_ulp("-0.50"), 5e-3);
  EXPECT_DOUBLE_EQ(printed_half_ulp("1.5e-3"), 5e-5);
  EXPECT_DOUBLE_EQ(printed_half_ulp("2.5E+1"), 0.5);
  EXPECT_DOUBLE_EQ(printed_half_ulp(".5"), 0.05);
  EXPECT_EQ(printed_half_ulp("30"), 0.0);
  EXPECT_EQ(printed_half_ulp("-1"), 0.0);
  EXPECT_DOUBLE_EQ(printed_half_ulp("1e-3"), 5e-4);
  EXPECT_DOUBLE_EQ(shortest_half_ulp(0.1235), 5e-5);
}

TEST(IdentifyCalls, NamedSoftwareAndCallsForWellKnownGroups) {
  // ROS getRPY: extrinsic xyz (roll, pitch, yaw), radians.
  IdentifyHypothesis h;
  h.convention = Convention::rpy();
  auto r = identify({make_sample({h, {0.3, -0.5, 2.0}}, SampleKind::matrix)});
  ASSERT_EQ(r.groups.size(), 1u);
  auto names = named_software(r.groups.front(), SampleKind::matrix);
  auto has = [](const std::vector<std::string>& v, const std::string& s) {
    for (const auto& x : v)
      if (x.find(s) != std::string::npos) return true;
    return false;
  };
  EXPECT_TRUE(has(names, "getRPY")) << ::testing::PrintToString(names);
  EXPECT_TRUE(has(names, "as_euler('xyz')"));
  EXPECT_TRUE(has(names, "mat2euler(R, 'sxyz') (its default axes)"));
  EXPECT_FALSE(has(names, "eulerAngles"));  // Eigen gives (yaw, pitch, roll): another group
  const auto calls = reproducing_calls(r.groups.front(), SampleKind::matrix);
  std::vector<std::string> code;
  for (const auto& c : calls) code.push_back(c.library + ": " + c.code);
  EXPECT_TRUE(has(code, "SciPy: Rotation.from_matrix(R).as_euler(\"xyz\")"));
  EXPECT_TRUE(has(code, ".getRPY(roll, pitch, yaw)"));
  // three.js Euler 'ZYX' printed as (x, y, z): intrinsic ZYX, printed positions by axis.
  h = IdentifyHypothesis{};
  h.convention = Convention::zyx_intrinsic();
  h.position = {2, 1, 0};
  r = identify({make_sample({h, {0.3, -0.5, 2.0}}, SampleKind::matrix)});
  ASSERT_EQ(r.groups.size(), 1u);
  names = named_software(r.groups.front(), SampleKind::matrix);
  EXPECT_TRUE(has(names, "three.js Euler().setFromRotationMatrix(m, 'ZYX')"))
      << ::testing::PrintToString(names);
  EXPECT_TRUE(has(names, "getRPY"));  // the same group: extrinsic xyz in letter order
  // three.js 'YXZ' printed as (x, y, z) is neither YXZ nor zxy in letter order.
  h.convention = *Convention::parse("YXZ");
  h.position = {1, 0, 2};
  r = identify({make_sample({h, {0.3, -0.5, 2.0}}, SampleKind::matrix)});
  ASSERT_EQ(r.groups.size(), 1u);
  names = named_software(r.groups.front(), SampleKind::matrix);
  EXPECT_TRUE(has(names, "three.js Euler().setFromRotationMatrix(m, 'YXZ')"))
      << ::testing::PrintToString(names);
  EXPECT_FALSE(has(names, "SciPy"));
}

}  // namespace

// angular_velocity from a series: exact for a constant-rate rotation, second order inside and
// first order at the ends for coning motion, sign-robust, and every bad input named.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "gimbal/convert/quaternion_matrix.hpp"
#include "gimbal/ops/angular_velocity.hpp"
#include "gimbal_test/support.hpp"
#include "series_support.hpp"

namespace gimbal {
namespace {

using test::Motion;

struct Sampled {
  std::vector<double> t;
  std::vector<Quatd> q;
};

Sampled sample(const Motion& m, std::size_t n, double h, std::mt19937_64* jitter) {
  Sampled s;
  std::uniform_real_distribution<double> u(0.5, 1.5);
  double t = 0.3;
  for (std::size_t i = 0; i < n; ++i) {
    s.t.push_back(t);
    s.q.push_back(m.at(t));
    t += jitter ? h * u(*jitter) : h;
  }
  return s;
}

TEST(AngularVelocity, ConstantRateIsExactInBothFrames) {
  std::mt19937_64 rng(test::test_seed() + 10);
  for (int trial = 0; trial < 20; ++trial) {
    const Vec3d c{{0.7, -1.9, 2.3}};
    const Motion m{{{0, 0, 0}}, c, test::random_quaternion<double>(rng)};
    const Sampled s = sample(m, 50, 0.05, &rng);
    std::vector<Vec3d> body(50), world(50);
    ASSERT_TRUE(angular_velocity(s.t.data(), s.q.data(), 50, VelocityFrame::body, body.data()));
    ASSERT_TRUE(angular_velocity(s.t.data(), s.q.data(), 50, VelocityFrame::fixed, world.data()));
    for (std::size_t i = 0; i < 50; ++i) {
      EXPECT_LE(norm(body[i] - c), 1e-12) << i;
      EXPECT_LE(norm(world[i] - m.omega_world(s.t[i])), 1e-12) << i;
    }
  }
}

TEST(AngularVelocity, MatricesAndFlippedSignsGiveTheSameRates) {
  std::mt19937_64 rng(test::test_seed() + 11);
  const Motion m{{{0, 0, 1.5}}, {{0, 0, -1.5}}, to_quaternion(RotationVector(Vec3d{{0.4, 0, 0}}))};
  Sampled s = sample(m, 30, 0.02, &rng);
  std::vector<Vec3d> ref(30), flipped(30), mat(30);
  ASSERT_TRUE(angular_velocity(s.t.data(), s.q.data(), 30, VelocityFrame::body, ref.data()));
  std::vector<Mat3d> R;
  for (auto& q : s.q) R.push_back(to_matrix(q));
  for (std::size_t i = 0; i < 30; i += 3)
    s.q[i] = Quatd::from_wxyz(-s.q[i].w(), -s.q[i].x(), -s.q[i].y(), -s.q[i].z());
  ASSERT_TRUE(angular_velocity(s.t.data(), s.q.data(), 30, VelocityFrame::body, flipped.data()));
  ASSERT_TRUE(angular_velocity(s.t.data(), R.data(), 30, VelocityFrame::body, mat.data()));
  for (std::size_t i = 0; i < 30; ++i) {
    EXPECT_LE(norm(flipped[i] - ref[i]), 1e-12);
    EXPECT_LE(norm(mat[i] - ref[i]), 1e-12);
  }
}

// Coning: body rate varies; the central difference is O(h^2), the ends O(h).
TEST(AngularVelocity, ConingConvergesAtSecondOrderInsideFirstAtEnds) {
  const double W = 2.0, beta = 0.3;
  const Motion m{{{0, 0, W}}, {{0, 0, -W}}, to_quaternion(RotationVector(Vec3d{{beta, 0, 0}}))};
  double inner[2], ends[2], inner_w[2];
  for (int level = 0; level < 2; ++level) {
    const double h = 0.01 / (1 << level);
    const std::size_t n = static_cast<std::size_t>(1.0 / h);
    const Sampled s = sample(m, n, h, nullptr);
    std::vector<Vec3d> body(n), world(n);
    ASSERT_TRUE(angular_velocity(s.t.data(), s.q.data(), n, VelocityFrame::body, body.data()));
    ASSERT_TRUE(angular_velocity(s.t.data(), s.q.data(), n, VelocityFrame::fixed, world.data()));
    inner[level] = ends[level] = inner_w[level] = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double e = norm(body[i] - m.omega_body(s.t[i]));
      const double ew = norm(world[i] - m.omega_world(s.t[i]));
      if (i == 0 || i == n - 1) {
        ends[level] = std::fmax(ends[level], e);
      } else {
        inner[level] = std::fmax(inner[level], e);
        inner_w[level] = std::fmax(inner_w[level], ew);
      }
    }
  }
  std::printf(
      "coning h=0.01: inner %.3e (world %.3e), ends %.3e; ratios on halving h: %.2f, %.2f\n",
      inner[0], inner_w[0], ends[0], inner[0] / inner[1], ends[0] / ends[1]);
  // Central: error = h^2/6 |phi'''| = h^2/6 |d^2 omega/dt^2| ~ h^2/6 W^2 |omega_xy| (|omega_xy| =
  // 2W sin(beta/2)).
  EXPECT_LE(inner[0], 0.01 * 0.01 / 6 * W * W * 2 * W * std::sin(beta / 2) * 1.5);
  EXPECT_NEAR(inner[0] / inner[1], 4.0, 0.2);
  EXPECT_NEAR(ends[0] / ends[1], 2.0, 0.1);
  EXPECT_LE(inner_w[0], 2 * inner[0]);
}

TEST(AngularVelocity, BadInputNamesTheIndex) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> t{0, 1, 2, 3};
  std::vector<Quatd> q(4);
  std::vector<Vec3d> w(4);
  EXPECT_EQ(angular_velocity(t.data(), q.data(), 1, VelocityFrame::body, w.data()).error,
            SeriesError::too_few);
  t[2] = 1;
  auto st = angular_velocity(t.data(), q.data(), 4, VelocityFrame::body, w.data());
  EXPECT_EQ(st.error, SeriesError::non_increasing_time);
  EXPECT_EQ(st.index, 2u);
  t[2] = nan;
  st = angular_velocity(t.data(), q.data(), 4, VelocityFrame::body, w.data());
  EXPECT_EQ(st.error, SeriesError::non_finite_time);
  EXPECT_EQ(st.index, 2u);
  t[2] = 2;
  q[3] = Quatd::from_wxyz(nan, 0, 0, 0);
  st = angular_velocity(t.data(), q.data(), 4, VelocityFrame::body, w.data());
  EXPECT_EQ(st.error, SeriesError::non_finite_value);
  EXPECT_EQ(st.index, 3u);
}

}  // namespace
}  // namespace gimbal

namespace gimbal {
namespace {

// The series log used for small relative rotations agrees with to_rotvec (atan2) on both sides
// of its range, at the identity, for either sign and for non-unit scale.
TEST(AngularVelocity, SeriesLogMatchesAtan2Log) {
  std::mt19937_64 rng(test::test_seed() + 12);
  std::uniform_real_distribution<double> u(-1, 1);
  double worst = 0;
  for (double angle :
       {0.0, 1e-300, 1e-12, 1e-6, 1e-3, 0.1, 0.5, 0.78, 0.79, 0.8, 1.5, 3.0, 3.14159}) {
    for (int trial = 0; trial < 200; ++trial) {
      Vec3d axis{{u(rng), u(rng), u(rng)}};
      axis = (1 / norm(axis)) * axis;
      Quatd q = to_quaternion(RotationVector(angle * axis));
      const double scale = trial % 3 == 0 ? 1.0 + 1e-12 : 1.0;
      if (trial % 2) q = Quatd::from_wxyz(-q.w(), -q.x(), -q.y(), -q.z());
      q = Quatd::from_wxyz(scale * q.w(), scale * q.x(), scale * q.y(), scale * q.z());
      const Vec3d a = detail::log_relative(q), b = to_rotation_vector(q).vector();
      worst = std::fmax(worst, norm(a - b) / std::fmax(angle, 1e-300));
    }
  }
  std::printf("series log vs atan2 log: worst relative %.2e\n", worst);
  EXPECT_LE(worst, 4e-16);
}

}  // namespace
}  // namespace gimbal

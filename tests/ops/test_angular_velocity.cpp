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

// The block path (blocks of detail::kRateBlock samples, wide steps redone in a second pass)
// across block boundaries: lengths around one and two blocks (the last block holding a single
// sample at n = 2 kRateBlock + 1), a stretch of steps of more than 45 degrees (beyond the
// series log), jittered times. Constant rate: exact (to rounding) in both frames, at every
// sample; coning: equal to the per-sample pass (angular_velocity_each) to rounding.
TEST(AngularVelocity, BlocksAreExactAcrossBoundariesAndWideSteps) {
  std::mt19937_64 rng(test::test_seed() + 13);
  constexpr std::size_t B = detail::kRateBlock;
  const Vec3d c{{0.7, -1.9, 2.3}};  // |c| = 3.06 rad/s
  const Motion constant{{{0, 0, 0}}, c, test::random_quaternion<double>(rng)};
  const Motion coning{
      {{0, 0, 2.0}}, {{0, 0, -2.0}}, to_quaternion(RotationVector(Vec3d{{0.3, 0, 0}}))};
  std::uniform_real_distribution<double> u(0.5, 1.5);
  for (std::size_t n :
       {std::size_t{2}, std::size_t{3}, B - 1, B, B + 1, 2 * B + 1, std::size_t{1000}}) {
    std::vector<double> t(n);
    double x = 0.3;
    std::size_t wide = 0;
    for (std::size_t i = 0; i < n; ++i, x += (i % 97 < 5 ? 0.3 : 0.02) * u(rng)) t[i] = x;
    for (std::size_t i = 0; i + 1 < n; ++i) wide += norm(c) * (t[i + 1] - t[i]) > std::acos(-1) / 4;
    if (n > 100) {
      EXPECT_GT(wide, 5u);
    }
    for (const Motion* m : {&constant, &coning}) {
      std::vector<Quatd> q(n);
      for (std::size_t i = 0; i < n; ++i) q[i] = m->at(t[i]);
      for (std::size_t i = 0; i < n; i += 3)
        q[i] = Quatd::from_wxyz(-q[i].w(), -q[i].x(), -q[i].y(), -q[i].z());
      for (VelocityFrame f : {VelocityFrame::body, VelocityFrame::fixed}) {
        std::vector<Vec3d> w(n), ref(n);
        ASSERT_TRUE(angular_velocity(t.data(), q.data(), n, f, w.data()));
        ASSERT_TRUE(angular_velocity_each(t.data(), q.data(), n, f,
                                          [&](std::size_t i, const Vec3d& v) { ref[i] = v; }));
        for (std::size_t i = 0; i < n; ++i) {
          EXPECT_LE(norm(w[i] - ref[i]), 1e-14 * (1 + norm(ref[i]))) << n << " " << i;
          if (m == &constant) {
            const Vec3d exact = f == VelocityFrame::body ? c : m->omega_world(t[i]);
            // Exact but for the rounding of the steps: eps t / h = 2.2e-16 * 40 / 0.01 relative.
            EXPECT_LE(norm(w[i] - exact), 5e-12) << n << " " << i;
          }
        }
      }
    }
  }
}

// float: the same block path in single precision, against the closed form.
TEST(AngularVelocity, FloatBlocksMatchTheConstantRate) {
  std::mt19937_64 rng(test::test_seed() + 14);
  const Vec3d c{{0.7, -1.9, 2.3}};
  const Motion m{{{0, 0, 0}}, c, test::random_quaternion<double>(rng)};
  const std::size_t n = 700;
  std::vector<float> t(n);
  std::vector<Quatf> q(n);
  for (std::size_t i = 0; i < n; ++i) {
    t[i] = 0.05f * static_cast<float>(i);
    const Quatd qd = m.at(static_cast<double>(t[i]));
    q[i] = Quatf::from_wxyz(static_cast<float>(qd.w()), static_cast<float>(qd.x()),
                            static_cast<float>(qd.y()), static_cast<float>(qd.z()));
  }
  std::vector<Vec3f> w(n);
  ASSERT_TRUE(angular_velocity(t.data(), q.data(), n, VelocityFrame::body, w.data()));
  double worst = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) worst = std::fmax(worst, std::abs(double(w[i][k]) - c[k]));
  std::printf("float angular_velocity, constant rate 3.06 rad/s, h = 0.05: worst %.2e rad/s\n",
              worst);
  // float quaternions carry 6e-8 per component, a relative log error of that size over
  // h = 0.05 s is about 1.2e-6 rad/s; the steps' rounding (times up to 35 s: 2e-6 s of 0.05)
  // adds 4e-5 relative, 1.2e-4 rad/s at most.
  EXPECT_LE(worst, 2e-4);
}

// Bad input in a later block: the offender's index, and the rates before it written.
TEST(AngularVelocity, BadInputInALaterBlockNamesTheIndex) {
  const Vec3d c{{0.3, 0.2, -0.1}};
  const Motion m{{{0, 0, 0}}, c, Quatd::identity()};
  const std::size_t n = 600;
  std::vector<double> t(n);
  std::vector<Quatd> q(n);
  for (std::size_t i = 0; i < n; ++i) q[i] = m.at(t[i] = 0.01 * static_cast<double>(i));
  std::vector<Vec3d> w(n);
  t[300] = t[299];
  auto st = angular_velocity(t.data(), q.data(), n, VelocityFrame::body, w.data());
  EXPECT_EQ(st.error, SeriesError::non_increasing_time);
  EXPECT_EQ(st.index, 300u);
  EXPECT_LE(norm(w[298] - c), 1e-12);
  t[300] = 3.0;
  q[555] = Quatd::from_wxyz(std::numeric_limits<double>::infinity(), 0, 0, 0);
  st = angular_velocity(t.data(), q.data(), n, VelocityFrame::body, w.data());
  EXPECT_EQ(st.error, SeriesError::non_finite_value);
  EXPECT_EQ(st.index, 555u);
  EXPECT_LE(norm(w[553] - c), 1e-12);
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

// The series log used for small relative rotations agrees with to_rotation_vector (atan2) on both
// sides of its range, at the identity, for either sign and for non-unit scale.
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

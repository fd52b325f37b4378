// RotationSpline and slerp_series: interpolation at the knots, continuity of rate and
// acceleration across interior knots, exactness for constant-rate motion, convergence for
// coning motion, and every bad input named.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "gimbal/ops/rotation_spline.hpp"
#include "gimbal_test/support.hpp"
#include "series_support.hpp"

namespace gimbal {
namespace {

using test::Motion;
using test::quat_distance;

struct Knots {
  std::vector<double> t;
  std::vector<Quatd> q;
};

Knots random_knots(std::mt19937_64& rng, std::size_t n) {
  Knots k;
  std::uniform_real_distribution<double> dt(0.5, 1.5), small(-0.8, 0.8);
  double t = -2;
  Quatd q = test::random_quaternion<double>(rng);
  for (std::size_t i = 0; i < n; ++i) {
    k.t.push_back(t);
    k.q.push_back(q);
    t += dt(rng);
    q = q * to_quaternion(RotationVector(Vec3d{{small(rng), small(rng), small(rng)}}));
  }
  return k;
}

TEST(RotationSpline, PassesThroughTheKnots) {
  std::mt19937_64 rng(test::test_seed() + 20);
  for (std::size_t n : {2u, 3u, 4u, 10u, 50u}) {
    const Knots k = random_knots(rng, n);
    RotationSpline<double> s;
    ASSERT_TRUE(s.fit(k.t.data(), k.q.data(), n));
    std::vector<Quatd> out(n);
    ASSERT_TRUE(s.evaluate(k.t.data(), n, out.data()));
    for (std::size_t i = 0; i < n; ++i)
      EXPECT_LE(quat_distance(out[i], k.q[i]), 1e-14) << n << " " << i;
  }
}

TEST(RotationSpline, RateAndAccelerationContinuousAcrossKnots) {
  std::mt19937_64 rng(test::test_seed() + 21);
  const Knots k = random_knots(rng, 12);
  RotationSpline<double> s;
  ASSERT_TRUE(s.fit(k.t.data(), k.q.data(), 12));
  double jump1 = 0, jump2 = 0;
  for (std::size_t i = 1; i + 1 < 12; ++i) {
    const double eps = 1e-7;
    const double tt[2] = {k.t[i] - eps, k.t[i] + eps};
    Vec3d w[2], a[2];
    ASSERT_TRUE(s.derivative(tt, 2, 1, VelocityFrame::body, w));
    ASSERT_TRUE(s.derivative(tt, 2, 2, VelocityFrame::body, a));
    jump1 = std::fmax(jump1, norm(w[1] - w[0]));
    jump2 = std::fmax(jump2, norm(a[1] - a[0]));
  }
  std::printf("spline jumps across knots (+-1e-7): rate %.2e, acceleration %.2e\n", jump1, jump2);
  EXPECT_LE(jump1, 1e-5);  // rate changes by |alpha| 2e-7 across the window
  EXPECT_LE(jump2, 1e-5);  // SciPy's iteration stops at 1e-9 relative; alpha' 2e-7 across
}

TEST(RotationSpline, DerivativesMatchFiniteDifferencesOfTheRotation) {
  std::mt19937_64 rng(test::test_seed() + 22);
  const Knots k = random_knots(rng, 8);
  RotationSpline<double> s;
  ASSERT_TRUE(s.fit(k.t.data(), k.q.data(), 8));
  std::uniform_real_distribution<double> u(k.t.front() + 0.01, k.t.back() - 0.01);
  double worst = 0, worst_w = 0;
  for (int trial = 0; trial < 100; ++trial) {
    const double t = u(rng), h = 1e-5;
    const double tt[3] = {t - h, t, t + h};
    Quatd q[3];
    ASSERT_TRUE(s.evaluate(tt, 3, q));
    Vec3d w, ww, a;
    ASSERT_TRUE(s.derivative(&t, 1, 1, VelocityFrame::body, &w));
    ASSERT_TRUE(s.derivative(&t, 1, 1, VelocityFrame::fixed, &ww));
    ASSERT_TRUE(s.derivative(&t, 1, 2, VelocityFrame::body, &a));
    // body rate = log(R(t)^T R(t + h)) - log(R(t)^T R(t - h)) over 2h, error O(h^2)
    const Vec3d fd = (0.5 / h) * (to_rotation_vector(q[1].conjugate() * q[2]).vector() -
                                  to_rotation_vector(q[1].conjugate() * q[0]).vector());
    worst = std::fmax(worst, norm(fd - w));
    worst_w = std::fmax(worst_w, norm(rotate(q[1], w) - ww));
    Vec3d wm, wp;
    ASSERT_TRUE(s.derivative(&tt[0], 1, 1, VelocityFrame::body, &wm));
    ASSERT_TRUE(s.derivative(&tt[2], 1, 1, VelocityFrame::body, &wp));
    worst = std::fmax(worst, norm((0.5 / h) * (wp - wm) - a) * 1e-1);
  }
  std::printf("spline derivative vs finite differences: %.2e\n", worst);
  EXPECT_LE(worst, 1e-8);
  EXPECT_LE(worst_w, 1e-15 * 10);
}

TEST(RotationSpline, ConstantRateIsReproducedExactly) {
  std::mt19937_64 rng(test::test_seed() + 23);
  const Vec3d c{{0.3, -0.5, 0.9}};
  const Motion m{{{0, 0, 0}}, c, test::random_quaternion<double>(rng)};
  Knots k;
  std::uniform_real_distribution<double> dt(0.2, 0.6);
  double t = 0;
  for (int i = 0; i < 15; ++i, t += dt(rng)) {
    k.t.push_back(t);
    k.q.push_back(m.at(t));
  }
  RotationSpline<double> s;
  ASSERT_TRUE(s.fit(k.t.data(), k.q.data(), k.t.size()));
  for (double x = 0; x <= k.t.back(); x += 0.01) {
    Quatd q;
    Vec3d w, a;
    ASSERT_TRUE(s.evaluate(&x, 1, &q));
    ASSERT_TRUE(s.derivative(&x, 1, 1, VelocityFrame::body, &w));
    ASSERT_TRUE(s.derivative(&x, 1, 2, VelocityFrame::body, &a));
    EXPECT_LE(quat_distance(q, m.at(x)), 1e-14);
    EXPECT_LE(norm(w - c), 1e-12);
    EXPECT_LE(norm(a), 1e-11);
  }
}

// Batch calls run in chunks of 256 (the coefficient series vectorised, points beyond their
// range redone with the closed forms): 1000 sorted times in one call agree with one call per
// time, and the constant rate is reproduced at every one of them.
TEST(RotationSpline, BatchCallsAcrossChunksMatchSinglePoints) {
  std::mt19937_64 rng(test::test_seed() + 24);
  const Vec3d c{{0.3, -0.5, 0.9}};
  const Motion m{{{0, 0, 0}}, c, test::random_quaternion<double>(rng)};
  for (int kind = 0; kind < 2; ++kind) {
    Knots k;
    if (kind == 0) {
      std::uniform_real_distribution<double> dt(0.2, 0.6);
      double t = 0;
      for (int i = 0; i < 15; ++i, t += dt(rng)) {
        k.t.push_back(t);
        k.q.push_back(m.at(t));
      }
    } else {
      k = random_knots(rng, 40);  // steps up to 0.8 rad per axis: large r on some segments
    }
    RotationSpline<double> s;
    ASSERT_TRUE(s.fit(k.t.data(), k.q.data(), k.t.size()));
    std::uniform_real_distribution<double> u(k.t.front(), k.t.back());
    std::vector<double> x(1000);
    for (double& v : x) v = u(rng);
    std::sort(x.begin(), x.end());
    std::vector<Quatd> q(x.size());
    std::vector<Vec3d> w(x.size()), a(x.size()), ww(x.size());
    ASSERT_TRUE(s.evaluate(x.data(), x.size(), q.data()));
    ASSERT_TRUE(s.derivative(x.data(), x.size(), 1, VelocityFrame::body, w.data()));
    ASSERT_TRUE(s.derivative(x.data(), x.size(), 2, VelocityFrame::body, a.data()));
    ASSERT_TRUE(s.derivative(x.data(), x.size(), 1, VelocityFrame::fixed, ww.data()));
    for (std::size_t i = 0; i < x.size(); ++i) {
      Quatd q1;
      Vec3d w1, a1;
      ASSERT_TRUE(s.evaluate(&x[i], 1, &q1));
      ASSERT_TRUE(s.derivative(&x[i], 1, 1, VelocityFrame::body, &w1));
      ASSERT_TRUE(s.derivative(&x[i], 1, 2, VelocityFrame::body, &a1));
      EXPECT_LE(quat_distance(q[i], q1), 1e-15) << i;
      EXPECT_LE(norm(w[i] - w1), 1e-14 * (1 + norm(w1))) << i;
      EXPECT_LE(norm(a[i] - a1), 1e-14 * (1 + norm(a1))) << i;
      EXPECT_LE(norm(ww[i] - rotate(q[i], w[i])), 1e-14 * (1 + norm(w1))) << i;
      if (kind == 0) {
        EXPECT_LE(quat_distance(q[i], m.at(x[i])), 1e-14) << i;
        EXPECT_LE(norm(w[i] - c), 1e-12) << i;
        EXPECT_LE(norm(a[i]), 1e-11) << i;
      }
    }
  }
}

TEST(RotationSpline, ConingRateAndAccelerationConverge) {
  const double W = 2.0;
  const Motion m{{{0, 0, W}}, {{0, 0, -W}}, to_quaternion(RotationVector(Vec3d{{0.3, 0, 0}}))};
  double err_rate[2], err_acc[2];
  for (int level = 0; level < 2; ++level) {
    const double h = 0.05 / (1 << level);
    Knots k;
    for (double t = 0; t <= 2.0 + 1e-12; t += h) {
      k.t.push_back(t);
      k.q.push_back(m.at(t));
    }
    RotationSpline<double> s;
    ASSERT_TRUE(s.fit(k.t.data(), k.q.data(), k.t.size()));
    err_rate[level] = err_acc[level] = 0;
    for (double t = 0.5; t <= 1.5; t += 0.0037) {  // away from the ends' boundary conditions
      Vec3d w, a;
      ASSERT_TRUE(s.derivative(&t, 1, 1, VelocityFrame::body, &w));
      ASSERT_TRUE(s.derivative(&t, 1, 2, VelocityFrame::body, &a));
      err_rate[level] = std::fmax(err_rate[level], norm(w - m.omega_body(t)));
      err_acc[level] = std::fmax(err_acc[level], norm(a - m.alpha_body(t)));
    }
  }
  std::printf("coning spline h=0.05: rate %.2e acc %.2e; halving h: x%.1f, x%.1f\n", err_rate[0],
              err_acc[0], err_rate[0] / err_rate[1], err_acc[0] / err_acc[1]);
  EXPECT_LE(err_rate[0], 1e-3);
  EXPECT_GE(err_rate[0] / err_rate[1], 3.5);
  EXPECT_GE(err_acc[0] / err_acc[1], 1.8);
}

TEST(SlerpSeries, ConstantRateExactAndKnotsHit) {
  std::mt19937_64 rng(test::test_seed() + 24);
  const Vec3d c{{1.1, 0.2, -0.4}};
  const Motion m{{{0, 0, 0}}, c, test::random_quaternion<double>(rng)};
  std::vector<double> t{0, 0.3, 0.7, 1.6, 2.0};
  std::vector<Quatd> q;
  for (double x : t) q.push_back(m.at(x));
  std::vector<double> query;
  for (double x = 0; x <= 2.0; x += 0.013) query.push_back(x);
  query.insert(query.end(), t.begin(), t.end());
  std::vector<Quatd> out(query.size());
  ASSERT_TRUE(slerp_series(t.data(), q.data(), t.size(), query.data(), query.size(), out.data()));
  for (std::size_t i = 0; i < query.size(); ++i)
    EXPECT_LE(quat_distance(out[i], m.at(query[i])), 1e-14);
}

TEST(RotationSpline, BadInputNamesTheIndex) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> t{0, 1, 2, 3};
  std::vector<Quatd> q(4);
  RotationSpline<double> s;
  EXPECT_EQ(s.fit(t.data(), q.data(), 1).error, SeriesError::too_few);
  t[3] = 2;
  auto st = s.fit(t.data(), q.data(), 4);
  EXPECT_EQ(st.error, SeriesError::non_increasing_time);
  EXPECT_EQ(st.index, 3u);
  EXPECT_EQ(s.size(), 0u);
  t[3] = 3;
  q[1] = Quatd::from_wxyz(1, nan, 0, 0);
  st = s.fit(t.data(), q.data(), 4);
  EXPECT_EQ(st.error, SeriesError::non_finite_value);
  EXPECT_EQ(st.index, 1u);
  q[1] = Quatd::identity();
  ASSERT_TRUE(s.fit(t.data(), q.data(), 4));
  const double query[] = {0.5, 3.0, 3.0000001, -1};
  Quatd out[4];
  st = s.evaluate(query, 4, out);
  EXPECT_EQ(st.error, SeriesError::out_of_range);
  EXPECT_EQ(st.index, 2u);
  const double query_nan[] = {0.5, nan};
  EXPECT_EQ(s.evaluate(query_nan, 2, out).error, SeriesError::non_finite_time);
  Quatd sq[1];
  const double before[] = {-0.1};
  st = slerp_series(t.data(), q.data(), 4, before, 1, sq);
  EXPECT_EQ(st.error, SeriesError::out_of_range);
  EXPECT_EQ(st.index, 0u);
}

}  // namespace
}  // namespace gimbal

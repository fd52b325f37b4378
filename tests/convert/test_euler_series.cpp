// Continuity under a stated input tolerance (ContinuityOptions::tolerance) and over a whole
// series (to_euler_series): estimator output, orthonormal matrices and normalised quaternions
// whose noise is in the rotation itself, near gimbal lock (issue 25; docs/guarantees.md,
// "Continuity mode").
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include "gimbal/convert/euler_quaternion.hpp"
#include "gimbal/convert/euler_series.hpp"
#include "gimbal/convert/quaternion_matrix.hpp"
#include "gimbal/convert/rotation_check.hpp"
#include "gimbal_test/euler.hpp"

using namespace gimbal;
using namespace gimbal::test;

namespace {

/// The rotation angle between R(e), built in long double, and the rotation B: from the
/// Frobenius distance, |A - B|_F = 2 sqrt(2) sin(theta / 2), which keeps its relative accuracy
/// down to the smallest angles (the trace does not: 3 - tr loses everything below ~1e-9).
double angle_to(const EulerAnglesd& e, const Mat3d& B) {
  const Mat3<LD> A = to_matrix(EulerAngles<LD>{e.convention, e.first, e.second, e.third});
  LD f = 0;
  for (int i = 0; i < 9; ++i) {
    const LD d = A.m[i] - static_cast<LD>(B.m[i]);
    f += d * d;
  }
  return static_cast<double>(2 * std::asin(std::sqrt(f) / (2 * std::sqrt(LD(2)))));
}

/// The series: first 2.5 sin t + 1.5 t (the yaw of ZYX), middle pole + 1e-4 sin 3t
/// (pitch for ZYX), third 0.7 cos 2t (roll), n samples over one period t in [0, 2 pi]: the
/// middle angle crosses its pole 7 times, the first and last samples sit on it.
struct EstimatorSeries {
  Convention c;
  LD pole;
  int n;
  [[nodiscard]] EulerAngles<LD> operator()(int k) const {
    const LD t = 2 * kPi<LD> * static_cast<LD>(k) / static_cast<LD>(n - 1);
    return {c, 2.5L * std::sin(t) + 1.5L * t, pole + 1e-4L * std::sin(3 * t),
            0.7L * std::cos(2 * t)};
  }
};

enum class Input { matrix, quaternion };

/// What an estimator writes for the series: sigma = 0, the rotations rounded to double;
/// otherwise matrices with Gaussian noise of deviation sigma on each entry projected to the
/// nearest rotation (orthonormal: no defect shows the noise), or unit quaternions with that
/// noise on each component, normalised, as the matrices a quaternion log becomes.
std::vector<Mat3d> estimator_output(const EstimatorSeries& series, double sigma, Input input,
                                    std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<Mat3d> out(static_cast<std::size_t>(series.n));
  for (int k = 0; k < series.n; ++k) {
    Mat3d M = cast_matrix<double>(to_matrix(series(k)));
    if (input == Input::quaternion) {
      auto v = to_quaternion(M).to_wxyz();
      for (double& x : v) x += sigma * noise(rng);
      M = to_matrix(Quatd::from_wxyz(v[0], v[1], v[2], v[3]).normalized());
    } else if (sigma > 0) {
      for (double& x : M.m) x += sigma * noise(rng);
      M = nearest_rotation(M);
    }
    out[static_cast<std::size_t>(k)] = M;
  }
  return out;
}

/// to_euler's round-trip rounding (the round-trip tolerance) plus that of the unwrapped angles
/// themselves, eps * |angle| / 2 each once they leave [-pi, pi] (as test_euler_continuity.cpp):
/// the rotation angle an exact solution may be off its input.
double rounding(const EulerAnglesd& e) {
  return tol<double>::roundtrip + std::numeric_limits<double>::epsilon() *
                                      (std::abs(e.first) + std::abs(e.second) + std::abs(e.third));
}

struct SeriesRun {
  double worst_step = 0;    ///< largest change of any angle between consecutive samples
  double worst_fit = 0;     ///< largest rotation angle between an output and its input
  double worst_excess = 0;  ///< largest (that angle - rounding(output)), to compare with a tol
};

SeriesRun measure(const std::vector<Mat3d>& inputs, const std::vector<EulerAnglesd>& out) {
  SeriesRun run;
  for (std::size_t k = 0; k < out.size(); ++k) {
    if (k)
      run.worst_step = std::max({run.worst_step, std::abs(out[k].first - out[k - 1].first),
                                 std::abs(out[k].second - out[k - 1].second),
                                 std::abs(out[k].third - out[k - 1].third)});
    const double fit = angle_to(out[k], inputs[k]);
    run.worst_fit = std::max(run.worst_fit, fit);
    run.worst_excess = std::max(run.worst_excess, fit - rounding(out[k]));
  }
  return run;
}

std::vector<EulerAnglesd> series_of(const std::vector<Mat3d>& inputs, const Convention& c,
                                    const ContinuityOptions<double>& o) {
  std::vector<EulerAnglesd> out(inputs.size(), EulerAnglesd{c});
  to_euler_series(inputs.data(), inputs.size(), c, out.data(), o);
  return out;
}

/// The largest step of the generating angles themselves.
double truth_step(const EstimatorSeries& s) {
  double worst = 0;
  for (int k = 1; k < s.n; ++k) {
    const EulerAngles<LD> a = s(k - 1), b = s(k);
    worst = std::max({worst, static_cast<double>(std::abs(b.first - a.first)),
                      static_cast<double>(std::abs(b.third - a.third))});
  }
  return worst;
}

/// The output of to_euler_nearest never leaves the stated tolerance by more than to_euler's
/// rounding (the round-trip tolerance, 1e-15, for angles within [-pi, pi]).
constexpr double kRounding = tol<double>::roundtrip;

}  // namespace

// The bar of issue 25: orthonormal noise 1e-9 and 1e-7 (matrices projected to the nearest
// rotation, quaternions normalised), both poles, all 24 conventions, --tol 1e-6: every step of
// every angle within 10x the largest step of the noise-free series (the same rule on the
// rounded rotations), every output within the tolerance of its input.
TEST(EstimatorSeries, OrthonormalNoiseNearThePoleStaysSmooth) {
  const int n = 2000;
  ContinuityOptions<double> o;
  o.tolerance = 1e-6;
  double worst_ratio = 0, worst_truth_ratio = 0, worst_fit = 0;
  for (const Input input : {Input::matrix, Input::quaternion})
    for (const auto& c : all_conventions())
      for (const LD pole : poles(c)) {
        const EstimatorSeries series{c, pole, n};
        const std::vector<Mat3d> clean = estimator_output(series, 0.0, input, test_seed());
        const SeriesRun a = measure(clean, series_of(clean, c, o));
        for (const double sigma : {1e-9, 1e-7}) {
          const std::uint64_t seed = test_seed() + static_cast<std::uint64_t>(1e9 * sigma);
          const std::vector<Mat3d> noisy = estimator_output(series, sigma, input, seed);
          const SeriesRun b = measure(noisy, series_of(noisy, c, o));
          const auto where = [&] {
            return c.name() + " pole " + std::to_string(static_cast<double>(pole)) + " sigma " +
                   std::to_string(sigma) + (input == Input::matrix ? " matrix" : " quaternion");
          };
          EXPECT_LE(b.worst_step, 10 * a.worst_step) << where();
          EXPECT_LE(a.worst_excess, o.tolerance) << where();
          EXPECT_LE(b.worst_excess, o.tolerance) << where();
          worst_ratio = std::max(worst_ratio, b.worst_step / a.worst_step);
          worst_truth_ratio = std::max(worst_truth_ratio, b.worst_step / truth_step(series));
          worst_fit = std::max({worst_fit, a.worst_fit, b.worst_fit});
        }
      }
  std::printf(
      "[gimbal] estimator series, tol 1e-6: worst step %.2f x the noise-free series' (%.2f x the "
      "generator's), worst output-to-input angle %.3g\n",
      worst_ratio, worst_truth_ratio, worst_fit);
}

// The same series without a stated tolerance: orthonormal input shows no defect, so the noise
// estimate is 0 and the split follows the noise (the jump the issue reported): the tolerance is
// what holds it.
TEST(EstimatorSeries, WithoutAToleranceOrthonormalNoiseJumps) {
  const Convention c = Convention::zyx_intrinsic();
  const EstimatorSeries series{c, poles(c)[0], 2000};
  const std::vector<Mat3d> noisy = estimator_output(series, 1e-9, Input::matrix, test_seed());
  const SeriesRun run = measure(noisy, series_of(noisy, c, {}));
  EXPECT_GE(run.worst_step, 0.1);
  std::printf("[gimbal] orthonormal noise 1e-9 without a tolerance: worst step %.2f rad\n",
              run.worst_step);
}

// The first sample exactly at the pole (gimbal lock) of a noise-free series, a tolerance stated
// (1e-12: the hold itself is negligible here): the whole-series rule gives it the split of the
// first sample that determines one, so the series starts without a jump; the causal rule (the
// lock split, third angle 0, then nearest), which is what a series without a stated tolerance
// keeps, jumps by the third angle's value at the start, 0.7 rad.
TEST(EstimatorSeries, AtLockAtTheStartTakesTheFirstDeterminedSplit) {
  for (const auto& c : all_conventions())
    for (const LD pole : poles(c)) {
      const EstimatorSeries series{c, pole, 2000};
      std::vector<Mat3d> R(2000);
      for (int k = 0; k < series.n; ++k)
        R[static_cast<std::size_t>(k)] = exact_matrix<double>(series(k));
      R[0] = exact_matrix<double>(EulerAngles<LD>{c, 0, pole, 0.7L});  // exactly at the pole
      ASSERT_TRUE(to_euler(R[0], c).gimbal_lock) << c.name();
      ContinuityOptions<double> o;
      o.tolerance = 1e-12;
      const std::vector<EulerAnglesd> whole = series_of(R, c, o);
      const SeriesRun run = measure(R, whole);
      EXPECT_LE(run.worst_step, 1.01 * truth_step(series)) << c.name();
      EXPECT_LE(run.worst_excess, o.tolerance) << c.name();
      // The first sample carries the second's split: the same undetermined combination.
      const double s = detail::lock_sign(whole[1]);
      EXPECT_NEAR(whole[0].first - s * whole[0].third, whole[1].first - s * whole[1].third, 1e-12)
          << c.name();
      // The causal rule from the first sample's lock split jumps at the second, as does the
      // series without a stated tolerance (which keeps the causal rule).
      EulerAnglesd causal = to_euler(R[0], c).angles;
      const EulerAnglesd second = to_euler_nearest(R[1], causal);
      EXPECT_GE(
          std::max(std::abs(second.first - causal.first), std::abs(second.third - causal.third)),
          0.3)
          << c.name();
      EXPECT_GE(measure(R, series_of(R, c, {})).worst_step, 0.3) << c.name();
    }
}

// The same with noise: the first sample at the pole within the noise, 1e-7, with the stated
// tolerance 1e-6; the first samples follow the anchor (the first sample whose split the
// tolerance determines, else the one farthest from the pole) backward, and never jump.
TEST(EstimatorSeries, NoisyStartAtThePoleFollowsTheAnchor) {
  ContinuityOptions<double> o;
  o.tolerance = 1e-6;
  for (const auto& c : all_conventions()) {
    const EstimatorSeries series{c, poles(c)[1], 2000};
    const std::vector<Mat3d> noisy = estimator_output(series, 1e-7, Input::matrix, test_seed());
    EXPECT_TRUE(split_is_free(noisy[0], c, o)) << c.name();
    const std::vector<EulerAnglesd> out = series_of(noisy, c, o);
    double first_steps = 0;
    for (std::size_t k = 1; k < 50; ++k)
      first_steps = std::max({first_steps, std::abs(out[k].first - out[k - 1].first),
                              std::abs(out[k].third - out[k - 1].third)});
    EXPECT_LE(first_steps, 3 * truth_step(series)) << c.name();
  }
}

// The stated tolerance bounds every output: on rotations at distance r from the pole, from
// tol / 2 (every split allowed) to 4 sqrt(tol) (the hold faded out), with the previous
// sample's split up to 3 rad away, the output is within tol of its input (rotation angle,
// measured in long double) and keeps its determined combination; beyond 2 sqrt(tol) it is the
// exact solution, bit for bit what it is without the tolerance.
TEST(ContinuityTolerance, OutputWithinTheToleranceAndExactWhereDetermined) {
  std::mt19937_64 rng(test_seed());
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  double worst = 0;
  for (const double tol : {1e-3, 1e-5, 1e-6, 1e-8, 1e-10, 1e-12})
    for (const auto& c : all_conventions())
      for (const LD pole : poles(c))
        for (int k = 0; k < 60; ++k) {
          const double lo = std::log(tol / 2), hi = std::log(4 * std::sqrt(tol));
          const double r = std::exp(lo + (hi - lo) * k / 59.0);
          const LD side = pole > 0 ? -1 : 1;  // toward the inside of the middle angle's range
          const EulerAngles<LD> in{
              c, static_cast<LD>(u(rng)),
              pole + (c.is_proper() && pole == 0 && u(rng) < 0 ? -1 : side) * static_cast<LD>(r),
              static_cast<LD>(u(rng))};
          const Mat3d R = exact_matrix<double>(in);
          const EulerSolution<double> s = to_euler(R, c);
          const double sign = detail::lock_sign(s.angles);
          const double gap = u(rng);
          const EulerAnglesd previous{c, s.angles.first + gap / 2, s.angles.second,
                                      s.angles.third - sign * gap / 2};
          ContinuityOptions<double> o;
          o.tolerance = tol;
          const EulerAnglesd got = to_euler_nearest(R, previous, o);
          const double theta = angle_to(got, R);
          EXPECT_LE(theta, tol + kRounding) << c.name() << " tol " << tol << " r " << r;
          worst = std::max(worst, theta / tol);
          EXPECT_LE(std::abs(wrap_angle((got.first + sign * got.third) -
                                        (s.angles.first + sign * s.angles.third))),
                    1e-14)
              << c.name();
          if (r > 2.01 * std::sqrt(tol)) {
            const EulerAnglesd plain = to_euler_nearest(R, previous, ContinuityOptions<double>{});
            EXPECT_EQ(got.first, plain.first) << c.name() << " r " << r;
            EXPECT_EQ(got.second, plain.second) << c.name() << " r " << r;
            EXPECT_EQ(got.third, plain.third) << c.name() << " r " << r;
            EXPECT_TRUE(split_is_determined(R, c, o)) << c.name() << " r " << r;
          }
          if (r < tol) {
            EXPECT_TRUE(split_is_free(R, c, o)) << c.name() << " r " << r;
          }
        }
  std::printf("[gimbal] stated tolerance: worst output-to-input angle %.6f x tol\n", worst);
}

// --noise composes with the tolerance: the larger reach of the two is used, so a stated noise
// above the tolerance holds further (within the noise), and one below it changes nothing.
TEST(ContinuityTolerance, ComposesWithTheNoiseLevel) {
  const Convention c = Convention::zyx_intrinsic();
  const Mat3d R = exact_matrix<double>(EulerAngles<LD>{c, 0.4L, kPi<LD> / 2 - 1e-5L, -1.1L});
  const EulerAnglesd exact = to_euler(R, c).angles;
  const double s = detail::lock_sign(exact);  // u = first - s third is the open combination
  const EulerAnglesd previous{c, exact.first + 1.0, exact.second, exact.third - s * 1.0};
  ContinuityOptions<double> tol_only, both, small_noise;
  tol_only.tolerance = both.tolerance = small_noise.tolerance = 1e-7;
  both.noise = 1e-6;
  small_noise.noise = 1e-9;
  const auto moved = [&](const ContinuityOptions<double>& o) {
    const EulerAnglesd e = to_euler_nearest(R, previous, o);
    return std::abs(e.first - exact.first);
  };
  // Within 1e-7 the split may move 2 asin(1e-7 / 1e-5) - sqrt(1e-7) in u, half in each angle.
  EXPECT_NEAR(moved(tol_only), std::asin(1e-2) - std::sqrt(1e-7) / 2, 1e-9);
  EXPECT_NEAR(moved(both), std::asin(1e-1) - detail::kSplitSlack<double> / 2, 1e-9);
  EXPECT_EQ(moved(small_noise), moved(tol_only));
  EXPECT_LE(angle_to(to_euler_nearest(R, previous, both), R), 1e-6 + kRounding);
  EXPECT_LE(angle_to(to_euler_nearest(R, previous, tol_only), R), 1e-7 + kRounding);
}

// Without a stated tolerance nothing changes: to_euler_series is to_euler_nearest from sample
// to sample (also where the first sample is at lock), and with `previous` always.
TEST(ContinuityTolerance, SeriesIsTheCausalRuleFromADeterminedStart) {
  const Convention c = Convention::zyx_intrinsic();
  std::vector<Mat3d> R;
  for (int k = 0; k < 300; ++k)
    R.push_back(exact_matrix<double>(
        EulerAngles<LD>{c, 2.9L + 0.01L * k, 0.3L + 0.005L * k, -3.0L - 0.01L * k}));
  const std::vector<EulerAnglesd> whole = series_of(R, c, {});
  EulerAnglesd prev = to_euler(R[0], c).angles;
  EXPECT_EQ(whole[0].first, prev.first);
  for (std::size_t k = 1; k < R.size(); ++k) {
    prev = to_euler_nearest(R[k], prev);
    EXPECT_EQ(whole[k].first, prev.first) << k;
    EXPECT_EQ(whole[k].second, prev.second) << k;
    EXPECT_EQ(whole[k].third, prev.third) << k;
  }
  const EulerAnglesd seed{c, 2.9 + 2 * kPi<double>, 0.3, -3.0};
  std::vector<EulerAnglesd> from_seed(R.size(), EulerAnglesd{c});
  to_euler_series(R.data(), R.size(), c, from_seed.data(), {}, &seed);
  EXPECT_NEAR(from_seed[0].first, 2.9 + 2 * kPi<double>, 1e-12);
}

// to_euler_nearest: a smooth trajectory of orientations gives a smooth angle series, through
// gimbal lock and across +-pi, and every output still maps back to its matrix.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "gimbal/convert/euler_continuity.hpp"
#include "gimbal/convert/euler_quaternion.hpp"
#include "gimbal/convert/rotation_check.hpp"
#include "gimbal_test/euler.hpp"

using namespace gimbal;
using namespace gimbal::test;

namespace {

template <class T>
struct Track {
  double worst_step = 0;       ///< largest change of any angle between samples
  double worst_roundtrip = 0;  ///< worst matrix -> angles -> matrix, over its bound (see below)
  double worst_tracking = 0;   ///< worst distance to the generating angles, away from lock
  int locks = 0;               ///< samples reported at gimbal lock
};

/// Follows the orientations of angles(t), t = 0..n-1 (each built exactly, then rounded), with
/// to_euler_nearest started from the exact first sample.
template <class T, class F>
Track<T> follow(const Convention& c, int n, F angles) {
  Track<T> tr;
  EulerAngles<T> prev = angles(0);
  for (int t = 1; t < n; ++t) {
    const EulerAngles<T> truth = angles(t);
    const Mat3<T> R = exact_matrix<T>(EulerAngles<LD>{c, truth.first, truth.second, truth.third});
    const EulerAngles<T> got = to_euler_nearest(R, prev);
    const auto s = to_euler(R, c);
    tr.locks += s.gimbal_lock;
    tr.worst_step = std::max({tr.worst_step, static_cast<double>(std::abs(got.first - prev.first)),
                              static_cast<double>(std::abs(got.second - prev.second)),
                              static_cast<double>(std::abs(got.third - prev.third))});
    // Unwrapped angles leave (-pi, pi] and carry their own rounding, up to eps*|angle|/2 each
    // (unwrap_near adds 2*pi*k; the alternate's pi - middle rounds too), which moves the matrix
    // by at most that per angle: the tolerance is the round-trip tolerance plus eps * sum |angle|.
    const double bound =
        static_cast<double>(tol<T>::roundtrip) +
        static_cast<double>(std::numeric_limits<T>::epsilon()) *
            static_cast<double>(std::abs(got.first) + std::abs(got.second) + std::abs(got.third));
    tr.worst_roundtrip = std::max(tr.worst_roundtrip, roundtrip_error(R, got) / bound);
    if (s.lock_distance > T(1e-2)) {
      const double d = std::max({static_cast<double>(std::abs(got.first - truth.first)),
                                 static_cast<double>(std::abs(got.second - truth.second)),
                                 static_cast<double>(std::abs(got.third - truth.third))});
      tr.worst_tracking = std::max(tr.worst_tracking, d);
    }
    prev = got;
  }
  return tr;
}

}  // namespace

template <class T>
class Continuity : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(Continuity, Scalars);

// The middle angle sweeps through its pole and on (e.g. pitch 0 -> 2.6 rad, through +pi/2 where
// the canonical inverse would reflect it and jump the outer angles by pi), while the outer
// angles turn through +-pi. The exact pole is hit by one sample.
TYPED_TEST(Continuity, ThroughGimbalLockAndAcrossPi) {
  using T = TypeParam;
  const int n = 2001;
  for (const auto& c : all_conventions()) {
    const LD pole = poles(c)[0];
    const LD step = pole / 1000;  // sample 1000 is exactly at the pole (to rounding)
    auto angles = [&](int t) {
      const LD u = static_cast<LD>(t);
      return EulerAngles<T>{c, static_cast<T>(2.5L + 0.0015L * u),
                            static_cast<T>(c.is_proper() ? 0.3L + step * u : step * u),
                            static_cast<T>(-2.8L - 0.001L * u)};
    };
    if (c.is_proper()) {
      // Proper conventions: sweep the middle angle through its pole at 0 from above: 1.2 -> -0.8.
      auto angles_p = [&](int t) {
        const LD u = static_cast<LD>(t);
        return EulerAngles<T>{c, static_cast<T>(2.5L + 0.0015L * u),
                              static_cast<T>(1.0L - 0.001L * u),
                              static_cast<T>(-2.8L - 0.001L * u)};
      };
      const auto tr = follow<T>(c, n, angles_p);
      EXPECT_GE(tr.locks, 1) << c.name();          // sample 1000: middle exactly 0
      EXPECT_LE(tr.worst_step, 0.01) << c.name();  // generator steps are <= 0.0015
      EXPECT_LE(tr.worst_roundtrip, 1.0) << c.name();
      EXPECT_LE(tr.worst_tracking, 100 * std::numeric_limits<T>::epsilon()) << c.name();
    } else {
      const auto tr = follow<T>(c, n, angles);
      EXPECT_LE(tr.worst_step, 0.01) << c.name();
      EXPECT_LE(tr.worst_roundtrip, 1.0) << c.name();
      EXPECT_LE(tr.worst_tracking, 100 * std::numeric_limits<T>::epsilon()) << c.name();
    }
  }
}

// Exactly at lock the nearest split moves first and third by equal amounts from the previous
// sample: the result keeps the determined combination, maps back, and is near `previous`.
TYPED_TEST(Continuity, AtLockTheSplitIsNearestToThePrevious) {
  using T = TypeParam;
  for (const auto& c : all_conventions())
    for (LD pole : poles(c)) {
      const EulerAngles<T> prev{c, T(1.0), static_cast<T>(pole), T(-0.5)};
      const EulerAngles<LD> now{c, 1.02L, pole, -0.47L};  // both outer angles moved a little
      const Mat3<T> R = exact_matrix<T>(now);
      ASSERT_TRUE(to_euler(R, c).gimbal_lock) << c.name();
      const EulerAngles<T> got = to_euler_nearest(R, prev);
      EXPECT_LE(roundtrip_error(R, got), tol<T>::roundtrip) << c.name();
      EXPECT_LE(std::abs(got.first - prev.first), T(0.05)) << c.name();
      EXPECT_LE(std::abs(got.third - prev.third), T(0.05)) << c.name();
      // Equal moves: |d first| == |d third|.
      EXPECT_NEAR(std::abs(got.first - prev.first), std::abs(got.third - prev.third),
                  16 * std::numeric_limits<T>::epsilon())
          << c.name();
    }
}

// Far from the previous sample's turn count: the output is unwrapped to the previous one's
// neighbourhood, not wrapped into (-pi, pi].
TYPED_TEST(Continuity, KeepsTheTurnCount) {
  using T = TypeParam;
  const Convention c = Convention::zyx_intrinsic();
  const EulerAngles<T> prev{c, T(20.0), T(0.2), T(-13.0)};
  const Mat3<T> R = exact_matrix<T>(EulerAngles<LD>{c, 20.01L, 0.21L, -13.02L});
  const EulerAngles<T> got = to_euler_nearest(R, prev);
  EXPECT_NEAR(got.first, T(20.01), T(1e-4));
  EXPECT_NEAR(got.second, T(0.21), T(1e-5));
  EXPECT_NEAR(got.third, T(-13.02), T(1e-4));
  // Angles of 20 and 13 rad carry eps*|angle|/2 of rounding each (see the tolerance above).
  EXPECT_LE(roundtrip_error(R, got),
            tol<T>::roundtrip + std::numeric_limits<T>::epsilon() * T(33.2));
}

// ---- noisy input near gimbal lock ----

namespace {

struct NoisyRun {
  double worst_step = 0;       ///< largest change of any angle between samples
  double worst_excess = 0;     ///< worst |R(out) - M|_F over its bound (below); <= 1 passes
  double worst_input_fit = 0;  ///< worst |R(out) - M|_F
  double worst_tracking = 0;   ///< worst angle error against the generator, away from lock
};

/// Follows the matrices of angles(t), t = 0..n-1, each built in long double, with entry-wise
/// Gaussian noise of standard deviation sigma added (sigma = 0: just rounded), through
/// to_euler_nearest started from the exact first sample.
template <class F>
NoisyRun follow_noisy(const Convention& c, int n, double sigma, std::uint64_t seed, F angles,
                      const ContinuityOptions<double>& options = {}) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma > 0 ? sigma : 1.0);
  NoisyRun run;
  const EulerAngles<LD> first = angles(0);
  EulerAngles<double> prev{c, static_cast<double>(first.first), static_cast<double>(first.second),
                           static_cast<double>(first.third)};
  for (int t = 1; t < n; ++t) {
    const EulerAngles<LD> truth = angles(t);
    const Mat3<LD> exact = to_matrix(truth);
    Mat3d M = cast_matrix<double>(exact);
    if (sigma > 0)
      for (double& v : M.m) v += noise(rng);
    const EulerAngles<double> got = to_euler_nearest(M, prev, options);
    run.worst_step =
        std::max({run.worst_step, std::abs(got.first - prev.first),
                  std::abs(got.second - prev.second), std::abs(got.third - prev.third)});
    // The stated bound: R(out) is within the rotation angle `noise` of R(exact solution of M),
    // i.e. within 2 sqrt(2) sin(noise / 2) in Frobenius norm, and that solution reproduces the
    // nearest rotation to M, itself within |M - exact| of M (exact is a rotation): the tolerance is
    // |M - exact|_F * 2 + 2 sqrt(2) sin(noise / 2) + the round-trip tolerance with its unwrap term.
    const double used_noise = options.noise >= 0 ? options.noise : detail::input_noise(M, -1.0);
    const double bound = 2 * frobenius_ld(M, exact) +
                         2 * std::sqrt(2.0) * std::sin(used_noise / 2) + tol<double>::roundtrip +
                         std::numeric_limits<double>::epsilon() *
                             (std::abs(got.first) + std::abs(got.second) + std::abs(got.third));
    const double fit = frobenius_ld(to_matrix(got), M);
    run.worst_input_fit = std::max(run.worst_input_fit, fit);
    run.worst_excess = std::max(run.worst_excess, fit / bound);
    const double h = std::abs(c.is_proper() ? std::sin(static_cast<double>(truth.second))
                                            : std::cos(static_cast<double>(truth.second)));
    if (h > 1e-2)
      run.worst_tracking =
          std::max({run.worst_tracking, std::abs(got.first - static_cast<double>(truth.first)),
                    std::abs(got.second - static_cast<double>(truth.second)),
                    std::abs(got.third - static_cast<double>(truth.third))});
    prev = got;
  }
  return run;
}

/// The series of the continuity tolerance: the middle angle oscillates about a pole by 1e-4 rad,
/// middle = pole + 1e-4 sin 3t, crossing it 12 times over t in [0, 4 pi / 3] (pitch =
/// pi/2 + 1e-4 sin 3t for ZYX), while the outer angles turn steadily, the first across +pi.
struct PoleSeries {
  Convention c;
  LD pole;
  int n;
  EulerAngles<LD> operator()(int k) const {
    const LD t =
        4.18879020478639098461685784437267051L * static_cast<LD>(k) / static_cast<LD>(n - 1);
    return {c, 2.7L + 0.4L * t, pole + 1e-4L * std::sin(3 * t), -0.2L - 0.25L * t};
  }
};

}  // namespace

// On noisy matrices (entry-wise Gaussian noise, sigma = 1e-9) the outer angles near the pole
// are ill-determined: before the split was held, this series jumped 1.07 rad in yaw and roll.
// Tolerance: every step of every angle within 10x the largest step of the noise-free series, and
// every output reproducing its input within the stated bound (the noise level) and within
// kInputTolerance.
TEST(ContinuityNoisy, NearThePoleEveryStepStaysSmall) {
  const int n = 2001;
  const double sigma = 1e-9;
  double worst_ratio = 0, worst_fit = 0;
  for (const auto& c : all_conventions())
    for (LD pole : poles(c)) {
      const PoleSeries series{c, pole, n};
      const NoisyRun clean = follow_noisy(c, n, 0.0, test_seed(), series);
      const NoisyRun noisy = follow_noisy(c, n, sigma, test_seed(), series);
      // The generator moves first - third by 0.65 * 4.19 / 2000 = 1.4e-3 a step, which near the
      // pole one angle alone may take.
      EXPECT_LE(clean.worst_step, 2e-3) << c.name() << " pole " << static_cast<double>(pole);
      EXPECT_LE(noisy.worst_step, 10 * clean.worst_step)
          << c.name() << " pole " << static_cast<double>(pole);
      EXPECT_LE(noisy.worst_excess, 1.0) << c.name() << " pole " << static_cast<double>(pole);
      EXPECT_LE(noisy.worst_input_fit, kInputTolerance<double>) << c.name();
      EXPECT_LE(clean.worst_excess, 1.0) << c.name() << " pole " << static_cast<double>(pole);
      worst_ratio = std::max(worst_ratio, noisy.worst_step / clean.worst_step);
      worst_fit = std::max(worst_fit, noisy.worst_input_fit);
    }
  std::printf(
      "[gimbal] noisy pole series: worst step %.2f x the noise-free one, worst |R(out) - M|_F "
      "%.2g\n",
      worst_ratio, worst_fit);
}

// The same series without the hold (noise = 0: the input taken as exact) jumps: the test above
// would catch a regression to the old behaviour.
TEST(ContinuityNoisy, WithoutTheHoldTheSeriesJumps) {
  const int n = 2001;
  const Convention c = Convention::zyx_intrinsic();
  ContinuityOptions<double> exact_input;
  exact_input.noise = 0;
  const NoisyRun run =
      follow_noisy(c, n, 1e-9, test_seed(), PoleSeries{c, poles(c)[0], n}, exact_input);
  EXPECT_GE(run.worst_step, 0.1);
  std::printf("[gimbal] the same series taken as exact: worst step %.2f rad\n", run.worst_step);
}

// Away from lock the hold changes nothing that matters: a noisy series through +-180 degrees
// in its outer angles (and the middle angle through +-pi for proper conventions' pi pole
// side) tracks the generator to the noise, steps stay the generator's.
TEST(ContinuityNoisy, AcrossPlusMinus180) {
  const int n = 2001;
  for (const auto& c : all_conventions()) {
    auto angles = [&](int k) {
      const LD t = static_cast<LD>(k) / static_cast<LD>(n - 1);
      const LD mid = c.is_proper() ? 1.2L + 1.5L * t : -0.6L + 1.0L * t;
      return EulerAngles<LD>{c, 2.9L + 0.6L * t, mid,
                             -2.9L - 0.6L * t};  // first and third cross pi
    };
    const NoisyRun run = follow_noisy(c, n, 1e-9, test_seed(), angles);
    EXPECT_LE(run.worst_step, 2e-3) << c.name();      // generator steps <= 1.5e-3
    EXPECT_LE(run.worst_tracking, 1e-7) << c.name();  // noise 1e-9 over lock distance >= 0.07
    EXPECT_LE(run.worst_excess, 1.0) << c.name();
  }
}

// The pole that determines the sum is the one to_euler calls `sum`, in every convention.
TEST(ContinuityNoisy, LockSignAgreesWithToEuler) {
  for (const auto& c : all_conventions())
    for (LD pole : poles(c)) {
      const Mat3d R = exact_matrix<double>(EulerAngles<LD>{c, 0.7L, pole, -0.3L});
      const auto s = to_euler(R, c);
      ASSERT_TRUE(s.gimbal_lock) << c.name();
      const EulerAngles<double> near_pole{c, 0.0, static_cast<double>(pole) + 1e-3, 0.0};
      EXPECT_EQ(detail::lock_sign(near_pole) > 0, s.determined == LockCombination::sum) << c.name();
    }
}

// hold_split: the output turns the matrix by at most the noise angle, exactly that at the reach
// (measured on the matrices, not with the formula's own algebra), to first order in the distance to
// the pole.
TEST(ContinuityNoisy, HoldSplitStaysWithinTheNoise) {
  for (const auto& c : all_conventions())
    for (LD pole : poles(c))
      for (double r : {2e-6, 1e-5, 1e-4, 1e-3}) {
        const double noise = 1e-6;
        const EulerAngles<double> input{c, 0.4, static_cast<double>(pole) + (pole > 0 ? -r : r),
                                        -1.1};
        const double s = detail::lock_sign(input);
        // previous's split 1 rad away: beyond the reach, the output sits at the disc's edge.
        const EulerAngles<double> previous{c, input.first + 0.5, input.second,
                                           input.third - s * 0.5};
        const EulerAngles<double> out = detail::hold_split(input, previous, r, noise);
        EXPECT_NEAR(out.first + s * out.third, input.first + s * input.third, 1e-15) << c.name();
        EXPECT_GT(std::abs(out.first - input.first), 0.0) << c.name();
        // Rotation angle between the two, from the trace of A^T B in long double:
        // tr = 1 + 2 cos theta, so 3 - tr = 4 sin^2(theta / 2) (~1e-12, kept to 1e-7 relative).
        const Mat3<LD> A = matrix_ld(input), B = matrix_ld(out);
        const Mat3<LD> P = A.transpose() * B;
        const LD tr = P(0, 0) + P(1, 1) + P(2, 2);
        const double theta = static_cast<double>(2 * std::asin(std::sqrt(3 - tr) / 2));
        // first order in r; the reach given up (kSplitSlack) turns the matrix by r * slack / 2 less
        const double slack = 2 * r * r * noise + 1e-6 * noise + r * detail::kSplitSlack<double>;
        EXPECT_LE(theta, noise + slack) << c.name() << " r " << r;
        // At r = 2e-6 the reach, 2 asin(1/2) = 1.05 rad, covers the gap: the split is held, the
        // output inside the disc at r sin(1/2); beyond, it is on the disc's edge.
        if (detail::split_reach(r, noise) < 1.0) {
          EXPECT_NEAR(theta, noise, slack) << c.name() << " r " << r;
        } else {
          EXPECT_NEAR(theta, r * std::sin(0.5), slack) << c.name() << " r " << r;
        }
      }
}

// Within the noise of the pole every split is allowed: the split is previous's exactly and the
// middle angle moves toward the pole (onto it when the split turns by more than a half turn).
TEST(ContinuityNoisy, InsideTheNoiseTheSplitIsHeld) {
  const Convention c = Convention::zyx_intrinsic();
  const EulerAngles<double> input{c, 0.4, kHalfPi<double> - 1e-9, -1.1};
  const double s = detail::lock_sign(input);
  for (double turn : {0.3, 2.0, -3.0}) {
    const EulerAngles<double> previous{c, input.first + turn, input.second, input.third - s * turn};
    const EulerAngles<double> out = detail::hold_split(input, previous, 1e-9, 2e-9);  // r <= noise
    EXPECT_NEAR(out.first - s * out.third, previous.first - s * previous.third, 1e-15);
    EXPECT_NEAR(out.first + s * out.third, input.first + s * input.third, 1e-15);
    EXPECT_LE(kHalfPi<double> - out.second, 1e-9 * std::fmax(0.0, std::cos(turn)) + 1e-16);
  }
}

// The same pole series, noise-free but computed in double the way a user's pipeline would (angles
// -> quaternion -> matrix, each rounded): the sample nearest the pole (t = pi, |cos| ~ 1e-16) has
// an undetermined combination set by rounding alone. The noise floor holds the split there
// (before it, that sample jumped 0.64 rad in the quaternion series through the CLI).
TEST(ContinuityNoisy, RoundedQuaternionSeriesThroughThePole) {
  const int n = 2001;
  for (const auto& c : all_conventions())
    for (LD pole : poles(c)) {
      const PoleSeries series{c, pole, n};
      EulerAngles<double> prev{c, 2.7, static_cast<double>(pole), -0.2};
      double worst = 0;
      for (int k = 1; k < n; ++k) {
        const EulerAngles<LD> t = series(k);
        const EulerAnglesd e{c, static_cast<double>(t.first), static_cast<double>(t.second),
                             static_cast<double>(t.third)};
        const Mat3d R = to_matrix(to_quaternion(e));
        const EulerAnglesd got = to_euler_nearest(R, prev);
        worst = std::max({worst, std::abs(got.first - prev.first),
                          std::abs(got.second - prev.second), std::abs(got.third - prev.third)});
        EXPECT_LE(roundtrip_error(R, got), 4e-15) << c.name() << " sample " << k;
        prev = got;
      }
      EXPECT_LE(worst, 2e-3) << c.name() << " pole " << static_cast<double>(pole);
    }
}

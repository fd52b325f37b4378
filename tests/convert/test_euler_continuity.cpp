// to_euler_nearest: a smooth trajectory of orientations gives a smooth angle series, through
// gimbal lock and across +-pi, and every output still maps back to its matrix.
#include <cmath>

#include "gimbal/convert/euler_continuity.hpp"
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
    // by at most that per angle: the bar is the round-trip bar plus eps * sum |angle|.
    const double bound = static_cast<double>(tol<T>::roundtrip) +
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
      return EulerAngles<T>{c, static_cast<T>(2.5L + 0.0015L * u), static_cast<T>(c.is_proper() ? 0.3L + step * u : step * u),
                            static_cast<T>(-2.8L - 0.001L * u)};
    };
    if (c.is_proper()) {
      // Proper conventions: sweep the middle angle through its pole at 0 from above: 1.2 -> -0.8.
      auto angles_p = [&](int t) {
        const LD u = static_cast<LD>(t);
        return EulerAngles<T>{c, static_cast<T>(2.5L + 0.0015L * u), static_cast<T>(1.0L - 0.001L * u),
                              static_cast<T>(-2.8L - 0.001L * u)};
      };
      const auto tr = follow<T>(c, n, angles_p);
      EXPECT_GE(tr.locks, 1) << c.name();  // sample 1000: middle exactly 0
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
                  16 * std::numeric_limits<T>::epsilon()) << c.name();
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
  // Angles of 20 and 13 rad carry eps*|angle|/2 of rounding each (see the bar above).
  EXPECT_LE(roundtrip_error(R, got), tol<T>::roundtrip + std::numeric_limits<T>::epsilon() * T(33.2));
}

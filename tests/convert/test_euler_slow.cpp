// The full accuracy check of docs/guarantees.md: 10^6 uniform rotations (fixed seed) in each of the
// 24 conventions, matrix -> angles -> matrix within tol<double>::roundtrip = 1e-15 Frobenius for
// for the primary and the alternate solution (float: 1e-6; kAlternateRoundTrip is the same
// tolerance, see its comment), all primary solutions in range. Labeled `slow` in CMake: the
// sanitizer pass skips it; test_euler runs the same check on 2*10^4 rotations per convention.
#include <random>

#include "gimbal_test/euler.hpp"

using namespace gimbal;
using namespace gimbal::test;

template <class T>
class SlowRoundTrip : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(SlowRoundTrip, Scalars);

TYPED_TEST(SlowRoundTrip, MillionRandomRotationsInEachOf24Conventions) {
  using T = TypeParam;
  constexpr long kRotations = 1000000;
  // The same 10^6 rotations for every convention (generating them in long double is the
  // costly part).
  std::mt19937_64 rng(test_seed());
  std::vector<Mat3<T>> rotations(kRotations);
  for (auto& R : rotations) R = random_rotation<T>(rng);
  double worst = 0;
  for (const auto& c : all_conventions()) {
    RoundTripStats s;
    for (const Mat3<T>& R : rotations) {
      const EulerSolution<T> sol = to_euler(R, c);
      const double ep = roundtrip_error(R, sol.angles), ea = roundtrip_error(R, sol.alternate);
      s.non_finite += !(ep == ep) || !(ea == ea);
      s.primary = std::max(s.primary, ep);
      s.alternate = std::max(s.alternate, ea);
      s.alternate_over_bar += ea > static_cast<double>(tol<T>::roundtrip);
      s.out_of_range += !in_primary_ranges(sol.angles) || !in_outer_ranges(sol.alternate);
    }
    EXPECT_LE(s.primary, tol<T>::roundtrip) << c.name();
    EXPECT_LE(s.alternate, kAlternateRoundTrip<T>) << c.name();  // see its comment
    EXPECT_EQ(s.out_of_range, 0) << c.name();
    EXPECT_EQ(s.non_finite, 0) << c.name();
    worst = std::max({worst, s.primary, s.alternate});
    if (s.alternate_over_bar)
      std::printf(
          "[measured] %s: %ld alternates over the tolerance, worst %.4g; primary worst %.4g\n",
          c.name().c_str(), s.alternate_over_bar, s.alternate, s.primary);
  }
  std::printf("[measured] %s: worst round trip over 24 x 10^6 rotations, both solutions: %.3g\n",
              sizeof(T) == 8 ? "double" : "float", worst);
}

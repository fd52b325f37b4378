// Matrix -> Euler angles, away from gimbal lock: round trips of random rotations in all 24
// conventions (both solutions), ranges, angles -> matrix -> angles, golden values from SciPy
// and transforms3d, special rotations. The near-singular set is in test_euler_near_singular.cpp,
// the 10^6-rotation check in test_euler_slow.cpp.
#include <cmath>
#include <random>

#include "gimbal/convert/matrix_to_euler.hpp"
#include "gimbal_test/euler.hpp"
#include "golden.hpp"

using namespace gimbal;
using namespace gimbal::test;

template <class T>
class Inverse : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(Inverse, Scalars);

// The always-run variant of the full accuracy check: 2*10^4 uniform rotations per convention.
TYPED_TEST(Inverse, RandomRotationsRoundTripInAll24BothSolutions) {
  using T = TypeParam;
  std::mt19937_64 rng(test_seed());
  for (const auto& c : all_conventions()) {
    const RoundTripStats s = random_roundtrips<T>(c, 20000, rng);
    EXPECT_LE(s.primary, tol<T>::roundtrip) << c.name();
    EXPECT_LE(s.alternate, tol<T>::roundtrip) << c.name();
    EXPECT_EQ(s.out_of_range, 0) << c.name();
    EXPECT_EQ(s.non_finite, 0) << c.name();
  }
}

TYPED_TEST(Inverse, AlternateIsTheSeedsSecondBranch) {
  using T = TypeParam;
  std::mt19937_64 rng(test_seed() + 1);
  const T e = 8 * std::numeric_limits<T>::epsilon();
  for (const auto& c : all_conventions())
    for (int k = 0; k < 2000; ++k) {
      const Mat3<T> R = random_rotation<T>(rng);
      const auto s = to_euler(R, c);
      ASSERT_FALSE(s.gimbal_lock);
      // Tait-Bryan: middle -> pi - middle; proper: middle -> -middle; outer angles move by pi.
      const T mid = c.is_proper() ? -s.angles.second : kPi<T> - s.angles.second;
      EXPECT_LE(angle_distance(s.alternate.second, mid), e) << c.name();
      EXPECT_LE(angle_distance(s.alternate.first, s.angles.first + kPi<T>), e) << c.name();
      EXPECT_LE(angle_distance(s.alternate.third, s.angles.third + kPi<T>), e) << c.name();
      EXPECT_EQ(s.determined, LockCombination::none);
      EXPECT_EQ(s.determined_angle, T(0));
    }
}

// lock_distance is |cos(middle)| (Tait-Bryan) or |sin(middle)| (proper).
TYPED_TEST(Inverse, LockDistanceIsCosOrSinOfMiddle) {
  using T = TypeParam;
  std::mt19937_64 rng(test_seed() + 2);
  for (const auto& c : all_conventions())
    for (int k = 0; k < 500; ++k) {
      const auto s = to_euler(random_rotation<T>(rng), c);
      const T expected =
          c.is_proper() ? std::abs(std::sin(s.angles.second)) : std::abs(std::cos(s.angles.second));
      EXPECT_NEAR(s.lock_distance, expected, 8 * std::numeric_limits<T>::epsilon()) << c.name();
    }
}

// angles -> matrix -> angles gives back the angles (primary ranges, away from lock). The outer
// angles are ill-conditioned as the middle one nears its pole: a matrix error of a few ulp
// moves them by about that over lock_distance, so the tolerance is kCond * eps / lock_distance.
TYPED_TEST(Inverse, AnglesSurviveAnglesToMatrixToAngles) {
  using T = TypeParam;
  constexpr T kCond = 8;  // measured worst about 3 (double and float)
  std::mt19937_64 rng(test_seed() + 3);
  std::uniform_real_distribution<T> outer(-kPi<T>, kPi<T>);
  double worst_scaled = 0;
  for (const auto& c : all_conventions()) {
    std::uniform_real_distribution<T> mid =
        c.is_proper()
            ? std::uniform_real_distribution<T>(T(1e-3), kPi<T> - T(1e-3))
            : std::uniform_real_distribution<T>(-kHalfPi<T> + T(1e-3), kHalfPi<T> - T(1e-3));
    for (int k = 0; k < 5000; ++k) {
      const EulerAngles<T> in{c, outer(rng), mid(rng), outer(rng)};
      const auto s =
          to_euler(exact_matrix<T>(EulerAngles<LD>{c, in.first, in.second, in.third}), c);
      const T h = c.is_proper() ? std::abs(std::sin(in.second)) : std::abs(std::cos(in.second));
      const T err = max_angle_distance(s.angles, in);
      worst_scaled =
          std::max(worst_scaled, static_cast<double>(err * h / std::numeric_limits<T>::epsilon()));
      ASSERT_LE(err, kCond * std::numeric_limits<T>::epsilon() / h)
          << c.name() << " (" << in.first << ", " << in.second << ", " << in.third << ")";
    }
  }
  std::printf("[measured] %s: worst angle error * lock_distance / eps = %.2f\n",
              sizeof(T) == 8 ? "double" : "float", worst_scaled);
}

TYPED_TEST(Inverse, IdentityAndHalfTurns) {
  using T = TypeParam;
  const T p = kPi<T>;
  std::vector<Mat3<T>> mats = {
      Mat3<T>::identity(),
      Mat3<T>::from_rows(1, 0, 0, 0, -1, 0, 0, 0, -1),  // pi about x
      Mat3<T>::from_rows(-1, 0, 0, 0, 1, 0, 0, 0, -1),  // pi about y
      Mat3<T>::from_rows(-1, 0, 0, 0, -1, 0, 0, 0, 1),  // pi about z
      Mat3<T>::from_rows(0, 1, 0, 1, 0, 0, 0, 0, -1),   // pi about (1,1,0)
      Mat3<T>::from_rows(0, 0, 1, 1, 0, 0, 0, 1, 0)};   // 120 deg about (1,1,1)
  for (const auto& c : all_conventions())
    for (const auto& R : mats) {
      const auto s = to_euler(R, c);
      EXPECT_LE(roundtrip_error(R, s.angles), tol<T>::roundtrip) << c.name();
      EXPECT_LE(roundtrip_error(R, s.alternate), tol<T>::roundtrip) << c.name();
      EXPECT_TRUE(in_primary_ranges(s.angles)) << c.name();
      EXPECT_TRUE(in_outer_ranges(s.alternate)) << c.name();
    }
  // The identity in a Tait-Bryan convention is all zeros, and never -0 turned into -pi.
  const auto s = to_euler(Mat3<T>::identity(), Convention::zyx_intrinsic());
  EXPECT_EQ(s.angles.first, T(0));
  EXPECT_EQ(s.angles.second, T(0));
  EXPECT_EQ(s.angles.third, T(0));
  (void)p;
}

TYPED_TEST(Inverse, OuterAnglesAtPlusMinusPiComeBackAsPlusPi) {
  using T = TypeParam;
  // (-pi, pi]: an input outer angle of -pi must come back as +pi, never -pi.
  for (const auto& c : all_conventions()) {
    const T mid = c.is_proper() ? T(1) : T(0.5);
    for (T a1 : {-kPi<T>, kPi<T>})
      for (T a3 : {-kPi<T>, kPi<T>}) {
        const Mat3<T> R = exact_matrix<T>(EulerAngles<LD>{c, a1, mid, a3});
        const auto s = to_euler(R, c);
        EXPECT_TRUE(in_primary_ranges(s.angles)) << c.name();
        EXPECT_LE(roundtrip_error(R, s.angles), tol<T>::roundtrip) << c.name();
      }
  }
}

// A NaN or Inf anywhere must reach the angles, also in an entry the convention's formulas do
// not read (each reads only some of the nine), and also where the rest is at gimbal lock.
TEST(InverseNonFinite, NanOrInfEntryGivesNanAnglesNotAWrongAnswer) {
  const Mat3d generic =
      from_eigen(reference_matrix(EulerAnglesd{Convention::zyx_intrinsic(), 0.3, 0.2, 0.1}));
  for (const Mat3d& base : {Mat3d::identity(), generic})
    for (double bad : {std::nan(""), std::numeric_limits<double>::infinity()})
      for (std::size_t k = 0; k < 9; ++k) {
        Mat3d R = base;
        R.m[k] = bad;
        for (const auto& c : all_conventions()) {
          const auto s = to_euler(R, c);
          EXPECT_TRUE(std::isnan(s.angles.first) && std::isnan(s.angles.second) &&
                      std::isnan(s.angles.third))
              << c.name() << " entry " << k << " = " << bad;
          EXPECT_TRUE(std::isnan(s.alternate.first)) << c.name();
          EXPECT_FALSE(s.gimbal_lock) << c.name();
        }
      }
}

// SciPy's as_euler and transforms3d's mat2euler, on generic matrices (lock_distance > 0.1)
// where each of the two solutions is unique. SciPy uses gimbal's primary ranges; transforms3d
// does too except for the odd proper sequences (XZX, YXY, ZYZ and their extrinsic forms),
// where its middle angle lies in [-pi, 0]: there it returns gimbal's alternate.
TEST(InverseGolden, MatchesScipyAndTransforms3d) {
  const auto rows = read_golden();
  int checked = 0;
  double worst = 0;
  for (const auto& r : rows) {
    if (r.kind != "inverse") continue;
    Mat3d G;
    for (std::size_t k = 0; k < 9; ++k) G.m[k] = r.matrix[k];
    const auto s = to_euler(G, r.convention);
    const EulerAnglesd ref{r.convention, r.angles[0], r.angles[1], r.angles[2]};
    const bool odd_proper =
        r.convention.is_proper() &&
        r.convention.as_intrinsic().axes[1] ==
            static_cast<Axis>((index(r.convention.as_intrinsic().axes[0]) + 2) % 3);
    const bool expect_alternate = r.source == "transforms3d" && odd_proper;
    EXPECT_EQ(in_primary_ranges(ref), !expect_alternate) << r.source << " " << r.convention_name;
    const double err = max_angle_distance(expect_alternate ? s.alternate : s.angles, ref);
    worst = std::max(worst, err);
    // Conditioning <= 1/0.1 times a few ulp, on each side: 1e-14 is generous.
    EXPECT_LE(err, 1e-14) << r.source << " " << r.convention_name;
    EXPECT_TRUE(in_primary_ranges(s.angles)) << r.convention_name;
    // Float: the matrix rounded to float, the angles to float precision.
    const auto sf = to_euler(cast_matrix<float>(G), r.convention);
    const EulerAnglesf& af = expect_alternate ? sf.alternate : sf.angles;
    EXPECT_LE(max_angle_distance(EulerAnglesd{r.convention, af.first, af.second, af.third}, ref),
              1e-5)
        << r.source << " " << r.convention_name;
    ++checked;
  }
  EXPECT_EQ(checked, 24 * 8 * 2);
  std::printf("[measured] worst angle difference to SciPy/transforms3d: %.3g rad\n", worst);
}

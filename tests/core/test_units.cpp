// Radians inside, degrees at the edges: conversion helpers, literals, wrapping.
#include <cmath>
#include <limits>

#include "gimbal/core/literals.hpp"
#include "gimbal/core/scalar.hpp"
#include "gimbal_test/support.hpp"

using namespace gimbal;
using gimbal::test::ulp_distance;

template <class T>
class Units : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(Units, Scalars);

TYPED_TEST(Units, PiConstantsAreCorrectlyRounded) {
  using T = TypeParam;
  EXPECT_EQ(kPi<T>, static_cast<T>(3.141592653589793238462643383279502884L));
  EXPECT_EQ(kHalfPi<T>, static_cast<T>(1.570796326794896619231321691639751442L));
  EXPECT_EQ(kTwoPi<T>, static_cast<T>(6.283185307179586476925286766559005768L));
  if constexpr (std::is_same_v<T, double>) {
    EXPECT_EQ(kPi<T>, std::acos(-1.0));
  }
}

TYPED_TEST(Units, DegreesToRadiansAtLandmarks) {
  using T = TypeParam;
  EXPECT_EQ(deg_to_rad(T(0)), T(0));
  EXPECT_EQ(deg_to_rad(T(180)), kPi<T>);
  EXPECT_EQ(deg_to_rad(T(-180)), -kPi<T>);
  EXPECT_LE(ulp_distance(deg_to_rad(T(90)), kHalfPi<T>), 1);
  EXPECT_LE(ulp_distance(deg_to_rad(T(360)), kTwoPi<T>), 1);
  // Every whole degree: within one rounding of the exact value (computed in long double).
  for (int d = -720; d <= 720; ++d) {
    const long double exact =
        static_cast<long double>(d) * 3.141592653589793238462643383279502884L / 180.0L;
    EXPECT_LE(ulp_distance(deg_to_rad(static_cast<T>(d)), static_cast<T>(exact)), 1) << d;
  }
}

TYPED_TEST(Units, RadiansToDegreesAndBack) {
  using T = TypeParam;
  EXPECT_EQ(rad_to_deg(kPi<T>), T(180));
  EXPECT_LE(ulp_distance(rad_to_deg(kHalfPi<T>), T(90)), 1);
  for (int d = -360; d <= 360; d += 7)
    EXPECT_LE(ulp_distance(rad_to_deg(deg_to_rad(static_cast<T>(d))), static_cast<T>(d)), 2) << d;
}

TYPED_TEST(Units, WrapAngleIntoHalfOpenInterval) {
  using T = TypeParam;
  EXPECT_EQ(wrap_angle(-kPi<T>), kPi<T>);  // (-pi, pi]: -pi moves to +pi
  EXPECT_EQ(wrap_angle(kPi<T>), kPi<T>);
  EXPECT_EQ(wrap_angle(T(0)), T(0));
  EXPECT_EQ(wrap_angle(T(1)), T(1));  // already in range: unchanged, exactly
  EXPECT_EQ(wrap_angle(T(-3)), T(-3));
  EXPECT_NEAR(wrap_angle(T(3) * kHalfPi<T>), -kHalfPi<T>, 4 * std::numeric_limits<T>::epsilon());
  EXPECT_NEAR(wrap_angle(T(7)), T(7) - kTwoPi<T>, 8 * std::numeric_limits<T>::epsilon());
  EXPECT_NEAR(wrap_angle(T(-7)), kTwoPi<T> - T(7), 8 * std::numeric_limits<T>::epsilon());
  for (int k = -50; k <= 50; ++k) {
    const T a = T(0.25) + static_cast<T>(k) * kTwoPi<T>;
    const T w = wrap_angle(a);
    EXPECT_GT(w, -kPi<T>);
    EXPECT_LE(w, kPi<T>);
    // |a| up to 315: std::remainder is exact, the only error is 2*pi's rounding times k.
    EXPECT_NEAR(w, T(0.25),
                std::abs(static_cast<T>(k)) * 8 * std::numeric_limits<T>::epsilon() +
                    std::numeric_limits<T>::epsilon())
        << k;
  }
}

TYPED_TEST(Units, UnwrapNearPicksTheNearestTurn) {
  using T = TypeParam;
  EXPECT_NEAR(unwrap_near(T(-3), T(3)), T(-3) + kTwoPi<T>, 4 * std::numeric_limits<T>::epsilon());
  EXPECT_EQ(unwrap_near(T(0.5), T(0.4)), T(0.5));
  EXPECT_NEAR(unwrap_near(T(0.5), T(20)), T(0.5) + 3 * kTwoPi<T>,
              32 * std::numeric_limits<T>::epsilon());
  for (T ref = T(-10); ref <= T(10); ref += T(0.37)) {
    const T u = unwrap_near(T(1), ref);
    EXPECT_LE(std::abs(u - ref), kPi<T> * (1 + 1e-5f)) << ref;
    EXPECT_NEAR(wrap_angle(u), T(1), 32 * std::numeric_limits<T>::epsilon()) << ref;
  }
}

TEST(Literals, DegreesBecomeRadiansOnce) {
  using namespace gimbal::literals;
  static_assert(std::is_same_v<decltype(30.0_deg), double>);
  static_assert(std::is_same_v<decltype(90_deg), double>);
  constexpr double half_turn = 180_deg;  // usable in constant expressions
  EXPECT_EQ(half_turn, kPi<double>);
  EXPECT_EQ(180.0_deg, kPi<double>);
  EXPECT_EQ(-180.0_deg, -kPi<double>);
  EXPECT_LE(ulp_distance(30.0_deg, kPi<double> / 6), 1);
  EXPECT_LE(ulp_distance(90_deg, kHalfPi<double>), 1);
  EXPECT_LE(ulp_distance(45.0_deg, std::atan(1.0)), 1);
  EXPECT_EQ(0.5_rad, 0.5);
  EXPECT_EQ(0_deg, 0.0);
}

// Placeholder replaced by the core suite: the seed's ZYX matrix entry r31 = -sin(theta).
#include "gimbal_test/support.hpp"

TEST(Smoke, SeedZyxBottomLeftIsMinusSinPitch) {
  const double theta = 0.3;
  const auto R = gimbal::to_matrix(gimbal::EulerAnglesd{gimbal::Convention::zyx_intrinsic(), 0.2, theta, 0.1});
  EXPECT_NEAR(R(2, 0), -std::sin(theta), 1e-16);
}

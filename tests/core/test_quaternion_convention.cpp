// The quaternion convention docs/conventions.md states: Hamilton product, component order
// spelled out (from_wxyz / from_xyzw), canonical sign w >= 0.
#include "gimbal/convert/elementary.hpp"
#include "gimbal/convert/euler_quaternion.hpp"
#include "gimbal/convert/quaternion_matrix.hpp"
#include "gimbal/core/quaternion.hpp"
#include "gimbal_test/support.hpp"

using namespace gimbal;
using gimbal::test::frobenius_ld;

TEST(QuaternionConvention, ComponentOrderIsExplicit) {
  const auto a = Quatd::from_wxyz(1, 2, 3, 4);
  const auto b = Quatd::from_xyzw(2, 3, 4, 1);
  EXPECT_EQ(a, b);
  EXPECT_EQ(a.w(), 1);
  EXPECT_EQ(a.x(), 2);
  EXPECT_EQ(a.z(), 4);
  EXPECT_EQ(a.to_xyzw(), (std::array<double, 4>{2, 3, 4, 1}));
  EXPECT_EQ(a.to_wxyz(), (std::array<double, 4>{1, 2, 3, 4}));
}

TEST(QuaternionConvention, HamiltonProductIJIsK) {
  const auto i = Quatd::from_wxyz(0, 1, 0, 0), j = Quatd::from_wxyz(0, 0, 1, 0),
             k = Quatd::from_wxyz(0, 0, 0, 1), minus_one = Quatd::from_wxyz(-1, 0, 0, 0);
  EXPECT_EQ(i * j, k);
  EXPECT_EQ(j * k, i);
  EXPECT_EQ(k * i, j);
  EXPECT_EQ(i * i, minus_one);
  EXPECT_EQ(i * j * k, minus_one);  // Hamilton's i j k = -1 (JPL's would be +1)
}

TEST(QuaternionConvention, ProductAppliesRightFactorFirstLikeMatrices) {
  // q(a about z) is (cos a/2, 0, 0, sin a/2) and acts as the active rotation Rz(a).
  const double a = 0.7, b = -0.4;
  const Quatd qz = Quatd::from_wxyz(std::cos(a / 2), 0, 0, std::sin(a / 2));
  const Quatd qx = Quatd::from_wxyz(std::cos(b / 2), std::sin(b / 2), 0, 0);
  EXPECT_LE(frobenius_ld(to_matrix(qz), Rz(a)), 1e-15);
  EXPECT_LE(frobenius_ld(to_matrix(qz * qx), Rz(a) * Rx(b)), 1e-15);
}

TEST(QuaternionConvention, CanonicalHasNonNegativeW) {
  const auto q = Quatd::from_wxyz(-0.5, 0.5, -0.5, 0.5).canonical();
  EXPECT_EQ(q, Quatd::from_wxyz(0.5, -0.5, 0.5, -0.5));
  EXPECT_EQ(Quatd::from_wxyz(0, -1, 0, 0).canonical(), Quatd::from_wxyz(0, 1, 0, 0));
  // to_quaternion(EulerAngles) is canonical and the same rotation as to_matrix(EulerAngles).
  for (const auto& c : all_conventions()) {
    const EulerAnglesd e{c, 3.0, 2.5, -3.0};
    const Quatd qe = to_quaternion(e);
    EXPECT_GE(qe.w(), 0) << c.name();
    EXPECT_LE(frobenius_ld(to_matrix(qe), to_matrix(e)), 2e-15) << c.name();
  }
}

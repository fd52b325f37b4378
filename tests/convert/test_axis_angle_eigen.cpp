// Axis-angle and rotation vector round trips (tiny angles, pi), Eigen::AngleAxis as the
// oracle, and the gimbal/eigen.hpp conversions (exact, component order explicit).

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "gimbal/convert/axis_angle.hpp"
#include "gimbal/eigen.hpp"
#include "gimbal_test/support.hpp"

namespace gimbal {
namespace {

template <class T>
class AxisAngleTyped : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(AxisAngleTyped, Scalars);

template <class T, class Rng>
Vec3<T> random_unit(Rng& rng) {
  std::normal_distribution<double> n;
  const double a = n(rng), b = n(rng), c = n(rng), s = std::sqrt(a * a + b * b + c * c);
  return {{T(a / s), T(b / s), T(c / s)}};
}

template <class T>
std::vector<T> test_angles() {
  std::vector<T> out = {T(1e-8), T(1e-6), T(1e-3), T(0.5), T(1), T(2), T(3), kPi<T>};
  for (int k = 1; k <= (sizeof(T) == 8 ? 12 : 5); ++k)
    out.push_back(kPi<T> - T(std::pow(10.0, -k)));
  return out;
}

TYPED_TEST(AxisAngleTyped, QuaternionRoundTripAndEigenOracle) {
  using T = TypeParam;
  const T eps = std::numeric_limits<T>::epsilon();
  std::mt19937_64 rng(test::test_seed());
  for (const T angle : test_angles<T>())
    for (int trial = 0; trial < 50; ++trial) {
      const AxisAngle<T> aa{random_unit<T>(rng), angle};
      const Quaternion<T> q = to_quaternion(aa);
      // Eigen's AngleAxis -> quaternion and -> matrix as the oracle.
      const Eigen::AngleAxis<T> ea = to_eigen(aa);
      EXPECT_SAME_ROTATION(q, from_eigen(Eigen::Quaternion<T>(ea)), 2 * eps) << "angle " << angle;
      // Two independent roundings (ours through the quaternion, Eigen's Rodrigues from
      // sin/cos), each a few eps per entry: 16 eps in Frobenius norm.
      EXPECT_SAME_MATRIX(to_matrix(aa), from_eigen(Eigen::Matrix<T, 3, 3>(ea.toRotationMatrix())),
                         16 * eps);
      EXPECT_GE(q.w(), T(0));
      // Back: angle in [0, pi], relative accuracy (2 atan2 of |v| and w); axis to eps, up to
      // sign at exactly pi (where +-axis are the same rotation).
      const AxisAngle<T> back = to_axis_angle(q);
      EXPECT_NEAR(back.angle, angle, 4 * eps * angle) << "angle " << angle;
      const T sign = angle == kPi<T> && dot(back.axis, aa.axis) < 0 ? T(-1) : T(1);
      for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(back.axis[i], sign * aa.axis[i], 4 * eps) << "angle " << angle;
      // Through the matrix the entries carry absolute error eps, so the angle is accurate to
      // ~eps absolutely and the axis to ~eps / sin(angle / 2) ... (cot of the half angle).
      const AxisAngle<T> via_m = to_axis_angle(to_matrix(aa));
      EXPECT_NEAR(via_m.angle, angle, 8 * eps) << "angle " << angle;
      const T axis_tol = 8 * eps / std::fmin(T(1), angle);
      const T sign_m = dot(via_m.axis, aa.axis) < 0 ? T(-1) : T(1);
      if (angle < kPi<T> - T(1e-3)) {
        EXPECT_EQ(sign_m, T(1));
      }
      for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(via_m.axis[i], sign_m * aa.axis[i], axis_tol) << "angle " << angle;
      // Eigen's matrix -> AngleAxis agrees on the angle.
      const Eigen::AngleAxis<T> e_from_m(Eigen::Matrix<T, 3, 3>(to_eigen(to_matrix(aa))));
      EXPECT_NEAR(via_m.angle, e_from_m.angle(), 16 * eps) << "angle " << angle;
    }
}

TYPED_TEST(AxisAngleTyped, RotationVectorRoundTrips) {
  using T = TypeParam;
  const T eps = std::numeric_limits<T>::epsilon();
  std::mt19937_64 rng(test::test_seed() + 1);
  for (const T angle : test_angles<T>())
    for (int trial = 0; trial < 50; ++trial) {
      const Vec3<T> u = random_unit<T>(rng);
      const Vec3<T> r = angle * u;
      const Quaternion<T> q = to_quaternion(RotationVector(r));
      const Eigen::AngleAxis<T> ea(angle, to_eigen(u));
      EXPECT_SAME_ROTATION(q, from_eigen(Eigen::Quaternion<T>(ea)), 2 * eps) << "angle " << angle;
      EXPECT_SAME_MATRIX(to_matrix(RotationVector(r)),
                         from_eigen(Eigen::Matrix<T, 3, 3>(ea.toRotationMatrix())), 16 * eps);
      // rotvec -> quaternion -> rotvec: relative accuracy, also at 1e-8 (the series branch);
      // at exactly pi the sign of the vector is free.
      const Vec3<T> back = to_rotation_vector(q).vector();
      const T sign = angle == kPi<T> && dot(back, r) < 0 ? T(-1) : T(1);
      for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(back[i], sign * r[i], 4 * eps * angle) << "angle " << angle;
    }
  // The zero vector is the identity, exactly.
  EXPECT_TRUE(to_quaternion(RotationVector(Vec3<T>{})) == Quaternion<T>::identity());
  EXPECT_TRUE(to_rotation_vector(Quaternion<T>::identity()).vector() == Vec3<T>{});
  // Tiny vector: q = (1, r/2) to relative accuracy.
  const Vec3<T> tiny{{T(1e-8), T(-2e-8), T(3e-8)}};
  const Quaternion<T> qt = to_quaternion(RotationVector(tiny));
  EXPECT_NEAR(qt.x(), tiny[0] / 2, eps * T(1e-8));
  EXPECT_NEAR(qt.y(), tiny[1] / 2, eps * T(2e-8));
  EXPECT_NEAR(qt.z(), tiny[2] / 2, eps * T(3e-8));
}

TYPED_TEST(AxisAngleTyped, EigenConversionsAreExactAndKeepComponentOrder) {
  using T = TypeParam;
  // Quaternion: w first in gimbal's from_wxyz, Eigen stores coeffs() as x, y, z, w.
  const Quaternion<T> q = Quaternion<T>::from_wxyz(T(0.5), T(-0.5), T(0.5), T(-0.5));
  const Eigen::Quaternion<T> eq = to_eigen(q);
  EXPECT_EQ(eq.w(), T(0.5));
  EXPECT_EQ(eq.coeffs()(0), T(-0.5));  // x
  EXPECT_EQ(eq.coeffs()(3), T(0.5));   // w last in storage
  EXPECT_TRUE(from_eigen(eq) == q);
  const Quaternion<T> neg = Quaternion<T>::from_wxyz(T(-0.5), T(0.5), T(-0.5), T(0.5));
  EXPECT_TRUE(from_eigen(to_eigen(neg)) == neg);  // sign kept
  // Matrix: entry (i, j) to (i, j); Eigen's default storage is column-major, ours row-major.
  const Mat3<T> m = Mat3<T>::from_rows(1, 2, 3, 4, 5, 6, 7, 8, 9);
  const Eigen::Matrix<T, 3, 3> em = to_eigen(m);
  EXPECT_EQ(em(0, 2), T(3));
  EXPECT_EQ(em(2, 0), T(7));
  EXPECT_TRUE(from_eigen(em) == m);
  const Eigen::Matrix<T, 3, 3, Eigen::RowMajor> row_major = em;
  EXPECT_TRUE(from_eigen(row_major) == m);
  // Vectors and axis-angle.
  const Vec3<T> v{{T(1), T(-2), T(3)}};
  EXPECT_TRUE(from_eigen(to_eigen(v)) == v);
  const AxisAngle<T> aa{{{T(0), T(0.6), T(0.8)}}, T(1.25)};
  const AxisAngle<T> back = from_eigen(to_eigen(aa));
  EXPECT_TRUE(back.axis == aa.axis);
  EXPECT_EQ(back.angle, aa.angle);
  // Same action on vectors: gimbal's matrix of q and Eigen's rotate the same way.
  std::mt19937_64 rng(test::test_seed() + 2);
  const Quaternion<T> r = test::random_quaternion<T>(rng);
  const Eigen::Matrix<T, 3, 1> a = to_eigen(r) * to_eigen(v),
                               b = to_eigen(to_matrix(r)) * to_eigen(v);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(a(i), b(i), 16 * std::numeric_limits<T>::epsilon());
}

}  // namespace
}  // namespace gimbal

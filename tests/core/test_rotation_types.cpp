// The rotation-vector and axis-angle types: explicit construction, the angle of a rotation
// vector without overflow or underflow, and the identity defaults.
#include <cmath>
#include <limits>
#include <type_traits>

#include "gimbal/core/axis.hpp"
#include "gimbal/core/axis_angle.hpp"
#include "gimbal/core/mat3.hpp"
#include "gimbal/core/rotation_vector.hpp"
#include "gimbal_test/support.hpp"

using namespace gimbal;
using gimbal::test::ulp_distance;

// A plain vector never passes for a rotation vector (no implicit conversion either way).
static_assert(!std::is_convertible_v<Vec3d, RotationVectord>);
static_assert(!std::is_convertible_v<RotationVectord, Vec3d>);
static_assert(std::is_same_v<decltype(RotationVector(Vec3f{})), RotationVectorf>);

template <class T>
class RotationTypes : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(RotationTypes, Scalars);

TYPED_TEST(RotationTypes, DefaultsAreTheIdentity) {
  using T = TypeParam;
  EXPECT_EQ(RotationVector<T>().vector(), Vec3<T>{});
  EXPECT_EQ(RotationVector<T>().angle(), T(0));
  const AxisAngle<T> aa;
  EXPECT_EQ(aa.angle, T(0));
  EXPECT_EQ(aa.axis, unit_vector<T>(Axis::x));
}

TYPED_TEST(RotationTypes, AngleIsTheNormWithoutOverflowOrUnderflow) {
  using T = TypeParam;
  // 3-4-5 triangles at every scale: |(3s, 4s, 0)| = 5s exactly in real arithmetic.
  const T big = std::numeric_limits<T>::max() / T(8);
  const T tiny = std::numeric_limits<T>::denorm_min() * T(64);
  for (const T s : {T(1), T(1e-3), big, tiny, std::numeric_limits<T>::min()}) {
    const RotationVector<T> r(Vec3<T>{{T(3) * s, T(4) * s, T(0)}});
    EXPECT_LE(ulp_distance(r.angle(), T(5) * s), 2) << s;
  }
  EXPECT_TRUE(std::isnan(
      RotationVector<T>(Vec3<T>{{T(0), std::numeric_limits<T>::quiet_NaN(), T(0)}}).angle()));
}

TYPED_TEST(RotationTypes, UnitVectorAndRotateBesideTheirTypes) {
  using T = TypeParam;
  // R = rotation by +90 degrees about z, written out: x -> y, y -> -x, z -> z.
  const Mat3<T> Rz = Mat3<T>::from_rows(T(0), T(-1), T(0), T(1), T(0), T(0), T(0), T(0), T(1));
  EXPECT_EQ(rotate(Rz, unit_vector<T>(Axis::x)), unit_vector<T>(Axis::y));
  EXPECT_EQ(rotate(Rz, unit_vector<T>(Axis::y)), -unit_vector<T>(Axis::x));
  EXPECT_EQ(rotate(Rz, unit_vector<T>(Axis::z)), unit_vector<T>(Axis::z));
}

// Quaternion <-> matrix round trips on random rotations (count set by the build: 10^5 in the
// always-run binary, 10^6 in the `slow` one) and on the 180-degree set.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "gimbal/convert/quaternion_matrix.hpp"
#include "gimbal_test/support.hpp"

#ifndef GIMBAL_QUATERNION_ROUNDTRIP_COUNT
#define GIMBAL_QUATERNION_ROUNDTRIP_COUNT 100000
#endif

namespace gimbal {
namespace {

using test::LD;
constexpr long kCount = GIMBAL_QUATERNION_ROUNDTRIP_COUNT;

template <class T>
class RoundTrip : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(RoundTrip, Scalars);

TYPED_TEST(RoundTrip, RandomRotationsMatrixQuaternionMatrix) {
  using T = TypeParam;
  std::mt19937_64 rng(test::test_seed());
  double worst_m = 0, worst_q = 0;
  long bad = 0;
  for (long n = 0; n < kCount; ++n) {
    // Matrix -> quaternion -> matrix (matrix correctly rounded from long double).
    const Mat3<T> R = test::random_rotation<T>(rng);
    const Quaternion<T> q = to_quaternion(R);
    const double em = test::frobenius_ld(to_matrix(q), R);
    // Quaternion -> matrix -> quaternion (quaternion correctly rounded), up to sign.
    const Quaternion<T> p = test::random_quaternion<T>(rng);
    const double eq = static_cast<double>(test::quat_distance(to_quaternion(to_matrix(p)), p));
    worst_m = std::fmax(worst_m, em);
    worst_q = std::fmax(worst_q, eq);
    if (!(em <= test::tol<T>::roundtrip && eq <= test::tol<T>::roundtrip) && bad++ < 5)
      ADD_FAILURE() << "sample " << n << ": matrix round trip " << em << ", quaternion round trip "
                    << eq;
    // Canonical sign, always.
    if (!(q.w() >= 0) && bad++ < 5) ADD_FAILURE() << "sample " << n << ": w < 0";
  }
  EXPECT_EQ(bad, 0);
  std::printf("[gimbal] %ld samples (%s): worst matrix round trip %.3g, quaternion %.3g\n", kCount,
              sizeof(T) == 8 ? "double" : "float", worst_m, worst_q);
}

/// Rotation by `angle` about the unit `axis`, in long double: the quaternion and the
/// Rodrigues matrix R = I + sin a K + (1 - cos a) K^2 written out entry by entry.
struct Reference {
  Quaternion<LD> q;
  Mat3<LD> R;
};
Reference reference(Vec3<LD> axis, LD angle) {
  axis = (LD(1) / norm(axis)) * axis;
  const LD s = std::sin(angle), c1 = 1 - std::cos(angle);
  const LD x = axis[0], y = axis[1], z = axis[2];
  const Mat3<LD> R =
      Mat3<LD>::from_rows(1 - c1 * (y * y + z * z), -s * z + c1 * x * y, s * y + c1 * x * z,
                          s * z + c1 * x * y, 1 - c1 * (x * x + z * z), -s * x + c1 * y * z,
                          -s * y + c1 * x * z, s * x + c1 * y * z, 1 - c1 * (x * x + y * y));
  const LD h = std::sin(angle / 2);
  return {Quaternion<LD>::from_wxyz(std::cos(angle / 2), h * x, h * y, h * z), R};
}

template <class T>
Quaternion<T> narrow(const Quaternion<LD>& q) {
  return Quaternion<T>::from_wxyz(T(q.w()), T(q.x()), T(q.y()), T(q.z()));
}

std::vector<Vec3<LD>> half_turn_axes() {
  std::vector<Vec3<LD>> axes = {{{1, 0, 0}},  {{0, 1, 0}},  {{0, 0, 1}}, {{-1, 0, 0}},
                                {{0, -1, 0}}, {{0, 0, -1}}, {{1, 1, 0}}, {{0, -1, 1}},
                                {{1, 1, 1}},  {{-1, 2, -3}}};
  std::mt19937_64 rng(test::test_seed() + 7);
  std::normal_distribution<double> n;
  for (int i = 0; i < 200; ++i) axes.push_back({{LD(n(rng)), LD(n(rng)), LD(n(rng))}});
  return axes;
}

std::vector<LD> half_turn_angles() {
  const LD pi = 3.141592653589793238462643383279502884L;
  std::vector<LD> out{pi};
  for (int k = 1; k <= 15; ++k) out.push_back(pi - std::pow(LD(10), LD(-k)));
  return out;
}

TYPED_TEST(RoundTrip, HalfTurnsAndNearHalfTurns) {
  using T = TypeParam;
  const T tol = test::tol<T>::roundtrip;
  for (const auto& axis : half_turn_axes())
    for (const LD angle : half_turn_angles()) {
      const Reference ref = reference(axis, angle);
      const Mat3<T> R = test::cast_matrix<T>(ref.R);
      const Quaternion<T> q = to_quaternion(R);
      const auto where = ::testing::Message()
                         << "axis (" << double(axis[0]) << ", " << double(axis[1]) << ", "
                         << double(axis[2]) << ") angle pi - "
                         << double(3.141592653589793238L - angle);
      // The quaternion of the rounded matrix is the reference one, up to sign.
      EXPECT_SAME_ROTATION(q, narrow<T>(ref.q), 2 * tol) << where;
      EXPECT_SAME_MATRIX(to_matrix(q), R, tol) << where;
      const Quaternion<T> p = narrow<T>(ref.q);
      EXPECT_SAME_ROTATION(to_quaternion(to_matrix(p)), p, tol) << where;
      EXPECT_GE(q.w(), T(0)) << where;
      EXPECT_NEAR(q.norm(), T(1), std::numeric_limits<T>::epsilon()) << where;
    }
}

TEST(RoundTrip, CanonicalSignAtExactHalfTurns) {
  // w = 0: the first non-zero of x, y, z is positive, whichever of +-axis built the matrix.
  const auto rx = Mat3d::from_rows(1, 0, 0, 0, -1, 0, 0, 0, -1);
  const auto rz = Mat3d::from_rows(-1, 0, 0, 0, -1, 0, 0, 0, 1);
  EXPECT_EQ(to_quaternion(rx).to_wxyz(), (std::array<double, 4>{0, 1, 0, 0}));
  EXPECT_EQ(to_quaternion(rz).to_wxyz(), (std::array<double, 4>{0, 0, 0, 1}));
  // Half turn about (0, -1, 1)/sqrt 2: R = 2 u u^T - I, exactly symmetric.
  const double h = std::sqrt(0.5);
  const auto r = Mat3d::from_rows(-1, 0, 0, 0, 0, -1, 0, -1, 0);
  const auto q = to_quaternion(r);
  EXPECT_EQ(q.w(), 0.0);
  EXPECT_EQ(q.x(), 0.0);
  EXPECT_NEAR(q.y(), h, 1e-16);
  EXPECT_NEAR(q.z(), -h, 1e-16);
  // Quaternion::canonical on the negated quaternion gives the same.
  EXPECT_EQ(Quatd::from_wxyz(-0.0, -0.0, -q.y(), -q.z()).canonical().y(), q.y());
}

TEST(RoundTrip, IdentityIsExact) {
  EXPECT_EQ(to_quaternion(Mat3d::identity()).to_wxyz(), (std::array<double, 4>{1, 0, 0, 0}));
  EXPECT_TRUE(to_matrix(Quatd::identity()) == Mat3d::identity());
}

}  // namespace
}  // namespace gimbal

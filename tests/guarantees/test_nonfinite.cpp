// NaN and infinity in, for every scalar entry point (docs/guarantees.md, "NaN and infinity").

#include "guarantees_common.hpp"

namespace gimbal::test {
namespace {

template <class T>
class GuaranteesNaN : public ::testing::Test {};
TYPED_TEST_SUITE(GuaranteesNaN, ScalarTypes, ScalarName);

template <class T>
class GuaranteesInf : public ::testing::Test {};
TYPED_TEST_SUITE(GuaranteesInf, ScalarTypes, ScalarName);

template <class T>
EulerAngles<T> with_angle(const Convention& c, int slot, T v) {
  EulerAngles<T> e{c, T(0.3), T(-0.2), T(1.1)};
  (slot == 0 ? e.first : slot == 1 ? e.second : e.third) = v;
  return e;
}

// A NaN angle anywhere makes every quaternion component NaN (each elementary quaternion has a
// NaN w, and the Hamilton product multiplies it into all four), and makes the matrix non-finite.
TYPED_TEST(GuaranteesNaN, EulerToMatrixAndQuaternionPropagate) {
  using T = TypeParam;
  for (const Convention& c : all_conventions())
    for (int slot = 0; slot < 3; ++slot) {
      const EulerAngles<T> e = with_angle(c, slot, kNaN<T>);
      const Mat3<T> M = to_matrix(e);
      EXPECT_TRUE(any_nan(M)) << c.name() << " slot " << slot;
      EXPECT_EQ(is_rotation(M).defect, RotationDefect::non_finite) << c.name();
      EXPECT_EQ(nan_count(to_quaternion(e)), 4) << c.name() << " slot " << slot;
    }
}

// is_rotation names a NaN entry wherever it is, and reports NaN measurements.
TYPED_TEST(GuaranteesNaN, IsRotationReportsNonFinite) {
  using T = TypeParam;
  for (std::size_t k = 0; k < 9; ++k) {
    const RotationCheck<T> r = is_rotation(identity_with(k, kNaN<T>));
    EXPECT_FALSE(static_cast<bool>(r)) << k;
    EXPECT_EQ(r.defect, RotationDefect::non_finite) << k;
    EXPECT_TRUE(std::isnan(r.orthogonality_error) && std::isnan(r.determinant)) << k;
    EXPECT_STREQ(r.reason(), "has a NaN or infinite entry");
  }
}

// The documented contract of to_euler ("NaN entries give NaN angles"), also for an entry the
// method never reads (a NaN r11 in XYZ must not give 0, 0, 0; guarantee F1 in docs/guarantees.md):
// every angle NaN for a NaN in any entry, all 24 conventions, both solutions, no lock report.
TYPED_TEST(GuaranteesNaN, ToEulerPropagatesEveryEntry) {
  using T = TypeParam;
  for (std::size_t k = 0; k < 9; ++k)
    for (const Convention& c : all_conventions()) {
      const EulerSolution<T> s = to_euler(generic_with(k, kNaN<T>), c);
      EXPECT_TRUE(all_nan(s.angles) && all_nan(s.alternate)) << c.name() << " entry " << k;
      EXPECT_FALSE(s.gimbal_lock) << c.name() << " entry " << k;
    }
}

// NaN never triggers a lock report: the lock decision is false for NaN (h <= tol is false).
TYPED_TEST(GuaranteesNaN, ToEulerNeverReportsLock) {
  using T = TypeParam;
  Mat3<T> all;
  for (T& v : all.m) v = kNaN<T>;
  for (const Convention& c : all_conventions()) {
    const EulerSolution<T> s = to_euler(all, c);
    EXPECT_TRUE(all_nan(s.angles) && all_nan(s.alternate)) << c.name();
    EXPECT_FALSE(s.gimbal_lock) << c.name();
    EXPECT_EQ(s.determined, LockCombination::none) << c.name();
    for (std::size_t k = 0; k < 9; ++k)
      EXPECT_FALSE(to_euler(generic_with(k, kNaN<T>), c).gimbal_lock) << c.name() << " " << k;
  }
}

// Matrix -> quaternion: one NaN entry makes all four components NaN (the normalisation divides
// by a NaN norm).
TYPED_TEST(GuaranteesNaN, MatrixToQuaternionPropagates) {
  using T = TypeParam;
  for (std::size_t k = 0; k < 9; ++k)
    EXPECT_EQ(nan_count(to_quaternion(identity_with(k, kNaN<T>))), 4) << k;
}

// Quaternion -> matrix, axis-angle and rotation vector: NaN in, NaN out.
TYPED_TEST(GuaranteesNaN, QuaternionAndAxisAnglePropagate) {
  using T = TypeParam;
  for (int slot = 0; slot < 4; ++slot) {
    std::array<T, 4> c{T(0.5), T(0.5), T(0.5), T(0.5)};
    c[static_cast<std::size_t>(slot)] = kNaN<T>;
    const auto q = Quaternion<T>::from_wxyz(c[0], c[1], c[2], c[3]);
    const Mat3<T> M = to_matrix(q);
    EXPECT_TRUE(any_nan(M)) << slot;
    EXPECT_EQ(is_rotation(M).defect, RotationDefect::non_finite);
    const Vec3<T> r = to_rotation_vector(q).vector();
    EXPECT_TRUE(std::isnan(r[0]) && std::isnan(r[1]) && std::isnan(r[2])) << slot;
    EXPECT_TRUE(std::isnan(to_axis_angle(q).angle)) << slot;
  }
  EXPECT_EQ(nan_count(to_quaternion(AxisAngle<T>{{{T(0), T(0), T(1)}}, kNaN<T>})), 4);
  EXPECT_GE(nan_count(to_quaternion(AxisAngle<T>{{{kNaN<T>, T(0), T(1)}}, T(1)})), 3);
  EXPECT_EQ(nan_count(to_quaternion(RotationVector(Vec3<T>{{T(0), kNaN<T>, T(0)}}))), 4);
}

// nearest_rotation: NaN in, all nine entries NaN out (documented precondition: finite M).
// orthonormalize: NaN reaches the output.
TYPED_TEST(GuaranteesNaN, NearestRotationAndOrthonormalize) {
  using T = TypeParam;
  for (std::size_t k = 0; k < 9; ++k) {
    EXPECT_TRUE(all_nan(nearest_rotation(identity_with(k, kNaN<T>)))) << k;
    EXPECT_TRUE(any_nan(orthonormalize(identity_with(k, kNaN<T>)))) << k;
  }
}

// wrap_angle and unwrap_near: NaN in, NaN out; wrap_angle(+-Inf) is NaN (no angle is meant).
TYPED_TEST(GuaranteesNaN, WrapAnglePropagates) {
  using T = TypeParam;
  EXPECT_TRUE(std::isnan(wrap_angle(kNaN<T>)));
  EXPECT_TRUE(std::isnan(wrap_angle(kInf<T>)));
  EXPECT_TRUE(std::isnan(wrap_angle(-kInf<T>)));
  EXPECT_TRUE(std::isnan(unwrap_near(kNaN<T>, T(0))));
  EXPECT_TRUE(std::isnan(unwrap_near(T(0), kNaN<T>)));
}

// An infinite angle has no sine: the matrix is non-finite and the quaternion all NaN.
TYPED_TEST(GuaranteesInf, EulerToMatrixAndQuaternionPropagate) {
  using T = TypeParam;
  for (const Convention& c : all_conventions())
    for (int slot = 0; slot < 3; ++slot)
      for (T v : {kInf<T>, -kInf<T>}) {
        const EulerAngles<T> e = with_angle(c, slot, v);
        EXPECT_EQ(is_rotation(to_matrix(e)).defect, RotationDefect::non_finite) << c.name();
        EXPECT_EQ(nan_count(to_quaternion(e)), 4) << c.name() << " slot " << slot;
      }
  EXPECT_EQ(nan_count(to_quaternion(RotationVector(Vec3<T>{{kInf<T>, T(0), T(0)}}))), 4);
}

TYPED_TEST(GuaranteesInf, IsRotationReportsNonFinite) {
  using T = TypeParam;
  for (std::size_t k = 0; k < 9; ++k)
    for (T v : {kInf<T>, -kInf<T>}) {
      const RotationCheck<T> r = is_rotation(identity_with(k, v));
      EXPECT_EQ(r.defect, RotationDefect::non_finite) << k;
      EXPECT_FALSE(static_cast<bool>(r));
    }
}

// Matrix -> quaternion with an infinite entry: at least one component is NaN, so the result
// never passes for a rotation (the weaker property, kept; MatrixToQuaternionAllNaN is guarantee
// F2).
TYPED_TEST(GuaranteesInf, MatrixToQuaternionHasNaN) {
  using T = TypeParam;
  for (std::size_t k = 0; k < 9; ++k)
    for (T v : {kInf<T>, -kInf<T>})
      EXPECT_GE(nan_count(to_quaternion(identity_with(k, v))), 1) << k;
}

// Guarantee F2: every component NaN for any non-finite entry.
TYPED_TEST(GuaranteesInf, MatrixToQuaternionAllNaN) {
  using T = TypeParam;
  for (std::size_t k = 0; k < 9; ++k)
    for (T v : {kInf<T>, -kInf<T>})
      EXPECT_EQ(nan_count(to_quaternion(identity_with(k, v))), 4) << k;
}

// Guarantee F1: an infinite entry gives NaN angles (a method that ignores it returns finite
// angles for an infinite entry, e.g. atan2(inf, inf) = pi/4).
TYPED_TEST(GuaranteesInf, ToEulerPropagatesEveryEntry) {
  using T = TypeParam;
  for (std::size_t k = 0; k < 9; ++k)
    for (const Convention& c : all_conventions()) {
      const EulerSolution<T> s = to_euler(generic_with(k, kInf<T>), c);
      EXPECT_TRUE(all_nan(s.angles) && all_nan(s.alternate)) << c.name() << " entry " << k;
    }
}

}  // namespace
}  // namespace gimbal::test

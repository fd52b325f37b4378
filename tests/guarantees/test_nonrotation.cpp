// Matrices that are not rotations: not orthogonal, determinant -1, zero; what is_rotation
// reports, what the conversions return, and nearest_rotation / orthonormalize
// (docs/guarantees.md, "Matrices that are not rotations").

#include "guarantees_common.hpp"

namespace gimbal::test {
namespace {

template <class T>
class GuaranteesNonRotation : public ::testing::Test {};
TYPED_TEST_SUITE(GuaranteesNonRotation, ScalarTypes, ScalarName);

// The verdict and the two measurements, on matrices whose M^T M and det are written out:
// 2I (M^T M = 4I: error 3, det 8), a shear (error 1: (M^T M)_22 = 2), diag(-1, 1, 1) and -I
// (orthogonal, det -1), the zero matrix (error 1, det 0).
TYPED_TEST(GuaranteesNonRotation, IsRotationNamesTheDefect) {
  using T = TypeParam;
  struct Case {
    Mat3<T> m;
    RotationDefect defect;
    T orthogonality, det;
  };
  const Case cases[] = {
      {T(2) * Mat3<T>::identity(), RotationDefect::not_orthogonal, T(3), T(8)},
      {Mat3<T>::from_rows(1, 1, 0, 0, 1, 0, 0, 0, 1), RotationDefect::not_orthogonal, T(1), T(1)},
      {Mat3<T>::from_rows(-1, 0, 0, 0, 1, 0, 0, 0, 1), RotationDefect::reflection, T(0), T(-1)},
      {T(-1) * Mat3<T>::identity(), RotationDefect::reflection, T(0), T(-1)},
      {Mat3<T>{}, RotationDefect::not_orthogonal, T(1), T(0)},
      {Mat3<T>::identity(), RotationDefect::none, T(0), T(1)},
  };
  for (const Case& c : cases) {
    const RotationCheck<T> r = is_rotation(c.m);
    EXPECT_EQ(r.defect, c.defect);
    EXPECT_EQ(static_cast<bool>(r), c.defect == RotationDefect::none);
    EXPECT_EQ(r.orthogonality_error, c.orthogonality);
    EXPECT_EQ(r.determinant, c.det);
  }
  EXPECT_STREQ(is_rotation(T(2) * Mat3<T>::identity()).reason(),
               "not orthogonal (max |M^T M - I| above tolerance)");
  EXPECT_STREQ(is_rotation(T(-1) * Mat3<T>::identity()).reason(),
               "a reflection (determinant -1), not a rotation");
  EXPECT_STREQ(is_rotation(Mat3<T>::identity()).reason(), "a rotation");
}

// The tolerance is on max |M^T M - I| (kRotationTolerance: 1e-9 double, 1e-4 float): a
// rotation perturbed to half of it passes, to twice it fails.
TYPED_TEST(GuaranteesNonRotation, ToleranceEdge) {
  using T = TypeParam;
  std::mt19937_64 rng(test_seed());
  for (int i = 0; i < 200; ++i) {
    const Mat3<T> R = random_rotation<T>(rng);
    for (LD factor : {0.5L, 2.0L}) {
      // (1 + d) R has M^T M - I = (2d + d^2) I: error 2d + d^2.
      const LD d = factor * static_cast<LD>(kRotationTolerance<T>) / 2;
      const Mat3<T> M = cast_matrix<T>((1 + d) * widen(R));
      EXPECT_EQ(static_cast<bool>(is_rotation(M)), factor < 1) << factor;
    }
  }
}

// to_euler and to_quaternion on a non-rotation return finite angles / a unit quaternion of
// SOME rotation: they never fail, so only is_rotation (or a front end) can tell. For a
// reflection F every rotation R is at least 2 away (|R - F|_F^2 = 6 - 2 tr(R^T F) and
// tr(R^T F) <= 1 for det(R^T F) = -1), so the answer is never close to the input.
TYPED_TEST(GuaranteesNonRotation, ConversionsReturnSomeRotation) {
  using T = TypeParam;
  std::mt19937_64 rng(test_seed() + 2);
  const Mat3<T> flip = Mat3<T>::from_rows(-1, 0, 0, 0, 1, 0, 0, 0, 1);
  for (int i = 0; i < 50; ++i) {
    const Mat3<T> R = random_rotation<T>(rng);
    const Mat3<T> F = cast_matrix<T>(widen(R) * widen(flip));
    const Mat3<T> S =
        cast_matrix<T>(widen(R) * widen(Mat3<T>::from_rows(1, T(0.3), 0, 0, 1, 0, 0, 0, T(1.5))));
    for (int which = 0; which < 2; ++which) {
      const Mat3<T>& M = which == 0 ? F : S;
      const bool reflection = which == 0;
      for (const Convention& c : all_conventions()) {
        const EulerSolution<T> s = to_euler(M, c);
        ASSERT_TRUE(all_finite(s.angles) && all_finite(s.alternate)) << c.name();
        if (reflection) {
          EXPECT_GE(frobenius_ld(to_matrix(widen(s.angles)), F), 2 - 1e-6) << c.name();
        }
      }
      const Quaternion<T> q = to_quaternion(M);
      EXPECT_LE(std::abs(static_cast<LD>(q.norm()) - 1), 4 * kEps<T>);
      if (reflection) {
        EXPECT_GE(frobenius_ld(to_matrix(widen(q)), F), 2 - 1e-6);
      }
    }
  }
  // The zero matrix gives the identity quaternion (1 + trace = 1 is the largest pivot).
  EXPECT_EQ(to_quaternion(Mat3<T>{}), Quaternion<T>::identity());
}

// nearest_rotation: for M = R S with S symmetric positive definite the nearest rotation is R
// (polar decomposition); for a reflection F it is a rotation at distance exactly 2 (the bound
// above is attained). Always a rotation.
TYPED_TEST(GuaranteesNonRotation, NearestRotation) {
  using T = TypeParam;
  std::mt19937_64 rng(test_seed() + 3);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  for (int i = 0; i < 200; ++i) {
    const Mat3<T> R = random_rotation<T>(rng);
    const LD a = u(rng), b = u(rng), c = u(rng);
    const Mat3<LD> S = Mat3<LD>::from_rows(1 + a, b, c, b, 1 - a, a * c, c, a * c, 1 + b);
    const Mat3<T> M = cast_matrix<T>(widen(R) * S);
    const Mat3<T> N = nearest_rotation(M);
    EXPECT_LE(orthogonality_ld(N), 16 * kEps<T>);
    EXPECT_SAME_MATRIX(N, R, 64 * kEps<T>);
    const Mat3<T> F = cast_matrix<T>(widen(R) * Mat3<LD>::from_rows(1, 0, 0, 0, 1, 0, 0, 0, -1));
    const Mat3<T> NF = nearest_rotation(F);
    EXPECT_LE(orthogonality_ld(NF), 16 * kEps<T>);
    EXPECT_LE(det_error_ld(NF), 16 * kEps<T>);
    EXPECT_NEAR(static_cast<double>(frobenius_ld(NF, F)), 2.0, 64 * kEps<T>);
  }
}

// orthonormalize: a drift of 1e-6 (double) / 1e-3 (float) ends at rounding (two Newton-Schulz
// steps square the error twice), and stays near the original rotation.
TYPED_TEST(GuaranteesNonRotation, OrthonormalizeSmallDrift) {
  using T = TypeParam;
  std::mt19937_64 rng(test_seed() + 4);
  std::uniform_real_distribution<double> u(-1, 1);
  const LD drift = sizeof(T) >= 8 ? 1e-6L : 1e-3L;
  for (int i = 0; i < 200; ++i) {
    const Mat3<T> R = random_rotation<T>(rng);
    Mat3<LD> M = widen(R);
    for (LD& v : M.m) v += drift * u(rng);
    const Mat3<T> X = orthonormalize(cast_matrix<T>(M));
    EXPECT_LE(orthogonality_ld(X), 16 * kEps<T>);
    EXPECT_SAME_MATRIX(X, R, 4 * drift);
  }
}

}  // namespace
}  // namespace gimbal::test

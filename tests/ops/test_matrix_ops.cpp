// Rotation-matrix properties and operations, with Eigen as the independent oracle:
// is_rotation reasons, nearest_rotation vs a JacobiSVD reference, orthonormalize, compose,
// rotate, geodesic distance, slerp.

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "gimbal/convert/rotation_check.hpp"
#include "gimbal/eigen.hpp"
#include "gimbal/ops/compose.hpp"
#include "gimbal/ops/distance.hpp"
#include "gimbal/ops/slerp.hpp"
#include "gimbal_test/support.hpp"

namespace gimbal {
namespace {

using test::LD;

template <class T>
Eigen::Matrix<T, 3, 3> svd_nearest_rotation(const Eigen::Matrix<T, 3, 3>& M) {
  // U diag(1, 1, det(U V^T)) V^T: the Frobenius-nearest rotation (Kabsch / Umeyama).
  Eigen::JacobiSVD<Eigen::Matrix<T, 3, 3>> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Matrix<T, 3, 3> U = svd.matrixU(), V = svd.matrixV();
  Eigen::Matrix<T, 3, 1> d(1, 1, (U * V.transpose()).determinant() < 0 ? -1 : 1);
  return U * d.asDiagonal() * V.transpose();
}

template <class T, class Rng>
Mat3<T> gaussian_matrix(Rng& rng) {
  std::normal_distribution<double> n;
  Mat3<T> m;
  for (T& v : m.m) v = T(n(rng));
  return m;
}

template <class T>
class MatrixOps : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(MatrixOps, Scalars);

// ---------------------------------------------------------------- is_rotation

TYPED_TEST(MatrixOps, IsRotationAcceptsRotationsAndSaysWhyNot) {
  using T = TypeParam;
  std::mt19937_64 rng(test::test_seed());
  const Mat3<T> R = test::random_rotation<T>(rng);
  const auto ok = is_rotation(R);
  EXPECT_TRUE(static_cast<bool>(ok));
  EXPECT_EQ(ok.defect, RotationDefect::none);
  // orthogonality_error against Eigen's max |M^T M - I|.
  const Eigen::Matrix<T, 3, 3> E = to_eigen(R);
  const T ref = (E.transpose() * E - Eigen::Matrix<T, 3, 3>::Identity()).cwiseAbs().maxCoeff();
  EXPECT_EQ(ok.orthogonality_error, ref);
  EXPECT_NEAR(ok.determinant, E.determinant(), 4 * std::numeric_limits<T>::epsilon());

  for (const T bad : {std::numeric_limits<T>::quiet_NaN(), std::numeric_limits<T>::infinity(),
                      -std::numeric_limits<T>::infinity()})
    for (std::size_t k = 0; k < 9; ++k) {
      Mat3<T> M = R;
      M.m[k] = bad;
      const auto c = is_rotation(M);
      EXPECT_FALSE(static_cast<bool>(c));
      EXPECT_EQ(c.defect, RotationDefect::non_finite) << "entry " << k;
      EXPECT_NE(std::string(c.reason()).find("NaN or infinite"), std::string::npos);
    }

  const Mat3<T> scaled = T(1.001) * R;
  const auto s = is_rotation(scaled);
  EXPECT_EQ(s.defect, RotationDefect::not_orthogonal);
  EXPECT_NEAR(s.orthogonality_error, T(1.001) * T(1.001) - 1, T(1e-5));
  EXPECT_NE(std::string(s.reason()).find("not orthogonal"), std::string::npos);

  const Mat3<T> reflection = Mat3<T>::from_rows(1, 0, 0, 0, 1, 0, 0, 0, -1) * R;
  const auto f = is_rotation(reflection);
  EXPECT_EQ(f.defect, RotationDefect::reflection);
  EXPECT_NEAR(f.determinant, T(-1), 4 * std::numeric_limits<T>::epsilon());
  EXPECT_NE(std::string(f.reason()).find("reflection"), std::string::npos);
  EXPECT_EQ(is_rotation(T(-1) * R).defect, RotationDefect::reflection);

  // The tolerance is honoured on both sides: a shear of size d is accepted iff d <= tol.
  Mat3<T> sheared = Mat3<T>::identity();
  sheared(0, 1) = T(1e-3);  // M^T M - I has entries 1e-3 and 1e-6
  EXPECT_EQ(is_rotation(sheared, T(2e-3)).defect, RotationDefect::none);
  EXPECT_EQ(is_rotation(sheared, T(5e-4)).defect, RotationDefect::not_orthogonal);
}

// ---------------------------------------------------------------- nearest_rotation

TYPED_TEST(MatrixOps, NearestRotationAgreesWithSvdOnPerturbedRotations) {
  using T = TypeParam;
  // double: the documented 1e-14. float: both sides round at eps_f ~ 1.2e-7 times the
  // conditioning (1 here); 2e-6 leaves room for ~16 ulp.
  const double tol = sizeof(T) == 8 ? 1e-14 : 2e-6;
  std::mt19937_64 rng(test::test_seed() + 1);
  double worst = 0;
  for (const double delta : {0.0, 1e-12, 1e-8, 1e-4, 1e-2, 0.1, 0.3})
    for (int trial = 0; trial < 200; ++trial) {
      const Mat3<T> R = test::random_rotation<T>(rng);
      const Mat3<T> M = R + T(delta) * gaussian_matrix<T>(rng);
      const Mat3<T> N = nearest_rotation(M);
      // Reference in double for float too (JacobiSVD of the same rounded M).
      const Mat3d ref =
          from_eigen(svd_nearest_rotation<double>(to_eigen(test::cast_matrix<double>(M))));
      const double d = test::frobenius_ld(N, ref);
      worst = std::fmax(worst, d);
      EXPECT_LE(d, tol) << "delta " << delta << " trial " << trial;
      EXPECT_TRUE(static_cast<bool>(is_rotation(N, T(16) * std::numeric_limits<T>::epsilon())));
    }
  std::printf("[gimbal] nearest_rotation vs SVD (%s), perturbed rotations: worst %.3g\n",
              sizeof(T) == 8 ? "double" : "float", worst);
}

TYPED_TEST(MatrixOps, NearestRotationOfNegativeDeterminantMatrices) {
  using T = TypeParam;
  // M = U diag(3, 2, -1) V^T with random rotations U, V: det < 0, singular values 3, 2, 1 well
  // separated (so the answer is unique and well conditioned). Nearest rotation: U V^T, known
  // in closed form; the SVD reference must agree with it too.
  const double tol = sizeof(T) == 8 ? 1e-14 : 2e-6;
  std::mt19937_64 rng(test::test_seed() + 2);
  for (int trial = 0; trial < 200; ++trial) {
    const Mat3<LD> U = test::cast_matrix<LD>(test::random_rotation<double>(rng));
    const Mat3<LD> V = test::cast_matrix<LD>(test::random_rotation<double>(rng));
    const Mat3<LD> M_ld = U * Mat3<LD>::from_rows(3, 0, 0, 0, 2, 0, 0, 0, -1) * V.transpose();
    const Mat3<T> M = test::cast_matrix<T>(M_ld);
    ASSERT_LT(determinant(M), T(0));
    const Mat3<LD> closed_form = U * V.transpose();
    const Mat3d svd =
        from_eigen(svd_nearest_rotation<double>(to_eigen(test::cast_matrix<double>(M))));
    EXPECT_LE(test::frobenius_ld(svd, closed_form), tol) << trial;  // M rounded to T
    EXPECT_LE(test::frobenius_ld(nearest_rotation(M), svd), tol) << trial;
  }
}

TEST(MatrixOps, NearestRotationOfNanIsNan) {
  Mat3d M = Mat3d::identity();
  M(1, 2) = std::numeric_limits<double>::quiet_NaN();
  for (double v : nearest_rotation(M).m) EXPECT_TRUE(std::isnan(v));
}

// ---------------------------------------------------------------- orthonormalize

TYPED_TEST(MatrixOps, OrthonormalizeConvergesQuadratically) {
  using T = TypeParam;
  // Drift M = R (I + d E), E with entries in [-1, 1]. With G = X^T X - I, one Newton-Schulz
  // step X <- X (I - G/2) gives G' = -(3/4) G^2 + (1/4) G^3 exactly; in the max-entry norm
  // |G^2| <= 3 |G|^2, so e' <= (9/4) e^2 (1 + e/3) and two steps leave e'' <= 12 e^4 (for
  // e <= 1e-2), plus rounding of the products (16 eps).
  const T eps = std::numeric_limits<T>::epsilon();
  std::mt19937_64 rng(test::test_seed() + 3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const double d : {1e-12, 1e-9, 1e-6, 1e-4, 1e-3, 1e-2})
    for (int trial = 0; trial < 100; ++trial) {
      const Mat3<T> R = test::random_rotation<T>(rng);
      Mat3<T> E;
      for (T& v : E.m) v = T(u(rng));
      const Mat3<T> M = R * (Mat3<T>::identity() + T(d) * E);
      const T e0 = is_rotation(M, T(1)).orthogonality_error;
      const Mat3<T> X = orthonormalize(M);
      const T e2 = is_rotation(X, T(1)).orthogonality_error;
      EXPECT_LE(double(e2), 12 * std::pow(double(e0), 4) + 16 * double(eps)) << "d " << d;
      // And it converges to the nearest rotation (the polar factor, det > 0).
      if (std::pow(double(e0), 2) < double(eps)) {
        EXPECT_LE(test::frobenius_ld(X, nearest_rotation(M)), 16 * double(eps)) << "d " << d;
      }
    }
}

// ---------------------------------------------------------------- compose, rotate

TYPED_TEST(MatrixOps, CompositionInverseAndRotationMatchEigen) {
  using T = TypeParam;
  const T tol = 8 * std::numeric_limits<T>::epsilon();
  std::mt19937_64 rng(test::test_seed() + 4);
  std::normal_distribution<double> n;
  for (int trial = 0; trial < 500; ++trial) {
    const Quaternion<T> a = test::random_quaternion<T>(rng), b = test::random_quaternion<T>(rng);
    const Eigen::Quaternion<T> ea = to_eigen(a), eb = to_eigen(b);
    // Hamilton product, component by component.
    const Quaternion<T> ab = compose(a, b);
    const Eigen::Quaternion<T> eab = ea * eb;
    EXPECT_NEAR(ab.w(), eab.w(), tol);
    EXPECT_NEAR(ab.x(), eab.x(), tol);
    EXPECT_NEAR(ab.y(), eab.y(), tol);
    EXPECT_NEAR(ab.z(), eab.z(), tol);
    // Matrices: to_matrix(q) = Eigen's toRotationMatrix; composition in the same order.
    const Mat3<T> A = to_matrix(a), B = to_matrix(b);
    EXPECT_SAME_MATRIX(A, from_eigen(Eigen::Matrix<T, 3, 3>(ea.toRotationMatrix())), tol);
    EXPECT_SAME_MATRIX(compose(A, B), from_eigen(Eigen::Matrix<T, 3, 3>(eab.toRotationMatrix())),
                       2 * tol);
    EXPECT_SAME_MATRIX(compose(A, inverse(A)), Mat3<T>::identity(), tol);
    EXPECT_SAME_ROTATION(compose(a, inverse(a)), Quaternion<T>::identity(), tol);
    // Rotating a vector: matrix, quaternion, Eigen all agree.
    const Vec3<T> v{{T(n(rng)), T(n(rng)), T(n(rng))}}, c{{T(n(rng)), T(n(rng)), T(n(rng))}};
    const Eigen::Matrix<T, 3, 1> ev = ea * to_eigen(v);
    const Vec3<T> by_matrix = rotate(A, v), by_quat = rotate(a, v);
    const Vec3<T> about = rotate_about(A, c, v), about_q = rotate_about(a, c, v);
    const Eigen::Matrix<T, 3, 1> eabout = to_eigen(c) + ea * (to_eigen(v) - to_eigen(c));
    const T scale = norm(v) + norm(c);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(by_matrix[i], ev(i), tol * scale);
      EXPECT_NEAR(by_quat[i], ev(i), tol * scale);
      EXPECT_NEAR(about[i], eabout(i), 2 * tol * scale);
      EXPECT_NEAR(about_q[i], eabout(i), 2 * tol * scale);
    }
  }
}

// ---------------------------------------------------------------- geodesic distance

TYPED_TEST(MatrixOps, GeodesicDistanceMatchesEigenAngularDistance) {
  using T = TypeParam;
  const T tol = 16 * std::numeric_limits<T>::epsilon();
  std::mt19937_64 rng(test::test_seed() + 5);
  for (int trial = 0; trial < 1000; ++trial) {
    const Quaternion<T> a = test::random_quaternion<T>(rng), b = test::random_quaternion<T>(rng);
    const T ref = to_eigen(a).angularDistance(to_eigen(b));
    EXPECT_NEAR(geodesic_distance(a, b), ref, tol);
    EXPECT_NEAR(geodesic_distance(to_matrix(a), to_matrix(b)), ref, tol);
    // Sign of either quaternion does not matter; symmetric.
    const Quaternion<T> minus_b = Quaternion<T>::from_wxyz(-b.w(), -b.x(), -b.y(), -b.z());
    EXPECT_EQ(geodesic_distance(a, minus_b), geodesic_distance(a, b));
    EXPECT_NEAR(geodesic_distance(b, a), geodesic_distance(a, b), tol);
  }
}

TEST(MatrixOps, GeodesicDistanceIsAccurateNearZeroAndPi) {
  // Rotation by t about a random axis, in long double: the distance from the identity must
  // be t to relative accuracy near 0 (acos of the trace would give 0 or ~1e-8 here) and to
  // absolute accuracy near pi.
  std::mt19937_64 rng(test::test_seed() + 6);
  for (int k = 1; k <= 15; ++k) {
    const LD small = std::pow(LD(10), LD(-k));
    const LD big = 3.141592653589793238462643383279502884L - small;
    const Quaternion<LD> axis_q = test::random_quaternion<LD>(rng);
    Vec3<LD> u = axis_q.vec();
    u = (LD(1) / norm(u)) * u;
    for (const LD t : {small, big}) {
      const LD h = std::sin(t / 2);
      const Quaternion<LD> q =
          Quaternion<LD>::from_wxyz(std::cos(t / 2), h * u[0], h * u[1], h * u[2]);
      const Quatd qd = Quatd::from_wxyz(double(q.w()), double(q.x()), double(q.y()), double(q.z()));
      const double d = geodesic_distance(Quatd::identity(), qd);
      if (t == small) {
        EXPECT_NEAR(d, double(t), 4e-16 * double(t)) << "t = 1e-" << k;
      } else {
        EXPECT_NEAR(d, double(t), 8e-16) << "t = pi - 1e-" << k;
      }
      // Through matrices: absolute accuracy of the entries (~eps), also near 0.
      EXPECT_NEAR(geodesic_distance(Mat3d::identity(), test::cast_matrix<double>(to_matrix(q))),
                  double(t), 2e-15);
    }
  }
}

// ---------------------------------------------------------------- slerp

TYPED_TEST(MatrixOps, SlerpEndpointsShortestPathAndConstantSpeed) {
  using T = TypeParam;
  const T eps = std::numeric_limits<T>::epsilon();
  std::mt19937_64 rng(test::test_seed() + 7);
  for (int trial = 0; trial < 300; ++trial) {
    const Quaternion<T> a = test::random_quaternion<T>(rng);
    Quaternion<T> b = test::random_quaternion<T>(rng);
    if (trial % 2)
      b = Quaternion<T>::from_wxyz(-b.w(), -b.x(), -b.y(), -b.z());  // sign must not matter
    const T total = geodesic_distance(a, b);
    EXPECT_SAME_ROTATION(slerp(a, b, T(0)), a, 4 * eps);
    EXPECT_SAME_ROTATION(slerp(a, b, T(1)), b, 8 * eps);
    // Constant angular speed along the shorter arc: d(a, s(t)) = t * total, and consecutive
    // samples are total / 16 apart.
    for (int k = 0; k <= 16; ++k) {
      const T t = T(k) / T(16);
      const Quaternion<T> s = slerp(a, b, t);
      EXPECT_NEAR(geodesic_distance(a, s), t * total, 16 * eps) << "t " << t;
      EXPECT_NEAR(geodesic_distance(s, b), (1 - t) * total, 16 * eps) << "t " << t;
      EXPECT_NEAR(s.norm(), T(1), 2 * eps);
      // Eigen's slerp as the oracle (same shortest path).
      const Eigen::Quaternion<T> es = to_eigen(a).slerp(t, to_eigen(b));
      EXPECT_SAME_ROTATION(s, from_eigen(es), 32 * eps) << "t " << t;
    }
    // The matrix overload follows the same path.
    EXPECT_SAME_MATRIX(slerp(to_matrix(a), to_matrix(b), T(0.3)), to_matrix(slerp(a, b, T(0.3))),
                       16 * eps);
  }
}

TEST(MatrixOps, SlerpIsStableForNearlyEqualInputs) {
  // b = a rotated by 1e-k about x: the midpoint is a rotated by 0.5e-k, to relative accuracy,
  // with no 0/0 and no lerp fallback. Identical inputs give the input back.
  std::mt19937_64 rng(test::test_seed() + 8);
  const Quatd a = test::random_quaternion<double>(rng);
  EXPECT_SAME_ROTATION(slerp(a, a, 0.5), a, 2e-16);
  for (int k = 4; k <= 15; ++k) {
    const double d = std::pow(10.0, -k);
    const Quatd step = Quatd::from_wxyz(std::cos(d / 2), std::sin(d / 2), 0, 0);
    const Quatd b = a * step;
    const Quatd mid = slerp(a, b, 0.5);
    const Quatd half = Quatd::from_wxyz(std::cos(d / 4), std::sin(d / 4), 0, 0);
    EXPECT_SAME_ROTATION(mid, a * half, 4e-16) << "1e-" << k;
    const Quatd rel = a.conjugate() * mid;
    EXPECT_NEAR(rotation_angle(rel), d / 2, 4e-16 + 1e-2 * d) << "1e-" << k;  // a's rounding
  }
}

TEST(MatrixOps, SlerpAtHalfTurnStaysOnAGeodesic) {
  // 180 degrees apart: both arcs are shortest; whichever is taken, the midpoint is 90 degrees
  // from each end.
  const Quatd a = Quatd::identity();
  const Quatd b = Quatd::from_wxyz(0, 0, 1, 0);
  const Quatd mid = slerp(a, b, 0.5);
  EXPECT_NEAR(geodesic_distance(a, mid), kPi<double> / 2, 4e-16);
  EXPECT_NEAR(geodesic_distance(mid, b), kPi<double> / 2, 4e-16);
}

}  // namespace
}  // namespace gimbal

// align_vectors: Wahba's problem against Eigen's SVD (Kabsch with the det correction), exact
// recovery from noise-free pairs, the primary pair, and every degenerate input.
#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "gimbal/convert/quaternion_matrix.hpp"
#include "gimbal/ops/align_vectors.hpp"
#include "gimbal_test/support.hpp"
#include "series_support.hpp"

namespace gimbal {
namespace {

using test::quat_distance;

struct Pairs {
  std::vector<Vec3d> a, b;
  std::vector<double> w;
};

Vec3d gaussian_vec(std::mt19937_64& rng, double sigma = 1.0) {
  std::normal_distribution<double> n(0.0, sigma);
  return {{n(rng), n(rng), n(rng)}};
}

Pairs make_pairs(std::mt19937_64& rng, const Quatd& a_from_b, std::size_t n, double noise) {
  Pairs p;
  std::uniform_real_distribution<double> u(0.1, 3.0);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3d b = gaussian_vec(rng);
    p.b.push_back(b);
    p.a.push_back(rotate(a_from_b, b) + gaussian_vec(rng, noise));
    p.w.push_back(u(rng));
  }
  return p;
}

/// Independent oracle: the SVD form (SciPy's), with Eigen's JacobiSVD.
struct SvdReference {
  Eigen::Matrix3d R, sensitivity;
  double rmsd;
};

// GCC 12 sees Eigen's fixed-size singular values as maybe uninitialised after the copy
// (a false positive inside Eigen's headers). clang has no such warning (and would warn about
// the unknown name).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
SvdReference svd_reference(const Pairs& p, bool weighted) {
  Eigen::Matrix3d B = Eigen::Matrix3d::Zero();
  double wsum = 0, sq = 0;
  for (std::size_t i = 0; i < p.a.size(); ++i) {
    const double w = weighted ? p.w[i] : 1.0;
    const Eigen::Vector3d a(p.a[i][0], p.a[i][1], p.a[i][2]), b(p.b[i][0], p.b[i][1], p.b[i][2]);
    B += w * a * b.transpose();
    wsum += w;
    sq += w * (a.squaredNorm() + b.squaredNorm());
  }
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(B, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d U = svd.matrixU();
  Eigen::Vector3d s = svd.singularValues();
  if ((U * svd.matrixV().transpose()).determinant() < 0) {
    s[2] = -s[2];
    U.col(2) = -U.col(2);
  }
  SvdReference r;
  r.R = U * svd.matrixV().transpose();
  // The residual straight from its definition (SciPy's closed form sqrt(sq - 2 sum s) is the
  // same number but cancels digits when the residual is small).
  double direct = 0;
  for (std::size_t i = 0; i < p.a.size(); ++i) {
    const Eigen::Vector3d a(p.a[i][0], p.a[i][1], p.a[i][2]), b(p.b[i][0], p.b[i][1], p.b[i][2]);
    direct += (weighted ? p.w[i] : 1.0) * (a - r.R * b).squaredNorm();
  }
  r.rmsd = std::sqrt(direct);
  (void)sq;
  const double zeta = (s[0] + s[1]) * (s[1] + s[2]) * (s[2] + s[0]);
  const double kappa = s[0] * s[1] + s[1] * s[2] + s[2] * s[0];
  r.sensitivity = (wsum / static_cast<double>(p.a.size())) / zeta *
                  (kappa * Eigen::Matrix3d::Identity() + B * B.transpose());
  return r;
}
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

double max_abs_diff(const Mat3d& m, const Eigen::Matrix3d& e) {
  double d = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) d = std::fmax(d, std::abs(m(i, j) - e(i, j)));
  return d;
}

TEST(AlignVectors, MatchesSvdOnNoisySets) {
  std::mt19937_64 rng(test::test_seed());
  double worst_r = 0, worst_rmsd = 0, worst_sens = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Quatd truth = test::random_quaternion<double>(rng);
    const std::size_t n = 2 + static_cast<std::size_t>(trial % 40);
    const Pairs p = make_pairs(rng, truth, n, trial % 2 ? 0.1 : 0.5);
    for (bool weighted : {false, true}) {
      const auto got = align_vectors(p.a.data(), p.b.data(), weighted ? p.w.data() : nullptr, n);
      ASSERT_TRUE(got.status) << got.status.reason() << " trial " << trial;
      const SvdReference ref = svd_reference(p, weighted);
      worst_r = std::fmax(worst_r, max_abs_diff(to_matrix(got.a_from_b), ref.R));
      worst_rmsd = std::fmax(worst_rmsd, std::abs(got.rmsd - ref.rmsd) / ref.rmsd);
      double smax = 0;
      for (int i = 0; i < 9; ++i) smax = std::fmax(smax, std::abs(ref.sensitivity(i / 3, i % 3)));
      worst_sens = std::fmax(worst_sens, max_abs_diff(got.sensitivity, ref.sensitivity) / smax);
    }
  }
  std::printf("align vs SVD: rotation %.2e, rmsd (rel) %.2e, sensitivity (rel) %.2e\n", worst_r,
              worst_rmsd, worst_sens);
  EXPECT_LE(worst_r, 1e-12);
  EXPECT_LE(worst_rmsd, 1e-12);
  EXPECT_LE(worst_sens, 1e-12);
}

// Noise-free pairs a = R b: a is rounded to double, which moves the optimum by up to about
// eps/2 per entry, so the floor of the Frobenius error is about sqrt(9) eps/2 = 3.3e-16 times
// a few: the test requires 1.5e-15 (1.23e-15 measured over 1000 sets) when the pairs fix the
// rotation well (relative gap >= 0.5); below that the problem's own condition number 1/gap
// amplifies the same rounding, and it requires 4 eps/gap. With exactly representable a
// (AlignVectors.HardRotations*) the floor is the rounding of to_matrix alone.
TEST(AlignVectors, ExactRecoveryFromNoiseFreePairs) {
  std::mt19937_64 rng(test::test_seed() + 1);
  double worst_well = 0, worst_scaled = 0, worst_rmsd = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    const Quatd truth = test::random_quaternion<double>(rng);
    const std::size_t n = 2 + static_cast<std::size_t>(trial % 20);
    const Pairs p = make_pairs(rng, truth, n, 0.0);
    const auto got = align_vectors(p.a.data(), p.b.data(), p.w.data(), n);
    ASSERT_TRUE(got.status);
    // Both matrices built in long double, so the measure adds no rounding of its own.
    auto ld = [](const Quatd& q) {
      return to_matrix(Quaternion<test::LD>::from_wxyz(q.w(), q.x(), q.y(), q.z()));
    };
    const double e = test::frobenius_ld(ld(got.a_from_b), ld(truth));
    if (got.gap >= 0.5) worst_well = std::fmax(worst_well, e);
    worst_scaled = std::fmax(worst_scaled, e * got.gap / std::numeric_limits<double>::epsilon());
    worst_rmsd = std::fmax(worst_rmsd, got.rmsd);
  }
  std::printf(
      "noise-free recovery: worst Frobenius %.2e (gap >= 0.5), worst error x gap %.2f eps, rmsd "
      "%.2e\n",
      worst_well, worst_scaled, worst_rmsd);
  EXPECT_LE(worst_well, 1.5e-15);
  EXPECT_LE(worst_scaled, 4.0);
  EXPECT_LE(worst_rmsd, 1e-14);
}

TEST(AlignVectors, HardRotationsIdentityAndHalfTurn) {
  std::mt19937_64 rng(test::test_seed() + 2);
  // Identity, half turns about x and about (0, 0.6, 0.8), a quarter turn, 120 degrees about
  // (1, 1, 1) and a rotation within 1e-9 of a half turn. The first, second, fourth and fifth
  // map small-integer vectors to small-integer vectors exactly; all are recovered to 1e-15.
  const Quatd cases[] = {Quatd::identity(),
                         Quatd::from_wxyz(0, 1, 0, 0),
                         Quatd::from_wxyz(0, 0, 0.6, 0.8),
                         Quatd::from_wxyz(1, 0, 0, 1).normalized(),
                         Quatd::from_wxyz(0.5, 0.5, 0.5, 0.5),
                         Quatd::from_wxyz(1e-9, 0, 1, 0).normalized()};
  std::uniform_int_distribution<int> small(-4, 4);
  for (const Quatd& truth : cases) {
    std::vector<Vec3d> a, b;
    const Mat3d R = to_matrix(truth);
    for (int i = 0; i < 6; ++i) {
      b.push_back({{double(small(rng)), double(small(rng)), double(small(rng)) + 5.0 * (i % 2)}});
      a.push_back(R * b.back());
    }
    b[0] = {{1, 0, 0}};
    b[1] = {{0, 1, 0}};
    a[0] = R * b[0];
    a[1] = R * b[1];
    const auto got = align_vectors(a.data(), b.data(), nullptr, 6);
    ASSERT_TRUE(got.status);
    EXPECT_LE(test::frobenius_ld(to_matrix(got.a_from_b), R), 1e-15);
  }
}

TEST(AlignVectors, FloatAgreesWithDouble) {
  std::mt19937_64 rng(test::test_seed() + 3);
  const Quatd truth = test::random_quaternion<double>(rng);
  const Pairs p = make_pairs(rng, truth, 10, 0.05);
  std::vector<Vec3f> af, bf;
  for (std::size_t i = 0; i < 10; ++i) {
    af.push_back({{float(p.a[i][0]), float(p.a[i][1]), float(p.a[i][2])}});
    bf.push_back({{float(p.b[i][0]), float(p.b[i][1]), float(p.b[i][2])}});
  }
  const auto d = align_vectors(p.a.data(), p.b.data(), nullptr, 10);
  const auto f = align_vectors(af.data(), bf.data(), nullptr, 10);
  ASSERT_TRUE(f.status);
  const Quatd fq = Quatd::from_wxyz(f.a_from_b.w(), f.a_from_b.x(), f.a_from_b.y(), f.a_from_b.z());
  EXPECT_LE(quat_distance(fq, d.a_from_b), 1e-5);
}

TEST(AlignVectors, PrimaryPairAlignedExactlyAndRestOptimal) {
  std::mt19937_64 rng(test::test_seed() + 4);
  double worst_dir = 0;
  for (int trial = 0; trial < 100; ++trial) {
    const Quatd truth = test::random_quaternion<double>(rng);
    Pairs p = make_pairs(rng, truth, 6, 0.3);
    const std::size_t primary = static_cast<std::size_t>(trial % 6);
    p.w[primary] = std::numeric_limits<double>::infinity();
    const auto got = align_vectors(p.a.data(), p.b.data(), p.w.data(), 6);
    ASSERT_TRUE(got.status) << got.status.reason();
    EXPECT_EQ(got.primary, primary);
    EXPECT_FALSE(got.has_sensitivity);
    const Vec3d ra = rotate(got.a_from_b, p.b[primary]);
    const Vec3d u = (1 / norm(ra)) * ra, k = (1 / norm(p.a[primary])) * p.a[primary];
    worst_dir = std::fmax(worst_dir, std::atan2(norm(cross(u, k)), dot(u, k)));
    // Optimal about the primary axis: turning by +-1e-4 rad about it never lowers the loss.
    auto loss = [&](const Quatd& q) {
      double s = 0;
      for (std::size_t i = 0; i < 6; ++i)
        if (i != primary) {
          const Vec3d d = p.a[i] - rotate(q, p.b[i]);
          s += p.w[i] * dot(d, d);
        }
      return s;
    };
    const double best = loss(got.a_from_b);
    EXPECT_NEAR(std::sqrt(best), got.rmsd, 1e-12 * (1 + got.rmsd));
    for (double delta : {1e-4, -1e-4})
      EXPECT_GE(loss(to_quaternion(RotationVector(delta * k)) * got.a_from_b), best);
  }
  std::printf("primary pair: worst direction error %.2e rad\n", worst_dir);
  EXPECT_LE(worst_dir, 4e-15);  // angle between two rounded unit vectors: a few eps
}

// The hard case of the primary pair: b nearly opposite to a (rotation angle pi - t), where the
// half-angle arc alone misses by about eps / sin(t / 2). Within 4e-15 rad for t down to 1e-12.
TEST(AlignVectors, PrimaryPairNearlyAntiparallelAlignedToRounding) {
  const auto normalized = [](const Vec3d& v) { return (1 / norm(v)) * v; };
  std::mt19937_64 rng(test::test_seed() + 5);
  double worst = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3d k = normalized(gaussian_vec(rng));
    // A unit m perpendicular to k; b = -k turned by t towards m.
    const Vec3d m = normalized(cross(k, gaussian_vec(rng)));
    const double t = std::pow(10.0, -1.0 - 11.0 * (trial % 12) / 11.0);
    Vec3d a[3] = {2.5 * k, gaussian_vec(rng), gaussian_vec(rng)};
    const Vec3d b[3] = {(-std::cos(t)) * k + std::sin(t) * m, gaussian_vec(rng), gaussian_vec(rng)};
    const double w[3] = {std::numeric_limits<double>::infinity(), 1.0, 0.5};
    const auto got = align_vectors(a, b, w, 3);
    ASSERT_TRUE(got.status) << got.status.reason();
    const Vec3d u = normalized(rotate(got.a_from_b, b[0]));
    worst = std::fmax(worst, std::atan2(norm(cross(u, k)), dot(u, k)));
  }
  std::printf("primary pair near antiparallel: worst direction error %.2e rad\n", worst);
  EXPECT_LE(worst, 4e-15);
}

TEST(AlignVectors, PrimaryPairAntiparallel) {
  const Vec3d a[] = {{{1, 0, 0}}, {{0, 1, 0}}}, b[] = {{{-2, 0, 0}}, {{0, -1, 0}}};
  const double w[] = {std::numeric_limits<double>::infinity(), 1.0};
  const auto got = align_vectors(a, b, w, 2);
  ASSERT_TRUE(got.status);
  // Rz(pi) maps b onto a exactly.
  EXPECT_LE(quat_distance(got.a_from_b, Quatd::from_wxyz(0, 0, 0, 1)), 1e-15);
}

TEST(AlignVectors, DegenerateInputSaysWhatAndWhere) {
  const double inf = std::numeric_limits<double>::infinity(),
               nan = std::numeric_limits<double>::quiet_NaN();
  const Vec3d x{{1, 0, 0}}, y{{0, 1, 0}}, z{{0, 0, 1}};
  {
    const auto r = align_vectors<double>(nullptr, nullptr, nullptr, 0);
    EXPECT_EQ(r.status.error, SeriesError::too_few);
  }
  {
    const Vec3d a[] = {x, y, {{0, nan, 0}}}, b[] = {x, y, z};
    const auto r = align_vectors(a, b, nullptr, 3);
    EXPECT_EQ(r.status.error, SeriesError::non_finite_value);
    EXPECT_EQ(r.status.index, 2u);
  }
  {
    const Vec3d a[] = {x, y, z}, b[] = {x, {{0, 0, 0}}, z};
    const auto r = align_vectors(a, b, nullptr, 3);
    EXPECT_EQ(r.status.error, SeriesError::zero_vector);
    EXPECT_EQ(r.status.index, 1u);
  }
  {
    const Vec3d a[] = {x, y, z}, b[] = {x, y, z};
    const double w[] = {1, 1, -0.5};
    const auto r = align_vectors(a, b, w, 3);
    EXPECT_EQ(r.status.error, SeriesError::negative_weight);
    EXPECT_EQ(r.status.index, 2u);
    const double w2[] = {inf, 1, inf};
    EXPECT_EQ(align_vectors(a, b, w2, 3).status.error, SeriesError::negative_weight);
    const double w0[] = {0, 0, 0};
    EXPECT_EQ(align_vectors(a, b, w0, 3).status.error, SeriesError::zero_weights);
  }
  {  // collinear pairs (parallel and antiparallel, different lengths): rotation about x unknown
    const Vec3d a[] = {x, -2.0 * x, 3.0 * x}, b[] = {y, -y, 0.5 * y};
    const auto r = align_vectors(a, b, nullptr, 3);
    EXPECT_EQ(r.status.error, SeriesError::degenerate);
    EXPECT_LE(r.status.measured, 1e-12);
  }
  {  // a single pair, and a primary with secondary pairs all parallel to it
    const auto r = align_vectors(&x, &y, nullptr, 1);
    EXPECT_EQ(r.status.error, SeriesError::degenerate);
    const Vec3d a[] = {x, 2.0 * x}, b[] = {y, 3.0 * y};
    const double w[] = {inf, 1};
    EXPECT_EQ(align_vectors(a, b, w, 2).status.error, SeriesError::degenerate);
  }
  {  // two non-parallel pairs are enough
    const Vec3d a[] = {x, y}, b[] = {y, z};
    EXPECT_TRUE(align_vectors(a, b, nullptr, 2).status);
  }
}

}  // namespace
}  // namespace gimbal

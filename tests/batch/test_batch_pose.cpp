// The pose batch functions (gimbal/batch/pose.hpp) against the scalar reference
// (core/pose.hpp) element by element: random poses and points, sizes that leave chunks and
// tails, unaligned pointers, in-place use, threads, one pose broadcast, NaN counting, float.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "gimbal/batch/pose.hpp"
#include "gimbal/convert/pose_matrix4.hpp"
#include "gimbal_test/support.hpp"

namespace gimbal {
namespace {

template <class T>
std::vector<T> random_pose_array(std::mt19937_64& rng, std::size_t n) {
  std::normal_distribution<double> g;
  std::vector<T> out(16 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const Pose<T> p(test::random_rotation<T>(rng),
                    Vec3<T>{{T(10 * g(rng)), T(g(rng)), T(1e3 * g(rng))}});
    const auto m = to_matrix4(p, MatrixLayout::row_major);
    std::copy(m.begin(), m.end(), out.begin() + static_cast<std::ptrdiff_t>(16 * i));
  }
  return out;
}

template <class T>
std::vector<T> random_points(std::mt19937_64& rng, std::size_t n) {
  std::normal_distribution<double> g;
  std::vector<T> out(3 * n);
  for (auto& v : out) v = T(g(rng));
  return out;
}

template <class T>
void expect_same3(const T* got, const Vec3<T>& ref) {
  for (int k = 0; k < 3; ++k) EXPECT_EQ(got[k], ref[k]);  // the same arithmetic: bit for bit
}

template <class T>
void run_apply_cases() {
  std::mt19937_64 rng(test::test_seed());
  // 200001: many vectors, an odd tail.
  for (std::size_t n : {0u, 1u, 7u, 63u, 64u, 65u, 1000u, 40000u, 140001u}) {
    const std::vector<T> poses = random_pose_array<T>(rng, n + 1);
    const std::vector<T> pts = random_points<T>(rng, n + 1);
    // Unaligned views: start one element in.
    const T* P = poses.data() + 16;
    const T* x = pts.data() + 3;
    std::vector<T> out(3 * n + 1);
    for (bool direction : {false, true})
      for (unsigned threads : {1u, 3u}) {
        batch::BatchOptions o;
        o.threads = threads;
        EXPECT_EQ(batch::apply_pose(poses.data(), x, n, out.data() + 1, direction, o), 0u);
        const Pose<T> one = from_matrix4(poses.data(), MatrixLayout::row_major);
        for (std::size_t i = 0; i < n; ++i) {
          const Vec3<T> xi{{x[3 * i], x[3 * i + 1], x[3 * i + 2]}};
          expect_same3(out.data() + 1 + 3 * i,
                       direction ? one.apply_direction(xi) : one.apply_point(xi));
        }
        EXPECT_EQ(batch::apply_poses(P, x, n, out.data() + 1, direction, o), 0u);
        for (std::size_t i = 0; i < n; ++i) {
          const Pose<T> pi = from_matrix4(P + 16 * i, MatrixLayout::row_major);
          const Vec3<T> xi{{x[3 * i], x[3 * i + 1], x[3 * i + 2]}};
          expect_same3(out.data() + 1 + 3 * i,
                       direction ? pi.apply_direction(xi) : pi.apply_point(xi));
        }
      }
    // In place.
    std::vector<T> inplace(pts.begin() + 3, pts.end());
    EXPECT_EQ(batch::apply_pose(poses.data(), inplace.data(), n, inplace.data()), 0u);
    const Pose<T> one = from_matrix4(poses.data(), MatrixLayout::row_major);
    for (std::size_t i = 0; i < n; ++i)
      expect_same3(inplace.data() + 3 * i,
                   one.apply_point(Vec3<T>{{x[3 * i], x[3 * i + 1], x[3 * i + 2]}}));
  }
}

/// Every target this CPU runs (the SIMD kernel of each, and "scalar"), then the automatic one.
template <class T>
void on_every_target() {
  for (const std::string& target : batch::available_targets()) {
    SCOPED_TRACE(target);
    ASSERT_TRUE(batch::force_target(target));
    run_apply_cases<T>();
  }
  ASSERT_TRUE(batch::force_target(""));
}

TEST(BatchPose, ApplyMatchesScalarDouble) { on_every_target<double>(); }
TEST(BatchPose, ApplyMatchesScalarFloat) { on_every_target<float>(); }

TEST(BatchPose, ComposeInverseFromMatricesMatchScalar) {
  std::mt19937_64 rng(test::test_seed() + 1);
  const std::size_t n = 777;
  const std::vector<double> a = random_pose_array<double>(rng, n);
  const std::vector<double> b = random_pose_array<double>(rng, n);
  std::vector<double> out(16 * n);
  auto pose = [](const std::vector<double>& v, std::size_t i) {
    return from_matrix4(v.data() + 16 * i, MatrixLayout::row_major);
  };
  const auto expect_pose = [&](std::size_t i, const Posed& ref) {
    const auto m = to_matrix4(ref, MatrixLayout::row_major);
    for (std::size_t k = 0; k < 16; ++k) EXPECT_NEAR(out[16 * i + k], m[k], 0.0) << i << " " << k;
  };
  EXPECT_EQ(batch::compose_poses(a.data(), n, b.data(), n, n, out.data()), 0u);
  for (std::size_t i = 0; i < n; ++i) expect_pose(i, pose(a, i) * pose(b, i));
  EXPECT_EQ(batch::compose_poses(a.data(), 1, b.data(), n, n, out.data()), 0u);
  for (std::size_t i = 0; i < n; ++i) expect_pose(i, pose(a, 0) * pose(b, i));
  EXPECT_EQ(batch::inverse_poses(a.data(), n, out.data()), 0u);
  for (std::size_t i = 0; i < n; ++i) expect_pose(i, pose(a, i).inverse());
  std::vector<double> t(3 * n), R(9 * n);
  for (std::size_t i = 0; i < n; ++i) {
    pose(a, i).rotation().to_row_major(R.data() + 9 * i);
    for (int k = 0; k < 3; ++k) t[3 * i + k] = pose(a, i).translation()[k];
  }
  EXPECT_EQ(batch::poses_from_matrices(t.data(), R.data(), n, out.data()), 0u);
  EXPECT_EQ(out, a);
}

TEST(BatchPose, NonFiniteElementsAreCounted) {
  std::mt19937_64 rng(test::test_seed() + 2);
  const std::size_t n = 100;
  std::vector<double> pts = random_points<double>(rng, n);
  const std::vector<double> poses = random_pose_array<double>(rng, n);
  pts[3 * 10 + 1] = std::numeric_limits<double>::quiet_NaN();
  pts[3 * 50] = std::numeric_limits<double>::infinity();
  std::vector<double> out(3 * n);
  EXPECT_EQ(batch::apply_pose(poses.data(), pts.data(), n, out.data()), 2u);
  EXPECT_TRUE(std::isnan(out[30]) || std::isnan(out[31]));
  EXPECT_TRUE(std::isfinite(out[33]));
  std::vector<double> bad = poses;
  bad[16 * 3 + 5] = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> o16(16 * n);
  EXPECT_EQ(batch::inverse_poses(bad.data(), n, o16.data()), 1u);
}

}  // namespace
}  // namespace gimbal

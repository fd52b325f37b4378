// The pose batch functions (gimbal/batch/pose.hpp) against the scalar reference
// (core/pose.hpp) element by element: random poses and points, sizes that leave chunks and
// tails, unaligned pointers, in-place use, threads, one pose broadcast, NaN counting, float.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#include "gimbal/batch/batch.hpp"
#include "gimbal/batch/pose.hpp"
#include "gimbal/convert/axis_angle.hpp"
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

/// The streaming path of apply_pose (beyond 2^17 points, non-temporal stores after a one-lane
/// prologue that aligns the output) counts exactly: NaN and Inf points in the prologue, the
/// rounds and the tail; finite outputs whose sum overflows (1e308 + 1e308) are not counted.
TEST(BatchPose, StreamingApplyCountsExactly) {
  for (const std::string& target : batch::available_targets()) {
    SCOPED_TRACE(target);
    ASSERT_TRUE(batch::force_target(target));
    std::mt19937_64 rng(test::test_seed() + 3);
    const std::size_t n = (std::size_t{1} << 17) + 37;
    std::vector<double> pts = random_points<double>(rng, n);
    const double identity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    std::vector<double> out(3 * n + 1);
    double* o = out.data() + 1;  // 8 bytes off a vector: the prologue runs
    for (std::size_t i : {std::size_t{0}, std::size_t{5}, n / 2})
      for (int k = 0; k < 3; ++k) pts[3 * i + static_cast<std::size_t>(k)] = 1e308;
    EXPECT_EQ(batch::apply_pose(identity, pts.data(), n, o), 0u);  // sums overflow, outputs not
    EXPECT_EQ(o[0], 1e308);
    pts[1] = std::numeric_limits<double>::quiet_NaN();            // point 0: in the prologue
    pts[3 * 1000 + 2] = std::numeric_limits<double>::infinity();  // a round
    pts[3 * (n - 2)] = -std::numeric_limits<double>::infinity();  // the tail
    EXPECT_EQ(batch::apply_pose(identity, pts.data(), n, o), 3u);
    EXPECT_EQ(batch::apply_pose(identity, pts.data(), n, o, true), 3u);
    for (std::size_t i = 0; i < n; ++i) {
      const double* x = pts.data() + 3 * i;
      if (std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2])) {
        for (int k = 0; k < 3; ++k) ASSERT_EQ(o[3 * i + static_cast<std::size_t>(k)], x[k]) << i;
      } else {  // 0 * NaN and 0 * Inf are NaN: no output of the point is finite
        for (int k = 0; k < 3; ++k)
          EXPECT_FALSE(std::isfinite(o[3 * i + static_cast<std::size_t>(k)])) << i;
      }
    }
  }
  ASSERT_TRUE(batch::force_target(""));
}

// ---- n poses: apply_poses, inverse_poses, compose_poses, with and without the fused check --

/// A pose array with the hard cases in it: exactly 180 deg about x, y and a skew axis,
/// 180 deg - 1e-9, rotations of 1e-9 and 1e-12 with translations of 1e6, the identity, a pure
/// translation; the rest random.
template <class T>
std::vector<T> hard_pose_array(std::mt19937_64& rng, std::size_t n) {
  std::vector<T> out = random_pose_array<T>(rng, n);
  const double pi = kPi<double>;
  const auto put = [&](std::size_t i, const Vec3d& axis, double angle, const Vec3d& t) {
    if (i >= n) return;
    const Mat3d R = to_matrix(AxisAngled{(1 / norm(axis)) * axis, angle});
    Mat3<T> Rt;
    for (int k = 0; k < 9; ++k)
      Rt.m[static_cast<std::size_t>(k)] = T(R.m[static_cast<std::size_t>(k)]);
    const auto m =
        to_matrix4(Pose<T>(Rt, Vec3<T>{{T(t[0]), T(t[1]), T(t[2])}}), MatrixLayout::row_major);
    std::copy(m.begin(), m.end(), out.begin() + static_cast<std::ptrdiff_t>(16 * i));
  };
  put(0, Vec3d{{1, 0, 0}}, pi, Vec3d{{1, 2, 3}});
  put(1, Vec3d{{0, 1, 0}}, pi, Vec3d{{-1e6, 0, 1e6}});
  put(2, Vec3d{{1, 2, 3}}, pi, Vec3d{{0, 0, 0}});
  put(3, Vec3d{{1, -1, 0.5}}, pi - 1e-9, Vec3d{{5, 6, 7}});
  put(4, Vec3d{{0, 0, 1}}, 1e-9, Vec3d{{1e6, -1e6, 1e6}});
  put(5, Vec3d{{3, 1, 2}}, 1e-12, Vec3d{{1e6, 1e6, -1e6}});
  put(6, Vec3d{{0, 0, 1}}, 0, Vec3d{{0, 0, 0}});
  put(7, Vec3d{{0, 0, 1}}, 0, Vec3d{{1e6, 2, -3}});
  return out;
}

template <class T>
Pose<T> pose_at(const T* p, std::size_t i) {
  return from_matrix4(p + 16 * i, MatrixLayout::row_major);
}

/// out[16 i ..] is `ref` as a 4x4 matrix, bit for bit (the same arithmetic).
template <class T>
void expect_pose_bits(const T* out, const Pose<T>& ref, std::size_t i) {
  const auto m = to_matrix4(ref, MatrixLayout::row_major);
  for (std::size_t k = 0; k < 16; ++k)
    ASSERT_EQ(out[16 * i + k], m[k]) << "element " << i << " entry " << k;
}

template <class T>
void run_many_pose_cases() {
  std::mt19937_64 rng(test::test_seed() + 10);
  const T tol = static_cast<T>(std::is_same_v<T, float> ? 1e-5 : 1e-9);
  for (std::size_t n : {0u, 1u, 5u, 15u, 16u, 17u, 63u, 64u, 65u, 1000u, 40001u}) {
    SCOPED_TRACE(n);
    const std::vector<T> a = hard_pose_array<T>(rng, n + 1);
    const std::vector<T> b = random_pose_array<T>(rng, n + 1);
    const std::vector<T> pts = random_points<T>(rng, n + 1);
    const T* A = a.data() + 16;  // one element in: not aligned to a vector
    const T* x = pts.data() + 3;
    std::vector<T> out(16 * n + 1), ref_threads(16 * n + 1);
    for (const bool checked : {false, true})
      for (const unsigned threads : {1u, 3u}) {
        batch::BatchOptions o;
        o.threads = threads;
        if (checked) o.rotation_tolerance = static_cast<double>(tol);
        for (const bool direction : {false, true}) {
          ASSERT_EQ(batch::apply_poses(A, x, n, out.data() + 1, direction, o), 0u);
          for (std::size_t i = 0; i < n; ++i) {
            const Vec3<T> xi{{x[3 * i], x[3 * i + 1], x[3 * i + 2]}};
            expect_same3(out.data() + 1 + 3 * i, direction ? pose_at(A, i).apply_direction(xi)
                                                           : pose_at(A, i).apply_point(xi));
          }
        }
        ASSERT_EQ(batch::inverse_poses(A, n, out.data() + 1, o), 0u);
        for (std::size_t i = 0; i < n; ++i)
          expect_pose_bits(out.data() + 1, pose_at(A, i).inverse(), i);
        ASSERT_EQ(batch::compose_poses(A, n, b.data(), n, n, out.data() + 1, o), 0u);
        for (std::size_t i = 0; i < n; ++i)
          expect_pose_bits(out.data() + 1, pose_at(A, i) * pose_at(b.data(), i), i);
        if (threads == 1) ref_threads = out;
        if (threads == 3) {
          EXPECT_EQ(out, ref_threads);  // the thread count changes nothing
        }
        // One pose broadcast on either side.
        ASSERT_EQ(batch::compose_poses(b.data(), 1, A, n, n, out.data() + 1, o), 0u);
        for (std::size_t i = 0; i < n; ++i)
          expect_pose_bits(out.data() + 1, pose_at(b.data(), 0) * pose_at(A, i), i);
        ASSERT_EQ(batch::compose_poses(A, n, b.data(), 1, n, out.data() + 1, o), 0u);
        for (std::size_t i = 0; i < n; ++i)
          expect_pose_bits(out.data() + 1, pose_at(A, i) * pose_at(b.data(), 0), i);
      }
    // In place: poses -> poses, points -> points.
    std::vector<T> inv(a.begin() + 16, a.end());
    ASSERT_EQ(batch::inverse_poses(inv.data(), n, inv.data()), 0u);
    for (std::size_t i = 0; i < n; ++i) expect_pose_bits(inv.data(), pose_at(A, i).inverse(), i);
    std::vector<T> comp(a.begin() + 16, a.end());
    ASSERT_EQ(batch::compose_poses(comp.data(), n, b.data(), n, n, comp.data()), 0u);
    for (std::size_t i = 0; i < n; ++i)
      expect_pose_bits(comp.data(), pose_at(A, i) * pose_at(b.data(), i), i);
    std::vector<T> moved(pts.begin() + 3, pts.end());
    ASSERT_EQ(batch::apply_poses(A, moved.data(), n, moved.data()), 0u);
    for (std::size_t i = 0; i < n; ++i)
      expect_same3(moved.data() + 3 * i,
                   pose_at(A, i).apply_point(Vec3<T>{{x[3 * i], x[3 * i + 1], x[3 * i + 2]}}));
  }
}

/// The hard cases against closed forms, not only against the scalar core: a half turn about x
/// inverts to itself with t' = -R^T t; 1e6 translations under 1e-9 rotations keep their digits.
TEST(BatchPose, HardCasesAgainstClosedForms) {
  std::mt19937_64 rng(test::test_seed() + 11);
  const std::vector<double> a = hard_pose_array<double>(rng, 64);
  std::vector<double> inv(16 * 64);
  ASSERT_EQ(batch::inverse_poses(a.data(), 64, inv.data()), 0u);
  // Rx(pi) = diag(1, -1, -1) up to the rounding of cos(pi) and sin(pi) ~ 1.2e-16; t = (1,2,3):
  // the inverse is diag(1, -1, -1) with t' = -(1, -2, -3) = (-1, 2, 3).
  const double half_x[16] = {1, 0, 0, -1, 0, -1, 0, 2, 0, 0, -1, 3, 0, 0, 0, 1};
  for (int k = 0; k < 16; ++k)  // 1.2e-16 times |t| <= 3.7 in the translation, plus its rounding
    EXPECT_NEAR(inv[static_cast<std::size_t>(k)], half_x[k], 1.5e-15) << k;
  // A pose composed with its inverse is the identity, to rounding relative to |t| = 1.7e6.
  std::vector<double> id(16 * 64);
  ASSERT_EQ(batch::compose_poses(a.data(), 64, inv.data(), 64, 64, id.data()), 0u);
  for (std::size_t i = 0; i < 8; ++i)
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(id[16 * i + 4 * r + c], r == c ? 1.0 : 0.0, 4e-16) << i;
      EXPECT_NEAR(id[16 * i + 4 * r + 3], 0.0, 4e-16 * 2e6) << i;
    }
  // Rz(1e-9) with t = (1e6, -1e6, 1e6) applied to the origin is t exactly; to e_x it is
  // t + (cos 1e-9, sin 1e-9, 0) = t + (1, 1e-9, 0) to rounding of 1e6.
  const double pts[6] = {0, 0, 0, 1, 0, 0};
  double o[6];
  const double* p4 = a.data() + 16 * 4;
  std::vector<double> P(32);
  std::copy(p4, p4 + 16, P.begin());
  std::copy(p4, p4 + 16, P.begin() + 16);
  ASSERT_EQ(batch::apply_poses(P.data(), pts, 2, o), 0u);
  EXPECT_EQ(o[0], 1e6);
  EXPECT_EQ(o[1], -1e6);
  EXPECT_EQ(o[2], 1e6);
  EXPECT_NEAR(o[3], 1e6 + 1, 1.2e-10);
  EXPECT_NEAR(o[4], -1e6 + 1e-9, 1.2e-10);
}

template <class T>
void run_checked_rejections() {
  std::mt19937_64 rng(test::test_seed() + 12);
  const std::size_t n = 100;  // bad poses in the SIMD blocks and in the scalar tail
  std::vector<T> poses = random_pose_array<T>(rng, n);
  const std::vector<T> pts = random_points<T>(rng, n);
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const T inf = std::numeric_limits<T>::infinity();
  // 3: bottom row m43 = 0.5; 17: a reflection block; 40: a NaN rotation entry; 41: an
  // infinite translation; 42: a NaN bottom row entry; 50: not orthogonal (2e-3 off); 99 (in
  // the tail): a reflection; 98: off by less than the tolerance (accepted).
  poses[16 * 3 + 14] = T(0.5);
  for (int k = 8; k < 11; ++k) poses[16 * 17 + static_cast<std::size_t>(k)] *= T(-1);
  poses[16 * 40 + 5] = nan;
  poses[16 * 41 + 7] = inf;
  poses[16 * 42 + 15] = nan;
  poses[16 * 50 + 0] += T(2e-3);
  for (int k = 0; k < 3; ++k) poses[16 * 99 + static_cast<std::size_t>(k)] *= T(-1);
  poses[16 * 98 + 13] = T(1e-7);
  const std::vector<std::size_t> bad = {3, 17, 40, 41, 42, 50, 99};
  const auto is_bad = [&](std::size_t i) {
    return std::find(bad.begin(), bad.end(), i) != bad.end();
  };
  batch::BatchOptions o;
  o.rotation_tolerance = 1e-4;
  std::vector<T> out3(3 * n), out16(16 * n);
  EXPECT_EQ(batch::apply_poses(poses.data(), pts.data(), n, out3.data(), false, o), bad.size());
  for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(std::isnan(out3[3 * i]), is_bad(i)) << i;
  EXPECT_EQ(batch::inverse_poses(poses.data(), n, out16.data(), o), bad.size());
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_EQ(std::isnan(out16[16 * i]), is_bad(i)) << i;
    EXPECT_EQ(out16[16 * i + 15], T(1)) << i;  // the bottom row is written either way
  }
  const std::vector<T> good = random_pose_array<T>(rng, n);
  EXPECT_EQ(batch::compose_poses(good.data(), n, poses.data(), n, n, out16.data(), o), bad.size());
  for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(std::isnan(out16[16 * i + 3]), is_bad(i)) << i;
  EXPECT_EQ(batch::compose_poses(poses.data(), n, good.data(), 1, n, out16.data(), o), bad.size());
  // A broadcast pose that fails spoils every element; unchecked, only the NaN and Inf count.
  EXPECT_EQ(batch::compose_poses(poses.data() + 16 * 17, 1, good.data(), n, n, out16.data(), o), n);
  EXPECT_EQ(batch::apply_pose(poses.data() + 16 * 3, pts.data(), n, out3.data(), false, o), n);
  EXPECT_EQ(batch::inverse_poses(poses.data(), n, out16.data()), 2u);  // 40 (NaN), 41 (Inf)
  // Without the check the bottom row is not read (42 is finite out).
  EXPECT_EQ(batch::apply_poses(poses.data(), pts.data(), n, out3.data()), 2u);
}

template <class T>
void on_every_target_many() {
  for (const std::string& target : batch::available_targets()) {
    SCOPED_TRACE(target);
    ASSERT_TRUE(batch::force_target(target));
    run_many_pose_cases<T>();
    run_checked_rejections<T>();
  }
  ASSERT_TRUE(batch::force_target(""));
}

TEST(BatchPose, ManyPosesMatchScalarDouble) { on_every_target_many<double>(); }
TEST(BatchPose, ManyPosesMatchScalarFloat) { on_every_target_many<float>(); }

/// poses_from_quaternions against Pose(to_matrix(q), t) bit for bit: both component orders, a
/// null translation (zero), unaligned views, threads; with unit_tolerance a non-unit quaternion
/// gives NaN outputs, counted.
template <class T>
void run_from_quaternion_cases() {
  std::mt19937_64 rng(test::test_seed() + 7);
  for (std::size_t n : {0u, 1u, 3u, 4u, 5u, 64u, 1001u, 40003u}) {
    std::vector<T> q(4 * n + 4), t = random_points<T>(rng, n + 1);
    for (std::size_t i = 0; i < n + 1; ++i) {
      const Quaternion<T> qi = test::random_quaternion<T>(rng);
      const auto c = i % 3 == 0 ? qi.to_xyzw() : qi.to_wxyz();  // any unit 4 numbers
      for (int k = 0; k < 4; ++k)
        q[4 * i + static_cast<std::size_t>(k)] = c[static_cast<std::size_t>(k)];
    }
    const T* qv = q.data() + 4;  // unaligned views: one element in
    const T* tv = t.data() + 3;
    std::vector<T> out(16 * n + 1);
    for (QuaternionOrder order : {QuaternionOrder::xyzw, QuaternionOrder::wxyz})
      for (bool with_t : {true, false})
        for (unsigned threads : {1u, 3u}) {
          batch::BatchOptions o;
          o.threads = threads;
          ASSERT_EQ(
              batch::poses_from_quaternions(with_t ? tv : nullptr, qv, n, order, out.data() + 1, o),
              0u);
          for (std::size_t i = 0; i < n; ++i) {
            const Quaternion<T> qi = Quaternion<T>::from(order, qv + 4 * i);
            const Vec3<T> ti = with_t ? Vec3<T>{{tv[3 * i], tv[3 * i + 1], tv[3 * i + 2]}}
                                      : Vec3<T>{{T(0), T(0), T(0)}};
            const auto ref = to_matrix4(Pose<T>(to_matrix(qi), ti), MatrixLayout::row_major);
            for (std::size_t k = 0; k < 16; ++k)
              ASSERT_EQ(out[1 + 16 * i + k], ref[k]) << n << " " << i << " " << k;
          }
        }
    if (n >= 64) {  // refused: a long quaternion (one in a SIMD block, one in the tail), a NaN
      std::vector<T> bad(qv, qv + 4 * n);
      for (int k = 0; k < 4; ++k) {
        bad[4 * 9 + static_cast<std::size_t>(k)] *= T(1.01);
        bad[4 * (n - 1) + static_cast<std::size_t>(k)] *= T(0.99);
      }
      bad[4 * 20 + 1] = std::numeric_limits<T>::quiet_NaN();
      batch::BatchOptions o;
      o.unit_tolerance = 1e-4;
      EXPECT_EQ(
          batch::poses_from_quaternions(tv, bad.data(), n, QuaternionOrder::wxyz, out.data(), o),
          3u);
      for (std::size_t i = 0; i < n; ++i) {
        const bool refused = i == 9 || i == 20 || i == n - 1;
        EXPECT_EQ(std::isnan(out[16 * i]), refused) << i;
        EXPECT_EQ(std::isnan(out[16 * i + 3]), refused) << i;
        EXPECT_EQ(out[16 * i + 15], T(1)) << i;
      }
      // Unchecked: only the NaN counts.
      EXPECT_EQ(batch::poses_from_quaternions(tv, bad.data(), n, QuaternionOrder::wxyz, out.data()),
                1u);
    }
  }
}

TEST(BatchPose, PosesFromQuaternionsMatchScalar) {
  for (const std::string& target : batch::available_targets()) {
    SCOPED_TRACE(target);
    ASSERT_TRUE(batch::force_target(target));
    run_from_quaternion_cases<double>();
    run_from_quaternion_cases<float>();
  }
  ASSERT_TRUE(batch::force_target(""));
}

/// mean_poses: the rotation against mean_quaternions of the poses' quaternions (Markley's
/// eigenvector, the other route to the chordal L2 mean) and, for rotations spread
/// symmetrically about a centre (pairs C exp(+d), C exp(-d)), against the centre itself; the
/// translation against a long double weighted average; threads give the same bits; refused
/// poses and weights as mean_quaternions.
template <class T>
void run_mean_pose_cases() {
  std::mt19937_64 rng(test::test_seed() + 8);
  std::uniform_real_distribution<double> uw(0, 2);
  std::normal_distribution<double> g(0, 0.3);
  for (std::size_t n : {1u, 2u, 6u, 64u, 1025u, 5003u}) {
    const Quaternion<T> centre = test::random_quaternion<T>(rng);
    std::vector<T> poses(16 * n), q(4 * n), w(n);
    for (std::size_t i = 0; i < n; ++i) {
      const Quaternion<T> d =
          to_quaternion(RotationVector<T>(Vec3<T>{{T(g(rng)), T(g(rng)), T(g(rng))}}));
      const Quaternion<T> qi = (centre * d).normalized();
      qi.store(QuaternionOrder::xyzw, q.data() + 4 * i);
      const Vec3<T> ti{{T(1e3 * g(rng)), T(g(rng)), T(-5 + g(rng))}};
      const auto m = to_matrix4(Pose<T>(to_matrix(qi), ti), MatrixLayout::row_major);
      std::copy(m.begin(), m.end(), poses.begin() + static_cast<std::ptrdiff_t>(16 * i));
      w[i] = T(uw(rng));
    }
    const double tol = sizeof(T) == 8 ? 1e-13 : 3e-6;
    for (bool weighted : {false, true}) {
      const T* wp = weighted ? w.data() : nullptr;
      T got[16];
      ASSERT_EQ(batch::mean_poses(poses.data(), n, wp, got), 0u) << n;
      // The rotation: the same as the quaternion route (mean_quaternions on the quaternions
      // the poses were made from).
      T qm[4];
      ASSERT_EQ(batch::mean_quaternions(q.data(), n, QuaternionOrder::xyzw, wp, qm), 0u);
      const Mat3<T> Rq = to_matrix(Quaternion<T>::from(QuaternionOrder::xyzw, qm));
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
          EXPECT_NEAR(static_cast<double>(got[4 * r + c]), static_cast<double>(Rq(r, c)), tol)
              << n << " " << r << c;
      // The translation: sum w t / sum w in long double.
      long double st[3] = {0, 0, 0}, sw = 0;
      for (std::size_t i = 0; i < n; ++i) {
        const long double wi = weighted ? w[i] : 1;
        sw += wi;
        for (int k = 0; k < 3; ++k)
          st[k] += wi * poses[16 * i + 4 * static_cast<std::size_t>(k) + 3];
      }
      for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(static_cast<double>(got[4 * k + 3]), static_cast<double>(st[k] / sw),
                    (sizeof(T) == 8 ? 1e-15 : 1e-6) *
                        (1 + std::fabs(static_cast<double>(st[k] / sw))) * 1e3);
      EXPECT_EQ(got[12], T(0));
      EXPECT_EQ(got[15], T(1));
      batch::BatchOptions o;
      o.threads = 3;
      T got3[16];
      ASSERT_EQ(batch::mean_poses(poses.data(), n, wp, got3, o), 0u);
      EXPECT_EQ(std::memcmp(got, got3, sizeof got), 0);
    }
    if (n >= 64) {
      // Symmetric pairs about the centre: the mean is the centre.
      std::vector<T> sym(16 * n);
      for (std::size_t i = 0; i + 1 < n; i += 2) {
        const Vec3<T> v{{T(g(rng)), T(g(rng)), T(g(rng))}};
        const Vec3<T> mv{{-v[0], -v[1], -v[2]}};
        const Quaternion<T> a = (centre * to_quaternion(RotationVector<T>(v))).normalized();
        const Quaternion<T> b = (centre * to_quaternion(RotationVector<T>(mv))).normalized();
        const auto ma =
            to_matrix4(Pose<T>(to_matrix(a), Vec3<T>{{T(1), T(2), T(3)}}), MatrixLayout::row_major);
        const auto mb =
            to_matrix4(Pose<T>(to_matrix(b), Vec3<T>{{T(1), T(2), T(3)}}), MatrixLayout::row_major);
        std::copy(ma.begin(), ma.end(), sym.begin() + static_cast<std::ptrdiff_t>(16 * i));
        std::copy(mb.begin(), mb.end(), sym.begin() + static_cast<std::ptrdiff_t>(16 * i + 16));
      }
      const std::size_t even = n - n % 2;
      T got[16];
      ASSERT_EQ(batch::mean_poses(sym.data(), even, nullptr, got), 0u);
      const Mat3<T> C = to_matrix(centre);
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
          EXPECT_NEAR(static_cast<double>(got[4 * r + c]), static_cast<double>(C(r, c)),
                      sizeof(T) == 8 ? 1e-14 : 2e-6);
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(static_cast<double>(got[4 * k + 3]), k + 1.0, tol);
      // Refused: a NaN (SIMD block), a reflection under rotation_tolerance (tail), weights.
      std::vector<T> bad = poses;
      bad[16 * 5 + 6] = std::numeric_limits<T>::quiet_NaN();
      EXPECT_EQ(batch::mean_poses(bad.data(), n, nullptr, got), 1u);
      EXPECT_TRUE(std::isnan(got[0]));
      EXPECT_TRUE(std::isnan(got[3]));
      for (int k = 0; k < 3; ++k) bad[16 * (n - 1) + static_cast<std::size_t>(k)] *= T(-1);
      batch::BatchOptions o;
      o.rotation_tolerance = 1e-4;
      EXPECT_EQ(batch::mean_poses(bad.data(), n, nullptr, got, o), 2u);
      EXPECT_EQ(batch::mean_poses(bad.data(), n, nullptr, got), 1u);  // unchecked: the NaN
      std::vector<T> bw = w;
      bw[3] = T(-1);
      bw[n - 1] = std::numeric_limits<T>::infinity();
      EXPECT_EQ(batch::mean_poses(poses.data(), n, bw.data(), got), 2u);
      std::vector<T> zero(n, T(0));
      EXPECT_EQ(batch::mean_poses(poses.data(), n, zero.data(), got), 0u);
      EXPECT_TRUE(std::isnan(got[5]));  // weights sum to 0
    }
  }
  T got[16];
  EXPECT_EQ(batch::mean_poses(static_cast<const T*>(nullptr), 0, nullptr, got), 0u);
  EXPECT_TRUE(std::isnan(got[0]));
}

TEST(BatchPose, MeanPosesChordalRotationAndAverageTranslation) {
  for (const std::string& target : batch::available_targets()) {
    SCOPED_TRACE(target);
    ASSERT_TRUE(batch::force_target(target));
    run_mean_pose_cases<double>();
    run_mean_pose_cases<float>();
  }
  ASSERT_TRUE(batch::force_target(""));
}

}  // namespace
}  // namespace gimbal

// Poses (core/pose.hpp) and their conversions (convert/pose_*.hpp, ops/pose_screw.hpp,
// ops/pose_interpolation.hpp): against Eigen's Isometry3d and Matrix4 storage (an independent
// implementation), closed forms (a screw about a known line, pure translations, 180 degrees),
// and round trips pose -> representation -> pose within 1e-15 (1 + |t|).
#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "gimbal/convert/matrix_to_euler.hpp"
#include "gimbal/convert/pose_dual_quaternion.hpp"
#include "gimbal/convert/pose_matrix4.hpp"
#include "gimbal/convert/pose_rotation.hpp"
#include "gimbal/ops/pose_interpolation.hpp"
#include "gimbal/ops/pose_screw.hpp"
#include "gimbal/ops/pose_series.hpp"
#include "gimbal/ops/se3.hpp"
#include "gimbal_test/support.hpp"

namespace gimbal {
namespace {

Eigen::Isometry3d to_eigen(const Posed& p) {
  Eigen::Isometry3d e = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) e.linear()(i, j) = p.rotation()(i, j);
    e.translation()(i) = p.translation()[i];
  }
  return e;
}

double translation_error(const Posed& a, const Posed& b) {
  return norm(a.translation() - b.translation());
}

/// Poses in every regime: rotations by 0, 1e-12, 1e-8, generic, 180 - 1e-9 and 180 degrees,
/// translations 0, 1 and 1e6 (with the 1e-9 rotation too).
std::vector<Posed> regime_poses(std::mt19937_64& rng) {
  std::normal_distribution<double> n;
  std::vector<Posed> out;
  const std::vector<double> angles = {0.0,        1e-12, 1e-9, 1e-8, 0.7, 2.0, kPi<double> - 1e-9,
                                      kPi<double>};
  for (double a : angles)
    for (double scale : {0.0, 1.0, 1e6}) {
      const double z = n(rng), y = n(rng), x = n(rng);
      const double s = 1 / std::sqrt(x * x + y * y + z * z);
      // Made in long double and rounded entry by entry, as test::random_rotation.
      const Mat3d R = test::cast_matrix<double>(to_matrix(
          AxisAngle<test::LD>{Vec3<test::LD>{{x * s, y * s, z * s}}, static_cast<test::LD>(a)}));
      out.emplace_back(R, Vec3d{{scale * n(rng), scale * n(rng), scale * n(rng)}});
    }
  for (int k = 0; k < 50; ++k)
    out.emplace_back(test::random_rotation<double>(rng), Vec3d{{n(rng), n(rng), n(rng)}});
  return out;
}

TEST(Pose, ComposeInverseApplyMatchEigenIsometry) {
  std::mt19937_64 rng(test::test_seed());
  std::normal_distribution<double> n;
  for (int k = 0; k < 500; ++k) {
    const Posed world_from_body(test::random_rotation<double>(rng),
                                Vec3d{{n(rng), n(rng), 1e3 * n(rng)}});
    const Posed body_from_cam(test::random_rotation<double>(rng), Vec3d{{n(rng), n(rng), n(rng)}});
    const Eigen::Isometry3d a = to_eigen(world_from_body), b = to_eigen(body_from_cam);
    const Posed world_from_cam = world_from_body * body_from_cam;
    const Eigen::Isometry3d ab = a * b;
    const Vec3d x{{n(rng), n(rng), n(rng)}};
    const Eigen::Vector3d xe(x[0], x[1], x[2]);
    const Vec3d p = world_from_cam.apply_point(x);
    const Vec3d d = world_from_cam.apply_direction(x);
    const Eigen::Vector3d pe = ab * xe, de = ab.linear() * xe;
    const Posed inv = world_from_body.inverse();
    const Eigen::Isometry3d inve = a.inverse();
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(p[i], pe(i), 1e-12);
      EXPECT_NEAR(d[i], de(i), 1e-14);
      EXPECT_NEAR(inv.translation()[i], inve.translation()(i), 1e-12);
      for (int j = 0; j < 3; ++j) {
        EXPECT_NEAR(world_from_cam.rotation()(i, j), ab.linear()(i, j), 1e-15);
        EXPECT_NEAR(inv.rotation()(i, j), inve.linear()(i, j), 0.0);
      }
    }
    // T^-1 T = I, and a direction ignores the translation.
    EXPECT_TRUE(approx_equal(inv * world_from_body, Posed::identity(), 2e-15, 1e-12));
    EXPECT_LE(norm(world_from_body.apply_direction(x) - world_from_body.rotation() * x), 0.0);
  }
}

TEST(PoseMatrix4, LayoutsMatchEigenStorage) {
  std::mt19937_64 rng(test::test_seed() + 1);
  std::normal_distribution<double> n;
  const Posed p(test::random_rotation<double>(rng), Vec3d{{n(rng), n(rng), n(rng)}});
  const Eigen::Matrix4d col = to_eigen(p).matrix();  // Eigen stores column-major
  const Eigen::Matrix<double, 4, 4, Eigen::RowMajor> row = col;
  const std::array<double, 16> c = to_matrix4(p, MatrixLayout::column_major);
  const std::array<double, 16> r = to_matrix4(p, MatrixLayout::row_major);
  for (int k = 0; k < 16; ++k) {
    EXPECT_EQ(c[static_cast<std::size_t>(k)], col.data()[k]) << k;
    EXPECT_EQ(r[static_cast<std::size_t>(k)], row.data()[k]) << k;
  }
  EXPECT_EQ(from_matrix4(c.data(), MatrixLayout::column_major), p);
  EXPECT_EQ(from_matrix4(r.data(), MatrixLayout::row_major), p);
  EXPECT_TRUE(check_matrix4(r.data(), MatrixLayout::row_major));
  // The same numbers read in the other layout put the translation in the bottom row.
  const auto wrong = check_matrix4(r.data(), MatrixLayout::column_major);
  EXPECT_EQ(wrong.defect, Matrix4Defect::bottom_row);
  EXPECT_EQ(wrong.entry_row, 3);
}

TEST(PoseMatrix4, CheckNamesTheEntryAndTheDefect) {
  std::array<double, 16> m = to_matrix4(Posed::identity(), MatrixLayout::row_major);
  m[14] = 0.2;  // row 3, column 2
  auto c = check_matrix4(m.data(), MatrixLayout::row_major);
  EXPECT_EQ(c.defect, Matrix4Defect::bottom_row);
  EXPECT_EQ(c.entry_row, 3);
  EXPECT_EQ(c.entry_col, 2);
  EXPECT_DOUBLE_EQ(c.bottom_row_error, 0.2);
  m[14] = 4e-6;  // within the input tolerance 1e-5
  EXPECT_TRUE(check_matrix4(m.data(), MatrixLayout::row_major));
  m[14] = 0;
  m[15] = 2;  // a scaled homogeneous matrix is refused, not divided through
  EXPECT_EQ(check_matrix4(m.data(), MatrixLayout::row_major).entry_col, 3);
  m[15] = 1;
  m[10] = -1;  // a reflection block
  c = check_matrix4(m.data(), MatrixLayout::row_major);
  EXPECT_EQ(c.defect, Matrix4Defect::rotation);
  EXPECT_EQ(c.rotation.defect, RotationDefect::reflection);
  m[10] = 1;
  m[7] = std::numeric_limits<double>::quiet_NaN();  // row 1, column 3
  c = check_matrix4(m.data(), MatrixLayout::row_major);
  EXPECT_EQ(c.defect, Matrix4Defect::non_finite);
  EXPECT_EQ(c.entry_row, 1);
  EXPECT_EQ(c.entry_col, 3);
}

TEST(PoseRoundTrips, EveryRepresentationToRounding) {
  std::mt19937_64 rng(test::test_seed() + 2);
  for (const Posed& p : regime_poses(rng)) {
    const double tn = norm(p.translation());
    const double tol_t = 1e-15 * (1 + tn);
    auto expect_same = [&](const Posed& q, const char* what, double rot_tol) {
      EXPECT_LE(frobenius_distance(q.rotation(), p.rotation()), rot_tol)
          << what << " angle " << rotation_angle(p.rotation());
      EXPECT_LE(translation_error(q, p), tol_t) << what << " |t| " << tn;
    };
    const std::array<double, 16> m4 = to_matrix4(p, MatrixLayout::row_major);
    expect_same(from_matrix4(m4.data(), MatrixLayout::row_major), "matrix4", 0.0);
    expect_same(make_pose(to_quaternion(p.rotation()), p.translation()), "quaternion", 1e-15);
    // Through a rotation vector the rotation passes atan2 one way and sin / cos the other
    // (1 ulp each, conditioned by |r| up to pi): 1.2e-15 measured at 164 degrees with clang's
    // code, so 1.5e-15 for the rotation-vector and twist forms, 1e-15 for the others.
    const double kTranscendentalRoundTrip = 1.5e-15;
    expect_same(make_pose(to_rotation_vector(p.rotation()), p.translation()), "rotvec",
                kTranscendentalRoundTrip);
    expect_same(make_pose(to_axis_angle(p.rotation()), p.translation()), "axis-angle", 1e-15);
    for (const Convention& c : all_conventions())
      expect_same(make_pose(to_euler(p.rotation(), c).angles, p.translation()), "euler", 1e-15);
    const DualQuatd dq = to_dual_quaternion(p);
    expect_same(to_pose(dq), "dual quaternion", 1e-15);
    EXPECT_LE(std::abs(dual_orthogonality_error(dq)), 1e-16 * (1 + tn));
    expect_same(se3_exp(se3_log(p)), "twist", kTranscendentalRoundTrip);
    expect_same(to_pose(to_screw(p)), "screw", 1e-15);
  }
}

TEST(DualQuaternion, ClosedFormsAndComposition) {
  // A pure translation: (1, 0) + eps (0, t/2).
  const DualQuatd d = to_dual_quaternion(Posed::from_translation(Vec3d{{2.0, -4.0, 6.0}}));
  const std::array<double, 8> a = d.to(QuaternionOrder::wxyz);
  const std::array<double, 8> expect = {1, 0, 0, 0, 0, 1, -2, 3};
  for (std::size_t k = 0; k < 8; ++k) EXPECT_EQ(a[k], expect[k]);
  // xyzw layout: real xyzw then dual xyzw (SciPy's as_dual_quat).
  const std::array<double, 8> b = d.to(QuaternionOrder::xyzw);
  const std::array<double, 8> expect_xyzw = {0, 0, 0, 1, 1, -2, 3, 0};
  for (std::size_t k = 0; k < 8; ++k) EXPECT_EQ(b[k], expect_xyzw[k]);
  // The dual-quaternion product is the pose product (up to the sign of both parts).
  std::mt19937_64 rng(test::test_seed() + 3);
  std::normal_distribution<double> n;
  for (int k = 0; k < 200; ++k) {
    const Posed p(test::random_rotation<double>(rng), Vec3d{{n(rng), n(rng), n(rng)}});
    const Posed q(test::random_rotation<double>(rng), Vec3d{{n(rng), n(rng), n(rng)}});
    EXPECT_TRUE(
        approx_equal(to_pose(to_dual_quaternion(p) * to_dual_quaternion(q)), p * q, 4e-15, 1e-14));
  }
  // A scaled dual quaternion is the same pose.
  DualQuatd s = to_dual_quaternion(Posed(Mat3d::identity(), Vec3d{{1, 2, 3}}));
  s.real = Quaternion<double>::from_wxyz(3, 0, 0, 0);
  s.dual = Quaternion<double>::from_wxyz(0, 3 * 0.5, 3 * 1.0, 3 * 1.5);
  EXPECT_LE(translation_error(to_pose(s), Posed::from_translation(Vec3d{{1, 2, 3}})), 1e-15);
}

TEST(Screw, KnownAxisPitchAndAngle) {
  // 90 degrees about the z-parallel line through (1, 0, 0), sliding 0.5 per radian:
  // x -> Rz x + (p - Rz p) + pitch angle z.
  const double angle = kPi<double> / 2, pitch = 0.5;
  const Mat3d Rz = Mat3d::from_rows(0, -1, 0, 1, 0, 0, 0, 0, 1);
  const Vec3d point{{1, 0, 0}};
  const Posed p(Rz, point - Rz * point + Vec3d{{0, 0, pitch * angle}});
  const ScrewParameters<double> s = to_screw(p);
  EXPECT_NEAR(s.angle, angle, 1e-15);
  EXPECT_NEAR(s.pitch, pitch, 1e-15);
  EXPECT_LE(norm(s.direction - Vec3d{{0, 0, 1}}), 1e-15);
  EXPECT_LE(norm(s.point - point), 1e-15);
  // A pure translation: pitch +inf, angle its length; the identity: angle 0.
  const ScrewParameters<double> t = to_screw(Posed::from_translation(Vec3d{{0, 3, 4}}));
  EXPECT_TRUE(t.is_pure_translation());
  EXPECT_EQ(t.angle, 5.0);
  EXPECT_LE(norm(t.direction - Vec3d{{0, 0.6, 0.8}}), 2.3e-16);
  EXPECT_EQ(to_screw(Posed::identity()).angle, 0.0);
  EXPECT_LE(translation_error(to_pose(t), Posed::from_translation(Vec3d{{0, 3, 4}})), 1e-15);
}

TEST(PoseInterpolation, EndsExactAndScrewMidpoint) {
  std::mt19937_64 rng(test::test_seed() + 4);
  for (const Posed& a : regime_poses(rng)) {
    const Posed b(test::random_rotation<double>(rng), Vec3d{{1.0, -2.0, 0.5}});
    EXPECT_EQ(sclerp(a, b, 0.0), a);
    EXPECT_EQ(sclerp(a, b, 1.0), b);
    EXPECT_EQ(interpolate_decoupled(a, b, 0.0), a);
    EXPECT_EQ(interpolate_decoupled(a, b, 1.0), b);
    // The midpoint, applied twice as a relative motion, reaches b: (a^-1 m)^2 = a^-1 b.
    const Posed m = sclerp(a, b, 0.5);
    const Posed half = a.inverse() * m;
    EXPECT_TRUE(approx_equal(a * half * half, b, 1e-14, 1e-14 * (1 + norm(a.translation()))));
  }
  // Closed form: the screw above at half the angle is its ScLERP midpoint.
  const Mat3d Rz = Mat3d::from_rows(0, -1, 0, 1, 0, 0, 0, 0, 1);
  const Vec3d point{{1, 0, 0}};
  const Posed end(Rz, point - Rz * point + Vec3d{{0, 0, 0.5 * kPi<double> / 2}});
  const ScrewParameters<double> s{point, Vec3d{{0, 0, 1}}, 0.5, kPi<double> / 4};
  EXPECT_TRUE(approx_equal(sclerp(Posed::identity(), end, 0.5), to_pose(s), 1e-15, 1e-15));
  // Decoupled: the origin on the straight line; at 180 degrees the rotation halves to 90.
  const Posed flip(Mat3d::from_rows(1, 0, 0, 0, -1, 0, 0, 0, -1), Vec3d{{2, 0, 0}});
  const Posed mid = interpolate_decoupled(Posed::identity(), flip, 0.5);
  EXPECT_LE(norm(mid.translation() - Vec3d{{1, 0, 0}}), 0.0);
  EXPECT_NEAR(rotation_angle(mid.rotation()), kPi<double> / 2, 1e-15);
  const Posed smid = sclerp(Posed::identity(), flip, 0.5);
  EXPECT_NEAR(rotation_angle(smid.rotation()), kPi<double> / 2, 1e-15);
}

TEST(PoseSeries, SamplesExactAndBracketingPairBetween) {
  std::mt19937_64 rng(test::test_seed() + 5);
  std::normal_distribution<double> n;
  std::vector<Posed> poses;
  const std::vector<double> times = {0.0, 0.5, 1.0, 2.5};
  for (std::size_t i = 0; i < times.size(); ++i)
    poses.emplace_back(test::random_rotation<double>(rng), Vec3d{{n(rng), n(rng), n(rng)}});
  for (std::size_t i = 0; i < times.size(); ++i)
    EXPECT_EQ(interpolate_pose_series(times.data(), poses.data(), times.size(), times[i],
                                      PoseInterpolation::sclerp),
              poses[i]);
  // t = 1.75 lies halfway between samples 2 and 3.
  const Posed mid = interpolate_pose_series(times.data(), poses.data(), times.size(), 1.75,
                                            PoseInterpolation::decoupled);
  EXPECT_EQ(mid, interpolate_decoupled(poses[2], poses[3], 0.5));
  EXPECT_EQ(interpolate_pose_series(times.data(), poses.data(), 1, 7.0, PoseInterpolation::sclerp),
            poses[0]);
}

TEST(Pose, FloatInstantiation) {
  const Posef a(Mat3f::from_rows(0, -1, 0, 1, 0, 0, 0, 0, 1), Vec3f{{1, 2, 3}});
  const Posef b = a * a.inverse();
  EXPECT_TRUE(approx_equal(b, Posef::identity(), 1e-6f, 1e-6f));
  const std::array<float, 16> m = to_matrix4(a, MatrixLayout::row_major);
  EXPECT_TRUE(check_matrix4(m.data(), MatrixLayout::row_major));
  EXPECT_TRUE(approx_equal(to_pose(to_dual_quaternion(a)), a, 1e-6f, 1e-6f));
}

}  // namespace
}  // namespace gimbal

// The tutorial's errata E1-E7 (docs/seed-errata.md; docs/references.md [1]): each test shows the
// seed's form is wrong and the corrected form, and gimbal, are right. Matrices are built in
// long double from the seed's own closed forms (written out in test_euler_forward.cpp) or from
// elementary rotations, never from the code under test.
#include <cmath>

#include "gimbal/convert/elementary.hpp"
#include "gimbal/convert/matrix_to_euler.hpp"
#include "gimbal_test/euler.hpp"

using namespace gimbal;
using namespace gimbal::test;

namespace {

const LD kHalfPiL = 1.570796326794896619231321691639751442L;
const LD kPiL = 3.141592653589793238462643383279502884L;

/// The seed's ZYX = Rz(psi) Ry(theta) Rx(phi), exact (long double), rounded to double.
Mat3d zyx(LD psi, LD theta, LD phi) { return cast_matrix<double>(Rz(psi) * Ry(theta) * Rx(phi)); }
/// The seed's XYZ = Rx(phi) Ry(theta) Rz(psi).
Mat3d xyz(LD phi, LD theta, LD psi) { return cast_matrix<double>(Rx(phi) * Ry(theta) * Rz(psi)); }
double err_zyx(const Mat3d& R, double psi, double theta, double phi) {
  return frobenius_ld(Rz<LD>(psi) * Ry<LD>(theta) * Rx<LD>(phi), R);
}
double err_xyz(const Mat3d& R, double phi, double theta, double psi) {
  return frobenius_ld(Rx<LD>(phi) * Ry<LD>(theta) * Rz<LD>(psi), R);
}
double max_entry(const Mat3<LD>& a, const Mat3<LD>& b) {
  LD m = 0;
  for (std::size_t k = 0; k < 9; ++k) m = std::max(m, std::abs(a.m[k] - b.m[k]));
  return static_cast<double>(m);
}
// Seed entries r_ij are 1-based: r(R, 1, 3) = R(0, 2).
double r(const Mat3d& R, int i, int j) { return R(i - 1, j - 1); }

}  // namespace

// E1: the ZYX step list calls the rotation about X "yaw" and about Z "roll". Roll is about x
// (phi), yaw about z (psi): rpy's first angle is about x, ypr's first is about z.
TEST(SeedErrata, E1_RollIsAboutXYawIsAboutZ) {
  const double a = 0.3;
  const Mat3d roll_only = to_matrix(EulerAnglesd{Convention::rpy(), a, 0, 0});
  const Mat3d yaw_only = to_matrix(EulerAnglesd{Convention::parse("ypr").value(), a, 0, 0});
  EXPECT_LE(frobenius_ld(roll_only, Rx(a)), 1e-16);  // roll turns about x ...
  EXPECT_LE(frobenius_ld(yaw_only, Rz(a)), 1e-16);   // ... yaw about z
  // The seed's labels would make "yaw" a rotation about x: a different matrix.
  EXPECT_GT(frobenius_ld(yaw_only, Rx(a)), 0.4);
  // And the seed's matrix itself uses phi for x: Rz(psi) Ry(theta) Rx(phi) with only phi
  // non-zero is Rx(phi), the roll.
  EXPECT_LE(frobenius_ld(zyx(0, 0, a), Rx(a)), 1e-16);
}

// E2: the seed's ZYX small-angle forms swap phi and psi. Written out by hand here (independent
// of gimbal's toolkit code, include/gimbal/ops/small_angle.hpp):
//   first order  [[1, -psi, theta], [psi, 1, -phi], [-theta, phi, 1]]  (the seed has phi <-> psi)
//   second order [[1, phi theta - psi, theta + phi psi], [psi, 1 + phi theta psi, theta psi - phi],
//                 [-theta, phi, 1]].
TEST(SeedErrata, E2_ZyxSmallAngleFormsSwapPhiAndPsi) {
  const LD phi = 1.0e-3L, theta = -2.0e-3L, psi = 1.5e-3L;  // roll, pitch, yaw
  const LD a2 = 4.0e-6L;                                    // (largest angle)^2
  const Mat3<LD> exact = Rz(psi) * Ry(theta) * Rx(phi);
  const auto first = Mat3<LD>::from_rows(1, -psi, theta, psi, 1, -phi, -theta, phi, 1);
  const auto seed_first = Mat3<LD>::from_rows(1, -phi, theta, phi, 1, -psi, -theta, psi, 1);
  const auto second = Mat3<LD>::from_rows(1, phi * theta - psi, theta + phi * psi, psi,
                                          1 + phi * theta * psi, theta * psi - phi, -theta, phi, 1);
  const auto seed_second =
      Mat3<LD>::from_rows(1, theta * psi - phi, theta + phi * psi, phi, phi * theta * psi + 1,
                          phi * theta - psi, -theta, psi, 1);
  // The correct forms are off by second-order terms only (1 - cos a ~ a^2/2, dropped products).
  EXPECT_LE(max_entry(first, exact), 2 * a2);
  EXPECT_LE(max_entry(second, exact), 2 * a2);
  // The seed's are off at first order, by |psi - phi| = 5e-4.
  EXPECT_GE(max_entry(seed_first, exact), 0.9 * static_cast<double>(psi - phi));
  EXPECT_GE(max_entry(seed_second, exact), 0.9 * static_cast<double>(psi - phi));
  // The correct first-order ZYX matrix is the XYZ one (roll about x, yaw about z), as it must
  // be: at first order rotations commute.
  EXPECT_LE(max_entry(first, Rx(phi) * Ry(theta) * Rz(psi)), 2 * a2);
  // gimbal's exact matrix at these angles agrees with the correct forms the same way.
  const Mat3d g = to_matrix(EulerAnglesd{Convention::rpy(), static_cast<double>(phi),
                                         static_cast<double>(theta), static_cast<double>(psi)});
  EXPECT_LE(max_entry(cast_matrix<LD>(g), first), 2 * a2);
}

// E3: the second branch, theta in (pi/2, 3pi/2), cannot come from theta = asin(...): asin
// never leaves [-pi/2, pi/2]. Correct: theta = pi - asin(...).
TEST(SeedErrata, E3_SecondBranchNeedsPiMinusAsin) {
  const LD psi = 0.4L, theta = 2.0L, phi = -0.7L;  // theta in (pi/2, 3pi/2)
  const Mat3d R = zyx(psi, theta, phi);
  // ZYX, seed's second branch: psi = atan2(-r21, -r11), theta = asin(-r31), phi = atan2(-r32,
  // -r33).
  const double psi2 = std::atan2(-r(R, 2, 1), -r(R, 1, 1)),
               phi2 = std::atan2(-r(R, 3, 2), -r(R, 3, 3));
  const double seed_theta = std::asin(-r(R, 3, 1));
  const double fixed_theta = kPi<double> - std::asin(-r(R, 3, 1));
  EXPECT_GT(err_zyx(R, psi2, seed_theta, phi2), 1.0);  // the seed's branch is a wrong rotation
  EXPECT_LE(err_zyx(R, psi2, fixed_theta, phi2), 2e-15);
  EXPECT_NEAR(fixed_theta, 2.0, 1e-15);
  // gimbal's alternate solution is that branch: (psi, 2.0, phi) itself.
  const auto s = to_euler(R, Convention::zyx_intrinsic());
  EXPECT_LE(
      max_angle_distance(s.alternate, EulerAnglesd{Convention::zyx_intrinsic(), 0.4, 2.0, -0.7}),
      4e-15);
  EXPECT_LE(roundtrip_error(R, s.alternate), tol<double>::roundtrip);
  // XYZ, seed's second branch with E5's fix: phi = atan2(r23, -r33), theta = pi - asin(r13),
  // psi = atan2(r12, -r11).
  const Mat3d X = xyz(0.4L, 2.0L, -0.7L);
  const double xphi = std::atan2(r(X, 2, 3), -r(X, 3, 3)),
               xpsi = std::atan2(r(X, 1, 2), -r(X, 1, 1));
  EXPECT_GT(err_xyz(X, xphi, std::asin(r(X, 1, 3)), xpsi), 1.0);
  EXPECT_LE(err_xyz(X, xphi, kPi<double> - std::asin(r(X, 1, 3)), xpsi), 2e-15);
}

// E4: the seed's ZYX gimbal-lock recipe, psi = atan2(r23 + r12, r13 - r22),
// phi = psi - atan2(r23 - r12, r13 + r22): its psi is psi + phi + pi (atan2(0, 0) exactly at
// +pi/2), and it gives a wrong rotation as theta -> -pi/2. Correct: at +pi/2 only
// psi - phi = atan2(r23 - r12, r13 + r22) is defined; at -pi/2 only
// psi + phi = atan2(-(r23 + r12), -(r13 - r22)).
TEST(SeedErrata, E4_ZyxLockRecipeFailsAtMinusHalfPi) {
  const LD psi = 0.5L, phi = -0.3L;
  double worst_seed = 0;
  for (LD off : {0.0L, 1e-12L, 1e-8L, 1e-5L}) {
    const Mat3d R = zyx(psi, -kHalfPiL + off, phi);
    const double spsi = std::atan2(r(R, 2, 3) + r(R, 1, 2), r(R, 1, 3) - r(R, 2, 2));
    const double sphi = spsi - std::atan2(r(R, 2, 3) - r(R, 1, 2), r(R, 1, 3) + r(R, 2, 2));
    const double stheta = std::asin(-r(R, 3, 1));
    worst_seed = std::max(worst_seed, err_zyx(R, spsi, stheta, sphi));
    const auto s = to_euler(R, Convention::zyx_intrinsic());
    EXPECT_LE(roundtrip_error(R, s.angles), tol<double>::roundtrip) << static_cast<double>(off);
  }
  std::printf("[measured] E4: seed's lock recipe near theta = -pi/2: Frobenius error %.3f\n",
              worst_seed);
  EXPECT_GT(worst_seed, 0.5);

  // Exactly at the poles: gimbal reports the combination the corrected formulas give.
  {
    const Mat3d R = zyx(psi, kHalfPiL, phi);
    const auto s = to_euler(R, Convention::zyx_intrinsic());
    ASSERT_TRUE(s.gimbal_lock);
    EXPECT_EQ(s.determined, LockCombination::difference);
    EXPECT_LE(angle_distance(s.determined_angle,
                             std::atan2(r(R, 2, 3) - r(R, 1, 2), r(R, 1, 3) + r(R, 2, 2))),
              1e-15);
    EXPECT_LE(angle_distance(s.determined_angle, static_cast<double>(psi - phi)), 1e-15);
  }
  {
    const Mat3d R = zyx(psi, -kHalfPiL, phi);
    // The seed's psi is psi + phi + pi here (r23 + r12 = (sin theta - 1) sin(psi + phi), and
    // sin theta - 1 = -2), neither psi nor the determined psi + phi.
    const double seed_psi = std::atan2(r(R, 2, 3) + r(R, 1, 2), r(R, 1, 3) - r(R, 2, 2));
    EXPECT_LE(angle_distance(seed_psi, static_cast<double>(psi + phi + kPiL)), 1e-15);
    const auto s = to_euler(R, Convention::zyx_intrinsic());
    ASSERT_TRUE(s.gimbal_lock);
    EXPECT_EQ(s.determined, LockCombination::sum);
    EXPECT_LE(angle_distance(s.determined_angle,
                             std::atan2(-(r(R, 2, 3) + r(R, 1, 2)), -(r(R, 1, 3) - r(R, 2, 2)))),
              1e-15);
    EXPECT_LE(angle_distance(s.determined_angle, static_cast<double>(psi + phi)), 1e-15);
    EXPECT_LE(roundtrip_error(R, s.angles), tol<double>::roundtrip);
  }
}

// E5: the seed's XYZ inverse has theta = asin(r33); in Rx Ry Rz, r13 = sin(theta).
TEST(SeedErrata, E5_XyzThetaIsAsinR13NotR33) {
  const LD phi = 0.3L, theta = 0.6L, psi = -1.1L;
  const Mat3d R = xyz(phi, theta, psi);
  EXPECT_GT(std::abs(std::asin(r(R, 3, 3)) - 0.6), 0.1);  // the seed's theta
  EXPECT_NEAR(std::asin(r(R, 1, 3)), 0.6, 1e-15);         // the corrected one
  // With the seed's theta the seed's first-branch formulas give a wrong rotation.
  const double sphi = std::atan2(-r(R, 2, 3), r(R, 3, 3)),
               spsi = std::atan2(-r(R, 1, 2), r(R, 1, 1));
  EXPECT_GT(err_xyz(R, sphi, std::asin(r(R, 3, 3)), spsi), 0.1);
  EXPECT_LE(err_xyz(R, sphi, std::asin(r(R, 1, 3)), spsi), 2e-15);
  const auto s = to_euler(R, Convention::xyz_intrinsic());
  EXPECT_NEAR(s.angles.second, 0.6, 4e-16);
  EXPECT_LE(max_angle_distance(s.angles, EulerAnglesd{Convention::xyz_intrinsic(), 0.3, 0.6, -1.1}),
            4e-15);
}

// E6: the seed has no XYZ gimbal-lock case. At theta = +-pi/2, r11, r12, r23, r33 vanish and
// only phi + psi (at +pi/2: atan2(r21, r22)) or phi - psi (at -pi/2: atan2(-r21, r22)) is defined.
TEST(SeedErrata, E6_XyzLockDeterminesOnlyPhiPlusOrMinusPsi) {
  const LD phi = 0.7L, psi = -0.2L;
  for (int sign : {1, -1}) {
    const Mat3d R = xyz(phi, sign * kHalfPiL, psi);
    for (auto [i, j] : {std::pair{1, 1}, {1, 2}, {2, 3}, {3, 3}})
      EXPECT_LE(std::abs(r(R, i, j)), 1e-16) << i << j;
    // Only the combination matters: moving phi and psi along it leaves the matrix.
    const Mat3d moved = xyz(phi + 0.9L, sign * kHalfPiL, psi - sign * 0.9L);
    EXPECT_LE(frobenius_ld(moved, R), 4e-16);
    const auto s = to_euler(R, Convention::xyz_intrinsic());
    ASSERT_TRUE(s.gimbal_lock);
    const double expected =
        sign > 0 ? std::atan2(r(R, 2, 1), r(R, 2, 2)) : std::atan2(-r(R, 2, 1), r(R, 2, 2));
    EXPECT_EQ(s.determined, sign > 0 ? LockCombination::sum : LockCombination::difference);
    EXPECT_LE(angle_distance(s.determined_angle, expected), 1e-15);
    EXPECT_LE(
        angle_distance(s.determined_angle, static_cast<double>(sign > 0 ? phi + psi : phi - psi)),
        1e-15);
    EXPECT_EQ(s.angles.third, 0.0);  // the default split
    EXPECT_LE(roundtrip_error(R, s.angles), tol<double>::roundtrip);
  }
}

// E7: theta = asin(entry) near +-1 loses half the digits; atan2(entry, hypot of its neighbours)
// does not. Measured at 1e-9 rad (and more) from the pole of ZYX.
TEST(SeedErrata, E7_AsinNearTheSingularityLosesHalfTheDigits) {
  double asin_err_1e9 = 0, gimbal_worst = 0;
  for (int k = 3; k <= 12; ++k) {
    const LD d = std::pow(10.0L, static_cast<LD>(-k));
    const LD theta = kHalfPiL - d;
    const Mat3d R = zyx(0.3L, theta, -0.4L);
    const double a = std::asin(-r(R, 3, 1));
    const double g = to_euler(R, Convention::zyx_intrinsic()).angles.second;
    const double ea = static_cast<double>(std::abs(static_cast<LD>(a) - theta));
    const double eg = static_cast<double>(std::abs(static_cast<LD>(g) - theta));
    std::printf("[measured] E7: pi/2 - 1e-%d: asin error %.2e rad, gimbal %.2e rad\n", k, ea, eg);
    if (k == 9) asin_err_1e9 = ea;
    gimbal_worst = std::max(gimbal_worst, eg);
    EXPECT_LE(eg, 2.3e-16) << k;  // within one rounding of pi/2's neighbourhood (ulp = 2.2e-16)
  }
  EXPECT_GT(asin_err_1e9, 1e-10);  // half the digits gone: ~sqrt(eps) relative
  EXPECT_LE(gimbal_worst, 2.3e-16);
}

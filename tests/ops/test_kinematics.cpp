// Euler-rate kinematics and the rotation Jacobian, against central finite differences of the
// rotation matrix, for all 24 conventions, float and double; the singular inverse.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "gimbal/ops/kinematics.hpp"
#include "gimbal/ops/skew.hpp"
#include "gimbal_test/support.hpp"

namespace gimbal {
namespace {

using test::LD;

// Central differences in long double with h = 1e-6: truncation h^2/6 |R'''| with
// |R'''|_F <= sqrt(3) (sum |rate|)^3 <= sqrt(3) 27 for rates in [-1, 1]: 7.8e-12; rounding
// eps_ld |R|_F / h = 1.1e-19 * 1.8 / 1e-6 = 2e-13. So the reference is good to 1e-11.
constexpr LD kH = 1e-6L;
constexpr double kFdAccuracy = 1e-11;

template <class T>
EulerAngles<LD> widen(const EulerAngles<T>& e) {
  return {e.convention, LD(e.first), LD(e.second), LD(e.third)};
}

/// dR/dt along the angle rates `rate`, by central differences of the exact matrix.
Mat3<LD> fd_dR(const EulerAngles<LD>& e, const LD rate[3]) {
  const EulerAngles<LD> p{e.convention, e.first + kH * rate[0], e.second + kH * rate[1],
                          e.third + kH * rate[2]};
  const EulerAngles<LD> m{e.convention, e.first - kH * rate[0], e.second - kH * rate[1],
                          e.third - kH * rate[2]};
  return (LD(1) / (2 * kH)) * (to_matrix(p) - to_matrix(m));
}

template <class T>
double max_abs_diff(const Vec3<T>& a, const Vec3<LD>& b) {
  double d = 0;
  for (int i = 0; i < 3; ++i) d = std::fmax(d, static_cast<double>(std::abs(LD(a[i]) - b[i])));
  return d;
}

template <class T>
class Kinematics : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(Kinematics, Scalars);

// Accuracy of W computed in T against the long-double reference: a few products of rounded
// sin/cos, entries within ~8 eps (plus the reference's own 1e-11).
template <class T>
double w_tolerance() {
  return 8.0 * static_cast<double>(std::numeric_limits<T>::epsilon()) + 2 * kFdAccuracy;
}

template <class T, class Rng>
EulerAngles<T> random_angles(const Convention& c, Rng& rng) {
  std::uniform_real_distribution<double> u(-3.1, 3.1);
  return {c, T(u(rng)), T(u(rng)), T(u(rng))};
}

TYPED_TEST(Kinematics, RateMatrixMatchesFiniteDifferencesInBothFrames) {
  using T = TypeParam;
  std::mt19937_64 rng(test::test_seed());
  std::uniform_real_distribution<double> ur(-1.0, 1.0);
  for (const Convention& c : all_conventions())
    for (int trial = 0; trial < 30; ++trial) {
      const EulerAngles<T> e = random_angles<T>(c, rng);
      const EulerAngles<LD> el = widen(e);
      const LD rate[3] = {LD(ur(rng)), LD(ur(rng)), LD(ur(rng))};
      const Mat3<LD> R = to_matrix(el), dR = fd_dR(el, rate);
      // omega_body^ = R^T dR/dt, omega_fixed^ = dR/dt R^T (skew to 1e-11; vee averages).
      const Vec3<LD> w_body = vee(R.transpose() * dR), w_fixed = vee(dR * R.transpose());
      const Vec3<LD> rates{{rate[0], rate[1], rate[2]}};
      const Mat3<T> Wb = euler_rates_to_angular_velocity(e, VelocityFrame::body);
      const Mat3<T> Wf = euler_rates_to_angular_velocity(e, VelocityFrame::fixed);
      const Vec3<LD> got_b = test::cast_matrix<LD>(Wb) * rates,
                     got_f = test::cast_matrix<LD>(Wf) * rates;
      const double tol = 3 * w_tolerance<T>();  // three terms of |rate| <= 1
      EXPECT_LE(max_abs_diff(got_b, w_body), tol) << c.name() << " trial " << trial;
      EXPECT_LE(max_abs_diff(got_f, w_fixed), tol) << c.name() << " trial " << trial;
    }
}

TYPED_TEST(Kinematics, InverseInvertsAwayFromLockAndDeterminantIsCosOrSinOfMiddle) {
  using T = TypeParam;
  std::mt19937_64 rng(test::test_seed() + 1);
  for (const Convention& c : all_conventions())
    for (int trial = 0; trial < 30; ++trial) {
      const EulerAngles<T> e = random_angles<T>(c, rng);
      for (const VelocityFrame f : {VelocityFrame::body, VelocityFrame::fixed}) {
        const Mat3<T> W = euler_rates_to_angular_velocity(e, f);
        const EulerRateInverse<T> inv = angular_velocity_to_euler_rates(e, f);
        const T expected_abs_det =
            c.is_proper() ? std::abs(std::sin(e.second)) : std::abs(std::cos(e.second));
        const T eps = std::numeric_limits<T>::epsilon();
        EXPECT_NEAR(std::abs(inv.determinant), expected_abs_det, 8 * eps) << c.name();
        if (expected_abs_det < T(1e-3)) continue;  // conditioning: checked below at the pole
        EXPECT_FALSE(inv.singular);
        // W W^-1 = I within rounding times the condition number 1/|det|.
        EXPECT_LE(test::frobenius_ld(W * inv.matrix, Mat3<T>::identity()),
                  16 * eps / expected_abs_det)
            << c.name();
      }
    }
}

TYPED_TEST(Kinematics, SingularInverseIsFlaggedFiniteAndMinimumNorm) {
  using T = TypeParam;
  std::mt19937_64 rng(test::test_seed() + 2);
  std::uniform_real_distribution<double> u(-3.1, 3.1);
  for (const Convention& c : all_conventions())
    for (const LD pole : test::poles(c))
      for (const LD offset : test::pole_offsets()) {
        const EulerAngles<T> e{c, T(u(rng)), T(pole + offset), T(u(rng))};
        for (const VelocityFrame f : {VelocityFrame::body, VelocityFrame::fixed}) {
          const EulerRateInverse<T> inv = angular_velocity_to_euler_rates(e, f);
          for (T v : inv.matrix.m)
            EXPECT_TRUE(std::isfinite(v)) << c.name() << " offset " << double(offset);
          const T eps = std::numeric_limits<T>::epsilon();
          const T dist = std::abs(inv.determinant);
          EXPECT_EQ(inv.singular, dist <= eps) << c.name() << " offset " << double(offset);
          const Mat3<T> W = euler_rates_to_angular_velocity(e, f);
          if (inv.singular) {
            // Moore-Penrose conditions that hold at rank 2: W P W = W and P W P = P, and
            // P W symmetric (the minimum-norm property).
            const Mat3<T> P = inv.matrix;
            EXPECT_LE(test::frobenius_ld(W * P * W, W), 32 * eps) << c.name();
            EXPECT_LE(test::frobenius_ld(P * W * P, P), 32 * eps) << c.name();
            const Mat3<T> PW = P * W;
            EXPECT_LE(test::frobenius_ld(PW, PW.transpose()), 32 * eps) << c.name();
          } else {
            // Finite and exact: W W^-1 = I up to rounding times 1/|det|.
            EXPECT_LE(test::frobenius_ld(W * inv.matrix, Mat3<T>::identity()), 16 * eps / dist)
                << c.name();
          }
        }
      }
}

TYPED_TEST(Kinematics, ExactPoleIsSingularAndSplitsTheOuterRate) {
  using T = TypeParam;
  // ZYX at pitch pi/2 exactly as rounded in T is within eps of the pole: flagged. A yaw rate
  // of 1 about the shared axis maps back to first and third rates of equal size.
  const EulerAngles<T> e{Convention::zyx_intrinsic(), T(0.3), kHalfPi<T>, T(-0.2)};
  const auto inv = angular_velocity_to_euler_rates(e, VelocityFrame::fixed);
  ASSERT_TRUE(inv.singular);
  const Mat3<T> W = euler_rates_to_angular_velocity(e, VelocityFrame::fixed);
  const Vec3<T> omega = W * Vec3<T>{{T(1), T(0), T(0)}};  // yaw rate 1
  const Vec3<T> rates = inv.matrix * omega;
  const T eps = std::numeric_limits<T>::epsilon();
  EXPECT_NEAR(std::abs(rates[0]), T(0.5), 8 * eps);
  EXPECT_NEAR(std::abs(rates[2]), T(0.5), 8 * eps);
  EXPECT_NEAR(rates[1], T(0), 8 * eps);
  // And reproduces omega.
  const Vec3<T> back = W * rates;
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(back[i], omega[i], 8 * eps);
}

TYPED_TEST(Kinematics, JacobianMatchesFiniteDifferences) {
  using T = TypeParam;
  std::mt19937_64 rng(test::test_seed() + 3);
  for (const Convention& c : all_conventions())
    for (int trial = 0; trial < 30; ++trial) {
      const EulerAngles<T> e = random_angles<T>(c, rng);
      const auto J = rotation_jacobian(e);
      for (int i = 0; i < 3; ++i) {
        LD rate[3] = {0, 0, 0};
        rate[i] = 1;
        const Mat3<LD> ref = fd_dR(widen(e), rate);
        EXPECT_LE(test::frobenius_ld(J[static_cast<std::size_t>(i)], ref), 3 * w_tolerance<T>())
            << c.name() << " angle " << i << " trial " << trial;
      }
    }
}

TEST(Kinematics, ZyxRateMatrixMatchesTheTextbookForm) {
  // ZYX (yaw psi, pitch theta, roll phi), body rates (p, q, r) from the standard aerospace
  // kinematic equation: p = phi' - sin(theta) psi', q = cos(phi) theta' + sin(phi) cos(theta) psi',
  // r = -sin(phi) theta' + cos(phi) cos(theta) psi'. Columns in angle order (psi, theta, phi).
  const double psi = 0.4, theta = -0.7, phi = 1.1;
  const Mat3d W = euler_rates_to_angular_velocity(
      EulerAnglesd{Convention::zyx_intrinsic(), psi, theta, phi}, VelocityFrame::body);
  const Mat3d ref = Mat3d::from_rows(-std::sin(theta), 0, 1,                             //
                                     std::sin(phi) * std::cos(theta), std::cos(phi), 0,  //
                                     std::cos(phi) * std::cos(theta), -std::sin(phi), 0);
  for (int k = 0; k < 9; ++k) EXPECT_NEAR(W.m[k], ref.m[k], 4e-16) << "entry " << k;
}

}  // namespace
}  // namespace gimbal

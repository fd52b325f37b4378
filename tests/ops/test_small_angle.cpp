// Small-angle forms: the seed's ZYX forms (erratum E2) against ours, entry by entry; scaling
// of the error; first order identical for every convention; the a-priori bound; the inverse.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "gimbal/convert/matrix_to_euler.hpp"
#include "gimbal/ops/small_angle.hpp"
#include "gimbal_test/support.hpp"

namespace gimbal {
namespace {

using test::LD;

template <class T>
EulerAngles<T> angles(const Convention& c, T a, T b, T d) {
  return {c, a, b, d};
}

// The matrices as the corrected seed writes them (erratum E2), R = Rz(psi) Ry(theta) Rx(phi).
Mat3d zyx_second_order_corrected(double psi, double theta, double phi) {
  return Mat3d::from_rows(1, phi * theta - psi, theta + phi * psi,        //
                          psi, 1 + phi * theta * psi, theta * psi - phi,  //
                          -theta, phi, 1);
}
Mat3d zyx_first_order_corrected(double psi, double theta, double phi) {
  return Mat3d::from_rows(1, -psi, theta, psi, 1, -phi, -theta, phi, 1);
}
// The seed's printed forms: phi and psi swapped.
Mat3d zyx_first_order_seed(double psi, double theta, double phi) {
  return Mat3d::from_rows(1, -phi, theta, phi, 1, -psi, -theta, psi, 1);
}
Mat3d zyx_second_order_seed(double psi, double theta, double phi) {
  return zyx_second_order_corrected(phi, theta, psi);
}
// XYZ, R = Rx(phi) Ry(theta) Rz(psi): (I + phi Kx)(I + theta Ky)(I + psi Kz), multiplied out
// by hand.
Mat3d xyz_second_order_by_hand(double phi, double theta, double psi) {
  return Mat3d::from_rows(1, -psi, theta,                                  //
                          psi + phi * theta, 1 - phi * theta * psi, -phi,  //
                          -theta + phi * psi, phi + theta * psi, 1);
}

struct Triple {
  double psi, theta, phi;
};
const Triple kSamples[] = {{0.01, 0.02, 0.03},
                           {-0.03, 0.015, 0.02},
                           {0.05, -0.04, -0.01},
                           {1e-8, -2e-8, 3e-8},
                           {0.2, 0.1, -0.3}};

TEST(SmallAngleSeed, OursMatchCorrectedZyxFormsEntryByEntry) {
  for (const auto& s : kSamples) {
    const auto e = angles(Convention::zyx_intrinsic(), s.psi, s.theta, s.phi);
    const Mat3d a2 = small_angle_matrix_second_order(e),
                r2 = zyx_second_order_corrected(s.psi, s.theta, s.phi);
    const Mat3d a1 = small_angle_matrix_first_order(e),
                r1 = zyx_first_order_corrected(s.psi, s.theta, s.phi);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        EXPECT_NEAR(a2(i, j), r2(i, j), 4e-16) << "second order entry " << i << j;
        EXPECT_EQ(a1(i, j), r1(i, j)) << "first order entry " << i << j;
      }
  }
}

TEST(SmallAngleSeed, XyzSecondOrderMatchesHandExpansion) {
  for (const auto& s : kSamples) {
    const double phi = s.phi, theta = s.theta, psi = s.psi;
    const Mat3d a2 =
        small_angle_matrix_second_order(angles(Convention::xyz_intrinsic(), phi, theta, psi));
    const Mat3d r2 = xyz_second_order_by_hand(phi, theta, psi);
    for (int k = 0; k < 9; ++k) EXPECT_NEAR(a2.m[k], r2.m[k], 4e-16) << "entry " << k;
  }
}

TEST(SmallAngleSeed, ExtrinsicReversedIsTheSameSecondOrderForm) {
  // Extrinsic xyz (phi, theta, psi) is R = Rz(psi) Ry(theta) Rx(phi): the seed's ZYX.
  for (const auto& s : kSamples) {
    const Mat3d a =
        small_angle_matrix_second_order(angles(Convention::rpy(), s.phi, s.theta, s.psi));
    const Mat3d r = zyx_second_order_corrected(s.psi, s.theta, s.phi);
    for (int k = 0; k < 9; ++k) EXPECT_NEAR(a.m[k], r.m[k], 4e-16) << "entry " << k;
  }
}

TEST(SmallAngleSeed, SeedFormsAreFirstOrderWrongOursSecondOrderSmall) {
  // The seed's swapped forms miss the exact matrix by O(|phi - psi|), ours by O(angle^2):
  // halving the angles halves the seed's error but quarters ours.
  const double psi = 0.001, theta = 0.002, phi = 0.003;
  double err[2][4];  // [scale][ours1, ours2, seed1, seed2]
  for (int k = 0; k < 2; ++k) {
    const double scale = k == 0 ? 1.0 : 0.5;
    const double p = psi * scale, t = theta * scale, f = phi * scale;
    const auto e = angles(Convention::zyx_intrinsic(), p, t, f);
    const Mat3d exact = to_matrix(e);
    err[k][0] = test::frobenius_ld(zyx_first_order_corrected(p, t, f), exact);
    err[k][1] = test::frobenius_ld(zyx_second_order_corrected(p, t, f), exact);
    err[k][2] = test::frobenius_ld(zyx_first_order_seed(p, t, f), exact);
    err[k][3] = test::frobenius_ld(zyx_second_order_seed(p, t, f), exact);
    // Four off-diagonal entries are off by |phi - psi|: Frobenius 2 |phi - psi|.
    EXPECT_NEAR(err[k][2], 2.0 * std::abs(f - p), 0.05 * std::abs(f - p));
    EXPECT_NEAR(err[k][3], 2.0 * std::abs(f - p), 0.05 * std::abs(f - p));
    EXPECT_LT(err[k][0], 0.01 * err[k][2]);
    EXPECT_LT(err[k][1], 0.01 * err[k][3]);
    EXPECT_LE(err[k][0], small_angle_error_bound(e, 1));
    EXPECT_LE(err[k][1], small_angle_error_bound(e, 2));
    EXPECT_GT(err[k][2], small_angle_error_bound(e, 1));
  }
  EXPECT_NEAR(err[0][0] / err[1][0], 4.0, 0.05);
  EXPECT_NEAR(err[0][1] / err[1][1], 4.0, 0.05);
  EXPECT_NEAR(err[0][2] / err[1][2], 2.0, 0.05);
  EXPECT_NEAR(err[0][3] / err[1][3], 2.0, 0.05);
}

template <class T>
class SmallAngleTyped : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(SmallAngleTyped, Scalars);

TYPED_TEST(SmallAngleTyped, HalvingAnglesDividesBothErrorsByFour) {
  using T = TypeParam;
  // Largest angle s: the cubic term changes the ratio by O(s); rounding adds eps / s^2
  // relative. double s = 1e-3: both < 1e-2; float s = 2e-2: eps/s^2 = 3e-4, O(s) = 2e-2.
  const T s = sizeof(T) == 8 ? T(1e-3) : T(2e-2);
  const double slack = sizeof(T) == 8 ? 0.02 : 0.1;
  std::mt19937_64 rng(test::test_seed());
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const Convention& c : all_conventions())
    for (int trial = 0; trial < 20; ++trial) {
      // A unit direction: the leading error is then ~ s^2 / 2, far above rounding.
      double d[3] = {u(rng), u(rng), u(rng)};
      const double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      const T d1 = T(d[0] / n), d2 = T(d[1] / n), d3 = T(d[2] / n);
      const EulerAngles<T> big{c, s * d1, s * d2, s * d3};
      const EulerAngles<T> half{c, s / 2 * d1, s / 2 * d2, s / 2 * d3};
      for (int order : {1, 2}) {
        const double ratio = static_cast<double>(small_angle_error(big, order)) /
                             static_cast<double>(small_angle_error(half, order));
        EXPECT_NEAR(ratio, 4.0, 4.0 * slack)
            << c.name() << " order " << order << " trial " << trial;
      }
    }
}

TYPED_TEST(SmallAngleTyped, FirstOrderIsTheSameForEveryConvention) {
  using T = TypeParam;
  const T w[3] = {T(0.011), T(-0.023), T(0.037)};  // angle about x, y, z
  auto expected = [](const T* v) {                 // I + [v]x, written out
    return Mat3<T>::from_rows(1, -v[2], v[1], v[2], 1, -v[0], -v[1], v[0], 1);
  };
  const Mat3<T> tait_bryan = expected(w);
  for (const Convention& c : all_conventions()) {
    EulerAngles<T> e{c, w[index(c.axes[0])], w[index(c.axes[1])], w[index(c.axes[2])]};
    Mat3<T> want = tait_bryan;
    if (c.is_proper()) {
      // First and third share an axis: split its angle between them; the axis the
      // convention never uses gets no angle.
      e.first = w[index(c.axes[0])] / 4;
      e.third = w[index(c.axes[0])] - e.first;
      T v[3] = {w[0], w[1], w[2]};
      v[3 - index(c.axes[0]) - index(c.axes[1])] = 0;
      want = expected(v);
    }
    const Mat3<T> a1 = small_angle_matrix_first_order(e);
    for (int k = 0; k < 9; ++k)
      EXPECT_NEAR(a1.m[k], want.m[k], std::numeric_limits<T>::epsilon() * T(0.04))
          << c.name() << " entry " << k;
    // Tait-Bryan: bit-identical whatever the order of the letters.
    if (!c.is_proper()) {
      EXPECT_TRUE(a1 == tait_bryan) << c.name();
    }
    // ...while the exact matrices do depend on the order.
    if (!c.is_proper() && c.as_intrinsic() != Convention::xyz_intrinsic()) {
      const Mat3<T> xyz = to_matrix(EulerAngles<T>{Convention::xyz_intrinsic(), w[0], w[1], w[2]});
      EXPECT_GT(frobenius_distance(to_matrix(e), xyz), T(1e-4)) << c.name();
    }
  }
}

TEST(SmallAngle, SecondOrderKeepsTheExactMixedSecondDerivatives) {
  // The second-order form is multilinear in the angles, and the exact matrix's mixed partials
  // d2R/ds_i ds_j at 0 are the products K_i K_j in factor order: so the mixed central
  // differences of both must agree. Long double, h = 1e-4: O(h^2) = 1e-8 truncation.
  const LD h = 1e-4L;
  for (const Convention& c : all_conventions())
    for (int i = 0; i < 3; ++i)
      for (int j = i + 1; j < 3; ++j) {
        auto at = [&](LD si, LD sj, bool approx) {
          LD a[3] = {0, 0, 0};
          a[i] = si;
          a[j] = sj;
          const EulerAngles<LD> e{c, a[0], a[1], a[2]};
          return approx ? small_angle_matrix_second_order(e) : to_matrix(e);
        };
        const Mat3<LD> d_exact = (LD(1) / (4 * h * h)) * (at(h, h, false) - at(h, -h, false) -
                                                          at(-h, h, false) + at(-h, -h, false));
        const Mat3<LD> d_approx = (LD(1) / (4 * h * h)) * (at(h, h, true) - at(h, -h, true) -
                                                           at(-h, h, true) + at(-h, -h, true));
        EXPECT_LE(test::frobenius_ld(d_exact, d_approx), 1e-6) << c.name() << " angles " << i << j;
      }
}

TYPED_TEST(SmallAngleTyped, BoundHoldsOnRandomSmallAngles) {
  using T = TypeParam;
  std::mt19937_64 rng(test::test_seed() + 1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const double scale : {1e-6, 1e-4, 1e-2, 0.1, 0.5, 1.0})
    for (const Convention& c : all_conventions())
      for (int trial = 0; trial < 50; ++trial) {
        const EulerAngles<LD> e{c, LD(scale * u(rng)), LD(scale * u(rng)), LD(scale * u(rng))};
        const EulerAngles<T> et{c, T(e.first), T(e.second), T(e.third)};
        for (int order : {1, 2}) {
          // In long double the error is the exact-arithmetic one to 1e-18: the bound's claim.
          const LD err = small_angle_error(e, order), bound = small_angle_error_bound(e, order);
          EXPECT_LE(err, bound * (1 + 1e-12L) + 1e-17L)
              << c.name() << " order " << order << " scale " << scale;
          // ...and is tight for small angles (measured: within 1.43x for order 1, 1.004x for
          // order 2 at 1e-3; docs/toolkit.md).
          if (scale <= 1e-3 && sizeof(T) == 8) {
            EXPECT_LE(bound, (order == 1 ? 2.0L : 1.05L) * err)
                << c.name() << " order " << order << " scale " << scale;
          }
          // In T, rounding of the two matrices adds at most ~ 8 eps.
          const T slack = 8 * std::numeric_limits<T>::epsilon();
          EXPECT_LE(small_angle_error(et, order), small_angle_error_bound(et, order) + slack)
              << c.name() << " order " << order << " scale " << scale;
        }
      }
}

TEST(SmallAngle, BoundIsTightForOneAxisRotations) {
  // One angle s about one axis: the second-order error is exactly E(s), whose bound e(s) is
  // within (1 + s^2) of it.
  for (const Convention& c : all_conventions())
    for (const LD s : {1e-3L, 1e-2L, 0.1L}) {
      const EulerAngles<LD> e{c, 0, s, 0};
      const LD err = small_angle_error(e, 2), bound = small_angle_error_bound(e, 2);
      EXPECT_GE(err, bound / (1 + s * s)) << c.name();
      EXPECT_LE(err, bound) << c.name();
    }
}

TEST(SmallAngle, InvalidOrderGivesNan) {
  const EulerAnglesd e{Convention::zyx_intrinsic(), 0.01, 0.02, 0.03};
  EXPECT_TRUE(std::isnan(small_angle_error(e, 3)));
  EXPECT_TRUE(std::isnan(small_angle_error_bound(e, 0)));
}

TYPED_TEST(SmallAngleTyped, InverseUndoesFirstOrderAndApproximatesToEuler) {
  using T = TypeParam;
  std::mt19937_64 rng(test::test_seed() + 2);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const T s = T(1e-3);
  for (const Convention& c : all_conventions()) {
    if (c.is_proper()) continue;
    for (int trial = 0; trial < 20; ++trial) {
      const EulerAngles<T> e{c, s * T(u(rng)), s * T(u(rng)), s * T(u(rng))};
      const EulerAngles<T> back = small_angle_from_matrix(small_angle_matrix_first_order(e), c);
      EXPECT_EQ(back.first, e.first) << c.name();
      EXPECT_EQ(back.second, e.second) << c.name();
      EXPECT_EQ(back.third, e.third) << c.name();
      // From the exact matrix: off by O(s^2) (here 3 s^2 bounds the products dropped).
      const EulerAngles<T> approx = small_angle_from_matrix(to_matrix(e), c);
      const T tol_inv = 3 * s * s + 16 * std::numeric_limits<T>::epsilon();
      EXPECT_NEAR(approx.first, e.first, tol_inv) << c.name();
      EXPECT_NEAR(approx.second, e.second, tol_inv) << c.name();
      EXPECT_NEAR(approx.third, e.third, tol_inv) << c.name();
      EXPECT_EQ(approx.convention, c);
    }
  }
}

TEST(SmallAngle, InverseForProperEulerPutsTheSumInTheFirstAngle) {
  // ZXZ near identity: w = (wx, 0, wz) -> first = wz (= first + third), second = wx, third = 0.
  const Convention zxz = Convention::parse("ZXZ").value();
  const double a = 0.004, b = -0.002, d = 0.003;
  const EulerAnglesd e = small_angle_from_matrix(to_matrix(EulerAnglesd{zxz, a, b, d}), zxz);
  EXPECT_NEAR(e.first, a + d, 1e-5);
  EXPECT_NEAR(e.second, b, 1e-5);
  EXPECT_EQ(e.third, 0.0);
  // The rotation it describes matches to first order.
  EXPECT_LE(frobenius_distance(to_matrix(e), to_matrix(EulerAnglesd{zxz, a, b, d})), 1e-4);
}

}  // namespace
}  // namespace gimbal

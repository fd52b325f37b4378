// SO(3) and SE(3) Lie calculus (ops/so3.hpp, ops/se3.hpp) against independent references:
// the coefficient functions against MPFR's closed forms at 256 bits; exp and log against
// Eigen's matrix exponential and logarithm of the 4x4 hat in long double; every Jacobian
// against central finite differences in long double; the identities J_l = R J_r, J J^-1 = I,
// exp(Ad_T xi) = T exp(xi) T^-1 and the plus/minus round trips. Hard cases each time: angles
// 0, 1e-12, 1e-8, generic, 180 degrees - 1e-9 and exactly 180; translations of 1e6.
#include <Eigen/Dense>
#include <gtest/gtest.h>
#include <unsupported/Eigen/MatrixFunctions>

#include <cmath>
#include <random>
#include <vector>

#include <mpfr.h>

#include "gimbal/ops/pose_screw.hpp"
#include "gimbal/ops/se3.hpp"
#include "gimbal/ops/so3.hpp"
#include "gimbal_test/support.hpp"

namespace gimbal {
namespace {

using test::LD;

// ---------------------------------------------------------------- coefficient functions

/// The closed forms of f_m and of the inverse-Jacobian coefficient g at 256 bits (the
/// cancellation costs at most 5 x 40 = 200 bits at theta = 1e-12, f_5), rounded to double.
double mpfr_coefficient(int m, double theta) {
  mpfr_t t, s, c, r, x, tmp;
  mpfr_inits2(256, t, s, c, r, x, tmp, static_cast<mpfr_ptr>(nullptr));
  mpfr_set_d(t, theta, MPFR_RNDN);
  if (m == 0) {  // g = (1 - x cot x) / theta^2, x = theta / 2
    mpfr_div_ui(x, t, 2, MPFR_RNDN);
    mpfr_cot(c, x, MPFR_RNDN);
    mpfr_mul(c, c, x, MPFR_RNDN);
    mpfr_ui_sub(r, 1, c, MPFR_RNDN);
    mpfr_sqr(tmp, t, MPFR_RNDN);
    mpfr_div(r, r, tmp, MPFR_RNDN);
  } else {
    mpfr_sin_cos(s, c, t, MPFR_RNDN);
    switch (m) {
      case 2:  // (1 - cos t) / t^2
        mpfr_ui_sub(r, 1, c, MPFR_RNDN);
        break;
      case 3:  // t - sin t
        mpfr_sub(r, t, s, MPFR_RNDN);
        break;
      case 4:  // t^2/2 + cos t - 1
        mpfr_sqr(r, t, MPFR_RNDN);
        mpfr_div_ui(r, r, 2, MPFR_RNDN);
        mpfr_add(r, r, c, MPFR_RNDN);
        mpfr_sub_ui(r, r, 1, MPFR_RNDN);
        break;
      default:  // sin t - t + t^3 / 6
        mpfr_pow_ui(r, t, 3, MPFR_RNDN);
        mpfr_div_ui(r, r, 6, MPFR_RNDN);
        mpfr_add(r, r, s, MPFR_RNDN);
        mpfr_sub(r, r, t, MPFR_RNDN);
    }
    mpfr_pow_ui(tmp, t, static_cast<unsigned long>(m), MPFR_RNDN);
    mpfr_div(r, r, tmp, MPFR_RNDN);
  }
  const double out = mpfr_get_d(r, MPFR_RNDN);
  mpfr_clears(t, s, c, r, x, tmp, static_cast<mpfr_ptr>(nullptr));
  return out;
}

const std::vector<double> kCoefficientAngles = {1e-12,       1e-10, 1e-8, 1e-4, 1e-2,
                                                0.1,         0.5,   1.0,  1.5,  1.999,
                                                2.0,         2.001, 2.5,  3.0,  kPi<double> - 1e-9,
                                                kPi<double>, 3.5,   5.0,  6.0};

TEST(LieCoefficients, MatchMpfrClosedFormsAtEveryAngle) {
  for (int m = 0; m <= 5; ++m) {
    if (m == 1) continue;
    for (double theta : kCoefficientAngles) {
      const double ref = mpfr_coefficient(m, theta);
      const double got =
          m == 0 ? detail::inverse_jacobian_coefficient(theta) : detail::lie_coefficient(m, theta);
      // The closed forms in double would be off by up to 1e-1 relative at 1e-4 (f_5); the
      // series and closed forms here stay within a few ulp.
      EXPECT_LE(std::abs(got - ref), 8e-16 * std::abs(ref)) << "m " << m << " theta " << theta;
    }
  }
}

TEST(LieCoefficients, LimitsAtZero) {
  EXPECT_EQ(detail::lie_coefficient(2, 0.0), 0.5);
  EXPECT_DOUBLE_EQ(detail::lie_coefficient(3, 0.0), 1.0 / 6);
  EXPECT_DOUBLE_EQ(detail::lie_coefficient(4, 0.0), 1.0 / 24);
  EXPECT_DOUBLE_EQ(detail::lie_coefficient(5, 0.0), 1.0 / 120);
  EXPECT_DOUBLE_EQ(detail::inverse_jacobian_coefficient(0.0), 1.0 / 12);
  EXPECT_FLOAT_EQ(detail::lie_coefficient(3, 0.0f), 1.0f / 6);
}

// ---------------------------------------------------------------- helpers

/// Rotation vectors in every regime: a random unit axis times each angle.
std::vector<Vec3<LD>> rotation_vectors(std::mt19937_64& rng) {
  std::vector<Vec3<LD>> out;
  std::normal_distribution<double> n;
  const std::vector<LD> angles = {0.0L,
                                  1e-12L,
                                  1e-8L,
                                  1e-4L,
                                  0.3L,
                                  1.0L,
                                  2.0L,
                                  2.5L,
                                  3.0L,
                                  static_cast<LD>(kPi<double>) - 1e-9L,
                                  static_cast<LD>(kPi<double>)};
  for (LD a : angles)
    for (int rep = 0; rep < 3; ++rep) {
      const LD z = n(rng), y = n(rng), x = n(rng);
      const LD s = a / std::sqrt(x * x + y * y + z * z);
      out.push_back(Vec3<LD>{{s * x, s * y, s * z}});
    }
  return out;
}

template <class To, class From>
Vec3<To> cast3(const Vec3<From>& v) {
  return {{static_cast<To>(v[0]), static_cast<To>(v[1]), static_cast<To>(v[2])}};
}
template <class To, class From>
Twist<To> cast_twist(const Twist<From>& x) {
  return Twist<To>::from_omega_v(cast3<To>(x.omega()), cast3<To>(x.v()));
}

LD max_abs_diff3(const Mat3<double>& a, const Mat3<LD>& b) {
  LD d = 0;
  for (std::size_t k = 0; k < 9; ++k) d = std::fmax(d, std::abs(static_cast<LD>(a.m[k]) - b.m[k]));
  return d;
}
LD max_abs_diff6(const Mat6<double>& a, const Mat6<LD>& b) {
  LD d = 0;
  for (std::size_t k = 0; k < 36; ++k) d = std::fmax(d, std::abs(static_cast<LD>(a.m[k]) - b.m[k]));
  return d;
}

// ---------------------------------------------------------------- SO(3)

/// Column i of J_r(w) by central differences in long double:
/// (log(exp(w)^T exp(w + h e_i)) - log(exp(w)^T exp(w - h e_i))) / 2h. Truncation h^2 |J''|
/// (< 1e-13 for h = 1e-7), rounding 1e-19 / h = 1e-12.
Mat3<LD> so3_right_jacobian_fd(const Vec3<LD>& w, bool left) {
  const LD h = 1e-7L;
  const Mat3<LD> R = so3_exp(RotationVector<LD>(w));
  Mat3<LD> J;
  for (int i = 0; i < 3; ++i) {
    Vec3<LD> wp = w, wm = w;
    wp[i] += h;
    wm[i] -= h;
    const Mat3<LD> Rp = so3_exp(RotationVector<LD>(wp));
    const Mat3<LD> Rm = so3_exp(RotationVector<LD>(wm));
    const Vec3<LD> dp = left ? so3_minus_left(Rp, R).vector() : so3_minus_right(Rp, R).vector();
    const Vec3<LD> dm = left ? so3_minus_left(Rm, R).vector() : so3_minus_right(Rm, R).vector();
    for (int r = 0; r < 3; ++r) J(r, i) = (dp[r] - dm[r]) / (2 * h);
  }
  return J;
}

TEST(So3Jacobians, MatchFiniteDifferencesInLongDouble) {
  std::mt19937_64 rng(test::test_seed());
  for (const Vec3<LD>& w : rotation_vectors(rng)) {
    if (w[0] * w[0] + w[1] * w[1] + w[2] * w[2] > 9.8L) continue;  // FD crosses pi: below
    const RotationVector<double> wd(cast3<double>(w));
    EXPECT_LE(max_abs_diff3(so3_right_jacobian(wd), so3_right_jacobian_fd(w, false)), 1e-10L)
        << w[0] << " " << w[1] << " " << w[2];
    EXPECT_LE(max_abs_diff3(so3_left_jacobian(wd), so3_right_jacobian_fd(w, true)), 1e-10L);
  }
}

TEST(So3Jacobians, IdentitiesAtEveryAngle) {
  std::mt19937_64 rng(test::test_seed() + 1);
  for (const Vec3<LD>& wl : rotation_vectors(rng)) {
    const RotationVector<double> w(cast3<double>(wl));
    const Mat3d R = so3_exp(w);
    const Mat3d Jl = so3_left_jacobian(w), Jr = so3_right_jacobian(w);
    // J_l = R J_r ([12], eq. 146) and J_r = J_l^T.
    EXPECT_LE(frobenius_distance(Jl, R * Jr), 2e-15);
    EXPECT_LE(frobenius_distance(Jr, Jl.transpose()), 1e-15);
    EXPECT_LE(frobenius_distance(Jl * so3_left_jacobian_inverse(w), Mat3d::identity()), 3e-15);
    EXPECT_LE(frobenius_distance(Jr * so3_right_jacobian_inverse(w), Mat3d::identity()), 3e-15);
    // The Jacobian maps w to itself: J_l(w) w = w ([11], eq. 7.38).
    const Vec3d Jw = Jl * w.vector();
    EXPECT_LE(norm(Jw - w.vector()), 4e-16 * (1 + w.angle()));
  }
}

TEST(So3Jacobians, SeriesFormsNearZero) {
  // At 1e-8 the second-order Taylor forms I + W/2 + W^2/6 and I - W/2 + W^2/12 are exact to
  // 1e-24: any cancellation in the coefficients would show.
  for (double a : {1e-8, 1e-12, 0.0}) {
    const Vec3d v{{a * 0.6, -a * 0.8, 0.0}};
    const Mat3d W = skew(v);
    const Mat3d series_l = Mat3d::identity() + 0.5 * W + (1.0 / 6) * (W * W);
    const Mat3d series_li = Mat3d::identity() - 0.5 * W + (1.0 / 12) * (W * W);
    EXPECT_LE(frobenius_distance(so3_left_jacobian(RotationVector<double>(v)), series_l), 2e-16);
    EXPECT_LE(frobenius_distance(so3_left_jacobian_inverse(RotationVector<double>(v)), series_li),
              2e-16);
  }
}

TEST(So3PlusMinus, RoundTripsBothSides) {
  std::mt19937_64 rng(test::test_seed() + 2);
  for (int k = 0; k < 200; ++k) {
    const Mat3d R = test::random_rotation<double>(rng);
    const RotationVector<double> d(Vec3d{{0.3, -0.2, 0.1}});
    EXPECT_LE(norm(so3_minus_right(so3_plus_right(R, d), R).vector() - d.vector()), 2e-15);
    EXPECT_LE(norm(so3_minus_left(so3_plus_left(R, d), R).vector() - d.vector()), 2e-15);
    // Left and right perturbations differ by the adjoint: exp(R d) R = R exp(d).
    const RotationVector<double> d_world(so3_adjoint(R) * d.vector());
    EXPECT_LE(frobenius_distance(so3_plus_left(R, d_world), so3_plus_right(R, d)), 2e-15);
  }
}

// ---------------------------------------------------------------- SE(3)

using Matrix4L = Eigen::Matrix<LD, 4, 4>;

Matrix4L hat4(const Twist<LD>& xi) {
  Matrix4L m = Matrix4L::Zero();
  const Vec3<LD>& w = xi.omega();
  const Vec3<LD>& v = xi.v();
  m << 0, -w[2], w[1], v[0], w[2], 0, -w[0], v[1], -w[1], w[0], 0, v[2], 0, 0, 0, 0;
  return m;
}

/// Twists in every regime: the rotation vectors above with translational parts of size 1e-3,
/// 1 and 1e6 (the last with the smallest rotations too: translations of 1e6, rotations 1e-9).
std::vector<Twist<LD>> twists(std::mt19937_64& rng) {
  std::vector<Twist<LD>> out;
  std::normal_distribution<double> n;
  for (const Vec3<LD>& w : rotation_vectors(rng))
    for (LD scale : {1e-3L, 1.0L, 1e6L}) {
      const LD z = n(rng), y = n(rng), x = n(rng);
      out.push_back(Twist<LD>::from_omega_v(w, Vec3<LD>{{scale * x, scale * y, scale * z}}));
    }
  return out;
}

TEST(Se3Exp, MatchesEigenMatrixExponentialInLongDouble) {
  std::mt19937_64 rng(test::test_seed() + 3);
  for (const Twist<LD>& xl : twists(rng)) {
    // Eigen scales and squares by the norm of the whole hat: with |v| = 1e6 that is 20
    // squarings, which cost its rotation block 1e-14; the round trip below covers 1e6.
    if (norm(xl.v()) > 10) continue;
    const Twist<double> xi = cast_twist<double>(xl);
    const Pose<double> T = se3_exp(xi);
    const Matrix4L ref = hat4(cast_twist<LD>(xi)).exp();
    const LD tn = std::sqrt(ref.block<3, 1>(0, 3).squaredNorm());
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j)
        EXPECT_LE(std::abs(static_cast<LD>(T.rotation()(i, j)) - ref(i, j)), 1e-15L);
      EXPECT_LE(std::abs(static_cast<LD>(T.translation()[i]) - ref(i, 3)), 2e-15L * (1 + tn))
          << "omega " << xl.omega()[0] << " v " << xl.v()[0];
    }
  }
}

TEST(Se3Log, MatchesEigenMatrixLogarithmAndRoundTrips) {
  std::mt19937_64 rng(test::test_seed() + 4);
  for (const Twist<LD>& xl : twists(rng)) {
    const Twist<double> xi = cast_twist<double>(xl);
    const Pose<double> T = se3_exp(xi);
    const Twist<double> back = se3_log(T);
    const Pose<double> again = se3_exp(back);
    const double tn = norm(T.translation());
    // pose -> log -> exp: the round trip of the bar, 1e-15 (1 + |t|) (exactly 180
    // degrees included: either logarithm maps back to the same pose).
    EXPECT_LE(frobenius_distance(again.rotation(), T.rotation()), 1e-15);
    EXPECT_LE(norm(again.translation() - T.translation()), 1e-15 * (1 + tn))
        << "omega " << xl.omega()[0] << " v " << xl.v()[0];
    const LD angle = RotationVector<LD>(xl.omega()).angle();
    if (angle > 3.1L || angle < 1e-3L) continue;  // Eigen's log: principal branch, Schur-Pade
    Matrix4L m = Matrix4L::Identity();
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) m(i, j) = T.rotation()(i, j);
      m(i, 3) = T.translation()[i];
    }
    const Matrix4L L = m.log();
    const std::array<double, 6> got = back.to(TwistOrder::omega_v);
    const LD ref[6] = {L(2, 1), L(0, 2), L(1, 0), L(0, 3), L(1, 3), L(2, 3)};
    for (int k = 0; k < 6; ++k)
      EXPECT_LE(std::abs(static_cast<LD>(got[static_cast<std::size_t>(k)]) - ref[k]),
                1e-13L * (1 + static_cast<LD>(tn)))
          << k;
  }
}

/// Column i of the SE(3) right (or left) Jacobian by central differences in long double.
Mat6<LD> se3_jacobian_fd(const Twist<LD>& xi, bool left) {
  const LD base = 1e-7L;
  const Pose<LD> T = se3_exp(xi);
  const std::array<LD, 6> x = xi.to(TwistOrder::omega_v);
  const LD vn = std::sqrt(x[3] * x[3] + x[4] * x[4] + x[5] * x[5]);
  Mat6<LD> J;
  for (int i = 0; i < 6; ++i) {
    const LD h = base * (i >= 3 ? 1 + vn : 1);
    std::array<LD, 6> p = x, m = x;
    p[static_cast<std::size_t>(i)] += h;
    m[static_cast<std::size_t>(i)] -= h;
    const Pose<LD> Tp = se3_exp(Twist<LD>::from(TwistOrder::omega_v, p.data()));
    const Pose<LD> Tm = se3_exp(Twist<LD>::from(TwistOrder::omega_v, m.data()));
    const std::array<LD, 6> dp =
        (left ? se3_minus_left(Tp, T) : se3_minus_right(Tp, T)).to(TwistOrder::omega_v);
    const std::array<LD, 6> dm =
        (left ? se3_minus_left(Tm, T) : se3_minus_right(Tm, T)).to(TwistOrder::omega_v);
    for (int r = 0; r < 6; ++r)
      J(r, i) = (dp[static_cast<std::size_t>(r)] - dm[static_cast<std::size_t>(r)]) / (2 * h);
  }
  return J;
}

TEST(Se3Jacobians, MatchFiniteDifferencesInLongDouble) {
  std::mt19937_64 rng(test::test_seed() + 5);
  for (const Twist<LD>& xl : twists(rng)) {
    const LD angle = RotationVector<LD>(xl.omega()).angle();
    const LD vn = norm(xl.v());
    if (angle > 3.1L || vn > 10) continue;  // FD across pi; 1e6 below (relative)
    const Twist<double> xi = cast_twist<double>(xl);
    const Twist<LD> xr = cast_twist<LD>(xi);
    const LD scale = 1 + vn;
    EXPECT_LE(max_abs_diff6(se3_right_jacobian(xi), se3_jacobian_fd(xr, false)), 1e-9L * scale)
        << "angle " << angle << " |v| " << vn;
    EXPECT_LE(max_abs_diff6(se3_left_jacobian(xi), se3_jacobian_fd(xr, true)), 1e-9L * scale);
  }
}

TEST(Se3Jacobians, IdentitiesAtEveryAngle) {
  std::mt19937_64 rng(test::test_seed() + 6);
  for (const Twist<LD>& xl : twists(rng)) {
    const Twist<double> xi = cast_twist<double>(xl);
    const double scale = 1 + norm(xi.v());
    const Mat6d Jl = se3_left_jacobian(xi), Jr = se3_right_jacobian(xi);
    // J_l = Ad_exp(xi) J_r ([12], eq. 180).
    const Mat6d AJr = se3_adjoint(se3_exp(xi)) * Jr;
    const Mat6d JJi = Jl * se3_left_jacobian_inverse(xi);
    const Mat6d JrJri = Jr * se3_right_jacobian_inverse(xi);
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) {
        EXPECT_LE(std::abs(Jl(i, j) - AJr(i, j)), 4e-15 * scale);
        EXPECT_LE(std::abs(JJi(i, j) - (i == j ? 1.0 : 0.0)), 4e-15 * scale * scale);
        EXPECT_LE(std::abs(JrJri(i, j) - (i == j ? 1.0 : 0.0)), 4e-15 * scale * scale);
      }
  }
}

TEST(Se3Adjoint, ConjugatesTheExponential) {
  std::mt19937_64 rng(test::test_seed() + 7);
  std::normal_distribution<double> n;
  for (int k = 0; k < 200; ++k) {
    const Pose<double> T(test::random_rotation<double>(rng), Vec3d{{n(rng), n(rng), n(rng)}});
    const Twist<double> xi = Twist<double>::from_omega_v(
        Vec3d{{0.4 * n(rng), 0.4 * n(rng), 0.4 * n(rng)}}, Vec3d{{n(rng), n(rng), n(rng)}});
    const Pose<double> lhs = se3_exp(se3_adjoint(T) * xi);
    const Pose<double> rhs = T * se3_exp(xi) * T.inverse();
    EXPECT_TRUE(approx_equal(lhs, rhs, 4e-15, 2e-14));
    // Reordered for (v, omega): the same map on swapped halves.
    const Mat6d A = se3_adjoint(T), B = A.reordered(TwistOrder::v_omega);
    const std::array<double, 6> a = (A * xi).to(TwistOrder::v_omega);
    const std::array<double, 6> in = xi.to(TwistOrder::v_omega);
    for (int i = 0; i < 6; ++i) {
      double s = 0;
      for (int j = 0; j < 6; ++j) s += B(i, j) * in[static_cast<std::size_t>(j)];
      EXPECT_NEAR(s, a[static_cast<std::size_t>(i)], 1e-14);
    }
  }
}

TEST(Se3PlusMinus, RoundTripsBothSides) {
  std::mt19937_64 rng(test::test_seed() + 8);
  std::normal_distribution<double> n;
  for (int k = 0; k < 200; ++k) {
    const Pose<double> T(test::random_rotation<double>(rng), Vec3d{{n(rng), n(rng), n(rng)}});
    const Twist<double> d =
        Twist<double>::from_omega_v(Vec3d{{0.3, -0.2, 0.1}}, Vec3d{{n(rng), n(rng), n(rng)}});
    const std::array<double, 6> a = d.to(TwistOrder::omega_v);
    const std::array<double, 6> r =
        se3_minus_right(se3_plus_right(T, d), T).to(TwistOrder::omega_v);
    const std::array<double, 6> l = se3_minus_left(se3_plus_left(T, d), T).to(TwistOrder::omega_v);
    for (std::size_t i = 0; i < 6; ++i) {
      EXPECT_NEAR(r[i], a[i], 1e-14);
      EXPECT_NEAR(l[i], a[i], 1e-14);
    }
  }
}

TEST(Se3Exp, FloatInstantiation) {
  const Twistf xi = Twistf::from_omega_v(Vec3f{{0.1f, 0.2f, -0.3f}}, Vec3f{{1.0f, 2.0f, 3.0f}});
  const Posef T = se3_exp(xi);
  const Twistf back = se3_log(T);
  const std::array<float, 6> a = xi.to(TwistOrder::omega_v), b = back.to(TwistOrder::omega_v);
  for (std::size_t i = 0; i < 6; ++i) EXPECT_NEAR(a[i], b[i], 4e-6f);
}

}  // namespace
}  // namespace gimbal

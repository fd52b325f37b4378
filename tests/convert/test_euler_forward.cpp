// Euler angles -> matrix: the seed's closed forms entry by entry, elementary rotations, the
// rotation identities, all 24 conventions against an independent Eigen construction, and
// golden values from SciPy and transforms3d.
#include <cmath>
#include <random>

#include "gimbal/convert/elementary.hpp"
#include "gimbal/convert/euler_to_matrix.hpp"
#include "gimbal_test/euler.hpp"
#include "golden.hpp"

using namespace gimbal;
using namespace gimbal::test;

namespace {

/// The seed's ZYX matrix R = Rz(psi) Ry(theta) Rx(phi), written out from the seed, in long double.
Mat3<LD> seed_zyx(LD psi, LD theta, LD phi) {
  const LD cf = std::cos(phi), sf = std::sin(phi), ct = std::cos(theta), st = std::sin(theta),
           cp = std::cos(psi), sp = std::sin(psi);
  return Mat3<LD>::from_rows(ct * cp, sf * st * cp - cf * sp, cf * st * cp + sf * sp,  //
                             ct * sp, sf * st * sp + cf * cp, cf * st * sp - sf * cp,  //
                             -st, sf * ct, cf * ct);
}

/// The seed's XYZ matrix R = Rx(phi) Ry(theta) Rz(psi), written out from the seed.
Mat3<LD> seed_xyz(LD phi, LD theta, LD psi) {
  const LD cf = std::cos(phi), sf = std::sin(phi), ct = std::cos(theta), st = std::sin(theta),
           cp = std::cos(psi), sp = std::sin(psi);
  return Mat3<LD>::from_rows(ct * cp, -ct * sp, st,                                     //
                             cf * sp + sf * st * cp, cf * cp - sf * st * sp, -sf * ct,  //
                             sf * sp - cf * st * cp, sf * cp + cf * st * sp, cf * ct);
}

template <class T>
std::vector<std::array<T, 3>> hard_and_random_angles(std::mt19937_64& rng, int n_random) {
  const T p = kPi<T>, h = kHalfPi<T>;
  std::vector<std::array<T, 3>> out = {{0, 0, 0},
                                       {p, 0, 0},
                                       {0, p, 0},
                                       {0, 0, p},
                                       {-p, -p, -p},
                                       {p, h, -p},
                                       {h, h, h},
                                       {T(0.3), h, T(-0.4)},
                                       {T(0.3), -h, T(-0.4)},
                                       {T(1e-8), T(-1e-8), T(2e-8)},
                                       {T(7), T(-4), T(12.5)}};
  std::uniform_real_distribution<T> u(-p, p);
  for (int k = 0; k < n_random; ++k) out.push_back({u(rng), u(rng), u(rng)});
  return out;
}

/// Per-entry bound between to_matrix (two 3x3 products of rounded sin/cos) and the exact
/// closed form: each entry is a sum of at most two products of three factors, each factor
/// within 1/2 ulp, so a handful of ulp of 1. 4 eps is the stated budget (4.4e-16 double).
template <class T>
constexpr T kForwardEntryBudget = 4 * std::numeric_limits<T>::epsilon();

}  // namespace

template <class T>
class Forward : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(Forward, Scalars);

TYPED_TEST(Forward, SeedZyxClosedFormEntryByEntry) {
  using T = TypeParam;
  std::mt19937_64 rng(test_seed());
  for (const auto& a : hard_and_random_angles<T>(rng, 2000)) {
    const Mat3<T> R = to_matrix(EulerAngles<T>{Convention::zyx_intrinsic(), a[0], a[1], a[2]});
    const Mat3<LD> S = seed_zyx(a[0], a[1], a[2]);  // angles (psi, theta, phi)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        ASSERT_LE(std::abs(static_cast<LD>(R(i, j)) - S(i, j)), kForwardEntryBudget<T>)
            << "r" << i + 1 << j + 1 << " at (" << a[0] << ", " << a[1] << ", " << a[2] << ")";
  }
}

TYPED_TEST(Forward, SeedXyzClosedFormEntryByEntry) {
  using T = TypeParam;
  std::mt19937_64 rng(test_seed() + 1);
  for (const auto& a : hard_and_random_angles<T>(rng, 2000)) {
    const Mat3<T> R = to_matrix(EulerAngles<T>{Convention::xyz_intrinsic(), a[0], a[1], a[2]});
    const Mat3<LD> S = seed_xyz(a[0], a[1], a[2]);  // angles (phi, theta, psi)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        ASSERT_LE(std::abs(static_cast<LD>(R(i, j)) - S(i, j)), kForwardEntryBudget<T>)
            << "r" << i + 1 << j + 1 << " at (" << a[0] << ", " << a[1] << ", " << a[2] << ")";
  }
}

TYPED_TEST(Forward, RpyIsTheSeedZyxMatrixWithRollFirst) {
  using T = TypeParam;
  std::mt19937_64 rng(test_seed() + 2);
  for (const auto& a : hard_and_random_angles<T>(rng, 200)) {
    const T roll = a[0], pitch = a[1], yaw = a[2];
    const Mat3<T> R = to_matrix(EulerAngles<T>{Convention::rpy(), roll, pitch, yaw});
    EXPECT_LE(frobenius_ld(R, seed_zyx(yaw, pitch, roll)), 3 * kForwardEntryBudget<T>);
  }
}

TYPED_TEST(Forward, ElementaryRotationsEntryByEntry) {
  using T = TypeParam;
  for (T a : {T(0), T(0.25), T(-1.3), kHalfPi<T>, kPi<T>, T(-3), T(10)}) {
    const T c = std::cos(a), s = std::sin(a);
    const Mat3<T> x = Rx(a), y = Ry(a), z = Rz(a);
    EXPECT_EQ(x, Mat3<T>::from_rows(1, 0, 0, 0, c, -s, 0, s, c)) << a;
    EXPECT_EQ(y, Mat3<T>::from_rows(c, 0, s, 0, 1, 0, -s, 0, c)) << a;
    EXPECT_EQ(z, Mat3<T>::from_rows(c, -s, 0, s, c, 0, 0, 0, 1)) << a;
    EXPECT_EQ(rotation_about(Axis::x, a), x);
    EXPECT_EQ(rotation_about(Axis::y, a), y);
    EXPECT_EQ(rotation_about(Axis::z, a), z);
  }
}

TYPED_TEST(Forward, ElementaryRotationsAreRightHandedAndActive) {
  using T = TypeParam;
  const T h = kHalfPi<T>, e = 2 * std::numeric_limits<T>::epsilon();
  const Vec3<T> ex{{1, 0, 0}}, ey{{0, 1, 0}}, ez{{0, 0, 1}};
  auto near = [&](const Vec3<T>& a, const Vec3<T>& b) {
    return std::abs(a[0] - b[0]) <= e && std::abs(a[1] - b[1]) <= e && std::abs(a[2] - b[2]) <= e;
  };
  // A quarter turn about x carries y to z, about y carries z to x, about z carries x to y.
  EXPECT_TRUE(near(Rx(h) * ey, ez));
  EXPECT_TRUE(near(Ry(h) * ez, ex));
  EXPECT_TRUE(near(Rz(h) * ex, ey));
  EXPECT_TRUE(near(Rx(h) * ex, ex));
}

TYPED_TEST(Forward, EveryConventionGivesARotation) {
  using T = TypeParam;
  std::mt19937_64 rng(test_seed() + 3);
  const auto angles = hard_and_random_angles<T>(rng, 300);
  for (const auto& c : all_conventions()) {
    double worst_orth = 0, worst_det = 0;
    for (const auto& a : angles) {
      const Mat3<T> R = to_matrix(EulerAngles<T>{c, a[0], a[1], a[2]});
      const Mat3<LD> Rl = cast_matrix<LD>(R);
      worst_orth = std::max(worst_orth, frobenius_ld(Rl.transpose() * Rl, Mat3<LD>::identity()));
      worst_det = std::max(worst_det, static_cast<double>(std::abs(determinant(Rl) - 1)));
    }
    // ||R^T R - I|| of a matrix whose entries are each within 4 eps of a rotation: <= ~12 eps.
    EXPECT_LE(worst_orth, 12 * std::numeric_limits<T>::epsilon()) << c.name();
    EXPECT_LE(worst_det, 12 * std::numeric_limits<T>::epsilon()) << c.name();
  }
}

// The definition-based Eigen construction (moving axes for intrinsic, fixed axes for
// extrinsic; tests/support/gimbal_test/euler.hpp) against gimbal's product formula.
TEST(ForwardAll24, MatchesIndependentEigenConstruction) {
  std::mt19937_64 rng(test_seed() + 4);
  const auto angles = hard_and_random_angles<double>(rng, 2000);
  for (const auto& c : all_conventions()) {
    double worst = 0;
    for (const auto& a : angles) {
      const EulerAnglesd e{c, a[0], a[1], a[2]};
      worst = std::max(worst, frobenius_ld(to_matrix(e), from_eigen(reference_matrix(e))));
    }
    // Both sides round sin/cos and multiply three matrices: a few ulp each.
    EXPECT_LE(worst, 2e-15) << c.name();
  }
}

TEST(ForwardAll24, FloatMatchesDoubleToFloatPrecision) {
  std::mt19937_64 rng(test_seed() + 5);
  const auto angles = hard_and_random_angles<float>(rng, 2000);
  for (const auto& c : all_conventions()) {
    double worst = 0;
    for (const auto& a : angles) {
      const Mat3f R = to_matrix(EulerAnglesf{c, a[0], a[1], a[2]});
      worst = std::max(worst, frobenius_ld(R, matrix_ld(EulerAnglesf{c, a[0], a[1], a[2]})));
    }
    EXPECT_LE(worst, 1e-6) << c.name();
  }
}

TEST(ForwardGolden, CsvHasEveryConventionFromBothSources) {
  const auto rows = read_golden();
  ASSERT_EQ(rows.size(), 1008u)
      << "tests/data/euler_golden.csv: regenerate with make_euler_golden.py";
  for (const auto& c : all_conventions())
    for (const char* src : {"scipy", "transforms3d"}) {
      int forward = 0, inverse = 0;
      for (const auto& r : rows)
        if (r.convention == c && r.source == src) (r.kind == "forward" ? forward : inverse)++;
      EXPECT_EQ(forward, 13) << c.name() << " " << src;
      EXPECT_EQ(inverse, 8) << c.name() << " " << src;
    }
}

TEST(ForwardGolden, MatchesScipyAndTransforms3d) {
  const auto rows = read_golden();
  int checked = 0;
  for (const auto& r : rows) {
    if (r.kind != "forward") continue;
    const EulerAnglesd e{r.convention, r.angles[0], r.angles[1], r.angles[2]};
    Mat3d G;
    for (std::size_t k = 0; k < 9; ++k) G.m[k] = r.matrix[k];
    // SciPy goes through a quaternion and transforms3d through a different product: both are
    // a few ulp from the exact matrix, as is gimbal.
    EXPECT_LE(frobenius_ld(to_matrix(e), G), 2e-15)
        << r.source << " " << r.convention_name << " (" << e.first << ", " << e.second << ", "
        << e.third << ")";
    const EulerAnglesf ef{r.convention, static_cast<float>(e.first), static_cast<float>(e.second),
                          static_cast<float>(e.third)};
    // The float angles themselves differ from the double ones by up to 1/2 ulp (1e-6 at 12.5).
    EXPECT_LE(frobenius_ld(to_matrix(ef), G), 3e-6) << r.source << " " << r.convention_name;
    ++checked;
  }
  EXPECT_EQ(checked, 24 * 13 * 2);
}

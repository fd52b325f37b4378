// Subnormals, huge angles, zero and non-unit quaternions, zero axes, angle wrapping and
// convention strings (docs/guarantees.md).

#include <cstring>
#include <string>

#include "gimbal_test/asserts.hpp"
#include "guarantees_common.hpp"

namespace gimbal::test {
namespace {

template <class T>
class GuaranteesSubnormal : public ::testing::Test {};
TYPED_TEST_SUITE(GuaranteesSubnormal, ScalarTypes, ScalarName);
template <class T>
class GuaranteesHugeAngle : public ::testing::Test {};
TYPED_TEST_SUITE(GuaranteesHugeAngle, ScalarTypes, ScalarName);
template <class T>
class GuaranteesQuaternion : public ::testing::Test {};
TYPED_TEST_SUITE(GuaranteesQuaternion, ScalarTypes, ScalarName);
template <class T>
class GuaranteesAxis : public ::testing::Test {};
TYPED_TEST_SUITE(GuaranteesAxis, ScalarTypes, ScalarName);
template <class T>
class GuaranteesWrap : public ::testing::Test {};
TYPED_TEST_SUITE(GuaranteesWrap, ScalarTypes, ScalarName);

template <class T>
std::vector<T> subnormals() {
  using L = std::numeric_limits<T>;
  return {L::denorm_min(), T(3) * L::denorm_min(), L::min() / T(2),
          L::min() * (T(1) - L::epsilon())};
}

// ---------------------------------------------------------------------------------------------
// Subnormals

// A subnormal angle d about one axis: sin d = d and cos d = 1 exactly, so the matrix is the
// written-out elementary rotation with +-d off the diagonal, bit for bit, and a rotation.
TYPED_TEST(GuaranteesSubnormal, EulerToMatrixIsExact) {
  using T = TypeParam;
  for (T d : subnormals<T>())
    for (T s : {d, -d}) {
      const Mat3<T> rz = to_matrix(EulerAngles<T>{Convention::parse("ZYX").value(), s, T(0), T(0)});
      EXPECT_EQ(rz, Mat3<T>::from_rows(1, -s, 0, s, 1, 0, 0, 0, 1)) << s;
      const Mat3<T> rx = to_matrix(EulerAngles<T>{Convention::parse("xyz").value(), s, T(0), T(0)});
      EXPECT_EQ(rx, Mat3<T>::from_rows(1, 0, 0, 0, 1, -s, 0, s, 1)) << s;
      EXPECT_TRUE(is_rotation(rz));
      const Quaternion<T> q =
          to_quaternion(EulerAngles<T>{Convention::parse("ZYX").value(), s, T(0), T(0)});
      EXPECT_EQ(q.w(), T(1));
      EXPECT_EQ(q.z(), s / T(2));  // sin(s/2) = s/2 (one rounding of the halving)
    }
}

// Subnormal off-diagonal entries: to_euler recovers the subnormal angle to the last bit of
// the subnormal range, and to_quaternion gives (1, 0, 0, d/2).
TYPED_TEST(GuaranteesSubnormal, MatrixToEulerAndQuaternion) {
  using T = TypeParam;
  for (T d : subnormals<T>()) {
    const Mat3<T> M = Mat3<T>::from_rows(1, -d, 0, d, 1, 0, 0, 0, 1);  // Rz(d)
    EXPECT_TRUE(is_rotation(M));
    const EulerSolution<T> s = to_euler(M, Convention::zyx_intrinsic());
    EXPECT_EQ(s.angles.first, d);
    EXPECT_EQ(s.angles.second, T(0));
    EXPECT_EQ(s.angles.third, T(0));
    EXPECT_FALSE(s.gimbal_lock);
    const Quaternion<T> q = to_quaternion(M);
    EXPECT_EQ(q.w(), T(1));
    EXPECT_EQ(q.x(), T(0));
    EXPECT_EQ(q.y(), T(0));
    EXPECT_LE(std::abs(q.z() - d / T(2)), std::numeric_limits<T>::denorm_min());
  }
}

// Rotation vector -> quaternion with a subnormal norm: the series keeps it exact, (1, r/2).
// Quaternion -> rotation vector: within 2 sqrt(min) even where |v|^2 underflows (below
// sqrt(min), 1.5e-154 double, 1.1e-19 float); exact by guarantee F3 (ToRotvecIsExact).
TYPED_TEST(GuaranteesSubnormal, RotvecToQuaternionIsExact) {
  using T = TypeParam;
  const T floor = T(2) * std::sqrt(std::numeric_limits<T>::min());
  for (T d : subnormals<T>()) {
    const Quaternion<T> q = to_quaternion(RotationVector(Vec3<T>{{T(0), d, T(0)}}));
    EXPECT_EQ(q.w(), T(1));
    EXPECT_EQ(q.y(), d / T(2));
    const Vec3<T> r = to_rotation_vector(Quaternion<T>::from_wxyz(T(1), T(0), d, T(0))).vector();
    EXPECT_LE(std::abs(r[1] - T(2) * d), floor);
    EXPECT_EQ(r[0], T(0));
  }
  const T tiny = floor / T(8);  // normal, but its square underflows
  EXPECT_LE(
      std::abs(to_rotation_vector(Quaternion<T>::from_wxyz(T(1), tiny, T(0), T(0))).vector()[0] -
               T(2) * tiny),
      floor);
}

TYPED_TEST(GuaranteesSubnormal, ToRotvecIsExact) {
  using T = TypeParam;
  for (T d : subnormals<T>())
    EXPECT_EQ(to_rotation_vector(Quaternion<T>::from_wxyz(T(1), T(0), d, T(0))).vector()[1],
              T(2) * d);
}

// A matrix of subnormals is not a rotation; nearest_rotation of any matrix whose largest
// entry is subnormal is still a rotation (here: exactly, by the scale invariance of the
// nearest rotation, the identity for a positive multiple of the identity).
TYPED_TEST(GuaranteesSubnormal, NonRotationAndNearest) {
  using T = TypeParam;
  for (T d : subnormals<T>()) {
    const Mat3<T> M = d * Mat3<T>::identity();
    EXPECT_EQ(is_rotation(M).defect, RotationDefect::not_orthogonal);
    const Mat3<T> N = nearest_rotation(M);
    EXPECT_SAME_MATRIX(N, Mat3<T>::identity(), 4 * kEps<T>);
  }
}

// ---------------------------------------------------------------------------------------------
// Huge angles

template <class T>
std::vector<T> huge_angles() {
  using L = std::numeric_limits<T>;
  if constexpr (sizeof(T) >= 8)
    return {T(1e300), T(-1e300), T(1e22), T(-7.5e150), T(1e10), T(12345.678), L::max() / 2};
  else
    return {T(1e38f), T(-1e38f), T(1e22f), T(3.3e10f), T(12345.678f), L::max() / 2};
}

// std::sin and std::cos reduce the argument exactly (glibc uses Payne-Hanek), so a huge angle
// still gives a rotation to a few eps. Cross-checked against the long double sinl/cosl, an
// independent reduction in another precision: agreement to one rounding of the T result.
TYPED_TEST(GuaranteesHugeAngle, ToMatrixIsRotation) {
  using T = TypeParam;
  for (T x : huge_angles<T>()) {
    const LD s_ref = std::sin(static_cast<LD>(x)), c_ref = std::cos(static_cast<LD>(x));
    EXPECT_LE(std::abs(std::sin(x) - s_ref), kEps<T>) << x;
    EXPECT_LE(std::abs(std::cos(x) - c_ref), kEps<T>) << x;
    for (const Convention& c : all_conventions()) {
      const Mat3<T> M = to_matrix(EulerAngles<T>{c, x, -x / T(3), x * T(0.7)});
      EXPECT_TRUE(is_rotation(M)) << c.name() << " " << x;
      EXPECT_LE(orthogonality_ld(M), 8 * kEps<T>) << c.name() << " " << x;
      EXPECT_LE(det_error_ld(M), 8 * kEps<T>) << c.name() << " " << x;
      const Quaternion<T> q = to_quaternion(EulerAngles<T>{c, x, -x / T(3), x * T(0.7)});
      EXPECT_LE(std::abs(static_cast<LD>(q.norm()) - 1), 4 * kEps<T>) << c.name() << " " << x;
      // The quaternion and the matrix path reduce the same angles: the same rotation.
      EXPECT_SAME_MATRIX(to_matrix(q), M, 16 * kEps<T>);
    }
  }
}

// Double-angle identity: R(2x) = R(x)^2, where 2x is exact. A reduction that used a rounded
// 2*pi would break it by about x * 2.4e-16 (double): order 1 at 1e300.
TYPED_TEST(GuaranteesHugeAngle, DoubleAngleIdentity) {
  using T = TypeParam;
  for (T x : huge_angles<T>()) {
    if (!std::isfinite(T(2) * x)) continue;
    for (const Convention& c :
         {Convention::parse("XYZ").value(), Convention::parse("zxz").value()}) {
      const Mat3<T> once = to_matrix(EulerAngles<T>{c, x, T(0), T(0)});
      const Mat3<T> twice = to_matrix(EulerAngles<T>{c, T(2) * x, T(0), T(0)});
      EXPECT_SAME_MATRIX(twice, widen(once) * widen(once), 8 * kEps<T>) << c.name() << " " << x;
    }
  }
}

// Matrix -> Euler of a huge-angle rotation: canonical angles that reproduce it.
TYPED_TEST(GuaranteesHugeAngle, ToEulerIsCanonical) {
  using T = TypeParam;
  for (T x : huge_angles<T>())
    for (const Convention& c : all_conventions()) {
      const Mat3<T> M = to_matrix(EulerAngles<T>{c, x, x, x});
      const EulerSolution<T> s = to_euler(M, c);
      for (T a : s.angles.angles()) EXPECT_TRUE(a > -kPi<T> && a <= kPi<T>) << c.name() << " " << x;
      EXPECT_SAME_MATRIX(to_matrix(widen(s.angles)), M, tol<T>::roundtrip);
    }
}

// Rotation vectors: |r| up to sqrt(max)/4 (1e153 double, 4e18 float) works, the quaternion
// equals the one of the same angle about the same axis. Beyond, NaN or the right rotation,
// never a wrong one (the weaker property, kept; RotvecAnyFiniteNorm is the exact statement,
// guarantee F3).
TYPED_TEST(GuaranteesHugeAngle, RotvecUpToNormOverflow) {
  using T = TypeParam;
  const T big = std::sqrt(std::numeric_limits<T>::max()) / T(4);
  for (T t : {big, T(12345.678), -big}) {
    const Quaternion<T> q = to_quaternion(RotationVector(Vec3<T>{{t, T(0), T(0)}}));
    const Quaternion<T> ref =
        to_quaternion(EulerAngles<T>{Convention::parse("XYZ").value(), t, T(0), T(0)});
    EXPECT_SAME_QUATERNION(q, ref, 4 * kEps<T>) << t;
  }
  const T huge = std::numeric_limits<T>::max() / 2;
  const Quaternion<T> q = to_quaternion(RotationVector(Vec3<T>{{huge, T(0), T(0)}}));
  const Quaternion<T> ref =
      to_quaternion(EulerAngles<T>{Convention::parse("XYZ").value(), huge, T(0), T(0)});
  EXPECT_TRUE(nan_count(q) == 4 || strict_quat_distance(q, ref) <= 4 * kEps<T>);
}

TYPED_TEST(GuaranteesHugeAngle, RotvecAnyFiniteNorm) {
  using T = TypeParam;
  for (T t : huge_angles<T>()) {
    const Quaternion<T> q = to_quaternion(RotationVector(Vec3<T>{{T(0), T(0), t}}));
    const Quaternion<T> ref =
        to_quaternion(EulerAngles<T>{Convention::parse("ZYX").value(), t, T(0), T(0)});
    EXPECT_SAME_QUATERNION(q, ref, 4 * kEps<T>) << t;
  }
}

// ---------------------------------------------------------------------------------------------
// wrap_angle

// Into (-pi, pi] for every finite input; the identity inside [-pi, pi] except -pi -> pi.
TYPED_TEST(GuaranteesWrap, RangeForEveryFiniteInput) {
  using T = TypeParam;
  std::vector<T> xs = huge_angles<T>();
  for (T v : {T(0), -T(0), kPi<T>, -kPi<T>, T(3.2), T(-3.2), T(7), std::numeric_limits<T>::max(),
              -std::numeric_limits<T>::max(), std::numeric_limits<T>::denorm_min()})
    xs.push_back(v);
  for (T x : xs) {
    const T w = wrap_angle(x);
    EXPECT_TRUE(w > -kPi<T> && w <= kPi<T>) << x << " -> " << w;
    if (std::abs(x) <= kPi<T>) {
      EXPECT_EQ(w, x == -kPi<T> ? kPi<T> : x) << x;
    }
  }
}

// Moderate angles: wrap_angle(x) and x are the same angle to |x| / (2 pi) * |2 pi - fl(2 pi)|
// plus rounding (the error of reducing by the rounded 2 pi). Checked through sin and cos
// against the exactly reduced std::sin(x), std::cos(x).
TYPED_TEST(GuaranteesWrap, ModerateAnglesAreConsistent) {
  using T = TypeParam;
  const LD two_pi_error =
      std::abs(static_cast<LD>(kTwoPi<T>) - 6.283185307179586476925286766559005768L);
  for (T x : {T(3.5), T(-10), T(100.25), T(-1000.5), T(65536)}) {
    const T w = wrap_angle(x);
    const LD bound =
        std::abs(static_cast<LD>(x)) / static_cast<LD>(kTwoPi<T>) * two_pi_error + 4 * kEps<T>;
    EXPECT_LE(std::abs(std::sin(static_cast<LD>(w)) - std::sin(static_cast<LD>(x))), bound) << x;
    EXPECT_LE(std::abs(std::cos(static_cast<LD>(w)) - std::cos(static_cast<LD>(x))), bound) << x;
  }
}

// Guarantee F4 (docs/guarantees.md): wrap_angle(x) is the same angle as x to a few eps for every
// finite x.
TYPED_TEST(GuaranteesWrap, HugeAnglesAreConsistent) {
  using T = TypeParam;
  for (T x : huge_angles<T>()) {
    const T w = wrap_angle(x);
    EXPECT_LE(std::abs(std::sin(w) - std::sin(x)), 4 * kEps<T>) << x;
    EXPECT_LE(std::abs(std::cos(w) - std::cos(x)), 4 * kEps<T>) << x;
  }
}

// ---------------------------------------------------------------------------------------------
// Quaternions that are not unit

// The zero quaternion gives exactly the identity matrix (every product in the formula is 0):
// a plausible wrong answer, so the precondition |q| = 1 must be checked by the caller (the
// CLI and Python do). normalized() of zero is NaN.
TYPED_TEST(GuaranteesQuaternion, ZeroGivesIdentityMatrix) {
  using T = TypeParam;
  const AllowPreconditionViolations on_purpose;  // what Release returns for a zero quaternion
  const auto zero = Quaternion<T>::from_wxyz(0, 0, 0, 0);
  EXPECT_EQ(to_matrix(zero), Mat3<T>::identity());
  EXPECT_EQ(nan_count(zero.normalized()), 4);
  const Vec3<T> r = to_rotation_vector(zero).vector();
  EXPECT_EQ(r, (Vec3<T>{}));
  EXPECT_EQ(to_axis_angle(zero).angle, T(0));
}

// normalized() works for every non-zero finite scale: components far below sqrt(min) or far
// above sqrt(max) are rescaled before squaring (core/scalar.hpp, detail::scaled_norm), so a
// tiny or huge (3, 4, 0, 0) * s still gives (0.6, 0.8, 0, 0) to rounding, never a non-unit
// or zero result.
TYPED_TEST(GuaranteesQuaternion, NormalizedAtEveryScale) {
  using T = TypeParam;
  // Powers of two, so 3 s and 4 s are exact even where s is subnormal.
  const T tiny = std::numeric_limits<T>::denorm_min() * T(1024);
  const T huge_pow2 = std::ldexp(T(1), std::numeric_limits<T>::max_exponent - 4);
  for (T s :
       {tiny, std::ldexp(T(1), std::numeric_limits<T>::min_exponent / 2 - 8), T(1), huge_pow2}) {
    const Quaternion<T> q = Quaternion<T>::from_wxyz(T(3) * s, T(4) * s, 0, 0).normalized();
    EXPECT_NEAR(q.w(), T(0.6), 4 * kEps<T>) << s;
    EXPECT_NEAR(q.x(), T(0.8), 4 * kEps<T>) << s;
    EXPECT_NEAR(q.norm(), T(1), 4 * kEps<T>) << s;
  }
}

// Non-unit q = lambda u: to_matrix is (1 - lambda^2) I + lambda^2 R(u) (the formula is
// I + quadratic terms), which is not orthogonal for lambda != 1 unless R(u) = I; is_rotation
// rejects it. to_euler(q) decomposes that matrix, so it is meaningless too.
TYPED_TEST(GuaranteesQuaternion, NonUnitGivesAffineBlend) {
  using T = TypeParam;
  const AllowPreconditionViolations on_purpose;  // what Release returns for non-unit input
  std::mt19937_64 rng(test_seed());
  for (int i = 0; i < 100; ++i) {
    const Quaternion<T> u = random_quaternion<T>(rng);
    const Mat3<LD> R = to_matrix(widen(u));
    for (T lambda : {T(0.5), T(2), T(1) + T(1e-3)}) {
      const auto q =
          Quaternion<T>::from_wxyz(lambda * u.w(), lambda * u.x(), lambda * u.y(), lambda * u.z());
      const LD l2 = static_cast<LD>(lambda) * lambda;
      const Mat3<LD> expected = (1 - l2) * Mat3<LD>::identity() + l2 * R;
      EXPECT_SAME_MATRIX(to_matrix(q), expected, 16 * kEps<T> * l2);
      if (frobenius_ld(R, Mat3<LD>::identity()) > 0.1) {
        EXPECT_EQ(is_rotation(to_matrix(q)).defect, RotationDefect::not_orthogonal) << lambda;
      }
    }
  }
  // A scaled identity quaternion is the exception: (lambda, 0, 0, 0) still gives I exactly.
  EXPECT_EQ(to_matrix(Quaternion<T>::from_wxyz(3, 0, 0, 0)), Mat3<T>::identity());
}

// Axis-angle and rotation vector from a quaternion depend only on its direction: any
// non-zero scale (negative included) gives the same result, to rounding.
TYPED_TEST(GuaranteesQuaternion, AxisAngleIsScaleInvariant) {
  using T = TypeParam;
  std::mt19937_64 rng(test_seed() + 1);
  for (int i = 0; i < 100; ++i) {
    const Quaternion<T> u = random_quaternion<T>(rng);
    const Vec3<T> r = to_rotation_vector(u).vector();
    for (T lambda : {T(1e-3), T(7), T(-2)}) {
      const auto q =
          Quaternion<T>::from_wxyz(lambda * u.w(), lambda * u.x(), lambda * u.y(), lambda * u.z());
      const Vec3<T> s = to_rotation_vector(q).vector();
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(s[k], r[k], 16 * kEps<T>) << lambda;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Axis-angle and rotation vectors

// Zero axis: NaN x, y, z (w = cos(angle/2)), for every angle including 0; the matrix is all
// NaN. Never a silent identity.
TYPED_TEST(GuaranteesAxis, ZeroAxisGivesNaN) {
  using T = TypeParam;
  for (T angle : {T(0), T(1), T(-3)}) {
    const Quaternion<T> q = to_quaternion(AxisAngle<T>{{{T(0), T(0), T(0)}}, angle});
    EXPECT_TRUE(std::isnan(q.x()) && std::isnan(q.y()) && std::isnan(q.z())) << angle;
    EXPECT_TRUE(all_nan(to_matrix(AxisAngle<T>{{{T(0), T(0), T(0)}}, angle}))) << angle;
  }
}

// The axis is normalised, for norms from 4 sqrt(min) to sqrt(max)/4 (1e-153 .. 3e153 double):
// the same quaternion as the unit axis.
TYPED_TEST(GuaranteesAxis, AxisIsNormalised) {
  using T = TypeParam;
  using L = std::numeric_limits<T>;
  const Quaternion<T> ref = to_quaternion(AxisAngle<T>{{{T(0.6), T(0), T(0.8)}}, T(1.25)});
  for (T s : {T(4) * std::sqrt(L::min()), T(1e-3), T(5), std::sqrt(L::max()) / T(4)}) {
    const Quaternion<T> q = to_quaternion(AxisAngle<T>{{{T(0.6) * s, T(0), T(0.8) * s}}, T(1.25)});
    EXPECT_SAME_QUATERNION(q, ref, 4 * kEps<T>) << s;
  }
}

// Guarantee F3: axes of any non-zero finite norm (subnormal, near max) are normalised (with a naive
// norm a subnormal axis gives inf/NaN and a norm above sqrt(max) a finite non-unit quaternion).
TYPED_TEST(GuaranteesAxis, AnyFiniteAxisIsNormalised) {
  using T = TypeParam;
  using L = std::numeric_limits<T>;
  const Quaternion<T> ref = to_quaternion(AxisAngle<T>{{{T(0.6), T(0), T(0.8)}}, T(1.25)});
  for (T s : {L::denorm_min() * T(5), L::min(), L::max() / T(2)}) {
    const Quaternion<T> q = to_quaternion(AxisAngle<T>{{{T(0.6) * s, T(0), T(0.8) * s}}, T(1.25)});
    EXPECT_SAME_QUATERNION(q, ref, 4 * kEps<T>) << s;
  }
}

// Zero rotation vector: exactly the identity quaternion and matrix; back to exactly zero.
TYPED_TEST(GuaranteesAxis, ZeroRotvecIsIdentity) {
  using T = TypeParam;
  const Vec3<T> zero{};
  EXPECT_EQ(to_quaternion(RotationVector(zero)), Quaternion<T>::identity());
  EXPECT_EQ(to_matrix(RotationVector(zero)), Mat3<T>::identity());
  EXPECT_EQ(to_rotation_vector(Quaternion<T>::identity()).vector(), zero);
  EXPECT_EQ(to_rotation_vector(Mat3<T>::identity()).vector(), zero);
  const AxisAngle<T> aa = to_axis_angle(Quaternion<T>::identity());
  EXPECT_EQ(aa.angle, T(0));
  EXPECT_EQ(aa.axis, (Vec3<T>{{T(1), T(0), T(0)}}));
}

// ---------------------------------------------------------------------------------------------
// Convention strings

// Every documented spelling parses, written out here independently of convention.hpp.
TEST(GuaranteesParse, AcceptsDocumentedSpellings) {
  const char* seqs[12] = {"xyz", "xzy", "yxz", "yzx", "zxy", "zyx",
                          "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"};
  for (const char* s : seqs) {
    std::string upper(s);
    for (char& ch : upper) ch = static_cast<char>(ch - 'a' + 'A');
    const auto in = Convention::parse(upper), ex = Convention::parse(s);
    const auto r = Convention::parse(std::string("r") + s),
               st = Convention::parse(std::string("s") + s);
    ASSERT_TRUE(in && ex && r && st) << s;
    EXPECT_TRUE(in->is_intrinsic() && !ex->is_intrinsic()) << s;
    EXPECT_EQ(*r, *in) << s;
    EXPECT_EQ(*st, *ex) << s;
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(lower_letter(in->axes[static_cast<std::size_t>(k)]), s[k]);
  }
  EXPECT_EQ(Convention::parse("rpy"), Convention::extrinsic(Axis::x, Axis::y, Axis::z));
  EXPECT_EQ(Convention::parse("ypr"), Convention::intrinsic(Axis::z, Axis::y, Axis::x));
  EXPECT_FALSE(Convention::parse("seed_zyx").has_value());  // no document names among them
  EXPECT_FALSE(Convention::parse("seed_xyz").has_value());
}

// Anything else is rejected (empty optional, no exception): no trimming, no case folding of
// presets, no mixed case, no repeated adjacent axis, no embedded NUL.
TEST(GuaranteesParse, RejectsGarbage) {
  const std::string nul_name("ZYX\0", 4);
  for (const std::string& bad :
       {std::string(), std::string(" "), std::string("ZZX"), std::string("zYx"),
        std::string("XYZX"), std::string("rZYX"), std::string("qzyx"), std::string("RPY"),
        std::string("Rpy"), std::string(" ZYX"), std::string("ZYX "), std::string("zyx\n"),
        nul_name, std::string("seed_"), std::string("seed_yzx"), std::string("\xc3\x9fyx"),
        std::string(1000, 'x'), std::string("xyy"), std::string("sxx")})
    EXPECT_FALSE(Convention::parse(bad).has_value()) << '"' << bad << '"';
}

}  // namespace
}  // namespace gimbal::test

// The near-singular set of docs/guarantees.md: middle angle at each pole +- 10^-k (k = 1..15) and
// exactly at it, all 24 conventions, double and float, in two builds:
//  (a) exact_matrix: the matrix of the angles in long double, correctly rounded;
//  (b) "as real pipelines": the quaternion product to_quaternion(EulerAngles<T>) computed in T,
//      then (i) its matrix made in long double and rounded, (ii) its matrix made in T by
//      to_matrix(q), whose near-zero entries carry the quaternion's rounding noise and which is
//      itself a few ulp off orthogonal.
#include <cmath>
#include <random>

#include "gimbal/convert/euler_quaternion.hpp"
#include "gimbal/convert/matrix_to_euler.hpp"
#include "gimbal_test/euler.hpp"

using namespace gimbal;
using namespace gimbal::test;

namespace {

/// Outer angles used at every pole offset: generic, near +-pi, exactly +-pi, zero.
template <class T>
std::vector<std::array<T, 2>> outer_pairs() {
  return {{T(0.3), T(-0.4)}, {T(-2.9), T(3.1)}, {kPi<T>, -kPi<T>},
          {T(0), T(0)},      {T(1.2), T(1.2)},  {T(-0.5), T(2.6)}};
}

template <class T>
struct Case {
  EulerAngles<T> input;  ///< angles in T; the matrix is theirs, computed as the build says
  LD offset;             ///< signed distance of the middle angle from `pole` (0 = at it)
  LD pole;
};

template <class T>
std::vector<Case<T>> near_singular_cases(const Convention& c) {
  std::vector<Case<T>> out;
  for (LD pole : poles(c))
    for (LD off : pole_offsets())
      for (const auto& o : outer_pairs<T>())
        out.push_back({EulerAngles<T>{c, o[0], static_cast<T>(pole + off), o[1]}, off, pole});
  return out;
}

/// Orthogonality defect ||M^T M - I||_F, in long double.
template <class T>
double orthogonality_defect(const Mat3<T>& M) {
  const Mat3<LD> L = cast_matrix<LD>(M);
  return frobenius_ld(L.transpose() * L, Mat3<LD>::identity());
}

template <class T>
Mat3<T> pipeline_matrix_ld(const EulerAngles<T>& e) {
  const Quaternion<T> q = to_quaternion(e);
  const auto ql = Quaternion<LD>::from_wxyz(q.w(), q.x(), q.y(), q.z()).normalized();
  return cast_matrix<T>(to_matrix(ql));
}

/// 10^-k is far from the pole for this type: the lock flag must stay off. For double every
/// k <= 15 (|cos| >= 1e-15 > eps = 2.2e-16); for float k <= 6 (1e-6 > eps = 1.2e-7).
template <class T>
bool clearly_off_pole(LD offset) {
  return std::abs(offset) >= (sizeof(T) == 8 ? 1e-15L : 1e-6L);
}

}  // namespace

template <class T>
class NearSingular : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(NearSingular, Scalars);

TYPED_TEST(NearSingular, ExactBuildRoundTripsBothSolutionsAndRanges) {
  using T = TypeParam;
  double worst = 0;
  for (const auto& c : all_conventions())
    for (const auto& k : near_singular_cases<T>(c)) {
      const Mat3<T> R =
          exact_matrix<T>(EulerAngles<LD>{c, k.input.first, k.input.second, k.input.third});
      const auto s = to_euler(R, c);
      const double e = std::max(roundtrip_error(R, s.angles), roundtrip_error(R, s.alternate));
      worst = std::max(worst, e);
      EXPECT_LE(e, tol<T>::roundtrip) << c.name() << " offset " << static_cast<double>(k.offset);
      EXPECT_TRUE(in_primary_ranges(s.angles))
          << c.name() << " offset " << static_cast<double>(k.offset);
      EXPECT_TRUE(in_outer_ranges(s.alternate)) << c.name();
    }
  std::printf("[measured] %s exact build: worst round trip %.3g\n",
              sizeof(T) == 8 ? "double" : "float", worst);
}

TYPED_TEST(NearSingular, LockFlagExactlyAtThePoleOnly) {
  using T = TypeParam;
  for (const auto& c : all_conventions())
    for (const auto& k : near_singular_cases<T>(c)) {
      const Mat3<T> R =
          exact_matrix<T>(EulerAngles<LD>{c, k.input.first, k.input.second, k.input.third});
      const auto s = to_euler(R, c);
      if (k.offset == 0) {
        EXPECT_TRUE(s.gimbal_lock) << c.name() << " pole " << static_cast<double>(k.pole);
        EXPECT_NE(s.determined, LockCombination::none) << c.name();
        EXPECT_LE(s.lock_distance, kLockTolerance<T>) << c.name();
      } else if (clearly_off_pole<T>(k.offset)) {
        EXPECT_FALSE(s.gimbal_lock) << c.name() << " offset " << static_cast<double>(k.offset);
        EXPECT_EQ(s.determined, LockCombination::none) << c.name();
        EXPECT_GT(s.lock_distance, kLockTolerance<T>) << c.name();
      }
    }
}

// At the pole only first + third or first - third is defined. The reported one must be the
// one the matrix keeps (checked as an identity in long double: moving the angles along the
// reported combination leaves the exact matrix unchanged), with the input's value.
TYPED_TEST(NearSingular, DeterminedCombinationAtLock) {
  using T = TypeParam;
  int sums = 0, differences = 0;
  for (const auto& c : all_conventions())
    for (const auto& k : near_singular_cases<T>(c)) {
      if (k.offset != 0) continue;
      const EulerAngles<LD> in{c, k.input.first, k.input.second, k.input.third};
      const auto s = to_euler(exact_matrix<T>(in), c);
      ASSERT_TRUE(s.gimbal_lock) << c.name();
      const LD sign = s.determined == LockCombination::sum ? 1 : -1;
      (s.determined == LockCombination::sum ? sums : differences)++;
      const Mat3<LD> R0 = to_matrix(in);
      for (LD t : {0.7L, -2.0L}) {
        const Mat3<LD> moved =
            to_matrix(EulerAngles<LD>{c, in.first + t, in.second, in.third - sign * t});
        // The pole itself is pi/2 rounded to T, so the identity holds to |cos(middle)| ~ eps.
        EXPECT_LE(frobenius_ld(moved, R0), 4 * kLockTolerance<T>)
            << c.name() << " pole " << static_cast<double>(k.pole);
      }
      const T expected = wrap_angle(static_cast<T>(in.first + sign * in.third));
      EXPECT_LE(angle_distance(s.determined_angle, expected), 8 * std::numeric_limits<T>::epsilon())
          << c.name() << " pole " << static_cast<double>(k.pole);
      EXPECT_LE(angle_distance(s.determined_angle,
                               wrap_angle(s.angles.first + static_cast<T>(sign) * s.angles.third)),
                4 * std::numeric_limits<T>::epsilon());
    }
  // Each convention has one pole of each kind.
  EXPECT_EQ(sums, differences);
}

TYPED_TEST(NearSingular, SplitPolicyAtLock) {
  using T = TypeParam;
  for (const auto& c : all_conventions())
    for (const auto& k : near_singular_cases<T>(c)) {
      if (k.offset != 0) continue;
      const Mat3<T> R =
          exact_matrix<T>(EulerAngles<LD>{c, k.input.first, k.input.second, k.input.third});
      EulerOptions<T> third_zero, first_zero;
      first_zero.split = LockSplit::first_zero;
      const auto a = to_euler(R, c, third_zero);
      const auto b = to_euler(R, c, first_zero);
      ASSERT_TRUE(a.gimbal_lock && b.gimbal_lock) << c.name();
      EXPECT_EQ(a.angles.third, T(0)) << c.name();
      EXPECT_EQ(b.angles.first, T(0)) << c.name();
      EXPECT_EQ(a.determined, b.determined) << c.name();
      EXPECT_LE(roundtrip_error(R, a.angles), tol<T>::roundtrip) << c.name();
      EXPECT_LE(roundtrip_error(R, b.angles), tol<T>::roundtrip) << c.name();
      EXPECT_TRUE(in_primary_ranges(a.angles) && in_primary_ranges(b.angles)) << c.name();
      // The alternate at lock is the primary itself.
      EXPECT_EQ(a.alternate.first, a.angles.first);
      EXPECT_EQ(a.alternate.third, a.angles.third);
    }
}

// angles -> matrix -> angles returns the input away from lock (which of the two solutions
// depends on whether the input middle angle lies in the primary range); the outer angles'
// condition number is 1/lock_distance, so the tolerance is kCond * eps / |offset|. At lock,
// angles that give the same matrix (the round trip test above).
TYPED_TEST(NearSingular, AnglesComeBackAwayFromLock) {
  using T = TypeParam;
  constexpr double kCond = 8;
  for (const auto& c : all_conventions())
    for (const auto& k : near_singular_cases<T>(c)) {
      const EulerAngles<LD> in{c, k.input.first, k.input.second, k.input.third};
      const LD h = c.is_proper() ? std::abs(std::sin(in.second)) : std::abs(std::cos(in.second));
      if (h <= 2 * kLockTolerance<T>) continue;
      const auto s = to_euler(exact_matrix<T>(in), c);
      const bool middle_in_primary = c.is_proper()
                                         ? (k.input.second >= 0 && k.input.second <= kPi<T>)
                                         : std::abs(k.input.second) <= kHalfPi<T>;
      const EulerAngles<T> got = middle_in_primary ? s.angles : s.alternate;
      const double bound = kCond * std::numeric_limits<T>::epsilon() / static_cast<double>(h);
      EXPECT_LE(max_angle_distance(got, k.input), std::min(bound, static_cast<double>(kPi<T>)))
          << c.name() << " offset " << static_cast<double>(k.offset);
      // The middle angle is well conditioned everywhere.
      EXPECT_LE(angle_distance(got.second, k.input.second), 4 * std::numeric_limits<T>::epsilon())
          << c.name() << " offset " << static_cast<double>(k.offset);
    }
}

TYPED_TEST(NearSingular, PipelineBuildMatrixFromQuaternionInLongDouble) {
  using T = TypeParam;
  double worst = 0;
  for (const auto& c : all_conventions())
    for (const auto& k : near_singular_cases<T>(c)) {
      const Mat3<T> R = pipeline_matrix_ld(k.input);
      const auto s = to_euler(R, c);
      const double e = std::max(roundtrip_error(R, s.angles), roundtrip_error(R, s.alternate));
      worst = std::max(worst, e);
      EXPECT_LE(e, tol<T>::roundtrip) << c.name() << " offset " << static_cast<double>(k.offset);
      EXPECT_TRUE(in_primary_ranges(s.angles)) << c.name();
    }
  std::printf("[measured] %s pipeline build (i): worst round trip %.3g\n",
              sizeof(T) == 8 ? "double" : "float", worst);
}

// Build (ii): to_matrix(q) in T is not exactly orthogonal; no rotation is closer to it than
// about defect/2, and the angles' matrix is a rotation, so the tolerance is 1e-15 plus the input's
// own defect ||R^T R - I||_F (measured: the excess over tol is at most ~0.6 * defect).
TYPED_TEST(NearSingular, PipelineBuildMatrixFromQuaternionInWorkingPrecision) {
  using T = TypeParam;
  double worst = 0, worst_excess_ratio = 0, worst_far = 0, worst_defect = 0;
  for (const auto& c : all_conventions())
    for (const auto& k : near_singular_cases<T>(c)) {
      const Mat3<T> R = to_matrix(to_quaternion(k.input));
      const double defect = orthogonality_defect(R);
      const auto s = to_euler(R, c);
      const double e = std::max(roundtrip_error(R, s.angles), roundtrip_error(R, s.alternate));
      worst = std::max(worst, e);
      worst_defect = std::max(worst_defect, defect);
      if (std::abs(k.offset) >= 0.1L) worst_far = std::max(worst_far, e);
      if (defect > 0)
        worst_excess_ratio =
            std::max(worst_excess_ratio, (e - static_cast<double>(tol<T>::roundtrip)) / defect);
      EXPECT_LE(e, tol<T>::roundtrip + defect)
          << c.name() << " offset " << static_cast<double>(k.offset) << " defect " << defect;
      EXPECT_TRUE(in_primary_ranges(s.angles)) << c.name();
    }
  std::printf(
      "[measured] %s pipeline build (ii): worst round trip %.3g (%.3g at offsets >= 0.1), "
      "worst defect %.3g, worst (err - tol)/defect %.3g\n",
      sizeof(T) == 8 ? "double" : "float", worst, worst_far, worst_defect, worst_excess_ratio);
}

// kLockTolerance's justification (matrix_to_euler.hpp): forcing the split on a matrix at distance c
// from the pole moves it by at most 2*sqrt(2)*c. Checked by forcing lock (tolerance 1) on
// matrices at 10^-k from every pole.
TYPED_TEST(NearSingular, ForcedSplitMovesTheMatrixByAtMostTwoRootTwoC) {
  using T = TypeParam;
  double worst_ratio = 0;
  for (const auto& c : all_conventions())
    for (const auto& k : near_singular_cases<T>(c)) {
      if (std::abs(k.offset) < 1e-12L || std::abs(k.offset) > 1e-2L) continue;
      const Mat3<T> R =
          exact_matrix<T>(EulerAngles<LD>{c, k.input.first, k.input.second, k.input.third});
      for (LockSplit split : {LockSplit::third_zero, LockSplit::first_zero}) {
        EulerOptions<T> o;
        o.lock_tolerance = T(1);
        o.split = split;
        const auto s = to_euler(R, c, o);
        ASSERT_TRUE(s.gimbal_lock);
        const double e = roundtrip_error(R, s.angles);
        // The ratio is only meaningful where the split's error dominates rounding.
        if (s.lock_distance > 1000 * tol<T>::roundtrip)
          worst_ratio = std::max(worst_ratio, e / static_cast<double>(s.lock_distance));
        EXPECT_LE(e, 2 * std::sqrt(2.0) * static_cast<double>(s.lock_distance) +
                         static_cast<double>(tol<T>::roundtrip))
            << c.name() << " offset " << static_cast<double>(k.offset);
      }
    }
  std::printf("[measured] %s forced split: worst error / lock_distance = %.4f (bound 2.8284)\n",
              sizeof(T) == 8 ? "double" : "float", worst_ratio);
}

// Callers who want an earlier warning raise lock_tolerance; lock_distance says how close.
TEST(NearSingularOptions, LargerToleranceFlagsEarlier) {
  const Convention c = Convention::zyx_intrinsic();
  const Mat3d R = exact_matrix<double>(
      EulerAngles<LD>{c, 0.3L, 1.570796326794896619231321691639751442L - 1e-7L, -0.4L});
  EXPECT_FALSE(to_euler(R, c).gimbal_lock);
  EXPECT_NEAR(to_euler(R, c).lock_distance, 1e-7, 1e-15);
  EulerOptions<double> o;
  o.lock_tolerance = 1e-6;
  const auto s = to_euler(R, c, o);
  EXPECT_TRUE(s.gimbal_lock);
  EXPECT_EQ(s.determined, LockCombination::difference);  // ZYX at +pi/2: yaw - roll (seed, E4)
  EXPECT_LE(roundtrip_error(R, s.angles), 2 * std::sqrt(2.0) * 1e-7);
}

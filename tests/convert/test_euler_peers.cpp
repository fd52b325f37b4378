// Gimbal against Eigen, where the solution is unique (generic matrices):
//  - Eigen's core Matrix3d::eulerAngles(a0, a1, a2): intrinsic a0 a1 a2, first angle in [0, pi],
//    others in [-pi, pi]: equal to whichever of gimbal's two solutions has its first angle there;
//  - unsupported/Eigen/EulerAngles (EulerSystem, positive axes): gimbal's primary ranges.
// At the pole with noisy input (double quaternion product -> matrix) gimbal's round trip stays
// within the tolerance; the peers' errors there are measured and printed for docs/conventions.md,
// never asserted.
#include <unsupported/Eigen/EulerAngles>

#include <random>

#include "gimbal/convert/euler_quaternion.hpp"
#include "gimbal_test/euler.hpp"

using namespace gimbal;
using namespace gimbal::test;

namespace {

Eigen::Matrix3d to_eigen(const Mat3d& R) {
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = R(i, j);
  return m;
}

/// Eigen's core eulerAngles for an intrinsic convention, as gimbal angles.
EulerAnglesd eigen_core(const Mat3d& R, const Convention& c) {
  const Eigen::Vector3d a =
      to_eigen(R).eulerAngles(index(c.axes[0]), index(c.axes[1]), index(c.axes[2]));
  return {c, a[0], a[1], a[2]};
}

template <class System>
EulerAnglesd eigen_system(const Mat3d& R, const Convention& c) {
  const Eigen::EulerAngles<double, System> e(to_eigen(R));
  return {c, e.alpha(), e.beta(), e.gamma()};
}

/// Generic rotations: lock_distance > 0.1 in `c`, so both solutions are well conditioned.
std::vector<Mat3d> generic_rotations(const Convention& c, std::mt19937_64& rng, int n) {
  std::vector<Mat3d> out;
  while (static_cast<int>(out.size()) < n) {
    const Mat3d R = random_rotation<double>(rng);
    if (to_euler(R, c).lock_distance > 0.1) out.push_back(R);
  }
  return out;
}

/// a few ulp over lock_distance >= 0.1, on each side.
constexpr double kPeerAngleTol = 1e-14;

}  // namespace

TEST(PeersEigenCore, EulerAnglesIsOneOfGimbalsTwoSolutions) {
  std::mt19937_64 rng(test_seed());
  for (const auto& c : all_conventions()) {
    if (!c.is_intrinsic()) continue;
    int used_alternate = 0;
    for (const Mat3d& R : generic_rotations(c, rng, 500)) {
      const auto s = to_euler(R, c);
      const EulerAnglesd e = eigen_core(R, c);
      // Eigen's range for the first angle is [0, pi]; gimbal's alternate moves it by pi.
      const bool alt = s.angles.first < 0;
      used_alternate += alt;
      EXPECT_LE(max_angle_distance(alt ? s.alternate : s.angles, e), kPeerAngleTol) << c.name();
      EXPECT_GE(e.first, 0.0);
      EXPECT_LE(e.first, kPi<double>);
    }
    EXPECT_GT(used_alternate, 0) << c.name();  // the [0, pi] rule did matter
  }
}

TEST(PeersEigenCore, ExtrinsicIsEigenOfTheReversedSequence) {
  std::mt19937_64 rng(test_seed() + 1);
  for (const auto& c : all_conventions()) {
    if (c.is_intrinsic()) continue;
    const Convention ic = c.as_intrinsic();
    for (const Mat3d& R : generic_rotations(c, rng, 200)) {
      const auto s = to_euler(R, c);
      const EulerAnglesd e = eigen_core(R, ic);
      // gimbal's extrinsic (t1, t2, t3) is intrinsic (t3, t2, t1).
      const EulerAnglesd mine =
          s.angles.third < 0
              ? EulerAnglesd{ic, s.alternate.third, s.alternate.second, s.alternate.first}
              : EulerAnglesd{ic, s.angles.third, s.angles.second, s.angles.first};
      EXPECT_LE(max_angle_distance(mine, e), kPeerAngleTol) << c.name();
    }
  }
}

template <class System>
void expect_matches_system(const char* name) {
  const Convention c = Convention::parse(name).value();
  std::mt19937_64 rng(test_seed() + 2);
  for (const Mat3d& R : generic_rotations(c, rng, 500)) {
    const auto s = to_euler(R, c);
    EXPECT_LE(max_angle_distance(s.angles, eigen_system<System>(R, c)), kPeerAngleTol) << name;
  }
}

TEST(PeersEigenEulerSystem, PrimarySolutionMatchesInItsRanges) {
  expect_matches_system<Eigen::EulerSystemZYX>("ZYX");
  expect_matches_system<Eigen::EulerSystemXYZ>("XYZ");
  expect_matches_system<Eigen::EulerSystemYXZ>("YXZ");
  expect_matches_system<Eigen::EulerSystemZYZ>("ZYZ");
  expect_matches_system<Eigen::EulerSystemZXZ>("ZXZ");
  expect_matches_system<Eigen::EulerSystemXYX>("XYX");
}

// At the pole, with the noisy matrices of real pipelines (double quaternion product ->
// to_matrix), gimbal's round trip stays within the tolerance (1e-15 + the input's orthogonality
// defect); the peers' worst errors on the same inputs are printed, not asserted.
TEST(PeersAtThePole, GimbalStaysExactOnNoisyInput) {
  struct Worst {
    double gimbal = 0, eigen_core = 0, eigen_system = 0;
  } w;
  for (const char* name : {"ZYX", "XYZ", "ZYZ", "ZXZ"}) {
    const Convention c = Convention::parse(name).value();
    for (LD pole : poles(c))
      for (LD off : pole_offsets())
        for (double a1 : {0.3, -2.9, 1.2})
          for (double a3 : {-0.4, 3.1, 1.2}) {
            const EulerAnglesd in{c, a1, static_cast<double>(pole + off), a3};
            const Mat3d R = to_matrix(to_quaternion(in));
            const Mat3<LD> L = cast_matrix<LD>(R);
            const double defect = frobenius_ld(L.transpose() * L, Mat3<LD>::identity());
            const auto s = to_euler(R, c);
            const double eg = roundtrip_error(R, s.angles);
            EXPECT_LE(eg, tol<double>::roundtrip + defect)
                << name << " offset " << static_cast<double>(off);
            w.gimbal = std::max(w.gimbal, eg);
            w.eigen_core = std::max(
                w.eigen_core, frobenius_ld(from_eigen(reference_matrix(eigen_core(R, c))), R));
            EulerAnglesd es;
            if (c.name() == "ZYX")
              es = eigen_system<Eigen::EulerSystemZYX>(R, c);
            else if (c.name() == "XYZ")
              es = eigen_system<Eigen::EulerSystemXYZ>(R, c);
            else if (c.name() == "ZYZ")
              es = eigen_system<Eigen::EulerSystemZYZ>(R, c);
            else
              es = eigen_system<Eigen::EulerSystemZXZ>(R, c);
            w.eigen_system =
                std::max(w.eigen_system, frobenius_ld(from_eigen(reference_matrix(es)), R));
          }
  }
  std::printf(
      "[measured] pole +- 10^-k, noisy build, ZYX XYZ ZYZ ZXZ: worst Frobenius round trip: "
      "gimbal %.3g, Eigen eulerAngles %.3g, Eigen EulerSystem %.3g\n",
      w.gimbal, w.eigen_core, w.eigen_system);
}

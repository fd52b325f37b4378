// The measurement behind docs/conventions.md's choice of inverse method: worst Frobenius round
// trip matrix -> angles -> matrix of
//   gimbal      atan2 + hypot, third angle read after removing the first rotation;
//   bv2022      Bernardes & Viollet, PLoS ONE 17(11) 2022, quaternion-based,
//               fed by gimbal's Shepperd quaternion of the matrix, lock test at eps;
//   hypot       atan2 + hypot, third angle from the matrix entries directly (no de-rotation);
//   asin        the seed's: middle = asin(entry) (acos for proper), outer from entries;
// on 2*10^5 uniform rotations and on the near-singular set (both builds). Only gimbal's tolerance
// is asserted; the others are printed.
#include <cmath>
#include <random>

#include "gimbal/convert/euler_quaternion.hpp"
#include "gimbal/convert/quaternion_matrix.hpp"
#include "gimbal_test/euler.hpp"

using namespace gimbal;
using namespace gimbal::test;

namespace {

/// Bernardes & Viollet (2022), written from the paper's steps (extrinsic formulation; an
/// intrinsic sequence is the reversed extrinsic one with the angles reversed).
EulerAnglesd bv2022(const Quatd& q, const Convention& conv) {
  const bool extrinsic = !conv.is_intrinsic();
  int i = index(conv.axes[0]), j = index(conv.axes[1]), k = index(conv.axes[2]);
  if (!extrinsic) std::swap(i, k);
  const bool proper = i == k;
  if (proper) k = 3 - i - j;
  const int sign = (i - j) * (j - k) * (k - i) / 2;  // +1 even, -1 odd permutation
  const double qv[3] = {q.x(), q.y(), q.z()}, w = q.w();
  double a, b, c, d;
  if (proper) {
    a = w;
    b = qv[i];
    c = qv[j];
    d = qv[k] * sign;
  } else {
    a = w - qv[j];
    b = qv[i] + qv[k] * sign;
    c = qv[j] + w;
    d = qv[k] * sign - qv[i];
  }
  double t[3];
  t[1] = 2 * std::atan2(std::hypot(c, d), std::hypot(a, b));
  const double eps = std::numeric_limits<double>::epsilon();
  const bool case1 = std::abs(t[1]) <= eps, case2 = std::abs(t[1] - kPi<double>) <= eps;
  const double half_sum = std::atan2(b, a), half_diff = std::atan2(d, c);
  if (!case1 && !case2) {
    t[0] = half_sum - half_diff;
    t[2] = half_sum + half_diff;
  } else {
    t[2] = 0;
    t[0] = case1 ? 2 * half_sum : -2 * half_diff;  // paper, step 4, extrinsic form
  }
  if (!proper) {
    t[2] *= sign;
    t[1] -= kHalfPi<double>;
  }
  if (!extrinsic) std::swap(t[0], t[2]);
  return {conv, wrap_angle(t[0]), t[1], wrap_angle(t[2])};
}

/// ZYX (Tait-Bryan) and ZYZ (proper) without de-rotation; `use_asin` takes the middle angle
/// from asin/acos of one entry (the seed), else atan2 with the hypot of its neighbours.
EulerAnglesd entrywise(const Mat3d& R, const Convention& c, bool use_asin) {
  const double eps = std::numeric_limits<double>::epsilon();
  if (!c.is_proper()) {  // ZYX: R = Rz(a) Ry(b) Rx(c)
    const double h = std::hypot(R(0, 0), R(1, 0));
    const double b =
        use_asin ? std::asin(std::clamp(-R(2, 0), -1.0, 1.0)) : std::atan2(-R(2, 0), h);
    if (h <= eps) return {c, std::atan2(-R(0, 1), R(1, 1)), b, 0};
    return {c, std::atan2(R(1, 0), R(0, 0)), b, std::atan2(R(2, 1), R(2, 2))};
  }
  // ZYZ: R = Rz(a) Ry(b) Rz(c)
  const double h = std::hypot(R(0, 2), R(1, 2));
  const double b = use_asin ? std::acos(std::clamp(R(2, 2), -1.0, 1.0)) : std::atan2(h, R(2, 2));
  if (h <= eps) return {c, std::atan2(-R(0, 1), R(1, 1)), b, 0};
  return {c, std::atan2(R(1, 2), R(0, 2)), b, std::atan2(R(2, 1), -R(2, 0))};
}

struct Worst {
  double gimbal = 0, bv = 0, hypot = 0, asin = 0;
};

void measure(const Mat3d& R, const Convention& c, Worst& w, bool entrywise_ok) {
  w.gimbal = std::max(w.gimbal, roundtrip_error(R, to_euler(R, c).angles));
  w.bv = std::max(w.bv, roundtrip_error(R, bv2022(to_quaternion(R), c)));
  if (entrywise_ok) {
    w.hypot = std::max(w.hypot, roundtrip_error(R, entrywise(R, c, false)));
    w.asin = std::max(w.asin, roundtrip_error(R, entrywise(R, c, true)));
  }
}

void print(const char* set, const Worst& w) {
  std::printf(
      "[measured] %-34s gimbal %.3g | bv2022 %.3g | hypot, no de-rotation %.3g | asin %.3g\n", set,
      w.gimbal, w.bv, w.hypot, w.asin);
}

}  // namespace

// First, that the BV transcription is right (else its figures mean nothing): generic angles.
TEST(InverseMethods, Bv2022TranscriptionRecoversGenericAngles) {
  for (const auto& c : all_conventions()) {
    const EulerAnglesd in{c, 0.3, c.is_proper() ? 1.1 : -0.6, -2.2};
    const EulerAnglesd got = bv2022(to_quaternion(in), c);
    EXPECT_LE(max_angle_distance(got, in), 1e-14) << c.name();
    // and its lock branch, exactly at both poles (correctly rounded matrices)
    for (LD pole : poles(c)) {
      const Mat3d R = exact_matrix<double>(EulerAngles<LD>{c, 0.3L, pole, -0.4L});
      EXPECT_LE(roundtrip_error(R, bv2022(to_quaternion(R), c)), 4e-15) << c.name();
    }
  }
}

TEST(InverseMethods, MeasuredRoundTripErrors) {
  std::mt19937_64 rng(test_seed());
  Worst uniform, exact_set, noisy_set;
  double noisy_defect = 0;
  for (const auto& c : all_conventions()) {
    const bool ew = c.name() == "ZYX" || c.name() == "ZYZ";
    for (int n = 0; n < 10000; ++n) measure(random_rotation<double>(rng), c, uniform, ew);
    for (LD pole : poles(c))
      for (LD off : pole_offsets())
        for (double a1 : {0.3, -2.9, 1.2, 3.0})
          for (double a3 : {-0.4, 3.1, 1.2, -1.7}) {
            const EulerAnglesd in{c, a1, static_cast<double>(pole + off), a3};
            measure(exact_matrix<double>(EulerAngles<LD>{c, in.first, in.second, in.third}), c,
                    exact_set, ew);
            const Mat3d N = to_matrix(to_quaternion(in));
            const Mat3<LD> L = cast_matrix<LD>(N);
            noisy_defect =
                std::max(noisy_defect, frobenius_ld(L.transpose() * L, Mat3<LD>::identity()));
            measure(N, c, noisy_set, ew);
          }
  }
  print("uniform, 24 x 10^4:", uniform);
  print("near-singular, exact build:", exact_set);
  print("near-singular, quaternion build:", noisy_set);
  std::printf(
      "[measured] (hypot/asin columns: ZYX and ZYZ only; quaternion build's worst defect %.3g)\n",
      noisy_defect);
  EXPECT_LE(uniform.gimbal, tol<double>::roundtrip);
  EXPECT_LE(exact_set.gimbal, tol<double>::roundtrip);
  EXPECT_LE(noisy_set.gimbal, tol<double>::roundtrip + noisy_defect);
}

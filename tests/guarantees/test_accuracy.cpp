// The accuracy figures of docs/guarantees.md, "Accuracy", measured again on every run: each
// test prints the worst error it saw ("[measured]") and fails above the documented bound.
// References are computed in long double (64-bit mantissa) from the same rounded inputs, so
// they add about 2^-11 of an ulp of their own.

#include <cstdio>

#include "guarantees_common.hpp"

namespace gimbal::test {
namespace {

template <class T>
class GuaranteesAccuracy : public ::testing::Test {};
TYPED_TEST_SUITE(GuaranteesAccuracy, ScalarTypes, ScalarName);

template <class T>
const char* tname() {
  return sizeof(T) >= 8 ? "double" : "float";
}

template <class T>
void report(const char* what, LD worst_in_eps) {
  std::printf("[measured] %s %s: %.3Lf eps\n", what, tname<T>(), worst_in_eps);
}

template <class T, class Rng>
EulerAngles<T> random_angles(const Convention& c, Rng& rng) {
  std::uniform_real_distribution<double> u(-3.141592653589793, 3.141592653589793);
  return {c, static_cast<T>(u(rng)), static_cast<T>(u(rng)), static_cast<T>(u(rng))};
}

// Euler -> matrix: every entry within 3 eps (absolute; entries are in [-1, 1]) of the long
// double product of the same angles. Measured 1.2 eps.
TYPED_TEST(GuaranteesAccuracy, EulerToMatrixEntries) {
  using T = TypeParam;
  std::mt19937_64 rng(test_seed());
  LD worst = 0;
  for (const Convention& c : all_conventions())
    for (int i = 0; i < 2000; ++i) {
      const EulerAngles<T> e = random_angles<T>(c, rng);
      const Mat3<T> M = to_matrix(e);
      const Mat3<LD> ref = to_matrix(widen(e));
      for (std::size_t k = 0; k < 9; ++k) worst = worse(worst, std::abs(M.m[k] - ref.m[k]));
    }
  report<T>("euler->matrix max |entry error|", worst / kEps<T>);
  EXPECT_LE(worst, 3 * kEps<T>);
}

// Matrix -> Euler -> matrix (both solutions, all 24 conventions, generic and pole +- 10^-k):
// Frobenius error within the library's tolerance, 1e-15 double (4.5 eps) / 1e-6 float (8.4 eps).
TYPED_TEST(GuaranteesAccuracy, MatrixToEulerRoundTrip) {
  using T = TypeParam;
  std::mt19937_64 rng(test_seed() + 1);
  std::uniform_real_distribution<double> u(-3.14159, 3.14159);
  LD worst = 0;
  for (const Convention& c : all_conventions()) {
    std::vector<Mat3<T>> ms;
    for (int i = 0; i < 300; ++i) ms.push_back(random_rotation<T>(rng));
    for (LD pole : poles(c))
      for (LD off : pole_offsets())
        ms.push_back(exact_matrix<T>(EulerAngles<LD>{c, u(rng), pole + off, u(rng)}));
    for (const Mat3<T>& M : ms) {
      const EulerSolution<T> s = to_euler(M, c);
      worst = worse(worst, frobenius_ld(to_matrix(widen(s.angles)), M));
      worst = worse(worst, frobenius_ld(to_matrix(widen(s.alternate)), M));
    }
  }
  report<T>("matrix->euler->matrix Frobenius", worst / kEps<T>);
  EXPECT_LE(worst, tol<T>::roundtrip);
}

// Matrix -> quaternion (Shepperd): each component within 3 eps of the exact quaternion the
// matrix was rounded from (up to sign), generic, near identity and 180-degree rotations.
TYPED_TEST(GuaranteesAccuracy, MatrixToQuaternion) {
  using T = TypeParam;
  std::mt19937_64 rng(test_seed() + 2);
  std::normal_distribution<double> n;
  LD worst = 0;
  for (int i = 0; i < 30000; ++i) {
    LD w = n(rng), x = n(rng), y = n(rng), z = n(rng);
    if (i % 3 == 1) w = 0;                            // 180 degrees
    if (i % 3 == 2) x *= 1e-9, y *= 1e-9, z *= 1e-9;  // near identity
    const Quaternion<LD> q = Quaternion<LD>::from_wxyz(w, x, y, z).normalized();
    const Quaternion<T> got = to_quaternion(cast_matrix<T>(to_matrix(q)));
    worst = worse(worst, strict_quat_distance(got, q));
  }
  report<T>("matrix->quaternion max |component error|", worst / kEps<T>);
  EXPECT_LE(worst, 3 * kEps<T>);
}

// Quaternion -> matrix: entries within 3 eps of the long double formula of the same q, and
// the matrix orthogonal (max |M^T M - I|, |det - 1|) to 16 eps for a normalised q.
TYPED_TEST(GuaranteesAccuracy, QuaternionToMatrixOrthogonal) {
  using T = TypeParam;
  std::mt19937_64 rng(test_seed() + 3);
  std::normal_distribution<double> n;
  LD worst_entry = 0, worst_orth = 0;
  for (int i = 0; i < 100000; ++i) {
    // One draw per statement (argument order is unspecified): z, y, x, w as GCC 12 drew them.
    const T z = T(n(rng)), y = T(n(rng)), x = T(n(rng)), w = T(n(rng));
    const auto q = Quaternion<T>::from_wxyz(w, x, y, z).normalized();
    const Mat3<T> M = to_matrix(q);
    const Mat3<LD> ref = to_matrix(widen(q));
    for (std::size_t k = 0; k < 9; ++k)
      worst_entry = worse(worst_entry, std::abs(M.m[k] - ref.m[k]));
    worst_orth = worse(worst_orth, worse(orthogonality_ld(M), det_error_ld(M)));
  }
  report<T>("quaternion->matrix max |entry error|", worst_entry / kEps<T>);
  report<T>("quaternion->matrix orthogonality", worst_orth / kEps<T>);
  EXPECT_LE(worst_entry, 3 * kEps<T>);
  EXPECT_LE(worst_orth, 16 * kEps<T>);
}

// Euler -> quaternion: components within 3 eps of the long double product.
TYPED_TEST(GuaranteesAccuracy, EulerToQuaternion) {
  using T = TypeParam;
  std::mt19937_64 rng(test_seed() + 4);
  LD worst = 0;
  for (const Convention& c : all_conventions())
    for (int i = 0; i < 2000; ++i) {
      const EulerAngles<T> e = random_angles<T>(c, rng);
      worst = worse(worst, strict_quat_distance(to_quaternion(e), to_quaternion(widen(e))));
    }
  report<T>("euler->quaternion max |component error|", worst / kEps<T>);
  EXPECT_LE(worst, 3 * kEps<T>);
}

// Rotation vector -> quaternion within 3 eps of (cos t/2, sin(t/2)/t r) in long double, from
// |r| = 1e-12 to pi; quaternion -> rotation vector within 4 eps * max(1, |r|) of exact.
TYPED_TEST(GuaranteesAccuracy, RotationVector) {
  using T = TypeParam;
  std::mt19937_64 rng(test_seed() + 5);
  std::normal_distribution<double> n;
  std::uniform_real_distribution<double> logt(-12, 0.497);  // 10^0.497 = pi
  LD worst_q = 0, worst_r = 0;
  for (int i = 0; i < 30000; ++i) {
    const LD t = std::pow(10.0L, static_cast<LD>(logt(rng)));
    const LD ax = n(rng), ay = n(rng), az = n(rng), an = std::sqrt(ax * ax + ay * ay + az * az);
    const Vec3<T> r{
        {static_cast<T>(t * ax / an), static_cast<T>(t * ay / an), static_cast<T>(t * az / an)}};
    const LD tr = std::sqrt(static_cast<LD>(r[0]) * r[0] + static_cast<LD>(r[1]) * r[1] +
                            static_cast<LD>(r[2]) * r[2]);
    const LD k = std::sin(tr / 2) / tr;
    const auto ref = Quaternion<LD>::from_wxyz(std::cos(tr / 2), k * r[0], k * r[1], k * r[2]);
    const Quaternion<T> q = to_quaternion(RotationVector(r));
    worst_q = worse(worst_q, strict_quat_distance(q, ref));
    const Vec3<T> back = to_rotation_vector(q).vector();
    // exact rotation vector of the rounded q
    const Quaternion<LD> ql = widen(q).canonical();
    const LD vn = std::sqrt(ql.x() * ql.x() + ql.y() * ql.y() + ql.z() * ql.z());
    const LD ang = 2 * std::atan2(vn, ql.w());
    for (int j = 0; j < 3; ++j)
      worst_r = worse(worst_r, std::abs(back[j] - ang / vn * ql.vec()[j]) / std::fmax(1.0L, ang));
  }
  report<T>("rotvec->quaternion max |component error|", worst_q / kEps<T>);
  report<T>("quaternion->rotvec max |error| / max(1, angle)", worst_r / kEps<T>);
  EXPECT_LE(worst_q, 3 * kEps<T>);
  EXPECT_LE(worst_r, 4 * kEps<T>);
}

// Non-orthogonal input accepted by is_rotation: to_euler and to_quaternion reproduce it within
// roundtrip(T) + 4 * orthogonality_error (the gain the fuzz target fuzz_matrix also asserts).
// Measured gains about 1.9 (Euler) and 2.7 (quaternion); no rotation can do better than
// the distance from M to SO(3), about 1.5 * orthogonality_error at worst.
TYPED_TEST(GuaranteesAccuracy, NonOrthogonalInputGain) {
  using T = TypeParam;
  std::mt19937_64 rng(test_seed() + 6);
  std::uniform_real_distribution<double> u(-1, 1);
  const auto convs = all_conventions();
  LD gain_e = 0, gain_q = 0;
  int accepted = 0;
  for (int it = 0; it < 6000; ++it) {
    Mat3<T> R;
    if (it % 2 == 0) {
      R = random_rotation<T>(rng);
    } else {
      const Convention& c = convs[static_cast<std::size_t>(it % 24)];
      const LD off = pole_offsets()[static_cast<std::size_t>((it / 7) % 31)];
      R = exact_matrix<T>(EulerAngles<LD>{
          c, u(rng) * 3.14, poles(c)[static_cast<std::size_t>(it / 2 % 2)] + off, u(rng) * 3.14});
    }
    const int k = 1 + (it / 3) % (sizeof(T) >= 8 ? 14 : 5);
    const double eps = std::pow(10.0, -k);
    Mat3<T> M = R;
    for (T& v : M.m) v += static_cast<T>(eps * u(rng));
    const RotationCheck<T> chk = is_rotation(M);
    if (!chk) continue;
    ++accepted;
    const LD orth = worse(static_cast<LD>(chk.orthogonality_error), orthogonality_ld(M));
    for (const Convention& c : convs) {
      const EulerSolution<T> s = to_euler(M, c);
      for (const EulerAngles<T>& a : {s.angles, s.alternate}) {
        const LD err = frobenius_ld(to_matrix(widen(a)), M);
        if (err > tol<T>::roundtrip) gain_e = worse(gain_e, (err - tol<T>::roundtrip) / orth);
      }
    }
    const LD err = frobenius_ld(to_matrix(widen(to_quaternion(M))), M);
    if (err > tol<T>::roundtrip) gain_q = worse(gain_q, (err - tol<T>::roundtrip) / orth);
  }
  std::printf("[measured] non-orthogonal gain %s: euler %.3Lf, quaternion %.3Lf (%d accepted)\n",
              tname<T>(), gain_e, gain_q, accepted);
  EXPECT_GT(accepted, 1000);
  EXPECT_LE(gain_e, 4);
  EXPECT_LE(gain_q, 4);
}

// nearest_rotation of a rotation returns it to 16 eps (Frobenius).
TYPED_TEST(GuaranteesAccuracy, NearestRotationOfRotation) {
  using T = TypeParam;
  std::mt19937_64 rng(test_seed() + 7);
  LD worst = 0;
  for (int i = 0; i < 5000; ++i) {
    const Mat3<T> R = random_rotation<T>(rng);
    worst = worse(worst, frobenius_ld(nearest_rotation(R), R));
  }
  report<T>("nearest_rotation(R) - R Frobenius", worst / kEps<T>);
  EXPECT_LE(worst, 16 * kEps<T>);
}

}  // namespace
}  // namespace gimbal::test

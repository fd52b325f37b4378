// Batch functions against the scalar reference (gimbal/convert, called here element by element)
// on every dispatch target this CPU runs, forced one after the other: random input in all 24
// conventions, both quaternion orders, double and float; tails of every length 0..17; unaligned
// pointers; the near-singular sets; NaN propagation; thread counts; in-place use.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#include "gimbal/batch/batch.hpp"
#include "gimbal/convert/euler_continuity.hpp"
#include "gimbal/convert/euler_quaternion.hpp"
#include "gimbal/convert/euler_to_matrix.hpp"
#include "gimbal/convert/quaternion_matrix.hpp"
#include "gimbal/convert/rotation_check.hpp"
#include "gimbal_test/asserts.hpp"
#include "gimbal_test/batch.hpp"
#include "gimbal_test/support.hpp"

namespace gimbal::test {
namespace {

using batch::kBatchUlpBudget;
using batch::QuaternionOrder;

// The batch header's name and the core name are one type: code written against either compiles.
static_assert(std::is_same_v<batch::QuaternionOrder, gimbal::QuaternionOrder>);

constexpr QuaternionOrder kOrders[2] = {QuaternionOrder::wxyz, QuaternionOrder::xyzw};

const char* order_name(QuaternionOrder o) { return o == QuaternionOrder::wxyz ? "wxyz" : "xyzw"; }

/// Element i of an n x 9 array.
template <class T>
Mat3<T> matrix_at(const std::vector<T>& m, std::size_t i) {
  return Mat3<T>::from_row_major(m.data() + 9 * i);
}

/// Re-orders an n x 4 w x y z array into `o`.
template <class T>
std::vector<T> in_order(const std::vector<T>& wxyz, QuaternionOrder o) {
  if (o == QuaternionOrder::wxyz) return wxyz;
  std::vector<T> out(wxyz.size());
  for (std::size_t i = 0; i < wxyz.size() / 4; ++i)
    for (int k = 0; k < 4; ++k) out[4 * i + k] = wxyz[4 * i + (k + 1) % 4];
  return out;
}

template <class T>
EulerOptions<T> scalar_options(const batch::EulerBatchOptions& o) {
  EulerOptions<T> s;
  s.split = o.split;
  if (o.lock_tolerance) s.lock_tolerance = static_cast<T>(*o.lock_tolerance);
  return s;
}

/// Checks batch angles + flags against to_euler of each element's matrix.
template <class T, class MatrixOf>
void expect_euler_matches(const MatrixOf& matrix_of, std::size_t n, const Convention& conv,
                          const batch::EulerBatchOptions& o, const T* angles,
                          const std::uint8_t* flags, const std::string& what) {
  const EulerOptions<T> so = scalar_options<T>(o);
  int failures = 0;
  for (std::size_t i = 0; i < n && failures < 5; ++i) {
    const Mat3<T> m = matrix_of(i);
    const EulerSolution<T> s = to_euler(m, conv, so);
    const EulerAngles<T>& e = o.alternate ? s.alternate : s.angles;
    const T ref[3] = {e.first, e.second, e.third};
    bool ok = true;
    for (int k = 0; k < 3; ++k)
      ok = ok && angle_ulp_distance(angles[3 * i + k], ref[k]) <= kBatchUlpBudget;
    if (flags) ok = ok && flags[i] == (s.gimbal_lock ? 1 : 0);
    if (!ok) {
      ++failures;
      ADD_FAILURE() << what << " " << conv.name() << " element " << i << ": batch ("
                    << angles[3 * i] << ", " << angles[3 * i + 1] << ", " << angles[3 * i + 2]
                    << ") flag " << (flags ? int(flags[i]) : -1) << " vs scalar (" << ref[0] << ", "
                    << ref[1] << ", " << ref[2] << ") lock " << s.gimbal_lock;
    }
  }
}

template <class T>
void expect_entries_match(const T* got, const T* ref, std::size_t count, const std::string& what,
                          std::int64_t budget = kBatchUlpBudget) {
  int failures = 0;
  for (std::size_t k = 0; k < count && failures < 5; ++k)
    if (unit_ulp_distance(got[k], ref[k]) > budget) {
      ++failures;
      ADD_FAILURE() << what << " entry " << k << " (element " << k / 9 << " of 9, " << k / 4
                    << " of 4): batch " << got[k] << " vs scalar " << ref[k];
    }
}

template <class T>
void expect_bits_equal(const T* got, const T* ref, std::size_t count, const std::string& what) {
  int failures = 0;
  for (std::size_t k = 0; k < count && failures < 5; ++k)
    if (std::memcmp(got + k, ref + k, sizeof(T)) != 0 &&
        !(std::isnan(got[k]) && std::isnan(ref[k]))) {
      ++failures;
      ADD_FAILURE() << what << " value " << k << ": " << got[k] << " vs " << ref[k];
    }
}

// ---- one check per batch function, against the scalar reference ----

template <class T>
void check_matrix_to_euler(const std::vector<T>& m, std::size_t n, const Convention& conv,
                           batch::EulerBatchOptions o, const std::string& what) {
  std::vector<T> out(3 * n + 1, T(7));
  std::vector<std::uint8_t> flags(n + 1, 9);
  o.lock_flags = flags.data();
  EXPECT_EQ(batch::matrix_to_euler(m.data(), n, conv, out.data(), o), 0u) << what;
  expect_euler_matches<T>([&](std::size_t i) { return matrix_at(m, i); }, n, conv, o, out.data(),
                          flags.data(), what + " matrix_to_euler");
  EXPECT_EQ(out[3 * n], T(7)) << what << ": wrote past the end";
  EXPECT_EQ(flags[n], 9) << what << ": flag written past the end";
}

template <class T>
void check_quat_to_euler(const std::vector<T>& q_wxyz, std::size_t n, QuaternionOrder order,
                         const Convention& conv, batch::EulerBatchOptions o,
                         const std::string& what) {
  const std::vector<T> q = in_order(q_wxyz, order);
  std::vector<T> out(3 * n + 1, T(7));
  std::vector<std::uint8_t> flags(n + 1, 9);
  o.lock_flags = flags.data();
  EXPECT_EQ(batch::quaternion_to_euler(q.data(), n, order, conv, out.data(), o), 0u) << what;
  expect_euler_matches<T>(
      [&](std::size_t i) { return to_matrix(Quaternion<T>::from(order, q.data() + 4 * i)); }, n,
      conv, o, out.data(), flags.data(), what + " quaternion_to_euler " + order_name(order));
  EXPECT_EQ(out[3 * n], T(7)) << what;
}

template <class T>
void check_euler_to_matrix(const std::vector<T>& a, std::size_t n, const Convention& conv,
                           const std::string& what) {
  std::vector<T> out(9 * n + 1, T(7)), ref(9 * n);
  EXPECT_EQ(batch::euler_to_matrix(a.data(), n, conv, out.data()), 0u) << what;
  for (std::size_t i = 0; i < n; ++i)
    to_matrix(EulerAngles<T>::from(conv, a.data() + 3 * i)).to_row_major(ref.data() + 9 * i);
  expect_entries_match(out.data(), ref.data(), 9 * n, what + " euler_to_matrix " + conv.name());
  EXPECT_EQ(out[9 * n], T(7)) << what;
}

template <class T>
void check_euler_to_quaternion(const std::vector<T>& a, std::size_t n, const Convention& conv,
                               QuaternionOrder order, const std::string& what) {
  std::vector<T> out(4 * n + 1, T(7)), ref(4 * n);
  EXPECT_EQ(batch::euler_to_quaternion(a.data(), n, conv, order, out.data()), 0u) << what;
  for (std::size_t i = 0; i < n; ++i)
    to_quaternion(EulerAngles<T>::from(conv, a.data() + 3 * i)).store(order, ref.data() + 4 * i);
  expect_entries_match(out.data(), ref.data(), 4 * n,
                       what + " euler_to_quaternion " + conv.name() + " " + order_name(order));
  EXPECT_EQ(out[4 * n], T(7)) << what;
}

/// matrix -> quaternion: the scalar reference runs Shepperd's method in a wider type (long
/// double for double, double for float: quaternion_matrix.hpp), the kernels in the working
/// type, so they differ by the kernel's own rounding: within the budget in ulps of 1.
template <class T>
void check_matrix_to_quaternion(const std::vector<T>& m, std::size_t n, QuaternionOrder order,
                                const std::string& what) {
  std::vector<T> out(4 * n + 1, T(7)), ref(4 * n);
  EXPECT_EQ(batch::matrix_to_quaternion(m.data(), n, order, out.data()), 0u) << what;
  for (std::size_t i = 0; i < n; ++i)
    to_quaternion(matrix_at(m, i)).store(order, ref.data() + 4 * i);
  expect_entries_match(out.data(), ref.data(), 4 * n,
                       what + " matrix_to_quaternion " + order_name(order));
  EXPECT_EQ(out[4 * n], T(7)) << what;
}

template <class T>
void check_quat_to_matrix(const std::vector<T>& q_wxyz, std::size_t n, QuaternionOrder order,
                          const std::string& what) {
  const std::vector<T> q = in_order(q_wxyz, order);
  std::vector<T> out(9 * n + 1, T(7)), ref(9 * n);
  EXPECT_EQ(batch::quaternion_to_matrix(q.data(), n, order, out.data()), 0u) << what;
  for (std::size_t i = 0; i < n; ++i)
    to_matrix(Quaternion<T>::from(order, q.data() + 4 * i)).to_row_major(ref.data() + 9 * i);
  expect_bits_equal(out.data(), ref.data(), 9 * n,
                    what + " quaternion_to_matrix " + order_name(order));
  EXPECT_EQ(out[9 * n], T(7)) << what;
}

/// Every function, every convention and quaternion order, on n elements of random input.
template <class T>
void check_everything(std::mt19937_64& rng, std::size_t n, const std::string& what) {
  const auto m = random_matrices<T>(rng, n);
  const auto q = random_quats<T>(rng, n);
  const auto a = random_angles<T>(rng, n);
  for (const Convention& conv : all_conventions()) {
    batch::EulerBatchOptions o;
    check_matrix_to_euler(m, n, conv, o, what);
    o.alternate = true;
    o.split = LockSplit::first_zero;
    check_matrix_to_euler(m, n, conv, o, what + " alternate");
    check_euler_to_matrix(a, n, conv, what);
    for (QuaternionOrder order : kOrders) {
      check_quat_to_euler(q, n, order, conv, {}, what);
      check_euler_to_quaternion(a, n, conv, order, what);
    }
  }
  for (QuaternionOrder order : kOrders) {
    check_matrix_to_quaternion(m, n, order, what);
    check_quat_to_matrix(q, n, order, what);
  }
}

class BatchOnTarget : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override { ASSERT_TRUE(batch::force_target(GetParam())); }
  void TearDown() override { EXPECT_TRUE(batch::force_target("")); }
};

TEST_P(BatchOnTarget, ForcedTargetIsActive) { EXPECT_EQ(batch::active_target(), GetParam()); }

TEST_P(BatchOnTarget, RandomInputMatchesScalarInEveryConventionDouble) {
  std::mt19937_64 rng(test_seed());
  check_everything<double>(rng, 301, GetParam() + " double");
}

TEST_P(BatchOnTarget, RandomInputMatchesScalarInEveryConventionFloat) {
  std::mt19937_64 rng(test_seed() + 1);
  check_everything<float>(rng, 301, GetParam() + " float");
}

TEST_P(BatchOnTarget, TailsOfEveryLengthMatchScalar) {
  std::mt19937_64 rng(test_seed() + 2);
  for (std::size_t n = 0; n <= 17; ++n) {
    const std::string what = GetParam() + " n=" + std::to_string(n);
    const auto md = random_matrices<double>(rng, n);
    const auto mf = random_matrices<float>(rng, n);
    const auto qd = random_quats<double>(rng, n);
    const auto qf = random_quats<float>(rng, n);
    const auto ad = random_angles<double>(rng, n);
    const auto af = random_angles<float>(rng, n);
    for (const char* name : {"ZYX", "xyz", "ZXZ", "yzy"}) {
      const Convention conv = *Convention::parse(name);
      check_matrix_to_euler(md, n, conv, {}, what);
      check_matrix_to_euler(mf, n, conv, {}, what);
      check_quat_to_euler(qd, n, QuaternionOrder::xyzw, conv, {}, what);
      check_quat_to_euler(qf, n, QuaternionOrder::wxyz, conv, {}, what);
      check_euler_to_matrix(ad, n, conv, what);
      check_euler_to_matrix(af, n, conv, what);
      check_euler_to_quaternion(ad, n, conv, QuaternionOrder::wxyz, what);
      check_euler_to_quaternion(af, n, conv, QuaternionOrder::xyzw, what);
    }
    check_matrix_to_quaternion(md, n, QuaternionOrder::wxyz, what);
    check_matrix_to_quaternion(mf, n, QuaternionOrder::xyzw, what);
    check_quat_to_matrix(qd, n, QuaternionOrder::xyzw, what);
    check_quat_to_matrix(qf, n, QuaternionOrder::wxyz, what);
  }
}

/// Angles far outside (-pi, pi] (any finite value is valid input): SLEEF's and glibc's
/// argument reductions must agree to the same budget.
TEST_P(BatchOnTarget, LargeAnglesMatchScalar) {
  std::mt19937_64 rng(test_seed() + 9);
  const std::size_t n = 131;
  for (double range : {100.0, 1e5}) {
    const auto ad = random_angles<double>(rng, n, range);
    const auto af = random_angles<float>(rng, n, range);
    for (const char* name : {"ZYX", "zxz"}) {
      const Convention conv = *Convention::parse(name);
      const std::string what = GetParam() + " range " + std::to_string(range);
      check_euler_to_matrix(ad, n, conv, what);
      check_euler_to_matrix(af, n, conv, what);
      check_euler_to_quaternion(ad, n, conv, QuaternionOrder::wxyz, what);
      check_euler_to_quaternion(af, n, conv, QuaternionOrder::xyzw, what);
    }
  }
}

/// Input and output one element (8 or 4 bytes) off any vector alignment.
template <class T>
void check_unaligned(std::mt19937_64& rng, const std::string& what) {
  // Shifted by one value, the quaternions mix neighbours' components and are not unit: the
  // batch takes any input, and the scalar reference is called with the same numbers.
  const AllowPreconditionViolations on_purpose;
  const std::size_t n = 77;
  const Convention conv = *Convention::parse("YXZ");
  const auto m = random_matrices<T>(rng, n + 1);
  const auto q = random_quats<T>(rng, n + 1);
  const auto a = random_angles<T>(rng, n + 1);
  // Shift by one value: the data start 4 or 8 bytes past the vector's allocation.
  const std::vector<T> m1(m.begin() + 1, m.begin() + 1 + 9 * n);
  std::vector<T> buf(9 * n + 16);
  T* out = buf.data() + 1;
  EXPECT_EQ(batch::matrix_to_euler(m.data() + 1, n, conv, out), 0u) << what;
  for (std::size_t i = 0; i < n; ++i) {
    const auto e = to_euler(matrix_at(m1, i), conv).angles;
    EXPECT_LE(angle_ulp_distance(out[3 * i], e.first), kBatchUlpBudget) << what << " " << i;
    EXPECT_LE(angle_ulp_distance(out[3 * i + 1], e.second), kBatchUlpBudget) << what << " " << i;
    EXPECT_LE(angle_ulp_distance(out[3 * i + 2], e.third), kBatchUlpBudget) << what << " " << i;
  }
  EXPECT_EQ(batch::quaternion_to_matrix(q.data() + 1, n, QuaternionOrder::wxyz, out), 0u) << what;
  for (std::size_t i = 0; i < n; ++i) {
    const Mat3<T> r = to_matrix(Quaternion<T>::from(QuaternionOrder::wxyz, q.data() + 1 + 4 * i));
    for (int k = 0; k < 9; ++k) EXPECT_EQ(out[9 * i + k], r.m[k]) << what << " " << i;
  }
  EXPECT_EQ(batch::matrix_to_quaternion(m.data() + 1, n, QuaternionOrder::xyzw, out), 0u) << what;
  for (std::size_t i = 0; i < n; ++i) {
    const auto r = to_quaternion(matrix_at(m1, i)).to_xyzw();
    for (int k = 0; k < 4; ++k)
      EXPECT_LE(unit_ulp_distance(out[4 * i + k], r[k]), kBatchUlpBudget) << what << " " << i;
  }
  EXPECT_EQ(batch::euler_to_matrix(a.data() + 1, n, conv, out), 0u) << what;
  for (std::size_t i = 0; i < n; ++i) {
    const Mat3<T> r = to_matrix(EulerAngles<T>::from(conv, a.data() + 1 + 3 * i));
    for (int k = 0; k < 9; ++k)
      EXPECT_LE(unit_ulp_distance(out[9 * i + k], r.m[k]), kBatchUlpBudget) << what << " " << i;
  }
  EXPECT_EQ(batch::euler_to_quaternion(a.data() + 1, n, conv, QuaternionOrder::wxyz, out), 0u)
      << what;
  for (std::size_t i = 0; i < n; ++i) {
    const auto r = to_quaternion(EulerAngles<T>::from(conv, a.data() + 1 + 3 * i)).to_wxyz();
    for (int k = 0; k < 4; ++k)
      EXPECT_LE(unit_ulp_distance(out[4 * i + k], r[k]), kBatchUlpBudget) << what << " " << i;
  }
}

TEST_P(BatchOnTarget, UnalignedPointersMatchScalar) {
  std::mt19937_64 rng(test_seed() + 3);
  check_unaligned<double>(rng, GetParam() + " double");
  check_unaligned<float>(rng, GetParam() + " float");
}

/// Matrices at and near every pole (offsets 0, +-10^-k), random outer angles, rounded from
/// long double: the gimbal-lock flag must be the scalar's for every element, both splits.
template <class T>
void check_near_singular(std::mt19937_64& rng, const std::string& what) {
  std::uniform_real_distribution<double> u(-3.14159, 3.14159);
  for (const Convention& conv : all_conventions()) {
    std::vector<T> m;
    for (LD pole : poles(conv))
      for (LD off : pole_offsets())
        for (int rep = 0; rep < 3; ++rep) {
          const LD outer1 = rep == 0 ? 0.0L : static_cast<LD>(u(rng));
          const LD outer3 = rep == 1 ? 0.0L : static_cast<LD>(u(rng));
          const Mat3<T> r = exact_matrix<T>(EulerAngles<LD>{conv, outer1, pole + off, outer3});
          m.insert(m.end(), r.m.begin(), r.m.end());
        }
    const std::size_t n = m.size() / 9;
    batch::EulerBatchOptions o;
    check_matrix_to_euler(m, n, conv, o, what + " near-singular");
    o.split = LockSplit::first_zero;
    check_matrix_to_euler(m, n, conv, o, what + " near-singular first_zero");
    o.alternate = true;
    check_matrix_to_euler(m, n, conv, o, what + " near-singular alternate");
    o = {};
    o.lock_tolerance = 1e-6;  // a caller's wider tolerance takes the same decision too
    check_matrix_to_euler(m, n, conv, o, what + " near-singular tol 1e-6");
    // The same rotations as quaternions.
    std::vector<T> q;
    for (std::size_t i = 0; i < n; ++i) {
      const auto w = to_quaternion(matrix_at(m, i)).to_wxyz();
      q.insert(q.end(), w.begin(), w.end());
    }
    check_quat_to_euler(q, n, QuaternionOrder::wxyz, conv, {}, what + " near-singular");
  }
}

TEST_P(BatchOnTarget, NearSingularSetsTakeTheScalarLockDecision) {
  std::mt19937_64 rng(test_seed() + 4);
  check_near_singular<double>(rng, GetParam() + " double");
  check_near_singular<float>(rng, GetParam() + " float");
}

/// Identity, 180-degree rotations about each axis and the diagonals: Shepperd's other cases.
TEST_P(BatchOnTarget, SpecialRotationsMatchScalar) {
  std::vector<double> m;
  const auto add = [&](const Mat3<double>& r) { m.insert(m.end(), r.m.begin(), r.m.end()); };
  add(Mat3<double>::identity());
  add(Mat3<double>::from_rows(1, 0, 0, 0, -1, 0, 0, 0, -1));
  add(Mat3<double>::from_rows(-1, 0, 0, 0, 1, 0, 0, 0, -1));
  add(Mat3<double>::from_rows(-1, 0, 0, 0, -1, 0, 0, 0, 1));
  add(Mat3<double>::from_rows(0, 1, 0, 1, 0, 0, 0, 0, -1));
  add(Mat3<double>::from_rows(0, 0, 1, 0, -1, 0, 1, 0, 0));
  add(Mat3<double>::from_rows(-1, 0, 0, 0, 0, 1, 0, 1, 0));
  while (m.size() < 9 * 16) add(Mat3<double>::from_rows(0, -1, 0, 1, 0, 0, 0, 0, 1));
  const std::size_t n = m.size() / 9;
  for (const Convention& conv : all_conventions())
    check_matrix_to_euler(m, n, conv, {}, GetParam());
  check_matrix_to_quaternion(m, n, QuaternionOrder::wxyz, GetParam());
}

/// A NaN (or Inf) in any input value of element k makes all of element k's outputs NaN (and
/// its lock flag 0) and leaves every other element exactly as without it; the function then
/// returns 1 (one element with non-finite output), 0 for the clean input.
template <class T>
void check_nan_is_element_local(std::mt19937_64& rng, const std::string& what) {
  const std::size_t n = 37;
  const Convention conv = *Convention::parse("zxy");
  const auto m = random_matrices<T>(rng, n);
  const auto q = random_quats<T>(rng, n);
  const auto a = random_angles<T>(rng, n);
  const T bad_values[2] = {std::numeric_limits<T>::quiet_NaN(), std::numeric_limits<T>::infinity()};
  auto check = [&](const std::vector<T>& in, int width, int out_width, auto run, const char* fn) {
    std::vector<T> clean(out_width * n);
    std::vector<std::uint8_t> clean_flags(n);
    EXPECT_EQ(run(in.data(), clean.data(), clean_flags.data()), 0u) << what << " " << fn;
    for (std::size_t k : {std::size_t{0}, std::size_t{5}, std::size_t{17}, n - 1})
      for (int j = 0; j < width; ++j)
        for (T bad : bad_values) {
          std::vector<T> dirty = in;
          dirty[width * k + j] = bad;
          std::vector<T> out(out_width * n);
          std::vector<std::uint8_t> flags(n, 9);
          EXPECT_EQ(run(dirty.data(), out.data(), flags.data()), 1u)
              << what << " " << fn << " element " << k << " input " << j;
          for (std::size_t i = 0; i < n; ++i)
            for (int c = 0; c < out_width; ++c) {
              const T v = out[out_width * i + c];
              if (i == k)
                EXPECT_TRUE(std::isnan(v))
                    << what << " " << fn << " element " << k << " input " << j;
              else
                EXPECT_EQ(v, clean[out_width * i + c]) << what << " " << fn << " neighbour " << i;
            }
          EXPECT_EQ(flags[k], 0) << what << " " << fn;
        }
  };
  check(
      m, 9, 3,
      [&](const T* in, T* out, std::uint8_t* f) {
        batch::EulerBatchOptions o;
        o.lock_flags = f;
        return batch::matrix_to_euler(in, n, conv, out, o);
      },
      "matrix_to_euler");
  check(
      q, 4, 3,
      [&](const T* in, T* out, std::uint8_t* f) {
        batch::EulerBatchOptions o;
        o.lock_flags = f;
        return batch::quaternion_to_euler(in, n, QuaternionOrder::wxyz, conv, out, o);
      },
      "quaternion_to_euler");
  check(
      m, 9, 4,
      [&](const T* in, T* out, std::uint8_t* f) {
        f[0] = 0;
        f[5] = 0;
        f[17] = 0;
        f[n - 1] = 0;
        return batch::matrix_to_quaternion(in, n, QuaternionOrder::wxyz, out);
      },
      "matrix_to_quaternion");
  check(
      q, 4, 9,
      [&](const T* in, T* out, std::uint8_t* f) {
        f[0] = 0;
        f[5] = 0;
        f[17] = 0;
        f[n - 1] = 0;
        return batch::quaternion_to_matrix(in, n, QuaternionOrder::xyzw, out);
      },
      "quaternion_to_matrix");
  check(
      a, 3, 9,
      [&](const T* in, T* out, std::uint8_t* f) {
        f[0] = 0;
        f[5] = 0;
        f[17] = 0;
        f[n - 1] = 0;
        return batch::euler_to_matrix(in, n, conv, out);
      },
      "euler_to_matrix");
  check(
      a, 3, 4,
      [&](const T* in, T* out, std::uint8_t* f) {
        f[0] = 0;
        f[5] = 0;
        f[17] = 0;
        f[n - 1] = 0;
        return batch::euler_to_quaternion(in, n, conv, QuaternionOrder::xyzw, out);
      },
      "euler_to_quaternion");
}

TEST_P(BatchOnTarget, NanAndInfAreElementLocal) {
  std::mt19937_64 rng(test_seed() + 5);
  check_nan_is_element_local<double>(rng, GetParam() + " double");
  check_nan_is_element_local<float>(rng, GetParam() + " float");
}

/// Number of elements (rows of `width`) of `out` holding a NaN or Inf: the ground truth for the
/// count the batch functions return, found by scanning here.
template <class T>
std::size_t scan_nonfinite(const std::vector<T>& out, std::size_t width) {
  std::size_t count = 0;
  for (std::size_t i = 0; i < out.size() / width; ++i) {
    bool bad = false;
    for (std::size_t k = 0; k < width; ++k) bad = bad || !std::isfinite(out[width * i + k]);
    count += bad ? 1 : 0;
  }
  return count;
}

/// The returned count equals the number of elements with a non-finite output, on the SIMD
/// lanes and the scalar tails, for every thread count and in continuity mode: a few hundred
/// elements spoiled with NaN, Inf, or finite entries near the largest number (which overflow
/// in some conversions and not in others), scattered over an array long enough for threads.
template <class T>
void check_nonfinite_count(std::mt19937_64& rng, const std::string& what) {
  const std::size_t n = 3 * 16384 + 37;
  const Convention conv = *Convention::parse("YXY");
  auto m = random_matrices<T>(rng, n);
  auto q = random_quats<T>(rng, n);
  auto a = random_angles<T>(rng, n);
  const T spoil[3] = {std::numeric_limits<T>::quiet_NaN(), -std::numeric_limits<T>::infinity(),
                      std::numeric_limits<T>::max() / 2};
  std::uniform_int_distribution<std::size_t> pick(0, n - 1);
  std::size_t spoiled = 0;
  for (int s = 0; s < 300; ++s) {
    const std::size_t i = s < 3 ? n - 1 - static_cast<std::size_t>(s) : pick(rng);  // tail too
    const T v = spoil[s % 3];
    m[9 * i + static_cast<std::size_t>(s) % 9] = v;
    q[4 * i + static_cast<std::size_t>(s) % 4] = v;
    a[3 * i + static_cast<std::size_t>(s) % 3] = v;
    ++spoiled;
  }
  for (unsigned threads : {1u, 2u, 3u}) {
    const std::string w = what + " threads=" + std::to_string(threads);
    std::vector<T> e(3 * n), qe(3 * n), mm(9 * n), qq(4 * n), qm(9 * n), eq(4 * n);
    batch::EulerBatchOptions o;
    o.threads = threads;
    // Each call first, then the scan (inside one EXPECT_EQ the order would be unspecified).
    const std::size_t ce = batch::matrix_to_euler(m.data(), n, conv, e.data(), o);
    const std::size_t cqe =
        batch::quaternion_to_euler(q.data(), n, QuaternionOrder::xyzw, conv, qe.data(), o);
    const std::size_t cmm = batch::euler_to_matrix(a.data(), n, conv, mm.data(), o);
    const std::size_t cqq =
        batch::matrix_to_quaternion(m.data(), n, QuaternionOrder::wxyz, qq.data(), o);
    const std::size_t cqm =
        batch::quaternion_to_matrix(q.data(), n, QuaternionOrder::wxyz, qm.data(), o);
    const std::size_t ceq =
        batch::euler_to_quaternion(a.data(), n, conv, QuaternionOrder::xyzw, eq.data(), o);
    EXPECT_EQ(ce, scan_nonfinite(e, 3)) << w << " matrix_to_euler";
    EXPECT_EQ(cqe, scan_nonfinite(qe, 3)) << w << " quaternion_to_euler";
    EXPECT_EQ(cmm, scan_nonfinite(mm, 9)) << w << " euler_to_matrix";
    EXPECT_EQ(cqq, scan_nonfinite(qq, 4)) << w << " matrix_to_quaternion";
    EXPECT_EQ(cqm, scan_nonfinite(qm, 9)) << w << " quaternion_to_matrix";
    EXPECT_EQ(ceq, scan_nonfinite(eq, 4)) << w << " euler_to_quaternion";
    // At least the elements spoiled with NaN or Inf (2 in 3; a few picks may coincide).
    EXPECT_GE(ce, 2 * spoiled / 3 - 3) << w;
    EXPECT_GE(cmm, 2 * spoiled / 3 - 3) << w;
  }
  for (const std::vector<T>* in : {&m, &q}) {
    std::vector<T> e(3 * n);
    batch::EulerBatchOptions o;
    o.continuous = true;
    const std::size_t c = in == &m ? batch::matrix_to_euler(m.data(), n, conv, e.data(), o)
                                   : batch::quaternion_to_euler(q.data(), n, QuaternionOrder::wxyz,
                                                                conv, e.data(), o);
    EXPECT_EQ(c, scan_nonfinite(e, 3)) << what << " continuous " << (in == &m ? "matrix" : "quat");
  }
}

TEST_P(BatchOnTarget, ReturnedCountIsTheNonFiniteOutputs) {
  std::mt19937_64 rng(test_seed() + 12);
  check_nonfinite_count<double>(rng, GetParam() + " double");
  check_nonfinite_count<float>(rng, GetParam() + " float");
}

/// Threads split the array into chunks; the bits must not depend on how many.
template <class T>
void check_thread_counts(std::mt19937_64& rng, const std::string& what) {
  const std::size_t n = 3 * 16384 + 37;  // enough for three threads to be used
  const Convention conv = *Convention::parse("XZY");
  const auto m = random_matrices<T>(rng, n);
  const auto q = random_quats<T>(rng, n);
  const auto a = random_angles<T>(rng, n);
  std::vector<T> ref_e, ref_m, ref_q, ref_qm, ref_eq, ref_qe;
  std::vector<std::uint8_t> ref_flags;
  for (unsigned threads : {1u, 2u, 3u}) {
    std::vector<T> e(3 * n), mm(9 * n), qq(4 * n), qm(9 * n), eq(4 * n), qe(3 * n);
    std::vector<std::uint8_t> flags(n);
    batch::EulerBatchOptions o;
    o.threads = threads;
    o.lock_flags = flags.data();
    const std::string w = what + " threads=" + std::to_string(threads);
    EXPECT_EQ(batch::matrix_to_euler(m.data(), n, conv, e.data(), o), 0u) << w;
    EXPECT_EQ(batch::quaternion_to_euler(q.data(), n, QuaternionOrder::wxyz, conv, qe.data(), o),
              0u)
        << w;
    EXPECT_EQ(batch::euler_to_matrix(a.data(), n, conv, mm.data(), o), 0u) << w;
    EXPECT_EQ(batch::matrix_to_quaternion(m.data(), n, QuaternionOrder::xyzw, qq.data(), o), 0u)
        << w;
    EXPECT_EQ(batch::quaternion_to_matrix(q.data(), n, QuaternionOrder::wxyz, qm.data(), o), 0u)
        << w;
    EXPECT_EQ(batch::euler_to_quaternion(a.data(), n, conv, QuaternionOrder::wxyz, eq.data(), o),
              0u)
        << w;
    if (threads == 1) {
      ref_e = e;
      ref_m = mm;
      ref_q = qq;
      ref_qm = qm;
      ref_eq = eq;
      ref_qe = qe;
      ref_flags = flags;
      continue;
    }
    expect_bits_equal(e.data(), ref_e.data(), e.size(), w + " matrix_to_euler");
    expect_bits_equal(qe.data(), ref_qe.data(), qe.size(), w + " quaternion_to_euler");
    expect_bits_equal(mm.data(), ref_m.data(), mm.size(), w + " euler_to_matrix");
    expect_bits_equal(qq.data(), ref_q.data(), qq.size(), w + " matrix_to_quaternion");
    expect_bits_equal(qm.data(), ref_qm.data(), qm.size(), w + " quaternion_to_matrix");
    expect_bits_equal(eq.data(), ref_eq.data(), eq.size(), w + " euler_to_quaternion");
    EXPECT_EQ(flags, ref_flags) << w;
  }
}

TEST_P(BatchOnTarget, ThreadCountsGiveIdenticalBits) {
  std::mt19937_64 rng(test_seed() + 6);
  check_thread_counts<double>(rng, GetParam() + " double");
  check_thread_counts<float>(rng, GetParam() + " float");
}

/// Output over input where batch.hpp allows it: the same values as out of place.
template <class T>
void check_in_place(std::mt19937_64& rng, const std::string& what) {
  const std::size_t n = 53;
  const Convention conv = *Convention::parse("ZYZ");
  const auto m = random_matrices<T>(rng, n);
  const auto q = random_quats<T>(rng, n);
  for (unsigned threads : {1u, 3u}) {
    batch::EulerBatchOptions o;
    o.threads = threads;
    std::vector<T> ref(3 * n), buf = m;
    EXPECT_EQ(batch::matrix_to_euler(m.data(), n, conv, ref.data(), o), 0u) << what;
    EXPECT_EQ(batch::matrix_to_euler(buf.data(), n, conv, buf.data(), o), 0u) << what;
    expect_bits_equal(buf.data(), ref.data(), ref.size(), what + " matrix_to_euler in place");
    std::vector<T> refq(4 * n), bufq = m;
    EXPECT_EQ(batch::matrix_to_quaternion(m.data(), n, QuaternionOrder::wxyz, refq.data(), o), 0u)
        << what;
    EXPECT_EQ(batch::matrix_to_quaternion(bufq.data(), n, QuaternionOrder::wxyz, bufq.data(), o),
              0u)
        << what;
    expect_bits_equal(bufq.data(), refq.data(), refq.size(),
                      what + " matrix_to_quaternion in place");
    std::vector<T> refe(3 * n), bufe = q;
    EXPECT_EQ(batch::quaternion_to_euler(q.data(), n, QuaternionOrder::xyzw, conv, refe.data(), o),
              0u)
        << what;
    EXPECT_EQ(
        batch::quaternion_to_euler(bufe.data(), n, QuaternionOrder::xyzw, conv, bufe.data(), o), 0u)
        << what;
    expect_bits_equal(bufe.data(), refe.data(), refe.size(),
                      what + " quaternion_to_euler in place");
  }
}

TEST_P(BatchOnTarget, InPlaceEqualsOutOfPlace) {
  std::mt19937_64 rng(test_seed() + 7);
  check_in_place<double>(rng, GetParam() + " double");
  check_in_place<float>(rng, GetParam() + " float");
}

/// Continuity mode equals the sequential to_euler_nearest chain written out here.
TEST_P(BatchOnTarget, ContinuityFollowsNearestChain) {
  // A slowly turning sequence that crosses +-pi in yaw and passes near gimbal lock.
  const std::size_t n = 400;
  const Convention conv = Convention::zyx_intrinsic();
  std::vector<double> m;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / n;
    const Mat3<double> r =
        to_matrix(EulerAnglesd{conv, 2.5 + 2.0 * t, 1.5 * std::sin(6 * t), 0.3 * t});
    m.insert(m.end(), r.m.begin(), r.m.end());
  }
  const double previous[3] = {2.4, 0.0, 0.0};
  batch::EulerBatchOptions o;
  o.continuous = true;
  o.previous = previous;
  std::vector<double> out(3 * n);
  ASSERT_EQ(batch::matrix_to_euler(m.data(), n, conv, out.data(), o), 0u);
  EulerAnglesd prev{conv, previous[0], previous[1], previous[2]};
  for (std::size_t i = 0; i < n; ++i) {
    const EulerAnglesd e = to_euler_nearest(matrix_at(m, i), prev);
    EXPECT_EQ(out[3 * i], e.first) << i;
    EXPECT_EQ(out[3 * i + 1], e.second) << i;
    EXPECT_EQ(out[3 * i + 2], e.third) << i;
    prev = e;
  }
  // The series is continuous: no step near 2 pi.
  for (std::size_t i = 1; i < n; ++i) EXPECT_LT(std::fabs(out[3 * i] - out[3 * i - 3]), 0.5) << i;
}

/// Batch round trip matrix -> angles -> matrix holds the scalar tolerance (a property of the
/// composition, not a comparison with the scalar path).
TEST_P(BatchOnTarget, RoundTripThroughBatchKeepsTheMatrix) {
  std::mt19937_64 rng(test_seed() + 8);
  const std::size_t n = 203;
  const auto m = random_matrices<double>(rng, n);
  for (const Convention& conv : all_conventions()) {
    std::vector<double> e(3 * n), back(9 * n);
    EXPECT_EQ(batch::matrix_to_euler(m.data(), n, conv, e.data()), 0u) << conv.name();
    EXPECT_EQ(batch::euler_to_matrix(e.data(), n, conv, back.data()), 0u) << conv.name();
    for (std::size_t i = 0; i < n; ++i)
      EXPECT_SAME_MATRIX(matrix_at(back, i), matrix_at(m, i), tol<double>::roundtrip)
          << conv.name() << " " << i;
  }
}

/// unit_tolerance: elements with | |q|^2 - 1 | within it equal the scalar to_euler(q) within
/// the budget (to_matrix(q) exactly); zero, non-finite and non-unit quaternions give NaN for
/// that element only and are counted, on the SIMD lanes and the scalar tail alike (n = 37
/// leaves a tail on every target); in quaternion_to_euler and in quaternion_to_matrix.
template <class T>
void check_unit_tolerance(std::mt19937_64& rng, const std::string& what) {
  const AllowPreconditionViolations on_purpose;  // zero and non-unit quaternions, on purpose
  const std::size_t n = 37;
  std::vector<T> q = random_quats<T>(rng, n);
  const T tol = 8 * std::numeric_limits<T>::epsilon();
  for (int k = 0; k < 4; ++k) {
    q[4 * 3 + k] = 0;
    q[4 * 20 + k] *= T(1) + T(16) * std::numeric_limits<T>::epsilon();  // just outside
    q[4 * 36 + k] *= T(2);
  }
  q[4 * 9 + 2] = std::numeric_limits<T>::quiet_NaN();
  const std::size_t bad[] = {3, 9, 20, 36};
  for (const Convention& conv : {Convention::zyx_intrinsic(), *Convention::parse("zxz")}) {
    std::vector<T> out(3 * n);
    batch::EulerBatchOptions o;
    o.unit_tolerance = static_cast<double>(tol);
    EXPECT_EQ(batch::quaternion_to_euler(q.data(), n, QuaternionOrder::wxyz, conv, out.data(), o),
              std::size(bad))
        << what;
    for (std::size_t i = 0; i < n; ++i) {
      const bool is_bad = std::find(std::begin(bad), std::end(bad), i) != std::end(bad);
      if (is_bad) {
        for (int k = 0; k < 3; ++k)
          EXPECT_TRUE(std::isnan(out[3 * i + k])) << what << " element " << i;
        continue;
      }
      const EulerAngles<T> e =
          to_euler(Quaternion<T>::from(QuaternionOrder::wxyz, q.data() + 4 * i), conv).angles;
      EXPECT_LE(angle_ulp_distance(out[3 * i], e.first), kBatchUlpBudget) << what << " " << i;
      EXPECT_LE(angle_ulp_distance(out[3 * i + 1], e.second), kBatchUlpBudget) << what << " " << i;
      EXPECT_LE(angle_ulp_distance(out[3 * i + 2], e.third), kBatchUlpBudget) << what << " " << i;
    }
  }
  // quaternion_to_matrix takes the same tolerance: the same elements NaN and counted, the others
  // bit for bit the scalar to_matrix(q) (the kernel repeats its operations exactly).
  std::vector<T> m(9 * n);
  batch::BatchOptions o_unit;
  o_unit.unit_tolerance = static_cast<double>(tol);
  EXPECT_EQ(batch::quaternion_to_matrix(q.data(), n, QuaternionOrder::wxyz, m.data(), o_unit),
            std::size(bad))
      << what << " quaternion_to_matrix";
  for (std::size_t i = 0; i < n; ++i) {
    const bool is_bad = std::find(std::begin(bad), std::end(bad), i) != std::end(bad);
    const Mat3<T> ref = to_matrix(Quaternion<T>::from(QuaternionOrder::wxyz, q.data() + 4 * i));
    for (int k = 0; k < 9; ++k) {
      if (is_bad)
        EXPECT_TRUE(std::isnan(m[9 * i + k])) << what << " quaternion_to_matrix element " << i;
      else
        EXPECT_EQ(m[9 * i + k], ref.m[k]) << what << " quaternion_to_matrix element " << i;
    }
  }
  // Off (the default): every finite quaternion is converted by the formula as it is (the zero
  // one included, to the identity): only the NaN element is non-finite.
  EXPECT_EQ(batch::quaternion_to_matrix(q.data(), n, QuaternionOrder::wxyz, m.data()), 1u) << what;
}

/// rotation_tolerance: an element is refused (all NaN, counted) exactly when
/// is_rotation(M, tol) fails or det M <= 0, on the SIMD lanes and the scalar tail alike; the
/// others are bit for bit the output without the check. The set holds random rotations,
/// perturbations whose orthogonality error sits just below and just above the tolerance (the
/// kernels repeat is_rotation's operations, so even those must agree), reflections, a singular
/// and a zero matrix, a NaN; with a tolerance >= 1 a reflection passes is_rotation but is
/// still refused by det <= 0. In matrix_to_euler (also in continuity mode) and
/// matrix_to_quaternion.
template <class T>
void check_rotation_tolerance(std::mt19937_64& rng, const std::string& what) {
  const std::size_t n = 3 * 16 + 11;  // a tail on every target
  std::vector<T> m = random_matrices<T>(rng, n);
  const T tol = kInputTolerance<T>;
  std::normal_distribution<double> g;
  // Element i = 1 + 2k: perturbed so that its error is tol * factor[k], scaled from a first
  // measurement (the error is close to linear in the perturbation's size).
  const double factors[] = {0.5, 0.999, 0.99999, 1.00001, 1.001, 2.0, 1e3};
  for (std::size_t k = 0; k < std::size(factors); ++k) {
    const std::size_t i = 1 + 2 * k;
    Mat3<T> e;
    for (T& v : e.m) v = static_cast<T>(g(rng));
    const Mat3<T> r = matrix_at(m, i);
    const T err = is_rotation(r + tol * e, tol).orthogonality_error;
    const T s = static_cast<T>(tol * factors[k] / static_cast<double>(err)) * tol;
    (r + s * e).to_row_major(m.data() + 9 * i);
  }
  (T(-1) * matrix_at(m, 20)).to_row_major(m.data() + 9 * 20);  // reflection, det -1
  Mat3<T> singular = matrix_at(m, 21);
  for (int c = 0; c < 3; ++c) singular(c, 2) = singular(c, 1);
  singular.to_row_major(m.data() + 9 * 21);
  Mat3<T>{}.to_row_major(m.data() + 9 * 22);                           // zero
  (T(-1) * matrix_at(m, n - 1)).to_row_major(m.data() + 9 * (n - 1));  // reflection in the tail
  m[9 * (n - 3) + 4] = std::numeric_limits<T>::quiet_NaN();
  const Convention conv = *Convention::parse("XYX");
  for (const T t : {tol, T(2.5)}) {
    const std::string w = what + " tol " + std::to_string(t);
    std::vector<bool> refused(n);
    std::size_t expected = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const RotationCheck<T> c = is_rotation(matrix_at(m, i), t);
      refused[i] = !c || !(c.determinant > 0);
      expected += refused[i] ? 1 : 0;
    }
    EXPECT_GE(expected, t == tol ? 8u : 3u) << w << ": the set lost its bad elements";
    EXPECT_LE(expected, n - 40) << w;
    batch::EulerBatchOptions checked;
    checked.rotation_tolerance = static_cast<double>(t);
    batch::EulerBatchOptions continuous = checked;
    continuous.continuous = true;
    std::vector<T> e_ref(3 * n), e(3 * n), e_cont(3 * n), q_ref(4 * n), q(4 * n);
    static_cast<void>(batch::matrix_to_euler(m.data(), n, conv, e_ref.data()));
    static_cast<void>(
        batch::matrix_to_quaternion(m.data(), n, QuaternionOrder::xyzw, q_ref.data()));
    EXPECT_EQ(batch::matrix_to_euler(m.data(), n, conv, e.data(), checked), expected) << w;
    EXPECT_EQ(batch::matrix_to_euler(m.data(), n, conv, e_cont.data(), continuous), expected) << w;
    EXPECT_EQ(batch::matrix_to_quaternion(m.data(), n, QuaternionOrder::xyzw, q.data(), checked),
              expected)
        << w;
    for (std::size_t i = 0; i < n; ++i) {
      const std::string wi = w + " element " + std::to_string(i);
      if (refused[i]) {
        for (int k = 0; k < 3; ++k) EXPECT_TRUE(std::isnan(e[3 * i + k])) << wi;
        for (int k = 0; k < 3; ++k) EXPECT_TRUE(std::isnan(e_cont[3 * i + k])) << wi;
        for (int k = 0; k < 4; ++k) EXPECT_TRUE(std::isnan(q[4 * i + k])) << wi;
      } else {
        expect_bits_equal(e.data() + 3 * i, e_ref.data() + 3 * i, 3, wi + " matrix_to_euler");
        expect_bits_equal(q.data() + 4 * i, q_ref.data() + 4 * i, 4, wi + " matrix_to_quaternion");
        for (int k = 0; k < 3; ++k) EXPECT_TRUE(std::isfinite(e_cont[3 * i + k])) << wi;
      }
    }
  }
}

TEST_P(BatchOnTarget, RotationToleranceRefusesWhatIsRotationRefuses) {
  std::mt19937_64 rng(test_seed() + 13);
  check_rotation_tolerance<double>(rng, GetParam() + " double");
  check_rotation_tolerance<float>(rng, GetParam() + " float");
}

TEST_P(BatchOnTarget, UnitToleranceMarksNonUnitQuaternionsNaN) {
  std::mt19937_64 rng(test_seed() + 11);
  check_unit_tolerance<double>(rng, GetParam() + " double");
  check_unit_tolerance<float>(rng, GetParam() + " float");
}

INSTANTIATE_TEST_SUITE_P(Targets, BatchOnTarget, ::testing::ValuesIn(batch::available_targets()),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });

}  // namespace
}  // namespace gimbal::test

// The batch API keeps the scalar policy element by element: for NaN, Inf, subnormal, huge,
// non-orthogonal, reflected, zero and non-unit input, each batch output element is NaN where
// the scalar one is, else within kBatchUlpBudget ulp of it, and a bad element does not change
// its neighbours (docs/guarantees.md, "Batch"). Run on every SIMD target the CPU offers.

#include <cstdint>
#include <string>
#include <vector>

#include "gimbal/batch/batch.hpp"
#include "gimbal_test/asserts.hpp"
#include "guarantees_common.hpp"

namespace gimbal::test {
namespace {

template <class T>
class GuaranteesBatch : public ::testing::Test {};
TYPED_TEST_SUITE(GuaranteesBatch, ScalarTypes, ScalarName);

template <class T>
std::vector<Mat3<T>> special_matrices() {
  std::mt19937_64 rng(test_seed());
  std::vector<Mat3<T>> out;
  for (std::size_t k = 0; k < 9; k += 4) {
    out.push_back(identity_with(k, kNaN<T>));
    out.push_back(identity_with(k, kInf<T>));
    out.push_back(identity_with(k, -kInf<T>));
  }
  const T d = std::numeric_limits<T>::denorm_min() * T(3);
  out.push_back(Mat3<T>::from_rows(1, -d, 0, d, 1, 0, 0, 0, 1));
  out.push_back(T(2) * Mat3<T>::identity());
  out.push_back(Mat3<T>::from_rows(-1, 0, 0, 0, 1, 0, 0, 0, 1));
  out.push_back(Mat3<T>{});
  out.push_back(Mat3<T>::from_rows(0, 0, 1, 0, 1, 0, -1, 0, 0));  // ZYX gimbal lock
  for (int i = 0; i < 4; ++i) out.push_back(random_rotation<T>(rng));
  return out;
}

template <class T>
std::vector<std::array<T, 3>> special_angles() {
  const T big = sizeof(T) >= 8 ? T(1e300) : T(1e38f);
  const T d = std::numeric_limits<T>::denorm_min();
  return {{kNaN<T>, T(0.1), T(0.2)},
          {T(0.1), kInf<T>, T(0.2)},
          {T(0.3), T(0.1), -kInf<T>},
          {big, -big, big / T(3)},
          {d, -d, d},
          {T(0.3), T(-0.2), T(1.1)},
          {kPi<T>, -kPi<T>, T(0)}};
}

template <class T>
std::vector<Quaternion<T>> special_quaternions() {
  return {
      Quaternion<T>::from_wxyz(0, 0, 0, 0),       Quaternion<T>::from_wxyz(2, 0, 0, 0),
      Quaternion<T>::from_wxyz(1, 1, 1, 1),       Quaternion<T>::from_wxyz(kNaN<T>, 0, 0, 1),
      Quaternion<T>::from_wxyz(0, kInf<T>, 0, 0), Quaternion<T>::from_wxyz(T(0.6), 0, T(0.8), 0)};
}

// The batch rule (docs/batch.md): an element with a NaN or Inf among its inputs gets NaN in
// every output; the scalar functions propagate NaN only into the entries that depend on it.
// So: where the scalar element has any NaN, every batch value of that element is NaN; else
// each value is within the ulp budget.
template <class T>
void expect_same(const std::vector<T>& batch, const std::vector<T>& scalar, std::size_t width,
                 const std::string& what) {
  ASSERT_EQ(batch.size(), scalar.size());
  for (std::size_t e = 0; e < batch.size() / width; ++e) {
    bool scalar_nan = false;
    for (std::size_t k = 0; k < width; ++k) scalar_nan |= std::isnan(scalar[e * width + k]);
    for (std::size_t k = 0; k < width; ++k) {
      const std::size_t i = e * width + k;
      if (scalar_nan) {
        EXPECT_TRUE(std::isnan(batch[i])) << what << " element " << e << " value " << k;
      } else {
        ASSERT_FALSE(std::isnan(batch[i])) << what << " element " << e << " value " << k;
        EXPECT_LE(ulp_distance(batch[i], scalar[i]), batch::kBatchUlpBudget)
            << what << " element " << e;
      }
    }
  }
}

// The returned non-finite counts are ignored here: the values are the subject, and
// tests/batch checks every count against a scan of the output.
template <class T>
void run_all(const std::string& target) {
  // The scalar reference is called with the same zero and non-unit quaternions the batch
  // takes; GIMBAL_ASSERT reports them there, and what the scalar returns is the subject.
  const AllowPreconditionViolations on_purpose;
  const auto mats = special_matrices<T>();
  const std::size_t n = mats.size();
  std::vector<T> flat(9 * n);
  for (std::size_t i = 0; i < n; ++i) mats[i].to_row_major(flat.data() + 9 * i);

  for (const Convention& c : all_conventions()) {
    std::vector<T> got(3 * n), ref(3 * n);
    std::vector<std::uint8_t> flags(n);
    batch::EulerBatchOptions opt;
    opt.lock_flags = flags.data();
    static_cast<void>(batch::matrix_to_euler(flat.data(), n, c, got.data(), opt));
    for (std::size_t i = 0; i < n; ++i) {
      const EulerSolution<T> s = to_euler(mats[i], c);
      s.angles.store(ref.data() + 3 * i);
      EXPECT_EQ(flags[i], s.gimbal_lock ? 1 : 0) << target << " " << c.name() << " element " << i;
    }
    expect_same(got, ref, 3, target + " matrix_to_euler " + c.name());

    const auto ang = special_angles<T>();
    std::vector<T> a(3 * ang.size()), m(9 * ang.size()), mref(9 * ang.size());
    std::vector<T> q(4 * ang.size()), qref(4 * ang.size());
    for (std::size_t i = 0; i < ang.size(); ++i) {
      std::copy(ang[i].begin(), ang[i].end(), a.begin() + 3 * i);
      const EulerAngles<T> e{c, ang[i][0], ang[i][1], ang[i][2]};
      to_matrix(e).to_row_major(mref.data() + 9 * i);
      to_quaternion(e).store(QuaternionOrder::wxyz, qref.data() + 4 * i);
    }
    static_cast<void>(batch::euler_to_matrix(a.data(), ang.size(), c, m.data()));
    expect_same(m, mref, 9, target + " euler_to_matrix " + c.name());
    static_cast<void>(
        batch::euler_to_quaternion(a.data(), ang.size(), c, QuaternionOrder::wxyz, q.data()));
    expect_same(q, qref, 4, target + " euler_to_quaternion " + c.name());
  }

  std::vector<T> q(4 * n), qref(4 * n);
  static_cast<void>(batch::matrix_to_quaternion(flat.data(), n, QuaternionOrder::wxyz, q.data()));
  for (std::size_t i = 0; i < n; ++i) {
    to_quaternion(mats[i]).store(QuaternionOrder::wxyz, qref.data() + 4 * i);
  }
  expect_same(q, qref, 4, target + " matrix_to_quaternion");

  const auto qs = special_quaternions<T>();
  std::vector<T> qin(4 * qs.size()), m(9 * qs.size()), mref(9 * qs.size());
  std::vector<T> e(3 * qs.size()), eref(3 * qs.size());
  for (std::size_t i = 0; i < qs.size(); ++i) {
    qs[i].store(QuaternionOrder::wxyz, qin.data() + 4 * i);
    to_matrix(qs[i]).to_row_major(mref.data() + 9 * i);
    to_euler(qs[i], Convention::zyx_intrinsic()).angles.store(eref.data() + 3 * i);
  }
  static_cast<void>(
      batch::quaternion_to_matrix(qin.data(), qs.size(), QuaternionOrder::wxyz, m.data()));
  expect_same(m, mref, 9, target + " quaternion_to_matrix");
  static_cast<void>(batch::quaternion_to_euler(qin.data(), qs.size(), QuaternionOrder::wxyz,
                                               Convention::zyx_intrinsic(), e.data()));
  expect_same(e, eref, 3, target + " quaternion_to_euler");
}

TYPED_TEST(GuaranteesBatch, SpecialInputsMatchScalar) {
  using T = TypeParam;
  for (const std::string& target : batch::available_targets()) {
    ASSERT_TRUE(batch::force_target(target)) << target;
    run_all<T>(target);
  }
  EXPECT_TRUE(batch::force_target(""));
}

}  // namespace
}  // namespace gimbal::test

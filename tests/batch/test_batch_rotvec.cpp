// Rotation vectors <-> quaternions in the batch engine (kernel_rotvec.cpp) against the scalar
// reference (convert/axis_angle.hpp), on every target: random vectors in every regime (0,
// 1e-300, 1e-12, both sides of the half-sinc series cutoff, generic, pi - 1e-9, pi, 2 pi - 1e-9,
// 1e5, 1e200), NaN and Inf lanes among good ones, sizes with tails, both quaternion orders,
// float and double. Budget: kBatchUlpBudget in ulps of 1 for quaternion components, in ulps of
// the vector's norm (at least 1) for rotation-vector components.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "gimbal/batch/batch.hpp"
#include "gimbal/convert/axis_angle.hpp"
#include "gimbal_test/batch.hpp"
#include "gimbal_test/support.hpp"

namespace gimbal {
namespace {

using batch::kBatchUlpBudget;
using test::LD;

template <class T>
std::vector<T> regime_rotvecs(std::mt19937_64& rng, std::size_t n) {
  std::normal_distribution<double> g;
  const std::vector<double> norms = {0.0,
                                     1e-300,
                                     1e-12,
                                     1.9e-3,
                                     2.1e-3,
                                     0.09,
                                     0.11,
                                     1.0,
                                     kPi<double> - 1e-9,
                                     kPi<double>,
                                     kTwoPi<double> - 1e-9,
                                     1e5,
                                     1e200};
  std::vector<T> out(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const double z = g(rng), y = g(rng), x = g(rng);
    double s = norms[i % norms.size()];
    if (i % 3 == 0) s = std::abs(g(rng)) * 2;  // generic
    if constexpr (sizeof(T) == 4) s = std::fmin(s, 1e30);
    const double k = s / std::sqrt(x * x + y * y + z * z);
    out[3 * i] = static_cast<T>(k * x);
    out[3 * i + 1] = static_cast<T>(k * y);
    out[3 * i + 2] = static_cast<T>(k * z);
  }
  return out;
}

template <class T>
std::int64_t rotvec_ulp(T a, T b, T norm) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b) ? 0 : INT64_MAX;
  const LD unit =
      static_cast<LD>(std::numeric_limits<T>::epsilon()) * std::fmax(LD(1), static_cast<LD>(norm));
  const auto absolute = static_cast<std::int64_t>(
      std::ceil(std::fabs(static_cast<LD>(a) - static_cast<LD>(b)) / unit));
  const std::int64_t plain = test::ulp_distance(a, b);
  return plain < absolute ? plain : absolute;
}

template <class T>
void check_all_targets() {
  std::mt19937_64 rng(test::test_seed());
  for (const std::string& target : batch::available_targets()) {
    SCOPED_TRACE(target);
    ASSERT_TRUE(batch::force_target(target));
    for (std::size_t n : {1u, 7u, 64u, 1001u}) {
      std::vector<T> r = regime_rotvecs<T>(rng, n);
      if (n > 100) {  // a NaN and an Inf lane among good ones
        r[3 * 17 + 1] = std::numeric_limits<T>::quiet_NaN();
        r[3 * 40] = std::numeric_limits<T>::infinity();
      }
      for (QuaternionOrder order : {QuaternionOrder::wxyz, QuaternionOrder::xyzw}) {
        std::vector<T> q(4 * n), back(3 * n);
        const std::size_t bad = batch::rotvec_to_quaternion(r.data(), n, order, q.data());
        EXPECT_EQ(bad, n > 100 ? 2u : 0u);
        for (std::size_t i = 0; i < n; ++i) {
          const Vec3<T> v{{r[3 * i], r[3 * i + 1], r[3 * i + 2]}};
          const bool finite = std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
          const auto ref = to_quaternion(RotationVector<T>(v)).to(order);
          for (std::size_t k = 0; k < 4; ++k) {
            if (!finite) {
              EXPECT_TRUE(std::isnan(q[4 * i + k]));
              continue;
            }
            EXPECT_LE(test::unit_ulp_distance(q[4 * i + k], ref[k]), kBatchUlpBudget)
                << "rotvec -> quat " << i << " |r| " << RotationVector<T>(v).angle();
          }
        }
        // quaternion -> rotation vector, from the batch's own quaternions (unit to rounding)
        // and from scaled ones (scale-invariant).
        for (T scale : {T(1), T(3.5)}) {
          std::vector<T> qs = q;
          for (T& c : qs) c *= scale;
          const std::size_t bad2 = batch::quaternion_to_rotvec(qs.data(), n, order, back.data());
          EXPECT_EQ(bad2, n > 100 ? 2u : 0u);
          for (std::size_t i = 0; i < n; ++i) {
            const Quaternion<T> qi = Quaternion<T>::from(order, qs.data() + 4 * i);
            const Vec3<T> ref = to_rotation_vector(qi).vector();
            const T norm = RotationVector<T>(ref).angle();
            for (int k = 0; k < 3; ++k) {
              if (std::isnan(ref[k])) {
                EXPECT_TRUE(std::isnan(back[3 * i + static_cast<std::size_t>(k)]));
                continue;
              }
              EXPECT_LE(rotvec_ulp(back[3 * i + static_cast<std::size_t>(k)], ref[k], norm),
                        kBatchUlpBudget)
                  << "quat -> rotvec " << i << " norm " << norm;
            }
          }
        }
      }
    }
  }
  ASSERT_TRUE(batch::force_target(""));
}

TEST(BatchRotvec, MatchesScalarOnEveryTargetDouble) { check_all_targets<double>(); }
TEST(BatchRotvec, MatchesScalarOnEveryTargetFloat) { check_all_targets<float>(); }

}  // namespace
}  // namespace gimbal

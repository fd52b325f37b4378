// The rotation operations of the batch engine (kernel_rotation_ops.cpp, the fused rotation-
// vector kernels of kernel_rotvec.cpp, rotation_ops.cpp) against the scalar reference
// (core/quaternion.hpp, ops/compose.hpp, ops/distance.hpp, convert/axis_angle.hpp) on every
// dispatch target, double and float: apply, inverse and compose bit for bit (N with N, 1 with
// N, N with 1), geodesic distance within kBatchUlpBudget; hard cases among random ones
// (identity, half turns with w = 0, q beside -q, tiny angles); NaN and Inf lanes (NaN in all
// outputs, counted, neighbours unaffected); the input checks; results independent of the
// thread count and of the store path (large outputs are streamed); the means against Eigen's
// SelfAdjointEigenSolver and JacobiSVD.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#include "gimbal/batch/batch.hpp"
#include "gimbal/convert/axis_angle.hpp"
#include "gimbal/convert/quaternion_matrix.hpp"
#include "gimbal/convert/rotation_check.hpp"
#include "gimbal/ops/compose.hpp"
#include "gimbal/ops/distance.hpp"
#include "gimbal_test/batch.hpp"
#include "gimbal_test/support.hpp"

#ifdef GIMBAL_TEST_HAVE_EIGEN
#include <Eigen/Dense>
#endif

namespace gimbal {
namespace {

using batch::kBatchUlpBudget;
constexpr QuaternionOrder kOrders[] = {QuaternionOrder::wxyz, QuaternionOrder::xyzw};

/// n quaternions in `order`: random ones (random sign) with hard cases mixed in: the identity
/// and its negation, half turns (w = 0, also with leading zero components), tiny angles, and
/// element i + 1 = -(element i) now and then.
template <class T>
std::vector<T> hard_quats(std::mt19937_64& rng, std::size_t n, QuaternionOrder order) {
  std::vector<T> wxyz = test::random_quats<T>(rng, n);
  const T s = static_cast<T>(std::sqrt(0.5));
  const std::vector<std::array<T, 4>> hard = {
      {1, 0, 0, 0},  {-1, 0, 0, 0}, {0, 1, 0, 0},       {0, 0, -1, 0},       {0, 0, 0, 1},
      {0, s, -s, 0}, {0, 0, s, -s}, {1, T(1e-9), 0, 0}, {1, 0, T(-3e-20), 0}};
  for (std::size_t i = 0; i < n; ++i) {
    if (i % 5 == 1) {
      const auto& h = hard[(i / 5) % hard.size()];
      for (int k = 0; k < 4; ++k)
        wxyz[4 * i + static_cast<std::size_t>(k)] = h[static_cast<std::size_t>(k)];
    } else if (i % 7 == 3 && i > 0) {
      for (int k = 0; k < 4; ++k)
        wxyz[4 * i + static_cast<std::size_t>(k)] =
            -wxyz[4 * (i - 1) + static_cast<std::size_t>(k)];
    }
  }
  std::vector<T> out(4 * n);
  for (std::size_t i = 0; i < n; ++i)
    Quaternion<T>::from(QuaternionOrder::wxyz, wxyz.data() + 4 * i)
        .store(order, out.data() + 4 * i);
  return out;
}

/// n rotation matrices: those of hard_quats (identity, half turns, tiny angles, ...).
template <class T>
std::vector<T> hard_matrices(std::mt19937_64& rng, std::size_t n) {
  const std::vector<T> q = hard_quats<T>(rng, n, QuaternionOrder::wxyz);
  std::vector<T> out(9 * n);
  for (std::size_t i = 0; i < n; ++i)
    to_matrix(Quaternion<T>::from(QuaternionOrder::wxyz, q.data() + 4 * i))
        .to_row_major(out.data() + 9 * i);
  return out;
}

template <class T>
std::vector<T> random_vectors(std::mt19937_64& rng, std::size_t n) {
  std::normal_distribution<double> g(0, 10);
  std::vector<T> v(3 * n);
  for (auto& x : v) x = static_cast<T>(g(rng));
  return v;
}

/// Puts a NaN and an Inf into elements 17 and 40 (of width w) when n is large enough.
template <class T>
void poison(std::vector<T>& p, std::size_t w, std::size_t n) {
  if (n <= 100) return;
  p[w * 17 + 1] = std::numeric_limits<T>::quiet_NaN();
  p[w * 40] = -std::numeric_limits<T>::infinity();
}

/// Element i of an operand of `count` elements.
template <class T>
const T* el(const std::vector<T>& p, std::size_t count, std::size_t w, std::size_t i) {
  return count == 1 ? p.data() : p.data() + w * i;
}

template <class T>
bool finite_all(const T* p, std::size_t w) {
  for (std::size_t k = 0; k < w; ++k)
    if (!std::isfinite(p[k])) return false;
  return true;
}

/// got == the reference bit for bit (NaN where the reference element's input is non-finite).
template <class T>
void expect_bits(const T* got, const T* ref, std::size_t w, bool bad, const char* what,
                 std::size_t i, bool any_zero_sign = false) {
  for (std::size_t k = 0; k < w; ++k) {
    if (bad) {
      EXPECT_TRUE(std::isnan(got[k])) << what << " " << i;
    } else if (any_zero_sign && got[k] == 0 && ref[k] == 0) {
      continue;
    } else {
      EXPECT_EQ(std::memcmp(got + k, ref + k, sizeof(T)), 0)
          << what << " " << i << "[" << k << "]: " << got[k] << " vs " << ref[k];
    }
  }
}

const std::size_t kSizes[] = {1, 7, 64, 1001};

/// The broadcast shapes (counts of the two operands) tried for n elements.
std::vector<std::pair<std::size_t, std::size_t>> shapes(std::size_t n) {
  return {{n, n}, {1, n}, {n, 1}};
}

template <class T>
void apply_matches_scalar() {
  std::mt19937_64 rng(test::test_seed());
  for (const std::string& target : batch::available_targets()) {
    SCOPED_TRACE(target);
    ASSERT_TRUE(batch::force_target(target));
    for (std::size_t n : kSizes)
      for (auto [nr, nv] : shapes(n))
        for (bool inv : {false, true}) {
          std::vector<T> v = random_vectors<T>(rng, nv);
          poison(v, 3, nv);
          batch::ApplyOptions o;
          o.inverse = inv;
          for (QuaternionOrder order : kOrders) {
            std::vector<T> q = hard_quats<T>(rng, nr, order);
            poison(q, 4, nr);
            std::vector<T> out(3 * n);
            const std::size_t bad =
                batch::apply_quaternions(q.data(), nr, v.data(), nv, n, order, out.data(), o);
            std::size_t expected = 0;
            for (std::size_t i = 0; i < n; ++i) {
              const T* qi = el(q, nr, 4, i);
              const T* vi = el(v, nv, 3, i);
              const bool b = !finite_all(qi, 4) || !finite_all(vi, 3);
              expected += b ? 1 : 0;
              const Quaternion<T> a = Quaternion<T>::from(order, qi);
              const Vec3<T> r = rotate(inv ? inverse(a) : a, Vec3<T>{{vi[0], vi[1], vi[2]}});
              expect_bits(out.data() + 3 * i, r.v.data(), 3, b, "apply quat", i);
            }
            EXPECT_EQ(bad, expected);
          }
          std::vector<T> m = hard_matrices<T>(rng, nr);
          poison(m, 9, nr);
          std::vector<T> out(3 * n);
          const std::size_t bad =
              batch::apply_matrices(m.data(), nr, v.data(), nv, n, out.data(), o);
          std::size_t expected = 0;
          for (std::size_t i = 0; i < n; ++i) {
            const T* mi = el(m, nr, 9, i);
            const T* vi = el(v, nv, 3, i);
            const bool b = !finite_all(mi, 9) || !finite_all(vi, 3);
            expected += b ? 1 : 0;
            const Mat3<T> a = Mat3<T>::from_row_major(mi);
            const Vec3<T> r = rotate(inv ? inverse(a) : a, Vec3<T>{{vi[0], vi[1], vi[2]}});
            expect_bits(out.data() + 3 * i, r.v.data(), 3, b, "apply matrix", i);
          }
          EXPECT_EQ(bad, expected);
        }
  }
  ASSERT_TRUE(batch::force_target(""));
}

template <class T>
void inverse_and_compose_match_scalar() {
  std::mt19937_64 rng(test::test_seed() + 1);
  for (const std::string& target : batch::available_targets()) {
    SCOPED_TRACE(target);
    ASSERT_TRUE(batch::force_target(target));
    for (std::size_t n : kSizes) {
      for (QuaternionOrder order : kOrders) {
        std::vector<T> q = hard_quats<T>(rng, n, order);
        poison(q, 4, n);
        std::vector<T> out(4 * n);
        std::size_t bad = batch::inverse_quaternions(q.data(), n, order, out.data());
        std::size_t expected = 0;
        for (std::size_t i = 0; i < n; ++i) {
          const bool b = !finite_all(q.data() + 4 * i, 4);
          expected += b ? 1 : 0;
          T ref[4];
          inverse(Quaternion<T>::from(order, q.data() + 4 * i)).canonical().store(order, ref);
          expect_bits(out.data() + 4 * i, ref, 4, b, "inverse quat", i);
        }
        EXPECT_EQ(bad, expected);
        // In place.
        std::vector<T> in_place = q;
        bad = batch::inverse_quaternions(in_place.data(), n, order, in_place.data());
        EXPECT_EQ(bad, expected);
        for (std::size_t i = 0; i < 4 * n; ++i)
          EXPECT_TRUE(std::memcmp(&in_place[i], &out[i], sizeof(T)) == 0 ||
                      (std::isnan(in_place[i]) && std::isnan(out[i])));
        // The conjugate, w's sign kept: x, y, z negated, against the formula itself (the
        // scalar inverse is q.conjugate()); here and in place.
        bad = batch::conjugate_quaternions(q.data(), n, order, out.data());
        EXPECT_EQ(bad, expected);
        const std::size_t w_at = order == QuaternionOrder::xyzw ? 3 : 0;
        for (std::size_t i = 0; i < n; ++i) {
          const bool b = !finite_all(q.data() + 4 * i, 4);
          T ref[4];
          for (std::size_t k = 0; k < 4; ++k) ref[k] = k == w_at ? q[4 * i + k] : -q[4 * i + k];
          expect_bits(out.data() + 4 * i, ref, 4, b, "conjugate quat", i);
        }
        in_place = q;
        EXPECT_EQ(batch::conjugate_quaternions(in_place.data(), n, order, in_place.data()),
                  expected);
        for (std::size_t i = 0; i < 4 * n; ++i)
          EXPECT_TRUE(std::memcmp(&in_place[i], &out[i], sizeof(T)) == 0 ||
                      (std::isnan(in_place[i]) && std::isnan(out[i])));
        // The copy: the same numbers, NaN for a non-finite element.
        EXPECT_EQ(batch::copy_quaternions(q.data(), n, out.data()), expected);
        for (std::size_t i = 0; i < n; ++i)
          expect_bits(out.data() + 4 * i, q.data() + 4 * i, 4, !finite_all(q.data() + 4 * i, 4),
                      "copy quat", i);
      }
      std::vector<T> m = hard_matrices<T>(rng, n);
      poison(m, 9, n);
      std::vector<T> mo(9 * n);
      std::size_t bad = batch::inverse_matrices(m.data(), n, mo.data());
      std::size_t expected = 0;
      for (std::size_t i = 0; i < n; ++i) {
        const bool b = !finite_all(m.data() + 9 * i, 9);
        expected += b ? 1 : 0;
        T ref[9];
        inverse(Mat3<T>::from_row_major(m.data() + 9 * i)).to_row_major(ref);
        expect_bits(mo.data() + 9 * i, ref, 9, b, "inverse matrix", i);
      }
      EXPECT_EQ(bad, expected);

      for (auto [na, nb] : shapes(n)) {
        for (QuaternionOrder order : kOrders) {
          std::vector<T> a = hard_quats<T>(rng, na, order), b = hard_quats<T>(rng, nb, order);
          poison(b, 4, nb);
          std::vector<T> out(4 * n);
          const std::size_t cbad =
              batch::compose_quaternions(a.data(), na, b.data(), nb, n, order, out.data());
          std::size_t cexp = 0;
          for (std::size_t i = 0; i < n; ++i) {
            const T* ai = el(a, na, 4, i);
            const T* bi = el(b, nb, 4, i);
            const bool bd = !finite_all(ai, 4) || !finite_all(bi, 4);
            cexp += bd ? 1 : 0;
            T ref[4];
            compose(Quaternion<T>::from(order, ai), Quaternion<T>::from(order, bi))
                .canonical()
                .store(order, ref);
            expect_bits(out.data() + 4 * i, ref, 4, bd, "compose quat", i);
          }
          EXPECT_EQ(cbad, cexp);
        }
        std::vector<T> a = hard_matrices<T>(rng, na), b = hard_matrices<T>(rng, nb);
        poison(a, 9, na);
        std::vector<T> out(9 * n);
        const std::size_t cbad = batch::compose_matrices(a.data(), na, b.data(), nb, n, out.data());
        std::size_t cexp = 0;
        for (std::size_t i = 0; i < n; ++i) {
          const T* ai = el(a, na, 9, i);
          const T* bi = el(b, nb, 9, i);
          const bool bd = !finite_all(ai, 9) || !finite_all(bi, 9);
          cexp += bd ? 1 : 0;
          T ref[9];
          compose(Mat3<T>::from_row_major(ai), Mat3<T>::from_row_major(bi)).to_row_major(ref);
          expect_bits(out.data() + 9 * i, ref, 9, bd, "compose matrix", i);
        }
        EXPECT_EQ(cbad, cexp);
      }
    }
  }
  ASSERT_TRUE(batch::force_target(""));
}

template <class T>
void geodesic_within_budget() {
  std::mt19937_64 rng(test::test_seed() + 2);
  for (const std::string& target : batch::available_targets()) {
    SCOPED_TRACE(target);
    ASSERT_TRUE(batch::force_target(target));
    for (std::size_t n : kSizes)
      for (auto [na, nb] : shapes(n))
        for (QuaternionOrder order : kOrders) {
          std::vector<T> a = hard_quats<T>(rng, na, order), b = hard_quats<T>(rng, nb, order);
          // Pairs at distance 0 (b = a, b = -a), pi, and tiny.
          if (na == nb)
            for (std::size_t i = 0; i < n; i += 3) {
              const T s = (i % 2) ? T(-1) : T(1);
              for (std::size_t k = 0; k < 4; ++k) b[4 * i + k] = s * a[4 * i + k];
            }
          poison(a, 4, na);
          std::vector<T> out(n);
          const std::size_t bad = batch::geodesic_distance_quaternions(a.data(), na, b.data(), nb,
                                                                       n, order, out.data());
          std::size_t expected = 0;
          for (std::size_t i = 0; i < n; ++i) {
            const T* ai = el(a, na, 4, i);
            const T* bi = el(b, nb, 4, i);
            const bool bd = !finite_all(ai, 4) || !finite_all(bi, 4);
            expected += bd ? 1 : 0;
            if (bd) {
              EXPECT_TRUE(std::isnan(out[i]));
              continue;
            }
            const T ref =
                geodesic_distance(Quaternion<T>::from(order, ai), Quaternion<T>::from(order, bi));
            EXPECT_LE(test::ulp_distance(out[i], ref), kBatchUlpBudget)
                << "geodesic " << i << ": " << out[i] << " vs " << ref;
            EXPECT_GE(out[i], T(0));
            EXPECT_LE(out[i], kPi<T>);
          }
          EXPECT_EQ(bad, expected);
        }
  }
  ASSERT_TRUE(batch::force_target(""));
}

template <class T>
void rotvec_matrix_fused() {
  std::mt19937_64 rng(test::test_seed() + 3);
  std::normal_distribution<double> g;
  for (const std::string& target : batch::available_targets()) {
    SCOPED_TRACE(target);
    ASSERT_TRUE(batch::force_target(target));
    for (std::size_t n : kSizes) {
      const double norms[] = {0.0,         1e-300, 1e-12, 2e-3, 0.1, 1.0, kPi<double> - 1e-9,
                              kPi<double>, 5.0,    1e5};
      std::vector<T> r(3 * n);
      for (std::size_t i = 0; i < n; ++i) {
        const double x = g(rng), y = g(rng), z = g(rng);
        const double s = norms[i % 10] / std::sqrt(x * x + y * y + z * z);
        r[3 * i] = static_cast<T>(s * x);
        r[3 * i + 1] = static_cast<T>(s * y);
        r[3 * i + 2] = static_cast<T>(s * z);
      }
      poison(r, 3, n);
      // rotvec -> matrix: the two batch calls composed, bit for bit; the scalar within budget.
      std::vector<T> m(9 * n), q(4 * n), m2(9 * n);
      const std::size_t bad = batch::rotvec_to_matrix(r.data(), n, m.data());
      const std::size_t bad_q =
          batch::rotvec_to_quaternion(r.data(), n, QuaternionOrder::wxyz, q.data());
      static_cast<void>(batch::quaternion_to_matrix(q.data(), n, QuaternionOrder::wxyz, m2.data()));
      EXPECT_EQ(bad, bad_q);
      for (std::size_t i = 0; i < n; ++i) {
        const bool b = !finite_all(r.data() + 3 * i, 3);
        expect_bits(m.data() + 9 * i, m2.data() + 9 * i, 9, b, "rotvec -> matrix", i);
        if (b) continue;
        T ref[9];
        to_matrix(RotationVector<T>(Vec3<T>{{r[3 * i], r[3 * i + 1], r[3 * i + 2]}}))
            .to_row_major(ref);
        for (int k = 0; k < 9; ++k)
          EXPECT_LE(test::unit_ulp_distance(m[9 * i + static_cast<std::size_t>(k)], ref[k]),
                    kBatchUlpBudget);
      }
      // matrix -> rotvec: matrix_to_quaternion then quaternion_to_rotvec, bit for bit.
      std::vector<T> back(3 * n), q2(4 * n), back2(3 * n);
      const std::size_t bad2 = batch::matrix_to_rotvec(m.data(), n, back.data());
      static_cast<void>(batch::matrix_to_quaternion(m.data(), n, QuaternionOrder::wxyz, q2.data()));
      static_cast<void>(
          batch::quaternion_to_rotvec(q2.data(), n, QuaternionOrder::wxyz, back2.data()));
      EXPECT_EQ(bad2, bad);
      for (std::size_t i = 0; i < n; ++i)
        // The zero vector's sign of zero: the scalar's {} or the kernel's 0 * (-0) (a block
        // that the composition's second call takes through the scalar, for its NaN lane).
        expect_bits(back.data() + 3 * i, back2.data() + 3 * i, 3, !finite_all(r.data() + 3 * i, 3),
                    "matrix -> rotvec", i, true);
      // In place (3 numbers out per 9 in).
      std::vector<T> in_place = m;
      EXPECT_EQ(batch::matrix_to_rotvec(in_place.data(), n, in_place.data()), bad);
      for (std::size_t i = 0; i < 3 * n; ++i)
        EXPECT_TRUE(std::memcmp(&in_place[i], &back[i], sizeof(T)) == 0 ||
                    (std::isnan(in_place[i]) && std::isnan(back[i])));
    }
  }
  ASSERT_TRUE(batch::force_target(""));
}

template <class T>
void axis_angle_within_budget() {
  std::mt19937_64 rng(test::test_seed() + 7);
  std::uniform_real_distribution<double> u(-7, 7), len(0.01, 100);
  for (const std::string& target : batch::available_targets()) {
    SCOPED_TRACE(target);
    ASSERT_TRUE(batch::force_target(target));
    for (std::size_t n : kSizes)
      for (auto [nx, na] : shapes(n)) {
        std::vector<T> axes = random_vectors<T>(rng, nx), angles(na);
        for (std::size_t i = 0; i < nx; ++i) {
          const T k = static_cast<T>(len(rng));
          for (std::size_t c = 0; c < 3; ++c) axes[3 * i + c] *= k;
        }
        const double special[] = {0.0, kPi<double>, -kPi<double>, 1e-9, 2 * kPi<double>, 1e5};
        for (std::size_t i = 0; i < na; ++i)
          angles[i] = static_cast<T>(i % 4 == 1 ? special[(i / 4) % 6] : u(rng));
        if (nx > 100) {
          axes[3 * 30] = axes[3 * 30 + 1] = axes[3 * 30 + 2] = 0;  // zero axis
          axes[3 * 31 + 2] = std::numeric_limits<T>::quiet_NaN();
        }
        if (na > 100) angles[50] = std::numeric_limits<T>::infinity();
        for (bool matrix : {false, true})
          for (QuaternionOrder order : kOrders) {
            if (matrix && order == QuaternionOrder::xyzw) continue;
            const std::size_t w = matrix ? 9 : 4;
            std::vector<T> out(w * n);
            const std::size_t bad =
                matrix
                    ? batch::axis_angle_to_matrix(axes.data(), nx, angles.data(), na, n, out.data())
                    : batch::axis_angle_to_quaternion(axes.data(), nx, angles.data(), na, n, order,
                                                      out.data());
            std::size_t expected = 0;
            for (std::size_t i = 0; i < n; ++i) {
              const T* ax = el(axes, nx, 3, i);
              const T an = *el(angles, na, 1, i);
              const bool zero = ax[0] == 0 && ax[1] == 0 && ax[2] == 0;
              const bool b = !finite_all(ax, 3) || !std::isfinite(an) || zero;
              expected += b ? 1 : 0;
              const T* o = out.data() + w * i;
              if (b) {
                // NaN in all outputs, but a zero axis: NaN x, y, z as the scalar (w = cos).
                std::size_t nan = 0;
                for (std::size_t k = 0; k < w; ++k) nan += std::isnan(o[k]) ? 1 : 0;
                EXPECT_GE(nan, zero && !matrix ? 3u : w) << i;
                continue;
              }
              const AxisAngle<T> aa{Vec3<T>{{ax[0], ax[1], ax[2]}}, an};
              T ref[9];
              if (matrix)
                to_matrix(aa).to_row_major(ref);
              else
                to_quaternion(aa).store(order, ref);
              for (std::size_t k = 0; k < w; ++k)
                EXPECT_LE(test::unit_ulp_distance(o[k], ref[k]), kBatchUlpBudget)
                    << "axis-angle " << (matrix ? "matrix " : "quat ") << i << " angle " << an;
            }
            EXPECT_EQ(bad, expected);
          }
      }
  }
  ASSERT_TRUE(batch::force_target(""));
}

TEST(BatchRotationOps, AxisAngleWithinBudgetDouble) { axis_angle_within_budget<double>(); }
TEST(BatchRotationOps, AxisAngleWithinBudgetFloat) { axis_angle_within_budget<float>(); }

template <class T>
void to_axis_angle_within_budget() {
  std::mt19937_64 rng(test::test_seed() + 8);
  for (const std::string& target : batch::available_targets()) {
    SCOPED_TRACE(target);
    ASSERT_TRUE(batch::force_target(target));
    for (std::size_t n : kSizes)
      for (QuaternionOrder order : kOrders) {
        std::vector<T> q = hard_quats<T>(rng, n, order);
        if (n > 100) {
          q[4 * 20] = std::numeric_limits<T>::quiet_NaN();
          for (std::size_t k = 0; k < 4; ++k) q[4 * 21 + k] *= T(3);  // not unit: scale-free
          q[4 * 22 + 1] = T(1e-160);  // a tiny vector part beside a zero one (scalar path)
        }
        std::vector<T> axes(3 * n), angles(n);
        const std::size_t bad =
            batch::quaternion_to_axis_angle(q.data(), n, order, axes.data(), angles.data());
        std::size_t expected = 0;
        for (std::size_t i = 0; i < n; ++i) {
          const bool b = !finite_all(q.data() + 4 * i, 4);
          expected += b ? 1 : 0;
          if (b) {
            EXPECT_TRUE(std::isnan(angles[i]) && std::isnan(axes[3 * i]));
            continue;
          }
          const AxisAngle<T> ref = to_axis_angle(Quaternion<T>::from(order, q.data() + 4 * i));
          for (std::size_t k = 0; k < 3; ++k)
            EXPECT_LE(test::unit_ulp_distance(axes[3 * i + k], ref.axis[static_cast<int>(k)]),
                      kBatchUlpBudget)
                << "axis " << i;
          EXPECT_LE(test::ulp_distance(angles[i], ref.angle), kBatchUlpBudget) << "angle " << i;
        }
        EXPECT_EQ(bad, expected);
        // Matrices: the batch matrix -> quaternion composed with the quaternion kernel.
        std::vector<T> m(9 * n), qm(4 * n), ax2(3 * n), an2(n);
        for (std::size_t i = 0; i < n; ++i) {
          if (!finite_all(q.data() + 4 * i, 4)) {
            for (std::size_t k = 0; k < 9; ++k) m[9 * i + k] = std::numeric_limits<T>::quiet_NaN();
            continue;
          }
          to_matrix(Quaternion<T>::from(order, q.data() + 4 * i).normalized())
              .to_row_major(m.data() + 9 * i);
        }
        EXPECT_EQ(batch::matrix_to_axis_angle(m.data(), n, axes.data(), angles.data()), expected);
        static_cast<void>(
            batch::matrix_to_quaternion(m.data(), n, QuaternionOrder::wxyz, qm.data()));
        static_cast<void>(batch::quaternion_to_axis_angle(qm.data(), n, QuaternionOrder::wxyz,
                                                          ax2.data(), an2.data()));
        for (std::size_t i = 0; i < n; ++i) {
          const bool b = !finite_all(m.data() + 9 * i, 9);
          expect_bits(axes.data() + 3 * i, ax2.data() + 3 * i, 3, b, "matrix -> axis", i);
          expect_bits(angles.data() + i, an2.data() + i, 1, b, "matrix -> angle", i);
        }
      }
  }
  ASSERT_TRUE(batch::force_target(""));
}

TEST(BatchRotationOps, ToAxisAngleWithinBudgetDouble) { to_axis_angle_within_budget<double>(); }
TEST(BatchRotationOps, ToAxisAngleWithinBudgetFloat) { to_axis_angle_within_budget<float>(); }

// 2 atan2(|v|, |w|) of the working-type input in long double against the kernel: the norm's
// roundings (sum of squares, square root: about 1 ulp of |v|, which moves the angle by at most
// as much, relatively), the atan2 (1 ulp) and the rounding to T (0.5 ulp).
constexpr std::int64_t kIdentityAngleUlps = 3;

/// Quaternions with the identity-distance hard cases mixed into hard_quats: +-identity, angles
/// 1e-8 and 1e-12, a half turn, pi - 1e-9, a component whose square underflows (the kernel
/// hands that block to the scalar reference), NaN, Inf and a non-unit quaternion (refused).
template <class T>
std::vector<T> identity_distance_quats(std::mt19937_64& rng, std::size_t n, QuaternionOrder order) {
  std::vector<T> q = hard_quats<T>(rng, n, order);
  const T sub = std::is_same_v<T, float> ? T(1e-25) : T(1e-170);
  const auto half = [](double angle, int axis) {
    std::array<T, 4> r{static_cast<T>(std::cos(angle / 2)), 0, 0, 0};
    r[static_cast<std::size_t>(axis)] = static_cast<T>(std::sin(angle / 2));
    return r;
  };
  const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
  const std::vector<std::array<T, 4>> hard = {{1, 0, 0, 0},
                                              {-1, 0, 0, 0},
                                              half(1e-8, 1),
                                              half(1e-12, 2),
                                              half(kPi<double>, 3),
                                              {0, 0, -1, 0},
                                              half(kPi<double> - 1e-9, 1),
                                              {1, sub, 0, 0},
                                              {-1, 0, 0, -sub},
                                              {nan, 0, 0, 1},
                                              {1, 0, inf, 0},
                                              {T(1.25), 0, 0, 0}};
  for (std::size_t i = 0; i < n; ++i)
    if (i % 3 == 2) {
      const auto& h = hard[(i / 3) % hard.size()];
      Quaternion<T>::from_wxyz(h[0], h[1], h[2], h[3]).store(order, q.data() + 4 * i);
    }
  return q;
}

template <class T>
void geodesic_identity_broadcast() {
  std::mt19937_64 rng(test::test_seed() + 7);
  batch::BatchOptions o;
  o.unit_tolerance = 1e-3;  // refuses (1.25, 0, 0, 0) only
  for (const std::string& target : batch::available_targets()) {
    SCOPED_TRACE(target);
    ASSERT_TRUE(batch::force_target(target));
    for (std::size_t n : {std::size_t{1}, std::size_t{7}, std::size_t{64}, std::size_t{1001}})
      for (QuaternionOrder order : kOrders) {
        const std::vector<T> q = identity_distance_quats<T>(rng, n, order);
        for (T sign : {T(1), T(-1)}) {
          T id[4];
          Quaternion<T>::from_wxyz(sign, 0, 0, 0).store(order, id);
          std::vector<T> ids(4 * n);
          for (std::size_t i = 0; i < 4 * n; ++i) ids[i] = id[i % 4];
          for (bool id_first : {true, false}) {
            SCOPED_TRACE(std::string("identity ") + (sign > 0 ? "+1" : "-1") +
                         (id_first ? " as a" : " as b") + ", n " + std::to_string(n));
            std::vector<T> got(n), general(n);
            const std::size_t bad = id_first ? batch::geodesic_distance_quaternions(
                                                   id, 1, q.data(), n, n, order, got.data(), o)
                                             : batch::geodesic_distance_quaternions(
                                                   q.data(), n, id, 1, n, order, got.data(), o);
            const std::size_t general_bad =
                id_first ? batch::geodesic_distance_quaternions(ids.data(), n, q.data(), n, n,
                                                                order, general.data(), o)
                         : batch::geodesic_distance_quaternions(q.data(), n, ids.data(), n, n,
                                                                order, general.data(), o);
            EXPECT_EQ(bad, general_bad);
            std::size_t expected = 0;
            for (std::size_t i = 0; i < n; ++i) {
              const Quaternion<T> qi = Quaternion<T>::from(order, q.data() + 4 * i);
              const test::LD x = qi.x(), y = qi.y(), z = qi.z(), w = qi.w();
              const bool refused = !finite_all(q.data() + 4 * i, 4) ||
                                   std::fabs(w * w + x * x + y * y + z * z - 1) > 1e-3L;
              expected += refused ? 1 : 0;
              if (refused) {
                EXPECT_TRUE(std::isnan(got[i])) << i;
                EXPECT_TRUE(std::isnan(general[i])) << i;
                continue;
              }
              EXPECT_EQ(std::memcmp(&got[i], &general[i], sizeof(T)), 0)
                  << i << ": " << got[i] << " vs " << general[i];
              const T ref =
                  static_cast<T>(2 * std::atan2(std::sqrt(x * x + y * y + z * z), std::fabs(w)));
              // Below sqrt(min), |v|^2 underflows in the scalar reference's norm (core/vec3.hpp),
              // whose angle the kernel repeats there: 0 for |v| < sqrt(min), not 2 |v|.
              const bool underflow =
                  std::sqrt(x * x + y * y + z * z) <
                  std::sqrt(static_cast<test::LD>(std::numeric_limits<T>::min()));
              if (underflow)
                EXPECT_LE(got[i], T(2) * std::sqrt(std::numeric_limits<T>::min())) << i;
              else
                EXPECT_LE(test::ulp_distance(got[i], ref), kIdentityAngleUlps)
                    << i << ": " << got[i] << " vs " << ref;
            }
            EXPECT_EQ(bad, expected);
          }
        }
      }
  }
  ASSERT_TRUE(batch::force_target(""));
}

TEST(BatchRotationOps, GeodesicFromBroadcastIdentityDouble) {
  geodesic_identity_broadcast<double>();
}
TEST(BatchRotationOps, GeodesicFromBroadcastIdentityFloat) { geodesic_identity_broadcast<float>(); }

/// `count` T at a 16-byte aligned address `delta` bytes past `ref` modulo 4096 (ref 16-aligned),
/// inside `storage`.
template <class T>
T* place_at(std::vector<T>& storage, const void* ref, std::size_t count, std::size_t delta) {
  storage.assign(count + (4096 + 16) / sizeof(T), T(0));
  const std::uintptr_t base =
      (reinterpret_cast<std::uintptr_t>(storage.data()) + 15) & ~std::uintptr_t{15};
  const std::uintptr_t shift = (reinterpret_cast<std::uintptr_t>(ref) + delta - base) % 4096;
  return reinterpret_cast<T*>(base + shift);
}

/// Large outputs lying 16 .. 512 bytes past their same-rate input modulo 4096 are stored in a
/// staggered order (kernel_rotation_ops.cpp, StreamStaggered: 4K aliasing); other offsets, and
/// the unaligned output, the plain one. The bits and counts are the same at every offset, and
/// the inverse equals the scalar reference.
template <class T>
void staggered_stores() {
  std::mt19937_64 rng(test::test_seed() + 8);
  // Above 4 MiB of output (streamed) for every operation below, with a block tail.
  const std::size_t n = (std::size_t{6} << 20) / (3 * sizeof(T)) + 5;
  std::vector<T> qs, vs, ms;
  T* q = place_at(qs, nullptr, 4 * n, 0);
  T* v = place_at(vs, nullptr, 3 * n, 0);
  T* m = place_at(ms, nullptr, 9 * n, 0);
  {
    const std::vector<T> hq = hard_quats<T>(rng, n, QuaternionOrder::xyzw);
    const std::vector<T> hm = hard_matrices<T>(rng, n);
    const std::vector<T> hv = random_vectors<T>(rng, n);
    std::copy(hq.begin(), hq.end(), q);
    std::copy(hm.begin(), hm.end(), m);
    std::copy(hv.begin(), hv.end(), v);
  }
  q[4 * 1000 + 2] = std::numeric_limits<T>::quiet_NaN();
  v[3 * 5001] = std::numeric_limits<T>::infinity();
  m[9 * 77 + 4] = std::numeric_limits<T>::quiet_NaN();
  const T* q1 = q + 4 * 3;  // a broadcast rotation
  const T* m1 = m + 9 * 3;
  struct Case {
    const char* name;
    const T* in;  // the input that advances as fast as the output
    std::size_t width;
    std::function<std::size_t(T*)> run;
  };
  const std::vector<Case> cases = {
      {"inverse quat", q, 4,
       [&](T* out) { return batch::inverse_quaternions(q, n, QuaternionOrder::xyzw, out); }},
      {"conjugate quat", q, 4,
       [&](T* out) { return batch::conjugate_quaternions(q, n, QuaternionOrder::xyzw, out); }},
      {"copy quat", q, 4, [&](T* out) { return batch::copy_quaternions(q, n, out); }},
      {"inverse matrix", m, 9, [&](T* out) { return batch::inverse_matrices(m, n, out); }},
      {"apply quat 1 x N", v, 3,
       [&](T* out) {
         return batch::apply_quaternions(q1, 1, v, n, n, QuaternionOrder::xyzw, out);
       }},
      {"apply matrix 1 x N", v, 3,
       [&](T* out) { return batch::apply_matrices(m1, 1, v, n, n, out); }},
      {"compose quat N x 1", q, 4,
       [&](T* out) {
         return batch::compose_quaternions(q, n, q1, 1, n, QuaternionOrder::xyzw, out);
       }},
      {"compose matrix 1 x N", m, 9,
       [&](T* out) { return batch::compose_matrices(m1, 1, m, n, n, out); }},
  };
  for (const std::string& target : batch::available_targets()) {
    SCOPED_TRACE(target);
    ASSERT_TRUE(batch::force_target(target));
    for (const Case& c : cases) {
      SCOPED_TRACE(c.name);
      std::vector<T> ref_store, out_store;
      T* ref = place_at(ref_store, c.in, c.width * n, 2048);
      const std::size_t ref_bad = c.run(ref);
      EXPECT_GT(ref_bad, 0u);
      for (std::size_t delta : {16, 64, 128, 200, 256, 512, 528, 8, 0}) {
        T* out = place_at(out_store, c.in, c.width * n, delta);
        EXPECT_EQ(c.run(out), ref_bad) << "offset " << delta;
        EXPECT_EQ(std::memcmp(out, ref, c.width * n * sizeof(T)), 0) << "offset " << delta;
      }
      const std::string name = c.name;
      if (name == "conjugate quat" || name == "copy quat") {  // 16-byte and full-vector streams
        const T sign = name == "copy quat" ? T(1) : T(-1);
        for (std::size_t delta : {16, 64}) {
          T* out = place_at(out_store, c.in, c.width * n, delta);
          EXPECT_EQ(c.run(out), ref_bad);
          for (std::size_t i = 0; i < n; i += 7) {
            const bool b = !finite_all(q + 4 * i, 4);
            const T r[4] = {sign * q[4 * i], sign * q[4 * i + 1], sign * q[4 * i + 2],
                            q[4 * i + 3]};
            expect_bits(out + 4 * i, r, 4, b, "streamed conjugate / copy quat", i);
          }
        }
      }
      if (std::string(c.name) == "inverse quat") {  // staggered, against the scalar
        T* out = place_at(out_store, c.in, c.width * n, 64);
        EXPECT_EQ(c.run(out), ref_bad);
        for (std::size_t i = 0; i < n; i += 7) {
          const bool b = !finite_all(q + 4 * i, 4);
          T r[4];
          inverse(Quaternion<T>::from(QuaternionOrder::xyzw, q + 4 * i))
              .canonical()
              .store(QuaternionOrder::xyzw, r);
          expect_bits(out + 4 * i, r, 4, b, "staggered inverse quat", i);
        }
      }
    }
  }
  ASSERT_TRUE(batch::force_target(""));
}

TEST(BatchRotationOps, StaggeredStoresChangeNoBitDouble) { staggered_stores<double>(); }
TEST(BatchRotationOps, StaggeredStoresChangeNoBitFloat) { staggered_stores<float>(); }

TEST(BatchRotationOps, ApplyMatchesScalarBitForBitDouble) { apply_matches_scalar<double>(); }
TEST(BatchRotationOps, ApplyMatchesScalarBitForBitFloat) { apply_matches_scalar<float>(); }
TEST(BatchRotationOps, InverseComposeMatchScalarBitForBitDouble) {
  inverse_and_compose_match_scalar<double>();
}
TEST(BatchRotationOps, InverseComposeMatchScalarBitForBitFloat) {
  inverse_and_compose_match_scalar<float>();
}
TEST(BatchRotationOps, GeodesicDistanceWithinBudgetDouble) { geodesic_within_budget<double>(); }
TEST(BatchRotationOps, GeodesicDistanceWithinBudgetFloat) { geodesic_within_budget<float>(); }
TEST(BatchRotationOps, RotvecMatrixFusedEqualsTheCompositionDouble) {
  rotvec_matrix_fused<double>();
}
TEST(BatchRotationOps, RotvecMatrixFusedEqualsTheCompositionFloat) { rotvec_matrix_fused<float>(); }

// The input checks refuse what the conversions refuse: non-unit quaternions, non-rotations.
TEST(BatchRotationOps, InputChecksRefuseAndCount) {
  std::mt19937_64 rng(test::test_seed() + 4);
  for (const std::string& target : batch::available_targets()) {
    SCOPED_TRACE(target);
    ASSERT_TRUE(batch::force_target(target));
    const std::size_t n = 203;
    std::vector<double> q = hard_quats<double>(rng, n, QuaternionOrder::xyzw);
    for (std::size_t k = 0; k < 4; ++k) q[4 * 50 + k] *= 1.01;  // not unit
    for (std::size_t k = 0; k < 4; ++k) q[4 * 201 + k] *= 0.5;  // in the tail
    std::vector<double> v = random_vectors<double>(rng, n), out(4 * n), out3(3 * n), d(n);
    batch::ApplyOptions o;
    o.unit_tolerance = 1e-6;
    o.rotation_tolerance = 1e-6;
    EXPECT_EQ(batch::apply_quaternions(q.data(), n, v.data(), n, n, QuaternionOrder::xyzw,
                                       out3.data(), o),
              2u);
    EXPECT_TRUE(std::isnan(out3[3 * 50]) && std::isnan(out3[3 * 201 + 2]));
    EXPECT_TRUE(std::isfinite(out3[3 * 49]) && std::isfinite(out3[3 * 51]));
    EXPECT_EQ(batch::inverse_quaternions(q.data(), n, QuaternionOrder::xyzw, out.data(), o), 2u);
    EXPECT_EQ(batch::compose_quaternions(q.data(), n, q.data(), 1, n, QuaternionOrder::xyzw,
                                         out.data(), o),
              2u);
    EXPECT_EQ(batch::geodesic_distance_quaternions(q.data(), n, q.data() + 4, 1, n,
                                                   QuaternionOrder::xyzw, d.data(), o),
              2u);
    EXPECT_EQ(batch::conjugate_quaternions(q.data(), n, QuaternionOrder::xyzw, out.data(), o), 2u);
    EXPECT_TRUE(std::isnan(out[4 * 50 + 3]) && std::isnan(out[4 * 201]));
    EXPECT_TRUE(std::isfinite(out[4 * 49]) && std::isfinite(out[4 * 51 + 3]));
    // The copy does not read unit_tolerance (batch.hpp): the non-unit rows as they are.
    EXPECT_EQ(batch::copy_quaternions(q.data(), n, out.data(), o), 0u);
    EXPECT_EQ(std::memcmp(out.data(), q.data(), 4 * n * sizeof(double)), 0);
    // Without the check the same input converts (finite output, count 0).
    EXPECT_EQ(batch::inverse_quaternions(q.data(), n, QuaternionOrder::xyzw, out.data()), 0u);
    EXPECT_EQ(batch::conjugate_quaternions(q.data(), n, QuaternionOrder::xyzw, out.data()), 0u);
    EXPECT_EQ(out[4 * 50 + 3], q[4 * 50 + 3]);
    EXPECT_EQ(out[4 * 50], -q[4 * 50]);

    std::vector<double> m = hard_matrices<double>(rng, n);
    m[9 * 60 + 4] += 1e-3;  // beyond tolerance
    m[9 * 61 + 0] *= -1;    // first row negated: still orthogonal, det = -1
    m[9 * 61 + 1] *= -1;
    m[9 * 61 + 2] *= -1;
    std::vector<double> mo(9 * n);
    EXPECT_EQ(batch::apply_matrices(m.data(), n, v.data(), n, n, out3.data(), o), 2u);
    EXPECT_EQ(batch::inverse_matrices(m.data(), n, mo.data(), o), 2u);
    EXPECT_EQ(batch::compose_matrices(m.data(), 1, m.data(), n, n, mo.data(), o), 2u);
    EXPECT_EQ(batch::matrix_to_rotvec(m.data(), n, out3.data(), o), 2u);
    EXPECT_TRUE(std::isnan(out3[3 * 60]) && std::isnan(out3[3 * 61 + 1]));
    EXPECT_EQ(batch::inverse_matrices(m.data(), n, mo.data()), 0u);
  }
  ASSERT_TRUE(batch::force_target(""));
}

// Threads split on 64-element boundaries and every kernel lane is independent of the store
// path (in place, or streamed through an L1 buffer above 4 MiB of output): identical bits for
// 1, 2 and 3 threads, each thread's chunk large enough to stream for the wide outputs.
TEST(BatchRotationOps, ThreadCountAndStorePathDoNotChangeResults) {
  std::mt19937_64 rng(test::test_seed() + 5);
  const std::size_t n = 3 * 65536 + 37;
  const std::vector<double> q = hard_quats<double>(rng, n, QuaternionOrder::xyzw);
  const std::vector<double> q2 = hard_quats<double>(rng, n, QuaternionOrder::xyzw);
  const std::vector<double> m = hard_matrices<double>(rng, n);
  const std::vector<double> v = random_vectors<double>(rng, n);
  std::vector<double> r(3 * n);
  for (std::size_t i = 0; i < 3 * n; ++i) r[i] = v[i] * 0.1;
  using Fn = std::function<void(const batch::BatchOptions&, double*)>;
  const std::vector<std::pair<const char*, std::pair<std::size_t, Fn>>> cases = {
      {"apply quat",
       {3,
        [&](const batch::BatchOptions& o, double* out) {
          batch::ApplyOptions a;
          a.threads = o.threads;
          static_cast<void>(
              batch::apply_quaternions(q.data(), n, v.data(), n, n, QuaternionOrder::xyzw, out, a));
        }}},
      {"apply matrix 1 x N",
       {3,
        [&](const batch::BatchOptions& o, double* out) {
          batch::ApplyOptions a;
          a.threads = o.threads;
          a.inverse = true;
          static_cast<void>(batch::apply_matrices(m.data(), 1, v.data(), n, n, out, a));
        }}},
      {"inverse quat",
       {4,
        [&](const batch::BatchOptions& o, double* out) {
          static_cast<void>(batch::inverse_quaternions(q.data(), n, QuaternionOrder::xyzw, out, o));
        }}},
      {"conjugate quat",
       {4,
        [&](const batch::BatchOptions& o, double* out) {
          static_cast<void>(
              batch::conjugate_quaternions(q.data(), n, QuaternionOrder::xyzw, out, o));
        }}},
      {"copy quat",
       {4, [&](const batch::BatchOptions& o,
               double* out) { static_cast<void>(batch::copy_quaternions(q.data(), n, out, o)); }}},
      {"inverse matrix",
       {9, [&](const batch::BatchOptions& o,
               double* out) { static_cast<void>(batch::inverse_matrices(m.data(), n, out, o)); }}},
      {"compose quat",
       {4,
        [&](const batch::BatchOptions& o, double* out) {
          static_cast<void>(batch::compose_quaternions(q.data(), n, q2.data(), n, n,
                                                       QuaternionOrder::xyzw, out, o));
        }}},
      {"compose matrix",
       {9,
        [&](const batch::BatchOptions& o, double* out) {
          static_cast<void>(batch::compose_matrices(m.data(), n, m.data(), 1, n, out, o));
        }}},
      {"geodesic",
       {1,
        [&](const batch::BatchOptions& o, double* out) {
          static_cast<void>(batch::geodesic_distance_quaternions(q.data(), n, q2.data(), n, n,
                                                                 QuaternionOrder::xyzw, out, o));
        }}},
      {"rotvec -> matrix",
       {9, [&](const batch::BatchOptions& o,
               double* out) { static_cast<void>(batch::rotvec_to_matrix(r.data(), n, out, o)); }}},
      {"matrix -> rotvec",
       {3, [&](const batch::BatchOptions& o,
               double* out) { static_cast<void>(batch::matrix_to_rotvec(m.data(), n, out, o)); }}},
      {"rotvec -> quat",
       {4,
        [&](const batch::BatchOptions& o, double* out) {
          static_cast<void>(
              batch::rotvec_to_quaternion(r.data(), n, QuaternionOrder::xyzw, out, o));
        }}},
      {"axis-angle -> matrix",
       {9,
        [&](const batch::BatchOptions& o, double* out) {
          static_cast<void>(batch::axis_angle_to_matrix(v.data(), n, r.data(), n, n, out, o));
        }}},
      {"quat -> matrix",
       {9,
        [&](const batch::BatchOptions& o, double* out) {
          static_cast<void>(
              batch::quaternion_to_matrix(q.data(), n, QuaternionOrder::xyzw, out, o));
        }}},
  };
  for (const std::string& target : batch::available_targets()) {
    SCOPED_TRACE(target);
    ASSERT_TRUE(batch::force_target(target));
    for (const auto& [name, c] : cases) {
      SCOPED_TRACE(name);
      const auto& [w, fn] = c;
      std::vector<double> one(w * n), other(w * n);
      batch::BatchOptions o;
      o.threads = 1;
      fn(o, one.data());
      for (unsigned t : {2u, 3u}) {
        o.threads = t;
        fn(o, other.data());
        EXPECT_EQ(std::memcmp(one.data(), other.data(), sizeof(double) * w * n), 0) << t;
      }
      // The same call into a buffer offset by one double (not 16-byte aligned: plain stores).
      o.threads = 1;
      std::vector<double> shifted(w * n + 1);
      fn(o, shifted.data() + 1);
      EXPECT_EQ(std::memcmp(one.data(), shifted.data() + 1, sizeof(double) * w * n), 0);
    }
  }
  ASSERT_TRUE(batch::force_target(""));
}

#ifdef GIMBAL_TEST_HAVE_EIGEN
template <class T>
void mean_matches_eigen() {
  std::mt19937_64 rng(test::test_seed() + 6);
  std::uniform_real_distribution<double> uw(0, 2);
  for (const std::string& target : batch::available_targets()) {
    SCOPED_TRACE(target);
    ASSERT_TRUE(batch::force_target(target));
    for (std::size_t n : {1u, 5u, 64u, 3001u}) {
      // Rotations spread about a centre (a well-defined mean), random signs.
      const Quaternion<double> centre = test::random_quaternion<double>(rng);
      std::vector<T> q(4 * n), w(n), m(9 * n);
      std::normal_distribution<double> g(0, 0.4);
      for (std::size_t i = 0; i < n; ++i) {
        const Quaternion<double> d =
            to_quaternion(RotationVector<double>(Vec3<double>{{g(rng), g(rng), g(rng)}}));
        Quaternion<double> qi = (centre * d).normalized();
        if (i % 2) qi = Quaternion<double>::from_wxyz(-qi.w(), -qi.x(), -qi.y(), -qi.z());
        const auto c = qi.to_xyzw();
        for (int k = 0; k < 4; ++k)
          q[4 * i + static_cast<std::size_t>(k)] = static_cast<T>(c[static_cast<std::size_t>(k)]);
        w[i] = static_cast<T>(uw(rng));
        to_matrix(Quaternion<T>::from(QuaternionOrder::xyzw, q.data() + 4 * i))
            .to_row_major(m.data() + 9 * i);
      }
      for (bool weighted : {false, true}) {
        const T* wp = weighted ? w.data() : nullptr;
        // Reference: the dominant eigenvector of sum w q q^T (Eigen, long double sums).
        Eigen::Matrix<long double, 4, 4> K = Eigen::Matrix<long double, 4, 4>::Zero();
        Eigen::Matrix<long double, 3, 3> M = Eigen::Matrix<long double, 3, 3>::Zero();
        for (std::size_t i = 0; i < n; ++i) {
          Eigen::Matrix<long double, 4, 1> e;
          for (int k = 0; k < 4; ++k) e[k] = q[4 * i + static_cast<std::size_t>(k)];
          const long double wi = weighted ? w[i] : 1;
          K += wi * e * e.transpose();
          for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c)
              M(r, c) += wi * m[9 * i + static_cast<std::size_t>(3 * r + c)];
        }
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix<long double, 4, 4>> es(K);
        const Eigen::Matrix<long double, 4, 1> top = es.eigenvectors().col(3);
        T got[4];
        ASSERT_EQ(batch::mean_quaternions(q.data(), n, QuaternionOrder::xyzw, wp, got), 0u);
        long double dot = 0;
        for (int k = 0; k < 4; ++k) dot += top[k] * got[k];
        const double tol = sizeof(T) == 8 ? 1e-13 : 2e-6;
        EXPECT_NEAR(static_cast<double>(std::fabs(dot)), 1.0, tol) << n;
        EXPECT_GE(got[3], T(0));  // canonical: w >= 0
        // Matrices: the nearest rotation to sum w R (polar factor by SVD; det > 0 here).
        Eigen::JacobiSVD<Eigen::Matrix<long double, 3, 3>> svd(
            M, Eigen::ComputeFullU | Eigen::ComputeFullV);
        const Eigen::Matrix<long double, 3, 3> P = svd.matrixU() * svd.matrixV().transpose();
        T gm[9];
        ASSERT_EQ(batch::mean_matrices(m.data(), n, wp, gm), 0u);
        for (int r = 0; r < 3; ++r)
          for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(static_cast<double>(gm[3 * r + c]), static_cast<double>(P(r, c)),
                        sizeof(T) == 8 ? 1e-13 : 2e-6);
        // The quaternion and matrix means are the same rotation.
        const Mat3<T> from_q = to_matrix(Quaternion<T>::from(QuaternionOrder::xyzw, got));
        for (int k = 0; k < 9; ++k)
          EXPECT_NEAR(static_cast<double>(from_q.m[static_cast<std::size_t>(k)]),
                      static_cast<double>(gm[k]), sizeof(T) == 8 ? 1e-12 : 1e-5);
        // Threads: the same bits.
        batch::BatchOptions o;
        o.threads = 3;
        T got3[4];
        ASSERT_EQ(batch::mean_quaternions(q.data(), n, QuaternionOrder::xyzw, wp, got3, o), 0u);
        EXPECT_EQ(std::memcmp(got, got3, sizeof got), 0);
      }
      // Refused: a NaN, a negative weight, a non-unit quaternion under unit_tolerance.
      if (n >= 64) {
        std::vector<T> bad = q;
        bad[4 * 10 + 2] = std::numeric_limits<T>::quiet_NaN();
        T got[4];
        EXPECT_EQ(batch::mean_quaternions(bad.data(), n, QuaternionOrder::xyzw, nullptr, got), 1u);
        EXPECT_TRUE(std::isnan(got[0]));
        std::vector<T> bw = w;
        bw[n - 1] = T(-1);  // in the scalar tail of the last block
        bw[3] = T(-0.5);
        EXPECT_EQ(batch::mean_quaternions(q.data(), n, QuaternionOrder::xyzw, bw.data(), got), 2u);
        T gm[9];
        EXPECT_EQ(batch::mean_matrices(m.data(), n, bw.data(), gm), 2u);
        EXPECT_TRUE(std::isnan(gm[4]));
        std::vector<T> nu = q;
        for (int k = 0; k < 4; ++k) nu[4 * 7 + static_cast<std::size_t>(k)] *= T(1.1);
        batch::BatchOptions o;
        o.unit_tolerance = 1e-4;
        EXPECT_EQ(batch::mean_quaternions(nu.data(), n, QuaternionOrder::xyzw, nullptr, got, o),
                  1u);
        std::vector<T> zero(n, T(0));
        EXPECT_EQ(batch::mean_quaternions(q.data(), n, QuaternionOrder::xyzw, zero.data(), got),
                  0u);
        EXPECT_TRUE(std::isnan(got[0]));  // weights sum to 0
      }
    }
  }
  ASSERT_TRUE(batch::force_target(""));
}

TEST(BatchRotationOps, MeanMatchesEigenDouble) { mean_matches_eigen<double>(); }
TEST(BatchRotationOps, MeanMatchesEigenFloat) { mean_matches_eigen<float>(); }
#endif

}  // namespace
}  // namespace gimbal

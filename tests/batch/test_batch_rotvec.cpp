// Rotation vectors <-> quaternions in the batch engine (kernel_rotvec.cpp) against the scalar
// reference (convert/axis_angle.hpp), on every target: random vectors in every regime (0,
// 1e-300, 1e-12, both sides of the half-sinc series cutoff, generic, pi - 1e-9, pi, 2 pi - 1e-9,
// 1e5, 1e200), NaN and Inf lanes among good ones, sizes with tails, both quaternion orders,
// float and double. Budget: kBatchUlpBudget in ulps of 1 for quaternion components, in ulps of
// the vector's norm (at least 1) for rotation-vector components.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <iostream>
#include <limits>
#include <random>
#include <string>
#include <utility>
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

// The polynomial range of kernel_rotvec.cpp (HalfAngleConstants::kMaxSquare): lanes with
// t^2 <= this take cos(t/2), sin(t/2)/t as polynomials in t^2, the others sin and cos.
template <class T>
constexpr T kPolySquare = sizeof(T) == 8 ? T(9.8696) : T(9.8695f);

/// The largest t with t * t (rounded) in the polynomials' range, and the next one up.
template <class T>
std::pair<T, T> poly_edge() {
  T t = std::sqrt(kPolySquare<T>);
  while (t * t > kPolySquare<T>) t = std::nextafter(t, T(0));
  while (std::nextafter(t, T(4)) * std::nextafter(t, T(4)) <= kPolySquare<T>)
    t = std::nextafter(t, T(4));
  return {t, std::nextafter(t, T(4))};
}

/// Rotation angles over [0, pi] and a little beyond: a dense grid, the tiny ones, both sides
/// of the series cutoff and of the polynomials' edge, pi - 1e-9, the neighbours of pi.
template <class T>
std::vector<T> dense_angles() {
  std::vector<T> a;
  const auto [in, out] = poly_edge<T>();
  for (int i = 0; i <= 40000; ++i) a.push_back(static_cast<T>(in * (LD(i) / 40000)));
  for (double v : {1e-300, 1e-30, 1e-12, 1e-8, 1e-4, 1.9e-3, 2.1e-3, 0.099, 0.101, 1.0,
                   kPi<double> - 1e-6, kPi<double> - 1e-9, kPi<double>, 3.2, 6.0})
    a.push_back(static_cast<T>(v));
  T lo = in, hi = out;
  for (int k = 0; k < 8; ++k, lo = std::nextafter(lo, T(0)), hi = std::nextafter(hi, T(4))) {
    a.push_back(lo);
    a.push_back(hi);
  }
  T p = kPi<T>;
  for (int k = 0; k < 4; ++k) p = std::nextafter(p, T(0));
  for (int k = 0; k < 9; ++k, p = std::nextafter(p, T(4))) a.push_back(p);
  return a;
}

/// The unit quaternion of axis u (unit, long double) and angle t from long double sin and cos,
/// canonical sign.
inline void reference_quat(const LD (&u)[3], LD t, LD (&q)[4]) {
  const LD s = std::sin(t / 2), c = std::cos(t / 2);
  q[0] = c;
  for (int k = 0; k < 3; ++k) q[k + 1] = s * u[k];
  if (q[0] < 0)
    for (LD& v : q) v = -v;
}

/// Its rotation matrix, row-major.
inline void reference_matrix(const LD (&q)[4], LD (&m)[9]) {
  const LD w = q[0], x = q[1], y = q[2], z = q[3];
  const LD r[9] = {1 - 2 * (y * y + z * z), 2 * (x * y - w * z),     2 * (x * z + w * y),
                   2 * (x * y + w * z),     1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
                   2 * (x * z - w * y),     2 * (y * z + w * x),     1 - 2 * (x * x + y * y)};
  for (int k = 0; k < 9; ++k) m[k] = r[k];
}

/// Error of a in units of epsilon (ulps of 1) from the long double b.
template <class T>
LD unit_error(T a, LD b) {
  return std::fabs(static_cast<LD>(a) - b) / static_cast<LD>(std::numeric_limits<T>::epsilon());
}

/// rotvec -> quaternion / matrix and axis-angle -> quaternion / matrix over dense_angles,
/// random directions, against long double sin and cos of the exact norm of the rounded input:
/// quaternion components within `bar` ulps of 1 (the sign free where |w| < 1e-6, a half-turn,
/// where a rounding of t can flip it), matrix entries within 4 bar + 2 (an entry such as
/// 1 - 2 (y^2 + z^2) moves by up to 4 e for an error e in the components, and rounds three
/// times itself; the scalar reference reaches 5.2). Then the lane-by-lane choice: every third lane
/// moved just outside the polynomials' range (axis-aligned, so that t^2 rounds as the kernel rounds
/// it), every vector of any width has lanes on both sides; the lanes inside keep their bits.
template <class T>
void half_angle_polynomials(LD bar) {
  std::mt19937_64 rng(test::test_seed() + 11);
  std::normal_distribution<double> g;
  const std::vector<T> angles = dense_angles<T>();
  const std::size_t n = angles.size();
  std::vector<T> r(3 * n), axes(3 * n);
  std::vector<LD> unit(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const double x = g(rng), y = g(rng), z = g(rng), len = std::abs(g(rng)) + 0.1;
    const LD nrm = std::sqrt(LD(x) * x + LD(y) * y + LD(z) * z);
    const LD v[3] = {x / nrm, y / nrm, z / nrm};
    for (std::size_t k = 0; k < 3; ++k) {
      r[3 * i + k] = static_cast<T>(v[k] * angles[i]);
      axes[3 * i + k] = static_cast<T>(v[k] * len);
    }
  }
  const auto check = [&](const T* o, const LD(&q)[4], bool matrix, std::size_t i,
                         const char* what) {
    LD ref[9];
    LD signed_q[4] = {q[0], q[1], q[2], q[3]};
    LD e = 0;
    for (int flip = 0; flip < (!matrix && std::fabs(q[0]) < 1e-6L ? 2 : 1); ++flip) {
      if (flip)
        for (LD& v : signed_q) v = -v;
      if (matrix)
        reference_matrix(signed_q, ref);
      else
        for (int k = 0; k < 4; ++k) ref[k] = signed_q[k];
      LD ek = 0;
      for (int k = 0; k < (matrix ? 9 : 4); ++k) ek = std::fmax(ek, unit_error(o[k], ref[k]));
      e = flip ? std::fmin(e, ek) : ek;
    }
    EXPECT_LE(e, matrix ? 4 * bar + 2 : bar) << what << " " << i;
    return e;
  };
  for (const std::string& target : batch::available_targets()) {
    SCOPED_TRACE(target);
    ASSERT_TRUE(batch::force_target(target));
    std::vector<T> q(4 * n), m(9 * n), qa(4 * n), ma(9 * n);
    ASSERT_EQ(batch::rotvec_to_quaternion(r.data(), n, QuaternionOrder::wxyz, q.data()), 0u);
    ASSERT_EQ(batch::rotvec_to_matrix(r.data(), n, m.data()), 0u);
    ASSERT_EQ(batch::axis_angle_to_quaternion(axes.data(), n, angles.data(), n, n,
                                              QuaternionOrder::wxyz, qa.data()),
              0u);
    ASSERT_EQ(batch::axis_angle_to_matrix(axes.data(), n, angles.data(), n, n, ma.data()), 0u);
    LD worst[4] = {};
    for (std::size_t i = 0; i < n; ++i) {
      // rotvec: the exact norm of the rounded components, and the axis they point along.
      const LD c[3] = {r[3 * i], r[3 * i + 1], r[3 * i + 2]};
      const LD t = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
      LD u[3] = {1, 0, 0};
      if (t > 0)
        for (int k = 0; k < 3; ++k) u[k] = c[k] / t;
      LD ref[4];
      reference_quat(u, t, ref);
      worst[0] = std::fmax(worst[0], check(q.data() + 4 * i, ref, false, i, "rotvec -> quat"));
      worst[1] = std::fmax(worst[1], check(m.data() + 9 * i, ref, true, i, "rotvec -> matrix"));
      const LD a[3] = {axes[3 * i], axes[3 * i + 1], axes[3 * i + 2]};
      const LD len = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
      for (int k = 0; k < 3; ++k) u[k] = a[k] / len;
      reference_quat(u, angles[i], ref);
      worst[2] = std::fmax(worst[2], check(qa.data() + 4 * i, ref, false, i, "axis-angle -> quat"));
      worst[3] =
          std::fmax(worst[3], check(ma.data() + 9 * i, ref, true, i, "axis-angle -> matrix"));
    }
    std::cout << target << (sizeof(T) == 8 ? " double" : " float")
              << ": worst error in ulps of 1, rotvec -> quat " << double(worst[0]) << ", matrix "
              << double(worst[1]) << "; axis-angle -> quat " << double(worst[2]) << ", matrix "
              << double(worst[3]) << "\n";

    // Mixed vectors: lanes inside (random angles in the range, negative ones too) with every
    // third lane just outside; the inside lanes the same bits as among inside lanes only.
    const auto [in, out] = poly_edge<T>();
    const std::size_t nm = 96;
    std::vector<T> rin(3 * nm), rmix(3 * nm), ain(nm), amix(nm), ax(3 * nm);
    std::uniform_real_distribution<double> ang(-static_cast<double>(in), static_cast<double>(in));
    for (std::size_t i = 0; i < nm; ++i) {
      const std::size_t axis = i % 3;
      const T sign = (i / 3) % 2 ? T(-1) : T(1);
      ain[i] = i % 2 ? sign * in : static_cast<T>(ang(rng));
      amix[i] = i % 3 == 1 ? sign * out : ain[i];
      for (std::size_t k = 0; k < 3; ++k) {
        rin[3 * i + k] = k == axis ? ain[i] : T(0);
        rmix[3 * i + k] = k == axis ? amix[i] : T(0);
        ax[3 * i + k] = static_cast<T>(g(rng));
      }
    }
    for (bool matrix : {false, true}) {
      const std::size_t w = matrix ? 9 : 4;
      std::vector<T> o_in(w * nm), o_mix(w * nm), a_in(w * nm), a_mix(w * nm);
      if (matrix) {
        ASSERT_EQ(batch::rotvec_to_matrix(rin.data(), nm, o_in.data()), 0u);
        ASSERT_EQ(batch::rotvec_to_matrix(rmix.data(), nm, o_mix.data()), 0u);
        ASSERT_EQ(batch::axis_angle_to_matrix(ax.data(), nm, ain.data(), nm, nm, a_in.data()), 0u);
        ASSERT_EQ(batch::axis_angle_to_matrix(ax.data(), nm, amix.data(), nm, nm, a_mix.data()),
                  0u);
      } else {
        const auto o = QuaternionOrder::wxyz;
        ASSERT_EQ(batch::rotvec_to_quaternion(rin.data(), nm, o, o_in.data()), 0u);
        ASSERT_EQ(batch::rotvec_to_quaternion(rmix.data(), nm, o, o_mix.data()), 0u);
        ASSERT_EQ(
            batch::axis_angle_to_quaternion(ax.data(), nm, ain.data(), nm, nm, o, a_in.data()), 0u);
        ASSERT_EQ(
            batch::axis_angle_to_quaternion(ax.data(), nm, amix.data(), nm, nm, o, a_mix.data()),
            0u);
      }
      for (std::size_t i = 0; i < nm; ++i) {
        if (i % 3 == 1) {  // outside: against long double
          LD u[3] = {0, 0, 0}, ref[4];
          u[1] = amix[i] < 0 ? -1 : 1;
          reference_quat(u, std::fabs(static_cast<LD>(amix[i])), ref);
          const LD len = std::sqrt(LD(ax[3 * i]) * ax[3 * i] + LD(ax[3 * i + 1]) * ax[3 * i + 1] +
                                   LD(ax[3 * i + 2]) * ax[3 * i + 2]);
          LD ua[3], refa[4];
          for (std::size_t k = 0; k < 3; ++k) ua[k] = ax[3 * i + k] / len;
          reference_quat(ua, amix[i], refa);
          check(o_mix.data() + w * i, ref, matrix, i, "outside lane, rotvec");
          check(a_mix.data() + w * i, refa, matrix, i, "outside lane, axis-angle");
          continue;
        }
        for (std::size_t k = 0; k < w; ++k) {
          EXPECT_EQ(std::memcmp(&o_in[w * i + k], &o_mix[w * i + k], sizeof(T)), 0)
              << "rotvec lane " << i << (matrix ? " matrix" : " quat");
          EXPECT_EQ(std::memcmp(&a_in[w * i + k], &a_mix[w * i + k], sizeof(T)), 0)
              << "axis-angle lane " << i << (matrix ? " matrix" : " quat");
        }
      }
    }
  }
  ASSERT_TRUE(batch::force_target(""));
}

TEST(BatchRotvec, HalfAnglePolynomialsDouble) { half_angle_polynomials<double>(2.5); }
TEST(BatchRotvec, HalfAnglePolynomialsFloat) { half_angle_polynomials<float>(2.5); }

}  // namespace
}  // namespace gimbal

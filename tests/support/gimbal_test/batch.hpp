#pragma once
// Support for the batch tests: random arrays in the batch layouts, and the distances the batch
// budget (kBatchUlpBudget, docs/batch.md) is stated in.

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "gimbal/core/scalar.hpp"
#include "gimbal_test/support.hpp"

namespace gimbal::test {

/// Ulp distance between two angles modulo 2 pi: the plain ulp distance when both lie on the
/// same side of the +-pi cut, else the wrapped difference in units of ulp(pi).
template <class T>
std::int64_t angle_ulp_distance(T a, T b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b) ? 0 : INT64_MAX;
  const LD diff = static_cast<LD>(a) - static_cast<LD>(b);
  if (std::fabs(diff) <= static_cast<LD>(kPi<T>)) return ulp_distance(a, b);
  const LD wrapped = std::fabs(diff) - 2 * 3.141592653589793238462643383279502884L;
  const LD ulp_pi = std::nextafter(kPi<T>, T(4)) - kPi<T>;
  return static_cast<std::int64_t>(std::ceil(std::fabs(wrapped) / ulp_pi));
}

/// Distance between two unit-bounded values (rotation matrix entries, unit quaternion
/// components) in ulps of 1.0, i.e. in units of epsilon (the project's "ulp of 1", as in
/// tol<T>::roundtrip), or the plain ulp distance when that is smaller: the absolute accuracy a
/// product of sines and cosines can promise where an entry cancels to near zero.
template <class T>
std::int64_t unit_ulp_distance(T a, T b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b) ? 0 : INT64_MAX;
  const LD unit = static_cast<LD>(std::numeric_limits<T>::epsilon());
  const LD d = std::fabs(static_cast<LD>(a) - static_cast<LD>(b)) / unit;
  const std::int64_t plain = ulp_distance(a, b);
  const auto absolute = static_cast<std::int64_t>(std::ceil(d));
  return plain < absolute ? plain : absolute;
}

/// n random rotation matrices, row-major n x 9.
template <class T>
std::vector<T> random_matrices(std::mt19937_64& rng, std::size_t n) {
  std::vector<T> out(9 * n);
  for (std::size_t i = 0; i < n; ++i) {
    random_rotation<T>(rng).to_row_major(out.data() + 9 * i);
  }
  return out;
}

/// n random unit quaternions, n x 4 in w x y z order, random sign (not canonical).
template <class T>
std::vector<T> random_quats(std::mt19937_64& rng, std::size_t n) {
  std::vector<T> out(4 * n);
  std::uniform_int_distribution<int> coin(0, 1);
  for (std::size_t i = 0; i < n; ++i) {
    const auto q = random_quaternion<T>(rng).to_wxyz();
    const T sign = coin(rng) ? T(1) : T(-1);
    for (int k = 0; k < 4; ++k) out[4 * i + k] = sign * q[k];
  }
  return out;
}

/// n random angle triples, each in [-range, range] (radians).
template <class T>
std::vector<T> random_angles(std::mt19937_64& rng, std::size_t n, double range = 3.5) {
  std::uniform_real_distribution<double> u(-range, range);
  std::vector<T> out(3 * n);
  for (auto& a : out) a = static_cast<T>(u(rng));
  return out;
}

}  // namespace gimbal::test

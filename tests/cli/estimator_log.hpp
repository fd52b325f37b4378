#pragma once
// The estimator logs of issue 25 for the CLI continuity tests (test_cli_continuity.cpp,
// test_cli_continuity_bars.cpp): the series, its rows as an estimator writes them, and what
// the tests measure on the output.

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "gimbal/gimbal.hpp"
#include "gimbal_test/support.hpp"

namespace gimbal::test {

/// The rotation angle between R(e) and B, both in long double, from the Frobenius distance
/// |A - B|_F = 2 sqrt(2) sin(theta / 2) (accurate down to the smallest angles).
inline double angle_between(const EulerAngles<LD>& e, const Mat3<LD>& B) {
  const Mat3<LD> A = to_matrix(e);
  LD f = 0;
  for (int i = 0; i < 9; ++i) f += (A.m[i] - B.m[i]) * (A.m[i] - B.m[i]);
  return static_cast<double>(2 * std::asin(std::sqrt(f) / (2 * std::sqrt(LD(2)))));
}

/// The series in convention c: first 2.5 sin t + 1.5 t, middle pole + 1e-4 sin 3t,
/// third 0.7 cos 2t, 2000 samples over t in [0, 2 pi], as an estimator writes it: sigma = 0
/// the rotations rounded; else Gaussian noise sigma on each matrix entry, projected to the
/// nearest rotation, or on each quaternion component (w x y z), normalised. Returns the rows
/// and, per row, the rotation the row stands for (long double: the matrix itself, or the
/// matrix of the normalised quaternion).
struct Log {
  std::string text;
  std::vector<Mat3<LD>> rotations;
};

inline Log estimator_log(const Convention& c, LD pole, double sigma, bool quaternion,
                         std::uint64_t seed, int n = 2000) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  Log log;
  for (int k = 0; k < n; ++k) {
    const LD t = 2 * kPi<LD> * static_cast<LD>(k) / static_cast<LD>(n - 1);
    const EulerAngles<LD> e{c, 2.5L * std::sin(t) + 1.5L * t, pole + 1e-4L * std::sin(3 * t),
                            0.7L * std::cos(2 * t)};
    Mat3d M = cast_matrix<double>(to_matrix(e));
    if (quaternion) {
      auto v = to_quaternion(M).to_wxyz();
      for (double& x : v) x += sigma * noise(rng);
      log.text += exact_row({v[0], v[1], v[2], v[3]}) + "\n";
      const LD norm = std::sqrt(static_cast<LD>(v[0]) * v[0] + static_cast<LD>(v[1]) * v[1] +
                                static_cast<LD>(v[2]) * v[2] + static_cast<LD>(v[3]) * v[3]);
      log.rotations.push_back(
          to_matrix(Quaternion<LD>::from_wxyz(v[0] / norm, v[1] / norm, v[2] / norm, v[3] / norm)));
    } else {
      if (sigma > 0) {
        for (double& x : M.m) x += sigma * noise(rng);
        M = nearest_rotation(M);
      }
      log.text += exact_row(std::vector<double>(M.m.begin(), M.m.end())) + "\n";
      log.rotations.push_back(cast_matrix<LD>(M));
    }
  }
  return log;
}

inline std::vector<std::vector<double>> rows_of(const std::string& out) {
  std::vector<std::vector<double>> rows;
  for (const auto& l : lines(out)) rows.push_back(csv_numbers(l));
  return rows;
}

inline double worst_step(const std::vector<std::vector<double>>& rows) {
  double worst = 0;
  for (std::size_t i = 1; i < rows.size(); ++i)
    for (std::size_t k = 0; k < rows[i].size(); ++k)
      worst = std::max(worst, std::abs(rows[i][k] - rows[i - 1][k]));
  return worst;
}

/// The largest rotation angle between an output row and its input, less the round-trip
/// rounding of its angles (1e-15 plus eps * sum |angle|, the unwrapped angles' own rounding).
inline double worst_excess(const Convention& c, const std::vector<std::vector<double>>& rows,
                           const std::vector<Mat3<LD>>& inputs) {
  double worst = -1;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const auto& r = rows[k];
    const double rounding =
        tol<double>::roundtrip +
        std::numeric_limits<double>::epsilon() * (std::abs(r[0]) + std::abs(r[1]) + std::abs(r[2]));
    worst =
        std::max(worst, angle_between(EulerAngles<LD>{c, r[0], r[1], r[2]}, inputs[k]) - rounding);
  }
  return worst;
}

/// The generator's largest step (first angle: 4 x 2 pi / 1999 = 0.0126).
inline double generator_step() {
  double worst = 0;
  for (int k = 1; k < 2000; ++k) {
    const double t0 = 2 * kPi<double> * (k - 1) / 1999, t1 = 2 * kPi<double> * k / 1999;
    worst = std::max({worst, std::abs(2.5 * (std::sin(t1) - std::sin(t0)) + 1.5 * (t1 - t0)),
                      std::abs(0.7 * (std::cos(2 * t1) - std::cos(2 * t0)))});
  }
  return worst;
}

}  // namespace gimbal::test

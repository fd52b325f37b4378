// identify(): one sample against the whole hypothesis space (target: under 1 ms), beside a
// plain brute force written with Eigen (each hypothesis built as a product of AngleAxis
// rotations and compared with angularDistance), the same space and samples in the same run.

#include <Eigen/Geometry>
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <vector>

#include "gimbal/gimbal.hpp"
#include "gimbal/ops/identify.hpp"
#include "gimbal/ops/identify_calls.hpp"

namespace {

using namespace gimbal;

const std::array<double, 3> kAngles{0.7, -0.4, 2.1};

IdentifySample matrix_sample() {
  return IdentifySample::from_matrix(to_matrix(EulerAnglesd{Convention::rpy(), 0.7, -0.4, 2.1}),
                                     kAngles);
}

IdentifySample quaternion_sample() {
  const auto q = to_quaternion(EulerAnglesd{Convention::rpy(), 0.7, -0.4, 2.1}).to_xyzw();
  return IdentifySample::from_quaternion({q[0], q[1], q[2], q[3]}, kAngles);
}

void BM_identify_matrix_one_sample(benchmark::State& state) {
  const std::vector<IdentifySample> s{matrix_sample()};
  for (auto _ : state) benchmark::DoNotOptimize(identify(s));
  state.counters["hypotheses"] = 576;
}
BENCHMARK(BM_identify_matrix_one_sample)->Unit(benchmark::kMicrosecond);

void BM_identify_quaternion_one_sample(benchmark::State& state) {
  const std::vector<IdentifySample> s{quaternion_sample()};
  for (auto _ : state) benchmark::DoNotOptimize(identify(s));
  state.counters["hypotheses"] = 2304;
}
BENCHMARK(BM_identify_quaternion_one_sample)->Unit(benchmark::kMicrosecond);

void BM_identify_matrix_100_samples(benchmark::State& state) {
  const std::vector<IdentifySample> s(100, matrix_sample());
  for (auto _ : state) benchmark::DoNotOptimize(identify(s));
}
BENCHMARK(BM_identify_matrix_100_samples)->Unit(benchmark::kMicrosecond);

/// The texts of the fitting groups (what the CLI and Python print), on top of the search.
void BM_identify_calls_of_the_match(benchmark::State& state) {
  const auto r = identify({matrix_sample()});
  for (auto _ : state) {
    for (const auto& g : r.groups) {
      benchmark::DoNotOptimize(reproducing_calls(g, r.kind));
      benchmark::DoNotOptimize(named_software(g, r.kind));
    }
  }
}
BENCHMARK(BM_identify_calls_of_the_match)->Unit(benchmark::kMicrosecond);

/// The peer: the same 576 matrix hypotheses by brute force with Eigen, best residual kept.
void BM_eigen_brute_force_matrix_one_sample(benchmark::State& state) {
  const IdentifySample s = matrix_sample();
  Eigen::Matrix3d M;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) M(i, j) = s.matrix(i, j);
  const Eigen::Quaterniond given(M);
  const auto conventions = all_conventions();
  static constexpr int kPerm[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2},
                                      {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (auto _ : state) {
    double best = 10;
    for (const Convention& c : conventions)
      for (const auto& p : kPerm)
        for (double scale : {1.0, kPi<double> / 180})
          for (bool transposed : {false, true}) {
            Eigen::Quaterniond q[3];
            for (int i = 0; i < 3; ++i)
              q[i] = Eigen::AngleAxisd(s.angles[std::size_t(p[i])] * scale,
                                       Eigen::Vector3d::Unit(index(c.axes[std::size_t(i)])));
            Eigen::Quaterniond r = c.is_intrinsic() ? q[0] * q[1] * q[2] : q[2] * q[1] * q[0];
            if (transposed) r = r.conjugate();
            best = std::min(best, r.angularDistance(given));
          }
    benchmark::DoNotOptimize(best);
  }
  state.counters["hypotheses"] = 576;
}
BENCHMARK(BM_eigen_brute_force_matrix_one_sample)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();

// One pose applied to 10^7 points (24 bytes in, 24 out each): gimbal's batch::apply_pose
// beside an Eigen Isometry3d loop over the same arrays and the streaming floor (a memcpy of
// the same bytes: read 240 MB, write 240 MB). Output into memory written once before (warm
// pages), so that the page faults of a fresh array do not hide the loop. docs/benchmarks.md,
// "Poses", prints the ratios of one run.
#include <Eigen/Geometry>
#include <benchmark/benchmark.h>

#include <cstring>
#include <random>
#include <vector>

#include "gimbal/batch/pose.hpp"
#include "gimbal/convert/pose_matrix4.hpp"

namespace {

constexpr std::size_t kPoints = 10'000'000;

struct Data {
  std::vector<double> points, out;
  std::array<double, 16> pose{};
  Eigen::Isometry3d iso = Eigen::Isometry3d::Identity();
  Data() : points(3 * kPoints), out(3 * kPoints, 0.0) {
    std::mt19937_64 rng(7);
    std::normal_distribution<double> n;
    for (double& v : points) v = n(rng);
    const Eigen::Quaterniond q(0.9, 0.1, -0.3, 0.2);
    iso.linear() = q.normalized().toRotationMatrix();
    iso.translation() = Eigen::Vector3d(1, -2, 3);
    gimbal::Mat3d R;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) R(i, j) = iso.linear()(i, j);
    pose = gimbal::to_matrix4(
        gimbal::Posed(
            R, gimbal::Vec3d{{iso.translation()(0), iso.translation()(1), iso.translation()(2)}}),
        gimbal::MatrixLayout::row_major);
  }
};

Data& data() {
  static Data d;
  return d;
}

void BM_Floor_Memcpy(benchmark::State& state) {
  Data& d = data();
  for (auto _ : state) {
    std::memcpy(d.out.data(), d.points.data(), d.points.size() * sizeof(double));
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kPoints));
}

void BM_Gimbal_ApplyPose(benchmark::State& state) {
  Data& d = data();
  for (auto _ : state) {
    const std::size_t bad =
        gimbal::batch::apply_pose(d.pose.data(), d.points.data(), kPoints, d.out.data());
    benchmark::DoNotOptimize(bad);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kPoints));
}

// The same calls on chunks of 10^5 points: below kStreamingPoints, so plain stores (what the
// non-temporal path gains is the difference).
void BM_Gimbal_ApplyPose_PlainStores(benchmark::State& state) {
  Data& d = data();
  constexpr std::size_t kChunk = 100'000;
  for (auto _ : state) {
    std::size_t bad = 0;
    for (std::size_t i = 0; i < kPoints; i += kChunk)
      bad += gimbal::batch::apply_pose(d.pose.data(), d.points.data() + 3 * i, kChunk,
                                       d.out.data() + 3 * i);
    benchmark::DoNotOptimize(bad);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kPoints));
}

void BM_Eigen_Isometry3d(benchmark::State& state) {
  Data& d = data();
  for (auto _ : state) {
    const Eigen::Map<const Eigen::Matrix<double, 3, Eigen::Dynamic>> in(d.points.data(), 3,
                                                                        kPoints);
    Eigen::Map<Eigen::Matrix<double, 3, Eigen::Dynamic>> out(d.out.data(), 3, kPoints);
    for (std::size_t i = 0; i < kPoints; ++i)
      out.col(static_cast<Eigen::Index>(i)) = d.iso * in.col(static_cast<Eigen::Index>(i));
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kPoints));
}

// The three in turns, twice, so drift of a noisy machine shows as disagreement between runs.
BENCHMARK(BM_Floor_Memcpy)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Gimbal_ApplyPose)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Gimbal_ApplyPose_PlainStores)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Eigen_Isometry3d)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Floor_Memcpy)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Gimbal_ApplyPose)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Gimbal_ApplyPose_PlainStores)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Eigen_Isometry3d)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();

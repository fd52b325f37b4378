// One pose applied to 10^7 points (24 bytes in, 24 out each): gimbal's batch::apply_pose
// beside an Eigen Isometry3d loop over the same arrays and the streaming floors of the same
// bytes (read 240 MB, write 240 MB), one for each kind of store: glibc's memcpy (at this size
// it writes with non-temporal stores, as apply_pose does above kStreamingPoints), a copy loop
// with non-temporal stores (AVX2 where the CPU has it, the same store kind as gimbal's kernel)
// and one with plain stores (which, like Eigen's loop and gimbal's plain path, first read each
// output line: read for ownership). Output into memory written once before (warm pages), so that
// the page faults of a fresh array do not hide the loop. docs/benchmarks.md, "Poses", prints the
// ratios of one run.
#include <Eigen/Geometry>
#include <benchmark/benchmark.h>

#include <array>
#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include <immintrin.h>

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

// The same bytes through a loop of loads and non-temporal stores, two cache lines a round, at
// the widest width the CPU has of AVX2 (32 bytes) or SSE2 (16): the floor for a kernel that
// streams its output, as apply_pose does beyond 2^17 points. (glibc's memcpy, above, streams
// too, with more tricks: copying four pages at a time, prefetching.)
__attribute__((target("avx2"))) void stream_copy_avx2(const double* in, double* out,
                                                      std::size_t n) {
  std::size_t i = 0;
  for (; i + 16 <= n; i += 16) {
    const __m256d a = _mm256_loadu_pd(in + i), b = _mm256_loadu_pd(in + i + 4),
                  c = _mm256_loadu_pd(in + i + 8), e = _mm256_loadu_pd(in + i + 12);
    _mm256_stream_pd(out + i, a);
    _mm256_stream_pd(out + i + 4, b);
    _mm256_stream_pd(out + i + 8, c);
    _mm256_stream_pd(out + i + 12, e);
  }
  for (; i < n; ++i) out[i] = in[i];
  _mm_sfence();
}

void stream_copy_sse2(const double* in, double* out, std::size_t n) {
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8)
    for (std::size_t k = 0; k < 8; k += 2) _mm_stream_pd(out + i + k, _mm_loadu_pd(in + i + k));
  for (; i < n; ++i) out[i] = in[i];
  _mm_sfence();
}

void BM_Floor_StreamCopy(benchmark::State& state) {
  Data& d = data();
  const std::size_t n = d.points.size();
  // The stores need the output aligned to their width: a 64-byte aligned copy of the arrays.
  static std::vector<double> in(n + 8), out(n + 8);
  const auto aligned = [](std::vector<double>& v) {
    const auto a = reinterpret_cast<std::uintptr_t>(v.data());
    return v.data() + ((64 - a % 64) % 64) / sizeof(double);
  };
  double* src = aligned(in);
  double* dst = aligned(out);
  std::memcpy(src, d.points.data(), n * sizeof(double));
  const bool avx2 = __builtin_cpu_supports("avx2");
  for (auto _ : state) {
    if (avx2)
      stream_copy_avx2(src, dst, n);
    else
      stream_copy_sse2(src, dst, n);
    benchmark::ClobberMemory();
  }
  state.SetLabel(avx2 ? "AVX2" : "SSE2");
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kPoints));
}

// The same bytes through plain stores (x + 0.0 keeps the compiler from calling memcpy): the
// floor for a kernel whose output goes through the cache.
void BM_Floor_PlainCopy(benchmark::State& state) {
  Data& d = data();
  const std::size_t n = d.points.size();
  for (auto _ : state) {
    const double* in = d.points.data();
    double* out = d.out.data();
    for (std::size_t i = 0; i < n; ++i) out[i] = in[i] + 0.0;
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

// ---- 10^6 poses (128 MB): inverse, compose, apply to 10^6 points, the input check on ----

constexpr std::size_t kPoses = 1'000'000;

struct PoseData {
  std::vector<double> a, b, out, points, out3;
  PoseData()
      : a(16 * kPoses),
        b(16 * kPoses),
        out(16 * kPoses, 0.0),
        points(3 * kPoses),
        out3(3 * kPoses, 0.0) {
    std::mt19937_64 rng(8);
    std::normal_distribution<double> n;
    for (std::size_t i = 0; i < kPoses; ++i)
      for (auto* v : {&a, &b}) {
        const Eigen::Quaterniond q =
            Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized();
        const Eigen::Matrix3d R = q.toRotationMatrix();
        double* m = v->data() + 16 * i;
        for (int r = 0; r < 3; ++r) {
          for (int c = 0; c < 3; ++c) m[4 * r + c] = R(r, c);
          m[4 * r + 3] = n(rng);
        }
        m[12] = m[13] = m[14] = 0;
        m[15] = 1;
      }
    for (double& v : points) v = n(rng);
  }
};

PoseData& poses() {
  static PoseData d;
  return d;
}

gimbal::batch::BatchOptions checked() {
  gimbal::batch::BatchOptions o;
  o.rotation_tolerance = 1e-5;  // gimbal::kInputTolerance, the Python default
  return o;
}

// memcpy of one pose array (128 MB in, 128 MB out): the floor of inverse exactly; compose reads
// twice as much (floor 1.5x this), apply N to N reads 128 + 24 MB and writes 24 (floor 0.69x).
void BM_Floor_Memcpy_Poses(benchmark::State& state) {
  PoseData& d = poses();
  for (auto _ : state) {
    std::memcpy(d.out.data(), d.a.data(), d.a.size() * sizeof(double));
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kPoses));
}

void BM_Gimbal_InversePoses(benchmark::State& state) {
  PoseData& d = poses();
  const auto o = checked();
  for (auto _ : state) {
    benchmark::DoNotOptimize(gimbal::batch::inverse_poses(d.a.data(), kPoses, d.out.data(), o));
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kPoses));
}

void BM_Gimbal_ComposePoses(benchmark::State& state) {
  PoseData& d = poses();
  const auto o = checked();
  for (auto _ : state) {
    benchmark::DoNotOptimize(gimbal::batch::compose_poses(d.a.data(), kPoses, d.b.data(), kPoses,
                                                          kPoses, d.out.data(), o));
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kPoses));
}

void BM_Gimbal_ApplyPoses(benchmark::State& state) {
  PoseData& d = poses();
  const auto o = checked();
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        gimbal::batch::apply_poses(d.a.data(), d.points.data(), kPoses, d.out3.data(), false, o));
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kPoses));
}

// The Eigen loop a C++ user writes for the inverse: Isometry3d::inverse(Isometry) per pose.
void BM_Eigen_InverseIsometry3d(benchmark::State& state) {
  PoseData& d = poses();
  for (auto _ : state) {
    for (std::size_t i = 0; i < kPoses; ++i) {
      Eigen::Isometry3d T;
      T.matrix() =
          Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(d.a.data() + 16 * i);
      Eigen::Map<Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(d.out.data() + 16 * i) =
          T.inverse(Eigen::Isometry).matrix();
    }
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kPoses));
}

// All in turns, twice, so drift of a noisy machine shows as disagreement between the passes.
BENCHMARK(BM_Floor_Memcpy)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Floor_StreamCopy)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Gimbal_ApplyPose)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Floor_PlainCopy)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Gimbal_ApplyPose_PlainStores)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Eigen_Isometry3d)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Floor_Memcpy)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Floor_StreamCopy)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Gimbal_ApplyPose)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Floor_PlainCopy)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Gimbal_ApplyPose_PlainStores)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Eigen_Isometry3d)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Floor_Memcpy_Poses)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Gimbal_InversePoses)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Gimbal_ComposePoses)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Gimbal_ApplyPoses)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Eigen_InverseIsometry3d)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();

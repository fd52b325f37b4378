// gimbal batch vs gimbal scalar vs Eigen 3.4, in one process, on the same arrays:
// N = 10^6 random rotations (row-major matrices, ZYX angles, w x y z quaternions), double and
// float. Items are rotations, so items_per_second is rotations per second.
//   matrix -> ZYX   gimbal batch (1, 2 threads) | gimbal scalar to_euler loop |
//                   Eigen Matrix3::eulerAngles(2, 1, 0) loop | Eigen EulerAnglesZYX(R) loop
//   ZYX -> matrix   batch | scalar to_matrix | Eigen AngleAxis product |
//   EulerAnglesZYX::toRotationMatrix matrix -> quat  batch | scalar to_quaternion | Eigen
//   Quaternion(Matrix3) quat -> matrix  batch | scalar to_matrix | Eigen
//   Quaternion::toRotationMatrix matrix -> ZXZ   batch | scalar | Eigen eulerAngles(2, 0, 2) |
//   EulerAnglesZXZ (proper Euler)   quat conjugate  batch | scalar conjugate | Eigen conjugate
// plus the batch with its input checks on (rotation_tolerance for matrix input, unit_tolerance
// for quaternion input, at kInputTolerance), to price them against the batch without,
// and, per operation, its two floors (floors.hpp): StreamFloor (the same bytes in and out,
// nothing computed; 1 and 2 threads) and ComputeFloor (its atan2 / sincos calls alone, SLEEF
// u35, L1-resident data), and matrix -> ZYX / quaternion on L2-resident data (GimbalHot).
// Run bench/run_batch.sh for the side-by-side table (docs/benchmarks.md).

#include <Eigen/Geometry>
#include <benchmark/benchmark.h>
#include <unsupported/Eigen/EulerAngles>

#include <cmath>
#include <random>
#include <vector>

#include "floors.hpp"
#include "gimbal/batch/batch.hpp"
#include "gimbal/convert/euler_to_matrix.hpp"
#include "gimbal/convert/matrix_to_euler.hpp"
#include "gimbal/convert/quaternion_matrix.hpp"
#include "gimbal/convert/rotation_check.hpp"
#include "gimbal/core/quaternion.hpp"

namespace {

constexpr std::size_t kN = 1000000;

template <class T>
struct Data {
  std::vector<T> matrices, angles, quats;  // inputs
  std::vector<T> out9, out4, out3;         // outputs
  Data()
      : matrices(9 * kN), angles(3 * kN), quats(4 * kN), out9(9 * kN), out4(4 * kN), out3(3 * kN) {
    std::mt19937_64 rng(12345);
    std::normal_distribution<double> g;
    const auto zyx = gimbal::Convention::zyx_intrinsic();
    for (std::size_t i = 0; i < kN; ++i) {
      const auto q = gimbal::Quaternion<double>::from_wxyz(g(rng), g(rng), g(rng), g(rng))
                         .normalized()
                         .canonical();
      const auto m = gimbal::to_matrix(q);
      const auto e = gimbal::to_euler(m, zyx).angles;
      const auto w = q.to_wxyz();
      for (int k = 0; k < 9; ++k) matrices[9 * i + k] = static_cast<T>(m.m[k]);
      for (int k = 0; k < 4; ++k) quats[4 * i + k] = static_cast<T>(w[k]);
      const auto a = e.angles();
      for (int k = 0; k < 3; ++k) angles[3 * i + k] = static_cast<T>(a[k]);
    }
  }
};

template <class T>
Data<T>& data() {
  static Data<T> d;
  return d;
}

template <class T>
void finish(benchmark::State& state, std::vector<T>& out) {
  benchmark::DoNotOptimize(out.data());
  benchmark::ClobberMemory();
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kN));
}

/// The input checks the Python module and the CLI use: rotation_tolerance and unit_tolerance
/// at kInputTolerance.
template <class T>
gimbal::batch::EulerBatchOptions checked_options() {
  gimbal::batch::EulerBatchOptions o;
  o.rotation_tolerance = static_cast<double>(gimbal::kInputTolerance<T>);
  o.unit_tolerance = static_cast<double>(gimbal::kInputTolerance<T>);
  return o;
}

template <class T>
using EigenRowMajor = Eigen::Matrix<T, 3, 3, Eigen::RowMajor>;

// ---- matrix -> ZYX ----

template <class T>
void BM_MatrixToZYX_GimbalBatch(benchmark::State& state) {
  auto& d = data<T>();
  gimbal::batch::EulerBatchOptions o;
  o.threads = static_cast<unsigned>(state.range(0));
  for (auto _ : state)
    benchmark::DoNotOptimize(gimbal::batch::matrix_to_euler(
        d.matrices.data(), kN, gimbal::Convention::zyx_intrinsic(), d.out3.data(), o));
  finish(state, d.out3);
}

// The same calls on the first kHot matrices only (L2-resident, 192 KiB of double input and
// output), kN / kHot times: the kernel's arithmetic without the memory traffic. Its time
// against the streaming run's tells how much of that run waits on memory.
constexpr std::size_t kHot = 2048;

template <class T>
void hot(benchmark::State& state, const std::vector<T>& in, std::size_t in_per, std::vector<T>& out,
         std::size_t out_per, void (*call)(const T*, std::size_t, T*)) {
  for (auto _ : state)
    for (std::size_t r = 0; r < kN / kHot; ++r)
      call(in.data() + in_per * kHot * (r % 2), kHot, out.data() + out_per * kHot * (r % 2));
  benchmark::DoNotOptimize(out.data());
  benchmark::ClobberMemory();
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * (kN / kHot) * kHot));
}

template <class T>
void BM_MatrixToZYX_GimbalHot(benchmark::State& state) {
  hot<T>(state, data<T>().matrices, 9, data<T>().out3, 3, [](const T* m, std::size_t n, T* a) {
    benchmark::DoNotOptimize(
        gimbal::batch::matrix_to_euler(m, n, gimbal::Convention::zyx_intrinsic(), a));
  });
}

template <class T>
void BM_MatrixToQuaternion_GimbalHot(benchmark::State& state) {
  hot<T>(state, data<T>().matrices, 9, data<T>().out4, 4, [](const T* m, std::size_t n, T* q) {
    benchmark::DoNotOptimize(
        gimbal::batch::matrix_to_quaternion(m, n, gimbal::QuaternionOrder::wxyz, q));
  });
}

template <class T>
void BM_MatrixToZYX_GimbalChecked(benchmark::State& state) {
  auto& d = data<T>();
  const gimbal::batch::EulerBatchOptions o = checked_options<T>();
  for (auto _ : state)
    benchmark::DoNotOptimize(gimbal::batch::matrix_to_euler(
        d.matrices.data(), kN, gimbal::Convention::zyx_intrinsic(), d.out3.data(), o));
  finish(state, d.out3);
}

template <class T>
void BM_MatrixToZYX_GimbalScalar(benchmark::State& state) {
  auto& d = data<T>();
  const auto conv = gimbal::Convention::zyx_intrinsic();
  for (auto _ : state)
    for (std::size_t i = 0; i < kN; ++i) {
      const auto m = gimbal::Mat3<T>::from_row_major(d.matrices.data() + 9 * i);
      gimbal::to_euler(m, conv).angles.store(d.out3.data() + 3 * i);
    }
  finish(state, d.out3);
}

template <class T>
void BM_MatrixToZYX_EigenEulerAngles(benchmark::State& state) {
  auto& d = data<T>();
  for (auto _ : state)
    for (std::size_t i = 0; i < kN; ++i) {
      const Eigen::Map<const EigenRowMajor<T>> r(d.matrices.data() + 9 * i);
      const Eigen::Matrix<T, 3, 3> m = r;
      const Eigen::Matrix<T, 3, 1> e = m.eulerAngles(2, 1, 0);
      d.out3[3 * i] = e[0];
      d.out3[3 * i + 1] = e[1];
      d.out3[3 * i + 2] = e[2];
    }
  finish(state, d.out3);
}

template <class T>
void BM_MatrixToZYX_EigenModule(benchmark::State& state) {
  auto& d = data<T>();
  for (auto _ : state)
    for (std::size_t i = 0; i < kN; ++i) {
      const Eigen::Map<const EigenRowMajor<T>> r(d.matrices.data() + 9 * i);
      const Eigen::Matrix<T, 3, 3> m = r;
      const Eigen::EulerAngles<T, Eigen::EulerSystemZYX> e(m);
      d.out3[3 * i] = e.alpha();
      d.out3[3 * i + 1] = e.beta();
      d.out3[3 * i + 2] = e.gamma();
    }
  finish(state, d.out3);
}

// ---- ZYX -> matrix ----

template <class T>
void store_matrix(const Eigen::Matrix<T, 3, 3>& m, T* p) {
  Eigen::Map<EigenRowMajor<T>> out(p);
  out = m;
}

template <class T>
void BM_ZYXToMatrix_GimbalBatch(benchmark::State& state) {
  auto& d = data<T>();
  gimbal::batch::BatchOptions o;
  o.threads = static_cast<unsigned>(state.range(0));
  for (auto _ : state)
    benchmark::DoNotOptimize(gimbal::batch::euler_to_matrix(
        d.angles.data(), kN, gimbal::Convention::zyx_intrinsic(), d.out9.data(), o));
  finish(state, d.out9);
}

template <class T>
void BM_ZYXToMatrix_GimbalScalar(benchmark::State& state) {
  auto& d = data<T>();
  const auto conv = gimbal::Convention::zyx_intrinsic();
  for (auto _ : state)
    for (std::size_t i = 0; i < kN; ++i) {
      const auto e = gimbal::EulerAngles<T>::from(conv, d.angles.data() + 3 * i);
      gimbal::to_matrix(e).to_row_major(d.out9.data() + 9 * i);
    }
  finish(state, d.out9);
}

template <class T>
void BM_ZYXToMatrix_EigenAngleAxis(benchmark::State& state) {
  auto& d = data<T>();
  using V3 = Eigen::Matrix<T, 3, 1>;
  for (auto _ : state)
    for (std::size_t i = 0; i < kN; ++i) {
      const T* a = d.angles.data() + 3 * i;
      const Eigen::Matrix<T, 3, 3> m =
          (Eigen::AngleAxis<T>(a[0], V3::UnitZ()) * Eigen::AngleAxis<T>(a[1], V3::UnitY()) *
           Eigen::AngleAxis<T>(a[2], V3::UnitX()))
              .toRotationMatrix();
      store_matrix<T>(m, d.out9.data() + 9 * i);
    }
  finish(state, d.out9);
}

template <class T>
void BM_ZYXToMatrix_EigenModule(benchmark::State& state) {
  auto& d = data<T>();
  for (auto _ : state)
    for (std::size_t i = 0; i < kN; ++i) {
      const T* a = d.angles.data() + 3 * i;
      const Eigen::EulerAngles<T, Eigen::EulerSystemZYX> e(a[0], a[1], a[2]);
      store_matrix<T>(e.toRotationMatrix(), d.out9.data() + 9 * i);
    }
  finish(state, d.out9);
}

// ---- matrix -> quaternion ----

template <class T>
void BM_MatrixToQuaternion_GimbalBatch(benchmark::State& state) {
  auto& d = data<T>();
  gimbal::batch::BatchOptions o;
  o.threads = static_cast<unsigned>(state.range(0));
  for (auto _ : state)
    benchmark::DoNotOptimize(gimbal::batch::matrix_to_quaternion(
        d.matrices.data(), kN, gimbal::QuaternionOrder::wxyz, d.out4.data(), o));
  finish(state, d.out4);
}

template <class T>
void BM_MatrixToQuaternion_GimbalChecked(benchmark::State& state) {
  auto& d = data<T>();
  const gimbal::batch::BatchOptions o = checked_options<T>();
  for (auto _ : state)
    benchmark::DoNotOptimize(gimbal::batch::matrix_to_quaternion(
        d.matrices.data(), kN, gimbal::QuaternionOrder::wxyz, d.out4.data(), o));
  finish(state, d.out4);
}

template <class T>
void BM_MatrixToQuaternion_GimbalScalar(benchmark::State& state) {
  auto& d = data<T>();
  for (auto _ : state)
    for (std::size_t i = 0; i < kN; ++i) {
      const auto m = gimbal::Mat3<T>::from_row_major(d.matrices.data() + 9 * i);
      gimbal::to_quaternion(m).store(gimbal::QuaternionOrder::wxyz, d.out4.data() + 4 * i);
    }
  finish(state, d.out4);
}

template <class T>
void BM_MatrixToQuaternion_EigenQuaternion(benchmark::State& state) {
  auto& d = data<T>();
  for (auto _ : state)
    for (std::size_t i = 0; i < kN; ++i) {
      const Eigen::Map<const EigenRowMajor<T>> r(d.matrices.data() + 9 * i);
      const Eigen::Matrix<T, 3, 3> m = r;
      const Eigen::Quaternion<T> q(m);
      T* o = d.out4.data() + 4 * i;
      o[0] = q.w();
      o[1] = q.x();
      o[2] = q.y();
      o[3] = q.z();
    }
  finish(state, d.out4);
}

// ---- quaternion -> matrix ----

template <class T>
void BM_QuaternionToMatrix_GimbalBatch(benchmark::State& state) {
  auto& d = data<T>();
  gimbal::batch::BatchOptions o;
  o.threads = static_cast<unsigned>(state.range(0));
  for (auto _ : state)
    benchmark::DoNotOptimize(gimbal::batch::quaternion_to_matrix(
        d.quats.data(), kN, gimbal::QuaternionOrder::wxyz, d.out9.data(), o));
  finish(state, d.out9);
}

template <class T>
void BM_QuaternionToMatrix_GimbalChecked(benchmark::State& state) {
  auto& d = data<T>();
  const gimbal::batch::BatchOptions o = checked_options<T>();
  for (auto _ : state)
    benchmark::DoNotOptimize(gimbal::batch::quaternion_to_matrix(
        d.quats.data(), kN, gimbal::QuaternionOrder::wxyz, d.out9.data(), o));
  finish(state, d.out9);
}

template <class T>
void BM_QuaternionToMatrix_GimbalScalar(benchmark::State& state) {
  auto& d = data<T>();
  for (auto _ : state)
    for (std::size_t i = 0; i < kN; ++i) {
      const auto q =
          gimbal::Quaternion<T>::from(gimbal::QuaternionOrder::wxyz, d.quats.data() + 4 * i);
      gimbal::to_matrix(q).to_row_major(d.out9.data() + 9 * i);
    }
  finish(state, d.out9);
}

template <class T>
void BM_QuaternionToMatrix_EigenQuaternion(benchmark::State& state) {
  auto& d = data<T>();
  for (auto _ : state)
    for (std::size_t i = 0; i < kN; ++i) {
      const T* p = d.quats.data() + 4 * i;
      const Eigen::Quaternion<T> q(p[0], p[1], p[2], p[3]);  // Eigen's constructor is (w, x, y, z)
      store_matrix<T>(q.toRotationMatrix(), d.out9.data() + 9 * i);
    }
  finish(state, d.out9);
}

// ---- quaternion conjugate (w's sign kept: gimbal.Rotation.inv) ----

template <class T>
void BM_QuaternionConjugate_GimbalBatch(benchmark::State& state) {
  auto& d = data<T>();
  gimbal::batch::BatchOptions o;
  o.threads = static_cast<unsigned>(state.range(0));
  for (auto _ : state)
    benchmark::DoNotOptimize(gimbal::batch::conjugate_quaternions(
        d.quats.data(), kN, gimbal::QuaternionOrder::wxyz, d.out4.data(), o));
  finish(state, d.out4);
}

template <class T>
void BM_QuaternionConjugate_GimbalScalar(benchmark::State& state) {
  auto& d = data<T>();
  for (auto _ : state)
    for (std::size_t i = 0; i < kN; ++i)
      gimbal::Quaternion<T>::from(gimbal::QuaternionOrder::wxyz, d.quats.data() + 4 * i)
          .conjugate()
          .store(gimbal::QuaternionOrder::wxyz, d.out4.data() + 4 * i);
  finish(state, d.out4);
}

template <class T>
void BM_QuaternionConjugate_EigenConjugate(benchmark::State& state) {
  auto& d = data<T>();
  for (auto _ : state)
    for (std::size_t i = 0; i < kN; ++i) {
      const T* p = d.quats.data() + 4 * i;
      const Eigen::Quaternion<T> q = Eigen::Quaternion<T>(p[0], p[1], p[2], p[3]).conjugate();
      T* o = d.out4.data() + 4 * i;
      o[0] = q.w();
      o[1] = q.x();
      o[2] = q.y();
      o[3] = q.z();
    }
  finish(state, d.out4);
}

// ---- floors (floors.hpp): the same bytes streamed, and the transcendental calls alone ----

template <class T>
void stream(benchmark::State& state, const std::vector<T>& in, std::size_t in_per,
            std::vector<T>& out, std::size_t out_per) {
  const unsigned threads = static_cast<unsigned>(state.range(0));
  for (auto _ : state)
    gimbal_bench::stream_floor(in.data(), in_per, out.data(), out_per, kN, threads);
  finish(state, out);
}

template <class T>
void BM_MatrixToZYX_StreamFloor(benchmark::State& state) {
  stream(state, data<T>().matrices, 9, data<T>().out3, 3);
}
template <class T>
void BM_MatrixToZXZ_StreamFloor(benchmark::State& state) {
  stream(state, data<T>().matrices, 9, data<T>().out3, 3);
}
template <class T>
void BM_ZYXToMatrix_StreamFloor(benchmark::State& state) {
  stream(state, data<T>().angles, 3, data<T>().out9, 9);
}
template <class T>
void BM_MatrixToQuaternion_StreamFloor(benchmark::State& state) {
  stream(state, data<T>().matrices, 9, data<T>().out4, 4);
}
template <class T>
void BM_QuaternionToMatrix_StreamFloor(benchmark::State& state) {
  stream(state, data<T>().quats, 4, data<T>().out9, 9);
}
template <class T>
void BM_QuaternionConjugate_StreamFloor(benchmark::State& state) {
  stream(state, data<T>().quats, 4, data<T>().out4, 4);
}

// matrix -> Euler: 3 atan2 per rotation; Euler -> matrix: 3 sincos.
template <class T>
void atan2_floor(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(gimbal_bench::atan2_floor(3 * kN, T()));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kN));
  state.SetLabel(gimbal_bench::floor_target());
}
template <class T>
void BM_MatrixToZYX_ComputeFloor(benchmark::State& state) {
  atan2_floor<T>(state);
}
template <class T>
void BM_MatrixToZXZ_ComputeFloor(benchmark::State& state) {
  atan2_floor<T>(state);
}
template <class T>
void BM_ZYXToMatrix_ComputeFloor(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(gimbal_bench::sincos_floor(3 * kN, T()));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kN));
  state.SetLabel(gimbal_bench::floor_target());
}

// atan2 alone, L1-resident (10^6 calls per iteration; items are calls): SLEEF u35, SLEEF u10
// (what the engine used before) and the engine's own.
template <class T>
void atan2_alone(benchmark::State& state, int which) {
  for (auto _ : state) benchmark::DoNotOptimize(gimbal_bench::atan2_alone(kN, which, T()));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kN));
  state.SetLabel(gimbal_bench::floor_target());
}
template <class T>
void BM_Atan2Alone_SleefU35(benchmark::State& state) {
  atan2_alone<T>(state, 0);
}
template <class T>
void BM_Atan2Alone_SleefU10(benchmark::State& state) {
  atan2_alone<T>(state, 1);
}
template <class T>
void BM_Atan2Alone_Gimbal(benchmark::State& state) {
  atan2_alone<T>(state, 2);
}

// ---- matrix -> ZXZ (proper Euler) ----

template <class T>
void BM_MatrixToZXZ_GimbalBatch(benchmark::State& state) {
  auto& d = data<T>();
  gimbal::batch::EulerBatchOptions o;
  o.threads = static_cast<unsigned>(state.range(0));
  const auto zxz = gimbal::Convention::parse("ZXZ").value();
  for (auto _ : state)
    benchmark::DoNotOptimize(
        gimbal::batch::matrix_to_euler(d.matrices.data(), kN, zxz, d.out3.data(), o));
  finish(state, d.out3);
}

template <class T>
void BM_MatrixToZXZ_GimbalScalar(benchmark::State& state) {
  auto& d = data<T>();
  const auto conv = gimbal::Convention::parse("ZXZ").value();
  for (auto _ : state)
    for (std::size_t i = 0; i < kN; ++i) {
      gimbal::Mat3<T> m;
      std::memcpy(m.m.data(), d.matrices.data() + 9 * i, sizeof(T) * 9);
      const auto e = gimbal::to_euler(m, conv).angles;
      d.out3[3 * i] = e.first;
      d.out3[3 * i + 1] = e.second;
      d.out3[3 * i + 2] = e.third;
    }
  finish(state, d.out3);
}

template <class T>
void BM_MatrixToZXZ_EigenEulerAngles(benchmark::State& state) {
  auto& d = data<T>();
  for (auto _ : state)
    for (std::size_t i = 0; i < kN; ++i) {
      const Eigen::Map<const EigenRowMajor<T>> r(d.matrices.data() + 9 * i);
      const Eigen::Matrix<T, 3, 3> m = r;
      const Eigen::Matrix<T, 3, 1> e = m.eulerAngles(2, 0, 2);
      d.out3[3 * i] = e[0];
      d.out3[3 * i + 1] = e[1];
      d.out3[3 * i + 2] = e[2];
    }
  finish(state, d.out3);
}

template <class T>
void BM_MatrixToZXZ_EigenModule(benchmark::State& state) {
  auto& d = data<T>();
  for (auto _ : state)
    for (std::size_t i = 0; i < kN; ++i) {
      const Eigen::Map<const EigenRowMajor<T>> r(d.matrices.data() + 9 * i);
      const Eigen::Matrix<T, 3, 3> m = r;
      const Eigen::EulerAngles<T, Eigen::EulerSystemZXZ> e(m);
      d.out3[3 * i] = e.alpha();
      d.out3[3 * i + 1] = e.beta();
      d.out3[3 * i + 2] = e.gamma();
    }
  finish(state, d.out3);
}

#define GIMBAL_BENCH_BOTH(name)                                                   \
  BENCHMARK_TEMPLATE(name, double)->Unit(benchmark::kMillisecond)->UseRealTime(); \
  BENCHMARK_TEMPLATE(name, float)->Unit(benchmark::kMillisecond)->UseRealTime();
#define GIMBAL_BENCH_THREADS(name)                                                                \
  BENCHMARK_TEMPLATE(name, double)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime(); \
  BENCHMARK_TEMPLATE(name, float)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

GIMBAL_BENCH_THREADS(BM_MatrixToZYX_GimbalBatch)
GIMBAL_BENCH_BOTH(BM_MatrixToZYX_GimbalChecked)
GIMBAL_BENCH_BOTH(BM_MatrixToZYX_GimbalHot)
GIMBAL_BENCH_BOTH(BM_MatrixToQuaternion_GimbalHot)
GIMBAL_BENCH_BOTH(BM_MatrixToZYX_GimbalScalar)
GIMBAL_BENCH_BOTH(BM_MatrixToZYX_EigenEulerAngles)
GIMBAL_BENCH_BOTH(BM_MatrixToZYX_EigenModule)
GIMBAL_BENCH_THREADS(BM_ZYXToMatrix_GimbalBatch)
GIMBAL_BENCH_BOTH(BM_ZYXToMatrix_GimbalScalar)
GIMBAL_BENCH_BOTH(BM_ZYXToMatrix_EigenAngleAxis)
GIMBAL_BENCH_BOTH(BM_ZYXToMatrix_EigenModule)
GIMBAL_BENCH_THREADS(BM_MatrixToQuaternion_GimbalBatch)
GIMBAL_BENCH_BOTH(BM_MatrixToQuaternion_GimbalChecked)
GIMBAL_BENCH_BOTH(BM_MatrixToQuaternion_GimbalScalar)
GIMBAL_BENCH_BOTH(BM_MatrixToQuaternion_EigenQuaternion)
GIMBAL_BENCH_THREADS(BM_QuaternionToMatrix_GimbalBatch)
GIMBAL_BENCH_BOTH(BM_QuaternionToMatrix_GimbalChecked)
GIMBAL_BENCH_BOTH(BM_QuaternionToMatrix_GimbalScalar)
GIMBAL_BENCH_BOTH(BM_QuaternionToMatrix_EigenQuaternion)
GIMBAL_BENCH_THREADS(BM_QuaternionConjugate_GimbalBatch)
GIMBAL_BENCH_BOTH(BM_QuaternionConjugate_GimbalScalar)
GIMBAL_BENCH_BOTH(BM_QuaternionConjugate_EigenConjugate)
GIMBAL_BENCH_THREADS(BM_MatrixToZXZ_GimbalBatch)
GIMBAL_BENCH_BOTH(BM_MatrixToZXZ_GimbalScalar)
GIMBAL_BENCH_BOTH(BM_MatrixToZXZ_EigenEulerAngles)
GIMBAL_BENCH_BOTH(BM_MatrixToZXZ_EigenModule)
GIMBAL_BENCH_THREADS(BM_MatrixToZYX_StreamFloor)
GIMBAL_BENCH_THREADS(BM_MatrixToZXZ_StreamFloor)
GIMBAL_BENCH_THREADS(BM_ZYXToMatrix_StreamFloor)
GIMBAL_BENCH_THREADS(BM_MatrixToQuaternion_StreamFloor)
GIMBAL_BENCH_THREADS(BM_QuaternionToMatrix_StreamFloor)
GIMBAL_BENCH_THREADS(BM_QuaternionConjugate_StreamFloor)
GIMBAL_BENCH_BOTH(BM_MatrixToZYX_ComputeFloor)
GIMBAL_BENCH_BOTH(BM_MatrixToZXZ_ComputeFloor)
GIMBAL_BENCH_BOTH(BM_ZYXToMatrix_ComputeFloor)
GIMBAL_BENCH_BOTH(BM_Atan2Alone_SleefU35)
GIMBAL_BENCH_BOTH(BM_Atan2Alone_SleefU10)
GIMBAL_BENCH_BOTH(BM_Atan2Alone_Gimbal)

}  // namespace

BENCHMARK_MAIN();

# Benchmarks (GIMBAL_BUILD_BENCH): Google Benchmark suites that run gimbal's batch and scalar
# paths beside Eigen 3.4 on the same arrays; run_batch.sh prints them side by side as ratios.
find_package(benchmark REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_executable(bench_batch bench_batch.cpp)
target_link_libraries(bench_batch PRIVATE gimbal::batch benchmark::benchmark Eigen3::Eigen)
gimbal_set_warnings(bench_batch)
# The Eigen peers are compiled as their users would: -O3 (Release), no -march, no fast-math.

add_subdirectory(cli)

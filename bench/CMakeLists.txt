# Benchmarks (GIMBAL_BUILD_BENCH): Google Benchmark suites that run gimbal's batch and scalar
# paths beside Eigen 3.4 on the same arrays, and the limits they are measured against
# (floors.cpp: streaming the same bytes; SLEEF's fastest atan2 / sincos alone); run_batch.sh
# prints them side by side as ratios.
find_package(benchmark REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
# The engine's own dependencies, for floors.cpp (imported targets are local to their folder).
find_package(hwy CONFIG REQUIRED)
find_package(SLEEF REQUIRED)
find_package(Threads REQUIRED)

add_executable(bench_batch bench_batch.cpp floors.cpp)
target_link_libraries(bench_batch PRIVATE gimbal::batch benchmark::benchmark Eigen3::Eigen
                      hwy::hwy SLEEF::sleef Threads::Threads)
target_include_directories(bench_batch PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                           ${PROJECT_SOURCE_DIR}/src/batch)
# floors.cpp: the engine's Highway set-up (hwy::hwy's shared libhwy, no SSSE3 target).
set_source_files_properties(floors.cpp PROPERTIES COMPILE_DEFINITIONS
                            "HWY_DISABLED_TARGETS=HWY_SSSE3"
                            COMPILE_OPTIONS -ffp-contract=off)
gimbal_set_warnings(bench_batch)
# The Eigen peers are compiled as their users would: -O3 (Release), no -march, no fast-math.

# Poses: one pose applied to 10^7 points, beside Eigen's Isometry3d and a memcpy floor.
add_executable(bench_pose bench_pose.cpp)
target_link_libraries(bench_pose PRIVATE gimbal::batch benchmark::benchmark Eigen3::Eigen)
gimbal_set_warnings(bench_pose)

# identify(): one sample against the whole hypothesis space, beside an Eigen brute force.
add_executable(bench_identify bench_identify.cpp)
target_link_libraries(bench_identify PRIVATE gimbal::gimbal benchmark::benchmark Eigen3::Eigen)
gimbal_set_warnings(bench_identify)

add_subdirectory(cli)

# gimbal::batch: the compiled batch engine. SIMD kernels for SSE4, AVX2 and AVX-512 (Highway
# targets, runtime dispatch) with their own 1-ulp vector atan2 / sin / cos (SLEEF beyond their
# range); see docs/batch.md.
find_package(Threads REQUIRED)
find_package(hwy CONFIG QUIET)
find_package(SLEEF QUIET)  # cmake/FindSLEEF.cmake
if(NOT hwy_FOUND OR NOT SLEEF_FOUND)
  message(FATAL_ERROR "gimbal::batch needs Google Highway and SLEEF (Debian: libhwy-dev "
                      "libsleef-dev; scripts/setup.sh installs them), or -DGIMBAL_BUILD_BATCH=OFF")
endif()

add_library(gimbal_batch STATIC
  batch.cpp
  dispatch.cpp
  kernel_matrix_to_euler.cpp
  kernel_euler_to_matrix.cpp
  kernel_euler_to_quaternion.cpp
  kernel_quaternion.cpp
  pose.cpp
  kernel_pose.cpp
  kernel_rotvec.cpp
  kernel_rotation_ops.cpp
  rotation_ops.cpp)
add_library(gimbal::batch ALIAS gimbal_batch)
# SLEEF's AVX2 and AVX-512 sincos behind plain pointers, in files compiled with those ISAs as
# a whole (sleef_calls.hpp: clang passes a 256/512-bit vector to an external function in
# memory unless the whole file has AVX). tests/batch (test_batch_math) links these objects too.
add_library(gimbal_batch_sleef OBJECT sleef_avx2.cpp sleef_avx512.cpp)
set_source_files_properties(sleef_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
set_source_files_properties(sleef_avx512.cpp PROPERTIES COMPILE_OPTIONS "-mavx512f")
target_compile_features(gimbal_batch_sleef PRIVATE cxx_std_17)
target_link_libraries(gimbal_batch_sleef PRIVATE SLEEF::sleef)
set_target_properties(gimbal_batch_sleef PROPERTIES POSITION_INDEPENDENT_CODE ON)
gimbal_set_warnings(gimbal_batch_sleef)
target_sources(gimbal_batch PRIVATE $<TARGET_OBJECTS:gimbal_batch_sleef>)
target_link_libraries(gimbal_batch PUBLIC gimbal::gimbal)
# Private, but a static library's private links reach its users: gimbalConfig.cmake finds
# hwy, SLEEF and Threads again for them (find_dependency).
target_link_libraries(gimbal_batch PRIVATE hwy::hwy SLEEF::sleef Threads::Threads)
target_include_directories(gimbal_batch PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# hwy::hwy brings HWY_SHARED_DEFINE (Debian's shared libhwy). SSSE3 is left out (no SLEEF
# code for it; such CPUs take the scalar path); Highway's EMU128 baseline has no kernels either.
target_compile_definitions(gimbal_batch PRIVATE
                           "HWY_DISABLED_TARGETS=(${GIMBAL_BATCH_DISABLED_TARGETS})")
# No FMA contraction: the kernels repeat the scalar reference operation by operation, so that
# h (and with it every gimbal-lock decision) and the quaternion paths agree bit for bit.
target_compile_options(gimbal_batch PRIVATE -ffp-contract=off)
set_target_properties(gimbal_batch PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME batch)
gimbal_set_warnings(gimbal_batch)
set(GIMBAL_EXPORT_TARGETS ${GIMBAL_EXPORT_TARGETS} gimbal_batch PARENT_SCOPE)

# The batch engine against the scalar reference on every dispatch target (needs gimbal::batch),
# and the accuracy of its own vector functions (src/batch/*-inl.hpp) against MPFR's correctly
# rounded results, on every Highway target this CPU runs. test_batch_math compiles the headers
# itself (foreach_target), with the library's flags, so it checks the very code the kernels inline.
if(NOT TARGET gimbal::batch)
  return()
endif()
gimbal_add_test(test_batch SOURCES test_batch.cpp test_batch_targets.cpp test_batch_pose.cpp
                test_batch_rotvec.cpp
                LIBS gimbal::batch)

# The rotation operations (apply, inverse, compose, geodesic distance, the fused rotation-vector
# kernels, the means; the means against Eigen when it is found).
gimbal_add_test(test_batch_rotation_ops SOURCES test_batch_rotation_ops.cpp LIBS gimbal::batch)
find_package(Eigen3 3.4 NO_MODULE QUIET)
if(TARGET Eigen3::Eigen)
  target_link_libraries(test_batch_rotation_ops PRIVATE Eigen3::Eigen)
  target_compile_definitions(test_batch_rotation_ops PRIVATE GIMBAL_TEST_HAVE_EIGEN)
endif()

# Imported targets are local to the folder that finds them: find the engine's again here.
find_package(hwy CONFIG REQUIRED)
find_package(SLEEF REQUIRED)
find_path(GIMBAL_MPFR_INCLUDE_DIR mpfr.h)
find_library(GIMBAL_MPFR_LIBRARY NAMES mpfr)
if(NOT GIMBAL_MPFR_INCLUDE_DIR OR NOT GIMBAL_MPFR_LIBRARY)
  message(FATAL_ERROR "tests/batch needs MPFR (Debian: libmpfr-dev; scripts/setup.sh "
                      "installs it)")
endif()
gimbal_add_test(test_batch_math SOURCES test_atan2.cpp test_sincos.cpp
                LIBS hwy::hwy SLEEF::sleef ${GIMBAL_MPFR_LIBRARY})
# The AVX2 / AVX-512 SLEEF calls are compiled apart, with their ISA (src/batch/sleef_calls.hpp).
target_sources(test_batch_math PRIVATE $<TARGET_OBJECTS:gimbal_batch_sleef>)
target_include_directories(test_batch_math PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                           ${PROJECT_SOURCE_DIR}/src/batch ${GIMBAL_MPFR_INCLUDE_DIR})
# hwy::hwy brings HWY_SHARED_DEFINE; SSSE3 is left out as in the library (src/batch).
target_compile_definitions(test_batch_math PRIVATE
                           "HWY_DISABLED_TARGETS=(${GIMBAL_BATCH_DISABLED_TARGETS})")
target_compile_options(test_batch_math PRIVATE -ffp-contract=off)

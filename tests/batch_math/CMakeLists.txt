# Accuracy of the batch engine's own vector functions (src/batch/*-inl.hpp) against MPFR's
# correctly rounded results, on every Highway target this CPU runs. The test compiles the
# headers itself (foreach_target), with the library's flags, so it checks the very code the
# kernels inline.
if(NOT GIMBAL_BUILD_BATCH)
  return()
endif()
find_path(GIMBAL_MPFR_INCLUDE_DIR mpfr.h)
find_library(GIMBAL_MPFR_LIBRARY NAMES mpfr)
find_package(hwy CONFIG REQUIRED)  # imported targets are directory-scoped: find them here too
find_package(SLEEF REQUIRED)       # cmake/FindSLEEF.cmake
if(NOT GIMBAL_MPFR_INCLUDE_DIR OR NOT GIMBAL_MPFR_LIBRARY)
  message(FATAL_ERROR "tests/batch_math needs MPFR (Debian: libmpfr-dev; scripts/setup.sh "
                      "installs it)")
endif()
gimbal_add_test(test_batch_math SOURCES test_atan2.cpp test_sincos.cpp
                LIBS hwy::hwy SLEEF::sleef ${GIMBAL_MPFR_LIBRARY})
target_include_directories(test_batch_math PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                           ${PROJECT_SOURCE_DIR}/src/batch
                           ${GIMBAL_MPFR_INCLUDE_DIR})
target_compile_definitions(test_batch_math PRIVATE HWY_SHARED_DEFINE
                           HWY_DISABLED_TARGETS=HWY_SSSE3)
target_compile_options(test_batch_math PRIVATE -ffp-contract=off)

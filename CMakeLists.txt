cmake_minimum_required(VERSION 3.20)
project(gimbal VERSION 0.1.0 DESCRIPTION "Euler angles and rotation matrices, exact in all 24 conventions"
        LANGUAGES CXX)

if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  set(GIMBAL_IS_TOP ON)
else()
  set(GIMBAL_IS_TOP OFF)
endif()

option(GIMBAL_BUILD_TESTS "Build gimbal's tests" ${GIMBAL_IS_TOP})
option(GIMBAL_BUILD_BATCH "Build the compiled batch engine (gimbal::batch)" ON)
option(GIMBAL_BUILD_CLI "Build the gimbal command-line tool" ${GIMBAL_IS_TOP})
option(GIMBAL_BUILD_PYTHON "Build the Python module when pybind11 and NumPy are found" ${GIMBAL_IS_TOP})
option(GIMBAL_BUILD_BENCH "Build the benchmarks" OFF)
option(GIMBAL_BUILD_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(GIMBAL_WERROR "Treat warnings in gimbal's own code as errors" ${GIMBAL_IS_TOP})
option(GIMBAL_INSTALL "Generate gimbal's install rules (headers, targets, package files)" ${GIMBAL_IS_TOP})
set(GIMBAL_SANITIZE "" CACHE STRING "Sanitizers for gimbal's own targets, e.g. address,undefined")
# Highway targets the batch engine is not compiled for (HWY_DISABLED_TARGETS). SSSE3 always
# (no SLEEF code for it); scripts/test_clang.sh adds the AVX-512 ones on a CPU without AVX-512,
# where their kernels could not run under its sanitizers anyway.
set(GIMBAL_BATCH_DISABLED_TARGETS "HWY_SSSE3" CACHE STRING
    "Highway targets left out of the batch engine, e.g. HWY_SSSE3|HWY_AVX3|HWY_AVX3_DL")

# Defaults that are the top-level project's to choose: a subproject leaves them to its parent.
if(GIMBAL_IS_TOP)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
  set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GimbalWarnings)
include(GNUInstallDirs)

# gimbal::gimbal: the header-only core (types and scalar conversions), standard library only.
add_library(gimbal INTERFACE)
add_library(gimbal::gimbal ALIAS gimbal)
target_compile_features(gimbal INTERFACE cxx_std_17)
target_include_directories(gimbal INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

set(GIMBAL_EXPORT_TARGETS gimbal)

if(GIMBAL_BUILD_BATCH)
  # Highway and SLEEF: the system's, or the copies in third_party/ built here
  # (GIMBAL_DEPENDENCIES=AUTO|SYSTEM|BUNDLED, cmake/GimbalDependencies.cmake).
  include(GimbalDependencies)
  add_subdirectory(src/batch)
endif()

if(GIMBAL_BUILD_CLI)
  add_subdirectory(apps/cli)
endif()

if(GIMBAL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(GIMBAL_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(GIMBAL_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(GIMBAL_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()

if(NOT GIMBAL_INSTALL)
  return()
endif()

# Install: headers, targets, package config for find_package(gimbal), pkg-config file.
include(CMakePackageConfigHelpers)
install(DIRECTORY include/gimbal DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS ${GIMBAL_EXPORT_TARGETS} EXPORT gimbalTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT gimbalTargets NAMESPACE gimbal:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gimbal)
configure_package_config_file(cmake/gimbalConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/gimbalConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gimbal)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/gimbalConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/gimbalConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/gimbalConfigVersion.cmake
              cmake/FindSLEEF.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gimbal)
# Relocatable: the .pc file finds the prefix from its own place (pkg-config's ${pcfiledir}).
file(RELATIVE_PATH GIMBAL_PC_TO_PREFIX /x/${CMAKE_INSTALL_LIBDIR}/pkgconfig /x)
configure_file(cmake/gimbal.pc.in ${CMAKE_CURRENT_BINARY_DIR}/gimbal.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/gimbal.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
if(GIMBAL_BUILD_BATCH)
  configure_file(cmake/gimbal-batch.pc.in ${CMAKE_CURRENT_BINARY_DIR}/gimbal-batch.pc @ONLY)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/gimbal-batch.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endif()
include(GimbalCPack)

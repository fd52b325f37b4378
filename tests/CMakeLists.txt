# One folder per layer; each registers its own GoogleTest executables with gimbal_add_test().
find_package(GTest REQUIRED)
include(GoogleTest)

add_library(gimbal_test_support INTERFACE)
target_include_directories(gimbal_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(gimbal_test_support INTERFACE gimbal::gimbal GTest::gtest GTest::gtest_main)

# gimbal_add_test(<name> SOURCES ... [LIBS ...]): a GoogleTest binary whose tests ctest runs.
function(gimbal_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE gimbal_test_support ${T_LIBS})
  gimbal_set_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${name})
endfunction()

# The test folders, one per line. A folder that needs the batch engine checks for
# `TARGET gimbal::batch` itself, so -DGIMBAL_BUILD_BATCH=OFF configures and skips it.
set(_gimbal_test_dirs
  core
  convert
  ops
  batch
  cli
  web
  guarantees
  install
)
foreach(dir ${_gimbal_test_dirs})
  add_subdirectory(${dir})
endforeach()

# Every public header compiles on its own (includes what it uses): one translation unit per
# header, built with the tests, and a ctest that fails when that target does not build.
# GIMBAL_HEADER_CHECK=OFF leaves it out (the clang sanitizer stage: the GCC build checks it and
# scripts/lint.sh reads its units from there).
option(GIMBAL_HEADER_CHECK "Compile every public header on its own (gimbal_header_check)" ON)
if(GIMBAL_HEADER_CHECK)
  file(GLOB_RECURSE _gimbal_public_headers RELATIVE ${PROJECT_SOURCE_DIR}/include
       CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/include/gimbal/*.hpp)
  set(_gimbal_header_units)
  foreach(h ${_gimbal_public_headers})
    if(h STREQUAL "gimbal/eigen.hpp")
      continue()  # needs Eigen: added below when it is found
    endif()
    string(MAKE_C_IDENTIFIER ${h} _unit)
    set(_file ${CMAKE_CURRENT_BINARY_DIR}/header_units/${_unit}.cpp)
    file(CONFIGURE OUTPUT ${_file} CONTENT "#include \"${h}\"  // and nothing before it\n")
    list(APPEND _gimbal_header_units ${_file})
  endforeach()
  add_library(gimbal_header_check OBJECT ${_gimbal_header_units})
  target_link_libraries(gimbal_header_check PRIVATE gimbal::gimbal)
  find_package(Eigen3 3.4 NO_MODULE QUIET)
  if(TARGET Eigen3::Eigen)
    set(_file ${CMAKE_CURRENT_BINARY_DIR}/header_units/gimbal_eigen_hpp.cpp)
    file(CONFIGURE OUTPUT ${_file} CONTENT "#include \"gimbal/eigen.hpp\"  // and nothing before it\n")
    target_sources(gimbal_header_check PRIVATE ${_file})
    target_link_libraries(gimbal_header_check PRIVATE Eigen3::Eigen)
  endif()
  gimbal_set_warnings(gimbal_header_check)
  add_test(NAME public_headers_compile_alone
           COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target gimbal_header_check)
  set_tests_properties(public_headers_compile_alone PROPERTIES LABELS headers)
endif()

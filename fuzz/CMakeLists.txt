# libFuzzer targets (GIMBAL_BUILD_FUZZ=ON, clang only). fuzz/run.sh configures a separate clang
# build, builds the `gimbal_fuzz` target and runs each fuzzer for a bounded time on a copy of its
# seed corpus in fuzz/corpus/<target>/. Each target checks properties and aborts when one fails.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "GIMBAL_BUILD_FUZZ needs clang with libFuzzer (CXX=clang++); fuzz targets skipped")
  return()
endif()

add_custom_target(gimbal_fuzz)

# gimbal_add_fuzzer(<name> SOURCES ...): one libFuzzer binary, with ASan and UBSan.
function(gimbal_add_fuzzer name)
  cmake_parse_arguments(F "" "" "SOURCES;INCLUDES" ${ARGN})
  add_executable(${name} ${F_SOURCES})
  target_link_libraries(${name} PRIVATE gimbal::gimbal)
  target_include_directories(${name} PRIVATE ${F_INCLUDES})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined
                         -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  gimbal_set_warnings(${name})
  add_dependencies(gimbal_fuzz ${name})
endfunction()

gimbal_add_fuzzer(fuzz_convention SOURCES fuzz_convention.cpp)
gimbal_add_fuzzer(fuzz_matrix SOURCES fuzz_matrix.cpp)

# The CLI's row parser (apps/cli/row_parser.hpp, and row_parser.cpp if it is not header-only).
# Built only once the CLI has landed, so this tree configures before and after.
set(_rows ${PROJECT_SOURCE_DIR}/apps/cli/row_parser)
if(EXISTS ${_rows}.hpp)
  set(_row_sources fuzz_row_parser.cpp)
  if(EXISTS ${_rows}.cpp)
    list(APPEND _row_sources ${_rows}.cpp)
  endif()
  gimbal_add_fuzzer(fuzz_row_parser SOURCES ${_row_sources} INCLUDES ${PROJECT_SOURCE_DIR}/apps/cli)
else()
  message(STATUS "fuzz: apps/cli/row_parser.hpp not present, fuzz_row_parser skipped")
endif()

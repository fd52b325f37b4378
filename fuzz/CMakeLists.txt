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

# The CLI's row parser (apps/cli/row_parser.hpp / .cpp), compiled into the fuzzer itself so it
# carries the fuzzer's instrumentation.
gimbal_add_fuzzer(fuzz_row_parser
  SOURCES fuzz_row_parser.cpp ${PROJECT_SOURCE_DIR}/apps/cli/row_parser.cpp
  INCLUDES ${PROJECT_SOURCE_DIR}/apps/cli)

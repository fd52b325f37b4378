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

file(GLOB _gimbal_test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${_gimbal_test_dirs})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

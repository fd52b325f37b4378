# identify(): which convention produced these numbers. Eigen builds the samples independently.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
gimbal_add_test(test_identify SOURCES test_identify.cpp LIBS Eigen3::Eigen)

# `gimbal identify` run as a program (the source sits with the other CLI tests).
if(TARGET gimbal_cli)
  gimbal_add_test(test_cli_identify SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/../cli/test_cli_identify.cpp)
  target_include_directories(test_cli_identify PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../cli)
  target_compile_definitions(test_cli_identify PRIVATE GIMBAL_CLI_BINARY="$<TARGET_FILE:gimbal_cli>"
                             GIMBAL_PYTHON3="/usr/bin/python3")
  add_dependencies(test_cli_identify gimbal_cli)
endif()

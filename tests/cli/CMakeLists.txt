# Tests of the gimbal command-line tool. test_cli runs the real binary (path compiled in) and
# compares what it prints with gimbal's scalar functions and with independent formulas;
# test_cli_degrees repeats every REP-to-REP pair in degrees (label slow: the sanitizer pass
# skips it); test_cli_rows tests the row parser on its own, test_cli_table the log reader.
if(TARGET gimbal_cli)
  # The interpreter the tests run (scripts/configure.sh pins Debian's through Python3_EXECUTABLE).
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  set(_cli_defs GIMBAL_CLI_BINARY="$<TARGET_FILE:gimbal_cli>" GIMBAL_PYTHON3="${Python3_EXECUTABLE}")

  gimbal_add_test(test_cli SOURCES test_cli.cpp test_cli_convert_all.cpp test_cli_errors.cpp
                  test_cli_commands.cpp test_cli_guarantees.cpp test_cli_logs.cpp
                  test_cli_continuity.cpp)
  target_compile_definitions(test_cli PRIVATE ${_cli_defs})
  add_dependencies(test_cli gimbal_cli)

  add_executable(test_cli_degrees test_cli_convert_all.cpp)
  target_link_libraries(test_cli_degrees PRIVATE gimbal_test_support)
  target_compile_definitions(test_cli_degrees PRIVATE ${_cli_defs} GIMBAL_CLI_ALL_DEGREES)
  gimbal_set_warnings(test_cli_degrees)
  add_dependencies(test_cli_degrees gimbal_cli)
  gtest_discover_tests(test_cli_degrees DISCOVERY_TIMEOUT 60 PROPERTIES LABELS slow)

  # The CLI bar of issue 25 (continuity on estimator logs): 288 runs of the tool, ~9 s; slow.
  add_executable(test_cli_continuity_bars test_cli_continuity_bars.cpp)
  target_link_libraries(test_cli_continuity_bars PRIVATE gimbal_test_support)
  target_compile_definitions(test_cli_continuity_bars PRIVATE ${_cli_defs})
  gimbal_set_warnings(test_cli_continuity_bars)
  add_dependencies(test_cli_continuity_bars gimbal_cli)
  gtest_discover_tests(test_cli_continuity_bars DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS "slow;test_cli_continuity_bars")

  gimbal_add_test(test_cli_identify SOURCES test_cli_identify.cpp)
  target_compile_definitions(test_cli_identify PRIVATE ${_cli_defs})
  add_dependencies(test_cli_identify gimbal_cli)

  find_package(Eigen3 3.4 REQUIRED NO_MODULE)
  gimbal_add_test(test_cli_poses SOURCES test_cli_poses.cpp LIBS Eigen3::Eigen)
  target_compile_definitions(test_cli_poses PRIVATE ${_cli_defs})
  add_dependencies(test_cli_poses gimbal_cli)

  gimbal_add_test(test_cli_series SOURCES test_cli_series.cpp)
  target_compile_definitions(test_cli_series PRIVATE ${_cli_defs})
  add_dependencies(test_cli_series gimbal_cli)

  # --from-frame / --to-frame and `gimbal frames` (docs/frames.md).
  gimbal_add_test(test_cli_frames SOURCES test_cli_frames.cpp)
  target_compile_definitions(test_cli_frames PRIVATE ${_cli_defs})
  add_dependencies(test_cli_frames gimbal_cli)

  gimbal_add_test(test_cli_rows SOURCES test_row_parser.cpp LIBS gimbal_cli_rows)
  gimbal_add_test(test_cli_table SOURCES test_table.cpp LIBS gimbal_cli_table)
endif()

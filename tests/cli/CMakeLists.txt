# Tests of the gimbal command-line tool. test_cli runs the real binary (path compiled in) and
# compares what it prints with gimbal's scalar functions and with independent formulas;
# test_cli_rows tests the row parser on its own.
if(TARGET gimbal_cli)
  gimbal_add_test(test_cli SOURCES test_cli.cpp test_cli_errors.cpp test_cli_commands.cpp)
  target_compile_definitions(test_cli PRIVATE GIMBAL_CLI_BINARY="$<TARGET_FILE:gimbal_cli>"
                                              GIMBAL_PYTHON3="/usr/bin/python3")
  add_dependencies(test_cli gimbal_cli)

  gimbal_add_test(test_cli_rows SOURCES test_row_parser.cpp LIBS gimbal_cli_rows)
endif()

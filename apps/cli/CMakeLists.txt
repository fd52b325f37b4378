# The gimbal command-line tool (docs/cli.md).
find_package(CLI11 CONFIG REQUIRED)

# The row parser on its own, so the fuzz target can link it (fuzz/ links gimbal_cli_rows).
add_library(gimbal_cli_rows STATIC row_parser.cpp)
target_include_directories(gimbal_cli_rows PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(gimbal_cli_rows PUBLIC cxx_std_17)
set_target_properties(gimbal_cli_rows PROPERTIES POSITION_INDEPENDENT_CODE ON)
gimbal_set_warnings(gimbal_cli_rows)

# The log-reading unit (table.hpp), shared by the stream commands and tested on its own.
add_library(gimbal_cli_table STATIC table.cpp format.cpp)
target_include_directories(gimbal_cli_table PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gimbal_cli_table PUBLIC gimbal_cli_rows)
gimbal_set_warnings(gimbal_cli_table)

add_executable(gimbal_cli main.cpp convert.cpp check.cpp info.cpp identify.cpp rep.cpp line_reader.cpp
               series_log.cpp resample.cpp rates.cpp pose_rep.cpp pose_commands.cpp)
set_target_properties(gimbal_cli PROPERTIES OUTPUT_NAME gimbal)
target_link_libraries(gimbal_cli PRIVATE gimbal::gimbal gimbal_cli_table gimbal_cli_rows CLI11::CLI11)
gimbal_set_warnings(gimbal_cli)
target_compile_definitions(gimbal_cli PRIVATE GIMBAL_VERSION="${PROJECT_VERSION}")
# Named coordinate frames: --from-frame / --to-frame and `gimbal frames` (docs/frames.md).
target_sources(gimbal_cli PRIVATE frame_options.cpp frames.cpp)
if(GIMBAL_INSTALL)
  install(TARGETS gimbal_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# Stream-mode benchmark of the gimbal CLI (docs/cli.md, "Speed"): `cmake --build build --target
# bench_cli` runs stream_bench.py on the freshly built binary and prints rows/s per conversion.
# Added by bench/CMakeLists.txt; needs the CLI target and Debian's python3 with NumPy.
if(TARGET gimbal_cli)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)  # configure.sh pins Debian's
  add_custom_target(bench_cli
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/stream_bench.py
            --gimbal $<TARGET_FILE:gimbal_cli> --rows 1000000 --repeat 3
    DEPENDS gimbal_cli
    USES_TERMINAL
    COMMENT "gimbal CLI stream benchmark (10^6 rows per conversion)")
endif()

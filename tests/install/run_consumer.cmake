# Driven by the install_consumer test; every step must succeed.
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(LAST_OUT "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${SCRATCH})
set(prefix ${SCRATCH}/prefix)
run(${CMAKE_COMMAND} --install ${GIMBAL_BUILD_DIR} --prefix ${prefix})
run(${CMAKE_COMMAND} -S ${CONSUMER_SRC} -B ${SCRATCH}/build -DCMAKE_PREFIX_PATH=${prefix}
    -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${SCRATCH}/build)
run(${SCRATCH}/build/consumer)
message(STATUS "find_package consumer: ${LAST_OUT}")

# pkg-config: the header-only core compiles with its Cflags alone.
find_program(PKG_CONFIG pkg-config REQUIRED)
set(ENV{PKG_CONFIG_PATH} ${prefix}/${LIBDIR}/pkgconfig)
run(${PKG_CONFIG} --cflags gimbal)
string(STRIP "${LAST_OUT}" cflags)
separate_arguments(cflags UNIX_COMMAND "${cflags}")
run(${CXX} ${cflags} ${CONSUMER_SRC}/consumer.cpp -o ${SCRATCH}/consumer_pc)
run(${SCRATCH}/consumer_pc)
message(STATUS "pkg-config consumer: ${LAST_OUT}")

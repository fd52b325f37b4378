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

# add_subdirectory: gimbal::batch from the source tree, in a parent with no build type.
if(HAS_BATCH)
  run(${CMAKE_COMMAND} -S ${SUBPROJECT_SRC} -B ${SCRATCH}/subproject -DCMAKE_CXX_COMPILER=${CXX}
      -DGIMBAL_SOURCE_DIR=${GIMBAL_SOURCE_DIR})
  run(${CMAKE_COMMAND} --build ${SCRATCH}/subproject --target consumer)
  run(${SCRATCH}/subproject/consumer)
  message(STATUS "subproject consumer: ${LAST_OUT}")
  if(NOT LAST_OUT MATCHES "batch\\(")
    message(FATAL_ERROR "subproject consumer did not run the batch engine: ${LAST_OUT}")
  endif()
endif()

# Without the batch engine the tree still configures (its tests are skipped).
run(${CMAKE_COMMAND} -S ${GIMBAL_SOURCE_DIR} -B ${SCRATCH}/nobatch -DCMAKE_CXX_COMPILER=${CXX}
    -DGIMBAL_BUILD_BATCH=OFF -DGIMBAL_BUILD_PYTHON=OFF)
if(EXISTS ${SCRATCH}/nobatch/tests/batch/CMakeFiles/test_batch.dir)
  message(FATAL_ERROR "GIMBAL_BUILD_BATCH=OFF still registered the batch tests")
endif()
message(STATUS "GIMBAL_BUILD_BATCH=OFF configures")

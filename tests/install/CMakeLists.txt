# The installed package works from another project: cmake --install into a scratch prefix,
# then configure, build and run tests/install/consumer with find_package(gimbal), and compile
# the same program with the flags pkg-config gives.
add_test(NAME install_consumer
  COMMAND ${CMAKE_COMMAND}
    -DGIMBAL_BUILD_DIR=${PROJECT_BINARY_DIR}
    -DCONSUMER_SRC=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/scratch
    -DCXX=${CMAKE_CXX_COMPILER}
    -DLIBDIR=${CMAKE_INSTALL_LIBDIR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(install_consumer PROPERTIES LABELS "install;slow" TIMEOUT 300)

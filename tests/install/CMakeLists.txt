# The installed package works from another project: cmake --install into a scratch prefix,
# then configure, build and run tests/install/consumer with find_package(gimbal), and compile
# the same program with the flags pkg-config gives. Then the same program against gimbal as a
# subproject (tests/install/subproject, add_subdirectory), and a configure of the tree with
# -DGIMBAL_BUILD_BATCH=OFF.
add_test(NAME install_consumer
  COMMAND ${CMAKE_COMMAND}
    -DGIMBAL_BUILD_DIR=${PROJECT_BINARY_DIR}
    -DGIMBAL_SOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DHAS_BATCH=$<TARGET_EXISTS:gimbal::batch>
    -DSUBPROJECT_SRC=${CMAKE_CURRENT_SOURCE_DIR}/subproject
    -DCONSUMER_SRC=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/scratch
    -DCXX=${CMAKE_CXX_COMPILER}
    -DLIBDIR=${CMAKE_INSTALL_LIBDIR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(install_consumer PROPERTIES LABELS "install;slow" TIMEOUT 300)

# A Debian package of the C++ side (cpack -G DEB in the build tree; scripts/test_deb.sh): the
# headers, the static batch engine when it is built, the CMake package files, the pkg-config
# files and the `gimbal` CLI. The Python module (install component "python") is left out: it
# is shipped as a wheel (scripts/wheels.sh).
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME gimbal)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_CONTACT "gimbal maintainers <gimbal@localhost>")
set(CPACK_RESOURCE_FILE_LICENSE ${CMAKE_CURRENT_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
# Only the default component: everything but the Python module.
set(CPACK_INSTALL_CMAKE_PROJECTS "${CMAKE_BINARY_DIR};${PROJECT_NAME};Unspecified;/")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION devel)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)  # the CLI's libc/libstdc++, by dpkg-shlibdeps
if(GIMBAL_BUILD_BATCH)
  # gimbal::batch is static: its users link Highway and SLEEF (gimbalConfig.cmake finds them).
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "libhwy-dev, libsleef-dev")
endif()
include(CPack)

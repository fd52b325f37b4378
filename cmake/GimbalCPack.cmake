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

# /usr/share/doc/gimbal/copyright, in Debian's machine-readable format (cmake/debian-copyright.in):
# gimbal's LICENSE (Expat, i.e. MIT) for the whole source, the licences of the Highway and SLEEF
# tarballs in third_party/, and which of them the package's binaries contain: Debian's shared
# libraries when this build found them (the package then depends on them), else the bundled
# ones, linked in statically (cmake/GimbalDependencies.cmake). scripts/test_deb.sh checks it.
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/LICENSE _gimbal_license)
set(GIMBAL_LICENSE_TEXT "")
set(GIMBAL_COPYRIGHT_LINE "")
set(_gimbal_in_grant OFF)
foreach(_line IN LISTS _gimbal_license)
  if(_line MATCHES "^Copyright \\(c\\) (.*)$")
    set(GIMBAL_COPYRIGHT_LINE "${CMAKE_MATCH_1}")
  elseif(_line MATCHES "^Permission is hereby granted")
    set(_gimbal_in_grant ON)
  endif()
  if(_gimbal_in_grant)
    if(_line STREQUAL "")
      string(APPEND GIMBAL_LICENSE_TEXT " .\n")
    else()
      string(APPEND GIMBAL_LICENSE_TEXT " ${_line}\n")
    endif()
  endif()
endforeach()
string(REGEX REPLACE "\n$" "" GIMBAL_LICENSE_TEXT "${GIMBAL_LICENSE_TEXT}")
if(NOT GIMBAL_COPYRIGHT_LINE OR NOT GIMBAL_LICENSE_TEXT)
  message(FATAL_ERROR "cmake/GimbalCPack.cmake: no copyright line or licence text in LICENSE")
endif()
if(NOT GIMBAL_BUILD_BATCH)
  set(GIMBAL_DEB_DEPENDENCY_NOTE "Built without the batch engine: the binaries contain gimbal's code only.")
else()
  # The CLI uses the header-only core; libgimbal_batch.a holds code compiled from Highway's
  # headers (its templates, inlined) and calls into libhwy and libsleef, which its users link.
  string(REGEX REPLACE " \\(.*" "" _hwy_from "${GIMBAL_HWY_ORIGIN}")
  set(GIMBAL_DEB_DEPENDENCY_NOTE "usr/lib/libgimbal_batch.a contains code compiled from Google Highway's headers\n (Apache-2.0; this build's Highway: ${_hwy_from}); programs linking it also link\n Highway's and SLEEF's libraries (the package depends on Debian's libhwy-dev and\n libsleef-dev). The Highway and SLEEF tarballs below are part of gimbal's source\n (third_party/); no file of this package is one of them.")
endif()
configure_file(${CMAKE_CURRENT_LIST_DIR}/debian-copyright.in ${CMAKE_CURRENT_BINARY_DIR}/copyright @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/copyright DESTINATION ${CMAKE_INSTALL_DOCDIR})

include(CPack)

# GimbalDependencies: Google Highway and SLEEF for gimbal::batch, found or built.
#
#   GIMBAL_DEPENDENCIES=AUTO     (default) the system's when found (Highway's CMake package,
#                                cmake/FindSLEEF.cmake), else the copy under third_party/
#   GIMBAL_DEPENDENCIES=SYSTEM   the system's only: an error when one is missing
#   GIMBAL_DEPENDENCIES=BUNDLED  the copies under third_party/ even where the system has them
#
# third_party/ holds Debian 12's source tarballs of the two (highway_1.0.3.orig.tar.gz,
# sleef_3.5.1.orig.tar.gz; third_party/SHA256SUMS pins them, third_party/README.md says where
# they come from). A bundled one is checked against SHA256SUMS, unpacked and built at configure
# time in <build>/_gimbal_deps/ with the same compilers: static, position independent, Release,
# only the library gimbal links (Highway without contrib, tests and examples; SLEEF's libm for
# the three instruction sets gimbal calls, SSE4, AVX2 and AVX-512F, without DFT, quad, GNU ABI
# and tests), then installed into <build>/_gimbal_deps/prefix, where the usual find_package
# calls (here and in src/batch) find it like a system copy. A stamp keeps it across reconfigures.
# Nothing is downloaded. The bundled build needs a C compiler as well (SLEEF is C).
set(GIMBAL_DEPENDENCIES AUTO CACHE STRING
    "Highway and SLEEF: AUTO (system when found, else third_party/), SYSTEM or BUNDLED")
set_property(CACHE GIMBAL_DEPENDENCIES PROPERTY STRINGS AUTO SYSTEM BUNDLED)
set(GIMBAL_THIRD_PARTY_DIR ${CMAKE_CURRENT_LIST_DIR}/../third_party CACHE PATH
    "Where the bundled Highway and SLEEF source tarballs are (GIMBAL_DEPENDENCIES)")
if(NOT GIMBAL_DEPENDENCIES MATCHES "^(AUTO|SYSTEM|BUNDLED)$")
  message(FATAL_ERROR "GIMBAL_DEPENDENCIES=${GIMBAL_DEPENDENCIES}: AUTO, SYSTEM or BUNDLED")
endif()
get_filename_component(GIMBAL_THIRD_PARTY_DIR "${GIMBAL_THIRD_PARTY_DIR}" ABSOLUTE)

set(_gimbal_deps_root ${CMAKE_BINARY_DIR}/_gimbal_deps)
set(_gimbal_deps_prefix ${_gimbal_deps_root}/prefix)
# Which copy each one is: "system" or "bundled <version>" (printed, and read by GimbalCPack).
set(GIMBAL_HWY_ORIGIN "")
set(GIMBAL_SLEEF_ORIGIN "")

# The SHA256SUMS line of a tarball, checked; sets <out_var> to the tarball's path.
function(_gimbal_bundled_tarball name out_var)
  set(sums ${GIMBAL_THIRD_PARTY_DIR}/SHA256SUMS)
  if(NOT EXISTS ${sums})
    message(FATAL_ERROR "gimbal: ${name} is not on this system and ${sums} is missing: install "
                        "it (Debian: libhwy-dev libsleef-dev) or build from the sdist / a "
                        "checkout, which carry third_party/")
  endif()
  file(STRINGS ${sums} lines REGEX " ${name}_[^ ]*\\.orig\\.tar\\.gz$")
  list(LENGTH lines n)
  if(NOT n EQUAL 1)
    message(FATAL_ERROR "gimbal: ${sums} has ${n} lines for ${name}, expected one")
  endif()
  string(REGEX MATCH "^([0-9a-f]+) +(.*)$" _ "${lines}")
  set(want ${CMAKE_MATCH_1})
  set(file ${GIMBAL_THIRD_PARTY_DIR}/${CMAKE_MATCH_2})
  if(NOT EXISTS ${file})
    message(FATAL_ERROR "gimbal: ${file} is missing (GIMBAL_DEPENDENCIES=SYSTEM uses the "
                        "system's ${name} only)")
  endif()
  file(SHA256 ${file} got)
  if(NOT got STREQUAL want)
    message(FATAL_ERROR "gimbal: ${file}: sha256 ${got}, SHA256SUMS says ${want}")
  endif()
  set(${out_var} ${file} PARENT_SCOPE)
endfunction()

# Unpacks <tarball> and configures (the -D options after ARGS, then the CMake code after INIT
# as an initial cache, for values that are lists), builds and installs it into the prefix,
# unless the stamp says it was done with the same tarball and options and PRODUCT is there.
function(_gimbal_bundled_build name tarball)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "INIT;PRODUCT" "ARGS")
  set(args ${arg_ARGS})
  get_filename_component(base ${tarball} NAME)
  file(SHA256 ${tarball} sha)
  # One CMake project per dependency, generated like the parent one.
  set(common -G ${CMAKE_GENERATOR} -DCMAKE_BUILD_TYPE=Release
      -DCMAKE_INSTALL_PREFIX=${_gimbal_deps_prefix} -DCMAKE_INSTALL_LIBDIR=lib
      -DCMAKE_INSTALL_INCLUDEDIR=include -DBUILD_SHARED_LIBS=OFF
      -DCMAKE_POSITION_INDEPENDENT_CODE=ON -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER})
  if(CMAKE_MAKE_PROGRAM)
    list(APPEND common -DCMAKE_MAKE_PROGRAM=${CMAKE_MAKE_PROGRAM})
  endif()
  if(CMAKE_C_COMPILER)
    list(APPEND common -DCMAKE_C_COMPILER=${CMAKE_C_COMPILER})
  endif()
  if(CMAKE_CXX_COMPILER_LAUNCHER)
    list(APPEND common "-DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}"
                       "-DCMAKE_C_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}")
  endif()
  set(stamp_text "${sha}\n${common}\n${args}\n${arg_INIT}\n")
  set(stamp ${_gimbal_deps_root}/${name}.stamp)
  if(EXISTS ${stamp} AND EXISTS ${arg_PRODUCT})
    file(READ ${stamp} old)
    if(old STREQUAL stamp_text)
      message(STATUS "gimbal: ${name}: the bundled ${base}, built before (${_gimbal_deps_root})")
      return()
    endif()
  endif()
  file(REMOVE ${stamp})

  string(TIMESTAMP t0 "%s")
  set(src ${_gimbal_deps_root}/src/${name})
  set(bin ${_gimbal_deps_root}/build/${name})
  set(log ${_gimbal_deps_root}/${name}.log)
  file(REMOVE_RECURSE ${src} ${bin})
  set(init ${_gimbal_deps_root}/${name}-init.cmake)
  file(WRITE ${init} "${arg_INIT}\n")
  file(ARCHIVE_EXTRACT INPUT ${tarball} DESTINATION ${src})
  file(GLOB top LIST_DIRECTORIES true ${src}/*)
  list(LENGTH top ntop)
  if(NOT ntop EQUAL 1)
    message(FATAL_ERROR "gimbal: ${base} does not unpack into one folder")
  endif()
  if(DEFINED ENV{CMAKE_BUILD_PARALLEL_LEVEL})
    set(jobs $ENV{CMAKE_BUILD_PARALLEL_LEVEL})
  else()
    include(ProcessorCount)
    ProcessorCount(jobs)
    if(jobs EQUAL 0)
      set(jobs 2)
    endif()
  endif()
  message(STATUS "gimbal: ${name}: building the bundled ${base} (${jobs} jobs, log ${log})")
  file(WRITE ${log} "")
  foreach(step configure build install)
    if(step STREQUAL configure)
      set(cmd ${CMAKE_COMMAND} -C ${init} -S ${top} -B ${bin} ${common} ${args})
    elseif(step STREQUAL build)
      set(cmd ${CMAKE_COMMAND} --build ${bin} --config Release --parallel ${jobs})
    else()
      set(cmd ${CMAKE_COMMAND} --install ${bin} --config Release)
    endif()
    execute_process(COMMAND ${cmd} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
    file(APPEND ${log} "== ${step}\n${out}")
    if(NOT rc EQUAL 0)
      string(LENGTH "${out}" len)
      if(len GREATER 4000)
        math(EXPR from "${len} - 4000")
        string(SUBSTRING "${out}" ${from} -1 out)
      endif()
      message(FATAL_ERROR "gimbal: ${name}: ${step} of the bundled ${base} failed (${log}):\n${out}")
    endif()
  endforeach()
  file(WRITE ${stamp} "${stamp_text}")
  string(TIMESTAMP t1 "%s")
  math(EXPR dt "${t1} - ${t0}")
  message(STATUS "gimbal: ${name}: bundled ${base} built in ${dt} s")
endfunction()

# Highway.
if(NOT GIMBAL_DEPENDENCIES STREQUAL BUNDLED)
  find_package(hwy CONFIG QUIET)
endif()
if(hwy_FOUND)
  set(GIMBAL_HWY_ORIGIN "system ${hwy_VERSION} (${hwy_DIR})")
elseif(GIMBAL_DEPENDENCIES STREQUAL SYSTEM)
  message(FATAL_ERROR "gimbal::batch needs Google Highway (Debian: libhwy-dev; scripts/setup.sh "
                      "installs it): GIMBAL_DEPENDENCIES=AUTO builds the copy in third_party/, "
                      "-DGIMBAL_BUILD_BATCH=OFF builds the header-only core alone")
else()
  _gimbal_bundled_tarball(highway _tarball)
  _gimbal_bundled_build(highway ${_tarball} PRODUCT ${_gimbal_deps_prefix}/lib/libhwy.a ARGS
    -DHWY_ENABLE_CONTRIB=OFF -DHWY_ENABLE_EXAMPLES=OFF -DHWY_ENABLE_TESTS=OFF
    -DBUILD_TESTING=OFF -DHWY_FORCE_STATIC_LIBS=ON -DHWY_WARNINGS_ARE_ERRORS=OFF)
  # Highway 1.0.3 installs no CMake package (Debian patches one in): this one gives the
  # imported target that Debian's has, hwy::hwy, for the static library.
  set(_hwy_cfg ${_gimbal_deps_prefix}/lib/cmake/hwy)
  file(WRITE ${_hwy_cfg}/hwy-config.cmake [=[
# Written by gimbal's cmake/GimbalDependencies.cmake for its bundled static Highway.
get_filename_component(_hwy_prefix "${CMAKE_CURRENT_LIST_DIR}/../../.." ABSOLUTE)
if(NOT TARGET hwy::hwy)
  add_library(hwy::hwy STATIC IMPORTED)
  set_target_properties(hwy::hwy PROPERTIES
    IMPORTED_LOCATION "${_hwy_prefix}/lib/libhwy.a"
    INTERFACE_INCLUDE_DIRECTORIES "${_hwy_prefix}/include"
    INTERFACE_COMPILE_DEFINITIONS HWY_STATIC_DEFINE)
endif()
unset(_hwy_prefix)
]=])
  include(CMakePackageConfigHelpers)
  string(REGEX MATCH "highway_([0-9.]+)\\.orig" _ ${_tarball})
  set(GIMBAL_BUNDLED_HWY_VERSION ${CMAKE_MATCH_1})
  write_basic_package_version_file(${_hwy_cfg}/hwy-config-version.cmake
    VERSION ${GIMBAL_BUNDLED_HWY_VERSION} COMPATIBILITY SameMajorVersion)
  set(hwy_DIR ${_hwy_cfg} CACHE PATH "The directory containing a CMake configuration file for hwy." FORCE)
  find_package(hwy CONFIG REQUIRED)
  set(GIMBAL_HWY_ORIGIN "bundled ${GIMBAL_BUNDLED_HWY_VERSION}")
  set(GIMBAL_HWY_SOURCE_DIR ${_gimbal_deps_root}/src/highway/highway-${GIMBAL_BUNDLED_HWY_VERSION})
endif()

# SLEEF.
if(NOT GIMBAL_DEPENDENCIES STREQUAL BUNDLED)
  find_package(SLEEF QUIET)  # cmake/FindSLEEF.cmake
endif()
if(SLEEF_FOUND)
  set(GIMBAL_SLEEF_ORIGIN "system (${SLEEF_LIBRARY})")
elseif(GIMBAL_DEPENDENCIES STREQUAL SYSTEM)
  message(FATAL_ERROR "gimbal::batch needs SLEEF (Debian: libsleef-dev; scripts/setup.sh "
                      "installs it): GIMBAL_DEPENDENCIES=AUTO builds the copy in third_party/, "
                      "-DGIMBAL_BUILD_BATCH=OFF builds the header-only core alone")
else()
  enable_language(C)
  _gimbal_bundled_tarball(sleef _tarball)
  # SLEEF_SUPPORTED_EXTENSIONS is SLEEF's own list of instruction sets to build: gimbal calls
  # Sleef_sincos{d2,f4}_u10sse4, {d4,f8}_u10avx2 and {d8,f16}_u10avx512f only (src/batch/
  # sleef_*.cpp, simd-inl.hpp). The dispatchers of the others are left out with them.
  _gimbal_bundled_build(sleef ${_tarball} PRODUCT ${_gimbal_deps_prefix}/lib/libsleef.a
    INIT [=[set(SLEEF_SUPPORTED_EXTENSIONS AVX512F AVX2 SSE4 CACHE STRING "" FORCE)]=]
    ARGS -DBUILD_DFT=OFF -DBUILD_QUAD=OFF -DBUILD_GNUABI_LIBS=OFF -DBUILD_TESTS=OFF
    -DBUILD_INLINE_HEADERS=OFF -DSLEEF_SHOW_CONFIG=OFF
    -DDISABLE_SSE2=ON -DDISABLE_AVX=ON -DDISABLE_FMA4=ON -DDISABLE_FLOAT128=ON
    -DDISABLE_LONG_DOUBLE=ON -DDISABLE_OPENMP=ON -DDISABLE_FFTW=ON)
  foreach(_v SLEEF_INCLUDE_DIR SLEEF_LIBRARY)
    unset(${_v} CACHE)
  endforeach()
  set(SLEEF_INCLUDE_DIR ${_gimbal_deps_prefix}/include CACHE PATH "SLEEF's sleef.h" FORCE)
  set(SLEEF_LIBRARY ${_gimbal_deps_prefix}/lib/libsleef.a CACHE FILEPATH "SLEEF's library" FORCE)
  find_package(SLEEF REQUIRED)
  string(REGEX MATCH "sleef_([0-9.]+)\\.orig" _ ${_tarball})
  set(GIMBAL_SLEEF_ORIGIN "bundled ${CMAKE_MATCH_1}")
  set(GIMBAL_SLEEF_SOURCE_DIR ${_gimbal_deps_root}/src/sleef/sleef-${CMAKE_MATCH_1})
endif()
message(STATUS "gimbal: Highway ${GIMBAL_HWY_ORIGIN}, SLEEF ${GIMBAL_SLEEF_ORIGIN}")

# The bundled archives' symbols stay inside what links them (the Python module): not exported
# from it, so that a libhwy or libsleef that something else loaded globally cannot take their
# place, nor they its.
if(UNIX AND NOT APPLE)
  if(GIMBAL_HWY_SOURCE_DIR)
    set_property(TARGET hwy::hwy APPEND PROPERTY INTERFACE_LINK_OPTIONS "LINKER:--exclude-libs,libhwy.a")
  endif()
  if(GIMBAL_SLEEF_SOURCE_DIR)
    set_property(TARGET SLEEF::sleef APPEND PROPERTY INTERFACE_LINK_OPTIONS "LINKER:--exclude-libs,libsleef.a")
  endif()
endif()

# A wheel built with a bundled copy carries that copy's licence in .dist-info/licenses/ (a wheel
# repaired by auditwheel from the system's libraries gets Debian's copyright files instead,
# python/CMakeLists.txt).
if(SKBUILD AND DEFINED SKBUILD_METADATA_DIR)
  if(GIMBAL_HWY_SOURCE_DIR)
    install(FILES ${GIMBAL_HWY_SOURCE_DIR}/LICENSE DESTINATION ${SKBUILD_METADATA_DIR}/licenses
            RENAME highway-LICENSE.txt COMPONENT python)
  endif()
  if(GIMBAL_SLEEF_SOURCE_DIR)
    install(FILES ${GIMBAL_SLEEF_SOURCE_DIR}/LICENSE.txt DESTINATION ${SKBUILD_METADATA_DIR}/licenses
            RENAME sleef-LICENSE.txt COMPONENT python)
  endif()
endif()

# The Python module `gimbal` (pybind11 + NumPy), built when both are found for the Python that
# scripts/configure.sh pins (Debian's /usr/bin/python3). docs/python.md has the details.
#
# Build tree: ${CMAKE_CURRENT_BINARY_DIR}/gimbal/ holds the package (__init__.py, stubs,
# _gimbal*.so), so `PYTHONPATH=<build>/python python3 -c 'import gimbal'` works.

if(GIMBAL_SANITIZE)
  # A sanitized extension cannot be loaded by an uninstrumented python3 without LD_PRELOAD
  # tricks; the sanitizer pass covers the C++ underneath through the C++ tests.
  message(STATUS "gimbal python: skipped (GIMBAL_SANITIZE=${GIMBAL_SANITIZE})")
  return()
endif()
if(NOT TARGET gimbal::batch)
  message(STATUS "gimbal python: skipped (needs GIMBAL_BUILD_BATCH)")
  return()
endif()

find_package(pybind11 2.10 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "gimbal python: skipped (pybind11 not found; Debian: pybind11-dev python3-pybind11)")
  return()
endif()
# The interpreter: pybind11's classic mode (Debian's pybind11 2.10, scripts/configure.sh) sets
# PYTHON_EXECUTABLE; its FindPython mode (pybind11 >= 3, scikit-build-core) sets Python_*.
if(Python_EXECUTABLE)
  set(_gimbal_python ${Python_EXECUTABLE})
  set(_gimbal_pyver ${Python_VERSION_MAJOR}.${Python_VERSION_MINOR})
else()
  set(_gimbal_python ${PYTHON_EXECUTABLE})
  set(_gimbal_pyver ${PYTHON_VERSION_MAJOR}.${PYTHON_VERSION_MINOR})
endif()
if(SKBUILD)
  # A wheel build: NumPy is a run-time dependency only (pybind11's NumPy support needs no
  # NumPy headers), so the isolated build environment does not have it.
  message(STATUS "gimbal python: building a wheel for ${_gimbal_python} (Python ${_gimbal_pyver})")
else()
  execute_process(COMMAND ${_gimbal_python} -c "import numpy; print(numpy.__version__)"
                  RESULT_VARIABLE _gimbal_numpy_rc OUTPUT_VARIABLE _gimbal_numpy_version
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(NOT _gimbal_numpy_rc EQUAL 0)
    message(STATUS "gimbal python: skipped (NumPy not importable by ${_gimbal_python}; Debian: python3-numpy)")
    return()
  endif()
  message(STATUS "gimbal python: building for ${_gimbal_python} (Python ${_gimbal_pyver}, NumPy ${_gimbal_numpy_version})")
endif()

set(_gimbal_pkg_dir ${CMAKE_CURRENT_BINARY_DIR}/gimbal)

# No link-time optimisation unless asked (-DCMAKE_INTERPROCEDURAL_OPTIMIZATION=ON):
# pybind11_add_module adds it whenever the variable is undefined, and its serial link-time code
# generation cost ~33 s per build (five builds in the test command) for binding code whose hot
# loops live in the batch library.
if(NOT DEFINED CMAKE_INTERPROCEDURAL_OPTIMIZATION)
  set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
endif()
pybind11_add_module(gimbal_python MODULE src/gimbal_module.cpp src/arrays.cpp src/output_cache.cpp src/rotation_input.cpp
                    src/bind_rotvec.cpp src/bind_toolkit.cpp src/bind_kinematics.cpp
                    src/bind_identify.cpp
                    src/bind_series.cpp src/bind_pose.cpp src/bind_rotation.cpp
                    src/bind_frames.cpp)
target_link_libraries(gimbal_python PRIVATE gimbal::batch)
# -fno-math-errno for the series loops and the classes' normalisation: sqrt then vectorises
# (errno is never read there).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(src/bind_series.cpp src/bind_rotation.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)
endif()
target_compile_definitions(gimbal_python PRIVATE GIMBAL_VERSION="${PROJECT_VERSION}")
set_target_properties(gimbal_python PROPERTIES
  OUTPUT_NAME _gimbal
  LIBRARY_OUTPUT_DIRECTORY ${_gimbal_pkg_dir})
gimbal_set_warnings(gimbal_python)

# The pure-Python part of the package, copied next to the extension.
set(_gimbal_py_files __init__.py __init__.pyi py.typed
    _rotation.py _rotation_groups.py _davenport.py _align.py _slerp.py _rigid_transform.py)
foreach(f ${_gimbal_py_files})
  configure_file(gimbal/${f} ${_gimbal_pkg_dir}/${f} COPYONLY)
endforeach()

# Install into the Debian python's layout: /usr -> lib/python3/dist-packages (Debian's own
# packages), any other prefix -> lib/python3.X/dist-packages (on sys.path for /usr/local). A
# wheel build (scikit-build-core) installs at the root of the wheel's platlib.
if(SKBUILD)
  set(_gimbal_py_default .)
elseif(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(_gimbal_py_default lib/python3/dist-packages)
else()
  set(_gimbal_py_default lib/python${_gimbal_pyver}/dist-packages)
endif()
set(GIMBAL_PYTHON_INSTALL_DIR ${_gimbal_py_default} CACHE STRING
    "Where `cmake --install` puts the gimbal package, relative to CMAKE_INSTALL_PREFIX")
if(GIMBAL_INSTALL)
  install(TARGETS gimbal_python LIBRARY DESTINATION ${GIMBAL_PYTHON_INSTALL_DIR}/gimbal COMPONENT python)
  foreach(f ${_gimbal_py_files})
    install(FILES gimbal/${f} DESTINATION ${GIMBAL_PYTHON_INSTALL_DIR}/gimbal COMPONENT python)
  endforeach()
endif()

# A wheel: the notices of the libraries the module links, which scripts/wheels.sh's `auditwheel
# repair` copies into the wheel (gimbal.libs/): Highway (Apache-2.0) and SLEEF (BSL-1.0), from
# Debian's copyright files when present. They go into the wheel's .dist-info/licenses/.
if(SKBUILD AND DEFINED SKBUILD_METADATA_DIR)
  foreach(_lib hwy1:highway sleef3:sleef)
    string(REPLACE ":" ";" _lib ${_lib})
    list(GET _lib 0 _deb)
    list(GET _lib 1 _name)
    if(EXISTS /usr/share/doc/lib${_deb}/copyright)
      install(FILES /usr/share/doc/lib${_deb}/copyright DESTINATION ${SKBUILD_METADATA_DIR}/licenses
              RENAME ${_name}-copyright.txt COMPONENT python)
    endif()
  endforeach()
endif()

if(GIMBAL_BUILD_TESTS)
  # pytest exits with 5 when it collects no test, so an empty or unimportable suite fails.
  add_test(NAME python_tests
           COMMAND ${_gimbal_python} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_tests PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};PYTHONDONTWRITEBYTECODE=1"
    LABELS python)
endif()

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
# pybind11's classic mode found the interpreter from PYTHON_EXECUTABLE; NumPy must be there.
execute_process(COMMAND ${PYTHON_EXECUTABLE} -c "import numpy; print(numpy.__version__)"
                RESULT_VARIABLE _gimbal_numpy_rc OUTPUT_VARIABLE _gimbal_numpy_version
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT _gimbal_numpy_rc EQUAL 0)
  message(STATUS "gimbal python: skipped (NumPy not importable by ${PYTHON_EXECUTABLE}; Debian: python3-numpy)")
  return()
endif()
message(STATUS "gimbal python: building for ${PYTHON_EXECUTABLE} (Python ${PYTHON_VERSION_MAJOR}.${PYTHON_VERSION_MINOR}, NumPy ${_gimbal_numpy_version})")

set(_gimbal_pkg_dir ${CMAKE_CURRENT_BINARY_DIR}/gimbal)

pybind11_add_module(gimbal_python MODULE src/gimbal_module.cpp)
target_link_libraries(gimbal_python PRIVATE gimbal::batch)
target_compile_definitions(gimbal_python PRIVATE GIMBAL_VERSION="${PROJECT_VERSION}")
set_target_properties(gimbal_python PROPERTIES
  OUTPUT_NAME _gimbal
  LIBRARY_OUTPUT_DIRECTORY ${_gimbal_pkg_dir})
gimbal_set_warnings(gimbal_python)

# The pure-Python part of the package, copied next to the extension.
set(_gimbal_py_files __init__.py __init__.pyi py.typed)
foreach(f ${_gimbal_py_files})
  configure_file(gimbal/${f} ${_gimbal_pkg_dir}/${f} COPYONLY)
endforeach()

# Install into the Debian python's layout: /usr -> lib/python3/dist-packages (Debian's own
# packages), any other prefix -> lib/python3.X/dist-packages (on sys.path for /usr/local).
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(_gimbal_py_default lib/python3/dist-packages)
else()
  set(_gimbal_py_default lib/python${PYTHON_VERSION_MAJOR}.${PYTHON_VERSION_MINOR}/dist-packages)
endif()
set(GIMBAL_PYTHON_INSTALL_DIR ${_gimbal_py_default} CACHE STRING
    "Where `cmake --install` puts the gimbal package, relative to CMAKE_INSTALL_PREFIX")
if(GIMBAL_INSTALL)
  install(TARGETS gimbal_python LIBRARY DESTINATION ${GIMBAL_PYTHON_INSTALL_DIR}/gimbal)
  foreach(f ${_gimbal_py_files})
    install(FILES gimbal/${f} DESTINATION ${GIMBAL_PYTHON_INSTALL_DIR}/gimbal)
  endforeach()
endif()

if(GIMBAL_BUILD_TESTS)
  # pytest exits with 5 when it collects no test, so an empty or unimportable suite fails.
  add_test(NAME python_tests
           COMMAND ${PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_tests PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};PYTHONDONTWRITEBYTECODE=1"
    LABELS python)
endif()

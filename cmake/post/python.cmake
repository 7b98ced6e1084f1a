# The Python module `packoracle` (issue #9; docs/python.md): a pybind11 extension packoracle._core
# linking the static layer libraries, plus the pure-Python package python/packoracle/, assembled in
# ${CMAKE_BINARY_DIR}/python so that `PYTHONPATH=build/python /usr/bin/python3 -c "import packoracle"`
# works, and installed into PACKORACLE_PYTHON_INSTALL_DIR (default lib/python3/dist-packages, the
# Debian site directory of /usr/bin/python3 under the prefix).
#
# The interpreter is Debian's /usr/bin/python3 (where pybind11, hypothesis, pyclipper and shapely are
# installed), not a pyenv/venv python3 that may come first on PATH.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the packoracle module")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
if(Python3_FOUND)
  set(PYBIND11_PYTHON_VERSION ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR} CACHE STRING "")
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
set(_packoracle_python_default OFF)
if(Python3_FOUND AND pybind11_FOUND)
  set(_packoracle_python_default ON)
endif()
option(PACKORACLE_PYTHON "Build the Python module packoracle (pybind11)" ${_packoracle_python_default})
set(PACKORACLE_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
    "Where `cmake --install` puts the packoracle package (relative to the prefix)")

set(PACKORACLE_PYTHON_DIR ${CMAKE_BINARY_DIR}/python)
if(PACKORACLE_PYTHON)
  if(NOT (Python3_FOUND AND pybind11_FOUND))
    message(FATAL_ERROR "PACKORACLE_PYTHON=ON needs Python 3 (development headers) and pybind11 (Debian pybind11-dev)")
  endif()
  message(STATUS "packoracle: Python module ON (${Python3_EXECUTABLE}, pybind11 ${pybind11_VERSION})")
  file(GLOB _po_py_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/python/src/*.cpp)
  # NO_EXTRAS: no LTO link of the big static libraries (slow on this machine), no strip.
  pybind11_add_module(packoracle_python MODULE NO_EXTRAS ${_po_py_sources})
  set_target_properties(packoracle_python PROPERTIES OUTPUT_NAME _core
                        LIBRARY_OUTPUT_DIRECTORY ${PACKORACLE_PYTHON_DIR}/packoracle)
  target_include_directories(packoracle_python PRIVATE ${CMAKE_SOURCE_DIR})
  target_link_libraries(packoracle_python PRIVATE packoracle_core packoracle_nest2d packoracle_certify2d packoracle_3d)
  target_compile_options(packoracle_python PRIVATE -Wall -Wextra -Wno-unused-parameter)

  # The pure-Python files are copied at build time (edits propagate on the next build).
  file(GLOB _po_py_files CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/python/packoracle/*.py)
  set(_po_py_copies)
  foreach(f ${_po_py_files})
    get_filename_component(n ${f} NAME)
    add_custom_command(OUTPUT ${PACKORACLE_PYTHON_DIR}/packoracle/${n}
                       COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${PACKORACLE_PYTHON_DIR}/packoracle/${n}
                       DEPENDS ${f} COMMENT "packoracle python: ${n}")
    list(APPEND _po_py_copies ${PACKORACLE_PYTHON_DIR}/packoracle/${n})
  endforeach()
  add_custom_target(packoracle_python_files ALL DEPENDS ${_po_py_copies})
  add_dependencies(packoracle_python packoracle_python_files)

  install(TARGETS packoracle_python LIBRARY DESTINATION ${PACKORACLE_PYTHON_INSTALL_DIR}/packoracle)
  install(FILES ${_po_py_files} DESTINATION ${PACKORACLE_PYTHON_INSTALL_DIR}/packoracle)
endif()

# pytest under CTest (tests/python). Without the module the tests are Skipped (exit 77), never passed.
if(BUILD_TESTING)
  if(NOT Python3_EXECUTABLE)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  set(_po_pytest_env "PYTHONPATH=${PACKORACLE_PYTHON_DIR}" "PACKORACLE_CLI=$<TARGET_FILE:packoracle>"
      "PACKORACLE_FIXTURES=${CMAKE_SOURCE_DIR}/tests/fixtures" "PYTHONDONTWRITEBYTECODE=1")
  set(_po_pytest ${CMAKE_SOURCE_DIR}/tests/python/run_pytest.sh ${Python3_EXECUTABLE} ${PACKORACLE_PYTHON_DIR}
      ${CMAKE_SOURCE_DIR}/tests/python)
  # fixed Hypothesis seeds (derandomize), then the same properties with PACKORACLE_FRESH_SEED (printed)
  add_test(NAME python.unit COMMAND ${_po_pytest} -m "not property")
  add_test(NAME python.properties COMMAND ${_po_pytest} -m property)
  add_test(NAME python.properties_fresh COMMAND ${_po_pytest} -m property --fresh-seed)
  set_tests_properties(python.unit python.properties python.properties_fresh PROPERTIES
                       SKIP_RETURN_CODE 77 ENVIRONMENT "${_po_pytest_env}")
  if(PACKORACLE_PYTHON)
    # `cmake --install` into a scratch prefix, then import from there (not from the build tree)
    set(_po_inst ${CMAKE_BINARY_DIR}/python_install_test)
    add_test(NAME python.install COMMAND /bin/sh -c
      "rm -rf '${_po_inst}' && '${CMAKE_COMMAND}' --install '${CMAKE_BINARY_DIR}' --prefix '${_po_inst}' >/dev/null && cd / && PYTHONPATH='${_po_inst}/${PACKORACLE_PYTHON_INSTALL_DIR}' '${Python3_EXECUTABLE}' -c \"import packoracle; assert packoracle.__file__.startswith('${_po_inst}'), packoracle.__file__; print(packoracle.__file__, packoracle.nfp([(0,0),(1,0),(0,1)], [(0,0),(1,0),(0,1)]).closure)\"")
  endif()
endif()

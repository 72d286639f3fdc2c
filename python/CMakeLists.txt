# python/: the Python module `pvtc` (pybind11; docs/python.md), built where Python 3's headers and pybind11
# are found (Debian python3-dev, pybind11-dev), into build/python so that PYTHONPATH=build/python finds it.
# Its pytest suite (python/tests) runs in CTest, label python.
#
# Not in the sanitizer and fuzz builds: an instrumented extension only loads into the uninstrumented
# interpreter with the sanitizer runtime preloaded, and LeakSanitizer then reports CPython's own
# allocations at exit (docs/python.md says more).
if(PVTC_SANITIZE OR PVTC_FUZZ)
  message(STATUS "pvtc: Python module not built in a sanitizer or fuzz build (docs/python.md)")
  return()
endif()

# Debian's interpreter, the one python3-numpy, python3-pytest and python3-dev belong to, even where another
# python3 (pyenv, a venv) comes first on PATH; -DPython_EXECUTABLE=... picks another.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3.8 COMPONENTS Interpreter Development.Module)
if(Python_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(STATUS "pvtc: Python module not built (needs python3-dev and pybind11-dev)")
  return()
endif()

pybind11_add_module(pvtc_python MODULE
  module.cpp arrays.cpp container.cpp encode.cpp render.cpp compare.cpp driver.cpp)
set_target_properties(pvtc_python PROPERTIES OUTPUT_NAME pvtc LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_include_directories(pvtc_python PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(pvtc_python PRIVATE PVTC_VERSION="${PROJECT_VERSION}")
target_link_libraries(pvtc_python PRIVATE
  pvtc::request pvtc::container pvtc::io pvtc::reference pvtc::gpu pvtc::compare pvtc::conform_gl pvtc::conform
  pvtc::codec pvtc::util)

# cmake --install puts the module into the prefix's site-packages (PREFIX/lib/pythonX.Y/site-packages, the
# layout of CPython and of a venv); Debian's /usr/local wants -DPVTC_PYTHON_INSTALL_DIR=lib/python3/dist-packages.
set(PVTC_PYTHON_INSTALL_DIR "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages"
    CACHE STRING "Where cmake --install puts the Python module, relative to the prefix")
install(TARGETS pvtc_python LIBRARY DESTINATION ${PVTC_PYTHON_INSTALL_DIR} COMPONENT python)

if(PVTC_BUILD_TESTS)
  # One CTest test per pytest file, each run by the interpreter the module was built for, against the built
  # module and the built tool (the round trips compare with its output).
  file(GLOB pvtc_python_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py")
  foreach(test ${pvtc_python_tests})
    get_filename_component(name ${test} NAME_WE)
    # Its own temporary directory each: pytest sessions running at once must not clean up each other's.
    add_test(NAME python:${name}
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                     --basetemp=${CMAKE_CURRENT_BINARY_DIR}/pytest-tmp-${name} ${test})
    set_tests_properties(python:${name} PROPERTIES LABELS "python" TIMEOUT 300
      ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};PYTHONDONTWRITEBYTECODE=1;PVTC_CLI=$<TARGET_FILE:pvtc>;PVTC_BUILD_DIR=${PROJECT_BINARY_DIR};DISPLAY=;WAYLAND_DISPLAY=")
  endforeach()
endif()

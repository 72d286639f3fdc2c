cmake_minimum_required(VERSION 3.25)
project(pvtc VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "PVTC: animated volume compression, real OpenGL path and bit-exact CPU reference")

# The folders are the architecture; each one is one library target:
#   util <- codec <- container, io <- data ; codec <- reference <- gpu ; compare (images only) ;
#   conform and player put them together ; cli on top.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(PVTC_BUILD_TESTS "Build the test suite" ON)
option(PVTC_BUILD_BENCH "Build the benchmarks in bench/" ON)
option(PVTC_WERROR "Treat warnings as errors" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

# The CPU reference reproduces llvmpipe's unfused fp32 arithmetic (SPEC §7): no compiler may contract a*b+c.
add_compile_options(-ffp-contract=off -Wall -Wextra -Wno-unused-parameter)
if(PVTC_WERROR)
  add_compile_options(-Werror)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(PvtcDependencies)
include(PvtcTargets)
include(PvtcSanitizers)

if(PVTC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)   # the shared Catch2 main and test support; the tests themselves sit beside the code
endif()

# Modules (util/module.h): the build tree keeps them together, where the build's programs find them.
include(GNUInstallDirs)
set(PVTC_MODULE_OUTPUT_DIR ${PROJECT_BINARY_DIR}/modules)
add_custom_target(pvtc_modules)

add_subdirectory(util)
add_subdirectory(codec)
add_subdirectory(container)
add_subdirectory(io)
add_subdirectory(data)
add_subdirectory(reference)
add_subdirectory(gpu)
add_subdirectory(compare)
add_subdirectory(request)  # the front ends' requests, above io, reference and gpu's driver names
add_subdirectory(conform)
add_subdirectory(conform_gl)  # the OpenGL driver conform judges, apart so conform links no GL code of its own
add_subdirectory(player)
add_subdirectory(fuzz)     # the libFuzzer targets, or their replay tests (docs/fuzzing.md)

# The tool and the benchmarks link every library.
set(PVTC_ALL_LIBRARIES pvtc::util pvtc::codec pvtc::container pvtc::io pvtc::data pvtc::reference pvtc::gpu
    pvtc::compare pvtc::conform pvtc::player pvtc::request)
add_subdirectory(cli)
add_subdirectory(python)   # the Python module, where python3-dev and pybind11-dev are found (docs/python.md)
if(PVTC_BUILD_BENCH)
  add_subdirectory(bench)
endif()

include(PvtcInstall)

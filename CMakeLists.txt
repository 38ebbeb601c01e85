cmake_minimum_required(VERSION 3.25)
project(fracdem VERSION 0.1.0 DESCRIPTION "Granular dynamics with the fractional interaction law" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(FRACDEM_WERROR "Treat warnings as errors (CI)" OFF)
option(FRACDEM_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(FRACDEM_BUILD_TESTS "Build the test suite" ON)
option(FRACDEM_BUILD_BENCH "Build the benchmarks" ON)
option(FRACDEM_MPI "Use MPI where it is found (runs on several processes)" ON)
set(FRACDEM_ARCH "native" CACHE STRING "Target CPU (-march=...): native for the machine that builds, or e.g. x86-64-v2")

# Code for the CPU at hand. Floating-point contraction (fused multiply-add where the source has
# none) is off: every copy of a loop body computes the same bits, so results do not depend on the
# thread count or on which copy the compiler inlined. Math functions do not set errno (nothing
# reads it): a square root is then one instruction, with no branch to the library for a negative
# argument (which gives NaN either way).
if(FRACDEM_ARCH)
  add_compile_options(-march=${FRACDEM_ARCH})
endif()
add_compile_options(-ffp-contract=off -fno-math-errno)

# Warnings for the project's own targets only.
add_library(fracdem_warnings INTERFACE)
target_compile_options(fracdem_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion -Wnon-virtual-dtor -Woverloaded-virtual)
if(FRACDEM_WERROR)
  target_compile_options(fracdem_warnings INTERFACE -Werror)
endif()
option(FRACDEM_FUZZ "Build the libFuzzer targets (clang; with address and undefined-behaviour sanitizers)" OFF)
if(FRACDEM_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(FRACDEM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(fmt REQUIRED)
include(GNUInstallDirs)

configure_file(cmake/version.hpp.in ${CMAKE_BINARY_DIR}/generated/fracdem/version.hpp @ONLY)

add_subdirectory(src)
add_subdirectory(apps/fracdem)
add_subdirectory(examples)
# the Python module: Debian's pybind11-dev and python3-dev (not for the fuzzer; under the
# sanitizers its tests preload their runtime into Python)
option(FRACDEM_PYTHON "Build the Python module (pybind11)" ON)
if(FRACDEM_PYTHON AND NOT FRACDEM_FUZZ)
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)  # Debian's, with its numpy (another python3 may be first on PATH)
  endif()
  set(PYBIND11_FINDPYTHON ON)
  string(CONCAT FRACDEM_PYTHON_NEEDS "the Python module needs Debian's python3-dev and pybind11-dev (make installs them: "
                              "scripts/debian-packages.txt); or configure with -DFRACDEM_PYTHON=OFF to build without it")
  find_package(Python COMPONENTS Interpreter Development.Module)
  if(NOT Python_FOUND)
    message(FATAL_ERROR "Python's interpreter or headers not found: ${FRACDEM_PYTHON_NEEDS}")
  endif()
  find_package(pybind11 CONFIG QUIET)
  if(NOT pybind11_FOUND)
    message(FATAL_ERROR "pybind11 not found: ${FRACDEM_PYTHON_NEEDS}")
  endif()
  add_subdirectory(python)
  set(FRACDEM_HAVE_PYTHON ON)
else()
  set(FRACDEM_HAVE_PYTHON OFF)
endif()
include(cmake/install.cmake)
include(cmake/package.cmake)

if(FRACDEM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FRACDEM_BUILD_BENCH)
  add_subdirectory(bench)
endif()

cmake_minimum_required(VERSION 3.25)
project(lc3sim VERSION 0.1.0 LANGUAGES C CXX)

# Plain CMake: one target per module, one-way dependencies (README "Layout"):
#   common → kinematics → urdf, control (→ lpsolve) → sim → scenario → runner → metrics →
#   batch → bench → render → figures → report → cli
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Debug, Release, RelWithDebInfo or Sanitize" FORCE)
endif()
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
option(LC3SIM_WERROR "Treat warnings as errors (CI)" ON)
option(LC3SIM_BUILD_TESTS "Build the unit tests" ON)
option(LC3SIM_BUILD_FUZZERS "Build the libFuzzer targets (clang; see scripts/fuzz.sh)" OFF)
option(LC3SIM_WITH_FIGURES
       "Build render, figures and report (OSMesa, cairo, assimp, libpng): lc3sim render, plot, report" ON)
option(LC3SIM_WITH_LPSOLVE "Build lc3sim::lpsolve, the lp_solve LP backend (lp_backend: lpsolve)" ON)
# The Python module (python/, README "lc3sim from Python"): on by default when pybind11 is
# found, for the Debian Python (/usr/bin/python3) unless Python_EXECUTABLE says otherwise.
if(NOT DEFINED LC3SIM_WITH_PYTHON OR LC3SIM_WITH_PYTHON)
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the lc3sim module is for")
  endif()
  set(PYBIND11_FINDPYTHON ON)
  if(DEFINED LC3SIM_WITH_PYTHON)
    find_package(pybind11 2.6 CONFIG REQUIRED)
  else()
    find_package(pybind11 2.6 CONFIG QUIET)
  endif()
endif()
option(LC3SIM_WITH_PYTHON "Build the Python module lc3sim (pybind11)" ${pybind11_FOUND})

# Sanitize: AddressSanitizer + UndefinedBehaviorSanitizer; -g1 keeps the line tables that
# stack traces need and compiles much faster than full debug information.
set(CMAKE_CXX_FLAGS_SANITIZE "-O1 -g1 -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=undefined")
set(CMAKE_C_FLAGS_SANITIZE "${CMAKE_CXX_FLAGS_SANITIZE}")
set(CMAKE_EXE_LINKER_FLAGS_SANITIZE "-fsanitize=address,undefined")
set(CMAKE_SHARED_LINKER_FLAGS_SANITIZE "-fsanitize=address,undefined")

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(Lc3simDependencies)
include(Lc3simHelpers)

add_subdirectory(src)
if(LC3SIM_WITH_PYTHON)
  add_subdirectory(python)
endif()
if(LC3SIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()
include(Lc3simInstall)
message(STATUS "lc3sim: figures ${LC3SIM_WITH_FIGURES}, lp_solve backend ${LC3SIM_WITH_LPSOLVE}, "
               "Python ${LC3SIM_WITH_PYTHON}, tests ${LC3SIM_BUILD_TESTS}")

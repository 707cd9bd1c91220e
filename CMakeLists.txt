cmake_minimum_required(VERSION 3.25)
project(rotorship VERSION 0.1.0 LANGUAGES CXX)

# Release unless the user asks otherwise: the solvers are unusable at -O0.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# -march=native emits AVX-512 on the development machines and would crash on a
# CI or cluster node without it, so it is opt-in.
option(ROTORSHIP_NATIVE "Compile with -march=native (binaries then run only on this CPU type)" OFF)
option(ROTORSHIP_WERROR "Treat warnings as errors" OFF)
option(ROTORSHIP_BUILD_TESTS "Build the Catch2 tests" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
if(ROTORSHIP_WERROR)
  add_compile_options(-Werror)
endif()
if(ROTORSHIP_NATIVE)
  add_compile_options(-march=native)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(RotorshipDependencies)

# The source tree, for the tests only: the programs find their data from their
# own path (cmake/RotorshipInstall.cmake).
set(ROTORSHIP_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})

add_subdirectory(coupling)
add_subdirectory(cfd)
add_subdirectory(flightsim)
add_subdirectory(bench)
add_subdirectory(tools)
include(RotorshipInstall)

if(ROTORSHIP_BUILD_TESTS)
  enable_testing()
  include(RotorshipTesting)
  add_subdirectory(tests)
endif()

cmake_minimum_required(VERSION 3.25)
project(ikbench VERSION 0.3.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(IKB_BUILD_TESTS "Build the GoogleTest suite" ON)
option(IKB_BUILD_BENCHMARKS "Build the Google Benchmark microbenchmarks" ON)
option(IKB_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(IKB_BUILD_FUZZ "Build the libFuzzer target of the parsers (clang; the fuzz preset)" OFF)
option(IKB_NATIVE "Optimise for this machine (-march=native); off keeps results portable" OFF)
# Optional parts: on by default, switched off (with the reason printed) when what they need is
# missing. The tests and benchmarks cover them, so they need both.
option(IKB_WITH_KDL "The Orocos KDL peer solvers (kdl-pinv, kdl-wdls, kdl-nso)" ON)
option(IKB_WITH_RENDER "Off-screen renders (OSMesa): `ikbench render` and the report's stills" ON)

# Warnings and optimisation flags travel with this interface target, not with global flags.
add_library(ikb_options INTERFACE)
add_library(ikb::options ALIAS ikb_options)
target_compile_options(ikb_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion $<$<BOOL:${IKB_WARNINGS_AS_ERRORS}>:-Werror>
  $<$<BOOL:${IKB_NATIVE}>:-march=native>)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(mujoco REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# urdfdom: robots given as a URDF alone (sim/src/urdf_robot.cpp), the KDL peers and the model tests.
find_package(urdfdom REQUIRED)
# Orocos KDL and kdl_parser: the KDL peers (solvers/kdl) and the model tests.
# kdl_parser's CMake config runs `python3 -c "import ament_package"`: use Debian's python3, not
# a pyenv one that may come first on PATH.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python with ament_package (for kdl_parser)")
endif()
if(IKB_WITH_KDL)
  find_package(orocos_kdl QUIET)
  find_package(kdl_parser QUIET)
  if(NOT (orocos_kdl_FOUND AND kdl_parser_FOUND))
    message(STATUS "ikbench: left out the KDL peers: orocos_kdl or kdl_parser not found "
                   "(apt-get install liborocos-kdl-dev libkdl-parser-dev)")
    set(IKB_WITH_KDL OFF)
  endif()
endif()
if(IKB_WITH_RENDER)
  find_library(OSMESA_LIBRARY OSMesa)
  find_path(OSMESA_INCLUDE_DIR GL/osmesa.h)
  find_package(ZLIB QUIET)
  if(NOT (OSMESA_LIBRARY AND OSMESA_INCLUDE_DIR AND ZLIB_FOUND))
    message(STATUS "ikbench: left out the renderer: OSMesa or zlib not found (apt-get install libosmesa6-dev zlib1g-dev)")
    set(IKB_WITH_RENDER OFF)
  endif()
endif()
if(NOT IKB_WITH_KDL)
  message(STATUS "ikbench: the KDL peers are left out (IKB_WITH_KDL off)")
endif()
if(NOT IKB_WITH_RENDER)
  message(STATUS "ikbench: the renderer is left out (IKB_WITH_RENDER off): `ikbench render` and `report` refuse to run")
endif()
foreach(part KDL RENDER)
  if(NOT IKB_WITH_${part} AND (IKB_BUILD_TESTS OR IKB_BUILD_BENCHMARKS))
    message(STATUS "ikbench: left out the tests and benchmarks: they need IKB_WITH_${part}")
    set(IKB_BUILD_TESTS OFF)
    set(IKB_BUILD_BENCHMARKS OFF)
  endif()
endforeach()

include(cmake/precompile.cmake)

# Absolute paths the tests and the CLI default to (scenarios name their model relative to themselves).
set(IKB_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})

add_subdirectory(core)
add_subdirectory(bench/trajectories)
add_subdirectory(solvers)
if(IKB_WITH_KDL)
  add_subdirectory(solvers/kdl)
endif()
add_subdirectory(sim)
add_subdirectory(bench/runner)
add_subdirectory(bench/place)
add_subdirectory(bench/suite)
add_subdirectory(bench/contract)
if(IKB_WITH_RENDER)
  add_subdirectory(bench/render)
endif()
add_subdirectory(bench/cli)
add_subdirectory(bench/micro)  # the recorded-problem library always; ikb_micro with benchmarks
if(IKB_BUILD_TESTS OR IKB_BUILD_FUZZ)
  add_subdirectory(bench/fuzz)
endif()
if(IKB_BUILD_BENCHMARKS)
  add_subdirectory(bench/cost)  # ikb_cost, the perf gate's workload (scripts/cost_gate.py)
endif()
if(IKB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
# `cmake --install`: libraries, headers, the binary, models/scenarios/scripts, ikbenchConfig.cmake.
include(cmake/install.cmake)
message(STATUS "ikbench ${PROJECT_VERSION}: KDL peers ${IKB_WITH_KDL}, renderer ${IKB_WITH_RENDER}, "
               "tests ${IKB_BUILD_TESTS}, benchmarks ${IKB_BUILD_BENCHMARKS}")

cmake_minimum_required(VERSION 3.25)
project(ikbench VERSION 0.2.0 LANGUAGES CXX)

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
# Orocos KDL, kdl_parser and urdfdom: the KDL peers (solvers/kdl) and the model tests.
# kdl_parser's CMake config runs `python3 -c "import ament_package"`: use Debian's python3, not
# a pyenv one that may come first on PATH.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python with ament_package (for kdl_parser)")
endif()
find_package(orocos_kdl REQUIRED)
find_package(kdl_parser REQUIRED)
find_package(urdfdom REQUIRED)

# Absolute paths the tests and the CLI default to (scenarios name their model relative to themselves).
set(IKB_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})

add_subdirectory(core)
add_subdirectory(bench/trajectories)
add_subdirectory(solvers)
add_subdirectory(solvers/kdl)
add_subdirectory(sim)
add_subdirectory(bench/runner)
add_subdirectory(bench/render)
add_subdirectory(bench/cli)
add_subdirectory(bench/micro)  # the recorded-problem library always; ikb_micro with benchmarks
add_subdirectory(bench/fuzz)
if(IKB_BUILD_BENCHMARKS)
  add_subdirectory(bench/cost)  # ikb_cost, the perf gate's workload (scripts/cost_gate.py)
endif()
if(IKB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# An ikbench plug-in built out of the ikbench tree, against an installed ikbench only:
#   cmake -S examples/my_solver -B build/my_solver -DCMAKE_PREFIX_PATH=<ikbench prefix>
cmake_minimum_required(VERSION 3.25)
project(my_solver LANGUAGES CXX)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)  # Eigen unoptimised is ~100x slower
endif()

find_package(ikbench 0.3 REQUIRED)

# my_solver.so: a MODULE library against ikbench::plugin (headers; the ikbench binary that
# loads it provides the functions it calls).
ikbench_add_plugin(my_solver my_solver.cpp)
target_compile_options(my_solver PRIVATE -Wall -Wextra)

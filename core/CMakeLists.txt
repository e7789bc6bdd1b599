# ikb::core — what solvers, sim and the runner share: joint and task types, errors, joint limits,
# the bounds of eqs. 10 and 26, declared parameters, the serial chain of pose reaching, the atomic
# file writer. Eigen only.
add_library(ikb_core src/atomic_file.cpp src/bounds.cpp src/case_probe.cpp src/param_spec.cpp src/serial_chain.cpp)
add_library(ikb::core ALIAS ikb_core)
configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/ikb/core/version.hpp @ONLY)
target_include_directories(ikb_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(ikb_core PUBLIC Eigen3::Eigen PRIVATE ikb::options)
ikb_precompile(ikb_core ${IKB_PCH_EIGEN})
